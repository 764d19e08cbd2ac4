#pragma once
// Calibration campaigns (docs/calibration.md §5): a rig, a specimen, the fixed parameters,
// the factors (which material or interaction parameter each is), a design, repeats with
// seeds and the measured target, read strictly from YAML (unknown keys refused with
// file:line:column, key and what was expected).
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flail/calib/rigs.hpp"

namespace flail::calib {

struct FactorSpec {
  std::string name;  // column name in results.csv
  std::string parameter;  // restitution | static_friction | rolling_friction (interaction pairs)
      // density_kg_m3 | shear_modulus_pa | poisson_ratio (a material)
      // bond_critical_stress_pa (bond types; threshing rig)
      // drum_speed_rpm (threshing rig)
  std::vector<std::pair<std::string, std::string>> pairs;  // interaction parameters: material pairs
  std::string material;  // material parameters
  std::vector<std::string> bond_types;  // bond_critical_stress_pa: normal and shear set together
  // Central composite designs: actual values at the coded levels (the design's
  // coded_levels, e.g. Table 6), or the actual values at coded -1 and +1 (linear coding).
  std::vector<double> levels;
  double low = std::numeric_limits<double>::quiet_NaN(), high = std::numeric_limits<double>::quiet_NaN();
  bool is_interaction() const { return !pairs.empty(); }
};

struct DesignPoint {
  std::string label;  // "1", "2", ... or the steepest-ascent group A, B, ...
  std::vector<double> actual;  // one per factor
  std::vector<double> coded;  // ccd: coded values (else empty)
};

struct DesignSpec {
  std::string type = "levels";  // levels | steepest_ascent | ccd | points
  std::vector<DesignPoint> points;
  double alpha = 0.0;  // ccd
  std::vector<double> coded_levels;  // ccd: the coded levels the factors' `levels` belong to
};

struct AnalysisSpec {
  int fit_degree = 2;  // levels: polynomial degree of the mean response
  std::string fit_scale = "linear";  // levels: linear | log (the fit in log10 of the factor)
  std::string fit_model = "polynomial";  // levels: polynomial (degree fit_degree) | logistic (between fit_bounds)
  double fit_lower = 0.0, fit_upper = 100.0;  // logistic: the asymptotes (a rate in %: 0 and 100)
  std::string rsm_response = "relative_error_pct";  // ccd: relative_error_pct | mean
  std::string goal = "minimise";  // ccd: minimise | target
  std::string region = "sphere";  // ccd optimum: sphere (radius alpha) | cube (radius 1)
};

struct StudySpec {  // the published numbers the campaign reproduces (report side by side)
  std::string source;  // e.g. "Table 2"
  std::vector<double> responses;  // one per design point (mean response, or Y % for a ccd)
  std::vector<double> calibrated;  // one per factor
  double verification = std::numeric_limits<double>::quiet_NaN();
  double verification_error_pct = std::numeric_limits<double>::quiet_NaN();
  bool any() const { return !source.empty() || !responses.empty() || !calibrated.empty(); }
};

// Verification runs repeated at further values of one run condition (the threshing rig's
// drum speed): the calibrated values checked against the target at the design's condition
// (`base`), and reported at every value.
struct ConditionSweep {
  std::string name;  // drum_speed_rpm
  std::vector<double> values;  // in the order given; `base` is run too
  double base = 0.0;  // the condition of the design runs
  bool any() const { return !name.empty(); }
};

struct Campaign {
  std::string name;
  std::string file;  // where it was read from (messages)
  std::string text;  // the file's text (copied into the output folder; resume compares it)
  RigSpec rig;  // the fixed parameters and settings
  std::vector<FactorSpec> factors;
  DesignSpec design;
  int repeats = 5;
  std::vector<std::uint64_t> seeds;  // one per repeat (seed + r unless listed)
  std::string response;  // one of rig_outputs(rig)
  double target = 0.0;  // measured value of the response
  std::string target_quantity;  // e.g. glume_steel_bounce_height
  AnalysisSpec analysis;
  bool verify = true;
  int verification_repeats = 5;
  ConditionSweep sweep;  // empty: verification at the design's conditions only
  StudySpec study;
};

Campaign read_campaign_file(const std::string& path);
Campaign read_campaign_string(const std::string& text, const std::string& name);

// The rig with the factors set to `actual` (one value per factor) and, when `condition` is
// finite, the sweep's condition set to it.
RigSpec rig_at(const Campaign& c, const std::vector<double>& actual, double condition = std::numeric_limits<double>::quiet_NaN());

// The verification runs' condition values: the sweep's, with its base first when the list
// lacks it; {NaN} without a sweep.
std::vector<double> verification_conditions(const Campaign& c);

// ccd: actual value of factor f at a coded value (piecewise linear through the levels).
double actual_from_coded(const Campaign& c, std::size_t f, double coded);

}  // namespace flail::calib
