#pragma once
// Organ shapes of the plant as triangle meshes, filled through the generic CAD fillers
// (geometry/sphere_fill.hpp), so the built-in organs and a user's STL take the same path.
//
// Half glume: a single layer of spheres on half of an ellipsoidal shell. The sphere centres
// lie on the shell's mid-surface; the radius is chosen so that N spheres in a hexagonal layer
// would cover the half mid-surface exactly: N 2 sqrt(3) r^2 = area. The half mid-surface is
// generated as an open triangle mesh (half_ellipsoid_mesh) and filled by geometry::fill_shell
// with the half-space z >= r (no sphere crosses the split plane, so the two halves never
// overlap); the centres are then moved radially from the mesh's facets onto the exact
// ellipsoid (below a micrometre). See docs/plant.md §1 and docs/cad-fill.md.
//
// Grain: a closed ellipsoid mesh filled by geometry::fill_solid with the axis method (a chain
// of spheres along the long axis whose radii are those of the round section of the same
// area; the end spheres reach the ends exactly).
#include <vector>

#include "flail/core/types.hpp"
#include "flail/geometry/mesh.hpp"

namespace flail::plant {

struct HalfShell {
  double a = 0.0, b = 0.0, c = 0.0;  // mid-surface semi-axes along x (long), y, z (m); half z >= 0
};

struct HalfShellFill {
  std::vector<Vec3> centres;  // in the shell frame, z >= r (the half's side)
  double radius = 0.0;  // m
  double area = 0.0;  // m^2, half mid-surface
  double nominal_coverage = 0.0;  // N pi r^2 / area
  double measured_coverage = 0.0;  // fraction of area-uniform surface samples within r of a centre
  double min_spacing_ratio = 0.0;  // smallest centre distance / 2r
};

// Closed ellipsoid with semi-axes a (x), b (y), c (z) about the origin, outward normals;
// `rings` steps from pole to pole (poles on the x axis, so they are vertices: the mesh spans
// exactly [-a, a]) and `segments` steps round.
geometry::TriangleMesh ellipsoid_mesh(double a, double b, double c, int rings = 64, int segments = 96);
// The half z >= 0 of that ellipsoid as an open surface (its rim is the ellipse z = 0).
geometry::TriangleMesh half_ellipsoid_mesh(double a, double b, double c, int rings = 128, int segments = 64);

// Area of the half mid-surface (numerical, on the spheroid of radius sqrt(b c)).
double half_shell_area(const HalfShell& shell);

HalfShellFill fill_half_shell(const HalfShell& shell, int spheres);

struct GrainFill {
  std::vector<Vec3> centres;  // grain frame: long axis x
  std::vector<double> radii;
};
// Grain of length x width x height (full axes) with `spheres` spheres along its length.
GrainFill fill_grain(double length, double width, double height, int spheres);

}  // namespace flail::plant
