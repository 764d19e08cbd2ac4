// Generated meshes: counts, orientation, closure, analytic areas and volumes, drum layout.
#include <gtest/gtest.h>

#include <cmath>

#include "flail/core/error.hpp"
#include "flail/geometry/primitives.hpp"

using namespace flail;
using namespace flail::geometry;

namespace {

Vec3 centroid(const TriangleMesh& m, std::size_t t) { return (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3.0; }

// Component of p perpendicular to the axis through origin.
Vec3 radial_part(const Vec3& p, const Vec3& origin, const Vec3& axis) {
  const Vec3 d = p - origin;
  return d - d.dot(axis) * axis;
}

}  // namespace

TEST(Primitives, PlateCornersNormalAndArea) {
  const Vec3 n = Vec3(0, 1, 1).normalized();
  const TriangleMesh plate =
      make_plate({.centre = Vec3(1, 2, 3), .normal = Vec3(0, 2, 2), .length_direction = Vec3(1, 0, 0), .length = 0.4, .width = 0.3});
  ASSERT_EQ(plate.triangle_count(), 2u);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_NEAR((plate.normal(t) - n).norm(), 0.0, 1e-15);
    EXPECT_NEAR(plate.area(t), 0.5 * 0.4 * 0.3, 1e-15);
  }
  EXPECT_NEAR((plate.corner(0, 0) - (Vec3(1, 2, 3) - Vec3(0.2, 0, 0) - 0.15 * n.cross(Vec3::UnitX()))).norm(), 0.0, 1e-15);
  EXPECT_THROW(make_plate({.normal = Vec3(1, 0, 0), .length_direction = Vec3(2, 0, 0)}), InputError);
  EXPECT_THROW(make_plate({.length = -1.0}), InputError);
}

TEST(Primitives, RotatedBoxIsClosedWithOutwardNormals) {
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  const TriangleMesh box = make_box({.centre = Vec3(0.1, 0, 0), .size = Vec3(0.3, 0.2, 0.1), .orientation = rotation});
  const MeshReport r = validate(box, "box");
  EXPECT_TRUE(r.watertight);
  EXPECT_NEAR(*r.enclosed_volume, 0.006, 1e-16);
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    EXPECT_GT(box.normal(t).dot(centroid(box, t) - Vec3(0.1, 0, 0)), 0.0);
  }
  EXPECT_THROW(make_box({.orientation = 2.0 * Eigen::Matrix3d::Identity()}), InputError);
}

TEST(Primitives, ClosedCylinderVolumeAreaAndOutwardNormals) {
  const int n = 40;
  const double radius = 0.15, length = 0.5;
  const Vec3 base(0.1, 0.2, 0.3), axis = Vec3(1, -1, 2).normalized();
  const TriangleMesh cyl =
      make_cylinder({.base_centre = base, .axis = axis, .radius = radius, .length = length, .segments = n, .axial_segments = 3, .closed = true});
  EXPECT_EQ(cyl.triangle_count(), static_cast<std::size_t>(2 * n * 3 + 2 * n));
  const MeshReport r = validate(cyl, "cylinder");
  EXPECT_TRUE(r.watertight);
  // Inscribed polygon: area n/2 R^2 sin(2 pi/n); side area n 2 R sin(pi/n) L.
  const double polygon = 0.5 * n * radius * radius * std::sin(2 * pi / n);
  EXPECT_NEAR(*r.enclosed_volume, polygon * length, 1e-14);
  EXPECT_NEAR(r.surface_area, 2 * polygon + n * 2 * radius * std::sin(pi / n) * length, 1e-14);
  for (std::size_t t = 0; t < cyl.triangle_count(); ++t) {
    const Vec3 c = centroid(cyl, t);
    const double along = (c - base).dot(axis);
    if (along > 1e-9 && along < length - 1e-9) {
      EXPECT_GT(cyl.normal(t).dot(radial_part(c, base, axis)), 0.0) << "side faces outward";
    }
  }
}

TEST(Primitives, OpenInwardCylinderIsATube) {
  const int n = 24;
  const TriangleMesh tube = make_cylinder({.radius = 0.1, .length = 0.3, .segments = n, .normals = NormalDirection::inward});
  const MeshReport r = describe(tube);
  EXPECT_FALSE(r.watertight);
  EXPECT_EQ(r.boundary_edge_count, static_cast<std::size_t>(2 * n));
  for (std::size_t t = 0; t < tube.triangle_count(); ++t) {
    EXPECT_LT(tube.normal(t).dot(radial_part(centroid(tube, t), Vec3::Zero(), Vec3::UnitZ())), 0.0);
    for (int k = 0; k < 3; ++k) {
      if (tube.neighbour(t, k) != no_neighbour) {
        EXPECT_NE(tube.edge_shape(t, k), EdgeShape::convex);
      }
    }
  }
}

