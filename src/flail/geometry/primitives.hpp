#pragma once
// Machine parts generated as triangle meshes: plate, box, cylinder, cone/funnel and the
// threshing drum (a cylinder with radial plate teeth in columns). All lengths in m, angles in
// rad. Every generator welds its vertices (adjacency is ready) and orients its triangles:
//   outward: normals point out of the solid (a drum, a tooth, a box obstacle);
//   inward:  normals point into the enclosed space (a container: a box or a tube that holds
//            particles inside).
// Open surfaces (a plate, an open cylinder) are reported as not watertight by describe().
// Parameters out of range throw InputError naming the generator and the parameter.
#include <cstdint>
#include <limits>
#include <string>

#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

enum class NormalDirection { outward, inward };

// A rectangle of two triangles (one diagonal), normal on the side `normal` points to.
struct PlateSpec {
  Vec3 centre = Vec3::Zero();  // m
  Vec3 normal = Vec3::UnitZ();  // any length, normalised
  Vec3 length_direction = Vec3::UnitX();  // projected into the plate's plane
  double length = 1.0;  // m, along length_direction
  double width = 1.0;  // m, along normal x length_direction
  MaterialIndex material = 0;
  std::string name = "plate";
};
TriangleMesh make_plate(const PlateSpec& spec);

// A closed box of 12 triangles (two per face). orientation's columns are the box's own x, y, z
// axes (a rotation matrix); size is measured along them.
struct BoxSpec {
  Vec3 centre = Vec3::Zero();  // m
  Vec3 size = Vec3::Ones();  // m, full edge lengths
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  NormalDirection normals = NormalDirection::outward;  // inward: a container
  MaterialIndex material = 0;
  std::string name = "box";
};
TriangleMesh make_box(const BoxSpec& spec);

// A circular cylinder faceted into `segments` flat strips around the axis (the facets' corners
// lie on the radius) and `axial_segments` rings along it; ends open or closed by fans.
struct CylinderSpec {
  Vec3 base_centre = Vec3::Zero();  // m, centre of the first end
  Vec3 axis = Vec3::UnitZ();  // from the first end to the second, normalised
  double radius = 0.1;  // m
  double length = 0.2;  // m
  int segments = 32;  // facets around, >= 3
  int axial_segments = 1;  // facets along, >= 1
  bool closed = false;  // true: both ends capped (a solid roller or drum)
  NormalDirection normals = NormalDirection::outward;  // inward: particles inside the tube
  MaterialIndex material = 0;
  std::string name = "cylinder";
};
TriangleMesh make_cylinder(const CylinderSpec& spec);

// A truncated cone (frustum): radius base_radius at the base, top_radius at base + height
// axis. A radius may be 0 (apex). A funnel is an open cone with inward normals and the small
// radius at the base (outlet).
struct ConeSpec {
  Vec3 base_centre = Vec3::Zero();  // m
  Vec3 axis = Vec3::UnitZ();  // from base to top, normalised
  double base_radius = 0.05;  // m, >= 0
  double top_radius = 0.15;  // m, >= 0 (not both 0)
  double height = 0.2;  // m
  int segments = 32;  // >= 3
  bool close_base = false;  // cap the base (ignored where the radius is 0)
  bool close_top = false;
  NormalDirection normals = NormalDirection::outward;
  MaterialIndex material = 0;
  std::string name = "cone";
};
TriangleMesh make_cone(const ConeSpec& spec);

// Threshing drum (spike-tooth / peg-tooth rotor): a closed (or open-ended) cylinder with radial
// plate teeth arranged in `tooth_columns` columns equally spaced round the drum, each column a
// row of `teeth_per_column` teeth along the axis. Each tooth is a closed thin box:
//   radial:      from the drum surface to tooth_height above the radius (its root is sunk
//                tooth_root_depth below the flat facets, so it is attached without a gap);
//   along axis:  tooth_width;   tangential: tooth_thickness.
// Tooth k of column c is centred on the axis at
//   z = first_tooth_position + k tooth_axial_spacing + ((c tooth_column_stagger) mod spacing)
// and at the angle phase + 2 pi c / tooth_columns. A stagger of spacing / 2 with an even column
// count interleaves the teeth of adjacent columns; a small stagger gives a helical pattern.
// first_tooth_position NaN (default) centres the tooth pattern on the drum. The default
// dimensions are placeholders, not a particular machine.
struct ThreshingDrumSpec {
  Vec3 base_centre = Vec3::Zero();  // m, centre of the drum's first end
  Vec3 axis = Vec3::UnitX();  // rotation axis, normalised
  double radius = 0.25;  // m, drum (cylinder) radius
  double length = 0.8;  // m
  int segments = 96;  // facets round the drum
  int axial_segments = 1;  // facets along the drum
  bool closed_ends = true;
  int tooth_columns = 6;
  int teeth_per_column = 8;
  double tooth_axial_spacing = 0.09;  // m, centre to centre along the axis
  double tooth_height = 0.06;  // m, radial, drum radius to tooth tip
  double tooth_width = 0.015;  // m, along the axis
  double tooth_thickness = 0.01;  // m, tangential
  double tooth_column_stagger = 0.045;  // m, axial shift of column c+1 against column c
  double tooth_root_depth = 0.002;  // m, how far the tooth reaches below the drum facets
  double phase = 0.0;  // rad, angle of column 0 from the frame's first axis
  double first_tooth_position = std::numeric_limits<double>::quiet_NaN();  // m from base
  MaterialIndex material = 0;
  std::string name = "threshing_drum";
};
TriangleMesh make_threshing_drum(const ThreshingDrumSpec& spec);

// Appends a closed box (12 outward triangles): edge lengths `size` along the columns of
// `orientation`, centred at `centre`.
void append_box(const Vec3& centre, const Vec3& size, const Eigen::Matrix3d& orientation, std::vector<Vec3>& vertices,
                std::vector<Triangle>& triangles);

// Right-handed orthonormal frame (e1, e2, axis) around a unit axis, chosen deterministically;
// angles of the generated cylinders are measured from e1 towards e2.
Eigen::Matrix3d frame_around_axis(const Vec3& axis);

}  // namespace flail::geometry
