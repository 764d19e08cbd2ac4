#include "flail/geometry/primitives.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "flail/core/error.hpp"

namespace flail::geometry {

namespace {

void require(bool ok, std::string_view generator, std::string_view message) {
  if (!ok) throw InputError(fmt::format("{}: {}", generator, message));
}

void require_positive(double value, std::string_view generator, std::string_view parameter) {
  require(value > 0.0 && std::isfinite(value), generator, fmt::format("{} must be positive and finite, got {}", parameter, value));
}

Vec3 unit(const Vec3& v, std::string_view generator, std::string_view parameter) {
  const double n = v.norm();
  require(n > 0.0 && std::isfinite(n), generator, fmt::format("{} must be a non-zero vector", parameter));
  return v / n;
}

TriangleMesh finish(std::string name, std::vector<Vec3> vertices, std::vector<Triangle> triangles, MaterialIndex material, NormalDirection normals) {
  TriangleMesh mesh(std::move(name), std::move(vertices), std::move(triangles), material);
  return normals == NormalDirection::inward ? flipped(mesh) : mesh;
}

// A ring of a surface of revolution: axial position z and radius r (r = 0: one apex vertex).
struct Ring {
  double z = 0.0;
  double radius = 0.0;
};

// Surface of revolution through the rings, outward normals, optional caps on the first and
// last ring. Angles theta_i = 2 pi i / segments from frame column 0 towards column 1.
void revolve(const Vec3& base, const Eigen::Matrix3d& frame, const std::vector<Ring>& rings, int segments, bool cap_first, bool cap_last,
             std::vector<Vec3>& vertices, std::vector<Triangle>& triangles) {
  const Vec3 e1 = frame.col(0), e2 = frame.col(1), axis = frame.col(2);
  const auto n = static_cast<std::uint32_t>(segments);
  std::vector<std::uint32_t> ring_start;
  for (const Ring& ring : rings) {
    ring_start.push_back(static_cast<std::uint32_t>(vertices.size()));
    if (ring.radius == 0.0) {
      vertices.push_back(base + ring.z * axis);
      continue;
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const double theta = 2.0 * pi * static_cast<double>(i) / static_cast<double>(n);
      vertices.push_back(base + ring.z * axis + ring.radius * (std::cos(theta) * e1 + std::sin(theta) * e2));
    }
  }
  auto at = [&](std::size_t j, std::uint32_t i) { return rings[j].radius == 0.0 ? ring_start[j] : ring_start[j] + i % n; };
  for (std::size_t j = 0; j + 1 < rings.size(); ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a0 = at(j, i), a1 = at(j, i + 1), b0 = at(j + 1, i), b1 = at(j + 1, i + 1);
      if (rings[j].radius != 0.0) triangles.push_back({a0, a1, b1});
      if (rings[j + 1].radius != 0.0) triangles.push_back({a0, b1, b0});
    }
  }
  auto cap = [&](std::size_t j, bool outward_is_plus_axis) {
    if (rings[j].radius == 0.0) return;
    const auto centre = static_cast<std::uint32_t>(vertices.size());
    vertices.push_back(base + rings[j].z * axis);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (outward_is_plus_axis)
        triangles.push_back({centre, at(j, i), at(j, i + 1)});
      else
        triangles.push_back({centre, at(j, i + 1), at(j, i)});
    }
  };
  if (cap_first) cap(0, false);
  if (cap_last) cap(rings.size() - 1, true);
}

}  // namespace

void append_box(const Vec3& centre, const Vec3& size, const Eigen::Matrix3d& orientation, std::vector<Vec3>& vertices,
                std::vector<Triangle>& triangles) {
  const auto first = static_cast<std::uint32_t>(vertices.size());
  // Corner index = ix + 2 iy + 4 iz.
  for (int iz = 0; iz < 2; ++iz) {
    for (int iy = 0; iy < 2; ++iy) {
      for (int ix = 0; ix < 2; ++ix) {
        const Vec3 local(size.x() * (ix - 0.5), size.y() * (iy - 0.5), size.z() * (iz - 0.5));
        vertices.push_back(centre + orientation * local);
      }
    }
  }
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      // The face's four corners in cyclic order in the (b, c) plane.
      std::array<std::uint32_t, 4> q{};
      const int cycle[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int m = 0; m < 4; ++m) {
        int bits[3];
        bits[a] = side;
        bits[b] = cycle[m][0];
        bits[c] = cycle[m][1];
        q[static_cast<std::size_t>(m)] = first + static_cast<std::uint32_t>(bits[0] + 2 * bits[1] + 4 * bits[2]);
      }
      // (b, c, a) is a cyclic permutation of (x, y, z): the cycle runs counter-clockwise about
      // +a, so it faces outward on the upper side and must be reversed on the lower side.
      if (side == 1) {
        triangles.push_back({q[0], q[1], q[2]});
        triangles.push_back({q[0], q[2], q[3]});
      } else {
        triangles.push_back({q[0], q[2], q[1]});
        triangles.push_back({q[0], q[3], q[2]});
      }
    }
  }
}