TEST(Primitives, ConesAndFunnels) {
  const int n = 36;
  const double r0 = 0.1, r1 = 0.04, h = 0.25;
  const TriangleMesh frustum = make_cone({.base_radius = r0, .top_radius = r1, .height = h, .segments = n, .close_base = true, .close_top = true});
  const MeshReport rf = validate(frustum, "frustum");
  EXPECT_TRUE(rf.watertight);
  const double k = 0.5 * n * std::sin(2 * pi / n);  // polygon area = k r^2
  EXPECT_NEAR(*rf.enclosed_volume, h / 3 * (k * r0 * r0 + k * r1 * r1 + k * r0 * r1), 1e-14);

  const TriangleMesh cone = make_cone({.base_radius = r0, .top_radius = 0.0, .height = h, .segments = n, .close_base = true});
  const MeshReport rc = validate(cone, "cone");
  EXPECT_TRUE(rc.watertight);
  EXPECT_EQ(cone.triangle_count(), static_cast<std::size_t>(2 * n));
  EXPECT_NEAR(*rc.enclosed_volume, h / 3 * k * r0 * r0, 1e-14);

  // A funnel: open, outlet (small radius) at the bottom, normals towards the axis.
  const TriangleMesh funnel = make_cone({.base_radius = 0.02, .top_radius = 0.2, .height = 0.3, .segments = n, .normals = NormalDirection::inward});
  EXPECT_FALSE(describe(funnel).watertight);
  for (std::size_t t = 0; t < funnel.triangle_count(); ++t) {
    EXPECT_LT(funnel.normal(t).dot(radial_part(centroid(funnel, t), Vec3::Zero(), Vec3::UnitZ())), 0.0);
    EXPECT_GT(funnel.normal(t).z(), 0.0) << "a funnel's inside faces up";
  }
  EXPECT_THROW(make_cone({.base_radius = 0.0, .top_radius = 0.0}), InputError);
}

TEST(Primitives, ThreshingDrumLayout) {
  ThreshingDrumSpec spec;
  spec.base_centre = Vec3(0.0, 0.1, 0.2);
  spec.axis = Vec3(0, 0, 1);
  spec.radius = 0.2;
  spec.length = 0.6;
  spec.segments = 48;
  spec.tooth_columns = 4;
  spec.teeth_per_column = 5;
  spec.tooth_axial_spacing = 0.1;
  spec.tooth_column_stagger = 0.05;  // interleaved columns
  spec.tooth_height = 0.05;
  spec.tooth_width = 0.02;
  spec.tooth_thickness = 0.008;
  const TriangleMesh drum = make_threshing_drum(spec);
  const std::size_t drum_triangles = 2 * 48 + 2 * 48;
  const std::size_t teeth = 4 * 5;
  ASSERT_EQ(drum.triangle_count(), drum_triangles + 12 * teeth);
  const MeshReport r = validate(drum, "drum");
  EXPECT_TRUE(r.watertight) << "drum and teeth are closed surfaces";
  EXPECT_EQ(r.non_manifold_edge_count, 0u);

  // Teeth vertices follow the drum's 2 * 48 ring vertices and 2 cap centres, 8 per tooth.
  const std::size_t first_tooth_vertex = 2 * 48 + 2;
  ASSERT_EQ(drum.vertex_count(), first_tooth_vertex + 8 * teeth);
  const Eigen::Matrix3d frame = frame_around_axis(spec.axis);
  const double pattern = 4 * 0.1 + 0.05;  // first to last centre along the axis
  const double first = 0.5 * (0.6 - pattern);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 5; ++k) {
      const std::size_t v0 = first_tooth_vertex + 8 * static_cast<std::size_t>(5 * c + k);
      Vec3 centre = Vec3::Zero();
      double r_min = 1e9, r_max = 0.0;
      for (std::size_t v = v0; v < v0 + 8; ++v) {
        const Vec3& p = drum.vertices()[v];
        centre += p / 8.0;
        const Vec3 radial = radial_part(p, spec.base_centre, spec.axis);
        r_min = std::min(r_min, radial.dot(radial_part(p, spec.base_centre, spec.axis).normalized()));
        r_max = std::max(r_max, radial.norm());
      }
      const double z = (centre - spec.base_centre).dot(spec.axis);
      EXPECT_NEAR(z, first + k * 0.1 + (c % 2) * 0.05, 1e-12) << "column " << c << " tooth " << k;
      const Vec3 radial = radial_part(centre, spec.base_centre, spec.axis);
      const double angle = std::atan2(radial.dot(frame.col(1)), radial.dot(frame.col(0)));
      EXPECT_NEAR(std::remainder(angle - c * pi / 2, 2 * pi), 0.0, 1e-12);
      // Tip corners at sqrt((R + h)^2 + (t/2)^2); root below the flat facets.
      EXPECT_NEAR(r_max, std::hypot(0.25, 0.004), 1e-12);
      EXPECT_LT(r_min, 0.2 * std::cos(pi / 48));
    }
  }
  spec.teeth_per_column = 7;  // 0.65 m of teeth on a 0.6 m drum
  EXPECT_THROW(make_threshing_drum(spec), InputError);
  spec.teeth_per_column = 5;
  spec.tooth_axial_spacing = 0.01;  // narrower than a tooth
  EXPECT_THROW(make_threshing_drum(spec), InputError);
}

TEST(Primitives, DefaultDrumBuilds) {
  const TriangleMesh drum = make_threshing_drum({});
  const MeshReport r = validate(drum, "default drum");
  EXPECT_TRUE(r.watertight);
  EXPECT_EQ(drum.triangle_count(), 4u * 96u + 12u * 6u * 8u);
  EXPECT_NEAR(r.bounds.size().x(), 0.8, 1e-12);  // axis along x
}
