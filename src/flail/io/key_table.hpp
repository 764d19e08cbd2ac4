#pragma once
// A block's scalar keys declared once (issue #19): each row names the YAML key, the member it
// fills and the values it accepts. The same rows read the block (the default of a key is the
// member's value in the struct as it comes to the reader: a default-constructed one, so the
// struct's initialisers are the only statement of the defaults), write it back in
// scenario.resolved.yaml, and list it for `flail scenario keys` and the docs' key-table test.
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "flail/core/types.hpp"
#include "flail/io/yaml_reader.hpp"

namespace flail::io {

// The key's unit against the member's SI one: a key in mm fills a member in m, one in degrees a
// member in radians (the conversions as the campaign reader always wrote them: x 1e3 and x 1e-3,
// / deg and x deg; rotation rates in r/min and deg/s fill members in rad/s, as x 2 pi / 60 and
// x pi / 180 in that order of operations, as the motions were always read).
enum class Scale { none, milli, degree, rpm, degree_per_s };

struct IntegerRange {
  std::uint64_t lo = 0, hi = std::numeric_limits<std::uint64_t>::max() >> 1;
};

// A text key whose member is not a string (an enum, a model chosen from a table): read through
// `set`, written and listed through `get`.
template <class S>
struct TextAccess {
  std::string (*get)(const S&);
  void (*set)(S&, const std::string&);
};

// A true/false key that fills another member (an older key kept for the files that use it, as
// a boolean that picks one of two texts): read through `set` only where it is given (so it
// belongs in a group of alternatives with the key it stands for), listed through `get`; never
// written back (the key it stands for is).
template <class S>
struct FlagAccess {
  bool (*get)(const S&);
  void (*set)(S&, bool);
};

template <class S>
struct Key {
  using Member = std::variant<double S::*, int S::*, std::uint64_t S::*, bool S::*, std::string S::*, Vec3 S::*, TextAccess<S>, FlagAccess<S>>;
  const char* name;
  Member member;
  Range range;  // a number's accepted values
  IntegerRange integers;  // an integer's
  std::vector<std::string> choices;  // a text's (empty: any text)
  Scale scale = Scale::none;  // a number's key unit
  bool required = false;  // a key without a default: it must be given
  // Rows of one table with the same nonzero number are alternatives for one quantity (a rate in
  // r/min or rad/s, a count or a mass rate): at most one of them may be given, and exactly one
  // where the rows are `required`. The reader checks it and names both keys.
  int one_of = 0;
  // The default in words, for a member whose default is no value of the key (NaN: "taken from
  // the scenario"); listed instead of the member's value.
  const char* default_text = nullptr;
};

template <class S>
using KeyTable = std::vector<Key<S>>;

// One row as `flail scenario keys` prints it: the dotted path, the default and the accepted
// values.
struct KeyInfo {
  std::string path, default_value, accepts;
};

namespace detail {

inline double to_key(double v, Scale s) {
  switch (s) {
    case Scale::milli:
      return v * 1e3;
    case Scale::degree:
      return v / deg;
    case Scale::rpm:
      return v * 60.0 / (2.0 * pi);
    case Scale::degree_per_s:
      return v * 180.0 / pi;
    case Scale::none:
      break;
  }
  return v;
}
inline double to_member(double v, Scale s) {
  switch (s) {
    case Scale::milli:
      return v * 1e-3;
    case Scale::degree:
      return v * deg;
    case Scale::rpm:
      return v * 2.0 * pi / 60.0;
    case Scale::degree_per_s:
      return v * pi / 180.0;
    case Scale::none:
      break;
  }
  return v;
}

inline void read_value(const YamlMap& m, const char* name, int& v, const Range&, const IntegerRange& r, const std::vector<std::string>&) {
  v = static_cast<int>(m.integer(name, static_cast<std::uint64_t>(v), r.lo, r.hi));
}
inline void read_value(const YamlMap& m, const char* name, std::uint64_t& v, const Range&, const IntegerRange& r, const std::vector<std::string>&) {
  v = m.integer(name, v, r.lo, r.hi);
}
inline void read_value(const YamlMap& m, const char* name, bool& v, const Range&, const IntegerRange&, const std::vector<std::string>&) {
  v = m.boolean(name, v);
}
inline void read_value(const YamlMap& m, const char* name, std::string& v, const Range&, const IntegerRange&, const std::vector<std::string>& c) {
  v = c.empty() ? m.text(name, v) : m.choice(name, v, c);
}
inline void read_value(const YamlMap& m, const char* name, Vec3& v, const Range&, const IntegerRange&, const std::vector<std::string>&) {
  v = m.vector3(name, v);
}
// A number in the key's unit; the other kinds as they are. A required key has no default.
inline void read_value(const YamlMap& m, const char* name, double& v, const Range& r, const IntegerRange&, const std::vector<std::string>&, Scale s,
                       bool required) {
  v = to_member(required ? m.number(name, r) : m.number(name, to_key(v, s), r), s);
}
inline void read_value(const YamlMap& m, const char* name, std::string& v, const Range& r, const IntegerRange& i, const std::vector<std::string>& c,
                       Scale, bool required) {
  if (required && c.empty()) {
    v = m.text(name);
  } else {
    read_value(m, name, v, r, i, c);
  }
}
inline void read_value(const YamlMap& m, const char* name, Vec3& v, const Range&, const IntegerRange&, const std::vector<std::string>&, Scale,
                       bool required) {
  v = required ? m.vector3(name) : m.vector3(name, v);
}
// An integer without a default: the key must be given.
template <class T>
requires std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>
void read_value(const YamlMap& m, const char* name, T& v, const Range& r, const IntegerRange& i, const std::vector<std::string>& c, Scale,
                bool required) {
  if (required && !m.has(name)) m.fail(name, fmt::format("required key is missing; expected an integer in [{}, {}]", i.lo, i.hi));
  read_value(m, name, v, r, i, c);
}
template <class T>
void read_value(const YamlMap& m, const char* name, T& v, const Range& r, const IntegerRange& i, const std::vector<std::string>& c, Scale, bool) {
  read_value(m, name, v, r, i, c);
}

inline std::string accepts(double, const Range& r, const IntegerRange&, const std::vector<std::string>&) { return r.describe(); }
inline std::string accepts(int, const Range&, const IntegerRange& r, const std::vector<std::string>&) {
  return fmt::format("an integer in [{}, {}]", r.lo, r.hi);
}
inline std::string accepts(std::uint64_t, const Range&, const IntegerRange& r, const std::vector<std::string>&) {
  return fmt::format("an integer in [{}, {}]", r.lo, r.hi);
}
inline std::string accepts(bool, const Range&, const IntegerRange&, const std::vector<std::string>&) { return "true or false"; }
inline std::string accepts(const Vec3&, const Range&, const IntegerRange&, const std::vector<std::string>&) { return "[x, y, z]"; }
inline std::string accepts(const std::string&, const Range&, const IntegerRange&, const std::vector<std::string>& c) {
  return c.empty() ? std::string("text") : fmt::format("one of {}", fmt::join(c, ", "));
}

// The keys of alternatives `group` but `except`, as a message names them: "a and b" (or "a, b
// and c"); empty where there are none.
template <class S>
std::string alternatives(const KeyTable<S>& keys, int group, const std::string& except = "") {
  std::vector<std::string> names;
  for (const Key<S>& k : keys)
    if (k.one_of == group && k.name != except) names.emplace_back(k.name);
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return text;
}

// Checks each group of alternatives in `m`: no two of its keys given, and one where the group is
// required.
template <class S>
void check_alternatives(const YamlMap& m, const KeyTable<S>& keys) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const int group = keys[i].one_of;
    bool first = group != 0;
    for (std::size_t j = 0; j < i && first; ++j) first = keys[j].one_of != group;
    if (!first) continue;
    bool required = false;
    for (const Key<S>& k : keys) required = required || (k.one_of == group && k.required);
    const char* given = nullptr;
    for (const Key<S>& k : keys) {
      if (k.one_of != group || !m.has(k.name)) continue;
      if (given != nullptr) m.fail(k.name, fmt::format("give {} of {}, not both", required ? "exactly one" : "one", alternatives(keys, group)));
      given = k.name;
    }
    if (given == nullptr && required) m.fail(keys[i].name, fmt::format("required key is missing; give exactly one of {}", alternatives(keys, group)));
  }
}

}  // namespace detail

