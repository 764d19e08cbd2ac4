#include "flail/sim/thread_shares.hpp"

#include "flail/neighbour/slab_phases.hpp"
#include "flail/sim/near_lists.hpp"

namespace flail {

void ThreadShares::balance(const NeighbourList& list, std::size_t n, std::size_t threads, const NearLists* pruned) {
  const std::size_t slabs = list.slab_count();
  if (slab_contacts_.size() != slabs) slab_contacts_.assign(slabs, 0);
  slab_cost_.resize(slabs);
  for (std::size_t s = 0; s < slabs; ++s) {
    const std::uint32_t a = list.slab_start[s], b = list.slab_start[s + 1];
    const double tested = pruned ? static_cast<double>(pruned->lists[s].size()) : list.row_offset[b] - list.row_offset[a];
    slab_cost_[s] = SlabWork::per_particle * (b - a) + SlabWork::per_candidate * tested + SlabWork::per_contact * slab_contacts_[s];
  }
  if (speed_.size() != threads) speed_.assign(threads, 1.0);
  split_ = balanced_split(list.slab_start, slab_cost_, threads, n, speed_);
}

std::vector<std::size_t> ThreadShares::current(std::size_t n, std::size_t threads) const {
  if (split_.size() == threads + 1 && split_.back() == n) return split_;
  std::vector<std::size_t> even(threads + 1);
  for (std::size_t t = 0; t <= threads; ++t) even[t] = n * t / threads;
  return even;
}

void ThreadShares::measured(std::span<const std::uint32_t> slab_start, std::span<const double> busy) {
  update_share_speeds(split_, slab_start, slab_cost_, busy, speed_);
}

}  // namespace flail
