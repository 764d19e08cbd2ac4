// Hertz-Mindlin law against analytic values, symmetry and the Coulomb limit.
#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "flail/contact/hertz_mindlin.hpp"

using namespace flail;
using flail::contact::hertz_mindlin;

namespace {
PairParameters params(double e = 0.5, double mu = 0.5) {
  return mix(Material{"a", 2500, 0.25, 1e8}, Material{"b", 2500, 0.25, 1e8}, Interaction{e, mu, 0.0});
}
// The law as it was first written, with Eigen vectors and branches (the template in
// contact/hertz_mindlin.hpp must give exactly this: the scalar path, the SSE2 lanes and this
// plain form are one law).
contact::ContactResult plain_hertz_mindlin(const PairParameters& p, double effective_radius, double effective_mass, const Vec3& normal,
                                           double overlap, const Vec3& relative_velocity, double dt, Vec3& tangential_history) {
  contact::ContactResult r;
  const double contact_radius = std::sqrt(effective_radius * overlap);  // a = sqrt(R* dn)
  const double normal_stiffness = 2.0 * p.effective_youngs * contact_radius;  // Sn
  const double tangential_stiffness = 8.0 * p.effective_shear * contact_radius;  // St

  const double normal_speed = relative_velocity.dot(normal);
  const double normal_elastic = (4.0 / 3.0) * p.effective_youngs * contact_radius * overlap;
  const double normal_dashpot = p.damping_factor * std::sqrt(normal_stiffness * effective_mass);
  const double normal_damping = -normal_dashpot * normal_speed;
  const double normal_total = normal_elastic + normal_damping;

  // Tangential: rotate history into the current contact plane, keeping its length (a zero
  // history stays zero: its projection is zero too).
  const double old_length_sq = tangential_history.squaredNorm();
  tangential_history -= tangential_history.dot(normal) * normal;
  const double new_length_sq = tangential_history.squaredNorm();
  if (old_length_sq > 0.0 && new_length_sq > 0.0) tangential_history *= std::sqrt(old_length_sq / new_length_sq);
  const Vec3 tangential_velocity = relative_velocity - normal_speed * normal;
  tangential_history += tangential_velocity * dt;

  Vec3 tangential_force = -tangential_stiffness * tangential_history;
  const double friction_limit = p.static_friction * std::max(normal_total, 0.0);
  const double spring_sq = tangential_force.squaredNorm();
  if (spring_sq > friction_limit * friction_limit) {
    // Sliding: spring force at the Coulomb limit, history consistent with it.
    r.sliding = true;
    if (spring_sq > 0.0) {
      tangential_force *= friction_limit / std::sqrt(spring_sq);
      tangential_history = tangential_force * (-1.0 / tangential_stiffness);
    }
  } else {
    // Tangential dashpot damping_factor sqrt(St m*) = damping_factor sqrt(Sn m*) sqrt(St/Sn).
    tangential_force -= (normal_dashpot * p.tangential_damping_scale) * tangential_velocity;
    const double total_sq = tangential_force.squaredNorm();
    if (total_sq > friction_limit * friction_limit) {
      tangential_force *= friction_limit / std::sqrt(total_sq);
    }
  }

  r.tangential = tangential_force;
  r.force = normal_total * normal + tangential_force;
  r.normal_elastic = normal_elastic;
  r.normal_stiffness = normal_stiffness;
  return r;
}

}  // namespace

TEST(HertzMindlin, StaticNormalForceIsHertz) {
  const PairParameters p = params();
  Vec3 history = Vec3::Zero();
  const double r_eff = 0.5e-3, overlap = 1e-5;
  const auto res = hertz_mindlin(p, r_eff, 1e-6, Vec3::UnitZ(), overlap, Vec3::Zero(), 1e-6, history);
  const double expected = 4.0 / 3.0 * p.effective_youngs * std::sqrt(r_eff) * std::pow(overlap, 1.5);
  EXPECT_NEAR(res.force.z() / expected, 1.0, 1e-12);
  EXPECT_NEAR(res.normal_stiffness, 2 * p.effective_youngs * std::sqrt(r_eff * overlap), 1e-9);
  EXPECT_EQ(res.force.x(), 0.0);
}

