// STL read/write: round trips, unit scale, format detection, and refusals that name the file,
// the facet and (ASCII) the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>

#include "flail/core/error.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"

using namespace flail;
using namespace flail::geometry;
namespace fs = std::filesystem;

namespace {

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "flail_geometry_stl";
  fs::create_directories(dir);
  return dir / name;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Coordinates rounded to float32. The volatile matters: GCC 12.2's SLP vectorizer (-O2 and
// -O3) drops double -> float -> double round trips in short loops (seen on this toolchain:
// `for (a < 3) p[a] = double(float(p[a]))` kept only one of the three conversions).
double to_float_and_back(double x) {
  volatile float f = static_cast<float>(x);
  return static_cast<double>(f);
}

TriangleMesh float_rounded(const TriangleMesh& m) {
  std::vector<Vec3> v = m.vertices();
  for (Vec3& p : v) p = Vec3(to_float_and_back(p.x()), to_float_and_back(p.y()), to_float_and_back(p.z()));
  return TriangleMesh(m.name(), v, m.triangles());
}

TriangleMesh small_drum() {
  ThreshingDrumSpec spec;
  spec.segments = 24;
  spec.tooth_columns = 3;
  spec.teeth_per_column = 2;
  spec.base_centre = Vec3(0.01, -0.02, 0.3);
  spec.axis = Vec3(1, 0.2, 0.1);
  return make_threshing_drum(spec);
}

void expect_identical_triangles(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.triangle_count(), b.triangle_count());
  for (std::size_t t = 0; t < a.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 3; ++i)
        ASSERT_EQ(a.corner(t, k)[i], b.corner(t, k)[i])
            << std::setprecision(17) << "triangle " << t << " corner " << k << " axis " << i << ": " << a.corner(t, k)[i] - b.corner(t, k)[i];
    }
  }
}

std::string ascii_facet(const std::string& v3 = "0 1 0") {
  return "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex " + v3 + "\n    endloop\n  endfacet\n";
}

}  // namespace

TEST(Stl, BinaryRoundTripIsBitwiseForFloatData) {
  const TriangleMesh drum = float_rounded(small_drum());
  const fs::path p = temp_file("drum_binary.stl");
  write_stl(drum, p, StlFormat::binary);
  EXPECT_EQ(fs::file_size(p), 84 + 50 * drum.triangle_count());
  const TriangleMesh back = read_stl(p);
  expect_identical_triangles(drum, back);
  EXPECT_EQ(back.vertex_count(), drum.vertex_count());  // welding recovers the shared vertices
  EXPECT_EQ(describe(back).watertight, describe(drum).watertight);
  EXPECT_EQ(back.name(), "drum_binary");
}

TEST(Stl, AsciiRoundTripIsExactForDoubleData) {
  const TriangleMesh drum = small_drum();  // full double coordinates
  const fs::path p = temp_file("drum_ascii.stl");
  write_stl(drum, p, StlFormat::ascii);
  const TriangleMesh back = read_stl(p);
  expect_identical_triangles(drum, back);
  EXPECT_EQ(back.vertex_count(), drum.vertex_count());
}

TEST(Stl, UnitScaleAppliedOnReadAndWrite) {
  const TriangleMesh box = make_box({.centre = Vec3(0.1, 0.2, 0.3), .size = Vec3(0.02, 0.03, 0.04)});
  const fs::path p = temp_file("box_mm.stl");
  write_stl(box, p, StlFormat::ascii, 0.001);  // file in mm
  const TriangleMesh in_file_units = read_stl(p);
  EXPECT_NEAR(in_file_units.corner(0, 0).x() / box.corner(0, 0).x(), 1000.0, 1e-9);
  const TriangleMesh metres = read_stl(p, {.unit_scale = 0.001});
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR((metres.corner(t, k) - box.corner(t, k)).norm(), 0.0, 1e-15);
  }
  EXPECT_NEAR(*describe(metres).enclosed_volume, 0.02 * 0.03 * 0.04, 1e-18);
}

TEST(Stl, BinaryFileWhoseHeaderBeginsWithSolidIsReadAsBinary) {
  const TriangleMesh box = float_rounded(make_box({.size = Vec3(0.5, 0.25, 0.125)}));
  const fs::path p = temp_file("solid_header.stl");
  write_stl(box, p, StlFormat::binary);
  std::string bytes = read_bytes(p);
  bytes.replace(0, 12, "solid box   ");
  write_text(p, bytes);
  expect_identical_triangles(box, read_stl(p));
  // Also with trailing bytes after the facets (size no longer 84 + 50 n): the binary data
  // is not text, so it is still binary.
  write_text(p, bytes + "pad");
  expect_identical_triangles(box, read_stl(p));
}

