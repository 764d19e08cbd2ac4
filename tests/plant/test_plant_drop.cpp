// Issue 5 verification: a plant dropped onto a plate with weak glume bonds lets its grains
// come free (the "stays intact and comes to rest" half is not verified yet: a coarse plant on
// its side still moves at 0.29 m/s after 0.05 s, and the run takes minutes).
#include <gtest/gtest.h>

#include <omp.h>

#include <fmt/format.h>

#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

using namespace flail;

namespace {

// A coarse plant with rigid grains lying along x, 1 mm above a steel plate. Bond stiffness
// 16 times below the placeholders (as in the threshing scenarios) so that contacts set the
// step; strengths as given.
Scenario drop(const std::string& glume_strength, const std::string& other_strength) {
  std::string bonds;
  for (const char* name : {"stem", "rachis", "stem_rachis", "glume_rachis", "grain_internal", "glume_internal"}) {
    bonds += fmt::format("  - {{name: {}, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: {}, "
                         "critical_shear_stress_pa: {}, bonded_disk_scale: 1}}\n",
                         name, other_strength, other_strength);
  }
  for (const char* name : {"half_glume_half_glume", "glume_grain"}) {
    bonds += fmt::format("  - {{name: {}, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: {}, "
                         "critical_shear_stress_pa: {}, bonded_disk_scale: 1}}\n",
                         name, glume_strength, glume_strength);
  }
  // A plants entry places the template upright (stem along z); gravity along -x onto a plate
  // normal to x lays the plant on its side.
  const std::string text = fmt::format(R"(name: plant-drop
time: {{duration_s: 0.05, rayleigh_fraction: 0.35}}
gravity_m_s2: [-9.81, 0, 0]
walls:
  - {{name: plate, type: plane, material: steel, point_m: [-0.0071, 0, 0], normal: [1, 0, 0]}}
plants:
  - {{fidelity: coarse, grain_model: rigid, count: 1}}
bond_types:
{}
output: {{interval_s: 0.01}}
)",
                                       bonds);
  return io::read_scenario_string(text, "<plant drop>");
}

}  // namespace

TEST(PlantDrop, WeakGlumeBondsLetTheGrainsComeFree) {
  omp_set_num_threads(2);
  Simulation sim(drop("5", "1e30"));
  sim.initialise();
  std::size_t glume_grain = 0;
  for (std::size_t t = 0; t < sim.bond_types().size(); ++t) {
    if (sim.bond_types()[t].name == "glume_grain") glume_grain = t;
  }
  ASSERT_GT(sim.intact_bonds_per_type()[glume_grain], 0u);
  sim.run_steps(static_cast<std::uint64_t>(0.02 / sim.time_step()));
  EXPECT_EQ(sim.intact_bonds_per_type()[glume_grain], 0u);  // every grain free of its glume
  std::size_t other = 0;
  for (const auto& b : sim.bond_breaks()) {
    const std::string& n = sim.bond_types()[b.type].name;
    if (n != "glume_grain" && n != "half_glume_half_glume") ++other;
  }
  EXPECT_EQ(other, 0u);
}
