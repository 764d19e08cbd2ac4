#pragma once
// Percentile bootstrap confidence interval of a ratio of sums over clusters (Efron & Tibshirani
// 1993, ch. 13): the non-threshing rate sum(unthreshed) / sum(grains) with the plant as the
// cluster, or, with several runs, a two-stage resample (runs with replacement, then plants
// with replacement within each drawn run: Davison & Hinkley 1997, §3.8), so the interval holds
// the scatter between plants and between repeated runs.

#include <cstdint>
#include <vector>

namespace flail::doe {

struct Cluster {
  double numerator = 0.0;  ///< e.g. unthreshed grains of a plant
  double denominator = 0.0;  ///< e.g. grains of that plant (> 0 in total)
};

struct BootstrapInterval {
  double estimate = 0.0;  ///< sum(numerator) / sum(denominator) over every cluster of every group
  double low = 0.0;  ///< percentile (1 - level)/2 of the resampled ratios
  double high = 0.0;  ///< percentile (1 + level)/2
  double level = 0.95;
  int resamples = 0;
  std::size_t groups = 0, clusters = 0;
};

/// `groups`: one vector of clusters per run (a single group: the clusters alone are
/// resampled). Deterministic for a given seed (std::mt19937_64). Throws InputError for no
/// clusters, a level outside (0, 1), fewer than 100 resamples, or a zero total denominator;
/// a resample whose denominator is zero (every drawn cluster empty) is drawn again.
[[nodiscard]] BootstrapInterval bootstrap_ratio(const std::vector<std::vector<Cluster>>& groups, double level = 0.95, int resamples = 4000,
                                                std::uint64_t seed = 1);

}  // namespace flail::doe
