// TriangleMesh: derived data (normals, areas, adjacency, edge shapes), validation, report,
// welding and rigid transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "flail/core/error.hpp"
#include "flail/geometry/mesh.hpp"
#include "flail/geometry/primitives.hpp"

using namespace flail;
using namespace flail::geometry;

namespace {

int count_shapes(const TriangleMesh& m, EdgeShape shape) {
  int n = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) n += m.edge_shape(t, k) == shape ? 1 : 0;
  }
  return n;
}

// A mesh with every triangle's corners stored separately, as STL stores them.
TriangleMesh unwelded(const TriangleMesh& m, double noise) {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto first = static_cast<std::uint32_t>(vertices.size());
    for (int k = 0; k < 3; ++k) {
      vertices.push_back(m.corner(t, k) + Vec3::Constant(noise * ((k + static_cast<int>(t)) % 2 ? 1 : -1)));
    }
    triangles.push_back({first, first + 1, first + 2});
  }
  return TriangleMesh(m.name(), vertices, triangles);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST(Mesh, BoxDerivedDataAndReport) {
  const Vec3 size(0.3, 0.2, 0.1);
  const TriangleMesh box = make_box({.centre = Vec3(1, 2, 3), .size = size});
  ASSERT_EQ(box.triangle_count(), 12u);
  double area = 0.0;
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    const Vec3 centroid = (box.corner(t, 0) + box.corner(t, 1) + box.corner(t, 2)) / 3.0;
    EXPECT_GT(box.normal(t).dot(centroid - Vec3(1, 2, 3)), 0.0) << "outward normal, triangle " << t;
    EXPECT_NEAR(box.normal(t).norm(), 1.0, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NE(box.neighbour(t, k), no_neighbour);
    area += box.area(t);
  }
  EXPECT_NEAR(area, 2 * (0.3 * 0.2 + 0.2 * 0.1 + 0.1 * 0.3), 1e-15);
  // 6 face diagonals (12 half-edges) are flat, the 12 box edges (24 half-edges) convex.
  EXPECT_EQ(count_shapes(box, EdgeShape::flat), 12);
  EXPECT_EQ(count_shapes(box, EdgeShape::convex), 24);

  const MeshReport r = validate(box, "box");
  EXPECT_TRUE(r.watertight);
  EXPECT_EQ(r.boundary_edge_count, 0u);
  EXPECT_EQ(r.vertex_count, 8u);
  ASSERT_TRUE(r.enclosed_volume.has_value());
  EXPECT_NEAR(*r.enclosed_volume, 0.3 * 0.2 * 0.1, 1e-15);
  EXPECT_NEAR((r.bounds.lower - Vec3(0.85, 1.9, 2.95)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.bounds.upper - Vec3(1.15, 2.1, 3.05)).norm(), 0.0, 1e-15);
}

TEST(Mesh, ContainerBoxHasConcaveEdgesAndNegativeVolume) {
  const TriangleMesh box = make_box({.size = Vec3(1, 1, 1), .normals = NormalDirection::inward});
  EXPECT_EQ(count_shapes(box, EdgeShape::concave), 24);
  EXPECT_EQ(count_shapes(box, EdgeShape::flat), 12);
  const MeshReport r = describe(box);
  ASSERT_TRUE(r.enclosed_volume.has_value());
  EXPECT_NEAR(*r.enclosed_volume, -1.0, 1e-15);
}

TEST(Mesh, OpenPlateIsReportedNotRefused) {
  const TriangleMesh plate = make_plate({.length = 2.0, .width = 1.0});
  const MeshReport r = validate(plate, "plate");
  EXPECT_FALSE(r.watertight);
  EXPECT_EQ(r.boundary_edge_count, 4u);
  EXPECT_FALSE(r.enclosed_volume.has_value());
  EXPECT_NEAR(r.surface_area, 2.0, 1e-15);
  EXPECT_EQ(count_shapes(plate, EdgeShape::flat), 2);  // the diagonal, seen from both sides
  EXPECT_EQ(count_shapes(plate, EdgeShape::boundary), 4);
}

