#include "flail/io/yaml_reader.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail::io {

namespace {

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", n.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

std::string format_number(double v) {
  if (v >= 1e307) return "inf";
  if (v <= -1e307) return "-inf";
  return fmt::format("{:g}", v);
}

}  // namespace

std::string Range::describe() const {
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", format_number(lo), format_number(hi), hi_open ? ")" : "]");
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path) : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

std::string YamlMap::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file_;
  return fmt::format("{}:{}:{}", file_, m.line + 1, m.column + 1);
}

std::string YamlMap::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

void YamlMap::fail(const std::string& key, const std::string& what) const {
  YAML::Node v = node_[key];
  const std::string at = v.IsDefined() ? where(v) : where(node_);
  throw InputError(fmt::format("{}: {}: {}", at, key_path(key), what));
}

void YamlMap::fail_here(const std::string& what) const {
  throw InputError(fmt::format("{}: {}: {}", where(node_), path_.empty() ? "(top level)" : path_, what));
}

bool YamlMap::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

YAML::Node YamlMap::value(const std::string& key) const {
  used_.insert(key);
  return node_[key];
}

double YamlMap::number(const std::string& key, Range range) const {
  if (!has(key)) fail(key, fmt::format("required key is missing; expected a number in {}", range.describe()));
  return number(key, 0.0, range);
}

double YamlMap::number(const std::string& key, double fallback, Range range) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node v = value(key);
  double out = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, out) || !std::isfinite(out)) {
    fail(key, fmt::format("expected a number in {}, got {}", range.describe(), kind_of(v)));
  }
  if (!range.contains(out)) {
    fail(key, fmt::format("{} is out of range; expected a value in {}", v.Scalar(), range.describe()));
  }
  return out;
}

std::uint64_t YamlMap::integer(const std::string& key, std::uint64_t fallback, std::uint64_t lo, std::uint64_t hi) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node v = value(key);
  long long out = 0;
  if (!v.IsScalar() || !YAML::convert<long long>::decode(v, out)) {
    fail(key, fmt::format("expected a whole number in [{}, {}], got {}", lo, hi, kind_of(v)));
  }
  if (out < 0 || static_cast<std::uint64_t>(out) < lo || static_cast<std::uint64_t>(out) > hi) {
    fail(key, fmt::format("{} is out of range; expected a whole number in [{}, {}]", v.Scalar(), lo, hi));
  }
  return static_cast<std::uint64_t>(out);
}

bool YamlMap::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node v = value(key);
  bool out = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, out)) {
    fail(key, fmt::format("expected true or false, got {}", kind_of(v)));
  }
  return out;
}

std::string YamlMap::text(const std::string& key) const {
  if (!has(key)) fail(key, "required key is missing; expected a text value");
  return text(key, "");
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node v = value(key);
  if (!v.IsScalar()) fail(key, fmt::format("expected a text value, got {}", kind_of(v)));
  return v.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) const {
  const std::string v = text(key, fallback);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  fail(key, fmt::format("'{}' is not one of: {}", v, fmt::join(allowed, ", ")));
}

Vec3 YamlMap::vector3(const std::string& key) const {
  if (!has(key)) fail(key, "required key is missing; expected a list of three numbers [x, y, z]");
  return vector3(key, Vec3::Zero());
}

Vec3 YamlMap::vector3(const std::string& key, const Vec3& fallback) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const YAML::Node v = value(key);
  if (!v.IsSequence() || v.size() != 3) {
    fail(key, fmt::format("expected a list of three numbers [x, y, z], got {}", kind_of(v)));
  }
  Vec3 out;
  for (std::size_t a = 0; a < 3; ++a) {
    double c = 0.0;
    if (!v[a].IsScalar() || !YAML::convert<double>::decode(v[a], c) || !std::isfinite(c)) {
      throw InputError(fmt::format("{}: {}[{}]: expected a number, got {}", where(v[a]), key_path(key), a, kind_of(v[a])));
    }
    out[static_cast<Eigen::Index>(a)] = c;
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) const {
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return YamlMap(YAML::Node(YAML::NodeType::Map), file_, key_path(key));
  if (!v.IsMap()) fail(key, fmt::format("expected a mapping of keys, got {}", kind_of(v)));
  return YamlMap(v, file_, key_path(key));
}

