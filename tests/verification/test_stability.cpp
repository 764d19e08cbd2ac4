// The stable time step of a contact pressed deep: a sphere held on a plate by a strong body
// force sits at a static overlap f r where the tangent Hertz stiffness Sn = 2 E* sqrt(r f r)
// exceeds what the Rayleigh estimate assumes. Central differences with viscous damping are
// stable for dt < 2 / omega (sqrt(1 + zeta^2) - zeta), omega = sqrt(Sn / m) (Belytschko et
// al., Nonlinear Finite Elements, §6.3). HealthCheck::contact_step_hint (sim/health.hpp) gives this bound in the
// divergence message; this test checks the bound against the integrator: 10 % below it a
// perturbation dies out, 10 % above it grows.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "flail/contact/hertz_mindlin.hpp"
#include "flail/core/error.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {

constexpr double r = 1e-3;

struct PressedSphere {
  test::Materials m;
  double g = 0.0;  // body force (m/s^2) giving the overlap
  double overlap = 0.0;  // static overlap (m)
  double limit = 0.0;  // predicted stable step (s)
};

PressedSphere setup(double fraction, double restitution) {
  PressedSphere s;
  s.m.restitution = restitution;
  s.m.friction = 0.0;
  s.m.density = 1000.0;
  const PairParameters pp =
      mix(Material{"", s.m.density, s.m.poisson, s.m.shear}, Material{"", 7850, s.m.poisson, 7.9e10}, Interaction{restitution, 0.0, 0.0});
  const double mass = s.m.density * 4.0 / 3.0 * pi * r * r * r;
  s.overlap = fraction * r;
  s.g = 4.0 / 3.0 * pp.effective_youngs * std::sqrt(r) * std::pow(s.overlap, 1.5) / mass;
  const double stiffness = 2.0 * pp.effective_youngs * std::sqrt(r * s.overlap);
  const double zeta = 0.5 * pp.damping_factor;  // c / (2 sqrt(Sn m)) with c = factor sqrt(Sn m)
  s.limit = 2.0 / std::sqrt(stiffness / mass) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return s;
}

// Largest |overlap - static overlap| over the last fifth of `steps` steps, relative to the
// initial perturbation (1 % of the static overlap).
double growth(const PressedSphere& s, double dt, int steps) {
  const double start = s.overlap * 1.01;
  const std::string yaml = test::materials_yaml(s.m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: 1.0, time_step_s: {}, force_time_step: true}}
gravity_m_s2: [0, 0, {}]
divergence: {{max_overlap_fraction: 2.0}}
walls:
  - {{type: plane, material: plate, point_m: [0, 0, 0], normal: [0, 0, 1]}}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, {}], radius_m: {}}}]
)",
                  dt, -s.g, r - start, r);
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(yaml));
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    try {
      sim.step();
    } catch (const DivergenceError&) {
      return std::numeric_limits<double>::infinity();
    }
    const double overlap = r - sim.particles().position[0].z();
    if (k >= steps - steps / 5) worst = std::max(worst, std::abs(overlap - s.overlap));
  }
  return worst / (0.01 * s.overlap);
}

}  // namespace

class DeepContactStep : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(DeepContactStep, CentralDifferenceBoundSeparatesDecayFromGrowth) {
  const auto [fraction, restitution] = GetParam();
  const PressedSphere s = setup(fraction, restitution);
  // 10 % either side of the bound (it holds to 5 %: x2e-14 below, x60-70 above).
  const double below = growth(s, 0.9 * s.limit, 400);
  const double above = growth(s, 1.1 * s.limit, 400);
  std::printf("[measured] overlap %.2f r, e %.2f: step limit %.3g s; amplitude after 400 steps x%.3g at 0.9, x%.3g at 1.1\n", fraction, restitution,
              s.limit, below, above);
  EXPECT_LT(below, 1.0) << "stable side";
  EXPECT_GT(above, 10.0) << "unstable side";
}

INSTANTIATE_TEST_SUITE_P(OverlapAndDamping, DeepContactStep,
                         ::testing::Values(std::make_pair(0.1, 0.5), std::make_pair(0.5, 0.5), std::make_pair(0.5, 0.232), std::make_pair(1.0, 0.9)));

namespace {

// What the first step says of spheres that overlap at t = 0 by the given fractions of their
// radius (1 mm): the first with the plane `floor`, two with each other, the last with the mesh
// plate `lid` (one sphere each, ids 0, 1 and 2, 3 in that order).
std::string first_step_error(double floor, double pair, double lid) {
  test::Materials m;
  const std::string yaml = test::materials_yaml(m) +
      fmt::format(R"(
time: {{duration_s: 1.0e-3, rayleigh_fraction: 0.2}}
divergence: {{max_overlap_fraction: 0.3}}
walls:
  - {{name: floor, type: plane, material: plate, point_m: [0, 0, 0], normal: [0, 0, 1]}}
  - name: lid
    type: mesh
    material: plate
    primitive: {{shape: plate, centre_m: [0, 0, 0.1], normal: [0, 0, -1], length_m: 0.2, width_m: 0.2}}
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [0, 0, {}], radius_m: 1.0e-3}}
      - {{position_m: [0.02, 0, 0.05], radius_m: 1.0e-3}}
      - {{position_m: [{}, 0, 0.05], radius_m: 1.0e-3}}
      - {{position_m: [-0.02, 0, {}], radius_m: 1.0e-3}}
)",
                  1e-3 * (1.0 - floor), 0.02 + 2e-3 - 1e-3 * pair, 0.1 - 1e-3 * (1.0 - lid));
  omp_set_num_threads(1);
  try {
    Simulation sim(test::scenario_from(yaml));
    sim.step();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

// The t = 0 check names the deepest of the pass's overlaps, whichever pass found it: the wall
// and pair tallies of the contact pass and the mesh pass's (sim/worst_overlap.hpp).
TEST(StartingOverlap, TheDeepestIsNamedWhicheverPassFoundIt) {
  const std::string on_floor = first_step_error(0.5, 0.4, 0.35);
  EXPECT_NE(on_floor.find("particle 0 and the wall 'floor' overlap by 0.5 "), std::string::npos) << on_floor;
  const std::string pair = first_step_error(0.4, 0.5, 0.35);
  EXPECT_NE(pair.find("particles 1 and 2 overlap by 0.5 "), std::string::npos) << pair;
  const std::string on_lid = first_step_error(0.4, 0.35, 0.5);
  EXPECT_NE(on_lid.find("particle 3 and the wall 'lid' overlap by 0.5 "), std::string::npos) << on_lid;
  EXPECT_EQ(first_step_error(0.2, 0.2, 0.2), "");  // all below the limit: no error
}
