#include "flail/doe/regression.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flail/doe/error.hpp"

namespace flail::doe {
namespace {

double horner(const std::vector<double>& c, double x) {
  double v = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) v = v * x + c[i];
  return v;
}

std::vector<double> derivative(const std::vector<double>& c) {
  std::vector<double> d;
  for (std::size_t i = 1; i < c.size(); ++i) d.push_back(static_cast<double>(i) * c[i]);
  return d;
}

// Bisection on [a, b] where fa and fb have opposite signs; runs to adjacent doubles.
double bisect(const std::vector<double>& c, double a, double b, double fa) {
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const double fm = horner(c, m);
    if (fm == 0.0) return m;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Roots of c in [lo, hi] (c already has the target subtracted).
std::vector<double> roots_in(const std::vector<double>& c_in, double lo, double hi) {
  std::vector<double> c = c_in;
  while (c.size() > 1 && c.back() == 0.0) c.pop_back();
  std::vector<double> roots;
  if (c.size() <= 1) return roots;  // constant: no isolated roots
  // Breakpoints: interval ends and turning points inside it.
  std::vector<double> cuts{lo};
  for (const double t : roots_in(derivative(c), lo, hi))
    if (t > lo && t < hi) cuts.push_back(t);
  cuts.push_back(hi);
  // Scale for "zero within rounding": sum |c_i| |x|^i bounds the size of the terms.
  const auto rounding = [&](double x) {
    double s = 0.0, p = 1.0;
    for (const double ci : c) {
      s += std::abs(ci) * p;
      p *= std::abs(x);
    }
    return 64.0 * std::numeric_limits<double>::epsilon() * s;
  };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    const double fa = horner(c, a), fb = horner(c, b);
    if (std::abs(fa) <= rounding(a)) {
      roots.push_back(a);
    } else if (std::abs(fb) > rounding(b) && (fa < 0.0) != (fb < 0.0)) {
      roots.push_back(bisect(c, a, b, fa));
    }
  }
  if (std::abs(horner(c, hi)) <= rounding(hi)) roots.push_back(hi);
  std::sort(roots.begin(), roots.end());
  // A root at a cut is found from both sides; keep one.
  roots.erase(std::unique(roots.begin(), roots.end(), [&](double u, double v) { return std::abs(u - v) <= 1e-12 * (hi - lo); }), roots.end());
  return roots;
}

}  // namespace

double PolynomialFit::operator()(double x) const { return horner(coefficients, x); }

PolynomialFit fit_polynomial(std::span<const double> x, std::span<const double> y, int degree) {
  if (degree < 0) throw InputError("polynomial degree must be >= 0");
  if (x.size() != y.size()) throw InputError("x and y have different lengths");
  const std::size_t n = x.size();
  const auto p = static_cast<std::size_t>(degree) + 1;
  if (n < p + 1)
    throw InputError("too few points for a degree-" + std::to_string(degree) + " fit: " + std::to_string(n) + " given, at least " +
                     std::to_string(p + 1) + " needed (one residual degree of freedom)");
  const auto [mn, mx] = std::minmax_element(x.begin(), x.end());
  const double centre = 0.5 * (*mn + *mx);
  const double half = *mx > *mn ? 0.5 * (*mx - *mn) : 1.0;

  // Scaled variable t = (x - centre) / half keeps the Vandermonde matrix well conditioned.
  Eigen::MatrixXd V(n, p);
  Eigen::VectorXd Y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (x[i] - centre) / half;
    double tp = 1.0;
    for (std::size_t j = 0; j < p; ++j, tp *= t) V(i, j) = tp;
    Y(i) = y[i];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
  qr.setThreshold(1e-10);
  if (static_cast<std::size_t>(qr.rank()) < p)
    throw InputError("singular fit: a degree-" + std::to_string(degree) + " polynomial needs at least " + std::to_string(p) +
                     " distinct factor values");
  const Eigen::VectorXd b = qr.solve(Y);

  // Expand sum_j b_j ((x - centre)/half)^j into powers of x (binomial theorem).
  PolynomialFit fit;
  fit.degree = degree;
  fit.n = n;
  fit.coefficients.assign(p, 0.0);
  for (std::size_t j = 0; j < p; ++j) {
    double binom = 1.0;  // C(j, m)
    for (std::size_t m = 0; m <= j; ++m) {
      // term: b_j / half^j * C(j,m) * x^m * (-centre)^(j-m)
      fit.coefficients[m] += b(j) / std::pow(half, static_cast<double>(j)) * binom * std::pow(-centre, static_cast<double>(j - m));
      binom = binom * static_cast<double>(j - m) / static_cast<double>(m + 1);
    }
  }
  const double mean = Y.mean();
  const Eigen::VectorXd resid = Y - V * b;  // residuals from the scaled fit (exact model)
  fit.residual_ss = resid.squaredNorm();
  fit.total_ss = (Y.array() - mean).square().sum();
  fit.r2 = fit.total_ss > 0.0 ? 1.0 - fit.residual_ss / fit.total_ss : 1.0;
  fit.adj_r2 = 1.0 - (1.0 - fit.r2) * static_cast<double>(n - 1) / static_cast<double>(n - p);
  fit.x_min = *mn;
  fit.x_max = *mx;
  return fit;
}

std::vector<double> solve_polynomial(const std::vector<double>& coefficients, double target, double lo, double hi) {
  if (!(lo <= hi)) throw InputError("root search needs lo <= hi");
  std::vector<double> c = coefficients;
  if (c.empty()) c.push_back(0.0);
  c[0] -= target;
  return roots_in(c, lo, hi);
}

