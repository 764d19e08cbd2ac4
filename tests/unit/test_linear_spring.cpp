// Linear spring-dashpot law (contact/linear_spring.hpp) against its analytic values: the
// stiffness that matches Hertz's peak overlap, the contact time pi/omega_d at any speed, the
// restitution, the Coulomb limit; its lanes against its scalar form; the law table.
#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "flail/contact/laws.hpp"

using namespace flail;

namespace {
PairParameters params(double e = 0.5, double mu = 0.5) {
  return mix(Material{"a", 2500, 0.25, 1e8}, Material{"b", 2500, 0.25, 1e8}, Interaction{e, mu, 0.0});
}

struct Impact {
  double contact_time = 0.0;
  double restitution = 0.0;
  double peak_overlap = 0.0;
};

// A normal impact of the reduced pair (m*, R*) at speed v, integrated with velocity Verlet in
// steps of dt from first touch to separation (the overlap back at zero).
Impact integrate(const PairParameters& p, double r, double m, double characteristic_velocity, double v, double dt) {
  const Vec3 n = Vec3::UnitZ();  // from the partner to the particle: approaching is vn < 0
  double overlap = 0.0, vn = -v, time = 0.0;
  Vec3 history = Vec3::Zero();
  Impact out;
  auto force = [&] { return contact::linear_spring(p, characteristic_velocity, r, m, n, overlap, Vec3(0, 0, vn), dt, history).force.z(); };
  double f = 0.0;
  for (int s = 0; s < 10000000; ++s) {
    vn += 0.5 * dt * f / m;
    overlap -= dt * vn;
    time += dt;
    if (overlap <= 0.0) {
      // Separation within this step: back to the crossing by linear interpolation.
      time += overlap / vn;  // overlap < 0, vn > 0
      break;
    }
    f = force();
    vn += 0.5 * dt * f / m;
    out.peak_overlap = std::max(out.peak_overlap, overlap);
  }
  out.contact_time = time;
  out.restitution = vn / v;
  return out;
}
}  // namespace

// kn = 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5) makes kn dn_H^2 = m* V^2, dn_H the
// Hertz peak overlap at V: an impact at V compresses the linear spring as deep as Hertz.
TEST(LinearSpring, StiffnessMatchesTheHertzPeakOverlapAtTheCharacteristicVelocity) {
  const PairParameters p = params();
  for (const double r : {2e-4, 1e-3, 5e-3}) {
    for (const double m : {1e-7, 1e-5}) {
      for (const double v : {0.1, 1.0, 8.0}) {
        const double kn = contact::linear_normal_stiffness(p, r, m, v);
        const double hertz_peak = std::pow(15.0 * m * v * v / (16.0 * p.effective_youngs * std::sqrt(r)), 0.4);
        EXPECT_NEAR(kn * hertz_peak * hertz_peak / (m * v * v), 1.0, 1e-12) << r << " " << m << " " << v;
      }
    }
  }
}

TEST(LinearSpring, StaticForceIsStiffnessTimesOverlap) {
  const PairParameters p = params();
  const double r = 1e-3, m = 1e-5, d = 2e-6;
  Vec3 h = Vec3::Zero();
  const auto res = contact::linear_spring(p, 1.0, r, m, Vec3::UnitZ(), d, Vec3::Zero(), 1e-6, h);
  const double kn = contact::linear_normal_stiffness(p, r, m, 1.0);
  EXPECT_NEAR(res.force.z() / (kn * d), 1.0, 1e-14);
  EXPECT_EQ(res.normal_elastic, kn * d);
  EXPECT_EQ(res.normal_stiffness, kn);
  EXPECT_EQ(res.force.x(), 0.0);
}

// A damped linear oscillator: the contact lasts pi / (omega_0 sqrt(1 - zeta^2)) and
// restitutes e = exp(-pi zeta / sqrt(1 - zeta^2)) exactly; tolerance 0.1 % at 5 000 steps per
// contact (the step's own error is of order (omega dt)^2).
class LinearImpact : public ::testing::TestWithParam<double> {};

