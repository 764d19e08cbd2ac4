#pragma once
// The key tables of the markdown docs (`| `key` | default | meaning |`), read for the tests
// that check the documented defaults against the code's key tables (io/key_table.hpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace doc_tables {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" ");
  const auto b = s.find_last_not_of(" ");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

inline std::vector<std::string> split(const std::string& s, const std::string& by) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t k; (k = s.find(by, at)) != std::string::npos; at = k + by.size()) out.push_back(s.substr(at, k - at));
  out.push_back(s.substr(at));
  return out;
}

// The key tables of a markdown file, row by row: key path (`prefix` + the first cell's names,
// a bare name after the first one taking the first one's block) and the default cell's entry
// for it (the cell split at ", " when the row names several keys).
inline std::vector<std::pair<std::string, std::string>> documented_rows(const std::string& markdown, const std::string& prefix) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(markdown);
  const std::regex name("`([a-z_.]+)`");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto cells = split(line, " | ");
    if (cells.size() < 3) continue;
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(cells[0].begin(), cells[0].end(), name); it != std::sregex_iterator(); ++it) names.push_back((*it)[1]);
    if (names.empty()) continue;
    const std::string first = names.front();
    const std::string block = first.find('.') == std::string::npos ? "" : first.substr(0, first.rfind('.') + 1);
    std::vector<std::string> defaults = names.size() > 1 ? split(cells[1], ", ") : std::vector<std::string>{cells[1]};
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string path = prefix + (k == 0 || names[k].find('.') != std::string::npos ? names[k] : block + names[k]);
      out.emplace_back(path, k < defaults.size() ? trim(defaults[k]) : "");
    }
  }
  return out;
}

inline std::map<std::string, std::string> documented_defaults(const std::string& markdown, const std::string& prefix) {
  std::map<std::string, std::string> out;
  for (auto& [k, v] : documented_rows(markdown, prefix)) out[k] = v;
  return out;
}

// "0 (the output interval)" -> "0"; "`steel`" -> "steel".
inline std::string bare(std::string d) {
  if (const auto p = d.find(" ("); p != std::string::npos) d = d.substr(0, p);
  d.erase(std::remove(d.begin(), d.end(), '`'), d.end());
  return trim(d);
}

inline bool same_default(const std::string& documented, const std::string& code) {
  const std::string d = bare(documented);
  char* end = nullptr;
  const double dv = std::strtod(d.c_str(), &end);
  if (end != d.c_str() && *end == '\0') return std::abs(dv - std::stod(code)) <= 1e-12 * std::max(1.0, std::abs(dv));
  return d == code;
}

}  // namespace doc_tables
