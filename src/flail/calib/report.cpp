#include "flail/calib/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "flail/calib/runner.hpp"
#include "flail/calib/text_util.hpp"
#include "flail/core/error.hpp"
#include "flail/doe/bootstrap.hpp"
#include "flail/doe/optimise.hpp"
#include "flail/doe/plot.hpp"
#include "flail/output/vtk.hpp"

namespace fs = std::filesystem;

namespace flail::calib {

namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string g(double v, int digits = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "—"; }

std::string join_g(const std::vector<double>& v, int digits = 5) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ", ") + g(x, digits);
  return out;
}

double relative_error_pct(double value, double target) { return 100.0 * std::abs(value - target) / std::abs(target); }

// The fit's abscissa: the factor, or its log10 (analysis.fit_scale: log).
double fit_x(const Campaign& c, double actual) { return c.analysis.fit_scale == "log" ? std::log10(actual) : actual; }
double from_fit_x(const Campaign& c, double x) { return c.analysis.fit_scale == "log" ? std::pow(10.0, x) : x; }
// The points with a response, in the fit's abscissa (x) and as point means (y).
void fit_points(const Campaign& c, const CampaignAnalysis& a, std::vector<double>& x, std::vector<double>& y) {
  for (const auto& p : a.points)
    if (p.n > 0) x.push_back(fit_x(c, p.actual[0])), y.push_back(p.mean);
}

// "A and B": the first two neighbouring levels (sorted by the factor) whose means satisfy
// `between(mean_a, mean_b)`; empty if none do.
template <class Between>
std::string neighbouring_levels(const std::vector<std::pair<double, double>>& sorted, Between between) {
  for (std::size_t i = 0; i + 1 < sorted.size(); ++i)
    if (between(sorted[i].second, sorted[i + 1].second)) return fmt::format("{} and {}", g(sorted[i].first, 5), g(sorted[i + 1].first, 5));
  return "";
}

void fit_levels(const Campaign& c, CampaignAnalysis& a) {
  std::vector<double> x, y;
  fit_points(c, a, x, y);
  // (level, mean) of the points with a response, ascending: where the notes look for a bracket.
  std::vector<std::pair<double, double>> sorted;
  for (const auto& p : a.points)
    if (p.n > 0) sorted.emplace_back(p.actual[0], p.mean);
  std::sort(sorted.begin(), sorted.end());
  const bool logistic = c.analysis.fit_model == "logistic";
  std::vector<double> roots;  // in the fit's abscissa
  std::string model;
  if (logistic) {
    // A step between two levels (every mean on an asymptote) fixes no curve: say where it is,
    // in the factor's units.
    const double lo = c.analysis.fit_lower, hi = c.analysis.fit_upper, eps = 1e-9 * (hi - lo);
    if (!x.empty() && std::none_of(y.begin(), y.end(), [&](double v) { return v > lo + eps && v < hi - eps; })) {
      const std::string step = neighbouring_levels(sorted, [](double m0, double m1) { return m0 != m1; });
      a.note = fmt::format(
          "no point mean lies strictly between the logistic's asymptotes {} and {}: the response steps{} and "
          "the curve's midpoint and width are not determined; put levels between them",
          g(lo), g(hi), step.empty() ? "" : fmt::format(" between {} = {}", c.factors[0].name, step));
      return;
    }
    a.logistic = doe::fit_logistic(x, y, c.analysis.fit_lower, c.analysis.fit_upper);
    roots = doe::inverse(*a.logistic, c.target);
    model = "logistic";
  } else {
    const int degree = std::min<int>(c.analysis.fit_degree, static_cast<int>(x.size()) - 2);
    if (degree < 1) {
      a.note = "too few points with a response to fit";
      return;
    }
    a.fit = doe::fit_polynomial(x, y, degree);
    roots = doe::inverse(*a.fit, c.target);
    model = fmt::format("fit of degree {}", degree);
  }
  for (double u : roots) a.inverse_solutions.push_back(from_fit_x(c, u));
  if (a.inverse_solutions.empty()) {
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    // The point means may still cross the target between two neighbouring levels: the
    // fit does not follow the curve there; sweep between them rather than wider.
    const std::string between = neighbouring_levels(sorted, [&](double m0, double m1) { return (m0 - c.target) * (m1 - c.target) <= 0.0; });
    a.note = between.empty() ? fmt::format("the target {} is not reached by the fit inside the swept range (responses {} to {}); widen the levels",
                                           g(c.target), g(*lo), g(*hi))
                             : fmt::format(
                                   "the target {} is not reached by the {} inside the swept range, although the point means "
                                   "cross it between {} = {}: the curve does not follow the points; put the levels there (or add levels)",
                                   g(c.target), model, c.factors[0].name, between);
    if (c.rig.rig == "threshing" && *lo >= 100.0)
      a.note +=
          " (a non-threshing rate of 100 % at every level can also mean that no seam was loaded: the plants may not have "
          "reached the drum's teeth in the simulated time, settings.duration_s; see the runs' own report.md)";
    return;
  }
  // Several roots (a polynomial): the one nearest the middle of the sweep.
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const double mid = 0.5 * (*x_lo + *x_hi);
  const double best = *std::min_element(roots.begin(), roots.end(), [&](double p, double q) { return std::abs(p - mid) < std::abs(q - mid); });
  a.calibrated = {from_fit_x(c, best)};
}

