#pragma once
// Angle of repose from particle positions, measured the way the bench does it
// (docs/calibration.md §4): the pile is projected onto a vertical plane (the x-z plane,
// viewed along y), the side view is binarised into an image, the upper boundary is
// extracted column by column, and a straight line is fitted by least squares to each flank
// between two fractions of the pile height. A second estimate fits the highest particles
// of radial bins in 3-D (all directions round the pile axis), so users see both.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "flail/core/types.hpp"

namespace flail::calib {

struct ReposeOptions {
  double pixel_size = 0.5e-3;  // m, image pixel edge
  double floor = 0.0;  // m, floor height (heights are measured from it)
  double lower_fraction = 0.2;  // flank points between these fractions of the pile height
  double upper_fraction = 0.8;
  int sectors = 36;  // 3-D fit: azimuthal sectors round the pile axis
  double radial_bin = 0.0;  // m, 3-D fit: radial bin width (0: twice the mean radius)
};

// Side view, row 0 at the floor; 1 = occupied.
struct BinaryImage {
  int width = 0, height = 0;
  double x0 = 0.0, z0 = 0.0, pixel = 0.0;  // m: lower-left corner, pixel edge
  std::vector<std::uint8_t> pixels;  // row-major, row 0 at the bottom
  std::uint8_t at(int col, int row) const { return pixels[static_cast<std::size_t>(row) * width + col]; }
  double column_x(int col) const { return x0 + (col + 0.5) * pixel; }
  double row_z(int row) const { return z0 + (row + 0.5) * pixel; }
};

struct FlankFit {
  double angle = 0.0;  // rad, of the fitted line to the horizontal (>= 0 on a normal pile)
  double slope = 0.0;  // dz/dx of the line (m/m)
  double intercept = 0.0;  // z at x = 0 (m)
  double x_from = 0.0, x_to = 0.0;  // m, extent of the points fitted
  std::size_t points = 0;
  bool valid() const { return points >= 3; }
};

struct ReposeMeasurement {
  BinaryImage image;
  std::vector<int> boundary;  // per column: row of the topmost occupied pixel, -1 if none
  double height = 0.0;  // m, pile height above the floor (top of the boundary)
  double peak_x = 0.0;  // m
  FlankFit left, right;  // flanks of the side view (left: x below the peak)
  double mean_angle = 0.0;  // rad, mean of the two flanks
  double surface_angle = 0.0;  // rad, 3-D fit of the bin tops against the distance to the axis
  std::size_t surface_points = 0;
};

// Throws InputError when there are no particles; a flank with fewer than 3 points to fit is
// not valid (angle NaN in the mean; mean NaN when neither is).
ReposeMeasurement measure_repose(std::span<const Vec3> positions, std::span<const double> radii, const ReposeOptions& options);

// The binary side view as a PNG (pile black on white, column boundary grey, fitted flank
// lines red), one pixel per image pixel.
void write_repose_png(const ReposeMeasurement& m, const std::filesystem::path& file);

}  // namespace flail::calib
