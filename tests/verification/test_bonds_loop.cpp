// Parallel bonds in the time loop (issue 4): full Simulation runs from YAML scenarios.
// Axial oscillation of a bonded pair, a pair pulled apart until it breaks in tension, the
// broken pair bouncing as plain Hertz-Mindlin spheres, bitwise 1-vs-2-thread determinism of
// a bonded block that breaks on a floor, the time-step refusal and the scenario keys.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "flail/contact/hertz_mindlin.hpp"
#include "flail/core/error.hpp"
#include "flail/neighbour/neighbour_list.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {

constexpr double radius = 1e-3;  // m
constexpr double sn = 1e10;  // N/m^3, normal stiffness per area
constexpr double disk_scale = 0.5;

// A bond type line for bond_types.
std::string bond_type_yaml(const std::string& name, double normal_stiffness, double sigma_c, double tau_c, const std::string& extra = "") {
  return fmt::format(
      "  - {{name: {}, normal_stiffness_per_area_n_m3: {}, shear_stiffness_per_area_n_m3: {}, critical_normal_stress_pa: {}, "
      "critical_shear_stress_pa: {}, bonded_disk_scale: {}{}}}\n",
      name, normal_stiffness, 0.5 * normal_stiffness, sigma_c, tau_c, disk_scale, extra);
}

// Two spheres on the x axis, centres `gap` + 2R apart, bonded by the explicit list, moving
// apart (v > 0) or together at +-v. Gravity off.
std::string pair_yaml(double v, double sigma_c, double restitution = 0.5, double rayleigh_fraction = 0.2, double gap = 2e-4) {
  test::Materials m;
  m.restitution = restitution;
  m.friction = 0.0;
  const double x = radius + 0.5 * gap;
  return test::materials_yaml(m) +
      fmt::format(R"(
time: {{duration_s: 1.0, rayleigh_fraction: {}}}
gravity_m_s2: [0, 0, 0]
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [{}, 0, 0], radius_m: {}, velocity_m_s: [{}, 0, 0]}}
      - {{position_m: [{}, 0, 0], radius_m: {}, velocity_m_s: [{}, 0, 0]}}
bond_types:
{}bonds:
  list: [{{ids: [0, 1], type: glue}}]
)",
                  rayleigh_fraction, -x, radius, -v, x, radius, v, bond_type_yaml("glue", sn, sigma_c, 1e9));
}

double sphere_mass() { return 2500.0 * 4.0 / 3.0 * pi * radius * radius * radius; }
double axial_stiffness() { return sn * pi * std::pow(disk_scale * radius, 2); }  // Sn A, N/m

}  // namespace

// (a) The axial force of the bond is Sn A (d - d0), and the pair oscillates with the period of
// the two-body spring, T = 2 pi sqrt(m* / (Sn A)), m* = m/2.
TEST(BondsInLoop, BondedPairOscillatesWithTheAxialPeriod) {
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(pair_yaml(0.01, 1e9)));
  sim.initialise();
  ASSERT_EQ(sim.bonds().size(), 1u);
  const double d0 = sim.bonds().state[0].reference_length;
  EXPECT_NEAR(d0, 2 * radius + 2e-4, 1e-15);
  const double k = axial_stiffness();
  const double period = 2.0 * pi * std::sqrt(0.5 * sphere_mass() / k);
  // Upward zero crossings of the elongation, linearly interpolated between steps.
  std::vector<double> crossings;
  double previous = 0.0, worst_force_error = 0.0;
  const auto& p = sim.particles();
  while (crossings.size() < 6 && sim.time() < 20 * period) {
    sim.step();
    const double elongation = (p.position[0] - p.position[1]).norm() - d0;
    const double force = sim.bonds().stresses(0, sim.particles()).axial_force;
    if (std::abs(elongation) > 1e-9) worst_force_error = std::max(worst_force_error, std::abs(force / (k * elongation) - 1.0));
    if (previous < 0.0 && elongation >= 0.0) {
      crossings.push_back(sim.time() - sim.time_step() * elongation / (elongation - previous));
    }
    previous = elongation;
  }
  ASSERT_EQ(crossings.size(), 6u);
  const double measured = (crossings.back() - crossings.front()) / 5.0;
  std::printf("period measured %.6e s, analytic %.6e s, ratio %.6f; dt %.3g s; force error %.2e\n", measured, period, measured / period,
              sim.time_step(), worst_force_error);
  EXPECT_NEAR(measured / period, 1.0, 0.01);  // 1 % (issue 4: axial stiffness Sn A)
  EXPECT_LT(worst_force_error, 1e-6);  // F_a = Sn A (d - d0), total form
  EXPECT_EQ(sim.statistics().contacts, 0u);  // the spheres never touch physically
  EXPECT_TRUE(sim.bond_breaks().empty());
}

