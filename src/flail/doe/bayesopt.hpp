#pragma once
// Sequential calibration by Bayesian optimisation: a Gaussian-process surrogate of the
// (noisy, expensive) objective and the expected-improvement acquisition (Jones, Schonlau
// & Welch 1998; noisy incumbent as in Picheny et al. 2013, "plug-in" EI on the posterior
// mean). Each evaluation is one simulation campaign point, so the method is judged by how
// few evaluations it needs; a CCD for k = 3 costs 15 + centre runs before any fit.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace flail::doe {

struct BayesOptOptions {
  std::vector<double> lower, upper;  ///< box of the parameters (actual units)
  std::size_t initial_points = 0;  ///< Latin-hypercube start; 0 = 2k + 2
  std::size_t max_evaluations = 30;  ///< total budget, initial points included
  std::uint64_t seed = 1;  ///< all randomness (LHS, candidates) from mt19937_64(seed)
  std::size_t candidates = 2000;  ///< random candidates per EI maximisation (then refined)
  /// Stop early when the largest expected improvement falls below this fraction of the
  /// standard deviation of the observations (0: use the whole budget).
  double ei_stop = 0.0;
};

struct BayesOptResult {
  std::vector<double> best_x;  ///< minimiser of the GP posterior mean (noise filtered)
  double best_mean = 0.0;  ///< posterior mean there
  std::size_t evaluations = 0;  ///< objective evaluations used
  std::vector<std::vector<double>> x;  ///< every evaluated point, in order
  std::vector<double> y;  ///< and its observed objective
};

/// Minimise a noisy objective over the box. Deterministic for a given seed and objective.
[[nodiscard]] BayesOptResult bayesian_minimise(const std::function<double(const std::vector<double>&)>& objective, const BayesOptOptions& options);

/// Calibrate parameters so that a noisy simulated response matches a measured target:
/// minimises (response(x) - target)^2. With zero-mean noise of variance s^2 its expectation
/// is (r(x) - target)^2 + s^2, so the minimiser is unbiased. best_mean is then the
/// posterior mean of the squared deviation.
[[nodiscard]] BayesOptResult calibrate_to_target(const std::function<double(const std::vector<double>&)>& response, double target,
                                                 const BayesOptOptions& options);

}  // namespace flail::doe
