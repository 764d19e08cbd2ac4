#pragma once
// The threads' shares of the particles, and the passes that write through slabs.
//
// Thread t owns the particles [split[t], split[t + 1]) of a pass: the contact pass and the
// next sweep share one split, so a particle's data stay in one core's cache from step to
// step; the bond pass has its own. A split lies on slab starts and balances the estimated
// work of the slabs (particles, candidate pairs and contacts; bonds), not their particle
// counts: a bed settling on a floor has most of its contacts in the lowest slabs.
// Results never depend on the split (neighbour_list.hpp: each particle receives its loads
// phase by phase, slab by slab, whoever computes them), only the speed does.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace flail {

// Work of slab s, in nanoseconds of one core (rough weights from profiles of the settling and
// fibre benchmarks; only their ratios matter).
struct SlabWork {
  static constexpr double per_particle = 10.0;
  static constexpr double per_candidate = 5.0;
  static constexpr double per_contact = 50.0;
};

// Splits the n particles into `threads` shares of about equal cost at slab starts; slab_cost
// has one entry per slab. {0, n} for one thread or no slabs. With `speed` (one entry per
// thread: cost done per second, measured), each share's cost is proportional to its thread's
// speed instead: cores of a shared machine need not run equally fast.
std::vector<std::size_t> balanced_split(std::span<const std::uint32_t> slab_start, std::span<const double> slab_cost, std::size_t threads,
                                        std::size_t n, std::span<const double> speed = {});

// After a pass split by `split` over slabs of cost `slab_cost`, in which thread t was busy
// busy[t] seconds: moves each thread's speed (cost per second, relative to the mean) a fifth
// of the way to the measured one, for the next split. Unchanged when a share had no work.
void update_share_speeds(std::span<const std::size_t> split, std::span<const std::uint32_t> slab_start, std::span<const double> slab_cost,
                         std::span<const double> busy, std::vector<double>& speed);

// body(slab, share_thread) for every slab: the even slabs, a barrier, the odd slabs, with
// thread t taking the slabs that start in its share (split.size() - 1 shares; a smaller team
// takes several). Within a phase no two slabs write to one particle (neighbour_list.hpp).
template <class Body>
void slab_phases(std::span<const std::uint32_t> slab_start, std::span<const std::size_t> split, Body&& body) {
  const std::size_t slabs = slab_start.empty() ? 0 : slab_start.size() - 1;
  const std::size_t shares = split.size() - 1;
#pragma omp parallel num_threads(static_cast <int>(shares))
  {
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    const auto me = static_cast<std::size_t>(omp_get_thread_num());
    for (std::size_t parity = 0; parity < 2; ++parity) {
      for (std::size_t t = me; t < shares; t += team) {
        const auto first = std::lower_bound(slab_start.begin(), slab_start.begin() + static_cast<std::ptrdiff_t>(slabs), split[t]);
        for (auto s = static_cast<std::size_t>(first - slab_start.begin()); s < slabs && slab_start[s] < split[t + 1]; ++s)
          if (s % 2 == parity) body(s, me);
      }
#pragma omp barrier
    }
  }
}

}  // namespace flail