// (b) Pulled apart fast, the bond breaks in tension (criterion normal) with sigma >= sigma_c,
// at most one step's stress increment Sn v_rel dt beyond it. Then (c) the broken pair, sent
// back at each other, bounces with the contact restitution: plain Hertz-Mindlin.
TEST(BondsInLoop, PulledPairBreaksInTensionThenBouncesAsHertzMindlin) {
  omp_set_num_threads(1);
  const double sigma_c = 1e5, v = 0.5, e = 0.5;
  // dt = 0.02 T_R as in the head-on restitution test (HeadOnRestitution.EqualsInput).
  Simulation sim(test::scenario_from(pair_yaml(v, sigma_c, e, 0.02)));
  sim.initialise();
  ASSERT_EQ(sim.bonds().size(), 1u);
  for (int s = 0; s < 2000 && sim.bond_breaks().empty(); ++s) sim.step();
  ASSERT_EQ(sim.bond_breaks().size(), 1u);
  const BondBreak& b = sim.bond_breaks()[0];
  EXPECT_EQ(b.criterion, bond::BondFailure::normal);
  EXPECT_EQ(b.id_a, 0u);
  EXPECT_EQ(b.id_b, 1u);
  EXPECT_GE(b.normal_stress, sigma_c);
  const double step_increment = sn * 2.0 * v * sim.time_step();  // Pa per step, upper bound
  EXPECT_LE(b.normal_stress, sigma_c + step_increment);
  EXPECT_LT(b.shear_stress, 1e-6 * sigma_c);
  EXPECT_TRUE(sim.bonds().empty());
  std::printf("break at t = %.6g s, sigma/sigma_c = %.4f (one step adds %.3f)\n", b.time, b.normal_stress / sigma_c, step_increment / sigma_c);

  // (c) Reverse: approach at relative speed 0.5 m/s (the velocities in the store are the
  // half-step ones; the kick of the next step adds nothing: no bond, no contact).
  auto& p = sim.particles();
  const auto a = static_cast<std::size_t>(sim.index_of(0)), c = static_cast<std::size_t>(sim.index_of(1));
  const double approach = 0.5;
  p.velocity[a] = Vec3(0.5 * approach, 0, 0);
  p.velocity[c] = Vec3(-0.5 * approach, 0, 0);
  bool started = false;
  for (int s = 0; s < 200000; ++s) {
    sim.step();
    if (sim.statistics().contacts > 0) {
      started = true;
    } else if (started) {
      break;
    }
  }
  ASSERT_TRUE(started);
  const double rebound = (p.velocity[static_cast<std::size_t>(sim.index_of(1))] - p.velocity[static_cast<std::size_t>(sim.index_of(0))]).x();
  std::printf("restitution after break %.5f (input %.2f)\n", rebound / approach, e);
  EXPECT_NEAR(rebound / approach / e, 1.0, 0.02);  // 2 %
  EXPECT_EQ(sim.bond_breaks().size(), 1u);  // no re-bonding
}