void fit_surface(const Campaign& c, CampaignAnalysis& a) {
  std::vector<std::vector<double>> coded;
  for (const auto& p : a.points) {
    if (p.n == 0) continue;
    coded.push_back(p.coded);
    a.rsm_response.push_back(c.analysis.rsm_response == "mean" ? p.mean : p.relative_error_pct);
  }
  a.rsm = doe::fit_response_surface(coded, a.rsm_response, doe::ModelOrder::Quadratic);
  doe::OptimiseOptions o;
  const bool target = c.analysis.goal == "target";
  o.goal = target ? doe::Goal::Target : doe::Goal::Minimise;
  o.target = c.target;
  o.region = c.analysis.region == "sphere" ? doe::Region::Sphere : doe::Region::Cube;
  o.radius = c.analysis.region == "sphere" ? c.design.alpha : 1.0;
  const doe::Optimum opt = doe::optimise(a.rsm->model, o);
  a.optimum_coded = opt.coded;
  a.optimum_predicted = opt.predicted;
  for (std::size_t j = 0; j < c.factors.size(); ++j) a.calibrated.push_back(actual_from_coded(c, j, opt.coded[j]));
  if (target || c.analysis.rsm_response == "mean") return;
  // The better-posed objective beside the study's: the mean response = target.
  std::vector<double> means;
  for (const auto& p : a.points)
    if (p.n > 0) means.push_back(p.mean);
  try {
    a.mean_rsm = doe::fit_response_surface(coded, means, doe::ModelOrder::Quadratic);
    doe::OptimiseOptions t = o;
    t.goal = doe::Goal::Target;
    const doe::Optimum hit = doe::optimise(a.mean_rsm->model, t);
    a.target_coded = hit.coded;
    a.target_predicted = hit.predicted;
    for (std::size_t j = 0; j < c.factors.size(); ++j) a.target_actual.push_back(actual_from_coded(c, j, hit.coded[j]));
    if (std::abs(hit.predicted - c.target) > 1e-6 * std::max(1.0, std::abs(c.target)))
      a.target_note = fmt::format("the model of the means does not reach {} inside the region; the point nearest it", c.target);
  } catch (const std::runtime_error& e) {
    a.mean_rsm.reset();
    a.target_note = fmt::format("no model of the means: {}", e.what());
  }
}

}  // namespace

CampaignAnalysis analyse(const Campaign& c, const std::vector<RunRecord>& design) {
  CampaignAnalysis a;
  for (std::size_t i = 0; i < c.design.points.size(); ++i) {
    PointSummary p;
    p.label = c.design.points[i].label;
    p.actual = c.design.points[i].actual;
    p.coded = c.design.points[i].coded;
    std::vector<double> v;
    for (const auto& r : design)
      if (r.point == i && std::isfinite(r.value(c.response))) v.push_back(r.value(c.response));
    p.n = static_cast<int>(v.size());
    if (p.n > 0) {
      for (double x : v) p.mean += x;
      p.mean /= p.n;
      for (double x : v) p.sd += (x - p.mean) * (x - p.mean);
      p.sd = p.n > 1 ? std::sqrt(p.sd / (p.n - 1)) : 0.0;
      p.relative_error_pct = relative_error_pct(p.mean, c.target);
    } else {
      p.mean = p.sd = p.relative_error_pct = std::nan("");
    }
    a.points.push_back(p);
  }
  const std::string& type = c.design.type;
  // A fit that cannot be made (too few points with a response, a singular design after
  // failed runs) is reported, not an error: the runs are done and stay.
  if (type == "levels" || (type == "points" && c.factors.size() == 1 && a.points.size() >= 3)) {
    a.method = c.analysis.fit_model == "logistic" ? "logistic_fit" : "polynomial_fit";
    try {
      fit_levels(c, a);
    } catch (const std::runtime_error& e) {  // InputError, doe::InputError: too few or singular points
      a.fit.reset();
      a.logistic.reset();
      a.calibrated.clear();
      a.note = fmt::format("no fit: {}", e.what());
    }
  } else if (type == "ccd") {
    a.method = "response_surface";
    try {
      fit_surface(c, a);
    } catch (const std::runtime_error& e) {  // InputError, doe::InputError
      a.rsm.reset();
      a.calibrated.clear();
      a.note = fmt::format("no response surface: {}", e.what());
    }
  } else {
    a.method = type == "steepest_ascent" ? "steepest_ascent" : "best_point";
    // The least relative error among the points that have one (a point whose runs all failed
    // to give a response has none, NaN, and is never the best).
    std::size_t best = 0;
    for (std::size_t i = 1; i < a.points.size(); ++i) {
      const double e = a.points[i].relative_error_pct, b = a.points[best].relative_error_pct;
      if (std::isfinite(e) && (!std::isfinite(b) || e < b)) best = i;
    }
    a.best_point = best;
    a.calibrated = a.points[best].actual;
  }
  return a;
}

