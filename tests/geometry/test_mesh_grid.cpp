// Triangle binning against brute force on a drum of more than 10 000 triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flail/core/rng.hpp"
#include "flail/geometry/mesh_grid.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/triangle_contact.hpp"

using namespace flail;
using namespace flail::geometry;

namespace {

TriangleMesh big_drum() {
  ThreshingDrumSpec spec;
  spec.segments = 256;
  spec.axial_segments = 20;  // 10 240 side triangles, long facets cut into 4 cm strips
  return make_threshing_drum(spec);
}

std::vector<std::uint32_t> brute_force_within(const TriangleMesh& m, const Vec3& x, double r) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
    const ClosestPoint q = closest_point_on_triangle(x, m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
    if ((x - q.point).norm() <= r) ids.push_back(t);
  }
  return ids;
}

// Query points: near the surface (a random point of a random triangle, moved up to 1.5 r
// off it) or anywhere in the bounding box.
Vec3 query_point(const TriangleMesh& m, Rng& rng, double r) {
  if (rng.uniform() < 0.8) {
    const auto t = static_cast<std::size_t>(rng.uniform() * static_cast<double>(m.triangle_count()));
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Vec3 p = m.corner(t, 0) + u * (m.corner(t, 1) - m.corner(t, 0)) + v * (m.corner(t, 2) - m.corner(t, 0));
    return p + rng.uniform(0.0, 1.5 * r) * rng.unit_vector();
  }
  const BoundingBox b = bounding_box(m);
  return Vec3(rng.uniform(b.lower.x(), b.upper.x()), rng.uniform(b.lower.y(), b.upper.y()), rng.uniform(b.lower.z(), b.upper.z()));
}

void expect_superset(const TriangleMesh& m, const TriangleGrid& grid, std::uint64_t seed, int queries, double* mean_candidates) {
  Rng rng(seed);
  std::vector<std::uint32_t> candidates;
  std::size_t total = 0, near_surface = 0, hits = 0;
  for (int i = 0; i < queries; ++i) {
    const double r = rng.uniform(0.5e-3, 4e-3);
    const Vec3 x = query_point(m, rng, r);
    grid.candidates(x, r, candidates);
    ASSERT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
    ASSERT_TRUE(std::adjacent_find(candidates.begin(), candidates.end()) == candidates.end());
    const auto reference = brute_force_within(m, x, r);
    hits += reference.size();
    for (std::uint32_t t : reference) {
      ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), t))
          << "triangle " << t << " within " << r << " m of " << x.transpose() << " missed";
    }
    if (!reference.empty()) {
      total += candidates.size();
      ++near_surface;
    }
  }
  ASSERT_GT(near_surface, static_cast<std::size_t>(queries / 2));
  ASSERT_GT(hits, near_surface);
  *mean_candidates = static_cast<double>(total) / static_cast<double>(near_surface);
}

}  // namespace

TEST(TriangleGrid, CandidatesContainEveryTriangleWithinReachOnALargeDrum) {
  const TriangleMesh drum = big_drum();
  ASSERT_GT(drum.triangle_count(), 10000u);
  const TriangleGrid grid(drum, 0.01);  // DEM-like cell: 10 mm
  double mean = 0.0;
  expect_superset(drum, grid, 11, 1500, &mean);
  EXPECT_LT(mean, 20.0) << "candidates per sphere touching the drum";
  RecordProperty("mean_candidates", std::to_string(mean));
  std::printf("triangles %zu, cells %zu, entries %zu, mean candidates %.2f\n", drum.triangle_count(), grid.occupied_cell_count(), grid.entry_count(),
              mean);
}

TEST(TriangleGrid, RebuildFollowsAMovedMesh) {
  TriangleMesh drum = make_threshing_drum({});
  TriangleGrid grid(drum, 0.008);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.3, Vec3(0.2, 1, 0.1).normalized()));
  pose.pretranslate(Vec3(0.05, -0.02, 0.4));
  drum.apply_rigid_motion(pose);
  grid.rebuild(drum);
  double mean = 0.0;
  expect_superset(drum, grid, 12, 400, &mean);
  // The stale-grid alternative: query in the body frame with x_body = pose^-1 x.
  const TriangleMesh reference_pose = make_threshing_drum({});
  const TriangleGrid body_grid(reference_pose, 0.008);
  Rng rng(13);
  for (int i = 0; i < 200; ++i) {
    const Vec3 x = query_point(drum, rng, 3e-3);
    const auto in_body = body_grid.candidates(pose.inverse() * x, 3e-3);
    for (std::uint32_t t : brute_force_within(drum, x, 3e-3)) {
      ASSERT_TRUE(std::binary_search(in_body.begin(), in_body.end(), t));
    }
  }
}

TEST(TriangleGrid, LargeSlantedPlateCostsItsAreaNotItsBoundingBox) {
  // A 1 m x 1 m plate tilted 45 degrees: its bounding box holds ~0.5 million 1 cm cells, its
  // surface only ~10^4.
  const TriangleMesh plate = make_plate({.normal = Vec3(0, 1, 1), .length = 1.0, .width = 1.0});
  const TriangleGrid grid(plate, 0.01);
  EXPECT_LT(grid.entry_count(), 60000u);
  EXPECT_GT(grid.entry_count(), 10000u);
  EXPECT_EQ(grid.candidates(Vec3(0.1, 0.1 / std::sqrt(2.0), -0.1 / std::sqrt(2.0)), 0.003).size(), 2u);  // diagonal
  EXPECT_TRUE(grid.candidates(Vec3(0.1, 0.3, 0.3), 0.003).empty());  // 0.42 m off the plate
  EXPECT_TRUE(grid.candidates(Vec3(5, 5, 5), 0.003).empty());  // outside the grid
}
