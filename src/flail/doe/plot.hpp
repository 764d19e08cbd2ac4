#pragma once
// PNG plots through gnuplot (pngcairo, else png terminal). gnuplot is run as a child
// process on a data file and script written to a fresh temporary directory. If gnuplot
// is not installed the plot is skipped and the outcome says so; that is not an error.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "flail/doe/regression.hpp"
#include "flail/doe/rsm.hpp"

namespace flail::doe {

struct PlotOutcome {
  bool written = false;
  std::filesystem::path file;
  std::string message;  ///< why it was not written (empty on success)
};

/// Runs a gnuplot script on `data` (available to the script as "data.dat") into `png`; the
/// terminal and output are set before the script. Used by other modules' reports.
[[nodiscard]] PlotOutcome plot_with_gnuplot(const std::string& script, const std::string& data, const std::filesystem::path& png);

/// True if `gnuplot` runs and offers a PNG terminal.
[[nodiscard]] bool gnuplot_available();

/// Data points, fitted curve over the swept range, and (if given) the target level and
/// the inverse solutions marked on the axis.
[[nodiscard]] PlotOutcome plot_polynomial_fit(const PolynomialFit& fit, std::span<const double> x, std::span<const double> y,
                                              std::optional<double> target, const std::string& x_label, const std::string& y_label,
                                              const std::filesystem::path& png);

/// The same for a logistic fit (the curve between its asymptotes over the swept range).
[[nodiscard]] PlotOutcome plot_logistic_fit(const LogisticFit& fit, std::span<const double> x, std::span<const double> y,
                                            std::optional<double> target, const std::string& x_label, const std::string& y_label,
                                            const std::filesystem::path& png);

/// One contour map per pair of factors (the other factors held at coded 0), over
/// [-radius, radius]^2 in coded units; files <dir>/contour_<A><B>.png.
[[nodiscard]] std::vector<PlotOutcome> plot_contour_slices(const ResponseSurface& model, const std::vector<std::string>& factor_names, double radius,
                                                           const std::string& response_label, const std::filesystem::path& dir);

}  // namespace flail::doe
