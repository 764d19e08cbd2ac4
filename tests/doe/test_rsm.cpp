// Quadratic response surface and ANOVA of the study's CCD (table 7) against statsmodels
// OLS + anova_lm(typ=3) + a saturated-model lack-of-fit test (reference/compute_reference.py).
#include <gtest/gtest.h>

#include "flail/doe/csv.hpp"
#include "flail/doe/error.hpp"
#include "flail/doe/rsm.hpp"
#include "test_support.hpp"

namespace flail::doe {
namespace {

RsmFit fit_table7() {
  const auto t = read_csv(test::paper_dir() + "/table7-ccd-results.csv");
  const auto a = t.numeric_column("A"), b = t.numeric_column("B"), c = t.numeric_column("C");
  std::vector<std::vector<double>> runs;
  for (std::size_t i = 0; i < a.size(); ++i) runs.push_back({a[i], b[i], c[i]});
  return fit_response_surface(runs, t.numeric_column("Y_relative_error_pct"));
}

void expect_row(const AnovaRow& row, const nlohmann::json& ref, bool has_test) {
  SCOPED_TRACE(row.source);
  EXPECT_TRUE(test::close(row.ss, ref["ss"]));
  EXPECT_EQ(row.df, ref["df"].get<int>());
  if (ref.contains("ms")) {
    EXPECT_TRUE(test::close(row.ms, ref["ms"]));
  }
  if (has_test) {
    EXPECT_TRUE(test::close(row.f, ref["f"]));
    EXPECT_TRUE(test::close(row.p, ref["p"]));
  } else {
    EXPECT_TRUE(std::isnan(row.f));
  }
}

TEST(Table7, TermNamesInDesignExpertOrder) {
  const auto terms = model_terms(3, ModelOrder::Quadratic);
  std::vector<std::string> names;
  for (const auto& t : terms) names.push_back(t.name);
  EXPECT_EQ(names, test::reference()["table7"]["terms"].get<std::vector<std::string>>());
}

TEST(Table7, CoefficientsAndStandardErrors) {
  const auto fit = fit_table7();
  const auto& ref = test::reference()["table7"];
  EXPECT_TRUE(test::close(fit.model.intercept, ref["coefficients"]["Intercept"]));
  for (std::size_t t = 0; t < fit.model.terms.size(); ++t) {
    const auto& name = fit.model.terms[t].name;
    EXPECT_TRUE(test::close(fit.model.coefficients[t], ref["coefficients"][name])) << name;
    EXPECT_TRUE(test::close(fit.std_errors[t], ref["coefficient_std_errors"][name])) << name;
  }
}

TEST(Table7, AnovaTypeIIIMatchesStatsmodels) {
  const auto fit = fit_table7();
  const auto& ref = test::reference()["table7"];
  expect_row(fit.anova.model, ref["model"], true);
  ASSERT_EQ(fit.anova.terms.size(), 9U);
  for (const auto& row : fit.anova.terms) expect_row(row, ref["anova"][row.source], true);
  expect_row(fit.anova.residual, ref["residual"], false);
  ASSERT_TRUE(fit.anova.lack_of_fit && fit.anova.pure_error);
  expect_row(*fit.anova.lack_of_fit, ref["lack_of_fit"], true);
  expect_row(*fit.anova.pure_error, ref["pure_error"], false);
  expect_row(fit.anova.cor_total, ref["cor_total"], false);
}

TEST(Table7, FitStatistics) {
  const auto fit = fit_table7();
  const auto& ref = test::reference()["table7"];
  EXPECT_TRUE(test::close(fit.stats.r2, ref["r2"]));
  EXPECT_TRUE(test::close(fit.stats.adj_r2, ref["adj_r2"]));
  EXPECT_TRUE(test::close(fit.stats.pred_r2, ref["pred_r2"]));
  EXPECT_TRUE(test::close(fit.stats.press, ref["press"]));
  EXPECT_TRUE(test::close(fit.stats.adeq_precision, ref["adeq_precision"]));
  EXPECT_TRUE(test::close(fit.stats.std_dev, ref["std_dev"]));
  EXPECT_TRUE(test::close(fit.stats.mean, ref["mean"]));
  EXPECT_TRUE(test::close(fit.stats.cv_pct, ref["cv_pct"]));
  const auto& v = ref["verification"];
  EXPECT_TRUE(test::close(fit.model.predict(v["coded"].get<std::vector<double>>()), v["predicted"]));
}

TEST(Rsm, GradientMatchesFiniteDifference) {
  const auto fit = fit_table7();
  const std::vector<double> x{0.3, -0.7, 1.1};
  const auto g = fit.model.gradient(x);
  for (std::size_t j = 0; j < 3; ++j) {
    auto xp = x, xm = x;
    xp[j] += 1e-6;
    xm[j] -= 1e-6;
    EXPECT_NEAR(g[j], (fit.model.predict(xp) - fit.model.predict(xm)) / 2e-6, 1e-7);
  }
}

TEST(Rsm, ExactQuadraticRecoveredWithoutLackOfFit) {
  // Face-centred-like 3^2 grid, y exactly quadratic: coefficients exact, R2 = 1.
  std::vector<std::vector<double>> runs;
  std::vector<double> y;
  for (const double a : {-1.0, 0.0, 1.0})
    for (const double b : {-1.0, 0.0, 1.0}) {
      runs.push_back({a, b});
      y.push_back(3.0 + 0.5 * a - 2.0 * b + 0.25 * a * b + 1.5 * a * a - 0.75 * b * b + (a == 0.0 && b == 0.0 ? -1e-3 : 0.0));
    }
  runs.push_back({0.0, 0.0});
  y.push_back(3.0 + 1e-3);  // centre replicates 3 -+ 1e-3: pure error only, mean exact
  const auto fit = fit_response_surface(runs, y);
  ASSERT_EQ(fit.model.terms.size(), 5U);
  EXPECT_NEAR(fit.model.intercept, 3.0, 1e-12);
  EXPECT_NEAR(fit.model.coefficients[0], 0.5, 1e-12);
  EXPECT_NEAR(fit.model.coefficients[1], -2.0, 1e-12);
  EXPECT_NEAR(fit.model.coefficients[2], 0.25, 1e-12);
  EXPECT_NEAR(fit.model.coefficients[3], 1.5, 1e-12);
  EXPECT_NEAR(fit.model.coefficients[4], -0.75, 1e-12);
  ASSERT_TRUE(fit.anova.pure_error);
  EXPECT_NEAR(fit.anova.pure_error->ss, 2e-6, 1e-15);
  EXPECT_GT(fit.stats.r2, 0.99999);
  // Residual is all pure error: lack of fit is 0 with df = 10 - 6 - 1 = 3.
  ASSERT_TRUE(fit.anova.lack_of_fit);
  EXPECT_EQ(fit.anova.lack_of_fit->df, 3);
  EXPECT_NEAR(fit.anova.lack_of_fit->ss, 0.0, 1e-12);
}

TEST(Rsm, SingularDesignNamesTerms) {
  // A 2^2 factorial plus centres cannot estimate both squares (A2 and B2 are aliased).
  std::vector<std::vector<double>> runs{{-1, -1}, {1, -1}, {-1, 1}, {1, 1}, {0, 0}, {0, 0}, {0, 0}};
  const std::vector<double> y{1, 2, 3, 4, 2, 2.1, 1.9};
  try {
    (void)fit_response_surface(runs, y);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("singular design"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("A2") != std::string::npos || msg.find("B2") != std::string::npos) << msg;
  }
}

TEST(Rsm, TooFewRuns) {
  std::vector<std::vector<double>> runs(10, std::vector<double>{0.0, 0.0, 0.0});
  const std::vector<double> y(10, 1.0);
  try {
    (void)fit_response_surface(runs, y);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few runs"), std::string::npos) << e.what();
  }
}

TEST(Rsm, FTestPMatchesKnownQuantile) {
  // F(1, 13) upper 5 % point is 4.667193 (tables / scipy.stats.f.ppf(0.95, 1, 13)).
  EXPECT_NEAR(f_test_p(4.667193, 1, 13), 0.05, 1e-6);
}

}  // namespace
}  // namespace flail::doe
