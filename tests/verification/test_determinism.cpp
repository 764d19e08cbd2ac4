// Same scenario and seed: bitwise-identical trajectories on 1 and 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>
#include <sstream>

#include "scenario_builder.hpp"

using namespace flail;

namespace {

struct State {
  std::vector<double> values;  // position, velocity, angular velocity by id
  Simulation::PairPassCounts passes;
  std::size_t candidates = 0;  // candidate pairs in the list at the end
};

struct Options {
  double prune_fraction = 0.25;  // neighbour.prune_fraction
  double speed = 0.3;  // m/s, downwards at the start
  std::size_t min_contacts = 100;  // expected at the end at least
};

State run(int threads, const std::string& rolling_model, bool drum = false, Options o = {}) {
  omp_set_num_threads(threads);
  test::Materials m;
  m.rolling = 0.05;
  const std::string yaml = test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
seed: 11
time: {{duration_s: 1, rayleigh_fraction: 0.25}}
contact: {{rolling_model: {}}}
neighbour: {{prune_fraction: {}}}
walls:
  - {{type: box, material: plate, min_m: [0, 0, 0], max_m: [0.04, 0.04, 0.2]}}
{}
particles:
  - material: ball
    fill: lattice
    jitter: 0.5
    radius: {{distribution: normal, mean_m: 0.001, std_m: 0.0001}}
    region: {{type: box, min_m: [0, 0, 0], max_m: [0.04, 0.04, 0.035]}}
    velocity_m_s: [0, 0, {}]
)",
                  rolling_model, o.prune_fraction,
                  drum ? R"(  - name: turntable
    type: mesh
    material: plate
    primitive: {shape: plate, centre_m: [0.02, 0.02, 0.0001], normal: [0, 0, 1], length_m: 0.04, width_m: 0.04}
    motion: [{type: rotation, axis_point_m: [0.02, 0.02, 0], axis: [0, 0, 1], speed_rpm: 120}])"
                       : "",
                  -o.speed);
  Simulation sim(test::scenario_from(yaml));
  EXPECT_GE(sim.particles().size(), parallel_threshold);  // the threaded path runs
  sim.run_steps(3000);
  EXPECT_GT(sim.statistics().contacts, o.min_contacts);  // the pair path is exercised
  if (drum) {
    EXPECT_GT(sim.statistics().wall_contacts, 20u);  // and the mesh path
  }
  State s;
  for (ParticleId id = 0; id < sim.particles().size(); ++id) {
    const auto i = static_cast<std::size_t>(sim.index_of(id));
    for (const Vec3* v : {&sim.particles().position[i], &sim.particles().velocity[i], &sim.particles().angular_velocity[i]}) {
      s.values.insert(s.values.end(), v->data(), v->data() + 3);
    }
  }
  s.passes = sim.pair_pass_counts();
  s.candidates = sim.neighbours().list().partner.size();
  return s;
}

}  // namespace

class Determinism : public ::testing::TestWithParam<const char*> {};

TEST_P(Determinism, OneAndTwoThreadsAreBitwiseIdentical) {
  const State one = run(1, GetParam());
  const State two = run(2, GetParam());
  ASSERT_EQ(one.values.size(), two.values.size());
  EXPECT_EQ(std::memcmp(one.values.data(), two.values.data(), one.values.size() * sizeof(double)), 0);
  // And a second run on two threads repeats itself.
  const State again = run(2, GetParam());
  EXPECT_EQ(std::memcmp(two.values.data(), again.values.data(), two.values.size() * sizeof(double)), 0);
}

INSTANTIATE_TEST_SUITE_P(RollingModels, Determinism, ::testing::Values("standard", "type_c"));

TEST(Determinism, RotatingMeshOneAndTwoThreadsAreBitwiseIdentical) {
  const State one = run(1, "standard", true);
  const State two = run(2, "standard", true);
  ASSERT_EQ(one.values.size(), two.values.size());
  EXPECT_EQ(std::memcmp(one.values.data(), two.values.data(), one.values.size() * sizeof(double)), 0);
}