namespace {

void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = sd = 0.0;
  if (v.empty()) {
    mean = sd = std::nan("");
    return;
  }
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) sd += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(sd / static_cast<double>(v.size() - 1)) : 0.0;
}

bool at_condition(const RunRecord& r, double condition) { return (std::isnan(condition) && std::isnan(r.condition)) || r.condition == condition; }

}  // namespace

void add_verification(CampaignAnalysis& a, const Campaign& c, const std::vector<RunRecord>& verification) {
  // A sweep: per condition value; the verification proper is at the design's condition.
  if (c.sweep.any()) {
    const auto outputs = rig_outputs(c.rig.rig);
    a.sweep.clear();
    for (double condition : verification_conditions(c)) {
      SweepPoint p;
      p.condition = condition;
      std::vector<double> v;
      for (const auto& r : verification)
        if (at_condition(r, condition) && std::isfinite(r.value(c.response))) v.push_back(r.value(c.response));
      p.n = static_cast<int>(v.size());
      mean_sd(v, p.mean, p.sd);
      p.relative_error_pct = p.n > 0 ? relative_error_pct(p.mean, c.target) : std::nan("");
      for (const auto& o : outputs) {
        std::vector<double> w;
        for (const auto& r : verification)
          if (at_condition(r, condition) && std::isfinite(r.value(o))) w.push_back(r.value(o));
        double m = 0.0, sd = 0.0;
        mean_sd(w, m, sd);
        p.output_means.push_back(m);
      }
      a.sweep.push_back(p);
    }
    std::sort(a.sweep.begin(), a.sweep.end(), [](const SweepPoint& p, const SweepPoint& q) { return p.condition < q.condition; });
  }
  const double base = c.sweep.any() ? c.sweep.base : std::nan("");
  std::vector<double> v;
  for (const auto& r : verification)
    if (at_condition(r, base) && std::isfinite(r.value(c.response))) v.push_back(r.value(c.response));
  a.verification_n = static_cast<int>(v.size());
  if (v.empty()) return;
  for (double x : v) a.verification_mean += x;
  a.verification_mean /= static_cast<double>(v.size());
  for (double x : v) a.verification_sd += (x - a.verification_mean) * (x - a.verification_mean);
  a.verification_sd = v.size() > 1 ? std::sqrt(a.verification_sd / static_cast<double>(v.size() - 1)) : 0.0;
  a.verification_error_pct = relative_error_pct(a.verification_mean, c.target);
}

