#include "flail/neighbour/neighbour_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <compare>
#include <limits>

#include <omp.h>

#include "flail/core/binary_stream.hpp"
#include "flail/core/parallel.hpp"

namespace flail {

namespace {

// Cell grid over the particles' bounding box. Cell coordinates are stored in the order
// (fast, middle, slab): `axis` maps them to x, y, z, with the slab axis the one of most cells.
struct Grid {
  Vec3 origin;
  Vec3 upper;  // the particles' bounding box is [origin, upper]
  double cell_size = 1.0;
  std::array<long, 3> dims{1, 1, 1};  // in (fast, middle, slab) order
  std::array<int, 3> axis{0, 1, 2};

  std::array<long, 3> coords(const Vec3& x) const {
    std::array<long, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const int a = axis[static_cast<std::size_t>(k)];
      const double t = std::floor((x[a] - origin[a]) / cell_size);
      c[static_cast<std::size_t>(k)] = std::clamp(static_cast<long>(t), 0L, dims[static_cast<std::size_t>(k)] - 1);
    }
    return c;
  }
  long linear(const std::array<long, 3>& c) const { return (c[2] * dims[1] + c[1]) * dims[0] + c[0]; }
  long count() const { return dims[0] * dims[1] * dims[2]; }
};

// Offsets of the 13 forward cells of the half stencil.
constexpr std::array<std::array<int, 3>, 13> forward_offsets() {
  std::array<std::array<int, 3>, 13> out{};
  int k = 0;
  for (int dz = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const bool forward = dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0);
        if (forward) out[k++] = {dx, dy, dz};
      }
  return out;
}

Grid make_grid(const ParticleStore& p, double skin) {
  Grid g;
  const std::size_t n = p.size();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  double max_radius = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
    max_radius = std::max(max_radius, p.radius[i]);
  }
  if (n == 0) {
    lo.setZero();
    hi.setZero();
  }
  g.origin = lo;
  g.upper = hi;
  g.cell_size = std::max(2.0 * max_radius + skin, std::numeric_limits<double>::min());
  // Keep the number of cells within a multiple of the particle count, so a few particles far
  // from the rest cannot make the grid huge: 2 per particle, or up to 64 per particle while
  // that stays below 2^20 cells (12 MB of cell arrays). Clustered particles in a large
  // space (plants in a threshing drum: a few thousand spheres per plant across a metre)
  // otherwise get cells many diameters wide, each holding whole spikelets.
  const double nd = static_cast<double>(n);
  const double max_cells = std::max({8.0, 2.0 * nd, std::min(1048576.0, 64.0 * nd)});
  std::array<long, 3> per_axis{};
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      per_axis[static_cast<std::size_t>(a)] = std::max(1L, static_cast<long>(std::floor((hi[a] - lo[a]) / g.cell_size)) + 1);
      cells *= static_cast<double>(per_axis[static_cast<std::size_t>(a)]);
    }
    if (cells <= max_cells) break;
    g.cell_size *= 1.25;
  }
  // Slabs along the axis with most cells (more slabs: better balance between threads).
  int slab = 0;
  for (int a = 1; a < 3; ++a) {
    if (per_axis[static_cast<std::size_t>(a)] > per_axis[static_cast<std::size_t>(slab)]) slab = a;
  }
  g.axis = {(slab + 1) % 3, (slab + 2) % 3, slab};
  for (std::size_t k = 0; k < 3; ++k) g.dims[k] = per_axis[static_cast<std::size_t>(g.axis[k])];
  return g;
}

}  // namespace

namespace {
// The two largest of some values (first >= second).
struct TopTwo {
  double first = 0.0, second = 0.0;
  void take(double v) {
    if (v > first) {
      second = first;
      first = v;
    } else if (v > second) {
      second = v;
    }
  }
  void take(const TopTwo& o) {
    take(o.first);
    take(o.second);
  }
};

// The bounding box of value(i), i < n, and the two largest squared norms of value(i) - centre,
// threaded for large sets.
struct Extent {
  TopTwo largest_sq;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -Vec3::Constant(std::numeric_limits<double>::infinity());
};
template <class Value>
Extent extent_of(std::size_t n, Value&& value, const Vec3& centre = Vec3::Zero()) {
  auto scan = [&](std::size_t begin, std::size_t end, Extent& e) {
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 d = value(i);
      e.largest_sq.take((d - centre).squaredNorm());
      e.lo = e.lo.cwiseMin(d);
      e.hi = e.hi.cwiseMax(d);
    }
  };
  const std::size_t threads = n < parallel_threshold ? 1 : static_cast<std::size_t>(omp_get_max_threads());
  std::vector<PerThread<Extent>> part(threads);
  if (threads == 1) {
    scan(0, n, part[0].value);
  } else {
#pragma omp parallel num_threads(static_cast <int>(threads))
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      scan(n * me / team, n * (me + 1) / team, part[me].value);
    }
  }
  Extent all;
  for (const auto& e : part) {
    all.largest_sq.take(e.value.largest_sq);
    all.lo = all.lo.cwiseMin(e.value.lo);
    all.hi = all.hi.cwiseMax(e.value.hi);
  }
  return all;
}
}  // namespace

