// The repose image method on synthetic piles of known cone angle (docs/calibration.md §4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "flail/calib/repose.hpp"
#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include <fmt/format.h>

using namespace flail;
using namespace flail::calib;

namespace {

// Spheres of radius r with centres on (and jittered just below) the lateral surface of a
// cone of base radius R and angle alpha standing on z = 0, spaced about r apart, plus a
// jittered interior fill so the side view is solid.
void synthetic_cone(double alpha, double base_radius, double r, std::vector<Vec3>& pos, std::vector<double>& radii) {
  Rng rng(42);
  const double h = base_radius * std::tan(alpha);
  for (double rho = 0.0; rho <= base_radius; rho += r) {
    const int around = std::max(1, static_cast<int>(2.0 * pi * rho / r));
    for (int k = 0; k < around; ++k) {
      const double phi = 2.0 * pi * (k + rng.uniform()) / around;
      const double z = (base_radius - rho) * std::tan(alpha) + r;  // the spheres' tops follow the cone + r cos-ish offset
      pos.emplace_back(rho * std::cos(phi), rho * std::sin(phi), std::max(r, z - r * (1.0 / std::cos(alpha))));
      radii.push_back(r);
      // interior
      for (double zi = r; zi < z - r * (1.0 / std::cos(alpha)) - 2 * r; zi += 3 * r) {
        pos.emplace_back(rho * std::cos(phi), rho * std::sin(phi), zi);
        radii.push_back(r);
      }
    }
  }
  (void)h;
}

}  // namespace

class SyntheticCone : public ::testing::TestWithParam<double> {};

TEST_P(SyntheticCone, ImageMethodReturnsTheConeAngle) {
  // Tolerance 0.5 deg on each flank, the mean and the 3-D fit.
  const double alpha = GetParam() * deg;
  std::vector<Vec3> pos;
  std::vector<double> radii;
  synthetic_cone(alpha, 0.05, 1e-3, pos, radii);
  ReposeOptions o;
  o.pixel_size = 0.2e-3;
  const ReposeMeasurement m = measure_repose(pos, radii, o);
  std::printf("[measured] cone %.0f deg: left %.3f, right %.3f, mean %.3f, 3-D fit %.3f deg\n", GetParam(), m.left.angle / deg, m.right.angle / deg,
              m.mean_angle / deg, m.surface_angle / deg);
  EXPECT_NEAR(m.left.angle / deg, GetParam(), 0.5);
  EXPECT_NEAR(m.right.angle / deg, GetParam(), 0.5);
  EXPECT_NEAR(m.mean_angle / deg, GetParam(), 0.5);
  EXPECT_NEAR(m.surface_angle / deg, GetParam(), 0.5);
  EXPECT_GT(m.left.points, 50u);
  const auto png = std::filesystem::temp_directory_path() / fmt::format("flail_repose_{}.png", GetParam());
  write_repose_png(m, png);
  EXPECT_GT(std::filesystem::file_size(png), 100u);
  std::filesystem::remove(png);
}

INSTANTIATE_TEST_SUITE_P(Angles, SyntheticCone, ::testing::Values(20.0, 30.0, 40.0));

TEST(Repose, AsymmetricPileGivesEachFlankItsOwnAngle) {
  // Left flank 25 deg, right 35 deg: a wedge pile of spheres along y.
  std::vector<Vec3> pos;
  std::vector<double> radii;
  const double r = 1e-3, h = 0.03;
  for (double x = -h / std::tan(25 * deg); x <= h / std::tan(35 * deg); x += 0.5 * r) {
    const double top = x < 0 ? h + x * std::tan(25 * deg) : h - x * std::tan(35 * deg);
    for (double z = r; z <= top; z += r) {
      pos.emplace_back(x, 0, z);
      radii.push_back(r);
    }
  }
  ReposeOptions o;
  o.pixel_size = 0.1e-3;
  const ReposeMeasurement m = measure_repose(pos, radii, o);
  EXPECT_NEAR(m.left.angle / deg, 25.0, 0.5);
  EXPECT_NEAR(m.right.angle / deg, 35.0, 0.5);
  EXPECT_NEAR(m.mean_angle / deg, 30.0, 0.5);
}

TEST(Repose, RefusesEmptyInput) { EXPECT_THROW((void)measure_repose({}, {}, ReposeOptions{}), InputError); }

// Found by fuzz_repose (fuzz/corpus/repose/huge-pile-int-overflow): a pile 1e220 pixels wide
// overflowed the image's int width, and then the radial bins' count (undefined behaviour);
// both are refused before any cast, as are NaN positions.
TEST(Repose, HugePilesAndNanPositionsAreRefusedBeforeAnyCast) {
  const std::vector<Vec3> wide{Vec3(0, 0, 0.001), Vec3(1e200, 0, 0.001)};
  const std::vector<double> radii{0.001, 0.001};
  EXPECT_THROW((void)measure_repose(wide, radii, ReposeOptions{}), InputError);
  ReposeOptions o;
  o.radial_bin = 1e-300;
  const std::vector<Vec3> pile{Vec3(0, 0, 0.001), Vec3(0.002, 0, 0.001), Vec3(0.001, 0, 0.003)};
  EXPECT_THROW((void)measure_repose(pile, std::vector<double>(3, 0.001), o), InputError);
  const std::vector<Vec3> nan{Vec3(0, 0, 0.001), Vec3(std::nan(""), 0, 0.001)};
  EXPECT_THROW((void)measure_repose(nan, radii, ReposeOptions{}), InputError);
  // fuzz/corpus/repose/pile-covers-no-pixel: particles far smaller than a pixel left the image
  // empty, and the peak column -1 was read from the boundary (out of bounds).
  const std::vector<double> specks(3, 1e-7);
  EXPECT_THROW((void)measure_repose(pile, specks, ReposeOptions{}), InputError);
  // fuzz/corpus/repose/particle-far-below-floor: a pixel row 1e294 below the floor overflowed
  // an int; the rows are clamped first and the pile above is measured as before.
  std::vector<Vec3> sunk = pile;
  sunk.emplace_back(0.001, 0, -1e290);
  EXPECT_NO_THROW((void)measure_repose(sunk, std::vector<double>(4, 0.001), ReposeOptions{}));
  // fuzz/corpus/repose/pixel-1e303-nan-index: pixels 5e303 m wide and a floor 5e303 m below
  // made a pixel index NaN, cast to int (undefined behaviour; UBSan in the sanitize build).
  // Such an index now counts as outside the image: the call ends, measured or refused.
  ReposeOptions vast;
  vast.pixel_size = 5.4861283799416e+303;
  vast.floor = -5.486124089231093e+303;
  vast.lower_fraction = 5.251330204880492e-05;
  vast.upper_fraction = 0.8;
  vast.radial_bin = 0.0;
  const std::vector<Vec3> dust{Vec3(2.586182e-317, 0, 0), Vec3(0, 5.4483136502566885e+224, 7.20388e-318)};
  try {
    const auto m = measure_repose(dust, std::vector<double>{3.23786e-319, 3.379887191040578e-308}, vast);
    EXPECT_GE(m.height, 0.0);
  } catch (const InputError&) {}
}