namespace {

// The report under construction: report.md's text and report.json's object (its keys are
// sorted when written, so the sections may fill it in any order), the figures' folder.
struct Report {
  const Campaign& c;
  const CampaignAnalysis& a;
  fs::path figures;
  std::string md;
  nlohmann::json j;
  // The campaign file carries the study's response at every design point (Tables 2-7).
  bool study_rows() const { return c.study.responses.size() == a.points.size(); }
};

void write_header(Report& r) {
  const Campaign& c = r.c;
  std::string& md = r.md;
  md += fmt::format("# Calibration campaign `{}`\n\n", c.name);
  md += fmt::format("Rig **{}**, {} **{}**, response **{}**, measured target **{}** ({}). ", c.rig.rig,
                    c.rig.rig == "threshing" ? "scenario" : "specimen", c.rig.rig == "threshing" ? c.rig.threshing.scenario : c.rig.specimen.kind,
                    c.response, g(c.target), c.target_quantity);
  md += fmt::format("{} design points x {} repeats (seeds {}); design `{}`; campaign file `{}`.\n\n", c.design.points.size(), c.repeats,
                    fmt::join(c.seeds, ", "), c.design.type, c.file);
  md += "Factors:\n\n";
  for (const auto& f : c.factors) {
    std::vector<std::string> pairs;
    for (const auto& [x, y] : f.pairs) pairs.push_back(x + "–" + y);
    std::string of = f.is_interaction() ? fmt::format("{}", fmt::join(pairs, ", ")) : f.material;
    if (f.parameter == "bond_critical_stress_pa")
      of = fmt::format("bond type {} (critical normal and shear stress together)", fmt::join(f.bond_types, ", "));
    if (f.parameter == "drum_speed_rpm") of = "the threshing drum";
    md += fmt::format("* `{}`: {} of {}\n", f.name, f.parameter, of);
  }
}

void write_design_table(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  const bool study_rows = r.study_rows();
  md += "\n## Design and responses\n\n| point |";
  for (const auto& f : c.factors) md += fmt::format(" {} |", f.name);
  if (c.design.type == "ccd") md += " coded |";
  md += fmt::format(" n | mean {} | sd | rel. error to target (%) |", c.response);
  if (study_rows) md += fmt::format(" study ({}) |", c.study.source.empty() ? "published" : c.study.source);
  md += "\n|---|";
  for (std::size_t k = 0; k < c.factors.size() + (c.design.type == "ccd" ? 1 : 0); ++k) md += "---|";
  md += "---|---|---|---|";
  if (study_rows) md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const auto& p = a.points[i];
    md += fmt::format("| {} |", p.label);
    for (double x : p.actual) md += fmt::format(" {} |", g(x, 6));
    if (c.design.type == "ccd") md += fmt::format(" {} |", fmt::join(p.coded, ", "));
    md += fmt::format(" {} | {} | {} | {} |", p.n, g(p.mean), g(p.sd, 3), g(p.relative_error_pct, 3));
    if (study_rows) md += fmt::format(" {} |", g(c.study.responses[i]));
    md += "\n";
  }

  j["campaign"] = c.name;
  j["rig"] = c.rig.rig;
  j["response"] = c.response;
  j["target"] = c.target;
  j["method"] = a.method;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : a.points)
    pts.push_back({{"label", p.label},
                   {"actual", p.actual},
                   {"coded", p.coded},
                   {"n", p.n},
                   {"mean", num(p.mean)},
                   {"sd", num(p.sd)},
                   {"relative_error_pct", num(p.relative_error_pct)}});
  j["points"] = pts;
}

void write_polynomial_fit(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  const fs::path& figures = r.figures;
  std::string eq = fmt::format("{} = {:.5g}", c.response, a.fit->coefficients[0]);
  for (std::size_t k = 1; k < a.fit->coefficients.size(); ++k)
    eq += fmt::format(" {} {:.5g}·x{}", a.fit->coefficients[k] < 0 ? "−" : "+", std::abs(a.fit->coefficients[k]), k > 1 ? fmt::format("^{}", k) : "");
  const bool log = c.analysis.fit_scale == "log";
  const std::string x_name = log ? fmt::format("log10({})", c.factors[0].name) : c.factors[0].name;
  md += fmt::format("Least-squares polynomial of degree {} through the point means (x = `{}`):\n\n    {}\n\nR² = {}, adjusted R² = {}. ",
                    a.fit->degree, x_name, eq, g(a.fit->r2, 5), g(a.fit->adj_r2, 5));
  md += fmt::format("Solutions of fit = target ({}) in the swept range: {}.\n\n", g(c.target),
                    a.inverse_solutions.empty() ? std::string("none") : join_g(a.inverse_solutions));
  j["fit"] = {{"model", "polynomial"}, {"degree", a.fit->degree}, {"scale", c.analysis.fit_scale},           {"coefficients", a.fit->coefficients},
              {"r2", a.fit->r2},       {"adj_r2", a.fit->adj_r2}, {"inverse_solutions", a.inverse_solutions}};
  std::vector<double> x, y;
  fit_points(c, a, x, y);
  const auto plot = doe::plot_polynomial_fit(*a.fit, x, y, c.target, x_name, c.response, figures / "fit.png");
  md += plot.written ? "![fitted curve, point means and target](figures/fit.png)\n\n" : fmt::format("(figure skipped: {})\n\n", plot.message);
  if (r.study_rows()) {
    std::vector<double> sx;
    for (const auto& p : a.points) sx.push_back(fit_x(c, p.actual[0]));
    const doe::PolynomialFit sf = doe::fit_polynomial(sx, c.study.responses, a.fit->degree);
    std::vector<double> inv;
    for (double u : doe::inverse(sf, c.target)) inv.push_back(from_fit_x(c, u));
    const auto sp =
        doe::plot_polynomial_fit(sf, sx, c.study.responses, c.target, x_name,
                                 c.response + " (" + (c.study.source.empty() ? "study" : c.study.source) + ")", figures / "study_fit.png");
    md += fmt::format("The study's responses refitted the same way: R² = {}, inverse {}.\n\n", g(sf.r2, 5),
                      inv.empty() ? std::string("none in range") : join_g(inv));
    if (sp.written) md += "![the study's table, fitted the same way](figures/study_fit.png)\n\n";
  }
}

