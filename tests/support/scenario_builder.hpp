#pragma once
// Small helpers for tests: scenarios from YAML text, one material pair, explicit spheres.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "flail/core/rng.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

namespace flail::test {

struct Materials {
  double density = 2500.0;
  double poisson = 0.25;
  double shear = 1.0e8;
  double restitution = 0.5;
  double friction = 0.5;
  double rolling = 0.0;
};

// YAML for a scenario with material "ball" and wall material "plate" (the same intrinsic
// values unless given), interactions ball-ball and ball-plate with the same parameters.
inline std::string materials_yaml(const Materials& m, double plate_shear = 0.0) {
  const double g_plate = plate_shear > 0.0 ? plate_shear : m.shear;
  return fmt::format(R"(materials:
  - {{name: ball, density_kg_m3: {}, poisson_ratio: {}, shear_modulus_pa: {}}}
  - {{name: plate, density_kg_m3: 7850, poisson_ratio: {}, shear_modulus_pa: {}}}
interactions:
  - {{materials: [ball, ball], restitution: {}, static_friction: {}, rolling_friction: {}}}
  - {{materials: [ball, plate], restitution: {}, static_friction: {}, rolling_friction: {}}}
)",
                     m.density, m.poisson, m.shear, m.poisson, g_plate, m.restitution, m.friction, m.rolling, m.restitution, m.friction, m.rolling);
}

// Static Hertz overlap of a sphere of material m (radius r) resting on a steel plate
// (G = 7.9e10 Pa) under a normal load of its weight times g_normal:
//   m g = 4/3 E* sqrt(r) d^(3/2)  =>  d = (3 m g / (4 E* sqrt(r)))^(2/3)
inline double resting_overlap(const Materials& m, double r, double g_normal = 9.81) {
  const PairParameters pp = mix(Material{"", m.density, m.poisson, m.shear}, Material{"", 7850, m.poisson, 7.9e10}, Interaction{});
  const double mass = m.density * 4.0 / 3.0 * pi * r * r * r;
  return std::pow(3.0 * mass * g_normal / (4.0 * pp.effective_youngs * std::sqrt(r)), 2.0 / 3.0);
}

inline Scenario scenario_from(const std::string& yaml) { return io::read_scenario_string(yaml, "<test scenario>"); }

}  // namespace flail::test
