#include "flail/geometry/thresher_parts.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/geometry/primitives.hpp"

namespace flail::geometry {

namespace {

void check_frame(const Eigen::Matrix3d& r, const char* what) {
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-9 || r.determinant() < 0.0)
    throw InputError(fmt::format("{}: the frame must be a rotation (orthonormal, right-handed)", what));
}

Vec3 radial(const Eigen::Matrix3d& f, double angle) { return std::cos(angle) * f.col(0) + std::sin(angle) * f.col(1); }

}  // namespace

TriangleMesh make_arc_shell(const ArcShellSpec& s) {
  check_frame(s.frame, "arc shell");
  if (!(s.radius > 0.0) || !(s.length > 0.0)) throw InputError("arc shell: radius and length must be > 0");
  if (!(s.angle_to > s.angle_from)) throw InputError("arc shell: angle_to must exceed angle_from");
  if (s.segments < 1) throw InputError("arc shell: segments must be >= 1");
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  const Vec3 axis = s.frame.col(2);
  for (int k = 0; k <= s.segments; ++k) {
    const double a = s.angle_from + (s.angle_to - s.angle_from) * k / s.segments;
    v.push_back(s.base + s.radius * radial(s.frame, a));
    v.push_back(s.base + s.radius * radial(s.frame, a) + s.length * axis);
  }
  for (int k = 0; k < s.segments; ++k) {
    const auto a0 = static_cast<std::uint32_t>(2 * k), a1 = a0 + 1, b0 = a0 + 2, b1 = a0 + 3;
    // Counter-clockwise seen from the axis: the normal points inwards.
    t.push_back({a0, b0, a1});
    t.push_back({a1, b0, b1});
  }
  TriangleMesh m(s.name, std::move(v), std::move(t), s.material);
  // Make sure of the orientation: the first normal must point towards the axis.
  const double mid = 0.5 * (s.angle_from + (s.angle_from + (s.angle_to - s.angle_from) / s.segments));
  if (m.normal(0).dot(radial(s.frame, mid)) > 0.0) {
    std::vector<Triangle> flipped = m.triangles();
    for (auto& tri : flipped) std::swap(tri[1], tri[2]);
    return TriangleMesh(s.name, m.vertices(), std::move(flipped), s.material);
  }
  return m;
}

ConcaveGrateLayout concave_grate_layout(const ConcaveGrateSpec& s) {
  if (!(s.inner_radius > 0.0) || !(s.length > 0.0)) throw InputError("concave: inner radius and length must be > 0");
  if (!(s.angle_to > s.angle_from)) throw InputError("concave: the wrap angle must be > 0");
  for (double x : {s.bar_width, s.bar_depth, s.bar_gap, s.wire_thickness, s.wire_pitch})
    if (!(x > 0.0)) throw InputError("concave: bar width, depth, gap, wire thickness and pitch must be > 0");
  if (s.wire_pitch <= s.wire_thickness)
    throw InputError(fmt::format("concave: wire_pitch ({:g} m) must exceed wire_thickness ({:g} m)", s.wire_pitch, s.wire_thickness));
  ConcaveGrateLayout l;
  const double arc = s.inner_radius * (s.angle_to - s.angle_from);
  // n bars over the arc, first and last centred on its ends: gap = (arc - (n - 1) w) / (n - 1) ... with n - 1 gaps between
  // centres spaced arc / (n - 1): gap = arc / (n - 1) - w >= bar_gap.
  l.bars = static_cast<int>(std::floor(arc / (s.bar_width + s.bar_gap))) + 1;
  if (l.bars < 2)
    throw InputError(fmt::format("concave: the {:g} m arc holds fewer than two bars of {:g} m with {:g} m gaps", arc, s.bar_width, s.bar_gap));
  l.bar_gap = arc / (l.bars - 1) - s.bar_width;
  l.wires = static_cast<int>(std::floor(s.length / s.wire_pitch)) + 1;
  if (l.wires < 2) l.wires = 2;
  l.wire_gap = s.length / (l.wires - 1) - s.wire_thickness;
  return l;
}

TriangleMesh make_concave_grate(const ConcaveGrateSpec& s) {
  check_frame(s.frame, "concave");
  const ConcaveGrateLayout l = concave_grate_layout(s);
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  const Vec3 axis = s.frame.col(2);
  const double r_mid = s.inner_radius + 0.5 * s.bar_depth;
  const double span = s.angle_to - s.angle_from;
  for (int b = 0; b < l.bars; ++b) {
    const double a = s.angle_from + span * b / (l.bars - 1);
    Eigen::Matrix3d o;
    o.col(0) = radial(s.frame, a);
    o.col(2) = axis;
    o.col(1) = axis.cross(o.col(0));
    append_box(s.base + r_mid * o.col(0) + 0.5 * s.length * axis, Vec3(s.bar_depth, s.bar_width, s.length), o, v, t);
  }
  for (int w = 0; w < l.wires; ++w) {
    // Wires at the two ends sit inside the grate's length.
    const double z = std::clamp(s.length * w / (l.wires - 1), 0.5 * s.wire_thickness, s.length - 0.5 * s.wire_thickness);
    for (int k = 0; k < s.wire_segments; ++k) {
      const double a = s.angle_from + span * (k + 0.5) / s.wire_segments;
      const double chord = 2.0 * (s.inner_radius + s.bar_depth) * std::sin(0.5 * span / s.wire_segments);
      Eigen::Matrix3d o;
      o.col(0) = radial(s.frame, a);
      o.col(2) = axis;
      o.col(1) = axis.cross(o.col(0));
      append_box(s.base + r_mid * o.col(0) + z * axis, Vec3(s.bar_depth, chord, s.wire_thickness), o, v, t);
    }
  }
  return TriangleMesh(s.name, std::move(v), std::move(t), s.material);
}

}  // namespace flail::geometry
