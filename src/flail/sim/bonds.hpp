#pragma once
// Parallel bonds in the time loop: the store of intact bonds, their formation from contact
// radii, and the deterministic bond pass. The bond law itself is bond/parallel_bond.hpp (a
// pure function); this file only holds bonds, finds their particles and sums their loads.
// See docs/bonds.md §4.
//
// Determinism. On several threads the pass computes every bond's loads into a per-bond
// buffer (parallel over bonds; each iteration writes only its own bond), then each particle
// sums the loads of its bonds in a fixed order (a CSR of bond entries per particle, in bond
// order; parallel over particles, each writing only its own particle). On one thread it
// walks the bonds in store order and adds each bond's loads to its two particles at once:
// every particle then receives its bonds' loads in bond order too, the order of the CSR rows.
// The order of every floating-point sum is therefore independent of the thread count,
// without atomics.
#include <cstdint>
#include <span>
#include <vector>

#include "flail/bond/bond_types.hpp"
#include "flail/bond/parallel_bond.hpp"
#include "flail/core/types.hpp"
#include "flail/particles/particle_store.hpp"

namespace flail {

// One broken bond, for the break log (bond_breaks.csv).
struct BondBreak {
  double time = 0.0;  // s
  ParticleId id_a = 0, id_b = 0;  // id_a < id_b
  std::uint32_t type = 0;  // index into the scenario's bond_types
  bond::BondFailure criterion = bond::BondFailure::none;  // normal | shear
  double normal_stress = 0.0;  // Pa, sigma_max at break (the criterion's definition)
  double shear_stress = 0.0;  // Pa, tau_max at break
};

// Intact bonds as a structure of arrays, sorted by (id_a, id_b) with id_a < id_b. Sphere i of
// the bond law is id_a, sphere j is id_b. Particles are named by their stable ids (the
// particle store is re-sorted at neighbour rebuilds); `index_a/b` and the CSR are the
// current particle indices, refreshed after every permutation. A broken bond is logged
// and removed (the store holds intact bonds only), so the pass never tests a flag.
struct BondStore {
  // Persistent (checkpointed).
  std::vector<ParticleId> id_a, id_b;
  std::vector<std::uint32_t> type;  // index into the bond types
  std::vector<bond::BondParameters> parameters;  // resolved for the pair at formation
  std::vector<bond::BondState> state;

  // Derived from `parameters` (kept in step by add/sort/remove; rebuild_constants() after
  // the parameters are replaced wholesale, as when a checkpoint is read).
  std::vector<bond::BondConstants> constants;

  // Derived (rebuilt by refresh()).
  std::vector<Index> index_a, index_b;  // particle indices of id_a, id_b
  std::vector<std::uint32_t> row_offset;  // CSR by particle index, size n + 1
  std::vector<std::uint32_t> entry;  // 2 k + side (side 0: sphere i, 1: sphere j)

  // The pass's failure verdicts (one per bond).
  std::vector<bond::BondFailure> failure;

  // Bonds by slab of the neighbour list (built by the pass after each refresh, which puts the
  // store in this order): the bonds of slab s, whose lower particle lies in slab s and the
  // other in s or s + 1, are [slab_bond_start[s], slab_bond_start[s + 1]); the rest (spanning
  // more slabs, or with particles inserted since the list was built) follow the last slab.
  std::vector<std::uint32_t> slab_bond_start;
  bool bucketed = false;
  void bucket_by_slab(std::span<const std::uint32_t> slab_start);
  void build_rows(std::size_t particle_count);  // row_offset and entry from index_a, index_b
  // Whether an intact bond joins the particles at store indices a and b (scans a's row).
  bool joins(Index a, Index b) const {
    for (std::uint32_t e = row_offset[a]; e < row_offset[a + 1]; ++e) {
      const std::uint32_t k = entry[e] >> 1;
      if (((entry[e] & 1u) == 0 ? index_b[k] : index_a[k]) == b) return true;
    }
    return false;
  }
  // Puts bond order[k] at k in every per-bond field (the rows must be built again after).
  void permute(std::span<const std::uint32_t> order);

  std::size_t size() const { return id_a.size(); }
  bool empty() const { return id_a.empty(); }

  // Appends a bond between particles a < b (ids) with its resolved parameters and state.
  void add(ParticleId a, ParticleId b, std::uint32_t type_index, const bond::BondParameters& p, const bond::BondState& s);

  // Sorts the bonds by (id_a, id_b) (formation order does not matter; the pass then orders
  // them by slab, bucket_by_slab()).
  void sort_by_ids();

  // Particle indices and the per-particle CSR for the current particle order.
  void refresh(const std::vector<Index>& index_by_id, std::size_t particle_count);

  void rebuild_constants();

  // Axial force and rim stresses of bond k as of the last pass (from its state and the
  // current positions, which the pass saw: the same numbers the break test used).
  bond::BondStresses stresses(std::size_t k, const ParticleStore& particles) const;

  // Removes the bonds that failed in the last pass; appends them to `log` in bond order,
  // with their stresses at failure. Returns the number removed. Call refresh() afterwards.
  std::size_t remove_broken(double time, const ParticleStore& particles, std::vector<BondBreak>& log);

  std::size_t bytes() const;
};

// Pairs (id_a < id_b) whose contact spheres overlap, |x_a - x_b| < Rc_a + Rc_b, sorted by
// ids. Cell grid of edge 2 max(Rc) over the particles' bounding box, O(N log N) (cells are
// sorted, neighbour cells found by binary search), independent of the neighbour list and
// so of its skin.
std::vector<std::pair<ParticleId, ParticleId>> overlapping_contact_spheres(const ParticleStore& particles,
                                                                           const std::vector<double>& contact_radius_by_id);

// One bond pass: each bond's result for the current positions and the half-step velocities
// (`dt` is the span its incremental loads integrate over: the time step, or 0 for the state
// of formation), then the loads summed onto particles.force/torque. Returns the number of
// bonds that broke in this pass (they carry nothing; remove them with remove_broken()).
// slab_start: the neighbour list's slabs (NeighbourList::slab_start), which the pass uses to
// hand bonds to threads; the sums do not depend on the thread count.
// share_speed: the threads' relative speeds in this pass, kept by the caller from pass to pass
// (slab_phases.hpp, update_share_speeds); null for equal speeds.
std::size_t bond_pass(BondStore& bonds, ParticleStore& particles, double dt, std::span<const std::uint32_t> slab_start,
                      std::vector<double>* share_speed = nullptr);

}  // namespace flail
