#include "flail/geometry/mesh_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "flail/core/error.hpp"

namespace flail::geometry {

TriangleGrid::TriangleGrid(const TriangleMesh& mesh, double cell_size, double margin) : cell_size_(cell_size), margin_(margin) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw InputError(fmt::format("triangle grid: cell size must be positive, got {}", cell_size));
  }
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    throw InputError(fmt::format("triangle grid: margin must be >= 0, got {}", margin));
  }
  rebuild(mesh);
}

bool TriangleGrid::cell_range(const Vec3& lower, const Vec3& upper, std::array<std::int64_t, 3>& first, std::array<std::int64_t, 3>& last) const {
  for (int a = 0; a < 3; ++a) {
    const auto i = static_cast<std::size_t>(a);
    const double lo = std::floor((lower[a] - origin_[a]) / cell_size_);
    const double hi = std::floor((upper[a] - origin_[a]) / cell_size_);
    if (!(hi >= 0.0) || !(lo < static_cast<double>(dims_[i]))) return false;  // outside (or NaN)
    first[i] = lo < 0.0 ? 0 : static_cast<std::int64_t>(lo);
    last[i] = std::min(static_cast<std::int64_t>(hi), dims_[i] - 1);
  }
  return true;
}

void TriangleGrid::rebuild(const TriangleMesh& mesh) {
  if (!(cell_size_ > 0.0)) throw InputError("triangle grid: rebuild() before a cell size was set");
  keys_.clear();
  starts_.assign(1, 0);
  entries_.clear();
  dims_ = {0, 0, 0};
  const BoundingBox box = bounding_box(mesh);
  if (mesh.empty() || box.empty() || !box.lower.allFinite() || !box.upper.allFinite()) return;

  // Rounding allowance: a few ulps of the largest coordinate, so that the floor() of a point
  // computed differently in the query and in the binning cannot miss a cell.
  const double extent = std::max(box.lower.cwiseAbs().maxCoeff(), box.upper.cwiseAbs().maxCoeff());
  allowance_ = 1e-12 * std::max(extent, cell_size_);
  const double pad = margin_ + allowance_ + cell_size_;
  origin_ = box.lower - Vec3::Constant(pad);
  for (int a = 0; a < 3; ++a) {
    dims_[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(std::floor((box.upper[a] + pad - origin_[a]) / cell_size_)) + 1;
  }

  std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs;
  std::vector<std::uint64_t> cells_of_triangle;
  std::vector<std::array<Vec3, 3>> pieces;
  const double inflate = margin_ + allowance_;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    cells_of_triangle.clear();
    pieces.assign(1, {mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)});
    while (!pieces.empty()) {
      const std::array<Vec3, 3> p = pieces.back();
      pieces.pop_back();
      // Longest edge k: from corner k to corner k+1.
      int longest = 0;
      double longest_sq = -1.0;
      for (int k = 0; k < 3; ++k) {
        const double l = (p[static_cast<std::size_t>((k + 1) % 3)] - p[static_cast<std::size_t>(k)]).squaredNorm();
        if (l > longest_sq) {
          longest_sq = l;
          longest = k;
        }
      }
      if (longest_sq > cell_size_ * cell_size_) {
        const auto k0 = static_cast<std::size_t>(longest), k1 = static_cast<std::size_t>((longest + 1) % 3),
                   k2 = static_cast<std::size_t>((longest + 2) % 3);
        const Vec3 mid = 0.5 * (p[k0] + p[k1]);
        pieces.push_back({p[k0], mid, p[k2]});
        pieces.push_back({mid, p[k1], p[k2]});
        continue;
      }
      const Vec3 lower = p[0].cwiseMin(p[1]).cwiseMin(p[2]) - Vec3::Constant(inflate);
      const Vec3 upper = p[0].cwiseMax(p[1]).cwiseMax(p[2]) + Vec3::Constant(inflate);
      std::array<std::int64_t, 3> first{}, last{};
      if (!cell_range(lower, upper, first, last)) continue;
      for (std::int64_t ix = first[0]; ix <= last[0]; ++ix) {
        for (std::int64_t iy = first[1]; iy <= last[1]; ++iy) {
          for (std::int64_t iz = first[2]; iz <= last[2]; ++iz) cells_of_triangle.push_back(key(ix, iy, iz));
        }
      }
    }
    std::sort(cells_of_triangle.begin(), cells_of_triangle.end());
    cells_of_triangle.erase(std::unique(cells_of_triangle.begin(), cells_of_triangle.end()), cells_of_triangle.end());
    for (std::uint64_t k : cells_of_triangle) pairs.emplace_back(k, static_cast<std::uint32_t>(t));
  }
  std::sort(pairs.begin(), pairs.end());

  entries_.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (i == 0 || pairs[i].first != pairs[i - 1].first) {
      if (i > 0) starts_.push_back(static_cast<std::uint32_t>(entries_.size()));
      keys_.push_back(pairs[i].first);
    }
    entries_.push_back(pairs[i].second);
  }
  if (!pairs.empty()) starts_.push_back(static_cast<std::uint32_t>(entries_.size()));
}

void TriangleGrid::candidates(const Vec3& centre, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (keys_.empty()) return;
  const Vec3 reach = Vec3::Constant(radius + allowance_);
  std::array<std::int64_t, 3> first{}, last{};
  if (!cell_range(centre - reach, centre + reach, first, last)) return;
  for (std::int64_t ix = first[0]; ix <= last[0]; ++ix) {
    for (std::int64_t iy = first[1]; iy <= last[1]; ++iy) {
      // Keys of one (ix, iy) column are consecutive in iz: one search per column.
      const std::uint64_t k_first = key(ix, iy, first[2]);
      const std::uint64_t k_last = key(ix, iy, last[2]);
      auto it = std::lower_bound(keys_.begin(), keys_.end(), k_first);
      for (; it != keys_.end() && *it <= k_last; ++it) {
        const auto c = static_cast<std::size_t>(it - keys_.begin());
        out.insert(out.end(), entries_.begin() + starts_[c], entries_.begin() + starts_[c + 1]);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

std::vector<std::uint32_t> TriangleGrid::candidates(const Vec3& centre, double radius) const {
  std::vector<std::uint32_t> out;
  candidates(centre, radius, out);
  return out;
}

}  // namespace flail::geometry
