// Polynomial fits of the study's single-factor sweeps (tables 2-4) against statsmodels OLS
// (reference/compute_reference.py), and the robustness of the inverse solution.
#include <gtest/gtest.h>

#include "flail/doe/csv.hpp"
#include "flail/doe/error.hpp"
#include "flail/doe/regression.hpp"
#include "test_support.hpp"

namespace flail::doe {
namespace {

class PaperSweep : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperSweep, FitsAndInverseMatchStatsmodels) {
  const auto& ref = test::reference()["polynomial"][GetParam()];
  const auto table = read_csv(test::paper_dir() + "/" + ref["file"].get<std::string>());
  const auto x = table.numeric_column(ref["x"].get<std::string>());
  const auto y = table.numeric_column(ref["y"].get<std::string>());
  for (int degree = 1; degree <= 3; ++degree) {
    SCOPED_TRACE("degree " + std::to_string(degree));
    const auto& r = ref["fits"][std::to_string(degree)];
    const auto fit = fit_polynomial(x, y, degree);
    ASSERT_EQ(fit.coefficients.size(), static_cast<std::size_t>(degree + 1));
    // Coefficients: relative 1e-6; the absolute floor scales with the largest one
    // because the cubic's coefficients are large and cancel.
    double scale = 0.0;
    for (const auto& c : r["coefficients"]) scale = std::max(scale, std::abs(c.get<double>()));
    for (int j = 0; j <= degree; ++j) EXPECT_TRUE(test::close(fit.coefficients[j], r["coefficients"][j], 1e-6, 1e-9 * scale)) << "c" << j;
    EXPECT_TRUE(test::close(fit.r2, r["r2"], 1e-9));
    EXPECT_TRUE(test::close(fit.adj_r2, r["adj_r2"], 1e-9));
    EXPECT_TRUE(test::close(fit.residual_ss, r["residual_ss"], 1e-6, 1e-12));
    const auto roots = inverse(fit, ref["target"].get<double>());
    ASSERT_EQ(roots.size(), r["inverse"].size());
    for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_TRUE(test::close(roots[i], r["inverse"][i], 1e-9));
  }
  EXPECT_TRUE(test::close(100.0 * relative_error(ref["verification"], ref["target"]), ref["relative_error_pct"], 1e-12));
  // Inverse of the equation as printed in the study.
  const auto printed = ref["printed"]["coefficients"].get<std::vector<double>>();
  const auto roots = solve_polynomial(printed, ref["target"], fit_polynomial(x, y, 2).x_min, fit_polynomial(x, y, 2).x_max);
  ASSERT_EQ(roots.size(), ref["printed"]["inverse_of_printed_equation"].size());
  for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_TRUE(test::close(roots[i], ref["printed"]["inverse_of_printed_equation"][i], 1e-9));
}

INSTANTIATE_TEST_SUITE_P(Tables2to4, PaperSweep, ::testing::Values("table2", "table3", "table4"));

TEST(Polynomial, ExactCubicRecovered) {
  const std::vector<double> x{-1, -0.5, 0, 0.5, 1, 1.5, 2};
  std::vector<double> y;
  for (const double v : x) y.push_back(2.0 - 3.0 * v + 0.5 * v * v + 1.25 * v * v * v);
  const auto fit = fit_polynomial(x, y, 3);
  EXPECT_NEAR(fit.coefficients[0], 2.0, 1e-12);
  EXPECT_NEAR(fit.coefficients[1], -3.0, 1e-12);
  EXPECT_NEAR(fit.coefficients[2], 0.5, 1e-12);
  EXPECT_NEAR(fit.coefficients[3], 1.25, 1e-12);
  EXPECT_NEAR(fit.r2, 1.0, 1e-14);
}

TEST(Polynomial, SolveFindsEveryRootInRange) {
  // (x-1)(x-2)(x-3) = x^3 - 6x^2 + 11x - 6
  const std::vector<double> c{-6, 11, -6, 1};
  auto r = solve_polynomial(c, 0.0, 0.0, 4.0);
  ASSERT_EQ(r.size(), 3U);
  EXPECT_NEAR(r[0], 1.0, 1e-14);
  EXPECT_NEAR(r[1], 2.0, 1e-14);
  EXPECT_NEAR(r[2], 3.0, 1e-14);
  // Restricting the range drops the roots outside it; roots on the ends are kept.
  r = solve_polynomial(c, 0.0, 1.5, 3.0);
  ASSERT_EQ(r.size(), 2U);
  EXPECT_NEAR(r[0], 2.0, 1e-14);
  EXPECT_NEAR(r[1], 3.0, 1e-14);
  // Double root (touching the target at a turning point): (x - 0.3)^2 = 0.
  r = solve_polynomial({0.09, -0.6, 1.0}, 0.0, 0.0, 1.0);
  ASSERT_EQ(r.size(), 1U);
  EXPECT_NEAR(r[0], 0.3, 1e-8);
  // No solution in range.
  EXPECT_TRUE(solve_polynomial({1.0, 0.0, 1.0}, 0.0, -1.0, 1.0).empty());
}

TEST(Polynomial, TooFewPointsAndSingular) {
  const std::vector<double> x{0.4, 0.5, 0.6}, y{1, 2, 3};
  EXPECT_THROW((void)fit_polynomial(x, y, 2), InputError);  // needs 4 points
  const std::vector<double> xs{0.5, 0.5, 0.5, 0.6}, ys{1, 2, 3, 4};
  try {
    (void)fit_polynomial(xs, ys, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("distinct"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)relative_error(1.0, 0.0), InputError);
}

}  // namespace
}  // namespace flail::doe
