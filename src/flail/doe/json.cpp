#include "flail/doe/json.hpp"

#include <cmath>

namespace flail::doe {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json to_json(const AnovaRow& row) {
  return {{"source", row.source},         {"ss", number_or_null(row.ss)}, {"df", row.df},
          {"ms", number_or_null(row.ms)}, {"f", number_or_null(row.f)},   {"p", number_or_null(row.p)}};
}

nlohmann::json to_json(const PolynomialFit& fit) {
  nlohmann::json coef = nlohmann::json::object();
  for (std::size_t j = 0; j < fit.coefficients.size(); ++j) coef["x^" + std::to_string(j)] = fit.coefficients[j];
  return {{"degree", fit.degree},
          {"n", fit.n},
          {"coefficients", coef},
          {"r2", fit.r2},
          {"adj_r2", number_or_null(fit.adj_r2)},
          {"residual_ss", fit.residual_ss},
          {"x_range", {fit.x_min, fit.x_max}}};
}

nlohmann::json to_json(const RsmFit& fit) {
  nlohmann::json coef = {{"Intercept", fit.model.intercept}};
  nlohmann::json se = {{"Intercept", number_or_null(fit.intercept_std_error)}};
  nlohmann::json terms = nlohmann::json::array();
  for (std::size_t t = 0; t < fit.model.terms.size(); ++t) {
    coef[fit.model.terms[t].name] = fit.model.coefficients[t];
    se[fit.model.terms[t].name] = number_or_null(fit.std_errors[t]);
    terms.push_back(fit.model.terms[t].name);
  }
  nlohmann::json anova = nlohmann::json::array();
  anova.push_back(to_json(fit.anova.model));
  for (const auto& r : fit.anova.terms) anova.push_back(to_json(r));
  anova.push_back(to_json(fit.anova.residual));
  if (fit.anova.lack_of_fit) anova.push_back(to_json(*fit.anova.lack_of_fit));
  if (fit.anova.pure_error) anova.push_back(to_json(*fit.anova.pure_error));
  anova.push_back(to_json(fit.anova.cor_total));
  const auto& s = fit.stats;
  return {{"terms", terms},
          {"coefficients", coef},
          {"std_errors", se},
          {"anova", anova},
          {"lack_of_fit", fit.anova.lack_of_fit ? to_json(*fit.anova.lack_of_fit) : nlohmann::json()},
          {"pure_error", fit.anova.pure_error ? to_json(*fit.anova.pure_error) : nlohmann::json()},
          {"r2", number_or_null(s.r2)},
          {"adj_r2", number_or_null(s.adj_r2)},
          {"pred_r2", number_or_null(s.pred_r2)},
          {"press", number_or_null(s.press)},
          {"adeq_precision", number_or_null(s.adeq_precision)},
          {"std_dev", number_or_null(s.std_dev)},
          {"mean", s.mean},
          {"cv_pct", number_or_null(s.cv_pct)}};
}

nlohmann::json to_json(const Optimum& optimum, const ResponseSurface& model, const std::vector<Factor>& factors) {
  nlohmann::json coded = nlohmann::json::object(), actual = nlohmann::json::object();
  for (std::size_t j = 0; j < model.factors; ++j) {
    coded[factor_letter(j)] = optimum.coded[j];
    if (j < factors.size()) actual[factors[j].name] = factors[j].to_actual(optimum.coded[j]);
  }
  nlohmann::json out = {{"coded", coded}, {"predicted", optimum.predicted}};
  if (!factors.empty()) out["actual"] = actual;
  return out;
}

nlohmann::json to_json(const Design& design, const std::vector<Factor>& factors, const std::vector<std::size_t>& run_order) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t r = 0; r < design.runs(); ++r) {
    const std::size_t std_order = run_order.empty() ? r : run_order[r];
    nlohmann::json coded = nlohmann::json::object(), actual = nlohmann::json::object();
    for (std::size_t j = 0; j < design.factors; ++j) {
      const std::string name = j < factors.size() ? factors[j].name : factor_letter(j);
      coded[name] = design.coded[std_order][j];
      if (j < factors.size()) actual[name] = factors[j].to_actual(design.coded[std_order][j]);
    }
    nlohmann::json run = {{"run", r + 1}, {"std_order", std_order + 1}, {"type", to_string(design.type[std_order])}, {"coded", coded}};
    if (!factors.empty()) run["actual"] = actual;
    runs.push_back(run);
  }
  return {{"factors", design.factors}, {"runs", runs}};
}

nlohmann::json to_json(const std::vector<PaperFigure>& figures) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : figures)
    out.push_back({{"table", f.table},
                   {"quantity", f.quantity},
                   {"printed", f.printed.empty() ? nlohmann::json() : nlohmann::json(f.printed)},
                   {"recomputed", number_or_null(f.recomputed)},
                   {"agrees", f.printed.empty() ? nlohmann::json() : nlohmann::json(f.agrees)},
                   {"verdict", f.verdict},
                   {"note", f.note}});
  return out;
}

}  // namespace flail::doe