TEST(HertzMindlin, NormalDampingOpposesApproach) {
  const PairParameters p = params(0.3);
  Vec3 h1 = Vec3::Zero(), h2 = Vec3::Zero();
  const double r = 1e-3, m = 1e-5, d = 1e-5, sn = 2 * p.effective_youngs * std::sqrt(r * d);
  const auto approaching = hertz_mindlin(p, r, m, Vec3::UnitZ(), d, Vec3(0, 0, -0.1), 1e-7, h1);
  const auto separating = hertz_mindlin(p, r, m, Vec3::UnitZ(), d, Vec3(0, 0, 0.1), 1e-7, h2);
  const double elastic = 4.0 / 3.0 * p.effective_youngs * std::sqrt(r) * std::pow(d, 1.5);
  const double damping = p.damping_factor * std::sqrt(sn * m) * 0.1;
  EXPECT_NEAR(approaching.force.z(), elastic + damping, 1e-9 * elastic);
  EXPECT_NEAR(separating.force.z(), elastic - damping, 1e-9 * elastic);
}

TEST(HertzMindlin, ActionEqualsReaction) {
  // Swapping i and j flips n and the relative velocity: force and history flip exactly.
  const PairParameters p = params(0.4, 0.6);
  const Vec3 n = Vec3(1, 2, 3).normalized();
  const Vec3 v(0.3, -0.2, 0.05);
  Vec3 hij = Vec3(1e-7, -2e-7, 0.5e-7), hji = -hij;
  for (int step = 0; step < 5; ++step) {
    const auto fij = hertz_mindlin(p, 1e-3, 1e-5, n, 2e-6, v, 1e-6, hij);
    const auto fji = hertz_mindlin(p, 1e-3, 1e-5, -n, 2e-6, -v, 1e-6, hji);
    for (int a = 0; a < 3; ++a) {
      EXPECT_DOUBLE_EQ(fij.force[a], -fji.force[a]);
      EXPECT_DOUBLE_EQ(hij[a], -hji[a]);
    }
  }
}

TEST(HertzMindlin, TangentialSpringBeforeSliding) {
  // Tiny tangential displacement: Ft = -St xi - ct vt, St = 8 G* sqrt(R* dn).
  const PairParameters p = params(1.0, 10.0);  // no damping, high friction
  Vec3 h = Vec3::Zero();
  const double r = 1e-3, d = 1e-5, dt = 1e-6;
  const auto res = hertz_mindlin(p, r, 1e-5, Vec3::UnitZ(), d, Vec3(0.01, 0, 0), dt, h);
  const double st = 8 * p.effective_shear * std::sqrt(r * d);
  EXPECT_NEAR(h.x(), 0.01 * dt, 1e-20);
  EXPECT_NEAR(res.tangential.x(), -st * 0.01 * dt, 1e-12 * st);
  EXPECT_FALSE(res.sliding);
}

TEST(HertzMindlin, CoulombLimitCapsForceAndHistory) {
  const PairParameters p = params(0.5, 0.3);
  Vec3 h = Vec3::Zero();
  const double r = 1e-3, d = 1e-5, dt = 1e-6;
  for (int step = 0; step < 200; ++step) {
    const auto res = hertz_mindlin(p, r, 1e-5, Vec3::UnitZ(), d, Vec3(1.0, 0.5, 0), dt, h);
    const double fn = res.force.z();
    EXPECT_LE(res.tangential.norm(), 0.3 * fn * (1 + 1e-12));
    if (step > 100) {
      EXPECT_TRUE(res.sliding);
      const double st = 8 * p.effective_shear * std::sqrt(r * d);
      EXPECT_NEAR(st * h.norm(), 0.3 * fn, 1e-9 * fn);  // history rescaled to the cap
      EXPECT_LT(res.tangential.dot(Vec3(1.0, 0.5, 0)), 0.0);  // opposes the sliding
    }
  }
}

TEST(HertzMindlin, HistoryRotatesIntoNewPlaneKeepingLength) {
  const PairParameters p = params(0.5, 100.0);
  Vec3 h(2e-7, 0, 0);
  const Vec3 n = Vec3(0.1, 0, 1).normalized();  // plane tilted
  hertz_mindlin(p, 1e-3, 1e-5, n, 1e-5, Vec3::Zero(), 1e-6, h);
  EXPECT_NEAR(h.norm(), 2e-7, 1e-20);
  EXPECT_NEAR(h.dot(n), 0.0, 1e-20);
}

TEST(HertzMindlin, ContactTimeFormula) {
  // T_H = 2.87 (m*^2/(R* E*^2 v))^(1/5)
  const double t = contact::hertz_contact_time(1e8, 1e-3, 1e-5, 1.0);
  EXPECT_NEAR(t, 2.87 * std::pow(1e-10 / (1e-3 * 1e16 * 1.0), 0.2), 1e-15);
}

