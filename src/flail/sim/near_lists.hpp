#pragma once
// Pruned contact passes (contact_pass.cpp), one part of the step (ARCHITECTURE.md). A full pass
// tests every candidate pair of the neighbour list and keeps, per slab, those whose gap is below
// the margin (neighbour.prune_fraction of the skin); the passes after it test only those, while
// the drift (how much any gap can have closed since: twice the sum of the velocities' spread
// times dt, RebuildBounds) stays below the margin. Any other pair is still apart, so a pruned
// pass finds the same contacts in the same order as a full one: the forces are bitwise the same.
// A rebuild, inserted pairs, a restart or rigid bodies (members move with their body) make the
// next pass a full one. Not in the checkpoint: a resumed run starts with a full pass.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flail/core/types.hpp"

namespace flail {

// A candidate pair (row i, list entry k) kept by a full contact pass for the pruned passes.
struct NearPair {
  Index i;
  std::uint32_t k;
  Index j;  // partner[k], kept to spare the pruned pass a dependent load
};

struct NearLists {
  std::vector<std::vector<NearPair>> lists;  // per slab (one list when the pass runs serially)
  bool valid = false;
  double drift = 0.0;  // m
  double margin = 0.0;  // m

  // Whether a pass of `count` lists (slabs) may prune: the lists are valid, of that count, and
  // no gap can have closed by the margin (with a tenth of it spare for round-off).
  bool usable(bool prune, std::size_t count) const { return prune && valid && lists.size() == count && drift < 0.9 * margin; }
  // A full pass that keeps `count` lists (none without pruning) and starts the drift again.
  void start_full(bool prune, std::size_t count) {
    lists.resize(prune ? count : 0);
    drift = 0.0;
    valid = prune;
  }
  std::size_t tests() const {
    std::size_t n = 0;
    for (const auto& l : lists) n += l.size();
    return n;
  }
  std::size_t bytes() const {
    std::size_t b = lists.capacity() * sizeof(lists[0]);
    for (const auto& l : lists) b += l.capacity() * sizeof(NearPair);
    return b;
  }
};

}  // namespace flail