Displacements displacement_extent(std::span<const Vec3> now, std::span<const Vec3> then) {
  if (now.empty()) return {};
  auto d = [&](std::size_t i) { return Vec3(now[i] - then[i]); };
  const Extent about_zero = extent_of(now.size(), d);
  const Vec3 u = 0.5 * (about_zero.lo + about_zero.hi);
  const Extent about_u = extent_of(now.size(), d, u);
  // Two particles' displacements differ by at most the sum of their distances from any
  // common vector, so by at most the sum of the two largest: from the box's centre, or from
  // zero, whichever is less.
  auto half_sum = [](const TopTwo& t) { return 0.5 * (std::sqrt(t.first) + std::sqrt(t.second)); };
  return {std::sqrt(about_zero.largest_sq.first), std::min(half_sum(about_u.largest_sq), half_sum(about_zero.largest_sq))};
}

Vec3 box_centre(std::span<const Vec3> values) {
  if (values.empty()) return Vec3::Zero();
  const Extent e = extent_of(values.size(), [&](std::size_t i) { return values[i]; });
  return 0.5 * (e.lo + e.hi);
}

Displacements NeighbourSearch::displacements(const ParticleStore& p) const { return displacement_extent(p.position, p.position_at_build); }

bool NeighbourSearch::needs_rebuild(const ParticleStore& p) const {
  if (rebuilds_ == 0 || list_.row_offset.size() != p.size() + 1) return true;
  return displacements(p).spread > 0.5 * settings_.skin;
}

namespace {

// The particles sorted by cell: a counting sort, stable, so the order is deterministic.
struct CellOrder {
  std::vector<Index> order;  // new slot -> old index
  std::vector<std::uint32_t> cell_start;  // cell c holds the new slots [cell_start[c], cell_start[c + 1])
};

CellOrder sort_by_cell(const ParticleStore& p, const Grid& grid) {
  const std::size_t n = p.size();
  const long cell_count = grid.count();
  std::vector<long> cell_of(n);
  parallel_for(n, [&](std::size_t i) { cell_of[i] = grid.linear(grid.coords(p.position[i])); });
  std::vector<std::uint32_t> count(static_cast<std::size_t>(cell_count) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[static_cast<std::size_t>(cell_of[i]) + 1];
  CellOrder out;
  out.cell_start.assign(count.size(), 0);
  for (std::size_t c = 1; c < count.size(); ++c) out.cell_start[c] = out.cell_start[c - 1] + count[c];
  out.order.resize(n);
  std::vector<std::uint32_t> fill(out.cell_start.begin(), out.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) out.order[fill[static_cast<std::size_t>(cell_of[i])]++] = static_cast<Index>(i);
  return out;
}

// The histories of the pairs in contact (non-zero history), re-indexed to the new order, so
// that the list can be refilled in place and a rebuild never holds two full lists. Collected
// in blocks of rows, one per thread (kept apart: joining them would hold the histories twice
// at the peak); the rolling histories (type C) beside them.
struct Carried {
  Index a, b;  // new indices of the old (i, j)
  Vec3 tangential;
};
struct CarriedHistories {
  std::vector<PerThread<std::vector<Carried>>> pairs;  // each block on its own cache lines
  std::vector<PerThread<std::vector<Vec3>>> rolling;
};

CarriedHistories carry_histories(NeighbourList& list, const std::vector<Index>& order, bool rolling_history, std::size_t blocks) {
  const std::size_t n = order.size();
  CarriedHistories carried{std::vector<PerThread<std::vector<Carried>>>(blocks), std::vector<PerThread<std::vector<Vec3>>>(blocks)};
  std::vector<Index> new_of_old(n);
  parallel_for(n, [&](std::size_t k) { new_of_old[order[k]] = static_cast<Index>(k); });
  if (list.row_offset.size() != n + 1) return carried;
  const bool rolling = rolling_history && !list.rolling_history.empty();
  // Pairs the contact pass has marked hold every non-zero history (a list read from a
  // checkpoint or filled by hand is marked from its histories first).
  if (list.history_set.size() != list.partner.size()) list.mark_histories();
  const std::uint8_t* marked = list.history_set.data();
  auto collect = [&](std::size_t block, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
        if (!marked[k]) continue;
        const bool has_rolling = rolling && list.rolling_history[k] != Vec3::Zero();
        if (list.tangential_history[k] == Vec3::Zero() && !has_rolling) continue;
        carried.pairs[block].value.push_back({new_of_old[i], new_of_old[list.partner[k]], list.tangential_history[k]});
        if (rolling) carried.rolling[block].value.push_back(list.rolling_history[k]);
      }
  };
  if (blocks == 1) {
    collect(0, 0, n);
  } else {
#pragma omp parallel num_threads(static_cast <int>(blocks))
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      collect(me, n * me / team, n * (me + 1) / team);
    }
  }
  return carried;
}

