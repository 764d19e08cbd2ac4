#include "flail/doe/design.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string_view>

#include "flail/doe/error.hpp"

namespace flail::doe {

const char* to_string(PointType type) {
  switch (type) {
    case PointType::Factorial:
      return "factorial";
    case PointType::Axial:
      return "axial";
    case PointType::Centre:
      return "centre";
    case PointType::Edge:
      return "edge";
    case PointType::Screening:
      return "screening";
  }
  return "?";
}

std::vector<double> single_factor_levels(double first, double last, double step) {
  if (!(step != 0.0) || !std::isfinite(step) || (last - first) / step < 0.0)
    throw InputError("single-factor levels: step must be non-zero and point from first to last");
  const double count = std::floor((last - first) / step + 1e-6);
  std::vector<double> levels;
  // first + i*step (not repeated addition) keeps 0.40 + 4*0.05 from drifting.
  for (std::size_t i = 0; i <= static_cast<std::size_t>(count); ++i) levels.push_back(first + static_cast<double>(i) * step);
  return levels;
}

std::vector<std::vector<double>> steepest_ascent_path(const std::vector<double>& start, const std::vector<double>& step, std::size_t points) {
  if (start.size() != step.size() || start.empty()) throw InputError("steepest ascent: start and step need the same, non-zero, number of factors");
  std::vector<std::vector<double>> path(points, std::vector<double>(start.size()));
  for (std::size_t i = 0; i < points; ++i)
    for (std::size_t j = 0; j < start.size(); ++j) path[i][j] = start[j] + static_cast<double>(i) * step[j];
  return path;
}

double ccd_alpha(std::size_t k, const CcdOptions& options) {
  switch (options.alpha) {
    case Alpha::Rotatable:
      return std::pow(std::pow(2.0, static_cast<double>(k)), 0.25);
    case Alpha::FaceCentred:
      return 1.0;
    case Alpha::Given:
      if (!(options.alpha_value > 0.0)) throw InputError("CCD: alpha must be positive");
      return options.alpha_value;
  }
  return 1.0;
}

namespace {
// 2^k full factorial in standard (Yates) order: the first factor alternates fastest.
void append_factorial(Design& d, std::size_t k) {
  for (std::size_t run = 0; run < (std::size_t{1} << k); ++run) {
    std::vector<double> x(k);
    for (std::size_t j = 0; j < k; ++j) x[j] = ((run >> j) & 1U) ? 1.0 : -1.0;
    d.coded.push_back(std::move(x));
    d.type.push_back(PointType::Factorial);
  }
}
void append_centre(Design& d, std::size_t k, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    d.coded.emplace_back(k, 0.0);
    d.type.push_back(PointType::Centre);
  }
}
}  // namespace

Design central_composite(std::size_t k, const CcdOptions& options) {
  if (k < 2 || k > 10) throw InputError("CCD: number of factors must be 2..10");
  const double a = ccd_alpha(k, options);
  Design d;
  d.factors = k;
  append_factorial(d, k);
  for (std::size_t j = 0; j < k; ++j)
    for (const double s : {-a, a}) {
      std::vector<double> x(k, 0.0);
      x[j] = s;
      d.coded.push_back(std::move(x));
      d.type.push_back(PointType::Axial);
    }
  append_centre(d, k, options.centre_points);
  return d;
}

Design box_behnken(std::size_t k, std::size_t centre_points) {
  // For k = 3, 4, 5 the Box-Behnken design is the balanced incomplete block of all pairs;
  // k >= 6 uses other blocks (triples etc.) and is not provided.
  if (k < 3 || k > 5) throw InputError("Box-Behnken: number of factors must be 3..5");
  Design d;
  d.factors = k;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j)
      for (const double bj : {-1.0, 1.0})
        for (const double bi : {-1.0, 1.0}) {
          std::vector<double> x(k, 0.0);
          x[i] = bi;
          x[j] = bj;
          d.coded.push_back(std::move(x));
          d.type.push_back(PointType::Edge);
        }
  append_centre(d, k, centre_points);
  return d;
}

Design plackett_burman(std::size_t k) {
  // Generator rows: Plackett & Burman (1946), as tabulated in Montgomery, Design and
  // Analysis of Experiments, table 8.24 (N = 4 and 8 are the cyclic 2^(k-p) equivalents).
  struct Generator {
    std::size_t n;
    std::string_view row;
  };
  static constexpr std::array<Generator, 6> generators{{
      {4, "++-"},
      {8, "+++-+--"},
      {12, "++-+++---+-"},
      {16, "++++-+-++--+---"},
      {20, "++--++++-+-+----++-"},
      {24, "+++++-+-++--++--+-+----"},
  }};
  if (k < 1) throw InputError("Plackett-Burman: need at least one factor");
  for (const auto& g : generators) {
    if (g.n - 1 < k) continue;
    Design d;
    d.factors = k;
    const std::size_t m = g.n - 1;
    for (std::size_t r = 0; r < m; ++r) {
      std::vector<double> x(k);
      // Row r is the generator shifted right r times (cyclic).
      for (std::size_t j = 0; j < k; ++j) x[j] = g.row[(j + m - r) % m] == '+' ? 1.0 : -1.0;
      d.coded.push_back(std::move(x));
      d.type.push_back(PointType::Screening);
    }
    d.coded.emplace_back(k, -1.0);
    d.type.push_back(PointType::Screening);
    return d;
  }
  throw InputError("Plackett-Burman: at most 23 factors are supported");
}

std::vector<std::size_t> randomised_order(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  // Unbiased draw from [0, bound]: reject the top partial block of the 64-bit range.
  const auto bounded = [&engine](std::uint64_t bound) {
    if (bound == 0) return std::uint64_t{0};
    const std::uint64_t range = bound + 1;
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - (std::numeric_limits<std::uint64_t>::max() % range + 1) % range;
    std::uint64_t v = engine();
    while (v > limit) v = engine();
    return v % range;
  };
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  for (std::size_t i = n; i > 1; --i) {
    const auto j = static_cast<std::size_t>(bounded(i - 1));
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

std::vector<std::vector<double>> to_actual(const Design& design, const std::vector<Factor>& factors) {
  if (factors.size() != design.factors)
    throw InputError("design has " + std::to_string(design.factors) + " factors but " + std::to_string(factors.size()) + " factor ranges were given");
  std::vector<std::vector<double>> actual = design.coded;
  for (auto& row : actual)
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = factors[j].to_actual(row[j]);
  return actual;
}

}  // namespace flail::doe
