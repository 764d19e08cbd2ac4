#pragma once
// JSON documents of the DOE results (nlohmann::json). The layout is documented in
// docs/doe.md. Non-finite numbers (F and p on rows without a test) are written as null.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flail/doe/design.hpp"
#include "flail/doe/optimise.hpp"
#include "flail/doe/paper_report.hpp"
#include "flail/doe/regression.hpp"
#include "flail/doe/rsm.hpp"

namespace flail::doe {

[[nodiscard]] nlohmann::json number_or_null(double v);
[[nodiscard]] nlohmann::json to_json(const AnovaRow& row);
/// "coefficients" {"x^0": c0, ...}, "r2", "adj_r2", "residual_ss", "n", "x_range".
[[nodiscard]] nlohmann::json to_json(const PolynomialFit& fit);
/// "coefficients"/"std_errors" by term name (with "Intercept"), "anova" rows, "lack_of_fit",
/// "pure_error", "r2", "adj_r2", "pred_r2", "press", "adeq_precision", "std_dev", "mean", "cv_pct".
[[nodiscard]] nlohmann::json to_json(const RsmFit& fit);
/// "coded" by term letter, "actual" by factor name when factors are given, "predicted".
[[nodiscard]] nlohmann::json to_json(const Optimum& optimum, const ResponseSurface& model, const std::vector<Factor>& factors);
[[nodiscard]] nlohmann::json to_json(const Design& design, const std::vector<Factor>& factors, const std::vector<std::size_t>& run_order);
[[nodiscard]] nlohmann::json to_json(const std::vector<PaperFigure>& figures);

}  // namespace flail::doe