// The sorted particles' candidate pairs: the test of a pair, and the candidates of a particle
// in the 13 forward cells.
struct Candidates {
  const ParticleStore& p;
  const Grid& grid;
  const std::vector<std::uint32_t>& cell_start;
  double skin;
  const NeighbourSearch::Exclusion& exclude;

  // Within reach, not two members of one rigid body (they never collide: a half glume of 60
  // touching spheres would otherwise fill every row with partners never tested), not excluded.
  bool within(std::size_t i, std::size_t j) const {
    const std::int32_t* body = p.body.data();
    if (body[i] >= 0 && body[i] == body[j]) return false;
    const double reach = p.radius[i] + p.radius[j] + skin;
    if (!((p.position[i] - p.position[j]).squaredNorm() < reach * reach)) return false;
    return !exclude || !exclude(p.id[i], p.id[j]);
  }

  // The candidates of i as index ranges [a, b), ascending: the rest of its own cell, then the
  // 13 forward cells (forward_offsets()). Cells x - 1, x, x + 1 of one row are consecutive in
  // the particle order, so the stencil is at most five ranges: i's own cell and the next one,
  // the row above (dy = 1), and the three rows of the next layer (dz = 1).
  template <class Range>
  void for_each_range(std::size_t i, Range&& range) const {
    const long row_cells = grid.dims[0], layer_cells = grid.dims[0] * grid.dims[1];
    const auto c = grid.coords(p.position[i]);
    const long own = grid.linear(c);
    const long before = c[0] > 0 ? 1 : 0, after = c[0] + 1 < grid.dims[0] ? 1 : 0;  // cells x - 1, x + 1 exist
    auto row = [&](long centre) {  // cells centre - before .. centre + after
      range(cell_start[static_cast<std::size_t>(centre - before)], cell_start[static_cast<std::size_t>(centre + after + 1)]);
    };
    range(static_cast<std::uint32_t>(i) + 1, cell_start[static_cast<std::size_t>(own + after + 1)]);
    if (c[1] + 1 < grid.dims[1]) row(own + row_cells);
    if (c[2] + 1 < grid.dims[2]) {
      for (long dy = -1; dy <= 1; ++dy)
        if (c[1] + dy >= 0 && c[1] + dy < grid.dims[1]) row(own + layer_cells + dy * row_cells);
    }
  }
};

