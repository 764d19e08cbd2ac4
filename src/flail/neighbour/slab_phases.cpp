#include "flail/neighbour/slab_phases.hpp"

#include <algorithm>

namespace flail {

std::vector<std::size_t> balanced_split(std::span<const std::uint32_t> slab_start, std::span<const double> slab_cost, std::size_t threads,
                                        std::size_t n, std::span<const double> speed) {
  const std::size_t slabs = slab_start.empty() ? 0 : slab_start.size() - 1;
  if (threads <= 1 || slabs == 0) return {0, n};
  std::vector<std::size_t> split(threads + 1, n);
  split[0] = 0;
  double total = 0.0;
  for (std::size_t s = 0; s < slabs; ++s) total += slab_cost[s];
  // Share t starts at the first slab whose preceding slabs cost at least t / threads of all
  // (or the threads' share of the summed speeds before t).
  const bool weighted = speed.size() == threads;
  double speed_sum = 0.0;
  for (std::size_t t = 0; weighted && t < threads; ++t) speed_sum += speed[t];
  double before = 0.0, speed_before = 0.0;
  std::size_t s = 0;
  for (std::size_t t = 1; t < threads; ++t) {
    double fraction = static_cast<double>(t) / static_cast<double>(threads);
    if (weighted && speed_sum > 0.0) {
      speed_before += speed[t - 1];
      fraction = speed_before / speed_sum;
    }
    const double target = total * fraction;
    while (s < slabs && before + 0.5 * slab_cost[s] < target) before += slab_cost[s++];
    split[t] = s < slabs ? slab_start[s] : n;  // s only grows: the shares are in order
  }
  return split;
}

void update_share_speeds(std::span<const std::size_t> split, std::span<const std::uint32_t> slab_start, std::span<const double> slab_cost,
                         std::span<const double> busy, std::vector<double>& speed) {
  const std::size_t shares = split.empty() ? 0 : split.size() - 1;
  if (shares < 2 || speed.size() != shares || busy.size() != shares) return;
  std::vector<double> cost(shares, 0.0);
  for (std::size_t s = 0; s < slab_cost.size() && s < slab_start.size(); ++s) {
    const auto t = static_cast<std::size_t>(std::upper_bound(split.begin(), split.end(), slab_start[s]) - split.begin()) - 1;
    if (t < shares) cost[t] += slab_cost[s];
  }
  double mean = 0.0;
  for (std::size_t t = 0; t < shares; ++t) {
    if (!(busy[t] > 0.0) || !(cost[t] > 0.0)) return;  // a share without work says nothing
    mean += cost[t] / busy[t];
  }
  mean /= static_cast<double>(shares);
  for (std::size_t t = 0; t < shares; ++t) speed[t] = 0.8 * speed[t] + 0.2 * (cost[t] / busy[t]) / mean;
}

}  // namespace flail