std::vector<YamlMap> YamlMap::list_of_maps(const std::string& key) const {
  std::vector<YamlMap> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list, got {}", kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", key_path(key), i);
    if (!v[i].IsMap()) throw InputError(fmt::format("{}: {}: expected a mapping of keys, got {}", where(v[i]), p, kind_of(v[i])));
    out.emplace_back(v[i], file_, p);
  }
  return out;
}

std::vector<std::string> YamlMap::list_of_text(const std::string& key) const {
  std::vector<std::string> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list of names, got {}", kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].IsScalar()) throw InputError(fmt::format("{}: {}[{}]: expected a name, got {}", where(v[i]), key_path(key), i, kind_of(v[i])));
    out.push_back(v[i].Scalar());
  }
  return out;
}

std::vector<std::uint64_t> YamlMap::list_of_integers(const std::string& key) const {
  std::vector<std::uint64_t> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list of whole numbers, got {}", kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) {
    long long x = 0;
    if (!v[i].IsScalar() || !YAML::convert<long long>::decode(v[i], x) || x < 0) {
      throw InputError(fmt::format("{}: {}[{}]: expected a whole number >= 0, got {}", where(v[i]), key_path(key), i, kind_of(v[i])));
    }
    out.push_back(static_cast<std::uint64_t>(x));
  }
  return out;
}

namespace {

double element_number(const YAML::Node& e, const std::string& where, const std::string& path, Range range) {
  double x = 0.0;
  if (!e.IsScalar() || !YAML::convert<double>::decode(e, x) || !std::isfinite(x))
    throw InputError(fmt::format("{}: {}: expected a number in {}, got {}", where, path, range.describe(), kind_of(e)));
  if (!range.contains(x))
    throw InputError(fmt::format("{}: {}: {} is out of range; expected a value in {}", where, path, e.Scalar(), range.describe()));
  return x;
}

}  // namespace

std::vector<double> YamlMap::list_of_numbers(const std::string& key, Range range) const {
  std::vector<double> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list of numbers in {}, got {}", range.describe(), kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(element_number(v[i], where(v[i]), fmt::format("{}[{}]", key_path(key), i), range));
  return out;
}

std::vector<std::vector<double>> YamlMap::list_of_number_lists(const std::string& key, Range range) const {
  std::vector<std::vector<double>> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list of lists of numbers, got {}", kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", key_path(key), i);
    if (!v[i].IsSequence()) throw InputError(fmt::format("{}: {}: expected a list of numbers, got {}", where(v[i]), p, kind_of(v[i])));
    std::vector<double> row;
    for (std::size_t j = 0; j < v[i].size(); ++j) row.push_back(element_number(v[i][j], where(v[i][j]), fmt::format("{}[{}]", p, j), range));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::vector<std::string>> YamlMap::list_of_text_lists(const std::string& key) const {
  std::vector<std::vector<std::string>> out;
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) return out;
  if (!v.IsSequence()) fail(key, fmt::format("expected a list of lists of names, got {}", kind_of(v)));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", key_path(key), i);
    if (!v[i].IsSequence()) throw InputError(fmt::format("{}: {}: expected a list of names, got {}", where(v[i]), p, kind_of(v[i])));
    std::vector<std::string> row;
    for (std::size_t j = 0; j < v[i].size(); ++j) {
      if (!v[i][j].IsScalar()) throw InputError(fmt::format("{}: {}[{}]: expected a name, got {}", where(v[i][j]), p, j, kind_of(v[i][j])));
      row.push_back(v[i][j].Scalar());
    }
    out.push_back(std::move(row));
  }
  return out;
}

void YamlMap::reject_unknown_keys() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!used_.count(key)) {
      std::vector<std::string> known(used_.begin(), used_.end());
      throw InputError(fmt::format("{}: {}: unknown key; expected one of: {}", where(kv.first), key_path(key), fmt::join(known, ", ")));
    }
  }
}

namespace {
YamlMap checked_root(const YAML::Node& root, const std::string& name) {
  if (!root.IsMap()) {
    throw InputError(fmt::format("{}: expected a YAML mapping of keys at the top level", name));
  }
  return YamlMap(root, name, "");
}
}  // namespace

YamlMap load_yaml_file(const std::string& file) {
  if (!std::filesystem::exists(file)) throw InputError(fmt::format("{}: file not found", file));
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: not valid YAML: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  return checked_root(root, file);
}

YamlMap load_yaml_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: not valid YAML: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  return checked_root(root, name);
}

}  // namespace flail::io