// (a) Similar sizes: the 13 forward cells of the grid, whose cells fit the largest pair. Each
// thread takes a contiguous block of particles and keeps its rows' partners; the blocks are
// then laid end to end (the same list for any thread count).
void rows_by_forward_cells(NeighbourList& list, const Candidates& cand, std::size_t threads) {
  const ParticleStore& p = cand.p;
  const std::size_t n = p.size();
  const double skin = cand.skin;
  constexpr auto offsets = forward_offsets();
  std::vector<PerThread<std::vector<Index>>> block_partners(threads);
  std::vector<std::size_t> block_start(threads + 1, n);
  // Spheres only (no rigid members, no exclusions): the distance test alone, on pointers held
  // in registers (a push_back may alias any vector's data, so the stores' base addresses
  // would be loaded again per candidate) and without a branch on its outcome (about one
  // candidate in six is kept, in no learnable order). The same partners in the same order.
  bool plain = !cand.exclude;
  for (std::size_t i = 0; i < n && plain; ++i) plain = p.body[i] < 0;
  std::uint32_t most_in_cell = 0;
  for (std::size_t c = 0; c + 1 < cand.cell_start.size(); ++c) most_in_cell = std::max(most_in_cell, cand.cell_start[c + 1] - cand.cell_start[c]);
  auto build_block = [&](std::size_t block, std::size_t begin, std::size_t end) {
    std::vector<Index>& out = block_partners[block].value;
    out.clear();
    out.reserve(8 * (end - begin));
    if (!plain) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::size_t before = out.size();
        cand.for_each_range(i, [&](std::uint32_t a, std::uint32_t b) {
          for (std::uint32_t j = a; j < b; ++j)
            if (cand.within(i, j)) out.push_back(j);
        });
        list.row_offset[i + 1] = static_cast<std::uint32_t>(out.size() - before);  // count, summed below
      }
      return;
    }
    std::vector<Index> kept(static_cast<std::size_t>(most_in_cell) * (offsets.size() + 1));
    const Vec3* __restrict x = p.position.data();
    const double* __restrict radius = p.radius.data();
    Index* __restrict buffer = kept.data();
    for (std::size_t i = begin; i < end; ++i) {
      const Vec3 xi = x[i];
      const double ri = radius[i];
      std::size_t m = 0;
      cand.for_each_range(i, [&](std::uint32_t a, std::uint32_t b) {
        for (std::uint32_t j = a; j < b; ++j) {
          const double reach = ri + radius[j] + skin;
          buffer[m] = j;
          m += (xi - x[j]).squaredNorm() < reach * reach ? 1 : 0;
        }
      });
      out.insert(out.end(), buffer, buffer + m);
      list.row_offset[i + 1] = static_cast<std::uint32_t>(m);  // count, summed below
    }
  };
  if (threads == 1) {
    block_start[0] = 0;
    build_block(0, 0, n);
  } else {
#pragma omp parallel num_threads(static_cast <int>(threads))
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      block_start[me] = n * me / team;
      build_block(me, n * me / team, n * (me + 1) / team);
    }
  }
  for (std::size_t i = 0; i < n; ++i) list.row_offset[i + 1] += list.row_offset[i];
  const std::size_t pairs = list.row_offset[n];
  if (threads == 1) {
    list.partner.swap(block_partners[0].value);
  } else {
    list.partner.resize(pairs);
    for (std::size_t b = 0; b < threads; ++b) {
      const std::vector<Index>& part = block_partners[b].value;
      if (part.empty()) continue;
      std::copy(part.begin(), part.end(), list.partner.begin() + list.row_offset[block_start[b]]);
    }
  }
}

// The finer, sparse grid of the small spheres (radius up to the median) of (b): cells
// 2 r_median + skin wide, only the occupied ones, by key, with an open-addressing table from
// a cell's key to its place (a lookup instead of a binary search per neighbouring cell).
// Within a cell the spheres are grouped by rigid body, and each knows where its body's run
// ends (`run_end`): a full-fidelity half glume puts dozens of its own 0.22 mm members in each
// cell it crosses, and their pairs, never listed, are skipped a run at a time instead of
// tested one by one. The order in which pairs are found changes, not the rows: they are
// sorted.
struct FineCells {
  struct Small {
    std::uint64_t key;  // cell
    std::int32_t body;  // rigid body, or -1
    Index particle;
    auto operator<=>(const Small&) const = default;
  };
  Vec3 origin;
  double size = 1.0;  // m, a cell's edge
  double inv_size = 1.0;
  std::array<std::uint64_t, 3> dims{};
  std::vector<Small> small;  // sorted: by cell, then body, then particle
  // small[s]'s run: small[s .. run_end[s]) are members of its body in its cell (s + 1 for a
  // sphere of no body).
  std::vector<std::uint32_t> run_end;
  std::vector<std::uint64_t> key;  // occupied cells, ascending
  std::vector<std::uint32_t> first;  // cell c holds small[first[c]] .. small[first[c + 1] - 1]
  std::vector<std::uint32_t> table;  // slot -> cell + 1 (0: empty); a power of two long
  static constexpr std::uint32_t none = ~0U;

  std::uint64_t key_of(const std::array<std::uint64_t, 3>& c) const { return (c[2] * dims[1] + c[1]) * dims[0] + c[0]; }
  std::size_t slot_of(std::uint64_t k) const { return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ULL) >> 32) & (table.size() - 1); }
  // The occupied cell of key k, or `none`.
  std::uint32_t find(std::uint64_t k) const {
    for (std::size_t s = slot_of(k);; s = (s + 1) & (table.size() - 1)) {
      const std::uint32_t c = table[s];
      if (c == 0) return none;
      if (key[c - 1] == k) return c - 1;
    }
  }
  // The cell coordinate of x along axis a, clamped to the grid (as the small spheres' own).
  std::uint64_t coord(double x, int a) const {
    const double t = std::floor((x - origin[a]) * inv_size);
    return std::min(static_cast<std::uint64_t>(std::max(t, 0.0)), dims[static_cast<std::size_t>(a)] - 1);
  }
  // The squared distance from x (along axis a) to cell c's slab [origin + c size, origin + (c + 1) size].
  double gap_sq(double x, std::uint64_t c, int a) const {
    const double lo = origin[a] + static_cast<double>(c) * size;
    const double d = std::max({0.0, lo - x, x - (lo + size)});
    return d * d;
  }
};