void write_logistic_fit(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  const auto& f = *a.logistic;
  const bool log = c.analysis.fit_scale == "log";
  const std::string x_name = log ? fmt::format("log10({})", c.factors[0].name) : c.factors[0].name;
  md += fmt::format(
      "Least-squares logistic curve through the point means (x = `{}`), between the fixed asymptotes {} and {}:\n\n"
      "    {} = {} + {} / (1 + exp(−(x − {:.6g}) / {:.5g}))\n\n"
      "R² = {} over {} points; the curve is halfway ({}) at {} = {}. ",
      x_name, g(f.lower), g(f.upper), c.response, g(f.lower), g(f.upper - f.lower), f.midpoint, f.width, g(f.r2, 5), f.n,
      g(0.5 * (f.lower + f.upper)), c.factors[0].name, g(from_fit_x(c, f.midpoint), 5));
  md += fmt::format("Solution of fit = target ({}) in the swept range: {}.\n\n", g(c.target),
                    a.inverse_solutions.empty() ? std::string("none") : join_g(a.inverse_solutions));
  j["fit"] = {{"model", "logistic"}, {"scale", c.analysis.fit_scale}, {"lower", f.lower},
              {"upper", f.upper},    {"midpoint", f.midpoint},        {"width", f.width},
              {"r2", f.r2},          {"residual_ss", f.residual_ss},  {"inverse_solutions", a.inverse_solutions}};
  std::vector<double> x, y;
  fit_points(c, a, x, y);
  const auto plot = doe::plot_logistic_fit(f, x, y, c.target, x_name, c.response, r.figures / "fit.png");
  md += plot.written ? "![fitted curve, point means and target](figures/fit.png)\n\n" : fmt::format("(figure skipped: {})\n\n", plot.message);
}

// The better-posed objective beside the study's minimum of |Y| (analysis.goal: target).
void write_target_objective(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  if (a.mean_rsm) {
    const auto& mm = a.mean_rsm->model;
    md += fmt::format(
        "**The other objective** (`goal: target`): the same quadratic model fitted to the point means of {}, solved for "
        "{} = {} (of the points where the model reaches it, the one nearest the design centre): coded ({}), actual ({}), "
        "predicted {}; R² = {}, model p = {}. ",
        c.response, c.response, g(c.target), join_g(a.target_coded, 4), join_g(a.target_actual, 4), g(a.target_predicted), g(a.mean_rsm->stats.r2),
        g(a.mean_rsm->anova.model.p));
    md += a.target_note.empty() ? "" : fmt::format("({}.) ", a.target_note);
    md +=
        "Not verified by runs: the calibrated values above are the study's objective, the minimum of a quadratic fitted to "
        "the relative error |Y|, a V-shaped function of the parameters (zero along a whole surface) that a quadratic "
        "represents poorly.\n\n";
    nlohmann::json mterms = nlohmann::json::object();
    for (std::size_t k = 0; k < mm.terms.size(); ++k) mterms[mm.terms[k].name] = mm.coefficients[k];
    j["response_surface"]["target_objective"] = {{"response", c.response},  {"target", c.target},         {"intercept", mm.intercept},
                                                 {"coefficients", mterms},  {"r2", a.mean_rsm->stats.r2}, {"model_p", num(a.mean_rsm->anova.model.p)},
                                                 {"coded", a.target_coded}, {"actual", a.target_actual},  {"predicted", a.target_predicted},
                                                 {"note", a.target_note}};
  } else if (!a.target_note.empty()) {
    md += fmt::format("**The other objective** (`goal: target`): {}.\n\n", a.target_note);
  }
}