Eigen::Matrix3d frame_around_axis(const Vec3& axis) {
  const Vec3 a = axis.normalized();
  // The coordinate axis least aligned with a, projected into a's normal plane.
  int least = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(a[i]) < std::abs(a[least])) least = i;
  }
  const Vec3 helper = Vec3::Unit(least);
  const Vec3 e1 = (helper - helper.dot(a) * a).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = e1;
  frame.col(1) = a.cross(e1);
  frame.col(2) = a;
  return frame;
}

TriangleMesh make_plate(const PlateSpec& spec) {
  constexpr std::string_view g = "plate";
  require_positive(spec.length, g, "length");
  require_positive(spec.width, g, "width");
  const Vec3 n = unit(spec.normal, g, "normal");
  const Vec3 u = unit(spec.length_direction - spec.length_direction.dot(n) * n, g, "length_direction (not parallel to the normal)");
  const Vec3 w = n.cross(u);
  const Vec3 hu = 0.5 * spec.length * u, hw = 0.5 * spec.width * w;
  std::vector<Vec3> vertices{spec.centre - hu - hw, spec.centre + hu - hw, spec.centre + hu + hw, spec.centre - hu + hw};
  std::vector<Triangle> triangles{{0, 1, 2}, {0, 2, 3}};
  return TriangleMesh(spec.name, std::move(vertices), std::move(triangles), spec.material);
}

