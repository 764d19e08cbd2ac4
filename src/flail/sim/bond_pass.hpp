#pragma once
// The bond pass as a component of the time step: its settings (of the scenario's bonds block),
// the state it owns (bond types, the intact bonds, the break log, contact radii by id, whether
// the bonds are still to form, and the critical time step they allow), and its part of the
// checkpoint. Simulation (bond_pass.cpp: bond_step) calls it once per step after the contact
// pass and tells the neighbour list of the bonds formed or broken; the pass itself only needs
// the particles and their indices by id. The store and the deterministic loop over bonds are
// bonds.hpp; the bond law is bond/parallel_bond.hpp.
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "flail/bond/bond_types.hpp"
#include "flail/core/types.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/sim/bonds.hpp"
#include "flail/sim/scenario.hpp"

namespace flail {

class BondPass {
 public:
  // A bond to form: the two ids (a < b) and the type index.
  struct Candidate {
    ParticleId a = 0, b = 0;
    std::uint32_t type = 0;
  };
  // The bond with the smallest critical time step and why.
  struct Limit {
    double time_step = std::numeric_limits<double>::infinity();  // s
    std::uint32_t type = 0;
    ParticleId a = 0, b = 0;
    const char* mode = "";
    // Keeps the smaller of this and a bond with step t (bond_critical_time_step's result).
    void offer(const bond::BondTimeStep& t, std::uint32_t bond_type, ParticleId id_a, ParticleId id_b) {
      if (!(t.critical < time_step)) return;
      time_step = t.critical;
      type = bond_type;
      a = id_a;
      b = id_b;
      mode = t.critical == t.axial ? "axial" : t.critical == t.twisting ? "twisting" : "shear-bending";
    }
    // Keeps the smaller of this and o (the bonds formed against the templates').
    void keep_smaller(const Limit& o) {
      if (o.time_step < time_step) *this = o;
    }
  };

  // The bonds block as the pass uses it. The explicit list (bonds.list) stays the scenario's and
  // is passed in where bonds form, so a run of many listed bonds holds it once.
  struct Settings {
    double formation_time = 0.0;  // s
    std::string type;  // bond type of automatically formed bonds ("" = none)
    double time_step_fraction = 0.2;
    bool contact_while_bonded = false;
  };
  static Settings settings_of(const BondsSpec& b) { return {b.formation_time, b.type, b.time_step_fraction, b.contact_while_bonded}; }

  // Bonds to form at the formation time: the explicit list, then (with settings.type) every
  // pair of the first `initial_count` ids whose contact spheres overlap now; a pair in both
  // keeps its listed type. Sorted by ids.
  std::vector<Candidate> candidates(const ParticleStore& p, std::size_t initial_count, std::span<const BondListEntry> list) const;
  // The smallest critical step over the given bonds at the current positions.
  Limit limit_of(const std::vector<Candidate>& bonds, const ParticleStore& p, const std::vector<Index>& index_by_id) const;
  // Throws InputError when dt exceeds the bonds' critical step (unless forced); `source` is
  // the scenario file, `when` a phrase after "the bonds" (" formed at t = ...").
  void check_time_step(double dt, bool forced, const std::string& source, const std::string& when) const;
  // Whether the bonds still to form are due at time t (steps of dt).
  bool due(double t, double dt) const { return pending && t + 1e-9 * dt >= settings.formation_time; }
  // Forms every candidate at the current positions (stress-free); limit becomes theirs (or
  // the templates', if smaller).
  void form(const ParticleStore& p, const std::vector<Index>& index_by_id, std::size_t initial_count, std::span<const BondListEntry> list);
  // Adds the bonds' loads over `span` to the particles (span 0: the formation state); logs and
  // removes broken bonds at time t. share_speed: the threads' relative speeds (bonds.hpp). True
  // when a bond broke.
  bool forces(double span, double t, ParticleStore& p, const std::vector<Index>& index_by_id, std::span<const std::uint32_t> slab_start,
              std::vector<double>* share_speed);
  // Bonded pairs stay out of the neighbour list and the contact pass (bonds.contact_while_bonded false).
  bool excludes_bonded() const { return !settings.contact_while_bonded; }
  // The contact pass must skip bonded pairs now.
  bool skips_bonded_contacts() const { return !store.empty() && excludes_bonded(); }
  std::vector<std::size_t> intact_per_type() const;

  // Its part of the checkpoint, both ways (io::StateWriter / io::StateReader): the pending
  // flag, the intact bonds and their state, the break log. A read store's indices are not
  // refreshed here (the caller checks the ids against the particles first).
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& s);

  Settings settings;
  bond::BondTypeTable types;
  BondStore store;  // intact bonds
  std::vector<BondBreak> breaks;  // the break log, in time order
  std::vector<double> contact_radius_by_id;  // m
  bool pending = false;  // bonds configured and not yet formed
  Limit limit;  // of the bonds formed (or to form) and the templates'
  Limit template_limit;  // bonds of the factories' templates
  bool configured = false;  // a bonds block or a factory template with bonds
};

template <class Archive, class Self>
void BondPass::serialise(Archive& a, Self& s) {
  a.flag(s.pending);
  auto& bonds = s.store;
  a(bonds.id_a);
  a(bonds.id_b);
  a(bonds.type);
  a(bonds.parameters);
  const std::size_t n = bonds.id_a.size();
  if constexpr (Archive::reading) {
    if (bonds.id_b.size() != n || bonds.type.size() != n || bonds.parameters.size() != n)
      throw std::runtime_error("checkpoint is damaged (bond arrays)");
    bonds.rebuild_constants();
    bonds.state.resize(n);
  }
  for (auto& st : bonds.state) {
    a(st.reference_length);
    a(st.axis);
    a(st.shear_force);
    a(st.twisting_moment);
    a(st.bending_moment);
  }
  a(s.breaks);
}

}  // namespace flail
