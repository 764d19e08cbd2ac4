// Sphere-triangle contact: Ericson's closest point against brute force, and the filter that
// counts a flat or convex region once while keeping the several contacts of concave corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "flail/core/rng.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/triangle_contact.hpp"

using namespace flail;
using namespace flail::geometry;

namespace {

std::vector<std::uint32_t> all_triangles(const TriangleMesh& m) {
  std::vector<std::uint32_t> ids(m.triangle_count());
  std::iota(ids.begin(), ids.end(), 0u);
  return ids;
}

// Raw (unfiltered) contacts: what a naive per-triangle loop would apply.
std::size_t raw_contact_count(const TriangleMesh& m, const Vec3& x, double r) {
  std::size_t n = 0;
  TriangleContact c;
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) n += sphere_triangle_contact(m, t, x, r, c) ? 1 : 0;
  return n;
}

// A flat square [-h, h]^2 at z = 0 tessellated into cells x cells squares, each cut along a
// diagonal into two triangles; normals +z.
TriangleMesh tessellated_square(double h, int cells) {
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  const auto n = static_cast<std::uint32_t>(cells + 1);
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) v.emplace_back(-h + 2 * h * i / cells, -h + 2 * h * j / cells, 0.0);
  }
  for (std::uint32_t j = 0; j + 1 < n; ++j) {
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
      const std::uint32_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      if ((i + j) % 2 == 0) {
        t.push_back({a, b, c});
        t.push_back({a, c, d});
      } else {  // alternate the diagonal so vertices have fans of 4 and 8 triangles
        t.push_back({a, b, d});
        t.push_back({b, c, d});
      }
    }
  }
  return TriangleMesh("square", v, t);
}

}  // namespace

