#pragma once
// Strict reading of YAML scenario files: every error names the file, the line and column,
// the key path and what was expected; unknown keys are rejected.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "flail/core/types.hpp"

namespace flail::io {

// A closed/open interval for range checks; printed in messages as e.g. "(-1, 0.5)".
struct Range {
  double lo = -1e308;
  double hi = 1e308;
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
  }
  std::string describe() const;
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range left_open(double a, double b) { return {a, b, true, false}; }
};

class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, Range range) const;
  double number(const std::string& key, double fallback, Range range) const;
  std::uint64_t integer(const std::string& key, std::uint64_t fallback, std::uint64_t lo, std::uint64_t hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) const;
  Vec3 vector3(const std::string& key) const;
  Vec3 vector3(const std::string& key, const Vec3& fallback) const;
  YamlMap map(const std::string& key) const;
  std::vector<YamlMap> list_of_maps(const std::string& key) const;  // missing key: empty
  std::vector<std::string> list_of_text(const std::string& key) const;
  std::vector<std::uint64_t> list_of_integers(const std::string& key) const;
  // Missing key: empty. Each element checked against `range`; messages name key[i] (and [j]).
  std::vector<double> list_of_numbers(const std::string& key, Range range) const;
  std::vector<std::vector<double>> list_of_number_lists(const std::string& key, Range range) const;
  std::vector<std::vector<std::string>> list_of_text_lists(const std::string& key) const;

  // Throws InputError naming the first key that was never read.
  void reject_unknown_keys() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node value(const std::string& key) const;
  std::string where(const YAML::Node& node) const;
  std::string key_path(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// Loads a file (or a string, with `file` used in messages) and checks it is a mapping.
YamlMap load_yaml_file(const std::string& file);
YamlMap load_yaml_string(const std::string& text, const std::string& name);

}  // namespace flail::io
