#include "flail/doe/bayesopt.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <numeric>
#include <random>

#include "flail/doe/error.hpp"

namespace flail::doe {
namespace {

// Uniform [0, 1) from the raw 64-bit stream (53 high bits), independent of the library's
// distribution implementation.
double uniform01(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

// Gaussian process on inputs in [0, 1]^k, outputs standardised, Matern 5/2 ARD kernel.
class GaussianProcess {
 public:
  void fit(const std::vector<Eigen::VectorXd>& u, const std::vector<double>& y) {
    u_ = u;
    const auto n = static_cast<Eigen::Index>(y.size());
    mean_ = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(n);
    double var = 0.0;
    for (const double v : y) var += (v - mean_) * (v - mean_);
    scale_ = var > 0.0 ? std::sqrt(var / static_cast<double>(n)) : 1.0;
    z_.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) z_(i) = (y[static_cast<std::size_t>(i)] - mean_) / scale_;
    // Hyperparameters by maximum marginal likelihood: log length scales, log signal and
    // noise variances, BOBYQA from a few fixed starts.
    const std::size_t k = static_cast<std::size_t>(u.front().size());
    std::vector<double> lo(k + 2), hi(k + 2);
    for (std::size_t j = 0; j < k; ++j) {
      lo[j] = std::log(0.05);
      hi[j] = std::log(5.0);
    }
    lo[k] = std::log(0.05);
    hi[k] = std::log(20.0);
    lo[k + 1] = std::log(1e-6);
    hi[k + 1] = std::log(1.0);
    double best = -std::numeric_limits<double>::infinity();
    std::vector<double> best_theta;
    for (const double ell : {0.2, 0.5, 1.5}) {
      std::vector<double> theta(k + 2, std::log(ell));
      theta[k] = 0.0;
      theta[k + 1] = std::log(1e-2);
      nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(k + 2));
      opt.set_lower_bounds(lo);
      opt.set_upper_bounds(hi);
      opt.set_max_objective(
          [](const std::vector<double>& t, std::vector<double>&, void* self) { return static_cast<GaussianProcess*>(self)->log_likelihood(t); },
          this);
      opt.set_xtol_rel(1e-4);
      opt.set_maxeval(300);
      double value = 0.0;
      try {
        opt.optimize(theta, value);
      } catch (const std::exception&) {
        value = log_likelihood(theta);
      }
      if (value > best) {
        best = value;
        best_theta = theta;
      }
    }
    set_theta(best_theta);
    factorise();
  }

  // Posterior mean and standard deviation of the latent function (original units).
  void predict(const Eigen::VectorXd& u, double& mean, double& sd) const {
    const auto n = static_cast<Eigen::Index>(u_.size());
    Eigen::VectorXd kx(n);
    for (Eigen::Index i = 0; i < n; ++i) kx(i) = kernel(u, u_[static_cast<std::size_t>(i)]);
    mean = mean_ + scale_ * kx.dot(alpha_);
    const Eigen::VectorXd v = chol_.matrixL().solve(kx);
    const double var = std::max(signal_ - v.squaredNorm(), 1e-12 * signal_);
    sd = scale_ * std::sqrt(var);
  }
  [[nodiscard]] double observation_scale() const { return scale_; }

 private:
  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    const double r = std::sqrt(((a - b).array() / length_.array()).square().sum());
    const double s5 = std::sqrt(5.0) * r;
    return signal_ * (1.0 + s5 + 5.0 * r * r / 3.0) * std::exp(-s5);  // Matern 5/2
  }
  void set_theta(const std::vector<double>& t) {
    const std::size_t k = t.size() - 2;
    length_.resize(static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < k; ++j) length_(static_cast<Eigen::Index>(j)) = std::exp(t[j]);
    signal_ = std::exp(t[k]);
    noise_ = std::exp(t[k + 1]);
  }
  bool factorise() {
    const auto n = static_cast<Eigen::Index>(u_.size());
    Eigen::MatrixXd K(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) K(i, j) = K(j, i) = kernel(u_[static_cast<std::size_t>(i)], u_[static_cast<std::size_t>(j)]);
    K.diagonal().array() += noise_ + 1e-10;
    chol_.compute(K);
    if (chol_.info() != Eigen::Success) return false;
    alpha_ = chol_.solve(z_);
    return true;
  }
  double log_likelihood(const std::vector<double>& t) {
    set_theta(t);
    if (!factorise()) return -1e300;
    const double logdet = 2.0 * chol_.matrixLLT().diagonal().array().log().sum();
    return -0.5 * z_.dot(alpha_) - 0.5 * logdet;
  }

  std::vector<Eigen::VectorXd> u_;
  Eigen::VectorXd z_, alpha_, length_;
  Eigen::LLT<Eigen::MatrixXd> chol_;
  double mean_ = 0.0, scale_ = 1.0, signal_ = 1.0, noise_ = 1e-2;
};

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

struct Box {
  Eigen::VectorXd lo, width;
  [[nodiscard]] std::vector<double> to_actual(const Eigen::VectorXd& u) const {
    std::vector<double> x(static_cast<std::size_t>(u.size()));
    for (Eigen::Index j = 0; j < u.size(); ++j) x[static_cast<std::size_t>(j)] = lo(j) + width(j) * u(j);
    return x;
  }
};

