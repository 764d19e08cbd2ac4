// The health pass (health.hpp): the divergence checks (NaN, runaway overlap) and their diagnosis.
#include "flail/sim/health.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail {

HealthCheck::Settings HealthCheck::settings_of(const SimulationSpec& s) {
  Settings h;
  h.source = s.source;
  h.max_overlap_fraction = s.max_overlap_fraction;
  for (const auto& w : s.walls) {
    h.wall_names.push_back(w.name);
    h.wall_materials.push_back(w.material);
  }
  return h;
}

void HealthCheck::record_pass(std::size_t contacts, std::size_t wall_contacts, const WorstOverlap& worst, const WorstOverlap& mesh_worst) {
  stats_.contacts = contacts;
  stats_.wall_contacts = wall_contacts;
  worst_ = worst;
  if (mesh_worst.fraction > worst_.fraction) worst_ = mesh_worst;
  stats_.max_overlap_fraction = worst_.fraction;
}

void HealthCheck::check(const Moment& now, const View& v) const {
  if (non_finite_ >= 0) {
    throw DivergenceError(fmt::format("diverged at t = {:.6g} s (step {}): particle {} has a non-finite position or velocity", now.time, now.steps,
                                      v.particles.id[static_cast<std::size_t>(non_finite_)]));
  }
  const double limit = settings.max_overlap_fraction;
  if (now.steps == 0 && stats_.max_overlap_fraction > limit) {
    // Not a blow-up: the initial state is wrong (a fill region crossing a wall, say).
    throw InputError(
        fmt::format("{}: particles: at t = 0 {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
                    "check that the fill regions and listed spheres lie inside the walls and do not overlap",
                    settings.source, worst_contact(), stats_.max_overlap_fraction, limit));
  }
  if (stats_.max_overlap_fraction > limit) {
    throw DivergenceError(fmt::format(
        "diverged at t = {:.6g} s (step {}): {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
        "the time step {:.3g} s is probably too large for the impact speeds (Rayleigh time {:.3g} s){}",
        now.time, now.steps, worst_contact(), stats_.max_overlap_fraction, limit, now.time_step, now.rayleigh, contact_step_hint(now, v)));
  }
}

std::string HealthCheck::worst_contact() const {
  if (!worst_.with_wall) return fmt::format("particles {} and {}", worst_.a, worst_.b);
  const std::string wall = worst_.wall < settings.wall_names.size() ? settings.wall_names[worst_.wall] : std::string("?");
  return fmt::format("particle {} and the wall '{}'", worst_.a, wall);
}

// The stable step of the worst contact on its own: a mass m on the tangent Hertz stiffness
// Sn = 2 E* sqrt(R* dn) at the overlap reached, with its viscous damping (ratio zeta), is
// stable under central differences for dt < 2 / omega (sqrt(1 + zeta^2) - zeta),
// omega = sqrt(Sn / m). Sn grows with the overlap, so a light particle pressed deep into a
// hard part (or between two) needs a smaller step than the Rayleigh estimate, which assumes
// small overlaps.
std::string HealthCheck::contact_step_hint(const Moment& now, const View& v) const {
  const ParticleStore& p = v.particles;
  constexpr Index absent = std::numeric_limits<Index>::max();
  const auto index_of = [&](ParticleId id) -> long {
    if (id >= v.index_by_id.size() || v.index_by_id[id] == absent) return -1;
    return static_cast<long>(v.index_by_id[id]);
  };
  const long ia = index_of(worst_.a);
  if (ia < 0) return {};
  const auto a = static_cast<std::size_t>(ia);
  double r_eff = p.radius[a], r_small = p.radius[a], m_light = p.mass(a);
  MaterialIndex other = p.material[a];
  if (worst_.with_wall) {
    if (worst_.wall >= settings.wall_materials.size() || !v.materials.contains(settings.wall_materials[worst_.wall])) return {};
    other = v.materials.index_of(settings.wall_materials[worst_.wall]);
  } else {
    const long ib = index_of(worst_.b);
    if (ib < 0) return {};
    const auto b = static_cast<std::size_t>(ib);
    r_eff = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
    r_small = std::min(p.radius[a], p.radius[b]);
    m_light = std::min(m_light, p.mass(b));
    other = p.material[b];
  }
  const PairParameters& pp = v.materials.pair(p.material[a], other);
  const double overlap = stats_.max_overlap_fraction * r_small;
  const double stiffness = 2.0 * pp.effective_youngs * std::sqrt(r_eff * overlap);
  const double zeta = 0.5 * pp.damping_factor;
  const double limit = 2.0 / std::sqrt(stiffness / m_light) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return fmt::format(
      ". At that overlap the contact alone (Sn = {:.3g} N/m on {:.3g} kg, damping ratio {:.2f}) is stable only for a step "
      "below {:.3g} s ({:.0f} % of the Rayleigh time), less when the particle is pressed between several parts: "
      "lower time.rayleigh_fraction (0.2 or below for light, soft particles struck by hard parts)",
      stiffness, m_light, zeta, limit, 100.0 * limit / now.rayleigh);
}

}  // namespace flail
