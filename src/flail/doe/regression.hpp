#pragma once
// Polynomial regression of a response on one factor, and its inverse.

#include <cstddef>
#include <span>
#include <vector>

namespace flail::doe {

/// y = c0 + c1 x + ... + cN x^N, fitted by least squares, in the units of the data.
struct PolynomialFit {
  int degree = 0;
  std::vector<double> coefficients;  ///< ascending powers: c0, c1, ..., cN
  std::size_t n = 0;  ///< number of points
  double residual_ss = 0.0;  ///< sum of squared residuals
  double total_ss = 0.0;  ///< corrected total sum of squares
  double r2 = 0.0;  ///< 1 - SSres/SStot
  double adj_r2 = 0.0;  ///< 1 - (SSres/(n-N-1)) / (SStot/(n-1))
  double x_min = 0.0, x_max = 0.0;  ///< swept range of the factor
  [[nodiscard]] double operator()(double x) const;
};

/// Least-squares fit (Householder QR with column pivoting on the Vandermonde matrix of the
/// factor scaled to [-1, 1], then expanded back to powers of x). Throws InputError if
/// there are fewer than degree + 2 points (no residual degree of freedom) or fewer than
/// degree + 1 distinct factor values (singular).
[[nodiscard]] PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y, int degree);

/// All x in [lo, hi] with p(x) = target, ascending. Robust for any degree: the interval is
/// split at the real roots of p' (found recursively the same way) into monotone pieces,
/// each bracketed root is refined by bisection to machine precision, and a double root
/// at a turning point is reported when |p - target| there is within rounding.
[[nodiscard]] std::vector<double> solve_polynomial(const std::vector<double>& coefficients, double target, double lo, double hi);

/// Inverse solution of a fit: factor values inside the swept range giving `target`.
[[nodiscard]] std::vector<double> inverse(const PolynomialFit& fit, double target);

/// Relative error |value - reference| / |reference| as a fraction (x100 for percent).
/// Throws InputError if reference is 0.
[[nodiscard]] double relative_error(double value, double reference);

}  // namespace flail::doe

namespace flail::doe {

/// A dose-response curve between two fixed asymptotes:
///   y = lower + (upper - lower) / (1 + exp(-(x - midpoint) / width)),
/// rising for width > 0, falling for width < 0. Fitted to a rate that goes from one bound to
/// the other over the factor (e.g. a non-threshing rate in % over log10 of a bond strength:
/// the fraction of grains whose peak seam stress stays below the strength).
struct LogisticFit {
  double lower = 0.0, upper = 100.0;  ///< asymptotes (fixed, not fitted)
  double midpoint = 0.0;  ///< x where y is halfway between the asymptotes
  double width = 1.0;  ///< x span from the midpoint to 73 % of the way (e-fold of the odds)
  std::size_t n = 0;
  double residual_ss = 0.0, total_ss = 0.0, r2 = 0.0;
  double x_min = 0.0, x_max = 0.0;  ///< swept range of the factor
  [[nodiscard]] double operator()(double x) const;
};

/// Least squares over midpoint and width (Levenberg-Marquardt from several starting widths,
/// the best kept). Throws InputError with fewer than 3 points, y outside [lower, upper], or
/// no point strictly between the asymptotes (a step between two levels: the midpoint is then
/// anywhere between them and the width 0; the message names the two levels).
[[nodiscard]] LogisticFit fit_logistic(std::span<const double> x, std::span<const double> y, double lower, double upper);

/// x in [x_min, x_max] where the curve equals target (none outside the range or when the
/// target is not strictly between the asymptotes).
[[nodiscard]] std::vector<double> inverse(const LogisticFit& fit, double target);

}  // namespace flail::doe
