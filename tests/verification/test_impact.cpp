// Impacts: rebound height e^2 H of a sphere dropped on a plane, Hertz contact duration,
// restitution of a head-on sphere-sphere collision.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "flail/contact/hertz_mindlin.hpp"
#include "flail/contact/linear_spring.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {

// The contact block of a scenario with the law `model` (contact/laws.hpp) and, for
// linear_spring, its characteristic velocity.
std::string contact_yaml(const std::string& model, double characteristic_velocity) {
  return fmt::format("contact: {{normal_model: {}, characteristic_velocity_m_s: {}}}\n", model, characteristic_velocity);
}

// Drops a sphere (R = 1 mm) with its lowest point at height H above a plate and returns the
// largest height of its lowest point after the first impact.
// contact_time: if given, the duration of the first impact (whole steps).
double rebound_height(double restitution, double drop_height, const std::string& model = "hertz_mindlin", double* contact_time = nullptr) {
  test::Materials m;
  m.restitution = restitution;
  m.friction = 0.0;
  const double r = 1e-3;
  const std::string yaml = test::materials_yaml(m, 7.9e10) + contact_yaml(model, std::sqrt(2 * 9.81 * drop_height)) +
      fmt::format(R"(
time: {{duration_s: 1.0, rayleigh_fraction: 0.025}}
walls:
  - {{type: plane, material: plate, point_m: [0, 0, 0], normal: [0, 0, 1]}}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, {}], radius_m: {}}}]
)",
                  drop_height + r, r);
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(yaml));
  bool touched = false;
  double highest = 0.0;
  int touching_steps = 0;
  for (int s = 0; s < 2000000; ++s) {
    sim.step();
    const double z = sim.particles().position[0].z() - r;
    const double vz = sim.particles().velocity[0].z();
    if (sim.statistics().wall_contacts > 0) {
      touched = true;
      ++touching_steps;
      if (contact_time) *contact_time = touching_steps * sim.time_step();
    }
    if (touched && sim.statistics().wall_contacts == 0) {
      if (highest == 0.0) std::printf("exit vz %.6f  ratio %.6f\n", vz, vz / std::sqrt(2 * 9.81 * drop_height));
      highest = std::max(highest, z);
      if (vz < 0.0) break;  // apex passed
    }
  }
  return highest;
}

struct Pair {
  double contact_time = 0.0;
  double restitution = 0.0;
};

// Two equal spheres approach head-on at relative speed v without gravity.
Pair head_on(double restitution, double v, const std::string& model = "hertz_mindlin", double characteristic_velocity = 1.0) {
  test::Materials m;
  m.restitution = restitution;
  m.friction = 0.0;
  const double r = 1e-3;
  const std::string yaml = test::materials_yaml(m) + contact_yaml(model, characteristic_velocity) +
      fmt::format(R"(
time: {{duration_s: 1.0, rayleigh_fraction: 0.02}}
gravity_m_s2: [0, 0, 0]
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [-0.0011, 0, 0], radius_m: {0}, velocity_m_s: [{1}, 0, 0]}}
      - {{position_m: [0.0011, 0, 0], radius_m: {0}, velocity_m_s: [{2}, 0, 0]}}
)",
                  r, 0.5 * v, -0.5 * v);
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(yaml));
  Pair out;
  int in_contact = 0;
  bool started = false;
  for (int s = 0; s < 1000000; ++s) {
    sim.step();
    if (sim.statistics().contacts > 0) {
      ++in_contact;
      started = true;
    } else if (started) {
      break;
    }
  }
  out.contact_time = in_contact * sim.time_step();
  const auto& p = sim.particles();
  const long a = sim.index_of(0), b = sim.index_of(1);
  const double v_after = p.velocity[static_cast<std::size_t>(b)].x() - p.velocity[static_cast<std::size_t>(a)].x();
  out.restitution = v_after / v;
  return out;
}

}  // namespace

class Rebound : public ::testing::TestWithParam<double> {};

TEST_P(Rebound, HeightIsRestitutionSquaredTimesDropHeight) {
  const double e = GetParam();
  const double h = 0.1;  // the study's drop height
  const double measured = rebound_height(e, h);
  // Tolerance 1 % of e^2 H (issue #2).
  EXPECT_NEAR(measured / (e * e * h), 1.0, 0.01) << "e = " << e << ", rebound " << measured;
}