FineCells fine_cells(const ParticleStore& p, const Grid& grid, double median_radius, double fine_cell, std::vector<Index>& large) {
  FineCells f;
  const std::size_t n = p.size();
  f.origin = grid.origin;
  f.size = fine_cell;
  f.inv_size = 1.0 / fine_cell;
  for (int a = 0; a < 3; ++a)
    f.dims[static_cast<std::size_t>(a)] = static_cast<std::uint64_t>(std::floor((grid.upper[a] - grid.origin[a]) * f.inv_size)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.radius[i] <= median_radius)
      f.small.push_back(
          {f.key_of({f.coord(p.position[i][0], 0), f.coord(p.position[i][1], 1), f.coord(p.position[i][2], 2)}), p.body[i], static_cast<Index>(i)});
    else
      large.push_back(static_cast<Index>(i));
  }
  std::sort(f.small.begin(), f.small.end());
  f.run_end.resize(f.small.size());
  for (std::size_t k = f.small.size(); k-- > 0;) {
    const FineCells::Small& s = f.small[k];
    const bool run_goes_on = s.body >= 0 && k + 1 < f.small.size() && f.small[k + 1].key == s.key && f.small[k + 1].body == s.body;
    f.run_end[k] = run_goes_on ? f.run_end[k + 1] : static_cast<std::uint32_t>(k + 1);
  }
  for (std::size_t k = 0; k < f.small.size(); ++k) {
    if (k == 0 || f.small[k].key != f.small[k - 1].key) {
      f.key.push_back(f.small[k].key);
      f.first.push_back(static_cast<std::uint32_t>(k));
    }
  }
  f.first.push_back(static_cast<std::uint32_t>(f.small.size()));
  std::size_t slots = 16;
  while (slots < 2 * f.key.size()) slots *= 2;
  f.table.assign(slots, 0);
  for (std::size_t c = 0; c < f.key.size(); ++c) {
    std::size_t s = f.slot_of(f.key[c]);
    while (f.table[s] != 0) s = (s + 1) & (slots - 1);
    f.table[s] = static_cast<std::uint32_t>(c + 1);
  }
  return f;
}

// The pairs of two small spheres of the fine cells [c_begin, c_end): each cell with itself
// and its 13 forward cells, so each pair is found once. Members of one body are passed over a
// run at a time: in its own cell a sphere meets only the runs after its own.
void small_pairs(const Candidates& cand, const FineCells& f, std::size_t c_begin, std::size_t c_end, std::vector<std::pair<Index, Index>>& out) {
  constexpr auto offsets = forward_offsets();
  for (std::size_t c = c_begin; c < c_end; ++c) {
    const std::uint64_t key = f.key[c];
    const std::array<std::uint64_t, 3> cc{key % f.dims[0], (key / f.dims[0]) % f.dims[1], key / (f.dims[0] * f.dims[1])};
    for (std::uint32_t a = f.first[c]; a < f.first[c + 1]; ++a)
      for (std::uint32_t b = f.run_end[a]; b < f.first[c + 1]; ++b) {
        const Index i = f.small[a].particle, j = f.small[b].particle;
        if (cand.within(i, j)) out.emplace_back(std::min(i, j), std::max(i, j));
      }
    for (const auto& o : offsets) {
      std::array<std::uint64_t, 3> nc{};
      bool inside = true;
      for (std::size_t k = 0; k < 3; ++k) {
        const long v = static_cast<long>(cc[k]) + o[k];
        inside = inside && v >= 0 && static_cast<std::uint64_t>(v) < f.dims[k];
        nc[k] = static_cast<std::uint64_t>(std::max(v, 0L));
      }
      if (!inside) continue;
      const std::uint32_t d = f.find(f.key_of(nc));
      if (d == FineCells::none) continue;
      for (std::uint32_t a = f.first[c]; a < f.first[c + 1]; ++a) {
        const std::int32_t body = f.small[a].body;
        for (std::uint32_t b = f.first[d]; b < f.first[d + 1];) {
          if (body >= 0 && f.small[b].body == body) {  // a's own body: its whole run
            b = f.run_end[b];
            continue;
          }
          const Index i = f.small[a].particle, j = f.small[b].particle;
          if (cand.within(i, j)) out.emplace_back(std::min(i, j), std::max(i, j));
          ++b;
        }
      }
    }
  }
}