void write_response_surface(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  const auto& m = a.rsm->model;
  md += fmt::format("Quadratic response surface in coded units, fitted to the point {} ({} points):\n\n    Y = {:.4g}",
                    c.analysis.rsm_response == "mean" ? "means" : "relative errors (%)", a.rsm_response.size(), m.intercept);
  for (std::size_t k = 0; k < m.terms.size(); ++k)
    md += fmt::format(" {} {:.4g}·{}", m.coefficients[k] < 0 ? "−" : "+", std::abs(m.coefficients[k]), m.terms[k].name);
  const auto& st = a.rsm->stats;
  md += fmt::format("\n\nR² = {}, adjusted R² = {}, predicted R² = {}, adequate precision = {}.\n\n", g(st.r2), g(st.adj_r2), g(st.pred_r2),
                    g(st.adeq_precision));
  md += "| source | SS | df | MS | F | p |\n|---|---|---|---|---|---|\n";
  auto row = [&](const doe::AnovaRow& x, bool test) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", x.source, g(x.ss), x.df, g(x.ms), test ? g(x.f) : "", test ? g(x.p) : "");
  };
  const auto& an = a.rsm->anova;
  row(an.model, true);
  for (const auto& t : an.terms) row(t, true);
  row(an.residual, false);
  if (an.lack_of_fit) row(*an.lack_of_fit, true);
  if (an.pure_error) row(*an.pure_error, false);
  row(an.cor_total, false);
  md += fmt::format("\nOptimum ({} in the {} of radius {}): coded ({}), predicted {}.\n\n", c.analysis.goal, c.analysis.region,
                    c.analysis.region == "sphere" ? c.design.alpha : 1.0, join_g(a.optimum_coded, 4), g(a.optimum_predicted));
  nlohmann::json terms = nlohmann::json::object();
  for (std::size_t k = 0; k < m.terms.size(); ++k) terms[m.terms[k].name] = m.coefficients[k];
  j["response_surface"] = {{"intercept", m.intercept},
                           {"coefficients", terms},
                           {"r2", st.r2},
                           {"adj_r2", st.adj_r2},
                           {"model_p", num(an.model.p)},
                           {"optimum_coded", a.optimum_coded},
                           {"optimum_predicted", a.optimum_predicted}};
  write_target_objective(r);
  std::vector<std::string> names;
  for (const auto& f : c.factors) names.push_back(f.name);
  const auto plots = doe::plot_contour_slices(m, names, c.design.alpha, c.analysis.rsm_response, r.figures);
  for (const auto& p : plots)
    if (p.written) md += fmt::format("![contour slice](figures/{})\n", p.file.filename().string());
  md += "\n";
}

void write_statistics(Report& r) {
  const CampaignAnalysis& a = r.a;
  r.md += "\n## Statistics\n\n";
  if (a.method == "polynomial_fit" && a.fit) {
    write_polynomial_fit(r);
  } else if (a.method == "logistic_fit" && a.logistic) {
    write_logistic_fit(r);
  } else if (a.method == "response_surface" && a.rsm) {
    write_response_surface(r);
  } else if (a.method == "steepest_ascent" || a.method == "best_point") {
    std::string& md = r.md;
    nlohmann::json& j = r.j;
    md += fmt::format("{}: the point closest to the target is **{}** (relative error {} %).\n\n",
                      a.method == "steepest_ascent" ? "Steepest ascent" : "Explicit points", a.points[a.best_point].label,
                      g(a.points[a.best_point].relative_error_pct, 3));
    j["best_point"] = a.points[a.best_point].label;
  }
  if (!a.note.empty()) r.md += fmt::format("**Note:** {}\n\n", a.note);
}

void write_calibrated_and_verification(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  md += "## Calibrated value and verification\n\n";
  if (a.calibrated.empty()) {
    md += "No calibrated value.\n\n";
  } else {
    // A points or steepest-ascent design fits nothing: its value is the design point whose
    // response came nearest the target (report.json keeps the key `calibrated` for the chain).
    const bool nearest = a.method == "steepest_ascent" || a.method == "best_point";
    if (nearest)
      md += fmt::format(
          "This design fits no model: the value below is its point **{}**, the one whose mean response came nearest the target, "
          "not an optimum between the points.\n\n",
          a.points[a.best_point].label);
    md += nearest ? "| factor | nearest point | study |\n|---|---|---|\n" : "| factor | calibrated | study |\n|---|---|---|\n";
    for (std::size_t f = 0; f < c.factors.size(); ++f)
      md += fmt::format("| {} | {} | {} |\n", c.factors[f].name, g(a.calibrated[f], 5),
                        c.study.calibrated.size() == c.factors.size() ? g(c.study.calibrated[f]) : "—");
    md += "\n";
  }
  j["calibrated"] = a.calibrated;
  if (a.verification_n > 0) {
    md += fmt::format("Verification at the calibrated values{}: {} = {} ± {} over {} repeats; relative error to the target {} = **{} %**.",
                      c.sweep.any() ? fmt::format(" and {} = {}", c.sweep.name, g(c.sweep.base, 6)) : "", c.response, g(a.verification_mean),
                      g(a.verification_sd, 3), a.verification_n, g(c.target), g(a.verification_error_pct, 3));
    if (std::isfinite(c.study.verification))
      md += fmt::format(" The study: {} ({} % error).", g(c.study.verification),
                        std::isfinite(c.study.verification_error_pct) ? g(c.study.verification_error_pct, 3)
                                                                      : g(relative_error_pct(c.study.verification, c.target), 3));
    md += "\n\n";
    j["verification"] = {
        {"n", a.verification_n}, {"mean", a.verification_mean}, {"sd", a.verification_sd}, {"relative_error_pct", a.verification_error_pct}};
  } else {
    md += c.verify ? "No verification runs (nothing calibrated).\n\n" : "Verification runs are switched off for this design.\n\n";
  }
}