INSTANTIATE_TEST_SUITE_P(Restitution, Rebound, ::testing::Values(0.3, 0.5, 0.8));

TEST(HeadOn, ElasticContactDurationIsHertz) {
  const double v = 1.0, r = 1e-3;
  const Pair p = head_on(1.0, v);
  const double m = 2500 * 4.0 / 3.0 * pi * r * r * r;
  const PairParameters pp = mix(Material{"", 2500, 0.25, 1e8}, Material{"", 2500, 0.25, 1e8}, Interaction{1.0, 0, 0});
  const double t_hertz = contact::hertz_contact_time(pp.effective_youngs, 0.5 * r, 0.5 * m, v);
  // Tolerance 2 % (issue #2); the 2.87 prefactor itself is rounded (exact 2.868).
  EXPECT_NEAR(p.contact_time / t_hertz, 1.0, 0.02) << p.contact_time << " vs " << t_hertz;
  EXPECT_NEAR(p.restitution, 1.0, 1e-3);
}

class HeadOnRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HeadOnRestitution, EqualsInput) {
  const double e = GetParam();
  const Pair p = head_on(e, 0.5);
  EXPECT_NEAR(p.restitution / e, 1.0, 0.01) << "measured " << p.restitution;  // 1 % (issue #2)
  std::printf("e_in %g e_out %.6f\n", e, p.restitution);
}

INSTANTIATE_TEST_SUITE_P(Restitution, HeadOnRestitution, ::testing::Values(0.3, 0.5, 0.8, 0.95));

// The linear spring-dashpot law (contact.normal_model: linear_spring) in the full loop: the
// rebound height e^2 H (tolerance 1 %, as Hertz), and a head-on contact that lasts
// pi / omega_d at any speed (tolerance 2 %, the step's resolution: contacts are counted in
// whole steps) and restitutes e (1 %).
class LinearRebound : public ::testing::TestWithParam<double> {};

TEST_P(LinearRebound, HeightIsRestitutionSquaredTimesDropHeight) {
  const double e = GetParam();
  const double h = 0.1;
  double contact_time = 0.0;
  const double measured = rebound_height(e, h, "linear_spring", &contact_time);
  EXPECT_NEAR(measured / (e * e * h), 1.0, 0.01) << "e = " << e << ", rebound " << measured;
  // The plate contact is the linear law's too: it lasts pi / omega_d with m* = m, R* = r.
  const double r = 1e-3, m = 2500 * 4.0 / 3.0 * pi * r * r * r;
  const PairParameters pp = mix(Material{"", 2500, 0.25, test::Materials{}.shear}, Material{"", 7850, 0.25, 7.9e10}, Interaction{e, 0, 0});
  const double kn = contact::linear_normal_stiffness(pp, r, m, std::sqrt(2 * 9.81 * h));
  EXPECT_NEAR(contact_time / contact::linear_contact_time(kn, m, damping_ratio_from_restitution(e)), 1.0, 0.02) << contact_time;
}

INSTANTIATE_TEST_SUITE_P(Restitution, LinearRebound, ::testing::Values(0.3, 0.8));

TEST(LinearHeadOn, LastsPiOverOmegaAtEverySpeedAndRestitutesE) {
  const double r = 1e-3, e = 0.5;
  const double m = 2500 * 4.0 / 3.0 * pi * r * r * r;
  const PairParameters pp = mix(Material{"", 2500, 0.25, 1e8}, Material{"", 2500, 0.25, 1e8}, Interaction{e, 0, 0});
  const double kn = contact::linear_normal_stiffness(pp, 0.5 * r, 0.5 * m, 1.0);
  const double t_c = contact::linear_contact_time(kn, 0.5 * m, damping_ratio_from_restitution(e));
  for (const double v : {0.2, 1.0}) {
    const Pair p = head_on(e, v, "linear_spring", 1.0);
    EXPECT_NEAR(p.contact_time / t_c, 1.0, 0.02) << "v = " << v << ": " << p.contact_time << " vs " << t_c;
    EXPECT_NEAR(p.restitution / e, 1.0, 0.01) << "v = " << v;
  }
}
