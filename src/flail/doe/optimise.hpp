#pragma once
// Optimisation of a fitted response surface inside the experimental region.

#include <cstddef>
#include <vector>

#include "flail/doe/rsm.hpp"

namespace flail::doe {

enum class Goal { Minimise, Maximise, Target };
/// Cube: every coded factor in [-radius, radius]. Sphere: ||x|| <= radius (the region a
/// rotatable CCD covers; radius = alpha).
enum class Region { Cube, Sphere };

struct OptimiseOptions {
  Goal goal = Goal::Minimise;
  double target = 0.0;  ///< for Goal::Target: yhat = target, the solution nearest the design centre
  Region region = Region::Cube;
  double radius = 1.0;
  std::size_t starts = 0;  ///< local starts; 0 = max(27, 8 k)
};

struct Optimum {
  std::vector<double> coded;
  double predicted = 0.0;
};

/// Multi-start SLSQP (NLopt LD_SLSQP, analytic gradient) from a deterministic start set:
/// the centre plus the first `starts` points of a Halton sequence scaled to 0.8 radius.
/// Returns the best local optimum found. Goal::Target: where the model reaches the target
/// inside the region, its solutions form a surface, so the one returned is the point of that
/// surface nearest the design centre (least ||x|| subject to yhat(x) = target, the same
/// starts); where it does not, the point of the region whose prediction is nearest the target.
[[nodiscard]] Optimum optimise(const ResponseSurface& model, const OptimiseOptions& options);

/// Where |yhat - target| <= tolerance, estimated on a regular grid with `grid` points per
/// factor over [-radius, radius]^k (sphere: grid points outside the ball are not counted).
struct ToleranceRegion {
  std::size_t points_inside = 0;
  std::size_t points_total = 0;
  double fraction = 0.0;  ///< points_inside / points_total
  std::vector<double> coded_min;  ///< bounding box of the points inside (empty if none)
  std::vector<double> coded_max;
};
[[nodiscard]] ToleranceRegion tolerance_region(const ResponseSurface& model, double target, double tolerance, Region region, double radius,
                                               std::size_t grid = 21);

}  // namespace flail::doe
