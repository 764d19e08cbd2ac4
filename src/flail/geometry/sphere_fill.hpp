#pragma once
// Shapes from CAD (issue 5): fill a closed triangle mesh (a solid) with spheres, or an open
// surface with a wall thickness (a thin shell) with one layer of spheres, and report how well
// the spheres match the shape. docs/cad-fill.md has the methods, the measurements and the
// tolerances; the plant builder fills its grain and half glume through these functions.
//
// Inside test (InsideTest): the winding number of the mesh around a point along the ray
// towards +z, summed over the triangles the ray crosses (+1 where the triangle's normal has
// n_z > 0, -1 where n_z < 0). Points on a shared edge or vertex in projection are given to
// exactly one triangle of a consistently oriented pair by a fixed tie rule on the projected
// edge direction, so rays through edges and vertices count once; silhouette edges count +1
// and -1 and cancel. A point is inside when the winding number is not zero (so inward- and
// outward-facing closed meshes both work). Triangles are binned over the xy plane.
//
// Determinism: every sampling step uses flail::Rng with the options' seed, and every loop runs
// in a fixed order, so the same mesh and options give the same spheres bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

class InsideTest {
 public:
  explicit InsideTest(const TriangleMesh& mesh);
  int winding_number(const Vec3& p) const;
  bool inside(const Vec3& p) const { return winding_number(p) != 0; }

 private:
  const TriangleMesh* mesh_;
  BoundingBox box_;
  int nx_ = 1, ny_ = 1;
  double cell_x_ = 1.0, cell_y_ = 1.0;
  std::vector<std::uint32_t> cell_start_;  // CSR over the xy cells
  std::vector<std::uint32_t> cell_triangles_;
};

// How the solid is filled.
//   cvt:   equal overlapping spheres whose centres are a centroidal Voronoi tessellation
//          (Lloyd iterations) of a regular grid of points inside the solid: even spacing in
//          any shape; the common radius is chosen so that the union of the spheres has the
//          mesh's volume (measured on the grid). For compact shapes (boxes, balls, CAD parts).
//   axis:  a chain of overlapping spheres along the solid's long principal axis (from its
//          exact second moments), centres evenly spaced, each radius that of the round
//          section with the area of the mesh's cross-section there (exact polygon area of the
//          plane cut); the two end spheres reach the ends of the solid exactly. For slender
//          bodies: grains, stems. Needs a count.
enum class SolidFillMethod { cvt, axis };
const char* solid_fill_method_name(SolidFillMethod m);
SolidFillMethod solid_fill_method_from_name(const std::string& name);  // throws InputError

struct SolidFillOptions {
  SolidFillMethod method = SolidFillMethod::cvt;
  std::size_t count = 0;  // spheres, exactly; 0: from the radius (cvt only)
  double radius = 0.0;  // m; cvt with count 0: spheres of this radius, count chosen so that
      // their union has the mesh's volume
  std::uint64_t seed = 1;
  int grid_points_per_sphere = 60;  // cvt: interior grid points per sphere (>= 20 000 in all)
  int lloyd_iterations = 40;  // cvt
  std::size_t coverage_samples = 200000;  // Monte Carlo points for the report (volume and surface)
};

// A sphere set with its match to the shape.
struct SphereFill {
  std::vector<Vec3> centres;  // m, in the mesh's frame
  std::vector<double> radii;  // m
  // Solid fills (volume entries are 0 for shells):
  double mesh_volume = 0.0;  // m^3, enclosed by the mesh (divergence theorem)
  double union_volume = 0.0;  // m^3, of the union of the spheres (Monte Carlo)
  double volume_coverage = 0.0;  // fraction of the mesh volume inside some sphere
  double volume_outside = 0.0;  // union volume outside the mesh / mesh volume
  double sum_volume = 0.0;  // m^3, sum of the sphere volumes (overlaps counted twice)
  // Both:
  double mesh_area = 0.0;  // m^2
  double surface_coverage = 0.0;  // solid: fraction of surface points inside the union;
      // shell: fraction of surface points within r of a centre
  // Shells:
  double wall = 0.0;  // m
  double nominal_coverage = 0.0;  // N pi r^2 / area
  double min_spacing_ratio = 0.0;  // closest pair of centres / (2 r)
  double mean_spacing_ratio = 0.0;  // mean nearest-neighbour distance / (2 r)
  double wall_volume_ratio = 0.0;  // sum of sphere volumes / (area x wall)
  std::size_t samples = 0;  // Monte Carlo points used by the report
};

// Fills a closed mesh. Throws InputError (naming `source`) when the mesh is not watertight, a
// size is not > 0, the count is missing for the axis method, or the shape is too thin for
// the requested spheres.
SphereFill fill_solid(const TriangleMesh& mesh, const SolidFillOptions& options, const std::string& source = "mesh");

// A half-space the shell's sphere centres keep to: (x - point) . normal >= clearance. The
// plant uses it to keep the spheres of a half glume off its split plane.
struct HalfSpace {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  double clearance = 0.0;  // m
};

// Thin shell: the mesh is the shell's mid-surface (open or closed); one layer of equal spheres
// with their centres on it. Radius and count:
//   count and radius given: both as given;
//   count only:  r from a hexagonal layer covering the area, N 2 sqrt(3) r^2 = area;
//   radius only: N = round(area / (2 sqrt(3) r^2));
//   neither:     r = wall / 2 (sphere diameter = wall), N as for radius only.
// Centres: farthest-point sampling of a dense area-uniform point cloud on the surface (seeded),
// then Lloyd iterations on that cloud (each centre moves to the cloud point nearest to its
// cluster's mean, so it stays on the surface and inside every half-space), then Jacobi sweeps
// of pairwise repulsion towards spacing 2r, each centre projected back onto the nearest
// surface point by a local walk over the triangles (moves leaving a half-space are skipped).
struct ShellFillOptions {
  double wall = 0.0;  // m, > 0 unless a radius is given
  std::size_t count = 0;
  double radius = 0.0;  // m
  std::vector<HalfSpace> keep_to;
  std::uint64_t seed = 1;
  int cloud_points_per_sphere = 80;  // dense cloud (>= 20 000 in all)
  int lloyd_iterations = 60;
  int relaxation_sweeps = 100;  // pairwise repulsion towards spacing 2r after Lloyd
  std::size_t coverage_samples = 20000;
};

SphereFill fill_shell(const TriangleMesh& mesh, const ShellFillOptions& options, const std::string& source = "mesh");

// Exact volume, centroid and second moment about the centroid (int (x-c)(x-c)^T dV) of a
// closed, consistently oriented mesh (signed tetrahedra from the origin); sign-corrected for
// inward-facing meshes.
struct SolidMoments {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
};
SolidMoments solid_moments(const TriangleMesh& mesh);

// Area and centroid of the cross-section of a closed mesh with the plane (x - origin) . axis = t.
struct Section {
  double area = 0.0;
  Vec3 centroid = Vec3::Zero();
};
Section cross_section(const TriangleMesh& mesh, const Vec3& origin, const Vec3& axis, double t);

// Human-readable report (one paragraph; lengths in mm, areas in mm^2, volumes in mm^3).
std::string format_fill_report(const SphereFill& fill, bool shell);

}  // namespace flail::geometry
