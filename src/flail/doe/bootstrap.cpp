#include "flail/doe/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "flail/doe/error.hpp"

namespace flail::doe {

BootstrapInterval bootstrap_ratio(const std::vector<std::vector<Cluster>>& groups, double level, int resamples, std::uint64_t seed) {
  if (!(level > 0.0 && level < 1.0)) throw InputError("bootstrap: level must be in (0, 1)");
  if (resamples < 100) throw InputError("bootstrap: at least 100 resamples");
  std::vector<const std::vector<Cluster>*> used;
  BootstrapInterval out;
  double num = 0.0, den = 0.0;
  for (const auto& g : groups) {
    if (g.empty()) continue;
    used.push_back(&g);
    out.clusters += g.size();
    for (const Cluster& c : g) {
      if (!(c.denominator >= 0.0) || !std::isfinite(c.numerator)) throw InputError("bootstrap: a cluster with a negative or non-finite value");
      num += c.numerator;
      den += c.denominator;
    }
  }
  if (used.empty()) throw InputError("bootstrap: no clusters");
  if (!(den > 0.0)) throw InputError("bootstrap: the clusters' denominators sum to zero");
  out.groups = used.size();
  out.estimate = num / den;
  out.level = level;
  out.resamples = resamples;
  std::mt19937_64 rng(seed);
  auto draw = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };  // n is small: the modulo bias is < 1e-15
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  while (ratios.size() < static_cast<std::size_t>(resamples)) {
    double n = 0.0, d = 0.0;
    for (std::size_t g = 0; g < used.size(); ++g) {
      const auto& group = used.size() == 1 ? *used.front() : *used[draw(used.size())];
      for (std::size_t k = 0; k < group.size(); ++k) {
        const Cluster& c = group[draw(group.size())];
        n += c.numerator;
        d += c.denominator;
      }
    }
    if (d > 0.0) ratios.push_back(n / d);
  }
  std::sort(ratios.begin(), ratios.end());
  // Percentiles by linear interpolation between order statistics (Hyndman & Fan type 7).
  auto quantile = [&](double q) {
    const double h = q * static_cast<double>(ratios.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(h));
    const std::size_t j = std::min(i + 1, ratios.size() - 1);
    return ratios[i] + (h - static_cast<double>(i)) * (ratios[j] - ratios[i]);
  };
  out.low = quantile(0.5 * (1.0 - level));
  out.high = quantile(0.5 * (1.0 + level));
  return out;
}

}  // namespace flail::doe
