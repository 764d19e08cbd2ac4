// The bond pass (bond_pass.hpp): the bonds to form, the time step they allow, forming them,
// and their loads each step; and Simulation's step of it (bond_step), which tells the
// neighbour list of the bonds formed or broken. sim/bonds.hpp holds the store.
#include "flail/sim/bond_pass.hpp"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/sim/simulation.hpp"

namespace flail {

namespace {
bool by_ids(const BondPass::Candidate& x, const BondPass::Candidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); }
}  // namespace

std::vector<BondPass::Candidate> BondPass::candidates(const ParticleStore& p, std::size_t initial_count, std::span<const BondListEntry> list) const {
  std::vector<Candidate> out;
  for (const auto& e : list) out.push_back({e.id_a, e.id_b, static_cast<std::uint32_t>(types.index_of(e.type))});
  std::sort(out.begin(), out.end(), by_ids);
  if (!settings.type.empty()) {
    const auto type = static_cast<std::uint32_t>(types.index_of(settings.type));
    const std::size_t listed = out.size();
    for (const auto& [a, b] : overlapping_contact_spheres(p, contact_radius_by_id)) {
      if (b >= initial_count) continue;  // inserted copies bring their own bonds
      const Candidate c{a, b, type};
      if (!std::binary_search(out.begin(), out.begin() + static_cast<long>(listed), c, by_ids)) out.push_back(c);
    }
    std::sort(out.begin(), out.end(), by_ids);
  }
  return out;
}

// bond_types.hpp: the axial, shear-bending and twisting modes of each bond as a free two-body
// oscillator.
BondPass::Limit BondPass::limit_of(const std::vector<Candidate>& bonds, const ParticleStore& p, const std::vector<Index>& index_by_id) const {
  Limit out;
  for (const auto& c : bonds) {
    const auto i = static_cast<std::size_t>(index_by_id[c.a]), j = static_cast<std::size_t>(index_by_id[c.b]);
    const bond::BondParameters bp = bond::resolve(types[c.type], p.radius[i], p.radius[j]);
    out.offer(bond::bond_critical_time_step(bp, p.mass(i), p.mass(j), p.inertia(i), p.inertia(j), p.radius[i], p.radius[j],
                                            (p.position[i] - p.position[j]).norm()),
              c.type, c.a, c.b);
  }
  return out;
}

// Refuses a time step above the bonds' critical step, as the Rayleigh check does.
void BondPass::check_time_step(double dt, bool forced, const std::string& source, const std::string& when) const {
  if (!(dt > limit.time_step) || forced) return;
  throw InputError(fmt::format(
      "{}: bonds: the time step {:.4g} s exceeds the critical time step {:.4g} s of the bonds{} "
      "(bond type '{}' between particles {} and {}, {} mode); choose time.time_step_s <= {:.4g} s "
      "(typical {:g} x that: bonds.time_step_fraction), stiffen less (lower the bond stiffness per area or the bonded disk), "
      "or set time.force_time_step: true (or --force-dt) to run anyway",
      source, dt, limit.time_step, when, types[limit.type].name, limit.a, limit.b, limit.mode, limit.time_step, settings.time_step_fraction));
}

// Stress-free: d0 = the current centre distance. Bonds of copies inserted before the
// formation time are already there (formed when their copy came in); the formation adds
// those of the scenario's own particles.
void BondPass::form(const ParticleStore& p, const std::vector<Index>& index_by_id, std::size_t initial_count, std::span<const BondListEntry> list) {
  const std::vector<Candidate> formed = candidates(p, initial_count, list);
  for (const auto& c : formed) {
    const auto i = static_cast<std::size_t>(index_by_id[c.a]), j = static_cast<std::size_t>(index_by_id[c.b]);
    store.add(c.a, c.b, c.type, bond::resolve(types[c.type], p.radius[i], p.radius[j]), bond::form_bond(p.position[i], p.position[j]));
  }
  store.sort_by_ids();
  store.refresh(index_by_id, p.size());
  pending = false;
  limit = limit_of(formed, p, index_by_id);
  limit.keep_smaller(template_limit);
}

bool BondPass::forces(double span, double t, ParticleStore& p, const std::vector<Index>& index_by_id, std::span<const std::uint32_t> slab_start,
                      std::vector<double>* share_speed) {
  if (store.empty()) return false;
  if (bond_pass(store, p, span, slab_start, share_speed) == 0) return false;
  store.remove_broken(t, p, breaks);
  store.refresh(index_by_id, p.size());
  return true;
}

std::vector<std::size_t> BondPass::intact_per_type() const {
  std::vector<std::size_t> count(types.size(), 0);
  for (std::uint32_t t : store.type) ++count[t];
  return count;
}

void Simulation::form_bonds() {
  bonds_.form(particles_, index_by_id_, initial_count_, scenario_.bonds.list);
  if (steps_ > 0) bonds_.check_time_step(dt_, scenario_.force_time_step, scenario_.source, fmt::format(" formed at t = {:.6g} s", time_));
}

bool Simulation::bond_forces(double span) {
  return bonds_.forces(span, time_, particles_, index_by_id_, search_.list().slab_start, shares_.bond_speed());
}

// One step's bonds: formed when their time has come (stress-free, integrating nothing on
// that step), their loads, and the neighbour list told of those formed or broken.
void Simulation::bond_step() {
  // Bonds: loads at x(n+1) with the half-step velocities v(n+1/2), whose v dt is exactly the
  // displacement of this step (incremental shear, twist and bending). On the step of
  // formation the new bonds are stress-free and integrate nothing.
  double bond_span = dt_;
  bool formed = false;
  if (bonds_.due(time_, dt_)) {
    form_bonds();
    bond_span = 0.0;
    formed = true;
  }
  const std::size_t breaks_before = bonds_.breaks.size();
  const bool broke = bond_forces(bond_span);
  // The list leaves bonded pairs out: new bonds leave it (a rebuild), the pairs of broken
  // ones come into their rows for the next step's contact pass, the first that should see
  // them (no rebuild: a plant run breaks bonds at thousands of steps).
  if (bonds_.excludes_bonded()) {
    if (formed) {
      rebuild_lists();
    } else if (broke) {
      std::vector<std::pair<Index, Index>> released;
      for (std::size_t q = breaks_before; q < bonds_.breaks.size(); ++q)
        released.emplace_back(index_by_id_[bonds_.breaks[q].id_a], index_by_id_[bonds_.breaks[q].id_b]);
      if (!search_.insert_pairs(std::move(released))) rebuild_lists();
      contact_.near.valid = false;  // the new pairs are in no near list
    }
  }
}

}  // namespace flail