// The pairs of the large spheres large[l_begin, l_end) (ascending indices, so also in the
// order of the grid's cells): with the small spheres through the fine cells within the reach
// of a large sphere and a small one, r_i + r_median + skin (a box of fine cells, not the 27
// grid cells, most of whose small spheres are out of reach); with the other large spheres
// through the 27 grid cells, each pair kept by the lower index.
void large_pairs(const Candidates& cand, const FineCells& f, const std::vector<Index>& large, double median_radius, std::size_t l_begin,
                 std::size_t l_end, std::vector<std::pair<Index, Index>>& out) {
  const Grid& grid = cand.grid;
  const ParticleStore& p = cand.p;
  for (std::size_t l = l_begin; l < l_end; ++l) {
    const Index i = large[l];
    const Vec3& xi = p.position[i];
    // Small partners: within r_i + r_j + skin <= r_i + r_median + skin of x_i along each axis
    // (widened by a relative 1e-9 against rounding at a cell's face).
    const double reach = (p.radius[i] + median_radius + cand.skin) * (1.0 + 1e-9);
    std::array<std::uint64_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[static_cast<std::size_t>(a)] = f.coord(xi[a] - reach, a);
      hi[static_cast<std::size_t>(a)] = f.coord(xi[a] + reach, a);
    }
    // Only the cells of the box that come within that reach of x_i (about half of them):
    // the cell holding a partner is no farther from x_i than the partner is.
    const double reach_sq = reach * reach;
    for (std::uint64_t z = lo[2]; z <= hi[2]; ++z) {
      const double gz = f.gap_sq(xi[2], z, 2);
      for (std::uint64_t y = lo[1]; y <= hi[1]; ++y) {
        const double gyz = gz + f.gap_sq(xi[1], y, 1);
        if (gyz > reach_sq) continue;
        for (std::uint64_t x = lo[0]; x <= hi[0]; ++x) {
          if (gyz + f.gap_sq(xi[0], x, 0) > reach_sq) continue;
          const std::uint32_t c = f.find(f.key_of({x, y, z}));
          if (c == FineCells::none) continue;
          for (std::uint32_t s = f.first[c]; s < f.first[c + 1]; ++s) {
            const Index j = f.small[s].particle;
            if (cand.within(i, j)) out.emplace_back(std::min(i, j), std::max(i, j));
          }
        }
      }
    }
    // Large partners with a higher index in the 27 grid cells.
    const auto c = grid.coords(xi);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const std::array<long, 3> nc{c[0] + dx, c[1] + dy, c[2] + dz};
          if (nc[0] < 0 || nc[1] < 0 || nc[2] < 0 || nc[0] >= grid.dims[0] || nc[1] >= grid.dims[1] || nc[2] >= grid.dims[2]) continue;
          const auto cell = static_cast<std::size_t>(grid.linear(nc));
          const Index first = std::max(cand.cell_start[cell], i + 1), last = cand.cell_start[cell + 1];
          if (first >= last) continue;
          for (auto it = std::lower_bound(large.begin(), large.end(), first); it != large.end() && *it < last; ++it)
            if (cand.within(i, *it)) out.emplace_back(i, *it);
        }
  }
}

// (b) Mixed sizes (a plant: 0.5 mm glume spheres beside 2.5 mm stem spheres): cells sized for
// the largest pair hold dozens of small spheres each. Spheres up to the median radius
// ("small") meet each other through a finer, sparse grid (FineCells); a larger sphere meets the
// small ones through the fine cells within its reach and the other large ones through the 27
// grid cells around it. The pairs are then sorted into rows.
void rows_by_size_classes(NeighbourList& list, const Candidates& cand, double median_radius, double fine_cell, std::size_t threads) {
  const std::size_t n = cand.p.size();
  std::vector<Index> large;
  const FineCells f = fine_cells(cand.p, cand.grid, median_radius, fine_cell, large);
  const std::size_t cells = f.key.size();
  std::vector<PerThread<std::vector<std::pair<Index, Index>>>> found(threads);
  if (threads == 1) {
    small_pairs(cand, f, 0, cells, found[0].value);
    large_pairs(cand, f, large, median_radius, 0, large.size(), found[0].value);
  } else {
#pragma omp parallel num_threads(static_cast <int>(threads))
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      small_pairs(cand, f, cells * me / team, cells * (me + 1) / team, found[me].value);
      large_pairs(cand, f, large, median_radius, large.size() * me / team, large.size() * (me + 1) / team, found[me].value);
    }
  }
  // Rows: counted, filled, each sorted (ascending partners, whatever found them first).
  for (const auto& part : found)
    for (const auto& [i, j] : part.value) ++list.row_offset[i + 1];
  for (std::size_t i = 0; i < n; ++i) list.row_offset[i + 1] += list.row_offset[i];
  list.partner.resize(list.row_offset[n]);
  {
    std::vector<std::uint32_t> fill(list.row_offset.begin(), list.row_offset.end() - 1);
    for (const auto& part : found)
      for (const auto& [i, j] : part.value) list.partner[fill[i]++] = j;
  }
  found.clear();
  parallel_for(n, [&](std::size_t i) { std::sort(list.partner.begin() + list.row_offset[i], list.partner.begin() + list.row_offset[i + 1]); });
}