std::vector<double> inverse(const PolynomialFit& fit, double target) { return solve_polynomial(fit.coefficients, target, fit.x_min, fit.x_max); }

double relative_error(double value, double reference) {
  if (reference == 0.0) throw InputError("relative error against a reference of zero");
  return std::abs(value - reference) / std::abs(reference);
}

}  // namespace flail::doe

namespace flail::doe {

double LogisticFit::operator()(double x) const { return lower + (upper - lower) / (1.0 + std::exp(-(x - midpoint) / width)); }

namespace {

double logistic_ss(std::span<const double> x, std::span<const double> y, const LogisticFit& f) {
  double ss = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) ss += (y[i] - f(x[i])) * (y[i] - f(x[i]));
  return ss;
}

// Levenberg-Marquardt over (midpoint, width) from a start; returns the fit it ends at.
LogisticFit levenberg_marquardt(std::span<const double> x, std::span<const double> y, LogisticFit f) {
  double ss = logistic_ss(x, y, f), lambda = 1e-3;
  const double span = f.x_max - f.x_min;
  for (int it = 0; it < 500; ++it) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double z = (x[i] - f.midpoint) / f.width;
      const double s = 1.0 / (1.0 + std::exp(-z));
      const double ds = (f.upper - f.lower) * s * (1.0 - s);
      const Eigen::Vector2d jac(-ds / f.width, -ds * z / f.width);  // d y / d(midpoint, width)
      jtj += jac * jac.transpose();
      jtr += jac * (y[i] - f(x[i]));
    }
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::Matrix2d a = jtj;
      a.diagonal() *= 1.0 + lambda;
      a.diagonal().array() += 1e-300;
      const Eigen::Vector2d step = a.ldlt().solve(jtr);
      LogisticFit g = f;
      g.midpoint += step[0];
      g.width += step[1];
      // Keep the sign of the width (the direction of the curve) and a width above 1e-9 spans.
      if (g.width * f.width > 0.0 && std::abs(g.width) > 1e-9 * span && std::isfinite(g.midpoint)) {
        const double gs = logistic_ss(x, y, g);
        if (gs < ss) {
          const double gain = ss - gs;
          f = g;
          ss = gs;
          lambda = std::max(lambda / 10.0, 1e-12);
          improved = gain > 1e-15 * (ss + 1e-300);
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }
  f.residual_ss = ss;
  return f;
}

}  // namespace

LogisticFit fit_logistic(std::span<const double> x, std::span<const double> y, double lower, double upper) {
  if (x.size() != y.size()) throw InputError("x and y have different lengths");
  if (!(upper > lower)) throw InputError("logistic fit: the upper asymptote must be above the lower one");
  if (x.size() < 3) throw InputError("too few points for a logistic fit: " + std::to_string(x.size()) + " (at least 3)");
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) throw InputError("logistic fit: a point is not finite");
    if (y[i] < lower || y[i] > upper)
      throw InputError("logistic fit: y = " + std::to_string(y[i]) + " lies outside the asymptotes [" + std::to_string(lower) + ", " +
                       std::to_string(upper) + "]");
    pts.emplace_back(x[i], y[i]);
  }
  std::sort(pts.begin(), pts.end());
  LogisticFit f;
  f.lower = lower;
  f.upper = upper;
  f.n = x.size();
  f.x_min = pts.front().first;
  f.x_max = pts.back().first;
  const double eps = 1e-9 * (upper - lower);
  const bool inside = std::any_of(pts.begin(), pts.end(), [&](const auto& p) { return p.second > lower + eps && p.second < upper - eps; });
  if (!inside) {
    std::string between;
    for (std::size_t i = 0; i + 1 < pts.size() && between.empty(); ++i)
      if (pts[i].second != pts[i + 1].second)
        between =
            " (it steps between x = " + std::to_string(pts[i].first) + " and x = " + std::to_string(pts[i + 1].first) + ": put levels between them)";
    throw InputError(
        "logistic fit: no point lies strictly between the asymptotes, the curve's midpoint and width are not "
        "determined" +
        between);
  }
  if (!(f.x_max > f.x_min)) throw InputError("logistic fit: all points have the same x");
  // Direction from the ends; the midpoint where the sorted points cross halfway.
  const double half = 0.5 * (lower + upper);
  const double sign = pts.back().second >= pts.front().second ? 1.0 : -1.0;
  double mid = 0.5 * (f.x_min + f.x_max);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double a = pts[i].second - half, b = pts[i + 1].second - half;
    if (a == 0.0) {
      mid = pts[i].first;
      break;
    }
    if (a * b < 0.0) {
      mid = pts[i].first + (pts[i + 1].first - pts[i].first) * a / (a - b);
      break;
    }
  }
  const double span = f.x_max - f.x_min;
  LogisticFit best;
  best.residual_ss = std::numeric_limits<double>::infinity();
  for (double w : {0.01, 0.03, 0.1, 0.3, 1.0}) {
    LogisticFit start = f;
    start.midpoint = mid;
    start.width = sign * w * span;
    const LogisticFit r = levenberg_marquardt(x, y, start);
    if (r.residual_ss < best.residual_ss) best = r;
  }
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  best.total_ss = 0.0;
  for (double v : y) best.total_ss += (v - mean) * (v - mean);
  best.r2 = best.total_ss > 0.0 ? 1.0 - best.residual_ss / best.total_ss : 1.0;
  return best;
}

std::vector<double> inverse(const LogisticFit& fit, double target) {
  if (!(target > fit.lower && target < fit.upper)) return {};
  const double x = fit.midpoint + fit.width * std::log((target - fit.lower) / (fit.upper - target));
  if (x < fit.x_min || x > fit.x_max) return {};
  return {x};
}

}  // namespace flail::doe
