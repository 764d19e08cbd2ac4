// Rolling friction threshold on an incline (tan theta vs mu_r) and the 5/7 rule of a
// sliding sphere reaching pure rolling.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_builder.hpp"

using namespace flail;

namespace {

constexpr double radius = 2e-3;

// Sphere resting on a horizontal plate under gravity tilted by theta about y: the same
// mechanics as a plate tilted by theta. Returns the distance rolled along the slope and
// the final velocity after `duration`.
struct InclineResult {
  double distance = 0.0;
  double speed = 0.0;
};

InclineResult on_incline(double theta, double rolling, double duration, const std::string& model = "standard") {
  test::Materials m;
  m.restitution = 0.5;
  m.friction = 0.8;  // well above tan(theta): no sliding
  m.rolling = rolling;
  const double g = 9.81;
  // Start at the static overlap so the sphere does not bounce.
  const double overlap = test::resting_overlap(m, radius, g * std::cos(theta));
  const std::string yaml = test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: {}, rayleigh_fraction: 0.2}}
gravity_m_s2: [{}, 0, {}]
contact: {{rolling_model: {}}}
walls:
  - {{type: plane, material: plate}}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, {}], radius_m: {}}}]
)",
                  duration, g * std::sin(theta), -g * std::cos(theta), model, radius - overlap, radius);
  Simulation sim(test::scenario_from(yaml));
  const auto steps = static_cast<std::uint64_t>(duration / sim.time_step());
  sim.run_steps(steps);
  InclineResult r;
  r.distance = sim.particles().position[0].x();
  r.speed = sim.particles().velocity[0].norm();
  return r;
}

}  // namespace

class InclineThreshold : public ::testing::TestWithParam<double> {};

TEST_P(InclineThreshold, StaysBelowRollsAbove) {
  // Issue #2: at rest when tan(theta) < 0.9 mu_r, rolls when tan(theta) > 1.1 mu_r.
  const double mu_r = GetParam();
  const double duration = 0.2;
  const InclineResult below = on_incline(std::atan(0.9 * mu_r), mu_r, duration);
  const InclineResult above = on_incline(std::atan(1.1 * mu_r), mu_r, duration);
  // Rolling: a = 5/7 g (sin - mu_r cos); at rest: moved less than 1 % of the radius.
  const double theta = std::atan(1.1 * mu_r);
  const double a = 5.0 / 7.0 * 9.81 * (std::sin(theta) - mu_r * std::cos(theta));
  EXPECT_LT(std::abs(below.distance), 0.01 * radius) << "moved " << below.distance;
  EXPECT_LT(below.speed, 1e-3);
  EXPECT_GT(above.distance, 0.5 * 0.5 * a * duration * duration) << "moved " << above.distance;
  EXPECT_NEAR(above.distance / (0.5 * a * duration * duration), 1.0, 0.1);
}

INSTANTIATE_TEST_SUITE_P(RollingFriction, InclineThreshold, ::testing::Values(0.05, 0.1, 0.3));

TEST(InclineTypeC, HoldsBelowThresholdRollsAbove) {
  const double mu_r = 0.1;
  const InclineResult below = on_incline(std::atan(0.9 * mu_r), mu_r, 0.2, "type_c");
  const InclineResult above = on_incline(std::atan(1.1 * mu_r), mu_r, 0.2, "type_c");
  EXPECT_LT(std::abs(below.distance), 0.01 * radius);
  EXPECT_GT(above.distance, 10 * radius * 0.01);
}

TEST(SlidingSphere, ReachesPureRollingAtFiveSevenths) {
  // v(t) = v0 - mu g t, omega R = 5/2 mu g t: pure rolling at t* = 2 v0 / (7 mu g) with
  // v = 5/7 v0. Tolerance 2 % (issue #2).
  const double mu = 0.3, v0 = 1.0, g = 9.81;
  test::Materials m;
  m.restitution = 0.5;
  m.friction = mu;
  const double overlap = test::resting_overlap(m, radius, g);
  const std::string yaml = test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: 1, rayleigh_fraction: 0.2}}
walls:
  - {{type: plane, material: plate}}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, {}], radius_m: {}, velocity_m_s: [{}, 0, 0]}}]
)",
                  radius - overlap, radius, v0);
  Simulation sim(test::scenario_from(yaml));
  double t_roll = -1.0;
  for (int s = 0; s < 1000000 && t_roll < 0; ++s) {
    sim.step();
    const Vec3 v = sim.particles().velocity[0];
    const Vec3 w = sim.particles().angular_velocity[0];
    const double slip = v.x() - w.y() * radius;  // contact point speed (omega_y > 0 rolls along +x)
    if (slip < 1e-3 * v0) t_roll = sim.time();
  }
  const double expected = 2.0 * v0 / (7.0 * mu * g);
  EXPECT_NEAR(t_roll / expected, 1.0, 0.02) << t_roll << " vs " << expected;
  EXPECT_NEAR(sim.particles().velocity[0].x() / (5.0 / 7.0 * v0), 1.0, 0.02);
}