TriangleMesh make_box(const BoxSpec& spec) {
  constexpr std::string_view g = "box";
  for (int a = 0; a < 3; ++a) require_positive(spec.size[a], g, fmt::format("size[{}]", a));
  const Eigen::Matrix3d r = spec.orientation;
  require((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 && r.determinant() > 0.0, g, "orientation must be a rotation matrix");
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  append_box(spec.centre, spec.size, r, vertices, triangles);
  return finish(spec.name, std::move(vertices), std::move(triangles), spec.material, spec.normals);
}

TriangleMesh make_cylinder(const CylinderSpec& spec) {
  constexpr std::string_view g = "cylinder";
  require_positive(spec.radius, g, "radius");
  require_positive(spec.length, g, "length");
  require(spec.segments >= 3, g, fmt::format("segments must be at least 3, got {}", spec.segments));
  require(spec.axial_segments >= 1, g, fmt::format("axial_segments must be at least 1, got {}", spec.axial_segments));
  const Eigen::Matrix3d frame = frame_around_axis(unit(spec.axis, g, "axis"));
  std::vector<Ring> rings;
  for (int j = 0; j <= spec.axial_segments; ++j) {
    rings.push_back({spec.length * j / spec.axial_segments, spec.radius});
  }
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  revolve(spec.base_centre, frame, rings, spec.segments, spec.closed, spec.closed, vertices, triangles);
  return finish(spec.name, std::move(vertices), std::move(triangles), spec.material, spec.normals);
}

TriangleMesh make_cone(const ConeSpec& spec) {
  constexpr std::string_view g = "cone";
  require(spec.base_radius >= 0.0 && spec.top_radius >= 0.0 && std::isfinite(spec.base_radius) && std::isfinite(spec.top_radius), g,
          "radii must be finite and >= 0");
  require(spec.base_radius > 0.0 || spec.top_radius > 0.0, g, "base_radius and top_radius cannot both be 0");
  require_positive(spec.height, g, "height");
  require(spec.segments >= 3, g, fmt::format("segments must be at least 3, got {}", spec.segments));
  const Eigen::Matrix3d frame = frame_around_axis(unit(spec.axis, g, "axis"));
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  revolve(spec.base_centre, frame, {{0.0, spec.base_radius}, {spec.height, spec.top_radius}}, spec.segments, spec.close_base, spec.close_top,
          vertices, triangles);
  return finish(spec.name, std::move(vertices), std::move(triangles), spec.material, spec.normals);
}

TriangleMesh make_threshing_drum(const ThreshingDrumSpec& spec) {
  constexpr std::string_view g = "threshing drum";
  require_positive(spec.radius, g, "radius");
  require_positive(spec.length, g, "length");
  require(spec.segments >= 3, g, fmt::format("segments must be at least 3, got {}", spec.segments));
  require(spec.axial_segments >= 1, g, "axial_segments must be at least 1");
  require(spec.tooth_columns >= 0 && spec.teeth_per_column >= 0, g, "tooth counts must be >= 0");
  const bool has_teeth = spec.tooth_columns > 0 && spec.teeth_per_column > 0;
  if (has_teeth) {
    require_positive(spec.tooth_height, g, "tooth_height");
    require_positive(spec.tooth_width, g, "tooth_width");
    require_positive(spec.tooth_thickness, g, "tooth_thickness");
    require(spec.tooth_root_depth >= 0.0, g, "tooth_root_depth must be >= 0");
    require(spec.tooth_column_stagger >= 0.0, g, "tooth_column_stagger must be >= 0");
    require(spec.teeth_per_column == 1 || spec.tooth_axial_spacing > spec.tooth_width, g,
            fmt::format("tooth_axial_spacing ({} m) must exceed tooth_width ({} m)", spec.tooth_axial_spacing, spec.tooth_width));
  }
  const Vec3 axis = unit(spec.axis, g, "axis");
  const Eigen::Matrix3d frame = frame_around_axis(axis);

  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  std::vector<Ring> rings;
  for (int j = 0; j <= spec.axial_segments; ++j) rings.push_back({spec.length * j / spec.axial_segments, spec.radius});
  revolve(spec.base_centre, frame, rings, spec.segments, spec.closed_ends, spec.closed_ends, vertices, triangles);
  if (!has_teeth) return TriangleMesh(spec.name, std::move(vertices), std::move(triangles), spec.material);

  // Axial shift of each column, (c stagger) mod spacing, and the pattern's extent.
  const double spacing = spec.teeth_per_column > 1 ? spec.tooth_axial_spacing : 0.0;
  std::vector<double> shift(static_cast<std::size_t>(spec.tooth_columns), 0.0);
  double max_shift = 0.0;
  for (int c = 0; c < spec.tooth_columns; ++c) {
    const double s = c * spec.tooth_column_stagger;
    shift[static_cast<std::size_t>(c)] = spacing > 0.0 ? std::fmod(s, spacing) : s;
    max_shift = std::max(max_shift, shift[static_cast<std::size_t>(c)]);
  }
  const double pattern = (spec.teeth_per_column - 1) * spacing + max_shift;  // first to last centre
  const double first = std::isnan(spec.first_tooth_position) ? 0.5 * (spec.length - pattern) : spec.first_tooth_position;
  require(first - 0.5 * spec.tooth_width >= 0.0 && first + pattern + 0.5 * spec.tooth_width <= spec.length, g,
          fmt::format("the teeth ({} m from the first to the last centre, {} m wide) do not fit on the {} m "
                      "drum starting at {} m",
                      pattern, spec.tooth_width, spec.length, first));

  // Radial extent: root below the flat facets (their mid-line is at R cos(pi/segments)), tip at
  // R + tooth_height.
  const double r_root = spec.radius * std::cos(pi / spec.segments) - spec.tooth_root_depth;
  const double r_tip = spec.radius + spec.tooth_height;
  require(r_root > 0.0, g, "tooth_root_depth reaches the axis");
  const Vec3 size(r_tip - r_root, spec.tooth_thickness, spec.tooth_width);
  for (int c = 0; c < spec.tooth_columns; ++c) {
    const double angle = spec.phase + 2.0 * pi * c / spec.tooth_columns;
    const Vec3 radial = std::cos(angle) * frame.col(0) + std::sin(angle) * frame.col(1);
    Eigen::Matrix3d orientation;
    orientation.col(0) = radial;
    orientation.col(1) = axis.cross(radial);  // tangential
    orientation.col(2) = axis;
    for (int k = 0; k < spec.teeth_per_column; ++k) {
      const double z = first + k * spacing + shift[static_cast<std::size_t>(c)];
      const Vec3 centre = spec.base_centre + z * axis + 0.5 * (r_root + r_tip) * radial;
      append_box(centre, size, orientation, vertices, triangles);
    }
  }
  return TriangleMesh(spec.name, std::move(vertices), std::move(triangles), spec.material);
}

}  // namespace flail::geometry