// A bonded pair stays out of the neighbour list (the bond carries it; a fibre's spheres touch
// their bonded neighbours, and would be tested every step) and comes back in at the end of
// the step its bond breaks in, so the next contact pass sees it; with
// bonds.contact_while_bonded it stays in.
TEST(BondsInLoop, BondedPairLeavesTheNeighbourListAndComesBackWhenItBreaks) {
  omp_set_num_threads(1);
  for (const bool contact_while_bonded : {false, true}) {
    std::string yaml = pair_yaml(0.05, 2e4, 0.5, 0.2, 0.0);  // touching, moving apart slowly
    const std::string key = "bonds:\n";
    const auto at = yaml.find(key);
    ASSERT_NE(at, std::string::npos);
    if (contact_while_bonded) yaml.insert(at + key.size(), "  contact_while_bonded: true\n");
    Simulation sim(test::scenario_from(yaml));
    sim.initialise();
    ASSERT_EQ(sim.bonds().size(), 1u);
    const double skin = sim.neighbours().settings().skin;
    ASSERT_EQ(brute_force_pairs(sim.particles(), skin).size(), 1u);
    EXPECT_EQ(sim.neighbours().list().pair_count(), contact_while_bonded ? 1u : 0u);
    int steps = 0;
    for (; steps < 20000 && sim.bond_breaks().empty(); ++steps) sim.step();
    ASSERT_EQ(sim.bond_breaks().size(), 1u) << "contact_while_bonded " << contact_while_bonded;
    // The step that broke it rebuilt the list: the pair (still within reach + skin) is back.
    ASSERT_EQ(brute_force_pairs(sim.particles(), skin).size(), 1u);
    EXPECT_EQ(list_pairs(sim.particles(), sim.neighbours().list()), brute_force_pairs(sim.particles(), skin));
  }
}

namespace {

struct BlockRun {
  std::vector<double> values;  // position, velocity, angular velocity by id
  std::size_t formed = 0, intact = 0, broken = 0;
  std::vector<double> break_stresses;
};

// A lattice block of > 1024 spheres, bonded at t = 0 through contact radii 1.2 R, dropped
// at 0.5 m/s on the floor of a box: bonds break in compression (EDEM criterion) and shear.
std::string block_yaml() {
  test::Materials m;
  return test::materials_yaml(m, 7.9e10) + R"(
seed: 5
time: {duration_s: 1, rayleigh_fraction: 0.25}
walls:
  - {type: box, material: plate, min_m: [0, 0, 0], max_m: [0.024, 0.024, 0.1]}
particles:
  - material: ball
    fill: lattice
    jitter: 0.5
    radius: {distribution: uniform, min_m: 0.00095, max_m: 0.001}
    region: {type: box, min_m: [0, 0, 0], max_m: [0.024, 0.024, 0.024]}
    velocity_m_s: [0, 0, -0.5]
    contact_radius_scale: 1.2
bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 1e10, shear_stiffness_per_area_n_m3: 5e9, critical_normal_stress_pa: 1.5e5,
     critical_shear_stress_pa: 1.5e5, bonded_disk_scale: 0.5, damping_ratio: 0.05, break_criterion: edem_compatible}
bonds: {type: stem}
)";
}

BlockRun run_block(int threads) {
  omp_set_num_threads(threads);
  Simulation sim(test::scenario_from(block_yaml()));
  EXPECT_GE(sim.particles().size(), 1100u);
  sim.initialise();
  BlockRun out;
  out.formed = sim.bonds().size();
  sim.run_steps(2500);
  out.intact = sim.bonds().size();
  out.broken = sim.bond_breaks().size();
  for (const auto& b : sim.bond_breaks()) {
    out.break_stresses.push_back(b.normal_stress);
    out.break_stresses.push_back(b.shear_stress);
    out.break_stresses.push_back(b.time);
    out.break_stresses.push_back(static_cast<double>(b.id_a * 100000 + b.id_b));
  }
  for (ParticleId id = 0; id < sim.particles().size(); ++id) {
    const auto i = static_cast<std::size_t>(sim.index_of(id));
    for (const Vec3* v : {&sim.particles().position[i], &sim.particles().velocity[i], &sim.particles().angular_velocity[i]}) {
      out.values.insert(out.values.end(), v->data(), v->data() + 3);
    }
  }
  return out;
}

}  // namespace

