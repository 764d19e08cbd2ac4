// The bootstrap interval of a ratio over clusters (doe/bootstrap.hpp) against the analytic
// standard error of a mean, and its two stages (runs, plants within runs).
#include <gtest/gtest.h>

#include <cmath>

#include "flail/doe/bootstrap.hpp"
#include "flail/doe/error.hpp"

namespace flail::doe {
namespace {

TEST(Bootstrap, PercentileIntervalOfAMeanMatchesItsAnalyticStandardError) {
  // 40 plants of 10 grains, unthreshed 0..4 (symmetric, mean 2, plug-in sd sqrt(2)): the
  // bootstrap distribution of the rate is close to normal with SE = sqrt(2) / sqrt(40) / 10,
  // so the 95 % interval is the rate ± 1.96 SE. Tolerance: 6 % of the half width (20 000
  // resamples: Monte Carlo error of a 2.5 % quantile about 2 %; discreteness).
  std::vector<Cluster> plants;
  for (int i = 0; i < 40; ++i) plants.push_back({static_cast<double>(i % 5), 10.0});
  const BootstrapInterval b = bootstrap_ratio({plants}, 0.95, 20000, 7);
  const double se = std::sqrt(2.0) / std::sqrt(40.0) / 10.0;
  EXPECT_DOUBLE_EQ(b.estimate, 0.2);
  EXPECT_NEAR(b.estimate - b.low, 1.96 * se, 0.06 * 1.96 * se);
  EXPECT_NEAR(b.high - b.estimate, 1.96 * se, 0.06 * 1.96 * se);
  EXPECT_EQ(b.groups, 1U);
  EXPECT_EQ(b.clusters, 40U);
  // Deterministic for a seed; another seed moves the interval a little.
  const BootstrapInterval same = bootstrap_ratio({plants}, 0.95, 20000, 7), other = bootstrap_ratio({plants}, 0.95, 20000, 8);
  EXPECT_EQ(same.low, b.low);
  EXPECT_EQ(same.high, b.high);
  EXPECT_NE(other.low + other.high, b.low + b.high);
}

TEST(Bootstrap, NoScatterGivesAPointInterval) {
  const std::vector<Cluster> plants(12, Cluster{3.0, 28.0});
  const BootstrapInterval b = bootstrap_ratio({plants, plants});
  EXPECT_DOUBLE_EQ(b.low, 3.0 / 28.0);
  EXPECT_DOUBLE_EQ(b.high, 3.0 / 28.0);
}

TEST(Bootstrap, TwoStagesHoldTheScatterBetweenRuns) {
  // Five runs whose plants agree within a run (rate g/10 in run g) but not between runs: the
  // plants pooled as one group see 100 clusters and a narrow interval; the two-stage resample
  // sees five runs, SE = sd_between / sqrt(5) = sqrt(2) / sqrt(5) / 10 (plug-in sd of 0..4).
  std::vector<std::vector<Cluster>> runs(5);
  std::vector<Cluster> pooled;
  for (int g = 0; g < 5; ++g)
    for (int k = 0; k < 20; ++k) {
      runs[static_cast<std::size_t>(g)].push_back({static_cast<double>(g), 10.0});
      pooled.push_back({static_cast<double>(g), 10.0});
    }
  const BootstrapInterval two = bootstrap_ratio(runs, 0.95, 20000, 3), one = bootstrap_ratio({pooled}, 0.95, 20000, 3);
  EXPECT_DOUBLE_EQ(two.estimate, one.estimate);
  EXPECT_GT(two.high - two.low, 2.5 * (one.high - one.low));
  const double se = std::sqrt(2.0) / std::sqrt(5.0) / 10.0;
  EXPECT_NEAR(two.high - two.low, 2.0 * 1.96 * se, 0.25 * 2.0 * 1.96 * se);  // 5 groups: coarse, not normal
}

TEST(Bootstrap, BadInputIsRefused) {
  EXPECT_THROW((void)bootstrap_ratio({}), InputError);
  EXPECT_THROW((void)bootstrap_ratio({{}}), InputError);
  EXPECT_THROW((void)bootstrap_ratio({{Cluster{0.0, 0.0}}}), InputError);
  EXPECT_THROW((void)bootstrap_ratio({{Cluster{1.0, 2.0}}}, 1.0), InputError);
  EXPECT_THROW((void)bootstrap_ratio({{Cluster{1.0, 2.0}}}, 0.95, 10), InputError);
}

}  // namespace
}  // namespace flail::doe
