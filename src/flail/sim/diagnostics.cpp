// Health and energy of Simulation: the divergence checks (NaN, runaway overlap) with their
// diagnosis, the energy report, the memory estimate.
#include "flail/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "flail/contact/laws.hpp"
#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/core/parallel.hpp"
#include "flail/core/rng.hpp"
#include "flail/create/fill.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/geometry/triangle_contact.hpp"
#include "flail/neighbour/slab_phases.hpp"
#include "flail/sim/factory.hpp"

namespace flail {

void Simulation::check_health() {
  if (non_finite_ >= 0) {
    throw DivergenceError(fmt::format("diverged at t = {:.6g} s (step {}): particle {} has a non-finite position or velocity", time_, steps_,
                                      particles_.id[static_cast<std::size_t>(non_finite_)]));
  }
  if (steps_ == 0 && stats_.max_overlap_fraction > scenario_.max_overlap_fraction) {
    // Not a blow-up: the initial state is wrong (a fill region crossing a wall, say).
    const std::string who = worst_contact();
    throw InputError(
        fmt::format("{}: particles: at t = 0 {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
                    "check that the fill regions and listed spheres lie inside the walls and do not overlap",
                    scenario_.source, who, stats_.max_overlap_fraction, scenario_.max_overlap_fraction));
  }
  if (stats_.max_overlap_fraction > scenario_.max_overlap_fraction) {
    const std::string who = worst_contact();
    throw DivergenceError(
        fmt::format("diverged at t = {:.6g} s (step {}): {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
                    "the time step {:.3g} s is probably too large for the impact speeds (Rayleigh time {:.3g} s){}",
                    time_, steps_, who, stats_.max_overlap_fraction, scenario_.max_overlap_fraction, dt_, rayleigh_, contact_step_hint()));
  }
}

std::string Simulation::worst_contact() const {
  if (!worst_.with_wall) return fmt::format("particles {} and {}", worst_.a, worst_.b);
  const std::string wall = worst_.wall < scenario_.walls.size() ? scenario_.walls[worst_.wall].name : std::string("?");
  return fmt::format("particle {} and the wall '{}'", worst_.a, wall);
}

// The stable step of the worst contact on its own: a mass m on the tangent Hertz stiffness
// Sn = 2 E* sqrt(R* dn) at the overlap reached, with its viscous damping (ratio zeta), is
// stable under central differences for dt < 2 / omega (sqrt(1 + zeta^2) - zeta),
// omega = sqrt(Sn / m). Sn grows with the overlap, so a light particle pressed deep into a
// hard part (or between two) needs a smaller step than the Rayleigh estimate, which assumes
// small overlaps. Empty when the contact cannot be found any more.
std::string Simulation::contact_step_hint() const {
  const ParticleStore& p = particles_;
  const long ia = index_of(worst_.a);
  if (ia < 0) return {};
  const auto a = static_cast<std::size_t>(ia);
  double r_eff = p.radius[a], r_small = p.radius[a], m_light = p.mass(a);
  MaterialIndex other = p.material[a];
  if (worst_.with_wall) {
    if (worst_.wall >= scenario_.walls.size() || !materials_.contains(scenario_.walls[worst_.wall].material)) return {};
    other = materials_.index_of(scenario_.walls[worst_.wall].material);
  } else {
    const long ib = index_of(worst_.b);
    if (ib < 0) return {};
    const auto b = static_cast<std::size_t>(ib);
    r_eff = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
    r_small = std::min(p.radius[a], p.radius[b]);
    m_light = std::min(m_light, p.mass(b));
    other = p.material[b];
  }
  const PairParameters& pp = materials_.pair(p.material[a], other);
  const double overlap = stats_.max_overlap_fraction * r_small;
  const double stiffness = 2.0 * pp.effective_youngs * std::sqrt(r_eff * overlap);
  const double zeta = 0.5 * pp.damping_factor;
  const double limit = 2.0 / std::sqrt(stiffness / m_light) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return fmt::format(
      ". At that overlap the contact alone (Sn = {:.3g} N/m on {:.3g} kg, damping ratio {:.2f}) is stable only for a step "
      "below {:.3g} s ({:.0f} % of the Rayleigh time), less when the particle is pressed between several parts: "
      "lower time.rayleigh_fraction (0.2 or below for light, soft particles struck by hard parts)",
      stiffness, m_light, zeta, limit, 100.0 * limit / rayleigh_);
}

EnergyReport Simulation::energy() const {
  const ParticleStore& p = particles_;
  EnergyReport e;
  for (const auto& b : rigid_.bodies) {
    e.kinetic_translational += 0.5 * b.mass * b.state.velocity.squaredNorm();
    e.kinetic_rotational += rigid::rotational_kinetic_energy(b.state.orientation, b.state.angular_momentum, b.principal_moments);
    e.gravitational -= b.mass * scenario_.gravity.dot(b.state.position);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;  // counted with its body
    e.kinetic_translational += 0.5 * p.mass(i) * velocity(i).squaredNorm();
    e.kinetic_rotational += 0.5 * p.inertia(i) * angular_velocity(i).squaredNorm();
    e.gravitational -= p.mass(i) * scenario_.gravity.dot(p.position[i]);
  }
  const NeighbourList& list = search_.list();
  // Only pairs that exert a contact force store Hertz energy: not two members of one rigid
  // body, nor an intact bonded pair unless bonds.contact_while_bonded (as in pair_rows).
  const bool skip_bonded = bonds_.skips_bonded_contacts();
  for (std::size_t i = 0; i + 1 < list.row_offset.size(); ++i) {
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
      const Index j = list.partner[k];
      const double reach = p.radius[i] + p.radius[j];
      const double dist = (p.position[i] - p.position[j]).norm();
      if (dist >= reach) continue;
      if (p.body[i] >= 0 && p.body[j] == p.body[i]) continue;
      if (skip_bonded && bonds_.store.joins(static_cast<Index>(i), j)) continue;
      const double r_eff = p.radius[i] * p.radius[j] / reach;
      // m* of the particles' own masses (linear_spring's kn; a rigid member's contact in the
      // pass may see another mass, contact.member_damping): Hertz does not use it.
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      e.elastic += law_.elastic_energy(materials_.pair(p.material[i], p.material[j]), r_eff, m_eff, reach - dist);
    }
  }
  for (std::size_t i = 0; i + 1 < walls_.row_offset.size(); ++i) {
    for (std::uint32_t k = walls_.row_offset[i]; k < walls_.row_offset[i + 1]; ++k) {
      const WallElement& w = elements_[walls_.element[k]];
      Vec3 normal = Vec3::UnitZ();
      const double overlap = p.radius[i] - wall_distance(w, p.position[i], normal);
      if (overlap > 0.0) e.elastic += law_.elastic_energy(materials_.pair(p.material[i], w.material), p.radius[i], p.mass(i), overlap);
    }
  }
  // Intact bonds: axial, shear, twisting and bending springs (indices refreshed after every
  // rebuild and break, so valid between steps).
  const BondStore& bonds = bonds_.store;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const double d = (p.position[static_cast<std::size_t>(bonds.index_a[k])] - p.position[static_cast<std::size_t>(bonds.index_b[k])]).norm();
    e.bond_elastic += bond::bond_elastic_energy(bonds.parameters[k], bonds.state[k], d).total();
  }
  return e;
}

std::size_t Simulation::memory_bytes() const {
  return particles_.bytes() + search_.list().bytes() + near_.bytes() + walls_.row_offset.capacity() * 4 + walls_.element.capacity() * 2 +
      walls_.rows.capacity() * sizeof(Index) + (walls_.tangential_history.capacity() + walls_.rolling_history.capacity()) * sizeof(Vec3) +
      index_by_id_.capacity() * sizeof(Index) + bonds_.store.bytes();
}

}  // namespace flail
