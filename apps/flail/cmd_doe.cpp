#include "cmd_doe.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "flail/doe/csv.hpp"
#include "flail/doe/design.hpp"
#include "flail/doe/error.hpp"
#include "flail/doe/json.hpp"
#include "flail/doe/optimise.hpp"
#include "flail/doe/paper_report.hpp"
#include "flail/doe/plot.hpp"
#include "flail/doe/regression.hpp"
#include "flail/doe/rsm.hpp"

namespace flail::cli {
namespace {

using namespace flail::doe;
constexpr int kBadInput = 2;

// Run a command body; bad input becomes a message on stderr and exit code 2.
template <class F>
void guarded(F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    std::cerr << "flail doe: error: " << e.what() << "\n";
    throw CLI::RuntimeError(kBadInput);
  }
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double number(const std::string& text, const std::string& what) {
  double v = 0.0;
  if (!parse_number(text, v)) throw InputError(what + ": '" + text + "' is not a number");
  return v;
}

// "name:low:high" -> Factor (actual values at coded -1 and +1).
Factor parse_factor(const std::string& spec) {
  const auto parts = split(spec, ':');
  if (parts.size() != 3) throw InputError("--factor '" + spec + "': expected NAME:LOW:HIGH");
  Factor f{parts[0], number(parts[1], "--factor " + spec), number(parts[2], "--factor " + spec)};
  if (!(f.high != f.low)) throw InputError("--factor '" + spec + "': LOW and HIGH must differ");
  return f;
}

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("-"); }
std::string pval(double p) {
  if (!std::isfinite(p)) return "";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

// ------------------------------------------------------------------ design
struct DesignArgs {
  std::string type;
  std::size_t k = 3;
  std::string alpha = "rotatable";
  std::size_t centre = 6;
  std::vector<std::string> factors;
  std::optional<std::uint64_t> seed;
  double from = 0, to = 0, step = 0;
  std::string start, step_vector;
  std::size_t points = 5;
  bool json = false;
};

void run_design(const DesignArgs& a) {
  std::vector<Factor> factors;
  for (const auto& s : a.factors) factors.push_back(parse_factor(s));
  if (a.type == "levels" || a.type == "steepest") {
    std::vector<std::vector<double>> pts;
    if (a.type == "levels") {
      for (const double v : single_factor_levels(a.from, a.to, a.step)) pts.push_back({v});
    } else {
      std::vector<double> start, step;
      for (const auto& s : split(a.start, ',')) start.push_back(number(s, "--start"));
      for (const auto& s : split(a.step_vector, ',')) step.push_back(number(s, "--step-vector"));
      pts = steepest_ascent_path(start, step, a.points);
    }
    if (a.json) {
      std::cout << nlohmann::json{{"type", a.type}, {"points", pts}}.dump(2) << "\n";
    } else {
      for (std::size_t i = 0; i < pts.size(); ++i) {
        std::cout << fmt::format("{:>4}", i + 1);
        for (const double v : pts[i]) std::cout << fmt::format("  {:>10.6g}", v);
        std::cout << "\n";
      }
    }
    return;
  }
  Design d;
  if (a.type == "ccd") {
    CcdOptions o;
    o.centre_points = a.centre;
    if (a.alpha == "rotatable")
      o.alpha = Alpha::Rotatable;
    else if (a.alpha == "face")
      o.alpha = Alpha::FaceCentred;
    else {
      o.alpha = Alpha::Given;
      o.alpha_value = number(a.alpha, "--alpha");
    }
    d = central_composite(a.k, o);
  } else if (a.type == "bbd") {
    d = box_behnken(a.k, a.centre);
  } else if (a.type == "pb") {
    d = plackett_burman(a.k);
  } else {
    throw InputError("unknown design '" + a.type + "' (ccd, bbd, pb, levels, steepest)");
  }
  if (!factors.empty() && factors.size() != d.factors)
    throw InputError(fmt::format("{} --factor ranges given for {} factors", factors.size(), d.factors));
  std::vector<std::size_t> order;
  if (a.seed) order = randomised_order(d.runs(), *a.seed);
  if (a.json) {
    std::cout << to_json(d, factors, order).dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("{:>4} {:>5} {:<10}", "run", "std", "type");
  for (std::size_t j = 0; j < d.factors; ++j) std::cout << fmt::format(" {:>9}", factor_letter(j));
  for (const auto& f : factors) std::cout << fmt::format(" {:>12}", f.name);
  std::cout << "\n";
  for (std::size_t r = 0; r < d.runs(); ++r) {
    const std::size_t s = order.empty() ? r : order[r];
    std::cout << fmt::format("{:>4} {:>5} {:<10}", r + 1, s + 1, to_string(d.type[s]));
    for (const double v : d.coded[s]) std::cout << fmt::format(" {:>9.5f}", v);
    for (std::size_t j = 0; j < factors.size(); ++j) std::cout << fmt::format(" {:>12.6g}", factors[j].to_actual(d.coded[s][j]));
    std::cout << "\n";
  }
}

// --------------------------------------------------------------------- fit
struct FitArgs {
  std::string csv, x, y;
  int degree = 2;
  std::optional<double> target, verify;
  bool json = false;
  std::string plot;
};

void run_fit(const FitArgs& a) {
  const auto table = read_csv(a.csv);
  const auto x = table.numeric_column(a.x);
  const auto y = table.numeric_column(a.y);
  PolynomialFit fit;
  try {
    fit = fit_polynomial(x, y, a.degree);
  } catch (const InputError& e) {
    throw InputError(a.csv + ": " + e.what());
  }
  std::vector<double> roots;
  if (a.target) roots = inverse(fit, *a.target);
  std::optional<double> rel;
  if (a.verify && a.target) rel = relative_error(*a.verify, *a.target);
  if (a.json) {
    nlohmann::json j = to_json(fit);
    j["command"] = "fit";
    j["source"] = a.csv;
    j["x"] = a.x;
    j["y"] = a.y;
    j["target"] = a.target ? nlohmann::json(*a.target) : nlohmann::json();
    j["inverse_solutions"] = roots;
    if (a.verify) {
      j["verification"] = {{"value", *a.verify}, {"relative_error", rel ? nlohmann::json(*rel) : nlohmann::json()}};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("Polynomial fit of {} on {} ({}, {} points, degree {})\n", a.y, a.x, a.csv, fit.n, fit.degree);
    std::cout << fmt::format("  {:<8} {:>16}\n", "term", "coefficient");
    for (std::size_t j = 0; j < fit.coefficients.size(); ++j)
      std::cout << fmt::format("  {:<8} {:>16.8g}\n", j == 0 ? std::string("1") : fmt::format("x^{}", j), fit.coefficients[j]);
    std::cout << fmt::format("  R^2 = {:.6f}   adjusted R^2 = {:.6f}   SS residual = {:.6g}\n", fit.r2, fit.adj_r2, fit.residual_ss);
    if (a.target) {
      std::cout << fmt::format("  {} = {} inside [{}, {}]: ", a.y, *a.target, fit.x_min, fit.x_max);
      if (roots.empty()) std::cout << "no solution\n";
      for (std::size_t i = 0; i < roots.size(); ++i)
        std::cout << fmt::format("{}{} = {:.6g}", i ? ", " : "", a.x, roots[i]) << (i + 1 == roots.size() ? "\n" : "");
    }
    if (rel) std::cout << fmt::format("  verification {} vs target {}: relative error {:.3f} %\n", *a.verify, *a.target, 100.0 * *rel);
  }
  if (!a.plot.empty()) {
    const auto out = plot_polynomial_fit(fit, x, y, a.target, a.x, a.y, a.plot);
    if (!out.written) std::cerr << "flail doe: warning: " << out.message << "\n";
  }
}

// ----------------------------------------------------------------- analyze
struct AnalyzeArgs {
  std::string csv, factors, response;
  std::vector<std::string> ranges;
  std::string goal = "min";
  std::optional<double> target;
  std::optional<double> tolerance;
  std::string region = "cube";
  std::optional<double> radius;
  bool json = false;
  std::string plot_dir;
};

void print_anova(const RsmFit& fit) {
  std::cout << fmt::format("{:<12} {:>12} {:>4} {:>12} {:>10} {:>10}\n", "Source", "Sum of Sq", "df", "Mean Sq", "F", "p");
  const auto row = [](const AnovaRow& r) {
    std::cout << fmt::format("{:<12} {:>12} {:>4} {:>12} {:>10} {:>10}\n", r.source, num(r.ss), r.df, num(r.ms), num(r.f), pval(r.p));
  };
  row(fit.anova.model);
  for (const auto& r : fit.anova.terms) row(r);
  row(fit.anova.residual);
  if (fit.anova.lack_of_fit) row(*fit.anova.lack_of_fit);
  if (fit.anova.pure_error) row(*fit.anova.pure_error);
  row(fit.anova.cor_total);
}

void run_analyze(const AnalyzeArgs& a) {
  const auto table = read_csv(a.csv);
  const auto names = split(a.factors, ',');
  std::vector<Factor> ranges;
  for (const auto& s : a.ranges) ranges.push_back(parse_factor(s));
  if (!ranges.empty() && ranges.size() != names.size()) throw InputError(fmt::format("{} --range given for {} factors", ranges.size(), names.size()));
  std::vector<std::vector<double>> cols;
  for (const auto& n : names) cols.push_back(table.numeric_column(n));
  const auto y = table.numeric_column(a.response);
  std::vector<std::vector<double>> runs(y.size(), std::vector<double>(names.size()));
  for (std::size_t i = 0; i < y.size(); ++i)
    for (std::size_t j = 0; j < names.size(); ++j) runs[i][j] = ranges.empty() ? cols[j][i] : ranges[j].to_coded(cols[j][i]);
  RsmFit fit;
  try {
    fit = fit_response_surface(runs, y);
  } catch (const InputError& e) {
    throw InputError(a.csv + ": " + e.what());
  }
  OptimiseOptions o;
  if (a.goal == "min")
    o.goal = Goal::Minimise;
  else if (a.goal == "max")
    o.goal = Goal::Maximise;
  else if (a.goal == "target") {
    if (!a.target) throw InputError("--goal target needs --target");
    o.goal = Goal::Target;
    o.target = *a.target;
  } else
    throw InputError("--goal must be min, max or target");
  if (a.region == "cube")
    o.region = Region::Cube;
  else if (a.region == "sphere")
    o.region = Region::Sphere;
  else
    throw InputError("--region must be cube or sphere");
  double max_abs = 0.0;
  for (const auto& r : runs)
    for (const double v : r) max_abs = std::max(max_abs, std::abs(v));
  o.radius = a.radius ? *a.radius : (o.region == Region::Cube ? 1.0 : max_abs);
  const auto opt = optimise(fit.model, o);
  std::optional<ToleranceRegion> tol;
  if (a.tolerance) tol = tolerance_region(fit.model, a.target.value_or(opt.predicted), *a.tolerance, o.region, o.radius);

  if (a.json) {
    nlohmann::json j = to_json(fit);
    j["command"] = "analyze";
    j["source"] = a.csv;
    j["factors"] = names;
    j["response"] = a.response;
    j["n"] = y.size();
    j["optimum"] = to_json(opt, fit.model, ranges);
    j["optimum"]["goal"] = a.goal;
    j["optimum"]["region"] = a.region;
    j["optimum"]["radius"] = o.radius;
    if (tol) {
      j["tolerance_region"] = {{"target", a.target.value_or(opt.predicted)},
                               {"tolerance", *a.tolerance},
                               {"fraction", tol->fraction},
                               {"points_inside", tol->points_inside},
                               {"points_total", tol->points_total},
                               {"coded_min", tol->coded_min},
                               {"coded_max", tol->coded_max}};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("Quadratic response surface of {} on {} ({}, {} runs, coded units)\n", a.response, a.factors, a.csv, y.size());
    for (std::size_t j = 0; j < names.size(); ++j) std::cout << fmt::format("  {} = {}\n", factor_letter(j), names[j]);
    std::cout << fmt::format("\n{:<10} {:>12} {:>12}\n", "Term", "Coefficient", "Std error");
    std::cout << fmt::format("{:<10} {:>12.6g} {:>12.6g}\n", "Intercept", fit.model.intercept, fit.intercept_std_error);
    for (std::size_t t = 0; t < fit.model.terms.size(); ++t)
      std::cout << fmt::format("{:<10} {:>12.6g} {:>12.6g}\n", fit.model.terms[t].name, fit.model.coefficients[t], fit.std_errors[t]);
    std::cout << "\nANOVA (partial / Type III sums of squares)\n";
    print_anova(fit);
    const auto& s = fit.stats;
    std::cout << fmt::format("\nStd. Dev. {:.6g}  Mean {:.6g}  C.V. % {:.4g}\n", s.std_dev, s.mean, s.cv_pct);
    std::cout << fmt::format("R^2 {:.4f}  Adjusted R^2 {:.4f}  Predicted R^2 {:.4f}  PRESS {:.6g}  Adeq Precision {:.4f}\n", s.r2, s.adj_r2,
                             s.pred_r2, s.press, s.adeq_precision);
    std::cout << fmt::format("\nOptimum ({} in the {} of radius {:.4g}): predicted {:.6g} at", a.goal, a.region, o.radius, opt.predicted);
    for (std::size_t j = 0; j < names.size(); ++j) {
      std::cout << fmt::format(" {}={:.4f}", factor_letter(j), opt.coded[j]);
      if (!ranges.empty()) std::cout << fmt::format(" ({}={:.6g})", ranges[j].name, ranges[j].to_actual(opt.coded[j]));
    }
    std::cout << "\n";
    if (tol) {
      std::cout << fmt::format("Region with |prediction - {:.6g}| <= {:.6g}: {:.2f} % of the grid", a.target.value_or(opt.predicted), *a.tolerance,
                               100.0 * tol->fraction);
      for (std::size_t j = 0; j < tol->coded_min.size(); ++j)
        std::cout << fmt::format("; {} in [{:.3f}, {:.3f}]", factor_letter(j), tol->coded_min[j], tol->coded_max[j]);
      std::cout << "\n";
    }
  }
  if (!a.plot_dir.empty()) {
    for (const auto& out : plot_contour_slices(fit.model, names, o.region == Region::Cube ? 1.0 : o.radius, a.response, a.plot_dir))
      if (!out.written) std::cerr << "flail doe: warning: " << out.message << "\n";
  }
}

// ------------------------------------------------------------ paper report
void run_paper_report(const std::string& dir, bool json) {
  const auto rows = paper_report(dir);
  if (json) {
    std::cout << nlohmann::json{{"command", "paper-report"}, {"data", dir}, {"figures", to_json(rows)}}.dump(2) << "\n";
    return;
  }
  std::size_t differ = 0, last_digit = 0, printed = 0;
  std::cout << fmt::format("{:<20} {:<58} {:>11} {:>13}  {}\n", "Where", "Quantity", "Printed", "Recomputed", "Verdict");
  for (const auto& r : rows) {
    if (!r.printed.empty()) {
      ++printed;
      if (r.verdict == "DIFFERS") ++differ;
      if (r.verdict == "last digit") ++last_digit;
    }
    const std::string& verdict = r.verdict;
    std::cout << fmt::format("{:<20} {:<58} {:>11} {:>13.6g}  {}{}\n", r.table, r.quantity, r.printed, r.recomputed, verdict,
                             r.note.empty() ? "" : "  (" + r.note + ")");
  }
  std::cout << fmt::format(
      "\n{} printed figures checked: {} agree to their printed digits, {} are off in the "
      "last digit only (within 2 units), {} DIFFER from a correct computation.\n",
      printed, printed - differ - last_digit, last_digit, differ);
}

}  // namespace

void add_doe_command(CLI::App& app) {
  auto* doe = app.add_subcommand("doe", "Design of experiments and statistics");
  doe->require_subcommand(1);

  auto design = std::make_shared<DesignArgs>();
  auto* d = doe->add_subcommand("design", "Generate a design: ccd, bbd, pb, levels, steepest");
  d->add_option("type", design->type, "ccd | bbd | pb | levels | steepest")->required();
  d->add_option("-k,--k", design->k, "number of factors (ccd, bbd, pb)");
  d->add_option("--alpha", design->alpha, "CCD axial distance: rotatable, face, or a number");
  d->add_option("--centre", design->centre, "centre points (ccd, bbd)");
  d->add_option("--factor", design->factors, "NAME:LOW:HIGH actual values at coded -1/+1 (repeat per factor)");
  d->add_option("--seed", design->seed, "randomise the run order with this seed");
  d->add_option("--from", design->from, "levels: first value");
  d->add_option("--to", design->to, "levels: last value");
  d->add_option("--step", design->step, "levels: step");
  d->add_option("--start", design->start, "steepest: start point a,b,c");
  d->add_option("--step-vector", design->step_vector, "steepest: step a,b,c");
  d->add_option("--points", design->points, "steepest: number of points");
  d->add_flag("--json", design->json, "print JSON");
  d->callback([design] { guarded([&] { run_design(*design); }); });

  auto fit = std::make_shared<FitArgs>();
  auto* f = doe->add_subcommand("fit", "Polynomial fit of a response on one factor, and its inverse");
  f->add_option("--csv", fit->csv, "CSV file with a header row")->required();
  f->add_option("--x", fit->x, "factor column")->required();
  f->add_option("--y", fit->y, "response column")->required();
  f->add_option("--degree", fit->degree, "polynomial degree")->required();
  f->add_option("--target", fit->target, "measured target response: report the factor values giving it");
  f->add_option("--verify", fit->verify, "response of the verification run: relative error vs --target");
  f->add_flag("--json", fit->json, "print JSON");
  f->add_option("--plot", fit->plot, "write the fitted curve with data and target to this PNG");
  f->callback([fit] { guarded([&] { run_fit(*fit); }); });

  auto an = std::make_shared<AnalyzeArgs>();
  auto* a = doe->add_subcommand("analyze", "Quadratic response surface, ANOVA and optimum");
  a->add_option("--csv", an->csv, "CSV file with a header row")->required();
  a->add_option("--factors", an->factors, "factor columns, comma separated (A, B, C, ... in this order)")->required();
  a->add_option("--response", an->response, "response column")->required();
  a->add_option("--range", an->ranges, "NAME:LOW:HIGH per factor: columns are actual values, coded from these");
  a->add_option("--goal", an->goal, "min | max | target");
  a->add_option("--target", an->target, "target response (goal target, tolerance region)");
  a->add_option("--tolerance", an->tolerance, "report the region where |prediction - target| <= this");
  a->add_option("--region", an->region, "cube | sphere");
  a->add_option("--radius", an->radius, "region half-width/radius in coded units (default 1 / largest |coded|)");
  a->add_flag("--json", an->json, "print JSON");
  a->add_option("--plot-dir", an->plot_dir, "write contour slices for every pair of factors here");
  a->callback([an] { guarded([&] { run_analyze(*an); }); });

  auto data = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* p = doe->add_subcommand("paper-report", "The seed study's printed figures beside flail's recomputation");
  p->add_option("--data", *data, "folder with the study's CSV tables (shared/data/paper)")->required();
  p->add_flag("--json", *json, "print JSON");
  p->callback([data, json] { guarded([&] { run_paper_report(*data, *json); }); });
}

}  // namespace flail::cli