// (d) Bitwise identical on 1 and 2 threads: trajectories, bond counts and the break log.
TEST(BondsInLoop, BondedBlockOneAndTwoThreadsAreBitwiseIdentical) {
  const BlockRun one = run_block(1);
  const BlockRun two = run_block(2);
  std::printf("bonds formed %zu, intact %zu, broken %zu\n", one.formed, one.intact, one.broken);
  EXPECT_GE(one.formed, 1024u);  // the bond pass runs threaded
  EXPECT_GT(one.broken, 10u);  // breaks happen
  EXPECT_GT(one.intact, 0u);  // and not every bond breaks
  EXPECT_EQ(one.formed, one.intact + one.broken);
  EXPECT_EQ(one.formed, two.formed);
  EXPECT_EQ(one.intact, two.intact);
  ASSERT_EQ(one.break_stresses.size(), two.break_stresses.size());
  EXPECT_EQ(std::memcmp(one.break_stresses.data(), two.break_stresses.data(), one.break_stresses.size() * sizeof(double)), 0);
  ASSERT_EQ(one.values.size(), two.values.size());
  EXPECT_EQ(std::memcmp(one.values.data(), two.values.data(), one.values.size() * sizeof(double)), 0);
}

// Contact-radius formation: nearest lattice neighbours (2.05 R < 2.4 R) bond, the diagonal
// ones (2.9 R) do not; formation at a later time forms them then.
TEST(BondsInLoop, ContactRadiusBondsNearestLatticeNeighboursAtTheFormationTime) {
  test::Materials m;
  const std::string yaml = test::materials_yaml(m) + R"(
time: {duration_s: 1}
gravity_m_s2: [0, 0, 0]
particles:
  - material: ball
    fill: lattice
    radius: {distribution: fixed, value_m: 0.001}
    region: {type: box, min_m: [0, 0, 0], max_m: [0.00615, 0.00615, 0.00615]}
    contact_radius_m: 0.0012
bond_types:
)" + bond_type_yaml("stem", sn, 1e9, 1e9) +
      "bonds: {type: stem, formation_time_s: 1e-4}\n";
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(yaml));
  ASSERT_EQ(sim.particles().size(), 27u);  // 3 x 3 x 3
  sim.initialise();
  EXPECT_FALSE(sim.bonds_formed());
  while (sim.time() < 1e-4 - 0.5 * sim.time_step()) sim.step();
  EXPECT_FALSE(sim.bonds_formed());
  sim.step();
  EXPECT_TRUE(sim.bonds_formed());
  EXPECT_EQ(sim.bonds().size(), 54u);  // 3 axes x 3 x 3 lines x 2 bonds
  // Each pair once, stored as (lower id, higher id); the store is in the pass's slab order.
  std::vector<std::pair<ParticleId, ParticleId>> pairs;
  for (std::size_t k = 0; k < sim.bonds().size(); ++k) {
    EXPECT_LT(sim.bonds().id_a[k], sim.bonds().id_b[k]);
    pairs.emplace_back(sim.bonds().id_a[k], sim.bonds().id_b[k]);
  }
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end());
}

// (e) A time step above the bonds' critical step is refused, naming the bond type and pair;
// the automatic step is at most bonds.time_step_fraction (0.2) of it.
TEST(BondsInLoop, TimeStepAboveTheBondLimitIsRefused) {
  const double stiff = 1e12;  // N/m^3: bond limit ~ 3e-6 s, below the Rayleigh time 1.7e-5 s
  test::Materials m;
  auto yaml = [&](const std::string& time) {
    return test::materials_yaml(m) + "time: " + time + R"(
gravity_m_s2: [0, 0, 0]
particles:
  - material: ball
    fill: list
    spheres:
      - {position_m: [-0.0011, 0, 0], radius_m: 0.001}
      - {position_m: [0.0011, 0, 0], radius_m: 0.001}
bond_types:
)" + bond_type_yaml("stiff", stiff, 1e9, 1e9) +
        "bonds:\n  list: [{ids: [1, 0], type: stiff}]\n";
  };
  std::string message;
  try {
    Simulation sim(test::scenario_from(yaml("{duration_s: 1, time_step_s: 1e-5}")));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("exceeds the critical time step"), std::string::npos) << message;
  EXPECT_NE(message.find("bond type 'stiff' between particles 0 and 1"), std::string::npos) << message;
  EXPECT_NE(message.find("force_time_step"), std::string::npos) << message;
  // Forced, it runs; automatic, it takes 0.2 of the bond limit (which is below 0.2 x Rayleigh).
  EXPECT_NO_THROW(Simulation(test::scenario_from(yaml("{duration_s: 1, time_step_s: 1e-5, force_time_step: true}"))));
  Simulation sim(test::scenario_from(yaml("{duration_s: 1}")));
  EXPECT_LT(sim.bond_time_step(), sim.rayleigh_time_step());
  EXPECT_DOUBLE_EQ(sim.time_step(), 0.2 * sim.bond_time_step());
  std::printf("bond limit %.4g s, Rayleigh %.4g s, dt %.4g s\n", sim.bond_time_step(), sim.rayleigh_time_step(), sim.time_step());
}

