#pragma once
// Neighbour search: linked cells build a Verlet list (half list, CSR) with a skin; the list
// is rebuilt once the particles' displacements since the last build may have brought an
// unlisted pair within contact range (Displacements::spread > skin/2). A pair's distance
// changes by |d_i - d_j| <= |d_i - U| + |d_j - U| for any common vector U, so by at most the
// sum of the two largest |d_k - U|: what counts is how far the particles moved apart from each
// other, not how far they all moved (a bed falling as one keeps its list), and the two
// fastest, not the fastest twice (the usual criterion, LAMMPS' and LIGGGHTS' "any particle
// moved skin/2", is U = 0 and the largest twice).
//
// Each build sorts the particles by cell (cache locality), numbering cells slab by slab
// along the axis with most cells, so a slab (one layer of cells) is a contiguous range of
// particles. A pair (i, j) is stored in the row of i, with j in i's cell or in one of the 13
// "forward" cells (ds > 0, or ds = 0 and dm > 0, or ds = dm = 0 and df > 0, for the slab,
// middle and fast axes). A slab's rows therefore write only to particles of that slab and
// the next one, so the even slabs never share a written particle, nor do the odd ones. The
// force pass runs all even slabs in parallel, then all odd slabs: every particle receives
// its contributions in the same order whatever the number of threads, so results are
// bitwise identical on 1 or N threads, with two barriers per step and no atomics or
// per-contact buffers.
//
// Contact history lives beside the partner index and is carried across rebuilds by the
// particles' stable ids. Two members of one rigid body (same body index >= 0) are never
// listed: they do not collide.
#include <algorithm>
#include <functional>
#include <cstdint>
#include <istream>
#include <ostream>
#include <span>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/particles/particle_store.hpp"

namespace flail {

struct Displacements {
  double largest = 0.0;  // m
  double spread = 0.0;  // m
};

struct NeighbourList {
  std::vector<std::uint32_t> row_offset;  // size n+1: pairs of i are [row_offset[i], row_offset[i+1])
  std::vector<Index> partner;  // j of each pair
  std::vector<Vec3> tangential_history;  // m, accumulated tangential displacement xi of each pair
  std::vector<Vec3> rolling_history;  // N m, type C spring torque (empty unless enabled)
  // 1 where the pair's histories may be non-zero (set by the contact pass, cleared when it
  // zeroes them as the pair opens): the pass reads one byte per apart pair, not 24 or 48.
  std::vector<std::uint8_t> history_set;
  std::vector<std::uint32_t> slab_start;  // particles of slab s are [slab_start[s], slab_start[s+1])

  std::size_t slab_count() const { return slab_start.empty() ? 0 : slab_start.size() - 1; }

  std::size_t pair_count() const { return partner.size(); }
  std::size_t bytes() const;
  // history_set from the histories: call after setting histories from outside the contact
  // pass (a rebuild carries over only the marked pairs' histories).
  void mark_histories();
};

struct NeighbourSettings {
  double skin = 0.0;  // m, extra distance beyond contact kept in the list
  bool rolling_history = false;
};

class NeighbourSearch {
 public:
  explicit NeighbourSearch(NeighbourSettings settings) : settings_(settings) {}

  // Sorts `particles` by cell, rebuilds the list, carries the history over from the
  // previous list and returns the permutation applied (new slot -> old index), so the
  // caller can reorder its own per-particle data.
  // `exclude(a, b)` (ids), when given, keeps such pairs out of the list even within reach:
  // the pairs an intact bond carries, as LAMMPS' special_bonds does (the caller puts a
  // broken bond's pair back with insert_pairs()). It is asked only about pairs within reach.
  using Exclusion = std::function<bool(ParticleId, ParticleId)>;
  std::vector<Index> rebuild(ParticleStore& particles, const Exclusion& exclude = {});

  // Adds the pairs (particle indices, either order) to the list without a rebuild, each in
  // its row in ascending place with no history (pairs already listed are left as they are):
  // the pairs of bonds that broke, which the last rebuild left out. The particles' order
  // and the slabs do not change; the pair goes to the lower index's row, as a rebuild puts it.
  // Returns false, changing nothing, when a pair spans more than two neighbouring slabs (the
  // contact pass's threads would then share a particle): the caller rebuilds instead.
  bool insert_pairs(std::vector<std::pair<Index, Index>> pairs);

  // True when the particles' displacements since the last rebuild spread beyond skin/2
  // (Displacements::spread): an unlisted pair may then be within contact range.
  bool needs_rebuild(const ParticleStore& particles) const;

  // Both measures of the displacements since the last rebuild, in one pass.
  Displacements displacements(const ParticleStore& particles) const;

  const NeighbourList& list() const { return list_; }
  NeighbourList& list() { return list_; }
  const NeighbourSettings& settings() const { return settings_; }
  // A new skin for the next rebuild; the list as it is stays valid only for the old one.
  void set_skin(double skin) { settings_.skin = skin; }
  std::size_t rebuild_count() const { return rebuilds_; }

  // Checkpoints: the list, its history and the rebuild count, bit for bit.
  // Checkpoint state (the list with its contact history, the rebuild count), both ways
  // (io::StateWriter or io::StateReader, core/binary_stream.hpp); Self: NeighbourSearch,
  // const when writing.
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& self) {
    auto rebuilds = static_cast<std::uint64_t>(self.rebuilds_);
    a(rebuilds);
    a(self.list_.row_offset);
    a(self.list_.partner);
    a(self.list_.tangential_history);
    a(self.list_.rolling_history);
    a(self.list_.slab_start);
    if constexpr (Archive::reading) {
      self.rebuilds_ = static_cast<std::size_t>(rebuilds);
      self.list_.mark_histories();
    }
  }

 private:
  NeighbourSettings settings_;
  NeighbourList list_;
  std::size_t rebuilds_ = 0;
};

// Slab of the particle at store index i (NeighbourList::slab_start: slabs are contiguous
// index ranges); the slab count when i lies beyond them (inserted since the list was built).
inline std::size_t slab_of(std::span<const std::uint32_t> slab_start, Index i) {
  const std::size_t slabs = slab_start.empty() ? 0 : slab_start.size() - 1;
  if (slabs == 0 || i >= slab_start[slabs]) return slabs;
  return static_cast<std::size_t>(std::upper_bound(slab_start.begin(), slab_start.end(), i) - slab_start.begin()) - 1;
}

// The displacements d_i = now[i] - then[i] (m), threaded for large sets (the exact tests of
// the neighbour list and of the mesh near-list): `largest` = max |d_i| (what counts against a
// fixed wall), `spread` = half the sum of the two largest |d_i - U|, U the centre of their
// bounding box or zero, whichever gives less (what counts between two particles: a pair's
// distance changed by at most 2 spread). spread <= largest.
Displacements displacement_extent(std::span<const Vec3> now, std::span<const Vec3> then);
// The centre of the values' bounding box (zero for none): the reference velocity a build
// measures the next displacements from (sim/simulation.hpp).
Vec3 box_centre(std::span<const Vec3> values);

// Reference O(N^2) search: every pair (i < j) closer than r_i + r_j + skin and not members
// of one rigid body, as (id, id)
// pairs with the smaller id first, sorted. Used by tests to check the fast search.
std::vector<std::pair<ParticleId, ParticleId>> brute_force_pairs(const ParticleStore& particles, double skin);

// The same pair set read back from a NeighbourList.
std::vector<std::pair<ParticleId, ParticleId>> list_pairs(const ParticleStore& particles, const NeighbourList& list);

}  // namespace flail