TEST(Stl, TruncatedBinaryIsRefusedNamingFileAndFacet) {
  const TriangleMesh box = make_box({});
  const fs::path p = temp_file("truncated.stl");
  write_stl(box, p, StlFormat::binary);
  const std::string bytes = read_bytes(p);
  write_text(p, bytes.substr(0, bytes.size() - 20));  // facet 11 loses its last 20 bytes
  const std::string m = message_of([&] { read_stl(p); });
  EXPECT_NE(m.find("truncated.stl"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  EXPECT_NE(m.find("facet 11"), std::string::npos) << m;
  EXPECT_NE(m.find("12 facets"), std::string::npos) << m;
  write_text(p, bytes.substr(0, 40));
  EXPECT_THROW(read_stl(p), InputError);
}

TEST(Stl, BinaryNanAndZeroAreaFacetsAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const fs::path p = temp_file("bad_binary.stl");
  // write_stl writes whatever it is given; the reader must refuse it.
  write_stl(TriangleMesh("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, nan, 1}}, {{0, 1, 2}, {0, 1, 3}}), p);
  std::string m = message_of([&] { read_stl(p); });
  EXPECT_NE(m.find("bad_binary.stl"), std::string::npos) << m;
  EXPECT_NE(m.find("facet 1"), std::string::npos) << m;
  EXPECT_NE(m.find("NaN"), std::string::npos) << m;
  write_stl(TriangleMesh("m", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 0, 0}}, {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}}), p);
  m = message_of([&] { read_stl(p); });
  EXPECT_NE(m.find("facet 2"), std::string::npos) << m;
  EXPECT_NE(m.find("zero-area"), std::string::npos) << m;
}

TEST(Stl, AsciiBadFacetsAreRefusedNamingFileLineAndFacet) {
  const fs::path p = temp_file("bad_ascii.stl");
  auto refuse = [&](const std::string& text) {
    write_text(p, text);
    return message_of([&] { read_stl(p); });
  };
  // Facet 1 (0-based) has a non-numeric coordinate on line 13.
  std::string m = refuse(std::string("solid part\n") + ascii_facet() + ascii_facet("0 1.0x 0") + "endsolid part\n");
  EXPECT_NE(m.find("bad_ascii.stl:13:"), std::string::npos) << m;
  EXPECT_NE(m.find("facet 1"), std::string::npos) << m;
  EXPECT_NE(m.find("'1.0x' is not a number"), std::string::npos) << m;

  // Facet 0 with two vertices only.
  m = refuse("solid part\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\n endfacet\nendsolid\n");
  EXPECT_NE(m.find(":6:"), std::string::npos) << m;
  EXPECT_NE(m.find("facet 0"), std::string::npos) << m;
  EXPECT_NE(m.find("three vertices"), std::string::npos) << m;

  // A missing coordinate (the vertex line ends early): 'endloop' is not a number.
  m = refuse(std::string("solid part\n") + ascii_facet("0 1") + "endsolid\n");
  EXPECT_NE(m.find("facet 0"), std::string::npos) << m;
  EXPECT_NE(m.find("not a number"), std::string::npos) << m;

  // NaN coordinates, zero-area facets, missing endsolid, no facets.
  m = refuse(std::string("solid part\n") + ascii_facet() + ascii_facet("nan 1 0") + "endsolid\n");
  EXPECT_NE(m.find("facet 1"), std::string::npos) << m;
  EXPECT_NE(m.find("NaN"), std::string::npos) << m;
  m = refuse(std::string("solid part\n") + ascii_facet() + ascii_facet() + ascii_facet("2 0 0") + "endsolid\n");
  EXPECT_NE(m.find("facet 2"), std::string::npos) << m;
  EXPECT_NE(m.find("zero-area"), std::string::npos) << m;
  m = refuse(std::string("solid part\n") + ascii_facet());
  EXPECT_NE(m.find("endsolid"), std::string::npos) << m;
  m = refuse("solid empty\nendsolid empty\n");
  EXPECT_NE(m.find("no facets"), std::string::npos) << m;
}

TEST(Stl, AsciiVariantsAccepted) {
  const fs::path p = temp_file("variants.stl");
  // Upper-case keywords, exponents, a leading '+', two solids in one file, CRLF line ends.
  write_text(p,
             "SOLID a\r\n FACET NORMAL 0 0 1\r\n OUTER LOOP\r\n VERTEX 0 0 0\r\n VERTEX 1e0 0 0\r\n"
             " VERTEX 0 +1.0E+00 0\r\n ENDLOOP\r\n ENDFACET\r\nENDSOLID a\r\nsolid b\n" +
                 ascii_facet("0 0 1") + "endsolid b\n");
  const TriangleMesh m = read_stl(p);
  ASSERT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.corner(0, 2), Vec3(0, 1, 0));
  EXPECT_EQ(m.vertex_count(), 4u);  // (0,0,0) and (1,0,0) welded
}

TEST(Stl, UnreadableFileIsRefusedNamingIt) {
  const std::string m = message_of([] { read_stl("/nonexistent/dir/missing_part.stl"); });
  EXPECT_NE(m.find("missing_part.stl"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
  EXPECT_THROW(read_stl(temp_file("x.stl"), {.unit_scale = 0.0}), InputError);
}

// Found by fuzz_stl (fuzz/corpus/stl/huge-coordinate-weld-overflow): a binary file with a
// vertex at -1.8e35 mm overflowed the welding's cell index (undefined behaviour). A vertex
// beyond 1000 km is refused, naming the file, the facet and the vertex; the cell index of
// merge_vertices saturates instead of overflowing.
TEST(Stl, CoordinatesBeyondAThousandKilometresAreRefused) {
  const std::string bytes = read_bytes(fs::path(FLAIL_SOURCE_DIR) / "fuzz/corpus/stl/huge-coordinate-weld-overflow");
  const std::string m = message_of([&] { (void)parse_stl(bytes, "far.stl", {.unit_scale = 0.001}); });
  EXPECT_NE(m.find("far.stl: facet 0: vertex 2 lies 1.77e+32 m from the origin"), std::string::npos) << m;
  TriangleMesh far("far", {Vec3(1e300, 0, 0), Vec3(1e300, 1, 0), Vec3(1e300, 0, 1)}, {{0, 1, 2}});
  EXPECT_EQ(merge_vertices(far, 1e-9).vertex_count(), 3u);
}
