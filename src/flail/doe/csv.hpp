#pragma once
// A small RFC 4180 style CSV reader whose errors name file:row:column.
//
// Accepted: a header row; comma separators; fields optionally in double quotes with ""
// as an escaped quote (quoted fields may contain commas and newlines); LF or CRLF line
// ends; blank lines are skipped. Row numbers in messages are physical line numbers of
// the file (the header is line 1); columns are 1-based.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace flail::doe {

struct CsvTable {
  std::string source;  ///< file name (or label) used in messages
  std::vector<std::string> header;  ///< column names, surrounding blanks trimmed
  std::vector<std::vector<std::string>> rows;  ///< data cells as text, one vector per row
  std::vector<std::size_t> line;  ///< line number in `source` where each row starts

  /// Index of the column called `name`; throws InputError listing the columns there are.
  [[nodiscard]] std::size_t column_index(std::string_view name) const;
  /// The column called `name` parsed as numbers; throws InputError("file:row:col ...")
  /// for an empty or non-numeric cell.
  [[nodiscard]] std::vector<double> numeric_column(std::string_view name) const;
};

/// Parse CSV text. `source` names the origin in error messages.
[[nodiscard]] CsvTable parse_csv(std::string_view text, std::string source);
/// Read and parse a CSV file; throws InputError if it cannot be opened.
[[nodiscard]] CsvTable read_csv(const std::filesystem::path& path);

/// Parse a whole cell (blanks around it allowed) as a finite double with std::from_chars,
/// independent of the C locale. Returns false if it is not exactly one number.
[[nodiscard]] bool parse_number(std::string_view cell, double& value);

}  // namespace flail::doe
