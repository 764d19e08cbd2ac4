// Logistic (dose-response) fit between fixed asymptotes, and its inverse: exact data are
// recovered, noisy data end at the least-squares minimum (checked against a brute-force
// grid), and the cases that determine nothing are refused with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flail/doe/error.hpp"
#include "flail/doe/regression.hpp"

namespace flail::doe {
namespace {

std::vector<double> curve(const std::vector<double>& x, double lo, double hi, double m, double w) {
  std::vector<double> y;
  for (double v : x) y.push_back(lo + (hi - lo) / (1.0 + std::exp(-(v - m) / w)));
  return y;
}

TEST(Logistic, ExactRisingCurveAndItsInverseRecovered) {
  // A non-threshing rate (%) over log10 of a seam strength (Pa): midpoint 10^4.9, width 0.12.
  const std::vector<double> x = {4.477, 4.653, 4.813, 5.0, 5.176, 5.342};
  const auto y = curve(x, 0.0, 100.0, 4.9, 0.12);
  const LogisticFit f = fit_logistic(x, y, 0.0, 100.0);
  EXPECT_NEAR(f.midpoint, 4.9, 1e-6);
  EXPECT_NEAR(f.width, 0.12, 1e-6);
  EXPECT_NEAR(f.r2, 1.0, 1e-10);
  EXPECT_EQ(f.n, 6u);
  const auto inv = inverse(f, 8.25);
  ASSERT_EQ(inv.size(), 1u);
  EXPECT_NEAR(inv[0], 4.9 + 0.12 * std::log(8.25 / 91.75), 1e-6);  // x = m + w ln(y / (100 - y))
  EXPECT_NEAR(f(inv[0]), 8.25, 1e-9);
}

TEST(Logistic, FallingCurveBetweenOtherAsymptotes) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
  const auto y = curve(x, 10.0, 60.0, 2.7, -0.8);
  const LogisticFit f = fit_logistic(x, y, 10.0, 60.0);
  EXPECT_NEAR(f.midpoint, 2.7, 1e-6);
  EXPECT_NEAR(f.width, -0.8, 1e-6);
  const auto inv = inverse(f, 50.0);
  ASSERT_EQ(inv.size(), 1u);
  EXPECT_NEAR(inv[0], 2.7 - 0.8 * std::log(40.0 / 10.0), 1e-6);
}

TEST(Logistic, NoisyDataEndAtTheLeastSquaresMinimum) {
  const std::vector<double> x = {4.477, 4.653, 4.813, 5.0, 5.176, 5.342};
  const std::vector<double> y = {0.0, 3.6, 21.4, 63.1, 88.0, 100.0};  // a 28-grain-like staircase
  const LogisticFit f = fit_logistic(x, y, 0.0, 100.0);
  EXPECT_GT(f.r2, 0.95);
  EXPECT_LT(f.r2, 1.0);
  auto ss = [&](double m, double w) {
    LogisticFit g = f;
    g.midpoint = m;
    g.width = w;
    double s = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) s += (y[i] - g(x[i])) * (y[i] - g(x[i]));
    return s;
  };
  EXPECT_NEAR(f.residual_ss, ss(f.midpoint, f.width), 1e-9);
  // No point of a fine grid over the plausible parameters does better (to 1e-9 relative).
  double grid_best = 1e300;
  for (int i = 0; i <= 400; ++i)
    for (int j = 1; j <= 400; ++j) grid_best = std::min(grid_best, ss(4.5 + 0.8 * i / 400.0, 0.5 * j / 400.0));
  EXPECT_LE(f.residual_ss, grid_best * (1.0 + 1e-9));
  // and the minimum is a stationary point: small steps either way raise the sum.
  for (double d : {1e-4, -1e-4}) {
    EXPECT_GT(ss(f.midpoint + d, f.width), f.residual_ss);
    EXPECT_GT(ss(f.midpoint, f.width + d), f.residual_ss);
  }
}

TEST(Logistic, InverseOnlyInsideTheSweptRangeAndBetweenTheAsymptotes) {
  const std::vector<double> x = {1, 2, 3, 4};
  const auto y = curve(x, 0.0, 100.0, 2.5, 0.3);
  const LogisticFit f = fit_logistic(x, y, 0.0, 100.0);
  EXPECT_TRUE(inverse(f, 0.01).empty());  // x = 2.5 + 0.3 ln(1e-4) = -0.26: outside [1, 4]
  EXPECT_TRUE(inverse(f, 0.0).empty());  // an asymptote: never reached
  EXPECT_TRUE(inverse(f, 100.0).empty());
  EXPECT_TRUE(inverse(f, 120.0).empty());
  EXPECT_EQ(inverse(f, 50.0).size(), 1u);
}

TEST(Logistic, RefusesWhatDeterminesNothing) {
  // A step between two levels: no point strictly inside (0, 100).
  try {
    (void)fit_logistic(std::vector<double>{1, 2, 3, 4}, std::vector<double>{0, 0, 100, 100}, 0.0, 100.0);
    FAIL() << "a step was fitted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("between x = 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)fit_logistic(std::vector<double>{1, 2}, std::vector<double>{10, 90}, 0.0, 100.0), InputError);
  EXPECT_THROW((void)fit_logistic(std::vector<double>{1, 2, 3}, std::vector<double>{10, 50, 101}, 0.0, 100.0), InputError);
  EXPECT_THROW((void)fit_logistic(std::vector<double>{1, 2, 3}, std::vector<double>{10, 50, 90}, 100.0, 0.0), InputError);
  EXPECT_THROW((void)fit_logistic(std::vector<double>{2, 2, 2}, std::vector<double>{10, 50, 90}, 0.0, 100.0), InputError);
}

}  // namespace
}  // namespace flail::doe