// The verification runs at every value of the condition (the threshing rig's drum speed).
void write_sweep(Report& r) {
  const Campaign& c = r.c;
  const CampaignAnalysis& a = r.a;
  std::string& md = r.md;
  nlohmann::json& j = r.j;
  const auto outputs = rig_outputs(c.rig.rig);
  md += fmt::format("## Sweep over {}\n\n", c.sweep.name);
  md += fmt::format(
      "Verification runs at the calibrated values ({}) at each {} ({} repeat{} each, the same seeds at every value); "
      "the target {} was measured at {} = {}.\n\n",
      join_g(a.calibrated, 5), c.sweep.name, c.verification_repeats, c.verification_repeats > 1 ? "s" : "", g(c.target), c.sweep.name,
      g(c.sweep.base, 6));
  md += fmt::format("| {} | n | mean {} | sd | rel. error to target (%) |", c.sweep.name, c.response);
  for (const auto& o : outputs)
    if (o != c.response) md += fmt::format(" {} |", o);
  md += "\n|---|---|---|---|---|";
  for (const auto& o : outputs)
    if (o != c.response) md += "---|";
  md += "\n";
  nlohmann::json sweep = nlohmann::json::array();
  std::string data;
  for (const auto& p : a.sweep) {
    md += fmt::format("| {} | {} | {} | {} | {} |", g(p.condition, 6), p.n, g(p.mean), g(p.sd, 3),
                      p.condition == c.sweep.base ? g(p.relative_error_pct, 3) : "—");
    nlohmann::json means = nlohmann::json::object();
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      if (outputs[k] != c.response) md += fmt::format(" {} |", g(p.output_means[k]));
      means[outputs[k]] = num(p.output_means[k]);
    }
    md += "\n";
    sweep.push_back({{c.sweep.name, p.condition},
                     {"n", p.n},
                     {"mean", num(p.mean)},
                     {"sd", num(p.sd)},
                     {"relative_error_pct", num(p.relative_error_pct)},
                     {"output_means", means}});
    if (p.n > 0) data += fmt::format("{} {} {}\n", p.condition, p.mean, p.sd);
  }
  j["sweep"] = {{"condition", c.sweep.name}, {"base", c.sweep.base}, {"points", sweep}};
  md += fmt::format("\nAt {} = {}: {} = {} against the measured {}, relative error **{} %**", c.sweep.name, g(c.sweep.base, 6), c.response,
                    g(a.verification_mean), g(c.target), g(a.verification_error_pct, 3));
  if (std::isfinite(c.study.verification))
    md += fmt::format("; the study's simulation: {} ({} %)", g(c.study.verification),
                      std::isfinite(c.study.verification_error_pct) ? g(c.study.verification_error_pct, 3)
                                                                    : g(relative_error_pct(c.study.verification, c.target), 3));
  md += ".\n\n";
  // Figure: the mean response (± sd) against the condition, the measured target and the
  // study's simulation at the design's condition.
  std::string script = fmt::format(
      "set termoption noenhanced\nset xlabel '{}'\nset ylabel '{}'\nset grid\nset key outside right top vertical\n"
      "set offsets graph 0.08, graph 0.08, graph 0.15, graph 0.15\n"
      "plot 'data.dat' index 0 using 1:2:3 with yerrorlines lw 2 pt 7 title 'simulation, calibrated (mean ± sd)', "
      "'' index 1 using 1:2 with points pt 5 ps 2 title 'measured target'",
      c.sweep.name, c.response);
  data += fmt::format("\n\n{} {}\n", c.sweep.base, c.target);
  if (std::isfinite(c.study.verification)) {
    script += ", '' index 2 using 1:2 with points pt 9 ps 2 title \"the study's simulation\"";
    data += fmt::format("\n\n{} {}\n", c.sweep.base, c.study.verification);
  }
  const bool any = std::any_of(a.sweep.begin(), a.sweep.end(), [](const SweepPoint& p) { return p.n > 0; });
  const auto plot = any ? doe::plot_with_gnuplot(script + "\n", data, r.figures / "sweep.png") : doe::PlotOutcome{};
  md += plot.written ? fmt::format("![{} against {}](figures/sweep.png)\n\n", c.response, c.sweep.name)
                     : fmt::format("(figure skipped: {})\n\n", plot.message.empty() ? "no run with a response" : plot.message);
}