// Pruned contact passes (neighbour.prune_fraction) test only the pairs a full pass found
// within the margin, while no gap can have closed by it: they must find every contact a full
// pass finds, in the same order, so the trajectories are bitwise those of a run that tests
// every candidate at every step. Checked for a slow settling bed and for one hit at 3 m/s
// (layers thrown back into those still falling: closing speeds of several m/s), on 1 and 2
// threads, with the default margin and the widest one; and the pruned runs must have pruned.
TEST(Determinism, PrunedContactPassesGiveTheTrajectoriesOfFullPasses) {
  for (const double speed : {0.3, 3.0}) {
    SCOPED_TRACE(speed);
    const std::size_t contacts = speed < 1.0 ? 100 : 10;  // the fast bed has flown apart by the end
    const State full = run(1, "standard", false, {0.0, speed, contacts});
    const State pruned = run(2, "standard", false, {0.25, speed, contacts});
    const State widest = run(1, "standard", false, {1.0, speed, contacts});
    ASSERT_EQ(full.values.size(), pruned.values.size());
    ASSERT_EQ(full.values.size(), widest.values.size());
    EXPECT_EQ(std::memcmp(full.values.data(), pruned.values.data(), full.values.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(full.values.data(), widest.values.data(), full.values.size() * sizeof(double)), 0);
    EXPECT_EQ(full.passes.pruned, 0u);
    EXPECT_GT(full.passes.full, 3000u);
    EXPECT_GT(widest.passes.pruned, pruned.passes.pruned);
    EXPECT_GT(pruned.passes.pruned, 300u);
    if (speed < 1.0) {  // the settling bed: most passes pruned, each testing well under the list
      EXPECT_GT(pruned.passes.pruned, pruned.passes.full);
      EXPECT_LT(static_cast<double>(pruned.passes.pruned_tests) / static_cast<double>(pruned.passes.pruned),
                0.8 * static_cast<double>(pruned.candidates));
    }
  }
}

// A checkpoint (Simulation::write_state) resumes bitwise: 400 steps, a checkpoint, 400 more
// in a fresh simulation read from it, against 800 uninterrupted. A version 1 checkpoint (one
// displacement bound, of every particle; written before the rebuild criterion's spread)
// still reads, its bound taken for both, and runs on; anything else is refused.
TEST(Checkpoint, ResumesBitwiseAndReadsVersionOne) {
  omp_set_num_threads(2);
  test::Materials m;
  const std::string yaml = test::materials_yaml(m) + R"(
seed: 5
time: {duration_s: 1, rayleigh_fraction: 0.25}
walls:
  - {type: box, material: plate, min_m: [0, 0, 0], max_m: [0.03, 0.03, 0.1]}
particles:
  - material: ball
    fill: lattice
    jitter: 0.5
    radius: {distribution: fixed, value_m: 0.001}
    region: {type: box, min_m: [0, 0, 0], max_m: [0.03, 0.03, 0.03]}
    velocity_m_s: [0.2, 0, -0.5]
)";
  auto values = [](const Simulation& sim) {
    std::vector<double> out;
    for (ParticleId id = 0; id < sim.particles().size(); ++id) {
      const auto i = static_cast<std::size_t>(sim.index_of(id));
      for (const Vec3* v : {&sim.particles().position[i], &sim.particles().velocity[i]}) out.insert(out.end(), v->data(), v->data() + 3);
    }
    return out;
  };
  Simulation straight(test::scenario_from(yaml));
  straight.run_steps(800);
  Simulation first(test::scenario_from(yaml));
  first.run_steps(400);
  std::stringstream state;
  first.write_state(state);
  const std::string bytes = state.str();
  Simulation resumed(test::scenario_from(yaml));
  std::stringstream in(bytes);
  resumed.read_state(in);
  resumed.run_steps(400);
  ASSERT_GT(straight.statistics().contacts, 100u);
  EXPECT_GT(straight.neighbours().rebuild_count(), 3u);
  const auto a = values(straight), b = values(resumed);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);

  // Version 1: its magic at both ends and one bound where version 2 has two bounds and the
  // reference velocity (after the magic, count, dt, steps, time and two flags: byte 42); the
  // bound kept is the larger, every displacement's.
  std::string v1 = bytes;
  const std::uint64_t magic1 = 0x31544e5054484346ULL;
  std::string magic_le(8, '\0');
  std::memcpy(magic_le.data(), &magic1, 8);
  double spread = 0.0, largest = 0.0;
  std::memcpy(&spread, v1.data() + 42, 8);
  std::memcpy(&largest, v1.data() + 50, 8);
  EXPECT_GE(largest, spread);
  v1.erase(42, 8);  // the spread bound
  v1.erase(50, 24);  // the reference velocity
  v1.replace(0, 8, magic_le);
  v1.replace(v1.size() - 8, 8, magic_le);
  Simulation old(test::scenario_from(yaml));
  std::stringstream in1(v1);
  old.read_state(in1);
  EXPECT_EQ(old.step_count(), 400u);
  old.run_steps(400);
  EXPECT_EQ(old.particles().size(), straight.particles().size());
  // The same bed (its rebuilds may come at other steps: the same contacts within round-off).
  EXPECT_NEAR(static_cast<double>(old.statistics().contacts), static_cast<double>(straight.statistics().contacts),
              0.02 * static_cast<double>(straight.statistics().contacts));

  std::string bad = bytes;
  bad[0] = 'X';
  Simulation refused(test::scenario_from(yaml));
  std::stringstream in2(bad);
  EXPECT_THROW(refused.read_state(in2), std::runtime_error);
}