// The histories zeroed in parallel (their capacity is reused; resize fills only growth), then
// the carried ones back into the rows; a pair stored as (j, i) now has the opposite sign.
void restore_histories(NeighbourList& list, const CarriedHistories& carried, bool rolling_history) {
  const std::size_t pairs = list.row_offset.back();
  list.tangential_history.resize(pairs);
  if (rolling_history) list.rolling_history.resize(pairs);
  list.history_set.resize(pairs);
  parallel_for(pairs, [&](std::size_t k) {
    list.tangential_history[k].setZero();
    if (rolling_history) list.rolling_history[k].setZero();
    list.history_set[k] = 0;
  });
  auto find = [&](Index i, Index j) -> std::ptrdiff_t {
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
      if (list.partner[k] == j) return static_cast<std::ptrdiff_t>(k);
    }
    return -1;
  };
  for (std::size_t block = 0; block < carried.pairs.size(); ++block) {
    const std::vector<Carried>& part = carried.pairs[block].value;
    const std::vector<Vec3>& part_rolling = carried.rolling[block].value;
    parallel_for(part.size(), [&](std::size_t q) {  // each carried pair has its own slot
      const Carried& c = part[q];
      double sign = 1.0;
      std::ptrdiff_t k = find(c.a, c.b);
      if (k < 0) {
        k = find(c.b, c.a);
        sign = -1.0;
      }
      if (k < 0) return;  // moved apart beyond the list range: contact over
      list.tangential_history[static_cast<std::size_t>(k)] = sign * c.tangential;
      list.history_set[static_cast<std::size_t>(k)] = 1;
      if (rolling_history) list.rolling_history[static_cast<std::size_t>(k)] = q < part_rolling.size() ? Vec3(sign * part_rolling[q]) : Vec3::Zero();
    });
  }
}

