#pragma once
// Statistics of a campaign (the DOE library, docs/doe.md) and its report (docs/calibration.md
// §5.4): per-point means, then by design type a polynomial fit inverted for the target
// (single-factor levels), the best point of a steepest-ascent path, or a quadratic response
// surface with ANOVA and its optimum (central composite design); the verification runs at
// the calibrated values and their relative error to the measured target, and the
// verification runs of a condition sweep (drum speeds of the threshing rig).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flail/calib/campaign.hpp"
#include "flail/doe/regression.hpp"
#include "flail/doe/rsm.hpp"

namespace flail::calib {

struct RunRecord;

struct PointSummary {
  std::string label;
  std::vector<double> actual, coded;
  int n = 0;  // runs with a response
  double mean = 0.0, sd = 0.0;  // of the response over the repeats
  double relative_error_pct = 0.0;  // |mean - target| / |target| x 100
};

// The verification runs at one value of the campaign's sweep condition (drum speed).
struct SweepPoint {
  double condition = 0.0;
  int n = 0;
  double mean = 0.0, sd = 0.0, relative_error_pct = 0.0;  // of the response
  std::vector<double> output_means;  // every rig output, rig_outputs order
};

struct CampaignAnalysis {
  std::string method;  // polynomial_fit | logistic_fit | steepest_ascent | response_surface | best_point
  std::vector<PointSummary> points;
  std::optional<doe::PolynomialFit> fit;
  std::optional<doe::LogisticFit> logistic;  // analysis.fit_model: logistic
  std::vector<double> inverse_solutions;
  std::optional<doe::RsmFit> rsm;
  std::vector<double> rsm_response;  // per point: what the surface was fitted to
  std::vector<double> optimum_coded;
  double optimum_predicted = 0.0;
  // A surface fitted to relative errors and minimised (the study's objective): the other
  // objective beside it, the quadratic model of the point means solved for mean = target
  // (the solution nearest the design centre; doe::Goal::Target). Not verified by runs.
  std::optional<doe::RsmFit> mean_rsm;
  std::vector<double> target_coded, target_actual;
  double target_predicted = 0.0;
  std::string target_note;  // why there is none
  std::size_t best_point = 0;  // steepest ascent / best point
  std::vector<double> calibrated;  // actual per factor; empty: none
  std::string note;  // why nothing was calibrated, etc.
  // Verification at the design's conditions (the sweep's base value).
  int verification_n = 0;
  double verification_mean = 0.0, verification_sd = 0.0, verification_error_pct = 0.0;
  std::vector<SweepPoint> sweep;  // a sweep: per condition value, ascending
};

CampaignAnalysis analyse(const Campaign& c, const std::vector<RunRecord>& design);
void add_verification(CampaignAnalysis& a, const Campaign& c, const std::vector<RunRecord>& verification);

// report.md, report.json and figures/ in `dir`.
void write_report(const Campaign& c, const CampaignAnalysis& a, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification,
                  const std::filesystem::path& dir);

}  // namespace flail::calib
