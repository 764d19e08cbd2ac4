// Bayesian optimiser on synthetic noisy problems with known optimum, compared with the
// CCD route (design, quadratic fit, optimise) on the same noisy function.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flail/doe/bayesopt.hpp"
#include "flail/doe/design.hpp"
#include "flail/doe/optimise.hpp"
#include "flail/doe/rsm.hpp"

namespace flail::doe {
namespace {

// Noisy quadratic bowl in actual units on [0,1]^3, optimum at x* = (0.30, 0.62, 0.45),
// minimum 1, additive Gaussian noise sd 0.02 (about 3 % of the objective's range over
// the box); the noise stream is seeded so the test is deterministic.
struct NoisyQuadratic {
  std::vector<double> optimum{0.30, 0.62, 0.45};
  std::vector<double> weight{4.0, 2.0, 6.0};
  std::mt19937_64 noise{12345};
  std::size_t calls = 0;
  double operator()(const std::vector<double>& x) {
    ++calls;
    double f = 1.0;
    for (std::size_t j = 0; j < 3; ++j) f += weight[j] * (x[j] - optimum[j]) * (x[j] - optimum[j]);
    // Box-Muller on the raw 64-bit stream (implementation independent).
    const double u1 = (static_cast<double>(noise() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(noise() >> 11) * 0x1.0p-53;
    return f + 0.02 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

double max_abs_error(const std::vector<double>& x, const std::vector<double>& ref) {
  double e = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) e = std::max(e, std::abs(x[j] - ref[j]));
  return e;
}

TEST(BayesOpt, FindsNoisyQuadraticOptimumWithinBudgetAndComparesWithCcd) {
  NoisyQuadratic f;
  BayesOptOptions o;
  o.lower = {0, 0, 0};
  o.upper = {1, 1, 1};
  o.max_evaluations = 24;
  o.seed = 7;
  const auto r = bayesian_minimise(std::ref(f), o);
  EXPECT_EQ(r.evaluations, 24U);
  EXPECT_EQ(f.calls, r.evaluations);
  // Stated tolerance: each parameter within 0.05 of the true optimum (5 % of its range).
  const double bo_error = max_abs_error(r.best_x, f.optimum);
  EXPECT_LT(bo_error, 0.05) << "BO recommendation " << r.best_x[0] << ", " << r.best_x[1] << ", " << r.best_x[2];
  EXPECT_NEAR(r.best_mean, 1.0, 0.05);

  // CCD route on the same function: rotatable CCD with 6 centre points (20 runs) on the
  // box (alpha at the box faces), quadratic fit, minimum in the design sphere.
  NoisyQuadratic g;
  const auto ccd = central_composite(3, {Alpha::Rotatable, 0.0, 6});
  const double alpha = ccd_alpha(3, {});
  std::vector<Factor> factors;
  for (int j = 0; j < 3; ++j) factors.push_back({"x", 0.5 - 0.5 / alpha, 0.5 + 0.5 / alpha});
  std::vector<double> y;
  for (const auto& x : to_actual(ccd, factors)) y.push_back(g(x));
  const auto fit = fit_response_surface(ccd.coded, y);
  const auto opt = optimise(fit.model, {Goal::Minimise, 0.0, Region::Sphere, alpha});
  std::vector<double> ccd_x;
  for (int j = 0; j < 3; ++j) ccd_x.push_back(factors[j].to_actual(opt.coded[j]));
  const double ccd_error = max_abs_error(ccd_x, f.optimum);
  RecordProperty("bo_evaluations", static_cast<int>(r.evaluations));
  RecordProperty("ccd_evaluations", static_cast<int>(ccd.runs()));
  std::printf("BO: %zu evaluations, max |x - x*| = %.4f; CCD: %zu runs, max |x - x*| = %.4f\n", r.evaluations, bo_error, ccd.runs(), ccd_error);
  // On a truly quadratic response the CCD's model is exact, so it is accurate too; the
  // point of the comparison is the number of runs each needs for the stated tolerance.
  EXPECT_LT(ccd_error, 0.05);
}

TEST(BayesOpt, DeterministicForASeed) {
  BayesOptOptions o;
  o.lower = {0, 0};
  o.upper = {1, 1};
  o.max_evaluations = 10;
  o.seed = 3;
  const auto fn = [](const std::vector<double>& x) { return std::pow(x[0] - 0.2, 2) + std::pow(x[1] - 0.7, 2); };
  const auto a = bayesian_minimise(fn, o), b = bayesian_minimise(fn, o);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.best_x, b.best_x);
  o.seed = 4;
  EXPECT_NE(bayesian_minimise(fn, o).x, a.x);
}

TEST(BayesOpt, CalibratesRestitutionToBounceHeight) {
  // One-factor calibration like table 2: simulated bounce height h = e^2 H (H = 100 mm)
  // with noise sd 0.3 mm; measured 23.04 mm gives e = sqrt(0.2304) = 0.48.
  std::mt19937_64 noise(99);
  const auto bounce = [&](const std::vector<double>& e) {
    const double u = static_cast<double>(noise() >> 11) * 0x1.0p-53 - 0.5;  // uniform, sd 0.289
    return 100.0 * e[0] * e[0] + 0.3 / 0.2887 * u;
  };
  BayesOptOptions o;
  o.lower = {0.40};
  o.upper = {0.60};
  o.max_evaluations = 12;
  const auto r = calibrate_to_target(bounce, 23.04, o);
  EXPECT_NEAR(r.best_x[0], 0.48, 0.005);
  EXPECT_LE(r.evaluations, 12U);
}

TEST(BayesOpt, RejectsBadBounds) {
  BayesOptOptions o;
  o.lower = {1.0};
  o.upper = {0.0};
  EXPECT_THROW((void)bayesian_minimise([](const std::vector<double>&) { return 0.0; }, o), std::exception);
}

}  // namespace
}  // namespace flail::doe
