#include "flail/geometry/stl.hpp"

#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "flail/core/error.hpp"

namespace flail::geometry {

namespace {

constexpr std::size_t binary_header_bytes = 80;
constexpr std::size_t binary_preamble_bytes = 84;  // header + uint32 facet count
constexpr std::size_t binary_facet_bytes = 50;  // 12 float32 + uint16 attribute
// Coordinates beyond 1000 km (after scaling) are a wrong unit or a damaged file; welding and
// the triangle grid could not resolve them anyway.
constexpr double max_coordinate = 1e6;

std::string display(const std::filesystem::path& file) { return file.string(); }

std::uint32_t read_le32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

void write_le32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void write_float(std::string& out, double value) { write_le32(out, std::bit_cast<std::uint32_t>(static_cast<float>(value))); }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = static_cast<unsigned char>(a[i]);
    const auto cb = static_cast<unsigned char>(b[i]);
    if (std::tolower(ca) != std::tolower(cb)) return false;
  }
  return true;
}

bool begins_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  return data.size() >= i + 5 && iequals(data.substr(i, 5), "solid");
}

// Text has no control characters other than tab, CR, LF (bytes >= 0x80 are allowed: UTF-8
// names in the solid line). Float32 data and the usual zero attribute bytes are not text.
bool looks_like_text(std::string_view data) {
  for (char ch : data) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
    if (c == 0x7f) return false;
  }
  return true;
}

void check_corners(const std::filesystem::path& file, std::size_t facet, const std::array<Vec3, 3>& v, std::string_view where) {
  for (int k = 0; k < 3; ++k) {
    if (!v[static_cast<std::size_t>(k)].allFinite()) {
      const Vec3& p = v[static_cast<std::size_t>(k)];
      throw InputError(fmt::format("{}{}: facet {}: vertex {} has a NaN or infinite coordinate ({}, {}, {})", display(file), where, facet, k + 1,
                                   p.x(), p.y(), p.z()));
    }
  }
  for (int k = 0; k < 3; ++k) {
    const Vec3& p = v[static_cast<std::size_t>(k)];
    if (p.cwiseAbs().maxCoeff() > max_coordinate) {
      throw InputError(
          fmt::format("{}{}: facet {}: vertex {} lies {:.3g} m from the origin, beyond the {:.0g} m a machine part "
                      "can reach (check the unit scale)",
                      display(file), where, facet, k + 1, p.cwiseAbs().maxCoeff(), max_coordinate));
    }
  }
  if (is_degenerate_triangle(v[0], v[1], v[2])) {
    throw InputError(fmt::format("{}{}: facet {}: zero-area (degenerate) facet", display(file), where, facet));
  }
}

struct Facets {
  std::vector<Vec3> vertices;  // 3 per facet, unwelded, in metres
  std::string name;
};

Facets parse_binary(const std::filesystem::path& file, std::string_view data, double scale) {
  if (data.size() < binary_preamble_bytes) {
    throw InputError(
        fmt::format("{}: not an STL file: {} bytes, too short for a binary STL header "
                    "(84 bytes) and does not begin with 'solid'",
                    display(file), data.size()));
  }
  const std::uint64_t declared = read_le32(data.data() + binary_header_bytes);
  const std::uint64_t needed = binary_preamble_bytes + binary_facet_bytes * declared;
  if (data.size() < needed) {
    const std::uint64_t complete = (data.size() - binary_preamble_bytes) / binary_facet_bytes;
    throw InputError(
        fmt::format("{}: truncated binary STL: the header declares {} facets ({} bytes) but "
                    "the file has {} bytes; facet {} is incomplete",
                    display(file), declared, needed, data.size(), complete));
  }
  Facets f;
  f.vertices.reserve(3 * declared);
  for (std::size_t i = 0; i < declared; ++i) {
    const char* p = data.data() + binary_preamble_bytes + binary_facet_bytes * i + 12;  // skip normal
    std::array<Vec3, 3> v;
    for (std::size_t k = 0; k < 3; ++k) {
      for (int a = 0; a < 3; ++a) {
        const float x = std::bit_cast<float>(read_le32(p + 12 * k + 4 * static_cast<std::size_t>(a)));
        v[k][a] = static_cast<double>(x) * scale;
      }
    }
    check_corners(file, i, v, "");
    f.vertices.insert(f.vertices.end(), v.begin(), v.end());
  }
  return f;
}

