#include "flail/doe/optimise.hpp"

#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "flail/doe/error.hpp"

namespace flail::doe {
namespace {

// Radical inverse in base b (Halton 1960): deterministic, well spread start points.
double radical_inverse(std::size_t i, std::size_t base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= static_cast<double>(base);
    r += f * static_cast<double>(i % base);
    i /= base;
  }
  return r;
}
constexpr std::size_t kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};

struct Problem {
  const ResponseSurface* model;
  const OptimiseOptions* options;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto& p = *static_cast<Problem*>(data);
  const double y = p.model->predict(x);
  double sign = 1.0, value = y;
  std::vector<double> g;
  if (!grad.empty()) g = p.model->gradient(x);
  switch (p.options->goal) {
    case Goal::Minimise:
      break;
    case Goal::Maximise:
      sign = -1.0;
      value = -y;
      break;
    case Goal::Target:
      value = (y - p.options->target) * (y - p.options->target);
      sign = 2.0 * (y - p.options->target);
      break;
  }
  for (std::size_t j = 0; j < grad.size(); ++j) grad[j] = sign * g[j];
  return value;
}

// ||x||^2: the sphere region's constraint, and the Target goal's second-stage objective.
double squared_norm(const std::vector<double>& x, std::vector<double>& grad, void*) {
  double s = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    s += x[j] * x[j];
    if (!grad.empty()) grad[j] = 2.0 * x[j];
  }
  return s;
}

double sphere_constraint(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const double r = *static_cast<double*>(data);
  return squared_norm(x, grad, nullptr) - r * r;  // <= 0 inside
}

// Goal::Target, second stage: the constraint yhat(x) = target (least ||x||^2 subject to it).
double on_target(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  const auto& p = *static_cast<Problem*>(data);
  if (!grad.empty()) grad = p.model->gradient(x);
  return p.model->predict(x) - p.options->target;
}

}  // namespace

Optimum optimise(const ResponseSurface& model, const OptimiseOptions& options) {
  const std::size_t k = model.factors;
  if (k == 0) throw InputError("optimise: model has no factors");
  if (!(options.radius > 0.0)) throw InputError("optimise: radius must be positive");
  if (k > std::size(kPrimes)) throw InputError("optimise: at most 16 factors");
  const std::size_t starts = options.starts > 0 ? options.starts : std::max<std::size_t>(27, 8 * k);

  Problem problem{&model, &options};
  double radius = options.radius;
  Optimum best;
  double best_value = std::numeric_limits<double>::infinity();
  // One local search per start; `nearest` = the Target goal's second stage.
  auto search = [&](bool nearest, auto&& accept) {
    for (std::size_t s = 0; s <= starts; ++s) {
      std::vector<double> x(k, 0.0);  // s = 0: the design centre
      if (s > 0)
        for (std::size_t j = 0; j < k; ++j) x[j] = 0.8 * radius * (2.0 * radical_inverse(s, kPrimes[j]) - 1.0);
      if (options.region == Region::Sphere) {
        double n2 = 0.0;
        for (const double v : x) n2 += v * v;
        if (n2 > 0.64 * radius * radius)
          for (auto& v : x) v *= 0.8 * radius / std::sqrt(n2);
      }
      nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(k));
      opt.set_lower_bounds(std::vector<double>(k, -radius));
      opt.set_upper_bounds(std::vector<double>(k, radius));
      if (nearest) {
        opt.set_min_objective(squared_norm, nullptr);
        opt.add_equality_constraint(on_target, &problem, 1e-10);
      } else {
        opt.set_min_objective(objective, &problem);
      }
      if (options.region == Region::Sphere) opt.add_inequality_constraint(sphere_constraint, &radius, 1e-12);
      opt.set_xtol_abs(1e-12);
      opt.set_ftol_abs(1e-15);
      opt.set_maxeval(2000);
      double value = 0.0;
      try {
        opt.optimize(x, value);
      } catch (const nlopt::roundoff_limited&) {
        // Converged as far as floating point allows; x holds the best point.
        std::vector<double> unused;
        value = nearest ? squared_norm(x, unused, nullptr) : objective(x, unused, &problem);
      } catch (const std::exception&) {
        continue;  // a failed local search: other starts remain
      }
      accept(x, value);
    }
  };
  search(false, [&](const std::vector<double>& x, double value) {
    if (value < best_value) {
      best_value = value;
      best.coded = x;
    }
  });
  if (options.goal == Goal::Target && !best.coded.empty()) {
    // Reached (to a millionth of the target's scale): the reaching point nearest the centre.
    const double tol = 1e-6 * std::max(1.0, std::abs(options.target));
    if (std::sqrt(best_value) <= tol) {
      std::vector<double> unused;
      double least = squared_norm(best.coded, unused, nullptr);
      search(true, [&](const std::vector<double>& x, double value) {
        const double miss = std::abs(model.predict(x) - options.target);
        std::vector<double> no_gradient;
        const bool inside = options.region == Region::Cube || squared_norm(x, no_gradient, nullptr) <= radius * radius * (1.0 + 1e-9);
        if (miss <= tol && inside && value < least) {
          least = value;
          best.coded = x;
        }
      });
    }
  }
  if (best.coded.empty()) throw std::runtime_error("optimise: every local search failed");
  best.predicted = model.predict(best.coded);
  return best;
}

ToleranceRegion tolerance_region(const ResponseSurface& model, double target, double tolerance, Region region, double radius, std::size_t grid) {
  const std::size_t k = model.factors;
  if (grid < 2) throw InputError("tolerance region: need at least 2 grid points per factor");
  ToleranceRegion out;
  std::size_t total = 1;
  for (std::size_t j = 0; j < k; ++j) total *= grid;
  std::vector<double> x(k);
  for (std::size_t idx = 0; idx < total; ++idx) {
    std::size_t rest = idx;
    double n2 = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      x[j] = -radius + 2.0 * radius * static_cast<double>(rest % grid) / static_cast<double>(grid - 1);
      rest /= grid;
      n2 += x[j] * x[j];
    }
    if (region == Region::Sphere && n2 > radius * radius * (1.0 + 1e-12)) continue;
    ++out.points_total;
    if (std::abs(model.predict(x) - target) > tolerance) continue;
    if (out.points_inside++ == 0) {
      out.coded_min = x;
      out.coded_max = x;
    }
    for (std::size_t j = 0; j < k; ++j) {
      out.coded_min[j] = std::min(out.coded_min[j], x[j]);
      out.coded_max[j] = std::max(out.coded_max[j], x[j]);
    }
  }
  out.fraction = out.points_total ? static_cast<double>(out.points_inside) / static_cast<double>(out.points_total) : 0.0;
  return out;
}

}  // namespace flail::doe