// Scenario keys: the resolved scenario round-trips bond types, bonds and contact radii; bad
// keys and ranges are refused with file:line.
TEST(BondsInLoop, ScenarioKeysRoundTripAndAreChecked) {
  const Scenario a = test::scenario_from(block_yaml());
  const std::string text = io::write_scenario(a);
  const Scenario b = io::read_scenario_string(text, "resolved");
  EXPECT_EQ(io::write_scenario(b), text);
  ASSERT_EQ(b.bond_types.size(), 1u);
  EXPECT_EQ(b.bond_types[0].break_criterion, bond::BreakCriterion::edem_compatible);
  EXPECT_EQ(b.bond_types[0].damping_ratio, 0.05);
  EXPECT_EQ(b.bonds.type, "stem");
  EXPECT_EQ(b.groups[0].contact_radius_scale, 1.2);
  const std::string listed = io::write_scenario(test::scenario_from(pair_yaml(0.1, 1e5)));
  EXPECT_NE(listed.find("ids: [0, 1]"), std::string::npos) << listed;
  EXPECT_EQ(io::write_scenario(io::read_scenario_string(listed, "again")), listed);

  auto error_of = [](const std::string& yaml) {
    try {
      io::read_scenario_string(yaml, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto replaced = [](std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
  };
  const std::string base = block_yaml();
  std::string e = error_of(replaced(base, "damping_ratio: 0.05", "damping: 0.05"));
  EXPECT_NE(e.find("bond_types[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
  e = error_of(replaced(base, "bonded_disk_scale: 0.5", "bonded_disk_scale: 1.5"));
  EXPECT_NE(e.find("bonded_disk_scale"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of(replaced(base, "bonds: {type: stem}", "bonds: {type: rachis}"));
  EXPECT_NE(e.find("unknown bond type 'rachis'"), std::string::npos) << e;
  e = error_of(replaced(base, "contact_radius_scale: 1.2", "contact_radius_scale: 0.9"));
  EXPECT_NE(e.find("contact_radius_scale"), std::string::npos) << e;
  e = error_of(replaced(base, "break_criterion: edem_compatible", "break_criterion: pfc"));
  EXPECT_NE(e.find("break_criterion"), std::string::npos) << e;
  e = error_of(replaced(base, "bonds: {type: stem}", "bonds: {list: [{ids: [3, 3], type: stem}]}"));
  EXPECT_NE(e.find("bonded to itself"), std::string::npos) << e;
}

TEST(BondsInLoop, OverlappingBondedSpheresStartStressFree) {
  // Organs are built of overlapping spheres (a rachis of 3 mm spheres every 2 mm). Bonded,
  // they must not push apart: no contact force between bonded pairs unless
  // bonds.contact_while_bonded is set, in which case the initial overlap is refused.
  test::Materials m;
  m.friction = 0.3;
  std::string yaml = test::materials_yaml(m) + R"(
gravity_m_s2: [0, 0, 0]
time: {duration_s: 1, rayleigh_fraction: 0.2}
bond_types:
  - {name: rachis, normal_stiffness_per_area_n_m3: 1.0e10, shear_stiffness_per_area_n_m3: 5.0e9,
     critical_normal_stress_pa: 1.0e7, critical_shear_stress_pa: 1.0e7, bonded_disk_scale: 0.8}
bonds:
  list: [{ids: [0, 1], type: rachis}, {ids: [1, 2], type: rachis}]
particles:
  - material: ball
    fill: list
    spheres:
      - {position_m: [0, 0, 0], radius_m: 0.0015}
      - {position_m: [0.002, 0, 0], radius_m: 0.0015}
      - {position_m: [0.004, 0, 0], radius_m: 0.0015}
)";
  Simulation sim(test::scenario_from(yaml));
  sim.run_steps(500);
  for (ParticleId id = 0; id < 3; ++id) {
    EXPECT_LT(sim.velocity(static_cast<std::size_t>(sim.index_of(id))).norm(), 1e-12) << id;
  }
  EXPECT_EQ(sim.statistics().contacts, 0u);
  const std::string with_contact = yaml.replace(yaml.find("bonds:\n"), 7, "bonds:\n  contact_while_bonded: true\n");
  Simulation pushing(test::scenario_from(with_contact));
  EXPECT_THROW(pushing.run_steps(1), InputError);  // 0.33 r initial overlap beyond the 0.3 limit
}

namespace {

// The bonded pair of pair_yaml (gap 0.2 mm, no gravity): sphere 0 at -x moving at v_a with
// spin w_a, sphere 1 at +x with v_b, w_b; explicit time step.
std::string moving_pair_yaml(const Vec3& v_a, const Vec3& v_b, const Vec3& w_a, const Vec3& w_b, double dt) {
  test::Materials m;
  m.friction = 0.0;
  const double x = radius + 1e-4;
  auto vec = [](const Vec3& u) { return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", u.x(), u.y(), u.z()); };
  return test::materials_yaml(m) +
      fmt::format(R"(
time: {{duration_s: 1.0, time_step_s: {}}}
gravity_m_s2: [0, 0, 0]
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [{}, 0, 0], radius_m: {}, velocity_m_s: {}, angular_velocity_rad_s: {}}}
      - {{position_m: [{}, 0, 0], radius_m: {}, velocity_m_s: {}, angular_velocity_rad_s: {}}}
bond_types:
{}bonds:
  list: [{{ids: [0, 1], type: glue}}]
)",
                  dt, -x, radius, vec(v_a), vec(w_a), x, radius, vec(v_b), vec(w_b), bond_type_yaml("glue", sn, 1e9, 1e9));
}

}  // namespace

// Simulation::energy() reports the bond's elastic energy: a pair stretched by delta holds
// 1/2 Sn A delta^2 (tolerance 1e-6: delta is 5e-4 of the centre distance, so the distance
// from positions carries round-off of 1e-16 / 5e-4 relative).
TEST(BondsInLoop, EnergyReportHoldsTheStretchedBondsEnergy) {
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(pair_yaml(0.0, 1e9)));
  sim.initialise();
  ASSERT_EQ(sim.bonds().size(), 1u);
  EXPECT_EQ(sim.energy().bond_elastic, 0.0);  // formed stress-free
  const double delta = 1e-6;
  sim.particles().position[static_cast<std::size_t>(sim.index_of(1))].x() += delta;
  const EnergyReport e = sim.energy();
  EXPECT_NEAR(e.bond_elastic / (0.5 * axial_stiffness() * delta * delta), 1.0, 1e-6);
  EXPECT_EQ(e.elastic, 0.0);  // no contact
  EXPECT_DOUBLE_EQ(e.total(), e.kinetic_translational + e.kinetic_rotational + e.gravitational + e.elastic + e.bond_elastic);
}

// Kinetic plus bond energy is conserved by an undamped bonded pair oscillating in one mode,
// and at the turning points all of it sits in the bond: axial (pulled apart), bending
// (counter-rotating about z, perpendicular to the axis: the disk faces do not slide) and
// twisting (counter-rotating about the axis). dt = T / 400 of the mode; velocity Verlet's
// energy error is of order (w dt)^2 / 8 = 3e-5, the tolerance 1e-3.
TEST(BondsInLoop, KineticPlusBondEnergyIsConservedInEachMode) {
  omp_set_num_threads(1);
  const double m = sphere_mass(), inertia = 0.4 * m * radius * radius;
  const bond::BondSection sec = bond::bond_section(disk_scale * radius);
  struct Mode {
    const char* name;
    Vec3 v_a, v_b, w_a, w_b;  // sphere 0 (at -x), sphere 1 (at +x)
    double omega;  // rad/s, angular frequency of the mode
  };
  const double k_b = sn * sec.second_moment, k_t = 0.5 * sn * sec.polar_moment;
  const std::vector<Mode> modes = {
      {"axial", Vec3(-0.01, 0, 0), Vec3(0.01, 0, 0), Vec3::Zero(), Vec3::Zero(), std::sqrt(axial_stiffness() / (0.5 * m))},
      {"bending", Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 5), Vec3(0, 0, -5), std::sqrt(2 * k_b / inertia)},
      {"twisting", Vec3::Zero(), Vec3::Zero(), Vec3(5, 0, 0), Vec3(-5, 0, 0), std::sqrt(2 * k_t / inertia)},
  };
  for (const Mode& mode : modes) {
    const double period = 2 * pi / mode.omega;
    Simulation sim(test::scenario_from(moving_pair_yaml(mode.v_a, mode.v_b, mode.w_a, mode.w_b, period / 400)));
    sim.initialise();
    const EnergyReport e0 = sim.energy();
    const double total0 = e0.total();
    ASSERT_GT(total0, 0.0) << mode.name;
    EXPECT_EQ(e0.bond_elastic, 0.0) << mode.name;
    double worst = 0.0, peak = 0.0;
    while (sim.time() < 2 * period) {
      sim.step();
      const EnergyReport e = sim.energy();
      worst = std::max(worst, std::abs(e.total() / total0 - 1.0));
      peak = std::max(peak, e.bond_elastic);
    }
    std::printf("%s: energy drift %.2e, peak bond energy / initial kinetic %.6f\n", mode.name, worst, peak / total0);
    EXPECT_LT(worst, 1e-3) << mode.name;
    EXPECT_NEAR(peak / total0, 1.0, 1e-3) << mode.name;
    EXPECT_EQ(sim.statistics().contacts, 0u) << mode.name;
    EXPECT_EQ(sim.bonds().size(), 1u) << mode.name;
  }
}

// Hertz energy is reported only for pairs that exert a contact force: two overlapping spheres
// (overlap 0.1 R) store it when free, not when bonded (no contact while bonded) nor when they
// are members of one rigid body (members do not collide).
TEST(BondsInLoop, EnergyReportHasNoContactEnergyForBondedOrSameBodyPairs) {
  omp_set_num_threads(1);
  test::Materials m;
  auto yaml = [&](const std::string& body, const std::string& bonds) {
    return test::materials_yaml(m) +
        fmt::format(R"(
gravity_m_s2: [0, 0, 0]
time: {{duration_s: 1, rayleigh_fraction: 0.2}}
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [0, 0, 0], radius_m: 0.001{}}}
      - {{position_m: [0.0019, 0, 0], radius_m: 0.001{}}}
{})",
                    body, body, bonds);
  };
  const std::string bonded = "bond_types:\n" + bond_type_yaml("glue", sn, 1e9, 1e9) + "bonds:\n  list: [{ids: [0, 1], type: glue}]\n";
  Simulation free_pair(test::scenario_from(yaml("", "")));
  Simulation bonded_pair(test::scenario_from(yaml("", bonded)));
  Simulation body(test::scenario_from(yaml(", body: 0", "")));
  for (Simulation* s : {&free_pair, &bonded_pair, &body}) s->initialise();
  const double r_eff = 0.5e-3, overlap = 1e-4;
  const PairParameters pp = free_pair.materials().pair(0, 0);
  EXPECT_NEAR(free_pair.energy().elastic / contact::hertz_elastic_energy(pp, r_eff, overlap), 1.0, 1e-9);
  EXPECT_EQ(bonded_pair.energy().elastic, 0.0);
  EXPECT_EQ(bonded_pair.energy().bond_elastic, 0.0);  // formed stress-free at the overlap
  EXPECT_EQ(body.energy().elastic, 0.0);
}