// Threshing: the rate's interval over runs and plants per point (and per verification
// condition), from the runs' summary.json (per_plant), a two-stage bootstrap.
void write_threshing_intervals(Report& out, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification, const fs::path& dir) {
  std::string& md = out.md;
  nlohmann::json& j = out.j;
  struct Group {
    std::string phase, label;
    double condition;
    std::vector<std::vector<doe::Cluster>> runs;
    std::size_t missing = 0;
  };
  std::vector<Group> groups;
  for (const auto* list : {&design, &verification})
    for (const auto& r : *list) {
      const std::string label = r.phase == "design" ? r.label : "calibrated";
      auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& gr) {
        return gr.phase == r.phase && gr.label == label && ((std::isnan(gr.condition) && std::isnan(r.condition)) || gr.condition == r.condition);
      });
      if (it == groups.end()) it = groups.insert(groups.end(), Group{r.phase, label, r.condition, {}, 0});
      std::vector<doe::Cluster> plants;
      try {
        const nlohmann::json sj = nlohmann::json::parse(read_text(dir / r.folder / "summary.json"));
        for (const auto& pp : sj.at("threshing").at("per_plant"))
          plants.push_back({pp.at("unthreshed").get<double>(), pp.at("grains").get<double>()});
      } catch (const std::exception&) {
        plants.clear();  // no folder (--reanalyse), or a summary from before per_plant
      }
      if (plants.empty() || r.status != "ok") {
        ++it->missing;
      } else {
        it->runs.push_back(std::move(plants));
      }
    }
  nlohmann::json boot = nlohmann::json::array();
  std::string rows;
  for (const Group& gr : groups) {
    if (gr.runs.empty()) continue;
    const doe::BootstrapInterval b = doe::bootstrap_ratio(gr.runs);
    std::size_t plants = 0;
    for (const auto& run : gr.runs) plants += run.size();
    rows += fmt::format("| {} | {} | {} | {} | {} | {} | {} – {} |\n", gr.phase, gr.label, std::isnan(gr.condition) ? "—" : g(gr.condition, 6),
                        gr.runs.size(), plants, g(100.0 * b.estimate), g(100.0 * b.low), g(100.0 * b.high));
    boot.push_back({{"phase", gr.phase},
                    {"label", gr.label},
                    {"condition", num(gr.condition)},
                    {"runs", gr.runs.size()},
                    {"plants", plants},
                    {"runs_without_per_plant", gr.missing},
                    {"rate_pct", 100.0 * b.estimate},
                    {"ci95_low_pct", 100.0 * b.low},
                    {"ci95_high_pct", 100.0 * b.high}});
  }
  if (!rows.empty()) {
    md +=
        "## Non-threshing rate over runs and plants\n\nThe rate pooled over the runs of each point (all their grains), with its 95 % "
        "interval: two-stage percentile bootstrap (runs resampled with replacement, then the plants of each drawn run; 4000 "
        "resamples, seed 1), so it holds the scatter between plants and, with several runs, between seeds. From the runs' "
        "`summary.json` (`threshing.per_plant`).\n\n| phase | point | condition | runs | plants | rate (%) | 95 % interval (%) |\n"
        "|---|---|---|---|---|---|---|\n" +
        rows + "\n";
    j["non_threshing_bootstrap"] = boot;
  }
}

// The binary side view of one pile (accumulation).
void write_pile_view(Report& out, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification, const fs::path& dir) {
  std::string& md = out.md;
  const fs::path& figures = out.figures;
  for (const auto* list : {&verification, &design}) {
    bool copied = false;
    for (const auto& r : *list) {
      const fs::path png = dir / r.folder / "pile.png";
      if (fs::exists(png)) {
        fs::copy_file(png, figures / "pile.png", fs::copy_options::overwrite_existing);
        md += fmt::format("## Pile side view\n\nBinary side view of `{}` with the fitted flank lines (red):\n\n![pile](figures/pile.png)\n\n",
                          r.folder);
        copied = true;
        break;
      }
    }
    if (copied) break;
  }
}

}  // namespace

void write_report(const Campaign& c, const CampaignAnalysis& a, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification,
                  const fs::path& dir) {
  Report r{c, a, dir / "figures", {}, {}};
  fs::create_directories(r.figures);
  write_header(r);
  write_design_table(r);
  write_statistics(r);
  write_calibrated_and_verification(r);
  if (!a.sweep.empty()) write_sweep(r);
  if (c.study.any()) {
    r.j["study"] = {{"source", c.study.source},
                    {"responses", c.study.responses},
                    {"calibrated", c.study.calibrated},
                    {"verification", num(c.study.verification)}};
  }
  if (c.rig.rig == "threshing") write_threshing_intervals(r, design, verification, dir);
  write_pile_view(r, design, verification, dir);
  r.md += "All runs: `results.csv`; each run's folder under `runs/` holds its scenario, trace and result.\n";
  io::write_file_atomic((dir / "report.md").string(), r.md);
  io::write_file_atomic((dir / "report.json").string(), r.j.dump(2) + "\n");
}

}  // namespace flail::calib