// Reads every row's key of `m` into `s`; a missing key keeps the member's value. Of a group of
// alternatives only the key given is read.
template <class S>
void read_keys(const YamlMap& m, const KeyTable<S>& keys, S& s) {
  detail::check_alternatives(m, keys);
  for (const Key<S>& k : keys) {
    if (k.one_of != 0 && !m.has(k.name)) continue;
    const bool required = k.required && k.one_of == 0;
    std::visit(
        [&](auto member) {
          if constexpr (std::is_same_v<decltype(member), TextAccess<S>>) {
            const std::string now = member.get(s);
            member.set(s, required ? m.text(k.name) : k.choices.empty() ? m.text(k.name, now) : m.choice(k.name, now, k.choices));
          } else if constexpr (std::is_same_v<decltype(member), FlagAccess<S>>) {
            if (m.has(k.name)) member.set(s, m.boolean(k.name, member.get(s)));
          } else {
            detail::read_value(m, k.name, s.*member, k.range, k.integers, k.choices, k.scale, required);
          }
        },
        k.member);
  }
}

// Writes every row's key and value of `s`, in the table's order (a FlagAccess row's member is
// written by the row it stands for).
template <class S>
void emit_keys(YAML::Emitter& e, const KeyTable<S>& keys, const S& s) {
  for (const Key<S>& k : keys)
    std::visit(
        [&](auto member) {
          if constexpr (!std::is_same_v<decltype(member), FlagAccess<S>>) {
            e << YAML::Key << k.name << YAML::Value;
            if constexpr (std::is_same_v<decltype(member), TextAccess<S>>) {
              e << member.get(s);
            } else if constexpr (std::is_same_v<std::decay_t<decltype(s.*member)>, double>) {
              e << detail::to_key(s.*member, k.scale);
            } else if constexpr (std::is_same_v<std::decay_t<decltype(s.*member)>, Vec3>) {
              const Vec3& v = s.*member;
              e << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq;
            } else {
              e << s.*member;
            }
          }
        },
        k.member);
}