// Whitespace tokenizer that knows the line of each token.
class Tokens {
 public:
  explicit Tokens(std::string_view data) : data_(data) {}
  struct Token {
    std::string_view text;
    std::size_t line = 0;
  };
  // Empty text at the end of the data.
  Token next() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) {
      if (data_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    return {data_.substr(start, pos_ - start), line_};
  }
  // Skips the rest of the current line (the solid's name).
  void skip_line() {
    while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
  }
  std::string_view rest_of_line() {
    const std::size_t start = pos_;
    skip_line();
    return data_.substr(start, pos_ - start);
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::string quoted(std::string_view token) { return token.empty() ? std::string("end of file") : fmt::format("'{}'", token); }

Facets parse_ascii(const std::filesystem::path& file, std::string_view data, double scale) {
  Tokens tokens(data);
  Facets f;
  std::size_t facet = 0;
  auto fail = [&](std::size_t line, const std::string& what) -> void {
    throw InputError(fmt::format("{}:{}: facet {}: {}", display(file), line, facet, what));
  };
  auto expect = [&](std::string_view keyword, std::string_view why = {}) {
    const Tokens::Token t = tokens.next();
    if (!iequals(t.text, keyword)) {
      fail(t.line, fmt::format("expected '{}', found {}{}", keyword, quoted(t.text), why));
    }
  };
  auto number = [&](std::string_view what) {
    const Tokens::Token t = tokens.next();
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (t.text.empty()) fail(t.line, fmt::format("missing {} (end of file)", what));
    if (ec != std::errc() || end != s.data() + s.size()) {
      fail(t.line, fmt::format("{} is not a number ({})", quoted(t.text), what));
    }
    if (!std::isfinite(value)) fail(t.line, fmt::format("{} is NaN or infinite ({})", quoted(t.text), what));
    return value;
  };

  Tokens::Token t = tokens.next();
  if (!iequals(t.text, "solid")) fail(t.line, fmt::format("expected 'solid', found {}", quoted(t.text)));
  f.name = std::string(tokens.rest_of_line());
  static constexpr std::array<char, 3> axis{'x', 'y', 'z'};
  for (;;) {
    t = tokens.next();
    if (t.text.empty()) {
      fail(t.line, "the file ends before 'endsolid' (truncated?)");
    } else if (iequals(t.text, "endsolid")) {
      tokens.skip_line();
      t = tokens.next();
      if (t.text.empty()) break;
      if (!iequals(t.text, "solid")) fail(t.line, fmt::format("expected 'solid' or end of file after 'endsolid', found {}", quoted(t.text)));
      tokens.skip_line();
      continue;
    } else if (!iequals(t.text, "facet")) {
      fail(t.line, fmt::format("expected 'facet' or 'endsolid', found {}", quoted(t.text)));
    }
    const std::size_t facet_line = t.line;
    expect("normal");
    for (int a = 0; a < 3; ++a) number(fmt::format("normal {}", axis[static_cast<std::size_t>(a)]));
    expect("outer");
    expect("loop");
    std::array<Vec3, 3> v;
    for (std::size_t k = 0; k < 3; ++k) {
      expect("vertex", " (a facet needs three vertices)");
      for (int a = 0; a < 3; ++a) {
        v[k][a] = scale * number(fmt::format("vertex {} {}", k + 1, axis[static_cast<std::size_t>(a)]));
      }
    }
    expect("endloop", " (a facet has exactly three vertices)");
    expect("endfacet");
    check_corners(file, facet, v, fmt::format(":{}", facet_line));
    f.vertices.insert(f.vertices.end(), v.begin(), v.end());
    ++facet;
  }
  return f;
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& file, const StlReadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{}: cannot open STL file: {}", display(file), std::strerror(errno)));
  }
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(fmt::format("{}: cannot read STL file", display(file)));
  return parse_stl(data, file, options);
}

TriangleMesh parse_stl(std::string_view data, const std::filesystem::path& file, const StlReadOptions& options) {
  if (!(options.unit_scale > 0.0) || !std::isfinite(options.unit_scale)) {
    throw InputError(fmt::format("{}: STL unit scale must be positive, got {}", display(file), options.unit_scale));
  }
  bool binary = !begins_with_solid(data);
  if (!binary && data.size() >= binary_preamble_bytes) {
    const std::uint64_t declared = read_le32(data.data() + binary_header_bytes);
    if (data.size() == binary_preamble_bytes + binary_facet_bytes * declared) binary = true;
    const std::size_t probe = std::min<std::size_t>(data.size(), 4096);
    if (!looks_like_text(data.substr(0, probe))) binary = true;
  }
  Facets facets = binary ? parse_binary(file, data, options.unit_scale) : parse_ascii(file, data, options.unit_scale);
  const std::size_t n = facets.vertices.size() / 3;
  if (n == 0) throw InputError(fmt::format("{}: the STL file has no facets", display(file)));

  std::vector<Triangle> triangles(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto first = static_cast<std::uint32_t>(3 * i);
    triangles[i] = {first, first + 1, first + 2};
  }
  TriangleMesh raw(file.stem().string(), std::move(facets.vertices), std::move(triangles), options.material);
  TriangleMesh mesh = merge_vertices(raw, options.weld_tolerance);
  for (std::size_t i = 0; i < mesh.triangle_count(); ++i) {
    const Triangle& tri = mesh.triangle(i);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      throw InputError(
          fmt::format("{}: facet {}: collapses to a line when vertices closer than {} m are "
                      "welded (lower the weld tolerance)",
                      display(file), i, options.weld_tolerance));
    }
  }
  return mesh;
}

