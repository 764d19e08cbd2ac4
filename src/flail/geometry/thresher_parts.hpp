#pragma once
// Machine parts of a threshing device that are not simple primitives (issue 8): a cylindrical
// shell over an angular range (upper cover) and a concave grate of axial bars and
// circumferential wires. Angles are measured about the axis from frame.col(0) towards
// frame.col(1); frame.col(2) is the axis. The part starts at `base` and runs `length` along
// the axis. SI units.
#include <string>

#include <Eigen/Dense>

#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

struct ArcShellSpec {
  Vec3 base = Vec3::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  double radius = 0.3;  // m
  double length = 1.0;  // m
  double angle_from = 0.0, angle_to = 3.14159265358979323846;  // rad, angle_to > angle_from
  int segments = 48;  // facets over the angular range
  MaterialIndex material = 0;
  std::string name = "cover";
};
// Open shell, normals towards the axis (the particles are inside).
TriangleMesh make_arc_shell(const ArcShellSpec& spec);

// Concave grate: `bar` boxes parallel to the axis, evenly over the angular range (the first
// and last at its ends), radially from inner_radius to inner_radius + bar_depth, bar_width
// wide tangentially; and `wire` rings (boxes along the arc, one per facet) every wire_pitch
// along the axis (the first and last at the ends), wire_thickness thick axially, of the same
// radial extent. The bar count follows from the opening: the largest count whose tangential
// gap at the inner radius is >= bar_gap.
struct ConcaveGrateSpec {
  Vec3 base = Vec3::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  double inner_radius = 0.308;  // m
  double length = 1.28;  // m
  double angle_from = 0.0, angle_to = 2.0;  // rad
  double bar_width = 0.008, bar_depth = 0.012, bar_gap = 0.012;  // m
  double wire_thickness = 0.004, wire_pitch = 0.04;  // m
  int wire_segments = 24;  // boxes per wire ring
  MaterialIndex material = 0;
  std::string name = "concave";
};
struct ConcaveGrateLayout {
  int bars = 0, wires = 0;
  double bar_gap = 0.0;  // m, tangential opening between bars at the inner radius
  double wire_gap = 0.0;  // m, axial opening between wires
};
ConcaveGrateLayout concave_grate_layout(const ConcaveGrateSpec& spec);  // throws InputError if none fits
TriangleMesh make_concave_grate(const ConcaveGrateSpec& spec);

}  // namespace flail::geometry
