#pragma once
// Each figure printed in the seed study's calibration section (tables 2-8 and the
// equations and statistics in the text) beside flail's recomputation from the study's own
// data tables.

#include <filesystem>
#include <string>
#include <vector>

namespace flail::doe {

struct PaperFigure {
  std::string table;  ///< where it is printed ("Table 2 / Eq.", "Table 8", ...)
  std::string quantity;  ///< what it is
  std::string printed;  ///< as printed (text, keeps its digits); empty for info rows
  double recomputed = 0.0;
  /// Agreement rule: |recomputed - printed| <= half a unit in the last printed digit.
  bool agrees = false;
  /// "agrees"; "last digit" (within 2 units of the last printed digit: truncation, or
  /// computed from rounded intermediates); "DIFFERS"; "info" for rows the study does not print.
  std::string verdict;
  std::string note;
};

/// Recompute from the CSV tables in `data_dir` (table2-...csv to table7-...csv and
/// measured-targets.csv, as shipped in shared/data/paper). Throws InputError on bad files.
[[nodiscard]] std::vector<PaperFigure> paper_report(const std::filesystem::path& data_dir);

/// True when `recomputed` rounds to `printed` at the printed number of decimals.
[[nodiscard]] bool agrees_to_printed_digits(const std::string& printed, double recomputed, double units_of_last_digit = 0.5);

}  // namespace flail::doe
