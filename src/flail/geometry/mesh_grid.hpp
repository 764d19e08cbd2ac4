#pragma once
// Spatial binning of a mesh's triangles in a uniform grid of cubic cells, so that a sphere
// finds the few triangles near it without looking at the tens of thousands of a drum.
//
// Each cell lists the triangles that pass through it. A triangle is split (recursively, at
// the midpoint of its longest edge) into pieces no longer than a cell, and each piece's
// bounding box, inflated by `margin` plus a rounding allowance, marks the cells it overlaps.
// Splitting keeps a large or slanted triangle (a plate, a long drum facet) from filling every
// cell of its bounding box: the number of entries grows with the surface area, not the box
// volume. Only occupied cells are stored (sorted keys + CSR lists), so a hollow drum costs
// memory for its surface only.
//
// Guarantee (tested against brute force): candidates(x, r) contains every triangle whose
// distance from x is at most r. The query collects the cells overlapped by the sphere's
// bounding box [x - r, x + r]; every point of the triangle within r of x lies in that box and
// in a cell its piece was binned in.
//
// Moving meshes: for a rigid motion it is cheaper to keep the grid in the body frame (build it
// once from the mesh at its reference pose) and query with the sphere centre mapped into the
// body frame, x_body = pose^-1 x; rebuild() is for meshes that deform or change.
#include <cstdint>
#include <span>
#include <vector>

#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

class TriangleGrid {
 public:
  TriangleGrid() = default;
  // cell_size (m), e.g. the DEM neighbour cell size; margin (m) inflates every triangle's
  // bounding box (0 is exact; a skin lets a grid stay valid while a mesh moves that far).
  TriangleGrid(const TriangleMesh& mesh, double cell_size, double margin = 0.0);

  // Bins the mesh's triangles again (same cell size and margin).
  void rebuild(const TriangleMesh& mesh);

  // Triangles that may lie within radius of centre: ascending, without duplicates. out is
  // cleared first (the caller owns and reuses it).
  void candidates(const Vec3& centre, double radius, std::vector<std::uint32_t>& out) const;
  std::vector<std::uint32_t> candidates(const Vec3& centre, double radius) const;

  double cell_size() const { return cell_size_; }
  double margin() const { return margin_; }
  std::size_t occupied_cell_count() const { return keys_.size(); }
  std::size_t entry_count() const { return entries_.size(); }  // (cell, triangle) pairs

 private:
  std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    return (static_cast<std::uint64_t>(ix) * static_cast<std::uint64_t>(dims_[1]) + static_cast<std::uint64_t>(iy)) *
        static_cast<std::uint64_t>(dims_[2]) +
        static_cast<std::uint64_t>(iz);
  }
  // Cell index range overlapped by [lower, upper], clamped to the grid; false if none.
  bool cell_range(const Vec3& lower, const Vec3& upper, std::array<std::int64_t, 3>& first, std::array<std::int64_t, 3>& last) const;

  double cell_size_ = 0.0;
  double margin_ = 0.0;
  double allowance_ = 0.0;  // rounding allowance added to every box, m
  Vec3 origin_ = Vec3::Zero();
  std::array<std::int64_t, 3> dims_{0, 0, 0};
  std::vector<std::uint64_t> keys_;  // occupied cells, ascending
  std::vector<std::uint32_t> starts_;  // keys_.size() + 1 offsets into entries_
  std::vector<std::uint32_t> entries_;  // triangle ids, ascending within a cell
};

}  // namespace flail::geometry