// Local refinement of f (to be minimised) on [0,1]^k from u0 with BOBYQA.
Eigen::VectorXd refine(const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& u0) {
  const auto k = static_cast<unsigned>(u0.size());
  std::vector<double> x(u0.data(), u0.data() + u0.size());
  nlopt::opt opt(nlopt::LN_BOBYQA, k);
  opt.set_lower_bounds(std::vector<double>(k, 0.0));
  opt.set_upper_bounds(std::vector<double>(k, 1.0));
  opt.set_min_objective(
      [](const std::vector<double>& v, std::vector<double>&, void* data) {
        const auto& fn = *static_cast<const std::function<double(const Eigen::VectorXd&)>*>(data);
        return fn(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
      },
      const_cast<std::function<double(const Eigen::VectorXd&)>*>(&f));
  opt.set_xtol_abs(1e-6);
  opt.set_maxeval(400);
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // keep the best point reached
  }
  return Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

}  // namespace

BayesOptResult bayesian_minimise(const std::function<double(const std::vector<double>&)>& objective, const BayesOptOptions& options) {
  const std::size_t k = options.lower.size();
  if (k == 0 || options.upper.size() != k) throw InputError("Bayesian optimisation: lower and upper bounds needed");
  Box box{Eigen::VectorXd(static_cast<Eigen::Index>(k)), Eigen::VectorXd(static_cast<Eigen::Index>(k))};
  for (std::size_t j = 0; j < k; ++j) {
    if (!(options.upper[j] > options.lower[j])) throw InputError("Bayesian optimisation: upper must exceed lower");
    box.lo(static_cast<Eigen::Index>(j)) = options.lower[j];
    box.width(static_cast<Eigen::Index>(j)) = options.upper[j] - options.lower[j];
  }
  const std::size_t n0 = options.initial_points ? options.initial_points : 2 * k + 2;
  if (options.max_evaluations < n0) throw InputError("Bayesian optimisation: budget smaller than the initial design");

  std::mt19937_64 engine(options.seed);
  BayesOptResult result;
  std::vector<Eigen::VectorXd> u;
  const auto evaluate = [&](const Eigen::VectorXd& ui) {
    const auto x = box.to_actual(ui);
    const double y = objective(x);
    if (!std::isfinite(y)) throw InputError("Bayesian optimisation: objective returned a non-finite value");
    u.push_back(ui);
    result.x.push_back(x);
    result.y.push_back(y);
  };

  // Initial Latin hypercube: one point per stratum and factor, strata shuffled per factor.
  std::vector<std::vector<std::size_t>> strata(k);
  for (std::size_t j = 0; j < k; ++j) {
    strata[j].resize(n0);
    std::iota(strata[j].begin(), strata[j].end(), std::size_t{0});
    for (std::size_t i = n0; i > 1; --i) std::swap(strata[j][i - 1], strata[j][engine() % i]);
  }
  for (std::size_t i = 0; i < n0; ++i) {
    Eigen::VectorXd ui(static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < k; ++j)
      ui(static_cast<Eigen::Index>(j)) = (static_cast<double>(strata[j][i]) + uniform01(engine)) / static_cast<double>(n0);
    evaluate(ui);
  }

  GaussianProcess gp;
  while (result.x.size() < options.max_evaluations) {
    gp.fit(u, result.y);
    // Noisy incumbent: the best posterior mean at an evaluated point.
    double incumbent = std::numeric_limits<double>::infinity();
    for (const auto& ui : u) {
      double m = 0, s = 0;
      gp.predict(ui, m, s);
      incumbent = std::min(incumbent, m);
    }
    const std::function<double(const Eigen::VectorXd&)> neg_ei = [&](const Eigen::VectorXd& ui) {
      double m = 0, s = 0;
      gp.predict(ui, m, s);
      const double z = (incumbent - m) / s;
      return -((incumbent - m) * normal_cdf(z) + s * normal_pdf(z));
    };
    std::vector<std::pair<double, Eigen::VectorXd>> cands;
    for (std::size_t c = 0; c < options.candidates; ++c) {
      Eigen::VectorXd ui(static_cast<Eigen::Index>(k));
      for (std::size_t j = 0; j < k; ++j) ui(static_cast<Eigen::Index>(j)) = uniform01(engine);
      cands.emplace_back(neg_ei(ui), ui);
    }
    std::partial_sort(cands.begin(), cands.begin() + 3, cands.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Eigen::VectorXd next = cands.front().second;
    double best_ei = -cands.front().first;
    for (std::size_t c = 0; c < 3; ++c) {
      const Eigen::VectorXd r = refine(neg_ei, cands[c].second);
      if (-neg_ei(r) > best_ei) {
        best_ei = -neg_ei(r);
        next = r;
      }
    }
    if (options.ei_stop > 0.0 && best_ei < options.ei_stop * gp.observation_scale()) break;
    evaluate(next);
  }

  // Recommendation: minimiser of the posterior mean, refined from the best evaluated point.
  gp.fit(u, result.y);
  const std::function<double(const Eigen::VectorXd&)> mean = [&](const Eigen::VectorXd& ui) {
    double m = 0, s = 0;
    gp.predict(ui, m, s);
    return m;
  };
  std::size_t best_i = 0;
  for (std::size_t i = 1; i < u.size(); ++i)
    if (mean(u[i]) < mean(u[best_i])) best_i = i;
  const Eigen::VectorXd ubest = refine(mean, u[best_i]);
  result.best_x = box.to_actual(ubest);
  result.best_mean = mean(ubest);
  result.evaluations = result.x.size();
  return result;
}

BayesOptResult calibrate_to_target(const std::function<double(const std::vector<double>&)>& response, double target, const BayesOptOptions& options) {
  return bayesian_minimise(
      [&](const std::vector<double>& x) {
        const double d = response(x) - target;
        return d * d;
      },
      options);
}

}  // namespace flail::doe
