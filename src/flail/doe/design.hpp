#pragma once
// Experimental designs in coded units, and the coded <-> actual mapping.
//
// Coded units: a factor's low level is -1 and its high level +1; centre 0. Designs are
// generated in coded units; `to_actual` maps them to the factor's physical units.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flail::doe {

/// A factor and the actual values (its own physical units) at coded -1 and +1.
struct Factor {
  std::string name;
  double low = -1.0;  ///< actual value at coded -1
  double high = 1.0;  ///< actual value at coded +1
  [[nodiscard]] double centre() const { return 0.5 * (low + high); }
  [[nodiscard]] double half_range() const { return 0.5 * (high - low); }
  [[nodiscard]] double to_actual(double coded) const { return centre() + coded * half_range(); }
  [[nodiscard]] double to_coded(double actual) const { return (actual - centre()) / half_range(); }
};

/// Kind of each run, as Design-Expert labels them.
enum class PointType { Factorial, Axial, Centre, Edge, Screening };
[[nodiscard]] const char* to_string(PointType type);

/// A design in coded units, rows in standard order.
struct Design {
  std::size_t factors = 0;
  std::vector<std::vector<double>> coded;  ///< one row per run, `factors` columns
  std::vector<PointType> type;  ///< kind of each run
  [[nodiscard]] std::size_t runs() const { return coded.size(); }
};

/// Single-factor sweep first, first+step, ... up to last (inclusive, within step/1e6).
[[nodiscard]] std::vector<double> single_factor_levels(double first, double last, double step);

/// Steepest-ascent (or descent) path: start + i * step, i = 0..points-1, in actual units.
[[nodiscard]] std::vector<std::vector<double>> steepest_ascent_path(const std::vector<double>& start, const std::vector<double>& step,
                                                                    std::size_t points);

/// Central composite design: 2^k factorial points, 2k axial points at +-alpha, centre points.
enum class Alpha { Rotatable, FaceCentred, Given };
struct CcdOptions {
  Alpha alpha = Alpha::Rotatable;
  double alpha_value = 0.0;  ///< used when alpha == Alpha::Given
  std::size_t centre_points = 6;
};
/// Axial distance: rotatable (2^k)^(1/4) (Box & Hunter 1957), face-centred 1, or given.
[[nodiscard]] double ccd_alpha(std::size_t k, const CcdOptions& options);
[[nodiscard]] Design central_composite(std::size_t k, const CcdOptions& options);

/// Box-Behnken design for k = 3..5 (Box & Behnken 1960): for every pair of factors the 2^2
/// factorial at +-1 with the other factors at 0, then centre points.
[[nodiscard]] Design box_behnken(std::size_t k, std::size_t centre_points);

/// Plackett-Burman screening design (Plackett & Burman 1946) for k factors in N runs, N the
/// smallest of 4, 8, 12, 16, 20, 24 with N - 1 >= k: cyclic shifts of the published
/// generator row, then a row of all -1. Uses the first k columns.
[[nodiscard]] Design plackett_burman(std::size_t k);

/// A random run order (a permutation of 0..n-1), reproducible across platforms: Fisher-Yates
/// driven by std::mt19937_64(seed) with our own unbiased bounded draw (rejection sampling),
/// so it does not depend on a standard library's distribution implementation.
[[nodiscard]] std::vector<std::size_t> randomised_order(std::size_t n, std::uint64_t seed);

/// Map every run of a coded design to actual units.
[[nodiscard]] std::vector<std::vector<double>> to_actual(const Design& design, const std::vector<Factor>& factors);

}  // namespace flail::doe