TEST_P(LinearImpact, LastsPiOverOmegaAndRestitutesE) {
  const double e = GetParam();
  const PairParameters p = params(e);
  const double r = 1e-3, m = 1e-5, velocity = 1.0;
  const double kn = contact::linear_normal_stiffness(p, r, m, velocity);
  const double zeta = damping_ratio_from_restitution(e);
  const double t_c = contact::linear_contact_time(kn, m, zeta);
  const Impact got = integrate(p, r, m, velocity, velocity, t_c / 5000.0);
  EXPECT_NEAR(got.contact_time / t_c, 1.0, 1e-3) << got.contact_time << " vs " << t_c;
  EXPECT_NEAR(got.restitution / e, 1.0, 1e-3) << got.restitution;
  if (e == 1.0) {
    EXPECT_NEAR(got.peak_overlap / (velocity * std::sqrt(m / kn)), 1.0, 1e-3);  // energy: kn d^2 = m v^2
    EXPECT_NEAR(std::log(e), -M_PI * zeta / std::sqrt(1 - zeta * zeta), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Restitution, LinearImpact, ::testing::Values(0.2, 0.5, 0.8, 1.0));

// Unlike Hertz (T_H ~ v^-1/5), the linear contact lasts as long at every impact speed, and
// the peak overlap grows as v (Hertz: v^4/5).
TEST(LinearSpring, ContactTimeDoesNotDependOnTheImpactSpeed) {
  const PairParameters p = params(0.6);
  const double r = 1e-3, m = 1e-5, velocity = 1.0;
  const double kn = contact::linear_normal_stiffness(p, r, m, velocity);
  const double t_c = contact::linear_contact_time(kn, m, damping_ratio_from_restitution(0.6));
  const Impact slow = integrate(p, r, m, velocity, 0.1, t_c / 5000.0);
  const Impact fast = integrate(p, r, m, velocity, 5.0, t_c / 5000.0);
  EXPECT_NEAR(slow.contact_time / fast.contact_time, 1.0, 1e-3);
  EXPECT_NEAR(fast.peak_overlap / slow.peak_overlap, 50.0, 0.05);
  EXPECT_NEAR(slow.restitution, fast.restitution, 1e-3);
}

TEST(LinearSpring, SlidingTangentialForceIsCoulombLimit) {
  const double mu = 0.4;
  const PairParameters p = params(0.5, mu);
  const double r = 1e-3, m = 1e-5, d = 2e-6, dt = 1e-6;
  Vec3 h = Vec3::Zero();
  const auto res = contact::linear_spring(p, 1.0, r, m, Vec3::UnitZ(), d, Vec3(2.0, 0, 0), dt, h);
  EXPECT_TRUE(res.sliding);
  EXPECT_NEAR(res.tangential.norm() / (mu * res.force.z()), 1.0, 1e-12);
  EXPECT_LT(res.tangential.x(), 0.0);  // opposes the slip
  // The history was cut back to the force it gives: kt xi = -Ft.
  const double kt = contact::linear_normal_stiffness(p, r, m, 1.0);
  EXPECT_NEAR(-kt * h.x() / res.tangential.x(), 1.0, 1e-12);
}

TEST(LinearSpring, StickingTangentialForceIsSpringPlusDashpot) {
  const PairParameters p = params(0.5, 10.0);  // friction high enough to stick
  const double r = 1e-3, m = 1e-5, d = 2e-6, dt = 1e-7, vt = 1e-3;
  Vec3 h = Vec3::Zero();
  const auto res = contact::linear_spring(p, 1.0, r, m, Vec3::UnitZ(), d, Vec3(vt, 0, 0), dt, h);
  const double kn = contact::linear_normal_stiffness(p, r, m, 1.0);
  const double gn = 2.0 * damping_ratio_from_restitution(0.5) * std::sqrt(kn * m);
  EXPECT_FALSE(res.sliding);
  EXPECT_NEAR(res.tangential.x() / (-kn * vt * dt - gn * vt), 1.0, 1e-12);
}

// The pair pass runs the law two contacts at a time: each lane must give exactly the
// one-contact law, over sticking, sliding and turning-history contacts alike.
TEST(LinearSpring, EitherLaneEqualsTheScalarLawBitwise) {
  using simd::Lanes;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const PairParameters pa = params(0.5, 0.3), pb = params(0.2, 0.8);
  int sliding = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vec3 n[2], v[2], h[2];
    double r[2], m[2], d[2];
    for (int l = 0; l < 2; ++l) {
      n[l] = Vec3(u(rng), u(rng), u(rng)).normalized();
      v[l] = Vec3(u(rng), u(rng), u(rng)) * std::pow(10.0, 2.0 * u(rng) - 1.0);
      h[l] = trial % 2 ? Vec3(Vec3::Zero()) : Vec3(Vec3(u(rng), u(rng), u(rng)) * 1e-6);
      r[l] = 1e-3 * (1.2 + u(rng));
      m[l] = 1e-5 * (1.2 + u(rng));
      d[l] = 1e-5 * (1.1 + u(rng));
    }
    const double dt = 2e-6, velocity = 1.7;
    simd::V3<Lanes> hl = simd::v3(h[0], h[1]);
    const auto both = contact::linear_spring_lanes(contact::lane_parameters(pa, pb), velocity, Lanes{r[0], r[1]}, Lanes{m[0], m[1]},
                                                   simd::v3(n[0], n[1]), Lanes{d[0], d[1]}, simd::v3(v[0], v[1]), dt, hl);
    for (int l = 0; l < 2; ++l) {
      Vec3 hs = h[l];
      const auto one = contact::linear_spring(l == 0 ? pa : pb, velocity, r[l], m[l], n[l], d[l], v[l], dt, hs);
      sliding += one.sliding;
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(simd::lane(both.force, l)[a], one.force[a]) << "trial " << trial << " lane " << l;
        ASSERT_EQ(simd::lane(hl, l)[a], hs[a]);
      }
      ASSERT_EQ(both.normal_stiffness[l], one.normal_stiffness);
    }
  }
  EXPECT_GT(sliding, 200);
  EXPECT_LT(sliding, 3800);
}