// The rows under `prefix` (e.g. "threshing.drum"), with the defaults of `defaults`. A row of a
// group of alternatives names the others: "required (or b)" where one must be given, and "not
// with b" beside its accepted values.
template <class S>
void describe_keys(std::vector<KeyInfo>& out, const std::string& prefix, const KeyTable<S>& keys, const S& defaults) {
  for (const Key<S>& k : keys) {
    KeyInfo info;
    info.path = prefix.empty() ? std::string(k.name) : prefix + "." + k.name;
    std::visit(
        [&](auto member) {
          if constexpr (std::is_same_v<decltype(member), TextAccess<S>>) {
            info.default_value = member.get(defaults);
            info.accepts = detail::accepts(std::string(), k.range, k.integers, k.choices);
          } else if constexpr (std::is_same_v<decltype(member), FlagAccess<S>>) {
            info.default_value = member.get(defaults) ? "true" : "false";
            info.accepts = detail::accepts(false, k.range, k.integers, k.choices);
          } else {
            const auto& v = defaults.*member;
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, bool>) {
              info.default_value = v ? "true" : "false";
            } else if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
              info.default_value = fmt::format("{:.12g}", detail::to_key(v, k.scale));  // 12 digits: 60 deg, not 59.99999999999999
            } else if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vec3>) {
              info.default_value = fmt::format("[{:.12g}, {:.12g}, {:.12g}]", v[0], v[1], v[2]);
            } else {
              info.default_value = fmt::format("{}", v);
            }
            info.accepts = detail::accepts(v, k.range, k.integers, k.choices);
          }
        },
        k.member);
    if (k.default_text != nullptr) info.default_value = k.default_text;
    if (k.required) info.default_value = "required";
    const std::string others = k.one_of != 0 ? detail::alternatives(keys, k.one_of, k.name) : std::string();
    if (!others.empty()) {  // a group of one row is a plain key
      if (k.required) info.default_value = fmt::format("required (or {})", others);
      info.accepts += fmt::format("; not with {}", others);
    }
    out.push_back(info);
  }
}

}  // namespace flail::io
