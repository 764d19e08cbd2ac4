// Bond formation and the bond pass of Simulation: the bonds to form, the time step they
// allow, forming them, and their loads each step (sim/bonds.hpp holds the store).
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

// Bonds to form at the formation time: the explicit list, then (with bonds.type) every
// pair whose contact spheres overlap now; a pair in both keeps its listed type. Sorted by ids.
std::vector<Simulation::BondCandidate> Simulation::bond_candidates() const {
  const BondsSpec& spec = scenario_.bonds;
  std::vector<BondCandidate> out;
  for (const auto& e : spec.list) out.push_back({e.id_a, e.id_b, static_cast<std::uint32_t>(bond_types_.index_of(e.type))});
  std::sort(out.begin(), out.end(),
            [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
  if (!spec.type.empty()) {
    const auto type = static_cast<std::uint32_t>(bond_types_.index_of(spec.type));
    const std::size_t listed = out.size();
    for (const auto& [a, b] : overlapping_contact_spheres(particles_, contact_radius_by_id_)) {
      if (b >= initial_count_) continue;  // inserted copies bring their own bonds
      const BondCandidate c{a, b, type};
      const bool in_list =
          std::binary_search(out.begin(), out.begin() + static_cast<long>(listed), c,
                             [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
      if (!in_list) out.push_back(c);
    }
    std::sort(out.begin(), out.end(),
              [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
  }
  return out;
}

// The smallest critical step over the given bonds at the current positions (bond_types.hpp:
// axial, shear-bending and twisting modes of each bond as a free two-body oscillator).
Simulation::BondLimit Simulation::bond_limit_of(const std::vector<BondCandidate>& bonds) const {
  const ParticleStore& p = particles_;
  BondLimit limit;
  for (const auto& c : bonds) {
    const auto i = static_cast<std::size_t>(index_by_id_[c.a]), j = static_cast<std::size_t>(index_by_id_[c.b]);
    const bond::BondParameters bp = bond::resolve(bond_types_[c.type], p.radius[i], p.radius[j]);
    const bond::BondTimeStep t = bond::bond_critical_time_step(bp, p.mass(i), p.mass(j), p.inertia(i), p.inertia(j), p.radius[i], p.radius[j],
                                                               (p.position[i] - p.position[j]).norm());
    if (t.critical < limit.time_step) {
      limit.time_step = t.critical;
      limit.type = c.type;
      limit.a = c.a;
      limit.b = c.b;
      limit.mode = t.critical == t.axial ? "axial" : t.critical == t.twisting ? "twisting" : "shear-bending";
    }
  }
  return limit;
}

// Refuses a time step above the bonds' critical step, as the Rayleigh check does.
void Simulation::check_bond_time_step(const char* when) const {
  if (!(dt_ > bond_limit_.time_step) || scenario_.force_time_step) return;
  throw InputError(
      fmt::format("{}: bonds: the time step {:.4g} s exceeds the critical time step {:.4g} s of the bonds{} "
                  "(bond type '{}' between particles {} and {}, {} mode); choose time.time_step_s <= {:.4g} s "
                  "(typical {:g} x that: bonds.time_step_fraction), stiffen less (lower the bond stiffness per area or the bonded disk), "
                  "or set time.force_time_step: true (or --force-dt) to run anyway",
                  scenario_.source, dt_, bond_limit_.time_step, when, bond_types_[bond_limit_.type].name, bond_limit_.a, bond_limit_.b,
                  bond_limit_.mode, bond_limit_.time_step, scenario_.bonds.time_step_fraction));
}

// Forms every bond at the current positions (stress-free: d0 = the current centre distance).
void Simulation::form_bonds() {
  const ParticleStore& p = particles_;
  const std::vector<BondCandidate> candidates = bond_candidates();
  // Bonds of copies inserted before the formation time are already there (formed when
  // their copy came in); the formation adds those of the scenario's own particles.
  for (const auto& c : candidates) {
    const auto i = static_cast<std::size_t>(index_by_id_[c.a]), j = static_cast<std::size_t>(index_by_id_[c.b]);
    bonds_.add(c.a, c.b, c.type, bond::resolve(bond_types_[c.type], p.radius[i], p.radius[j]), bond::form_bond(p.position[i], p.position[j]));
  }
  bonds_.sort_by_ids();
  bonds_.refresh(index_by_id_, p.size());
  bonds_pending_ = false;
  bond_limit_ = bond_limit_of(candidates);
  if (template_bond_limit_.time_step < bond_limit_.time_step) bond_limit_ = template_bond_limit_;
  if (steps_ > 0) check_bond_time_step(fmt::format(" formed at t = {:.6g} s", time_).c_str());
}

// Bond loads added to the contact forces; broken bonds logged and removed.
bool Simulation::bond_forces(double span) {
  if (bonds_.empty()) return false;
  if (bond_pass(bonds_, particles_, span, search_.list().slab_start, shares_.bond_speed()) > 0) {
    bonds_.remove_broken(time_, particles_, bond_breaks_);
    bonds_.refresh(index_by_id_, particles_.size());
    return true;
  }
  return false;
}

// One step's bonds: formed when their time has come (stress-free, integrating nothing on
// that step), their loads, and the neighbour list told of those formed or broken.
void Simulation::bond_step() {
  const double dt = dt_;
  // Bonds: loads at x(n+1) with the half-step velocities v(n+1/2), whose v dt is exactly the
  // displacement of this step (incremental shear, twist and bending). On the step of
  // formation the new bonds are stress-free and integrate nothing.
  double bond_span = dt;
  bool formed = false;
  if (bonds_pending_ && time_ + 1e-9 * dt_ >= scenario_.bonds.formation_time) {
    form_bonds();
    bond_span = 0.0;
    formed = true;
  }
  const std::size_t breaks_before = bond_breaks_.size();
  const bool broke = bond_forces(bond_span);
  // The list leaves bonded pairs out: new bonds leave it (a rebuild), the pairs of broken
  // ones come into their rows for the next step's contact pass, the first that should see
  // them (no rebuild: a plant run breaks bonds at thousands of steps).
  if (list_excludes_bonds()) {
    if (formed) {
      rebuild_lists();
    } else if (broke) {
      std::vector<std::pair<Index, Index>> released;
      for (std::size_t q = breaks_before; q < bond_breaks_.size(); ++q)
        released.emplace_back(index_by_id_[bond_breaks_[q].id_a], index_by_id_[bond_breaks_[q].id_b]);
      if (!search_.insert_pairs(std::move(released))) rebuild_lists();
      near_.valid = false;  // the new pairs are in no near list
    }
  }
}

}  // namespace flail