TEST(ContactLaws, TheTableNamesEveryModelOnceAndTheDispatchIsTheLaw) {
  for (const auto& e : contact::normal_models) {
    ASSERT_NE(contact::find_model(contact::normal_models, e.name), nullptr);
    EXPECT_EQ(contact::find_model(contact::normal_models, e.name)->model, e.model);
    EXPECT_EQ(contact::model_name(contact::normal_models, e.model), e.name);
    EXPECT_FALSE(e.summary.empty());
  }
  EXPECT_EQ(contact::find_model(contact::normal_models, "hooke"), nullptr);
  EXPECT_EQ(contact::find_model(contact::rolling_models, "type_c")->model, contact::RollingModel::type_c);
  const PairParameters p = params();
  const Vec3 n = Vec3(1, 2, 2).normalized(), v(0.1, -0.3, 0.2);
  for (const auto model : {contact::NormalModel::hertz_mindlin, contact::NormalModel::linear_spring}) {
    const contact::ContactLaw law{model, 2.5};
    Vec3 h1 = Vec3(1e-7, 0, 0), h2 = h1;
    const auto via_table = law(p, 1e-3, 1e-5, n, 3e-6, v, 1e-6, h1);
    const auto direct = model == contact::NormalModel::linear_spring ? contact::linear_spring(p, 2.5, 1e-3, 1e-5, n, 3e-6, v, 1e-6, h2)
                                                                     : contact::hertz_mindlin(p, 1e-3, 1e-5, n, 3e-6, v, 1e-6, h2);
    EXPECT_EQ(via_table.force, direct.force);
    EXPECT_EQ(h1, h2);
    // Elastic energy is the work of the elastic force: d/d(dn) energy = Fn_e.
    const double d = 3e-6, step = 1e-12;
    const double slope = (law.elastic_energy(p, 1e-3, 1e-5, d + step) - law.elastic_energy(p, 1e-3, 1e-5, d - step)) / (2 * step);
    Vec3 h3 = Vec3::Zero();
    EXPECT_NEAR(slope / law(p, 1e-3, 1e-5, n, d, Vec3::Zero(), 1e-6, h3).normal_elastic, 1.0, 1e-6);
  }
}
