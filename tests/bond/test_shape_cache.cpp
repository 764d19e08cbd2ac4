// RigidShapeCache: a congruent copy of a body gets the first shape's mass properties moved
// with it (to rounding), which agree with a fresh integration of the copy within the
// integration's own accuracy (an axis-aligned octree: its error depends on the orientation,
// 1e-4 at most, rigid/mass_properties.hpp); a mirror image or other radii do not fit.
#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Geometry>

#include "flail/rigid/mass_properties.hpp"
#include "flail/sim/rigid_bodies.hpp"

using namespace flail;

namespace {

// An asymmetric 4-sphere body (no symmetry axis, no mirror plane).
std::vector<rigid::MemberSphere> body() {
  return {{Vec3(0, 0, 0), 1.0e-3}, {Vec3(1.2e-3, 0, 0), 0.8e-3}, {Vec3(0.3e-3, 1.1e-3, 0), 0.7e-3}, {Vec3(0.2e-3, 0.4e-3, 0.9e-3), 0.6e-3}};
}

std::vector<rigid::MemberSphere> moved(const std::vector<rigid::MemberSphere>& s, const Eigen::Isometry3d& motion) {
  std::vector<rigid::MemberSphere> out = s;
  for (auto& m : out) m.centre = motion * m.centre;
  return out;
}

}  // namespace

TEST(RigidShapeCache, ACongruentCopyIsFittedNotIntegrated) {
  RigidShapeCache cache;
  const auto first = cache.mass_properties(body(), 1200.0);
  EXPECT_EQ(cache.shapes(), 1u);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.rotate(Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized()));
  motion.pretranslate(Vec3(0.4, -0.2, 1.5));
  const auto copy_spheres = moved(body(), motion);
  const auto copy = cache.mass_properties(copy_spheres, 900.0);  // another density too
  EXPECT_EQ(cache.shapes(), 1u);
  EXPECT_EQ(cache.hits(), 1u);
  // Exactly the first shape, moved.
  EXPECT_NEAR(copy.mass, first.mass * 900.0 / 1200.0, 1e-14 * copy.mass);
  EXPECT_LT((copy.principal_moments - first.principal_moments * 900.0 / 1200.0).norm(), 1e-14 * copy.principal_moments.norm());
  EXPECT_LT((copy.centre_of_mass - motion * first.centre_of_mass).norm(), 1e-15);
  const Eigen::Matrix3d r = motion.linear();
  EXPECT_LT((copy.inertia - r * first.inertia * r.transpose() * (900.0 / 1200.0)).norm(), 1e-12 * copy.inertia.norm());
  // A fresh integration of the copy agrees within the integration's accuracy.
  const auto direct = rigid::multi_sphere_mass_properties(copy_spheres, 900.0);
  EXPECT_NEAR(copy.mass, direct.mass, 1e-4 * direct.mass);
  EXPECT_LT((copy.centre_of_mass - direct.centre_of_mass).norm(), 1e-4 * 1.2e-3);
  EXPECT_LT((copy.principal_moments - direct.principal_moments).norm(), 1e-4 * direct.principal_moments.norm());
  EXPECT_LT((copy.inertia - direct.inertia).norm(), 1e-4 * direct.inertia.norm());
  // The body frame places every member where it is.
  for (std::size_t k = 0; k < copy_spheres.size(); ++k)
    EXPECT_LT((copy.centre_of_mass + copy.orientation * copy.member_positions_body[k] - copy_spheres[k].centre).norm(), 1e-12) << k;
  EXPECT_NEAR(copy.principal_axes.determinant(), 1.0, 1e-12);
}

TEST(RigidShapeCache, AMirrorImageOrOtherRadiiAreNewShapes) {
  RigidShapeCache cache;
  cache.mass_properties(body(), 1000.0);
  auto mirror = body();
  for (auto& m : mirror) m.centre.z() = -m.centre.z();
  const auto mirrored = cache.mass_properties(mirror, 1000.0);
  EXPECT_EQ(cache.shapes(), 2u);
  EXPECT_EQ(cache.hits(), 0u);
  for (std::size_t k = 0; k < mirror.size(); ++k)
    EXPECT_LT((mirrored.centre_of_mass + mirrored.orientation * mirrored.member_positions_body[k] - mirror[k].centre).norm(), 1e-12) << k;
  auto bigger = body();
  bigger[2].radius *= 1.01;
  cache.mass_properties(bigger, 1000.0);
  EXPECT_EQ(cache.shapes(), 3u);
  // The mirror image's own copies fit the mirror image.
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.pretranslate(Vec3(0.01, 0, 0));
  cache.mass_properties(moved(mirror, shift), 1000.0);
  EXPECT_EQ(cache.shapes(), 3u);
  EXPECT_EQ(cache.hits(), 1u);
}