void write_stl(const TriangleMesh& mesh, const std::filesystem::path& file, StlFormat format, double unit_scale) {
  std::string out;
  std::string name = mesh.name().empty() ? std::string("flail") : mesh.name();
  for (char& c : name) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  if (format == StlFormat::binary) {
    // The header must not begin with "solid" (readers would take the file for ASCII).
    std::string header = fmt::format("flail binary STL: {}", name);
    header.resize(binary_header_bytes, ' ');
    out = header;
    write_le32(out, static_cast<std::uint32_t>(mesh.triangle_count()));
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      for (int a = 0; a < 3; ++a) write_float(out, mesh.normal(t)[a]);
      for (int k = 0; k < 3; ++k) {
        for (int a = 0; a < 3; ++a) write_float(out, mesh.corner(t, k)[a] / unit_scale);
      }
      out.push_back('\0');
      out.push_back('\0');
    }
  } else {
    // fmt's "{}" prints the shortest decimal that parses back to the same double.
    out += fmt::format("solid {}\n", name);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Vec3& n = mesh.normal(t);
      out += fmt::format("  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = mesh.corner(t, k) / unit_scale;
        out += fmt::format("      vertex {} {} {}\n", p.x(), p.y(), p.z());
      }
      out += "    endloop\n  endfacet\n";
    }
    out += fmt::format("endsolid {}\n", name);
  }
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  if (!os) throw InputError(fmt::format("{}: cannot write STL file: {}", display(file), std::strerror(errno)));
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
  os.close();
  if (!os) throw InputError(fmt::format("{}: writing the STL file failed", display(file)));
}

}  // namespace flail::geometry