TEST(ClosestPoint, MatchesBruteForceSamplingOnRandomTriangles) {
  Rng rng(20240611);
  constexpr int samples = 120;  // barycentric grid resolution
  for (int trial = 0; trial < 300; ++trial) {
    Vec3 a(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Vec3 b(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Vec3 c(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (trial % 10 == 0) c = a + 0.999 * (b - a) + Vec3(0, 0, 0.01);  // sliver
    const Vec3 p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const ClosestPoint q = closest_point_on_triangle(p, a, b, c);
    const double d = (p - q.point).norm();

    double sampled = 1e300;
    for (int i = 0; i <= samples; ++i) {
      for (int j = 0; i + j <= samples; ++j) {
        const double u = double(i) / samples, v = double(j) / samples;
        sampled = std::min(sampled, (p - (a + u * (b - a) + v * (c - a))).norm());
      }
    }
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // Never farther than any sample, and not nearer than the sampling resolution allows.
    EXPECT_LE(d, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(d, sampled - 2.0 * longest / samples) << "trial " << trial;

    // The feature is consistent with the point.
    const std::array<Vec3, 3> corner{a, b, c};
    if (is_vertex(q.feature)) {
      EXPECT_EQ(q.point, corner[static_cast<std::size_t>(vertex_index(q.feature))]);
    } else if (is_edge(q.feature)) {
      const int k = edge_index(q.feature);
      const Vec3 s = corner[static_cast<std::size_t>(k)], e = corner[static_cast<std::size_t>((k + 1) % 3)];
      EXPECT_NEAR((q.point - s).cross(e - s).norm(), 0.0, 1e-12) << "on the edge line, trial " << trial;
      EXPECT_NEAR((p - q.point).dot(e - s), 0.0, 1e-12) << "perpendicular foot, trial " << trial;
    } else {
      const Vec3 n = (b - a).cross(c - a).normalized();
      EXPECT_NEAR((p - q.point).cross(n).norm(), 0.0, 1e-12) << "along the normal, trial " << trial;
    }
  }
}

TEST(ClosestPoint, FeatureRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(closest_point_on_triangle({0.2, 0.2, 1}, a, b, c).feature, TriangleFeature::face);
  EXPECT_EQ(closest_point_on_triangle({0.5, -1, 0}, a, b, c).feature, TriangleFeature::edge0);
  EXPECT_EQ(closest_point_on_triangle({1, 1, 0}, a, b, c).feature, TriangleFeature::edge1);
  EXPECT_EQ(closest_point_on_triangle({-1, 0.5, 0}, a, b, c).feature, TriangleFeature::edge2);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 0}, a, b, c).feature, TriangleFeature::vertex0);
  EXPECT_EQ(closest_point_on_triangle({2, -0.5, 3}, a, b, c).feature, TriangleFeature::vertex1);
  EXPECT_EQ(closest_point_on_triangle({-0.5, 2, 0}, a, b, c).feature, TriangleFeature::vertex2);
  // Exactly above an edge (inside the face region's closure): the edge.
  EXPECT_EQ(closest_point_on_triangle({0.5, 0.5, 0.3}, a, b, c).feature, TriangleFeature::edge1);
}

TEST(MeshContact, SphereAcrossTheDiagonalOfATwoTrianglePlateHasOneContact) {
  const double r = 0.01, height = 0.008;  // overlap 2 mm
  const TriangleMesh plate = make_plate({.normal = Vec3(0, 0, 1), .length = 0.2, .width = 0.2});
  const auto ids = all_triangles(plate);
  // Points on the diagonal (0, 2 corner to corner), including its ends at the plate corners.
  const Vec3 p0 = plate.corner(0, 0), p2 = plate.corner(0, 2);
  for (double s : {0.0, 0.1, 0.25, 0.5, 0.731, 1.0}) {
    const Vec3 x = p0 + s * (p2 - p0) + Vec3(0, 0, height);
    ASSERT_EQ(raw_contact_count(plate, x, r), 2u) << "both triangles touch (the filter must act)";
    const auto contacts = sphere_mesh_contacts(plate, x, r, ids);
    ASSERT_EQ(contacts.size(), 1u) << "s = " << s;
    EXPECT_NEAR((contacts[0].normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(contacts[0].overlap, r - height, 1e-15);
    EXPECT_NEAR((contacts[0].point - (x - Vec3(0, 0, height))).norm(), 0.0, 1e-15);
  }
}

TEST(MeshContact, RollingOverSharedEdgesAndVerticesOfAFlatMeshIsSeamless) {
  // A sphere rolling at constant height across a tessellated plane, on paths along a grid
  // line (on the edges), through the vertices (along a diagonal) and at a generic angle:
  // always one contact, normal +z, overlap constant.
  const TriangleMesh square = tessellated_square(0.05, 4);
  const auto ids = all_triangles(square);
  const double r = 0.004, height = 0.0035;
  const std::array<std::pair<Vec3, Vec3>, 4> paths{{{{-0.045, 0.0, 0}, {0.045, 0.0, 0}},
                                                    {{-0.045, -0.045, 0}, {0.045, 0.045, 0}},
                                                    {{-0.045, 0.025, 0}, {0.045, 0.025, 0}},
                                                    {{-0.04, -0.031, 0}, {0.043, 0.037, 0}}}};
  std::size_t max_raw = 0;
  for (const auto& [from, to] : paths) {
    for (int i = 0; i <= 400; ++i) {
      const Vec3 x = from + (to - from) * (i / 400.0) + Vec3(0, 0, height);
      max_raw = std::max(max_raw, raw_contact_count(square, x, r));
      const auto contacts = sphere_mesh_contacts(square, x, r, ids);
      ASSERT_EQ(contacts.size(), 1u) << "position " << i << " x = " << x.transpose();
      EXPECT_NEAR((contacts[0].normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
      EXPECT_NEAR(contacts[0].overlap, r - height, 1e-15);
    }
  }
  EXPECT_GE(max_raw, 8u) << "the paths cross vertices touched by 8 triangles";
}

TEST(MeshContact, NearlyFlatConcaveSeamCountsOnce) {
  // Two triangles folded up by 5e-5 rad (below the flat-edge tolerance, as float STL data
  // produces): both face regions contain the centre, yet the plane pushes once.
  const double bend = 0.5 * default_flat_edge_tolerance;
  const std::vector<Vec3> v{{0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {std::cos(bend), 0, std::sin(bend)}};
  const TriangleMesh seam("seam", v, {{0, 1, 2}, {1, 0, 3}});
  ASSERT_EQ(seam.edge_shape(0, 0), EdgeShape::flat);
  const Vec3 x(-1e-7, 0.1, 0.005);  // in both face regions
  ASSERT_EQ(raw_contact_count(seam, x, 0.01), 2u);
  EXPECT_EQ(sphere_mesh_contacts(seam, x, 0.01, all_triangles(seam)).size(), 1u);
}

TEST(MeshContact, ConvexBoxEdgeAndCornerGiveOneContact) {
  const TriangleMesh box = make_box({.size = Vec3(0.1, 0.1, 0.1)});  // [-0.05, 0.05]^3
  const auto ids = all_triangles(box);
  const double r = 0.01, gap = 0.006;
  // Beside the edge y = z = 0.05 (at x = 0.013, away from the face diagonals' ends).
  const Vec3 n_edge = Vec3(0, 1, 1).normalized();
  const Vec3 x_edge = Vec3(0.013, 0.05, 0.05) + gap * n_edge;
  ASSERT_GE(raw_contact_count(box, x_edge, r), 2u);
  auto contacts = sphere_mesh_contacts(box, x_edge, r, ids);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_TRUE(is_edge(contacts[0].feature));
  EXPECT_NEAR((contacts[0].normal - n_edge).norm(), 0.0, 1e-12);
  EXPECT_NEAR(contacts[0].overlap, r - gap, 1e-15);
  // Beyond the corner (0.05, 0.05, 0.05).
  const Vec3 n_corner = Vec3(1, 1, 1).normalized();
  const Vec3 x_corner = Vec3::Constant(0.05) + gap * n_corner;
  ASSERT_GE(raw_contact_count(box, x_corner, r), 3u);
  contacts = sphere_mesh_contacts(box, x_corner, r, ids);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_TRUE(is_vertex(contacts[0].feature));
  EXPECT_NEAR((contacts[0].normal - n_corner).norm(), 0.0, 1e-12);
  EXPECT_NEAR(contacts[0].overlap, r - gap, 1e-15);
  // Over the middle of the top face, near its diagonal: one face contact.
  contacts = sphere_mesh_contacts(box, Vec3(0.001, 0.0, 0.05 + gap), r, ids);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, TriangleFeature::face);
}

TEST(MeshContact, ConcaveCornerInsideABoxKeepsEveryWall) {
  const TriangleMesh container = make_box({.size = Vec3(0.1, 0.1, 0.1), .normals = NormalDirection::inward});
  const auto ids = all_triangles(container);
  const double r = 0.01;
  // In the corner (-0.05, -0.05, -0.05), 7, 8 and 9 mm from the three walls.
  const Vec3 x(-0.043, -0.042, -0.041);
  auto contacts = sphere_mesh_contacts(container, x, r, ids);
  ASSERT_EQ(contacts.size(), 3u);
  std::vector<double> overlaps;
  Vec3 normal_sum = Vec3::Zero();
  for (const TriangleContact& c : contacts) {
    EXPECT_EQ(c.feature, TriangleFeature::face);
    overlaps.push_back(c.overlap);
    normal_sum += c.normal;
  }
  std::sort(overlaps.begin(), overlaps.end());
  EXPECT_NEAR(overlaps[0], 0.001, 1e-15);
  EXPECT_NEAR(overlaps[1], 0.002, 1e-15);
  EXPECT_NEAR(overlaps[2], 0.003, 1e-15);
  EXPECT_NEAR((normal_sum - Vec3(1, 1, 1)).norm(), 0.0, 1e-12);  // each wall pushes inward
  // Along the bottom edge, far from the third wall: two contacts.
  contacts = sphere_mesh_contacts(container, Vec3(0.003, -0.045, -0.044), r, ids);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_NEAR(contacts[0].overlap + contacts[1].overlap, 0.005 + 0.004, 1e-15);
}

TEST(MeshContact, ResultDoesNotDependOnCandidateOrderOrDuplicates) {
  const TriangleMesh square = tessellated_square(0.05, 4);
  std::vector<std::uint32_t> ids = all_triangles(square);
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 x(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(-0.004, 0.004));
    const auto reference = sphere_mesh_contacts(square, x, 0.006, ids);
    std::vector<std::uint32_t> shuffled = ids;
    shuffled.insert(shuffled.end(), ids.begin(), ids.begin() + 7);
    std::shuffle(shuffled.begin(), shuffled.end(), rng.engine());
    const auto again = sphere_mesh_contacts(square, x, 0.006, shuffled);
    ASSERT_EQ(again.size(), reference.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
      EXPECT_EQ(again[i].triangle, reference[i].triangle);
      EXPECT_EQ(again[i].overlap, reference[i].overlap);
    }
    if (std::abs(x.z()) < 0.006) {
      EXPECT_EQ(reference.size(), 1u) << x.transpose();
    }
  }
}

TEST(MeshContact, RollingOverAFacetedCylinderHasOneContactAndAContinuousNormal) {
  // Convex ridges of a 32-segment roller: at every position one contact whose normal turns
  // smoothly (edge contacts between the faces), never two pushing at once.
  const TriangleMesh roller = make_cylinder({.radius = 0.1, .length = 0.2, .segments = 32, .closed = true});
  const auto ids = all_triangles(roller);
  const double r = 0.005, centre_radius = 0.1 + 0.004;
  Vec3 previous = Vec3::Zero();
  const int steps = 4000;
  for (int i = 0; i <= steps; ++i) {
    const double phi = 2.0 * pi * 0.25 * i / steps;  // a quarter turn, crossing 8 ridges
    const Vec3 x(centre_radius * std::cos(phi), centre_radius * std::sin(phi), 0.1);
    const auto contacts = sphere_mesh_contacts(roller, x, r, ids);
    ASSERT_EQ(contacts.size(), 1u) << "step " << i;
    if (i > 0) {
      EXPECT_LT((contacts[0].normal - previous).norm(), 0.03) << "step " << i;
    }
    previous = contacts[0].normal;
  }
}
