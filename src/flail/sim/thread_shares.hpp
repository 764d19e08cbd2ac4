#pragma once
// Work sharing between threads, one part of the step (ARCHITECTURE.md): the threads' shares of
// the particles for the contact pass and the next sweep (slab_phases.hpp: balanced_split over
// the slabs' estimated work), the contacts each slab had at the last pass, and the threads'
// measured relative speeds in the contact and the bond pass. Results never depend on it, only
// the speed does, so it is not in the checkpoint: a resumed run starts from equal speeds.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "flail/neighbour/neighbour_list.hpp"

namespace flail {

struct NearLists;

class ThreadShares {
 public:
  // The shares of `threads` for this step's contact pass over the n particles of `list`, from
  // each slab's particles, candidate pairs (with `pruned`, the pairs its near list keeps) and
  // contacts at the last pass.
  void balance(const NeighbourList& list, std::size_t n, std::size_t threads, const NearLists* pruned);
  // The shares of the last balance() when they still cover the n particles with `threads`,
  // else equal ones.
  std::vector<std::size_t> current(std::size_t n, std::size_t threads) const;
  const std::vector<std::size_t>& split() const { return split_; }
  // After a contact pass over the slabs of `slab_start` in which thread t was busy busy[t]
  // seconds: its speeds move towards the measured ones (update_share_speeds).
  void measured(std::span<const std::uint32_t> slab_start, std::span<const double> busy);
  // Contacts of slab s at this pass (written by the thread that ran it).
  std::uint32_t& slab_contacts(std::size_t s) { return slab_contacts_[s]; }
  // The bond pass's relative thread speeds (bonds.hpp: bond_pass).
  std::vector<double>* bond_speed() { return &bond_speed_; }

 private:
  std::vector<std::size_t> split_;
  std::vector<std::uint32_t> slab_contacts_;  // contacts each slab's rows had at the last pass
  std::vector<double> slab_cost_;  // of the last balance()
  std::vector<double> speed_;  // the threads' relative speeds in the contact pass,
  std::vector<double> bond_speed_;  // and in the bond pass
};

}  // namespace flail