TEST(Mesh, EdgeShapeFollowsTheDihedralAngleWithTolerance) {
  // Two triangles sharing the edge (0,0,0)-(0,1,0); the second bent by angle a about it.
  auto hinge = [](double a) {
    std::vector<Vec3> v{{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {std::cos(a), 0, std::sin(a)}};
    // Triangle 0 (0, 1, 2): normal +z. Triangle 1 (1, 0, 3): normal +z for a = 0. Edge 0 of
    // both is the shared edge.
    return TriangleMesh("hinge", v, {{0, 1, 2}, {1, 0, 3}});
  };
  EXPECT_NEAR(hinge(0.0).normal(0).z(), 1.0, 1e-15);
  EXPECT_NEAR(hinge(0.0).normal(1).z(), 1.0, 1e-15);
  EXPECT_EQ(hinge(0.0).edge_shape(0, 0), EdgeShape::flat);
  EXPECT_EQ(hinge(0.5 * default_flat_edge_tolerance).edge_shape(0, 0), EdgeShape::flat);
  EXPECT_EQ(hinge(3 * default_flat_edge_tolerance).edge_shape(0, 0), EdgeShape::concave);  // folds up
  EXPECT_EQ(hinge(-3 * default_flat_edge_tolerance).edge_shape(0, 0), EdgeShape::convex);  // folds down
  EXPECT_EQ(hinge(-0.3).edge_shape(1, 0), EdgeShape::convex);  // same seen from the other side
  EXPECT_EQ(hinge(0.3).edge_shape(1, 0), EdgeShape::concave);
  EXPECT_EQ(hinge(0.0).neighbour(0, 0), 1u);
  EXPECT_EQ(hinge(0.0).neighbour(1, 0), 0u);
  EXPECT_EQ(hinge(0.0).edge_shape(0, 1), EdgeShape::boundary);
}

TEST(Mesh, ValidateRefusesEmptyNanAndDegenerateNamingSourceAndFacet) {
  EXPECT_NE(message_of([] { validate(TriangleMesh(), "empty.stl"); }).find("empty.stl"), std::string::npos);
  EXPECT_THROW(validate(TriangleMesh(), "x"), InputError);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const TriangleMesh with_nan("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 1}}, {{0, 1, 2}, {0, 1, 3}});
  const std::string m1 = message_of([&] { validate(with_nan, "part.stl"); });
  EXPECT_NE(m1.find("part.stl"), std::string::npos) << m1;
  EXPECT_NE(m1.find("facet 1"), std::string::npos) << m1;
  EXPECT_NE(m1.find("NaN"), std::string::npos) << m1;

  const TriangleMesh collinear("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}});
  const std::string m2 = message_of([&] { validate(collinear, "part.stl"); });
  EXPECT_NE(m2.find("facet 2"), std::string::npos) << m2;
  EXPECT_NE(m2.find("zero-area"), std::string::npos) << m2;

  const TriangleMesh repeated("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 1, 1}});
  EXPECT_NE(message_of([&] { validate(repeated, "r"); }).find("facet 1"), std::string::npos);
  const TriangleMesh out_of_range("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}});
  EXPECT_NE(message_of([&] { validate(out_of_range, "r"); }).find("facet 0"), std::string::npos);
}

TEST(Mesh, MergeVerticesRecoversAdjacency) {
  const TriangleMesh box = make_box({.size = Vec3(0.5, 0.4, 0.3)});
  const TriangleMesh soup = unwelded(box, 0.0);
  EXPECT_EQ(soup.vertex_count(), 36u);
  EXPECT_FALSE(describe(soup).watertight);
  EXPECT_EQ(describe(soup).boundary_edge_count, 36u);

  const TriangleMesh exact = merge_vertices(soup, 0.0);
  EXPECT_EQ(exact.vertex_count(), 8u);
  EXPECT_TRUE(describe(exact).watertight);

  // Rounding-level noise: exact welding fails, a tolerance welds.
  const TriangleMesh noisy = unwelded(box, 1e-12);
  EXPECT_GT(merge_vertices(noisy, 0.0).vertex_count(), 8u);
  const TriangleMesh welded = merge_vertices(noisy, 1e-9);
  EXPECT_EQ(welded.vertex_count(), 8u);
  EXPECT_TRUE(describe(welded).watertight);
  EXPECT_EQ(count_shapes(welded, EdgeShape::convex), 24);
  // Triangles keep their order and corner order.
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR((welded.corner(t, k) - box.corner(t, k)).norm(), 0.0, 1e-11);
  }
}

TEST(Mesh, RigidTransformMovesVerticesAndRotatesNormals) {
  const TriangleMesh box = make_box({.size = Vec3(0.5, 0.4, 0.3)});
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 translation(0.1, -0.2, 0.3);
  const TriangleMesh moved = transformed(box, rotation, translation);
  // Rebuilt from the moved vertices: the carried normals must match recomputed ones.
  const TriangleMesh rebuilt("r", moved.vertices(), moved.triangles());
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    EXPECT_NEAR((moved.normal(t) - rotation * box.normal(t)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((moved.normal(t) - rebuilt.normal(t)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((moved.corner(t, 0) - (rotation * box.corner(t, 0) + translation)).norm(), 0.0, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(moved.edge_shape(t, k), box.edge_shape(t, k));
  }
  EXPECT_NEAR(*describe(moved).enclosed_volume, 0.5 * 0.4 * 0.3, 1e-14);
  const BoundingBox b = bounding_box(transformed(box, Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0))));
  EXPECT_NEAR(b.lower.x(), 0.75, 1e-15);
  EXPECT_NEAR(scaled(box, 1e-3).area(0), box.area(0) * 1e-6, 1e-18);
}

TEST(Mesh, TrianglesAtVertexAreListedOnce) {
  const TriangleMesh box = make_box({});
  std::size_t total = 0;
  for (std::size_t v = 0; v < box.vertex_count(); ++v) {
    const auto fan = box.triangles_at_vertex(v);
    total += fan.size();
    for (std::uint32_t t : fan) {
      const Triangle& tri = box.triangle(t);
      EXPECT_TRUE(tri[0] == v || tri[1] == v || tri[2] == v);
    }
    EXPECT_TRUE(std::is_sorted(fan.begin(), fan.end()));
  }
  EXPECT_EQ(total, 36u);
}
