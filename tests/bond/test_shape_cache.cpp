// RigidShapeCache: a congruent copy of a body gets the first shape's mass properties moved
// with it (to rounding), which agree with a fresh integration of the copy within the
// integration's own accuracy (an axis-aligned octree: its error depends on the orientation,
// 1e-4 at most, rigid/mass_properties.hpp); a mirror image or other radii do not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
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

// The next run of a campaign builds a new Simulation, and so a new cache, that meets the same
// specimen: the same spheres, bit for bit. It takes the process's kept integration, which is
// bitwise what integrating again gives; a shape that differs in one bit is integrated.
TEST(RigidShapeCache, AShapeIsIntegratedOncePerProcessAndANewCacheGetsTheSameBits) {
  auto shape = body();
  shape[0].centre.x() = 1.234567e-5;  // a shape no other test meets
  const std::size_t before = RigidShapeCache::integrations();
  RigidShapeCache first_run;
  const auto a = first_run.mass_properties(shape, 1100.0);
  EXPECT_EQ(RigidShapeCache::integrations(), before + 1);
  RigidShapeCache second_run;
  const auto b = second_run.mass_properties(shape, 1100.0);
  EXPECT_EQ(RigidShapeCache::integrations(), before + 1);  // kept, not integrated again
  EXPECT_EQ(second_run.shapes(), 1u);
  EXPECT_EQ(second_run.hits(), 0u);
  const auto direct = rigid::multi_sphere_mass_properties(shape, 1.0);
  for (const auto* p : {&a, &b}) {
    EXPECT_EQ(p->mass, 1100.0 * direct.volume);
    EXPECT_EQ(p->volume, direct.volume);
    EXPECT_EQ(p->centre_of_mass, direct.centre_of_mass);
    EXPECT_EQ(p->principal_moments, 1100.0 * direct.principal_moments);
    EXPECT_EQ(p->orientation.coeffs(), direct.orientation.coeffs());
  }
  auto other = shape;
  other[3].radius = std::nextafter(other[3].radius, 1.0);
  RigidShapeCache third_run;
  third_run.mass_properties(other, 1100.0);
  EXPECT_EQ(RigidShapeCache::integrations(), before + 2);
}

// MemberStiffness (contact.member_damping: shared): a body's sum over its members skips those
// that had no contact; the sum equals, bit for bit, the sum over every member in member order
// (components of both signs, the untouched members' +0.0 included), and it clears what it
// took. The test can fail: a skipped touched member, or a sum that started from anything but
// +0.0, changes the bits.
TEST(MemberStiffness, TheSumOverTouchedMembersIsTheFullSumBitForBit) {
  MemberStiffness m;
  m.reset(64);
  const std::vector<std::size_t> members = {3, 17, 5, 40, 41, 9, 63, 0};
  const Vec3 n1 = Vec3(0.3, -0.8, 0.52).normalized();
  const Vec3 n2 = Vec3(-0.9, 0.1, -0.42).normalized();
  m.add(17, 1.7e5, n1);
  m.add(17, 3.1e4, n2);
  m.add(41, 2.2e5, n2);
  m.add(0, 9.9e3, n1);
  StiffnessTensor full;
  for (std::size_t i : members) full.add(m.tensor[i]);
  StiffnessTensor taken;
  for (std::size_t i : members) m.take(i, taken);
  for (auto [a, b] :
       {std::pair{full.xx, taken.xx}, {full.yy, taken.yy}, {full.zz, taken.zz}, {full.xy, taken.xy}, {full.xz, taken.xz}, {full.yz, taken.yz}})
    EXPECT_EQ(std::signbit(a), std::signbit(b)) << a;
  EXPECT_EQ(0, std::memcmp(&full, &taken, sizeof(StiffnessTensor)));
  EXPECT_LT(taken.xy, 0.0);  // both signs occur
  EXPECT_GT(taken.xx, 0.0);
  // Cleared: a second sum is +0.0 everywhere, and nothing is flagged.
  StiffnessTensor again;
  for (std::size_t i : members) m.take(i, again);
  const StiffnessTensor zero{};
  EXPECT_EQ(0, std::memcmp(&zero, &again, sizeof(StiffnessTensor)));
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(0, m.touched[i]) << i;
}
