#pragma once
// Mass properties of a rigid multi-sphere body: the union of possibly overlapping spheres of
// one density, each point counted once. See docs/bonds.md ("Rigid multi-sphere bodies").
//
// Integration: adaptive octree over the bounding box of the union. A cell whose centre lies
// deeper than half the cell diagonal inside some sphere is wholly inside the union and is
// integrated exactly as a full cube; a cell whose centre is farther than half its diagonal
// outside every sphere is empty; any other cell straddles the surface and is split in eight,
// down to the finest level (edge h = min radius / resolution, base cells of min radius / 2).
// A cube of edge h centred at c contributes exactly
//   V = h^3,   int x dV = h^3 c,   int x x^T dV = h^3 (c c^T + h^2/12 Id).
// A finest-level surface cell is treated as a slab of width h cut by the tangent plane of the
// nearest sphere surface (signed distance s of the centre, outward normal u):
//   inside fraction f = clamp(1/2 - s/h, 0, 1), centroid c - (1 - f) h/2 u.
// The slab has the cube's variance along any direction (h^2/12), which makes volume, first
// and second moments unbiased to first order in h (a plain midpoint rule is unbiased too, but
// aliases badly when a sphere centre sits on the grid's symmetry: 1e-3 instead of 4e-5).
// Measured (tests/bond/test_mass_properties.cpp): at the default resolution 64 the volume and
// inertia of a sphere, an overlapping pair and a triple overlap are within 1e-4 of the exact
// values (errors 3e-5 to 8e-5); an 8-sphere grain takes about 30 ms.
//
// Inertia tensor about the centre of mass: I = rho int (|r|^2 Id - r r^T) dV, r = x - x_c.
// Principal axes: Eigen::SelfAdjointEigenSolver, moments ascending, axes as the columns of
// a proper rotation (det = +1), so the body frame is a right-handed frame.
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flail/core/types.hpp"

namespace flail::rigid {

struct MemberSphere {
  Vec3 centre = Vec3::Zero();  // m
  double radius = 0.0;  // m
};

struct MassProperties {
  double volume = 0.0;  // m^3, of the union
  double mass = 0.0;  // kg
  Vec3 centre_of_mass = Vec3::Zero();  // m, frame of the input centres
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2, about the centre of mass, input axes
  Vec3 principal_moments = Vec3::Zero();  // kg m^2, ascending
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns: body axes in input frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> input frame
  std::vector<Vec3> member_positions_body;  // m, each member's centre in the body frame
};

// Cells per smallest radius at the finest octree level (rounded up to a power of two).
inline constexpr int default_mass_resolution = 64;

// Throws InputError when the list is empty, a radius is not > 0, the density is not > 0 or
// the resolution is < 2.
MassProperties multi_sphere_mass_properties(std::span<const MemberSphere> spheres, double density, int resolution = default_mass_resolution);

// Volume of the lens shared by two spheres of radii r1, r2 at centre distance d
// (0 when apart, the smaller sphere when one contains the other).
double lens_volume(double r1, double r2, double d);

}  // namespace flail::rigid
