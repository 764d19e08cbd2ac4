#pragma once
// flail's Hertz-Mindlin contact written as LAMMPS `pair_style granular` / `fix wall/gran
// granular` coefficients (Debian's LAMMPS 20220106), shared by the bonded-fibre benchmark
// (fibre_problem.hpp) and the rigid-clump pile (pile_lammps.hpp). bench/README.md gives the
// mapping and what differs.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "flail/material/material.hpp"

namespace flail::bench {

// Tsuji damping coefficient alpha(e) of LAMMPS pair granular (`damping tsuji`):
// eta_n = alpha sqrt(m* k_n), k_n = 4/3 E* a.
inline double tsuji_alpha(double e) {
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

// flail's normal damping 2 sqrt(5/6)|beta| sqrt(Sn m*), Sn = 2 E* a = 3/2 k_n, written as
// alpha sqrt(m* k_n): alpha = 2 sqrt(5/6) |beta| sqrt(3/2).
inline double flail_tsuji_alpha(double restitution) { return damping_factor_from_restitution(restitution) * std::sqrt(1.5); }

// The `e` to give LAMMPS' tsuji damping so that its alpha equals flail's for `restitution`
// (bisection; alpha is decreasing on (0, 1)).
inline double lammps_tsuji_restitution(double restitution) {
  const double target = flail_tsuji_alpha(restitution);
  double lo = 1e-3, hi = 1.0 - 1e-9;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// One pair's coefficients with the stiffnesses given directly (`hertz` k_n = 4/3 E*,
// `mindlin` k_t = 8 G*), so that no LAMMPS mixing rule enters: pair styles mix E and nu one
// way, wall/gran another. Tangential damping x_t eta_n with x_t = sqrt(St / Sn) =
// sqrt(4 G* / E*), flail's. Rolling: flail's standard rolling torque (mu_r R_i F_n against the
// relative spin) has no LAMMPS twin; `sds` with the same cap mu_roll R* F_n = mu_r R_i F_n
// (mu_roll = mu_r R_i / R*) and the spring `rolling_stiffness` stands in for it, or none.
inline std::string lammps_granular_model(const PairParameters& p, double radius_over_effective = 1.0, double rolling_stiffness = 0.0) {
  std::string model = fmt::format("hertz {:.17g} {:.17g} tangential mindlin {:.17g} {:.17g} {:.17g} damping tsuji", 4.0 / 3.0 * p.effective_youngs,
                                  lammps_tsuji_restitution(p.restitution), 8.0 * p.effective_shear, p.tangential_damping_scale, p.static_friction);
  if (p.rolling_friction > 0.0 && rolling_stiffness > 0.0) {
    model += fmt::format(" rolling sds {:.17g} 0.0 {:.17g}", rolling_stiffness, p.rolling_friction * radius_over_effective);
  }
  return model;
}

}  // namespace flail::bench
