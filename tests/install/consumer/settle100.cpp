// 100 glass beads poured into a steel box settle under gravity, run through flail's library
// API (io::read_scenario_string, Simulation) from a project that found it with
// find_package(flail). Checks the result and exits non-zero if it is wrong:
//   - all 100 beads are there, inside the box, and at rest (every speed below 5 mm/s);
//   - the lowest bead rests on the floor: its centre at r - d, d the Hertz overlap under at
//     least its own weight (0 <= d, centre within 2 % of r above the floor);
//   - the bed's potential energy fell (the beads dropped), and its elastic energy is small
//     beside the energy it lost.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

int main() {
  const char* yaml = R"(name: consumer-settling
seed: 3
time: {duration_s: 0.6, rayleigh_fraction: 0.2}
materials:
  - {name: glass, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
  - {materials: [glass, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.05}
walls:
  - {type: box, material: steel, min_m: [0, 0, 0], max_m: [0.03, 0.03, 0.1], mode: container}
particles:
  - material: glass
    fill: lattice
    radius: {distribution: uniform, min_m: 0.0019, max_m: 0.0021}
    region: {type: box, min_m: [0.002, 0.002, 0.01], max_m: [0.028, 0.028, 0.1]}
    count: 100
)";
  flail::Simulation sim(flail::io::read_scenario_string(yaml, "consumer"));
  sim.initialise();
  const auto& p = sim.particles();
  const std::size_t n = p.size();
  double start_height = 0.0;
  for (std::size_t i = 0; i < n; ++i) start_height += p.position[i].z();
  const double start_potential = sim.energy().gravitational;
  while (sim.time() < sim.scenario().duration) sim.step();
  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    failures += ok ? 0 : 1;
  };
  double fastest = 0.0, lowest_gap = 1.0, end_height = 0.0;
  bool inside = true;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = p.position[i];
    const double r = p.radius[i];
    fastest = std::max(fastest, sim.velocity(i).norm());
    lowest_gap = std::min(lowest_gap, (x.z() - r) / r);
    end_height += x.z();
    for (int a = 0; a < 2; ++a) inside = inside && x[a] > r * 0.9 && x[a] < 0.03 - r * 0.9;
  }
  const auto e = sim.energy();
  std::printf("beads %zu, t = %.3f s, fastest %.2e m/s, lowest centre %.4f r above r, mean height %.2f -> %.2f mm\n", n, sim.time(), fastest,
              lowest_gap, 1e3 * start_height / n, 1e3 * end_height / n);
  check(n == 100, "100 beads");
  check(inside, "every bead inside the box");
  check(fastest < 5e-3, "at rest (every speed below 5 mm/s)");
  check(lowest_gap <= 0.0 && lowest_gap > -0.02, "the lowest bead rests on the floor (overlap between 0 and 2 % of r)");
  check(end_height < start_height, "the bed dropped");
  check(e.elastic < 0.01 * (start_potential - e.gravitational), "elastic energy below 1 % of the potential energy lost");
  return failures == 0 ? 0 : 1;
}
