#include "flail/doe/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "flail/doe/error.hpp"

namespace flail::doe {
namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string location(const std::string& source, std::size_t line, std::size_t column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

bool parse_number(std::string_view cell, double& value) {
  cell = trim(cell);
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);  // from_chars rejects a leading '+'
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  return ec == std::errc() && ptr == last && std::isfinite(value);
}

CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable table;
  table.source = std::move(source);
  std::vector<std::vector<std::string>> records;
  std::vector<std::size_t> record_line;

  std::vector<std::string> record;
  std::string field;
  bool in_quotes = false;
  bool field_was_quoted = false;
  bool record_has_content = false;
  std::size_t line = 1;
  std::size_t start_line = 1;

  const auto end_field = [&] {
    record.push_back(field_was_quoted ? field : std::string(trim(field)));
    field.clear();
    field_was_quoted = false;
  };
  const auto end_record = [&] {
    end_field();
    // A line holding nothing but blanks is skipped (not an empty record).
    if (record_has_content) {
      records.push_back(std::move(record));
      record_line.push_back(start_line);
    }
    record.clear();
    record_has_content = false;
  };

  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field.push_back('"');
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (c == '\n') ++line;
        field.push_back(c);
      }
      continue;
    }
    if (field_was_quoted && c != ',' && c != '\n') {
      // After a closing quote only blanks may precede the separator.
      if (c != ' ' && c != '\t' && c != '\r')
        throw InputError(location(table.source, line, record.size() + 1) + ": text after the closing quote of a field");
      continue;
    }
    if (c == '"') {
      if (!trim(field).empty()) throw InputError(location(table.source, line, record.size() + 1) + ": quote inside an unquoted field");
      field.clear();
      in_quotes = true;
      field_was_quoted = true;
      record_has_content = true;
    } else if (c == ',') {
      end_field();
      record_has_content = true;
    } else if (c == '\n') {
      end_record();
      ++line;
      start_line = line;
    } else {
      field.push_back(c);
      if (c != ' ' && c != '\t' && c != '\r') record_has_content = true;
    }
  }
  if (in_quotes) throw InputError(location(table.source, start_line, record.size() + 1) + ": quoted field is not closed before the end of the file");
  end_record();

  if (records.empty()) throw InputError(table.source + ": no header row (the file is empty)");
  table.header = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size())
      throw InputError(location(table.source, record_line[r], std::min(records[r].size(), table.header.size()) + 1) + ": row has " +
                       std::to_string(records[r].size()) + " cells, the header has " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[r]));
    table.line.push_back(record_line[r]);
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_csv(buffer.str(), path.string());
}

std::size_t CsvTable::column_index(std::string_view name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  std::string known;
  for (const auto& h : header) known += (known.empty() ? "" : ", ") + h;
  throw InputError(source + ":1: no column named '" + std::string(name) + "' (columns: " + known + ")");
}

std::vector<double> CsvTable::numeric_column(std::string_view name) const {
  const std::size_t c = column_index(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double v = 0.0;
    if (!parse_number(rows[r][c], v)) {
      const std::string what = trim(rows[r][c]).empty() ? std::string("empty cell") : "'" + rows[r][c] + "' is not a number";
      throw InputError(location(source, line[r], c + 1) + " (column '" + std::string(name) + "'): " + what);
    }
    values.push_back(v);
  }
  return values;
}

}  // namespace flail::doe
