// Issue 5 verification: a plant dropped onto a plate with breakage off stays intact and comes
// to rest; with weak glume bonds its grains come free.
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
Scenario drop(const std::string& glume_strength, const std::string& other_strength, double duration = 0.05, const std::string& extra = "",
              double damping_ratio = 0.0) {
  std::string bonds;
  for (const char* name : {"stem", "rachis", "stem_rachis", "glume_rachis", "grain_internal", "glume_internal"}) {
    bonds += fmt::format(
        "  - {{name: {}, normal_stiffness_per_area_n_m3: 6.25e8, shear_stiffness_per_area_n_m3: 3.125e8, critical_normal_stress_pa: {}, "
        "critical_shear_stress_pa: {}, bonded_disk_scale: 1, damping_ratio: {}}}\n",
        name, other_strength, other_strength, damping_ratio);
  }
  for (const char* name : {"half_glume_half_glume", "glume_grain"}) {
    bonds += fmt::format(
        "  - {{name: {}, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, critical_normal_stress_pa: {}, "
        "critical_shear_stress_pa: {}, bonded_disk_scale: 1, damping_ratio: {}}}\n",
        name, glume_strength, glume_strength, damping_ratio);
  }
  // A plants entry places the template upright (stem along z); gravity along -x onto a plate
  // normal to x lays the plant on its side.
  const std::string text = fmt::format(R"(name: plant-drop
time: {{duration_s: {}, rayleigh_fraction: 0.35}}
gravity_m_s2: [-9.81, 0, 0]
walls:
  - {{name: plate, type: plane, material: steel, point_m: [-0.0071, 0, 0], normal: [1, 0, 0]}}
plants:
  - {{fidelity: coarse, grain_model: rigid, count: 1}}
bond_types:
{}
output: {{interval_s: 0.01}}
{}
)",
                                       duration, bonds, extra);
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

// Breakage off (bonds.breakable: false) and organ damping (bond damping ratio 0.3; without
// it the bonded organs keep ringing, only contacts dissipate): the plant falls about 1 mm
// onto the plate, turns onto its stable side and settles. Measured (0.15 s): kinetic energy
// 0.6 % of its peak and still falling (halved over the last 20 ms).
TEST(PlantDrop, IntactPlantComesToRestOnThePlate) {
  omp_set_num_threads(2);
  const double duration = 0.15;
  Simulation sim(drop("5", "5", duration, "bonds: {breakable: false}", 0.3));
  sim.initialise();
  const std::size_t bonds = sim.bonds().size();
  ASSERT_GT(bonds, 8000u);  // a coarse plant: 8 976 bonds
  double peak = 0.0, at_120ms = 0.0;
  const auto steps = static_cast<std::uint64_t>(duration / sim.time_step());
  const std::uint64_t chunk = steps / 150;  // every 1 ms
  while (sim.step_count() + chunk <= steps) {
    sim.run_steps(chunk);
    const double e = sim.energy().kinetic_translational + sim.energy().kinetic_rotational;
    peak = std::max(peak, e);
    if (at_120ms == 0.0 && sim.time() >= 0.12) at_120ms = e;
  }
  const double end = sim.energy().kinetic_translational + sim.energy().kinetic_rotational;
  // Intact: no bond broke although a 5 Pa strength would break any loaded bond.
  EXPECT_EQ(sim.bonds().size(), bonds);
  EXPECT_TRUE(sim.bond_breaks().empty());
  // At rest: below 1 % of the peak kinetic energy, and still losing energy.
  EXPECT_LT(end, 0.01 * peak) << "peak " << peak << " J, end " << end << " J";
  EXPECT_LT(end, at_120ms);
  // Lying on the plate (x = -0.0071 m): its lowest sphere touches it, none is below it.
  const auto& p = sim.particles();
  double lowest = 1.0, momentum = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lowest = std::min(lowest, p.position[i].x() - p.radius[i]);
    mass += p.mass(i);
    momentum += p.mass(i) * p.velocity[i].norm();
  }
  EXPECT_NEAR(lowest, -0.0071, 2e-4);
  EXPECT_LT(momentum / mass, 0.02);  // mass-weighted mean speed, m/s
  std::printf("[measured] peak kinetic energy %.3g J, at 0.12 s %.3g J, at %.2f s %.3g J (%.2f %% of the peak); mean speed %.3g m/s\n", peak,
              at_120ms, sim.time(), end, 100.0 * end / peak, momentum / mass);
}
