// The neighbour list's rebuild criterion in the loop (neighbour_list.hpp): a rebuild is due
// when the displacements since the last one no longer fit in a ball of radius skin/2 (pairs)
// or some particle moved a whole skin (walls), not whenever a particle moved skin/2. A gas
// carried at 3 m/s across its box, its spheres also moving at 0.5 m/s against each other:
// every step, the contact pass finds exactly the touching pairs of the O(N^2) search and the
// touching walls of a direct test, on 1 and 2 threads, with fewer rebuilds than the old
// criterion would take. The gas starts in the near part of a long box and reaches the far
// wall towards the end; it touches the side walls throughout.
#include <gtest/gtest.h>

#include <omp.h>

#include "flail/core/error.hpp"
#include "flail/neighbour/neighbour_list.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {
// 1 000 spheres of 0.8-1 mm without gravity in a closed box `length` x `width` x `width`, at random
// in the part of it from x = `fill_from` to `fill_to`.
std::string gas_scenario(double skin, double length, double width, double fill_from, double fill_to) {
  test::Materials m;
  m.restitution = 0.9;
  return test::materials_yaml(m) +
      fmt::format(R"(
seed: 11
time: {{duration_s: 1, rayleigh_fraction: 0.2}}
gravity_m_s2: [0, 0, 0]
neighbour: {{skin_m: {}}}
walls:
  - {{type: box, material: plate, min_m: [0, 0, 0], max_m: [{}, {}, {}]}}
particles:
  - material: ball
    fill: random
    count: 1000
    radius: {{distribution: uniform, min_m: 0.0008, max_m: 0.001}}
    region: {{type: box, min_m: [{}, 0, 0], max_m: [{}, {}, {}]}}
)",
                  skin, length, width, width, fill_from, fill_to, width, width);
}
}  // namespace

TEST(RebuildCriterion, ADriftingGasMissesNoContactWithFewerRebuilds) {
  const double length = 0.05, width = 0.025, skin = 0.2e-3;
  const std::string yaml = gas_scenario(skin, length, width, 0.02, 0.045);
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation sim(test::scenario_from(yaml));
    Rng rng(3);
    const Vec3 drift(3.0, 0.0, 0.0);
    for (std::size_t i = 0; i < sim.particles().size(); ++i) sim.particles().velocity[i] = drift + 0.5 * rng.unit_vector();
    const int steps = 600;
    double furthest = 0.0;  // summed largest displacement per step: what the old criterion counts
    std::size_t touching_seen = 0, walls_seen = 0, far_wall = 0;
    for (int s = 0; s < steps; ++s) {
      std::vector<Vec3> before(sim.particles().position.begin(), sim.particles().position.end());
      std::vector<ParticleId> ids(sim.particles().id.begin(), sim.particles().id.end());
      sim.step();
      const ParticleStore& p = sim.particles();
      double largest = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<std::size_t>(sim.index_of(ids[i]));
        largest = std::max(largest, (p.position[k] - before[i]).norm());
      }
      furthest += largest;
      // The contacts at x(n+1): pairs closer than the sum of their radii, faces closer than r.
      const std::size_t touching = brute_force_pairs(p, 0.0).size();
      std::size_t walls = 0;
      const Vec3 upper(length, width, width);
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int a = 0; a < 3; ++a) walls += (p.position[i][a] < p.radius[i] ? 1u : 0u) + (upper[a] - p.position[i][a] < p.radius[i] ? 1u : 0u);
      ASSERT_EQ(sim.statistics().contacts, touching) << "step " << s << ", " << threads << " thread(s)";
      ASSERT_EQ(sim.statistics().wall_contacts, walls) << "step " << s << ", " << threads << " thread(s)";
      touching_seen += touching;
      walls_seen += walls;
      for (std::size_t i = 0; i < p.size(); ++i) far_wall += length - p.position[i].x() < p.radius[i] ? 1u : 0u;
    }
    EXPECT_GT(touching_seen, 1000u);
    EXPECT_GT(walls_seen, 1000u);
    EXPECT_GT(far_wall, 10u);  // the gas reached the far wall
    std::printf("time %.3g s\n", sim.time());
    // The old criterion rebuilds at least once per skin/2 of the largest displacement.
    const double old_rebuilds = furthest / (0.5 * skin);
    std::printf("%d thread(s): %zu rebuilds, the old criterion at least %.0f\n", threads, sim.neighbours().rebuild_count(), old_rebuilds);
    EXPECT_LT(static_cast<double>(sim.neighbours().rebuild_count()), 0.75 * old_rebuilds);
  }
  omp_set_num_threads(saved);
}

// Simulation::change_skin (the benchmarks time one state at several skins): the next step
// rebuilds every list with the new skin, so the contact pass still finds exactly the touching
// pairs. A larger skin with the old list kept would let the criterion wait for displacements
// the list does not cover, and contacts would be missed. The same gas, the skin tripled
// half way; afterwards the larger skin rebuilds less often.
TEST(RebuildCriterion, AChangedSkinRebuildsAtOnceAndMissesNoContact) {
  const double skin = 0.2e-3;
  const std::string yaml = gas_scenario(skin, 0.025, 0.025, 0.0, 0.025);
  Simulation sim(test::scenario_from(yaml));
  Rng rng(5);
  for (std::size_t i = 0; i < sim.particles().size(); ++i) sim.particles().velocity[i] = 0.5 * rng.unit_vector();
  std::size_t touching_seen = 0, rebuilds_before = 0;
  for (int s = 0; s < 600; ++s) {
    if (s == 300) {
      rebuilds_before = sim.neighbours().rebuild_count();
      EXPECT_THROW(sim.change_skin(0.0), InputError);
      sim.change_skin(3.0 * skin);
    }
    sim.step();
    if (s == 300) {
      EXPECT_EQ(sim.neighbours().rebuild_count(), rebuilds_before + 1) << "the step after the change rebuilds";
      EXPECT_EQ(sim.scenario().skin, 3.0 * skin);
      EXPECT_EQ(sim.neighbours().settings().skin, 3.0 * skin);
    }
    const std::size_t touching = brute_force_pairs(sim.particles(), 0.0).size();
    ASSERT_EQ(sim.statistics().contacts, touching) << "step " << s;
    touching_seen += touching;
  }
  EXPECT_GT(touching_seen, 1000u);
  const std::size_t after = sim.neighbours().rebuild_count() - rebuilds_before;
  std::printf("rebuilds: %zu in the 300 steps at the skin, %zu in the 300 at three times it\n", rebuilds_before, after);
  EXPECT_LT(after, rebuilds_before);
}
