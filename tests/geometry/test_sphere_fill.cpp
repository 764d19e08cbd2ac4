// Shapes from CAD: inside test, exact moments and sections, solid fills (cvt, axis) of STL
// solids and shell fills of open STL surfaces, with the tolerances of docs/cad-fill.md.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/sphere_fill.hpp"
#include "flail/geometry/stl.hpp"

using namespace flail;
using namespace flail::geometry;
namespace fs = std::filesystem;

namespace {

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "flail_sphere_fill";
  fs::create_directories(dir);
  return dir / name;
}

// UV sphere (or its upper half, z >= 0, open) of radius r about c, outward normals.
TriangleMesh uv_sphere(double r, const Vec3& c, int rings, int segments, bool upper_half = false) {
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  const int ring_end = upper_half ? rings / 2 : rings;
  v.push_back(c + Vec3(0, 0, r));
  for (int i = 1; i <= ring_end; ++i) {
    if (!upper_half && i == rings) break;
    const double th = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * pi * j / segments;
      v.push_back(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  auto at = [&](int ring, int j) { return static_cast<std::uint32_t>(1 + (ring - 1) * segments + j % segments); };
  const int last_ring = upper_half ? ring_end : rings - 1;
  for (int j = 0; j < segments; ++j) {
    t.push_back({0, at(1, j), at(1, j + 1)});
    for (int i = 1; i < last_ring; ++i) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  if (!upper_half) {
    v.push_back(c - Vec3(0, 0, r));
    const auto s = static_cast<std::uint32_t>(v.size() - 1);
    for (int j = 0; j < segments; ++j) t.push_back({s, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  return TriangleMesh("sphere", std::move(v), std::move(t));
}

// Through an STL file in mm, as a CAD export would come.
TriangleMesh via_stl(const TriangleMesh& mesh, const std::string& name) {
  const fs::path file = temp_file(name);
  write_stl(mesh, file, StlFormat::binary, 0.001);
  StlReadOptions options;
  options.unit_scale = 0.001;
  return read_stl(file, options);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TriangleMesh box_mesh(const Vec3& size, NormalDirection normals = NormalDirection::outward) {
  BoxSpec b;
  b.centre = Vec3(0.001, -0.002, 0.003);
  b.size = size;
  b.normals = normals;
  return make_box(b);
}

}  // namespace

TEST(InsideTest, BoxIncludingRaysThroughEdgesAndVertices) {
  const Vec3 size(0.02, 0.01, 0.008);
  for (const auto normals : {NormalDirection::outward, NormalDirection::inward}) {
    const TriangleMesh box = box_mesh(size, normals);
    const InsideTest inside(box);
    const Vec3 c(0.001, -0.002, 0.003);
    // The centre's vertical ray runs through the diagonal edges of the top and bottom faces.
    EXPECT_TRUE(inside.inside(c));
    EXPECT_EQ(std::abs(inside.winding_number(c)), 1);
    // Rays through the box's vertical edges and corners in projection.
    EXPECT_TRUE(inside.inside(c + Vec3(0.0099999, 0.0049999, 0.0)));
    EXPECT_FALSE(inside.inside(c + Vec3(0.0100001, 0.0, 0.0)));
    EXPECT_FALSE(inside.inside(c + Vec3(0.0, 0.0, 0.0041)));
    EXPECT_FALSE(inside.inside(c + Vec3(0.0, 0.0, -0.0041)));
    EXPECT_TRUE(inside.inside(c + Vec3(-0.0099, -0.0049, -0.0039)));
  }
  // A faceted ball against |p| < R, on a grid that includes the poles' vertical line.
  const TriangleMesh ball = uv_sphere(0.01, Vec3::Zero(), 24, 48);
  const InsideTest inside(ball);
  int wrong = 0, checked = 0;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      for (int k = -12; k <= 12; ++k) {
        const Vec3 p = 0.001 * Vec3(i, j, k);
        const double d = p.norm();
        if (std::abs(d - 0.01) < 0.0002) continue;  // within the faceting band
        ++checked;
        wrong += inside.inside(p) != (d < 0.01);
      }
  EXPECT_GT(checked, 10000);
  EXPECT_EQ(wrong, 0);
}

TEST(SolidMoments, BoxVolumeCentroidAndSectionAreExact) {
  const Vec3 size(0.02, 0.01, 0.008);
  const SolidMoments m = solid_moments(box_mesh(size));
  EXPECT_NEAR(m.volume, size.prod(), 1e-18);
  EXPECT_NEAR((m.centroid - Vec3(0.001, -0.002, 0.003)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.second_moment(0, 0), size.prod() * size.x() * size.x() / 12.0, 1e-20);
  const Section s = cross_section(box_mesh(size), m.centroid, Vec3::UnitX(), 0.004);
  EXPECT_NEAR(s.area, size.y() * size.z(), 1e-15);
  EXPECT_NEAR((s.centroid - (m.centroid + Vec3(0.004, 0, 0))).norm(), 0.0, 1e-15);
}

// docs/cad-fill.md, tolerances of the cvt fill: count exact; union volume within 1 % of the
// mesh volume; at least 85 % of the mesh volume covered; at most 15 % of it spilled outside.
TEST(SolidFill, SphereAndBoxStlReachCountAndVolume) {
  const TriangleMesh ball = via_stl(uv_sphere(0.01, Vec3(0.005, 0, 0), 32, 64), "ball.stl");
  const TriangleMesh box = via_stl(box_mesh(Vec3(0.02, 0.01, 0.008)), "box.stl");
  for (const auto* mesh : {&ball, &box}) {
    for (const std::size_t count : {std::size_t{30}, std::size_t{200}}) {
      SolidFillOptions o;
      o.count = count;
      const SphereFill f = fill_solid(*mesh, o);
      SCOPED_TRACE(mesh->name() + " " + std::to_string(count));
      ASSERT_EQ(f.centres.size(), count);
      EXPECT_EQ(f.radii.size(), count);
      EXPECT_NEAR(f.union_volume / f.mesh_volume, 1.0, 0.01);
      EXPECT_GT(f.volume_coverage, 0.85);
      EXPECT_LT(f.volume_outside, 0.15);
      EXPECT_GT(f.surface_coverage, 0.2);
      const InsideTest inside(*mesh);
      for (const Vec3& c : f.centres) EXPECT_TRUE(inside.inside(c));
      std::cout << fmt::format("[measured] {} N={} r={:.4f} mm union/V={:.4f} coverage={:.4f} outside={:.4f} surface={:.3f}\n", mesh->name(), count,
                               f.radii[0] * 1e3, f.union_volume / f.mesh_volume, f.volume_coverage, f.volume_outside, f.surface_coverage);
    }
  }
  // Same input, same spheres.
  SolidFillOptions o;
  o.count = 30;
  EXPECT_EQ(fill_solid(box, o).centres, fill_solid(box, o).centres);
}

TEST(SolidFill, ByRadiusChoosesTheCountForTheVolume) {
  const TriangleMesh box = box_mesh(Vec3(0.02, 0.01, 0.008));
  SolidFillOptions o;
  o.radius = 1.5e-3;
  const SphereFill f = fill_solid(box, o);
  for (double r : f.radii) EXPECT_EQ(r, 1.5e-3);
  // The count is the one whose volume-matching radius is closest to the requested one.
  EXPECT_NEAR(f.union_volume / f.mesh_volume, 1.0, 0.03);
  EXPECT_GT(f.centres.size(), 200 * 8 * 1.6 / (4.0 / 3.0 * pi * 3.375) * 0.5);
  std::cout << fmt::format("[measured] box r=1.5 mm: N={} union/V={:.4f}\n", f.centres.size(), f.union_volume / f.mesh_volume);
}

TEST(SolidFill, AxisFillFollowsTheSectionAndReachesTheEnds) {
  // Ellipsoid-like closed mesh: a ball scaled 3.4 x 1.5 x 1.15 mm (the grain of Table 1).
  TriangleMesh ball = uv_sphere(1.0, Vec3::Zero(), 48, 96);
  std::vector<Vec3> v = ball.vertices();
  for (Vec3& p : v) p = Vec3(1.15e-3 * p.x(), 1.5e-3 * p.y(), 3.4e-3 * p.z());  // long axis z
  const TriangleMesh grain("grain", v, ball.triangles());
  SolidFillOptions o;
  o.method = SolidFillMethod::axis;
  o.count = 8;
  const SphereFill f = fill_solid(grain, o);
  ASSERT_EQ(f.centres.size(), 8u);
  EXPECT_NEAR(f.centres.front().z() - f.radii.front(), -3.4e-3, 1e-12);
  EXPECT_NEAR(f.centres.back().z() + f.radii.back(), 3.4e-3, 1e-12);
  const double s = std::sqrt(1.15e-3 * 1.5e-3);
  for (std::size_t k = 0; k < 8; ++k) {
    const double z = f.centres[k].z();
    EXPECT_NEAR(f.centres[k].x(), 0.0, 1e-12);
    EXPECT_NEAR(f.radii[k], s * std::sqrt(1 - z * z / (3.4e-3 * 3.4e-3)), 0.005 * s) << k;  // faceting
  }
  EXPECT_EQ(message_of([&] {
              SolidFillOptions r;
              r.method = SolidFillMethod::axis;
              r.radius = 1e-3;
              fill_solid(grain, r, "g.stl");
            }),
            "g.stl: the axis fill takes a count, not a radius");
}

TEST(SolidFill, RefusesOpenMeshesAndMissingSizes) {
  const TriangleMesh dome = uv_sphere(0.01, Vec3::Zero(), 16, 32, true);
  SolidFillOptions o;
  o.count = 10;
  EXPECT_NE(message_of([&] { fill_solid(dome, o, "dome.stl"); }).find("dome.stl: the mesh is not closed (32 boundary"), std::string::npos);
  EXPECT_NE(message_of([&] { fill_solid(box_mesh(Vec3::Ones()), SolidFillOptions{}, "b.stl"); }).find("give a sphere count"), std::string::npos);
}

// docs/cad-fill.md, tolerances of the shell fill: count exact; measured surface coverage at
// least 75 % (nominal N pi r^2 / A = 90.7 % for the hexagonal radius; measured 80 to 85 %:
// spheres at spacing 2r touch, and rims leave half a sphere outside); closest pair >= 0.8 x 2r;
// mean nearest neighbour within 0.9 to 1.05 x 2r; every centre on the surface.
TEST(ShellFill, DomeAndPlateCoveredWithOneLayer) {
  const TriangleMesh dome = via_stl(uv_sphere(0.01, Vec3::Zero(), 64, 128, true), "dome.stl");
  PlateSpec p;
  p.length = 0.03;
  p.width = 0.02;
  const TriangleMesh plate = make_plate(p);
  for (const auto* mesh : {&dome, &plate}) {
    for (const std::size_t count : {std::size_t{50}, std::size_t{300}}) {
      ShellFillOptions o;
      o.count = count;
      o.wall = 0.5e-3;
      const SphereFill f = fill_shell(*mesh, o);
      SCOPED_TRACE(mesh->name() + " " + std::to_string(count));
      ASSERT_EQ(f.centres.size(), count);
      EXPECT_NEAR(f.nominal_coverage, pi / (2 * std::sqrt(3.0)), 1e-12);
      EXPECT_GT(f.surface_coverage, 0.75);
      EXPECT_LT(f.surface_coverage, f.nominal_coverage);
      EXPECT_GT(f.min_spacing_ratio, 0.8);
      EXPECT_GT(f.mean_spacing_ratio, 0.9);
      EXPECT_LT(f.mean_spacing_ratio, 1.05);
      std::cout << fmt::format("[measured] shell {} N={} coverage={:.4f} nominal={:.4f} min={:.3f} mean={:.3f}\n", mesh->name(), count,
                               f.surface_coverage, f.nominal_coverage, f.min_spacing_ratio, f.mean_spacing_ratio);
      if (mesh == &dome)
        for (const Vec3& c : f.centres) EXPECT_NEAR(c.norm(), 0.01, 1e-5);  // on the faceted dome
      else
        for (const Vec3& c : f.centres) EXPECT_NEAR(c.z(), 0.0, 1e-15);
    }
  }
  // Sphere diameter = wall when only the wall is given; a half-space is respected.
  ShellFillOptions o;
  o.wall = 2e-3;
  o.keep_to.push_back({Vec3::Zero(), Vec3::UnitX(), 1e-3});
  const SphereFill f = fill_shell(plate, o);
  EXPECT_EQ(f.radii.front(), 1e-3);
  EXPECT_EQ(f.centres.size(), static_cast<std::size_t>(std::llround(6e-4 / (2 * std::sqrt(3.0) * 1e-6))));
  for (const Vec3& c : f.centres) EXPECT_GE(c.x(), 1e-3);
  EXPECT_NE(message_of([&] { fill_shell(plate, ShellFillOptions{}, "p.stl"); }).find("p.stl: a shell fill needs a wall thickness"),
            std::string::npos);
}
