#include "flail/doe/plot.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <fmt/format.h>

namespace flail::doe {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// gnuplot string literal in double quotes.
std::string gp_quote(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string png_terminal() {
  // pngcairo gives antialiased output; plain png (libgd) is the fallback.
  if (std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0) return "pngcairo size 800,600";
  if (std::system("gnuplot -e 'set terminal png' >/dev/null 2>&1") == 0) return "png size 800,600";
  return {};
}

std::filesystem::path make_temp_dir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "flail-doe-plot-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
  return tmpl;
}

PlotOutcome run_gnuplot(const std::string& script, const std::string& data, const std::filesystem::path& png) {
  PlotOutcome out;
  out.file = png;
  const std::string terminal = png_terminal();
  if (terminal.empty()) {
    out.message = "gnuplot with a PNG terminal was not found; plot " + png.string() + " skipped";
    return out;
  }
  if (png.has_parent_path()) std::filesystem::create_directories(png.parent_path());
  const auto dir = make_temp_dir();
  {
    std::ofstream(dir / "data.dat") << data;
    // gnuplot runs in the temporary folder: a relative output path would land there.
    std::ofstream(dir / "plot.gp") << "set terminal " << terminal << "\nset output " << gp_quote(std::filesystem::absolute(png).string()) << "\n"
                                   << script;
  }
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot plot.gp >gnuplot.log 2>&1";
  const int rc = std::system(cmd.c_str());
  std::string log;
  {
    std::ifstream in(dir / "gnuplot.log");
    std::ostringstream s;
    s << in.rdbuf();
    log = s.str();
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (rc != 0 || !std::filesystem::exists(png)) {
    out.message = "gnuplot failed for " + png.string() + ": " + log;
    return out;
  }
  out.written = true;
  return out;
}

}  // namespace

bool gnuplot_available() { return !png_terminal().empty(); }

PlotOutcome plot_with_gnuplot(const std::string& script, const std::string& data, const std::filesystem::path& png) {
  return run_gnuplot(script, data, png);
}

namespace {

// Points, a fitted curve over [x_min, x_max], the target line and the inverse solutions.
PlotOutcome plot_fitted_curve(const std::function<double(double)>& curve, double x_min, double x_max, std::span<const double> x,
                              std::span<const double> y, std::optional<double> target, const std::vector<double>& roots, const std::string& title,
                              const std::string& x_label, const std::string& y_label, const std::filesystem::path& png) {
  std::ostringstream data;
  data.precision(17);
  for (std::size_t i = 0; i < x.size(); ++i) data << x[i] << ' ' << y[i] << '\n';
  data << "\n\n";  // index 1: the curve
  for (int i = 0; i <= 200; ++i) {
    const double xi = x_min + (x_max - x_min) * i / 200.0;
    data << xi << ' ' << curve(xi) << '\n';
  }
  std::ostringstream s;
  s.precision(17);
  s << "set xlabel " << gp_quote(x_label) << " noenhanced\nset ylabel " << gp_quote(y_label) << " noenhanced\n"
    << "set title " << gp_quote(title) << " noenhanced\n"
    << "set key top left\nset grid\n";
  std::string plots =
      "plot 'data.dat' index 0 with points pt 7 ps 1.5 title 'data', "
      "'data.dat' index 1 with lines lw 2 title 'fit'";
  if (target) {
    s << "target = " << *target << "\n";
    plots += ", target with lines dt 2 lw 1.5 title " + gp_quote(fmt::format("target {:.6g}", *target));
    for (const double r : roots)
      s << "set arrow from " << r << ", graph 0 to " << r << ", target nohead dt 3\n"
        << "set label " << gp_quote(fmt::format("{:.4g}", r)) << " at " << r << ", graph 0.04 offset 0.5,0\n";
  }
  s << plots << "\n";
  return run_gnuplot(s.str(), data.str(), png);
}

}  // namespace

PlotOutcome plot_polynomial_fit(const PolynomialFit& fit, std::span<const double> x, std::span<const double> y, std::optional<double> target,
                                const std::string& x_label, const std::string& y_label, const std::filesystem::path& png) {
  std::string eq;
  for (std::size_t j = fit.coefficients.size(); j-- > 0;) {
    const double c = fit.coefficients[j];
    eq += fmt::format("{}{:.5g}", eq.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + "), std::abs(c));
    if (j >= 1) eq += "x";
    if (j >= 2) eq += fmt::format("^{}", j);
  }
  return plot_fitted_curve([&](double v) { return fit(v); }, fit.x_min, fit.x_max, x, y, target,
                           target ? inverse(fit, *target) : std::vector<double>{}, fmt::format("y = {}   (R^2 = {:.4f})", eq, fit.r2), x_label,
                           y_label, png);
}

PlotOutcome plot_logistic_fit(const LogisticFit& fit, std::span<const double> x, std::span<const double> y, std::optional<double> target,
                              const std::string& x_label, const std::string& y_label, const std::filesystem::path& png) {
  return plot_fitted_curve([&](double v) { return fit(v); }, fit.x_min, fit.x_max, x, y, target,
                           target ? inverse(fit, *target) : std::vector<double>{},
                           fmt::format("y = {:.4g} + {:.4g} / (1 + exp(-(x - {:.5g}) / {:.4g}))   (R^2 = {:.4f})", fit.lower, fit.upper - fit.lower,
                                       fit.midpoint, fit.width, fit.r2),
                           x_label, y_label, png);
}

std::vector<PlotOutcome> plot_contour_slices(const ResponseSurface& model, const std::vector<std::string>& factor_names, double radius,
                                             const std::string& response_label, const std::filesystem::path& dir) {
  std::vector<PlotOutcome> outcomes;
  const std::size_t k = model.factors;
  constexpr int kGrid = 61;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      std::ostringstream data;
      data.precision(10);
      std::vector<double> x(k, 0.0);
      for (int a = 0; a < kGrid; ++a) {
        x[i] = -radius + 2.0 * radius * a / (kGrid - 1);
        for (int b = 0; b < kGrid; ++b) {
          x[j] = -radius + 2.0 * radius * b / (kGrid - 1);
          data << x[i] << ' ' << x[j] << ' ' << model.predict(x) << '\n';
        }
        data << '\n';
      }
      const std::string name_i = i < factor_names.size() ? factor_names[i] : factor_letter(i);
      const std::string name_j = j < factor_names.size() ? factor_names[j] : factor_letter(j);
      std::ostringstream s;
      s << "set view map\nset pm3d at b\nset contour base\nset cntrparam levels 12\n"
        << "unset surface\nunset key\nset cntrlabel onecolor\nset size ratio -1\n"
        << "set xlabel " << gp_quote(name_i + " (coded)") << " noenhanced\n"
        << "set ylabel " << gp_quote(name_j + " (coded)") << " noenhanced\n"
        << "set cblabel " << gp_quote(response_label) << " noenhanced\n"
        << "set title " << gp_quote(response_label + ", other factors at coded 0") << " noenhanced\n"
        << "splot 'data.dat' using 1:2:3 with pm3d notitle, "
           "'data.dat' using 1:2:3 with lines lc rgb 'black' notitle\n";
      outcomes.push_back(run_gnuplot(s.str(), data.str(), dir / ("contour_" + factor_letter(i) + factor_letter(j) + ".png")));
    }
  return outcomes;
}

}  // namespace flail::doe