TEST(HertzMindlin, TangentialDashpotIsDampingFactorTimesSqrtStM) {
  // Sticking contact, no history yet: Ft = -St vt dt - 2 sqrt(5/6) |beta| sqrt(St m*) vt.
  const PairParameters p = params(0.4, 10.0);
  Vec3 h = Vec3::Zero();
  const double r = 1e-3, d = 1e-5, dt = 1e-6, m = 2e-5, vt = 0.02;
  const auto res = hertz_mindlin(p, r, m, Vec3::UnitZ(), d, Vec3(vt, 0, 0), dt, h);
  const double st = 8 * p.effective_shear * std::sqrt(r * d);
  const double expected = -st * vt * dt - p.damping_factor * std::sqrt(st * m) * vt;
  EXPECT_NEAR(res.tangential.x() / expected, 1.0, 1e-13);
  EXPECT_FALSE(res.sliding);
}

// The pair pass computes contacts two at a time (the template in contact/hertz_mindlin.hpp): each lane
// must give exactly the one-contact law, and that law exactly the plain Eigen form (and the
// Vec3 adapter hertz_mindlin()), over sticking, sliding, capped-dashpot, turning-history and
// fresh contacts alike.
TEST(HertzMindlinLanes, EitherLaneEqualsTheScalarLawBitwise) {
  using simd::Lanes;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PairParameters pa = params(0.5, 0.3), pb = params(0.2, 0.8);
  int sliding = 0, sticking = 0, fresh = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vec3 n[2], v[2], h[2];
    double r[2], m[2], d[2];
    for (int l = 0; l < 2; ++l) {
      n[l] = Vec3(u(rng), u(rng), u(rng)).normalized();
      v[l] = Vec3(u(rng), u(rng), u(rng)) * std::pow(10.0, 2.0 * u(rng) - 1.0);
      const int kind = (trial + l) % 3;  // no history, history in the plane, history off the plane
      h[l] = kind == 0 ? Vec3(Vec3::Zero()) : Vec3(Vec3(u(rng), u(rng), u(rng)) * 1e-6 * (1.5 + u(rng)));
      if (kind == 1) h[l] -= h[l].dot(n[l]) * n[l];
      r[l] = 1e-3 * (1.2 + u(rng));
      m[l] = 1e-5 * (1.2 + u(rng));
      d[l] = 1e-5 * (1.1 + u(rng));
    }
    const double dt = 2e-6;
    // Plain Eigen law and the Vec3 adapter, one contact at a time.
    contact::ContactResult ref[2];
    Vec3 ref_h[2] = {h[0], h[1]};
    for (int l = 0; l < 2; ++l) {
      ref[l] = plain_hertz_mindlin(l == 0 ? pa : pb, r[l], m[l], n[l], d[l], v[l], dt, ref_h[l]);
      Vec3 adapter_h = h[l];
      const auto adapter = hertz_mindlin(l == 0 ? pa : pb, r[l], m[l], n[l], d[l], v[l], dt, adapter_h);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(adapter.force[a], ref[l].force[a]) << "trial " << trial << " lane " << l;
        ASSERT_EQ(adapter_h[a], ref_h[l][a]);
      }
      ASSERT_EQ(adapter.sliding, ref[l].sliding);
      if (h[l] == Vec3::Zero()) ++fresh;
      ref[l].sliding ? ++sliding : ++sticking;
    }
    // Lane law, both contacts at once, and each alone.
    auto lanes = contact::lane_parameters(pa, pb);
    simd::V3<Lanes> hl = simd::v3(h[0], h[1]);
    const auto both = contact::hertz_mindlin_lanes(lanes, Lanes{r[0], r[1]}, Lanes{m[0], m[1]}, simd::v3(n[0], n[1]), Lanes{d[0], d[1]},
                                                   simd::v3(v[0], v[1]), dt, hl);
    for (int l = 0; l < 2; ++l) {
      simd::V3<double> hs = simd::v3(h[l]);
      const auto one =
          contact::hertz_mindlin_lanes(contact::lane_parameters(l == 0 ? pa : pb), r[l], m[l], simd::v3(n[l]), d[l], simd::v3(v[l]), dt, hs);
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(simd::lane(both.force, l)[a], simd::vec3(one.force)[a]) << "trial " << trial << " lane " << l;
        ASSERT_EQ(simd::lane(hl, l)[a], simd::vec3(hs)[a]);
        ASSERT_EQ(simd::vec3(one.force)[a], ref[l].force[a]) << "trial " << trial << " lane " << l;
        ASSERT_EQ(simd::vec3(one.tangential)[a], ref[l].tangential[a]);
        ASSERT_EQ(simd::vec3(hs)[a], ref_h[l][a]);
      }
      ASSERT_EQ(one.normal_elastic, ref[l].normal_elastic);
      ASSERT_EQ(both.normal_stiffness[l], ref[l].normal_stiffness);
    }
  }
  // The trials covered every branch.
  EXPECT_GT(sliding, 200);
  EXPECT_GT(sticking, 200);
  EXPECT_GT(fresh, 200);
}
