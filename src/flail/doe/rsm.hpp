#pragma once
// Polynomial response-surface models in coded units, fitted by least squares.
//
// Term names follow Design-Expert: factors are letters A, B, C, ... (skipping I, as
// Design-Expert does), interactions concatenate letters (AB), squares append 2 (A2).
// Order: linear terms, two-factor interactions (AB, AC, ..., BC, ...), squares.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "flail/doe/anova.hpp"

namespace flail::doe {

enum class ModelOrder { Linear, TwoFactorInteraction, Quadratic };

/// A model term: the power of each factor (e.g. AB = {1, 1, 0}, A2 = {2, 0, 0}).
struct Term {
  std::string name;
  std::vector<int> powers;
  [[nodiscard]] double value(std::span<const double> coded) const;
};

/// Letter for factor j (A, B, ..., H, J, ...).
[[nodiscard]] std::string factor_letter(std::size_t j);
/// Terms of the model of the given order for k factors (intercept excluded).
[[nodiscard]] std::vector<Term> model_terms(std::size_t k, ModelOrder order);

/// y = intercept + sum_t coefficient_t * term_t(x), x in coded units.
struct ResponseSurface {
  std::size_t factors = 0;
  std::vector<Term> terms;
  double intercept = 0.0;
  std::vector<double> coefficients;  ///< one per term, same order
  [[nodiscard]] double predict(std::span<const double> coded) const;
  /// d predict / d x_j in coded units.
  [[nodiscard]] std::vector<double> gradient(std::span<const double> coded) const;
};

/// Fit statistics as Design-Expert reports them.
struct FitStatistics {
  double r2 = 0.0;  ///< 1 - SSres / SScor
  double adj_r2 = 0.0;  ///< 1 - (SSres/df_res) / (SScor/(n-1))
  double pred_r2 = 0.0;  ///< 1 - PRESS / SScor
  double press = 0.0;  ///< sum (e_i / (1 - h_ii))^2
  double adeq_precision = 0.0;  ///< (max yhat - min yhat) / sqrt(mean Var(yhat_i)) at design points
  double std_dev = 0.0;  ///< sqrt(MS residual)
  double mean = 0.0;  ///< mean response
  double cv_pct = 0.0;  ///< 100 std_dev / mean
};

struct RsmFit {
  ResponseSurface model;
  std::vector<double> std_errors;  ///< standard error of each coefficient (terms order)
  double intercept_std_error = 0.0;
  std::vector<double> fitted;  ///< yhat at each run
  std::vector<double> residuals;  ///< y - yhat
  std::vector<double> leverage;  ///< h_ii
  AnovaTable anova;
  FitStatistics stats;
};

/// Least-squares fit of the model of `order` to runs `coded` (one row per run, k columns)
/// and responses `y`. Householder QR with column pivoting; throws InputError when there
/// are too few runs (need more runs than coefficients) or when the model matrix is
/// rank-deficient (the message names the terms that cannot be estimated). Runs with
/// identical factor settings (to 1e-9) form the replicate groups of the pure-error row.
[[nodiscard]] RsmFit fit_response_surface(const std::vector<std::vector<double>>& coded, std::span<const double> y,
                                          ModelOrder order = ModelOrder::Quadratic);

}  // namespace flail::doe