double median_of(std::span<const double> values) {
  if (values.empty()) return 0.0;
  std::vector<double> v(values.begin(), values.end());
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

// Sort by cell, carry the contact histories over, fill the rows (every partner j > i within
// reach, ascending: the particles are sorted by cell and a pair within reach lies in one cell
// or two neighbouring ones, so "j in a forward cell, or in i's own cell after i" is exactly
// "j > i"; two ways to find them, the same rows), put the histories back, mark the slabs.
std::vector<Index> NeighbourSearch::rebuild(ParticleStore& p, const Exclusion& exclude) {
  const std::size_t n = p.size();
  const double skin = settings_.skin;
  const Grid grid = make_grid(p, skin);
  CellOrder sorted = sort_by_cell(p, grid);
  const std::size_t threads = n < parallel_threshold ? 1 : static_cast<std::size_t>(omp_get_max_threads());
  const CarriedHistories carried = carry_histories(list_, sorted.order, settings_.rolling_history, threads);
  p.permute(sorted.order);  // the list's arrays are refilled below in place (their capacity reused)

  const Candidates candidates{p, grid, sorted.cell_start, skin, exclude};
  list_.row_offset.assign(n + 1, 0);
  const double median_radius = median_of(p.radius);
  const double fine_cell = 2.0 * median_radius + skin;
  if (n < 64 || !(fine_cell < 0.7 * grid.cell_size))
    rows_by_forward_cells(list_, candidates, threads);
  else
    rows_by_size_classes(list_, candidates, median_radius, fine_cell, threads);
  restore_histories(list_, carried, settings_.rolling_history);

  // Slabs: cells are numbered slab-major, so each slab is a contiguous range of particles.
  const std::size_t cells_per_slab = static_cast<std::size_t>(grid.dims[0] * grid.dims[1]);
  list_.slab_start.resize(static_cast<std::size_t>(grid.dims[2]) + 1);
  for (std::size_t slab = 0; slab <= static_cast<std::size_t>(grid.dims[2]); ++slab)
    list_.slab_start[slab] = sorted.cell_start[slab * cells_per_slab];

  parallel_for(n, [&](std::size_t i) { p.position_at_build[i] = p.position[i]; });
  ++rebuilds_;
  return std::move(sorted.order);
}

bool NeighbourSearch::insert_pairs(std::vector<std::pair<Index, Index>> pairs) {
  const std::size_t n = list_.row_offset.empty() ? 0 : list_.row_offset.size() - 1;
  for (auto& [a, b] : pairs)
    if (a > b) std::swap(a, b);
  if (std::any_of(pairs.begin(), pairs.end(), [&](const auto& q) { return q.second >= n; })) return false;
  std::erase_if(pairs, [&](const auto& q) { return q.first == q.second; });
  if (std::any_of(pairs.begin(), pairs.end(),
                  [&](const auto& q) { return slab_of(list_.slab_start, q.second) > slab_of(list_.slab_start, q.first) + 1; }))
    return false;
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  if (pairs.empty()) return true;
  const bool rolling = !list_.rolling_history.empty();
  if (list_.history_set.size() != list_.partner.size()) list_.mark_histories();
  // Where each new pair goes in the old arrays (its row is sorted by partner); pairs listed
  // already are dropped. `at` ascends with the pairs.
  struct At {
    std::uint32_t position;  // in the old arrays
    Index row, partner;
  };
  std::vector<At> at;
  at.reserve(pairs.size());
  for (const auto& [a, b] : pairs) {
    const auto first = list_.partner.begin() + list_.row_offset[a], last = list_.partner.begin() + list_.row_offset[a + 1];
    const auto place = std::lower_bound(first, last, b);
    if (place != last && *place == b) continue;  // listed already
    at.push_back({static_cast<std::uint32_t>(place - list_.partner.begin()), a, b});
  }
  if (at.empty()) return true;
  // In place, from the back: the old elements from the q-th new pair's position on move up by
  // q + 1 (chunk copies: the list can hold tens of millions of pairs, and a few bonds break
  // per step). Capacity grows by a slack so that the next few insertions before a rebuild
  // need no new allocation.
  const std::size_t old_size = list_.partner.size(), count = at.size(), size = old_size + count;
  auto grow = [&](auto& v) {
    if (v.capacity() < size) v.reserve(size + std::max<std::size_t>(count, old_size / 64));
    v.resize(size);
  };
  grow(list_.partner);
  grow(list_.tangential_history);
  grow(list_.history_set);
  if (rolling) grow(list_.rolling_history);
  std::size_t end = old_size;
  for (std::size_t q = count; q-- > 0;) {
    const std::size_t from = at[q].position;
    auto shift = [&](auto& v) { std::move_backward(v.begin() + from, v.begin() + end, v.begin() + end + q + 1); };
    shift(list_.partner);
    shift(list_.tangential_history);
    shift(list_.history_set);
    if (rolling) shift(list_.rolling_history);
    list_.partner[from + q] = at[q].partner;
    list_.tangential_history[from + q] = Vec3::Zero();
    list_.history_set[from + q] = 0;
    if (rolling) list_.rolling_history[from + q] = Vec3::Zero();
    end = from;
  }
  // Row i's end moves up by the new pairs in rows up to i (`at` ascends by row).
  std::size_t q = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (q < count && at[q].row == i) ++q;
    list_.row_offset[i + 1] += static_cast<std::uint32_t>(q);
  }
  return true;
}

void NeighbourList::mark_histories() {
  history_set.assign(partner.size(), 0);
  for (std::size_t k = 0; k < partner.size(); ++k) {
    const bool rolling = k < rolling_history.size() && rolling_history[k] != Vec3::Zero();
    history_set[k] = (k < tangential_history.size() && tangential_history[k] != Vec3::Zero()) || rolling ? 1 : 0;
  }
}

std::size_t NeighbourList::bytes() const {
  return row_offset.capacity() * sizeof(std::uint32_t) + partner.capacity() * sizeof(Index) + tangential_history.capacity() * sizeof(Vec3) +
      rolling_history.capacity() * sizeof(Vec3) + history_set.capacity() + slab_start.capacity() * sizeof(std::uint32_t);
}

std::vector<std::pair<ParticleId, ParticleId>> brute_force_pairs(const ParticleStore& p, double skin) {
  std::vector<std::pair<ParticleId, ParticleId>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.body[i] >= 0 && p.body[i] == p.body[j]) continue;
      const double reach = p.radius[i] + p.radius[j] + skin;
      if ((p.position[i] - p.position[j]).squaredNorm() < reach * reach) {
        out.emplace_back(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
      }
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<ParticleId, ParticleId>> list_pairs(const ParticleStore& p, const NeighbourList& list) {
  std::vector<std::pair<ParticleId, ParticleId>> out;
  for (std::size_t i = 0; i + 1 < list.row_offset.size(); ++i)
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
      const ParticleId a = p.id[i], b = p.id[list.partner[k]];
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace flail
