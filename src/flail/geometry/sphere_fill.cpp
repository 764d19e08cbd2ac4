#include "flail/geometry/sphere_fill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include "flail/geometry/triangle_contact.hpp"

namespace flail::geometry {

namespace {

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Tie rule for a point exactly on a projected edge u -> v: the edge owns it when it points
// "up" (dy > 0, or dy = 0 and dx > 0). The two triangles of a shared edge traverse it in
// opposite directions, so exactly one of them owns the point.
bool owns_edge(double dx, double dy) { return dy > 0.0 || (dy == 0.0 && dx > 0.0); }

// Uniform grid over the centres of a sphere set, for nearest-centre and range queries.
class CentreGrid {
 public:
  CentreGrid(const std::vector<Vec3>& centres, double cell) : centres_(&centres) {
    for (const Vec3& c : centres) box_.extend(c);
    if (centres.empty()) box_.extend(Vec3::Zero());
    const Vec3 size = box_.size();
    // At most ~8 cells per centre, at least one.
    const double min_cell = std::cbrt(std::max(size.prod(), 1e-300) / (8.0 * static_cast<double>(std::max<std::size_t>(centres.size(), 1))));
    cell_ = std::max({cell, min_cell, 1e-12});
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::floor(size[k] / cell_)) + 1);
    const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    start_.assign(cells + 1, 0);
    for (const Vec3& c : centres) ++start_[flat(coords(c)) + 1];
    for (std::size_t i = 0; i < cells; ++i) start_[i + 1] += start_[i];
    items_.resize(centres.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < centres.size(); ++i) items_[fill[flat(coords(centres[i]))]++] = static_cast<std::uint32_t>(i);
  }

  // Index of the nearest centre and its squared distance (ties: lower index).
  std::pair<std::size_t, double> nearest(const Vec3& p) const {
    const auto c = coords(p);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    const int max_ring = std::max({n_[0], n_[1], n_[2]});
    for (int ring = 0; ring <= max_ring; ++ring) {
      for (int i = c[0] - ring; i <= c[0] + ring; ++i) {
        if (i < 0 || i >= n_[0]) continue;
        for (int j = c[1] - ring; j <= c[1] + ring; ++j) {
          if (j < 0 || j >= n_[1]) continue;
          for (int k = c[2] - ring; k <= c[2] + ring; ++k) {
            if (k < 0 || k >= n_[2]) continue;
            if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != ring) continue;
            const std::size_t f = flat({i, j, k});
            for (std::uint32_t q = start_[f]; q < start_[f + 1]; ++q) {
              const std::uint32_t idx = items_[q];
              const double d = ((*centres_)[idx] - p).squaredNorm();
              if (d < best_d || (d == best_d && idx < best)) best_d = d, best = idx;
            }
          }
        }
      }
      const double reach = ring * cell_;
      if (best_d <= reach * reach) break;
    }
    return {best, best_d};
  }

  // Calls f(index) for every centre in the cells overlapping the cube of half-width `reach`.
  template <class F>
  void for_each_near(const Vec3& p, double reach, F&& f) const {
    const auto lo = coords(p - Vec3::Constant(reach)), hi = coords(p + Vec3::Constant(reach));
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k) {
          const std::size_t c = flat({i, j, k});
          for (std::uint32_t q = start_[c]; q < start_[c + 1]; ++q) f(items_[q]);
        }
  }

 private:
  std::array<int, 3> coords(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>(std::floor((p[k] - box_.lower[k]) / cell_)), 0, n_[k] - 1);
    return c;
  }
  std::size_t flat(const std::array<int, 3>& c) const { return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0]; }
  const std::vector<Vec3>* centres_;
  BoundingBox box_;
  double cell_ = 1.0;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint32_t> start_, items_;
};

// Area-uniform random points on the mesh (triangle by cumulative area, then uniform in it).
std::vector<Vec3> surface_samples(const TriangleMesh& mesh, std::size_t n, std::uint64_t seed, std::vector<std::uint32_t>* triangles = nullptr) {
  std::vector<double> cumulative(mesh.triangle_count());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) cumulative[t] = (total += mesh.area(t));
  Rng rng(seed);
  std::vector<Vec3> out;
  out.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double pick = rng.uniform() * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()), mesh.triangle_count() - 1);
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const Vec3& a = mesh.corner(t, 0);
    out.push_back(a + u * (mesh.corner(t, 1) - a) + v * (mesh.corner(t, 2) - a));
    if (triangles) triangles->push_back(static_cast<std::uint32_t>(t));
  }
  return out;
}

double total_area(const TriangleMesh& mesh) {
  double a = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) a += mesh.area(t);
  return a;
}

// Farthest-point sampling of `count` points of `cloud`, starting at the point nearest to the
// cloud's mean (deterministic; ties: lower index).
std::vector<Vec3> farthest_points(const std::vector<Vec3>& cloud, std::size_t count) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : cloud) mean += p;
  mean /= static_cast<double>(cloud.size());
  std::size_t first = 0;
  double first_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const double d = (cloud[i] - mean).squaredNorm();
    if (d < first_d) first_d = d, first = i;
  }
  std::vector<Vec3> out{cloud[first]};
  std::vector<double> distance(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) distance[i] = (cloud[i] - cloud[first]).squaredNorm();
  while (out.size() < count) {
    const std::size_t next = static_cast<std::size_t>(std::max_element(distance.begin(), distance.end()) - distance.begin());
    out.push_back(cloud[next]);
    for (std::size_t i = 0; i < cloud.size(); ++i) distance[i] = std::min(distance[i], (cloud[i] - cloud[next]).squaredNorm());
  }
  return out;
}

// Lloyd iterations of `centres` over the point cloud; each centre moves to its cluster's mean
// or, with snap, to the cluster's point nearest that mean (it then stays on the cloud).
void lloyd(std::vector<Vec3>& centres, const std::vector<Vec3>& cloud, double cell, int iterations, bool snap,
           std::vector<std::size_t>* snapped = nullptr) {
  const std::size_t n = centres.size();
  std::vector<std::size_t> owner(cloud.size());
  std::vector<Vec3> sum(n);
  std::vector<std::size_t> members(n);
  std::vector<double> snap_d(n);
  std::vector<std::size_t> snap_i(n);
  for (int it = 0; it < iterations; ++it) {
    const CentreGrid grid(centres, cell);
    std::fill(sum.begin(), sum.end(), Vec3::Zero());
    std::fill(members.begin(), members.end(), 0);
    for (std::size_t s = 0; s < cloud.size(); ++s) {
      owner[s] = grid.nearest(cloud[s]).first;
      sum[owner[s]] += cloud[s];
      ++members[owner[s]];
    }
    std::vector<Vec3> mean(n);
    for (std::size_t c = 0; c < n; ++c) mean[c] = members[c] > 0 ? Vec3(sum[c] / static_cast<double>(members[c])) : centres[c];
    if (snap) {
      std::fill(snap_d.begin(), snap_d.end(), std::numeric_limits<double>::infinity());
      for (std::size_t s = 0; s < cloud.size(); ++s) {
        const double d = (cloud[s] - mean[owner[s]]).squaredNorm();
        if (d < snap_d[owner[s]]) snap_d[owner[s]] = d, snap_i[owner[s]] = s;
      }
      for (std::size_t c = 0; c < n; ++c)
        if (members[c] > 0) mean[c] = cloud[snap_i[c]];
      if (snapped) {
        if (it == 0) snapped->assign(n, 0);
        for (std::size_t c = 0; c < n; ++c)
          if (members[c] > 0) (*snapped)[c] = snap_i[c];
      }
    }
    centres = mean;
  }
}

// Closest point of the surface to q near triangle `home`: searched over the triangles around
// home's corners, moving home until it is the closest one (a local walk over the surface).
Vec3 project_near(const TriangleMesh& mesh, const Vec3& q, std::uint32_t& home) {
  Vec3 best_point = q;
  for (int walk = 0; walk < 8; ++walk) {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t best_t = home;
    for (int k = 0; k < 3; ++k)
      for (const std::uint32_t t : mesh.triangles_at_vertex(mesh.triangle(home)[static_cast<std::size_t>(k)])) {
        const Vec3 c = closest_point_on_triangle(q, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)).point;
        const double d = (c - q).squaredNorm();
        if (d < best || (d == best && t < best_t)) best = d, best_t = t, best_point = c;
      }
    if (best_t == home) break;
    home = best_t;
  }
  return best_point;
}

// Pairwise repulsion towards spacing `target` (Jacobi sweeps in a fixed order), each centre
// projected back onto the surface; a move that would leave a half-space is not made.
void relax_on_surface(const TriangleMesh& mesh, std::vector<Vec3>& centres, std::vector<std::uint32_t>& home, const std::vector<HalfSpace>& keep_to,
                      double target, int sweeps) {
  const std::size_t n = centres.size();
  std::vector<Vec3> shift(n);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    const CentreGrid grid(centres, target);
    std::fill(shift.begin(), shift.end(), Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i)
      grid.for_each_near(centres[i], target, [&](std::size_t j) {
        if (j == i) return;
        const Vec3 d = centres[i] - centres[j];
        const double dist = d.norm();
        if (dist >= target) return;
        // Coincident centres: apart along a fixed direction (the lower index to +x).
        const Vec3 dir = dist > 1e-12 * target ? Vec3(d / dist) : Vec3(i < j ? Vec3::UnitX() : Vec3(-Vec3::UnitX()));
        shift[i] += 0.25 * (target - dist) * dir;
      });
    for (std::size_t i = 0; i < n; ++i) {
      if (shift[i].squaredNorm() == 0.0) continue;
      std::uint32_t t = home[i];
      const Vec3 moved = project_near(mesh, centres[i] + shift[i], t);
      bool keep = true;
      for (const HalfSpace& h : keep_to) keep = keep && (moved - h.point).dot(h.normal) >= h.clearance;
      if (keep) centres[i] = moved, home[i] = t;
    }
  }
}

bool covered(const CentreGrid& grid, const std::vector<Vec3>& centres, const std::vector<double>& radii, double r_max, const Vec3& p) {
  bool hit = false;
  grid.for_each_near(p, r_max, [&](std::size_t i) {
    if (!hit && (centres[i] - p).squaredNorm() <= radii[i] * radii[i]) hit = true;
  });
  return hit;
}

// Union volume, coverage and spill by Monte Carlo in the box of mesh and spheres; surface
// coverage on area-uniform surface points.
void report_solid(const TriangleMesh& mesh, const InsideTest& inside, SphereFill& f, std::size_t samples, std::uint64_t seed) {
  const double r_max = *std::max_element(f.radii.begin(), f.radii.end());
  BoundingBox box = bounding_box(mesh);
  for (std::size_t i = 0; i < f.centres.size(); ++i) {
    box.extend(f.centres[i] - Vec3::Constant(f.radii[i]));
    box.extend(f.centres[i] + Vec3::Constant(f.radii[i]));
  }
  const CentreGrid grid(f.centres, 2.0 * r_max);
  Rng rng(seed);
  std::size_t in_union = 0, in_both = 0;
  for (std::size_t s = 0; s < samples; ++s) {
    const Vec3 p(rng.uniform(box.lower.x(), box.upper.x()), rng.uniform(box.lower.y(), box.upper.y()), rng.uniform(box.lower.z(), box.upper.z()));
    if (!covered(grid, f.centres, f.radii, r_max, p)) continue;
    ++in_union;
    if (inside.inside(p)) ++in_both;
  }
  const double box_volume = box.size().prod();
  f.union_volume = box_volume * static_cast<double>(in_union) / static_cast<double>(samples);
  f.volume_coverage = box_volume * static_cast<double>(in_both) / static_cast<double>(samples) / f.mesh_volume;
  f.volume_outside = box_volume * static_cast<double>(in_union - in_both) / static_cast<double>(samples) / f.mesh_volume;
  const std::size_t surface_n = std::max<std::size_t>(samples / 10, 1000);
  std::size_t hit = 0;
  for (const Vec3& p : surface_samples(mesh, surface_n, seed + 1)) hit += covered(grid, f.centres, f.radii, r_max, p);
  f.surface_coverage = static_cast<double>(hit) / static_cast<double>(surface_n);
  f.samples = samples;
  f.sum_volume = 0.0;
  for (double r : f.radii) f.sum_volume += 4.0 / 3.0 * pi * r * r * r;
}

// CVT fill with `count` spheres; returns the common radius at which the union of the spheres
// has the mesh's volume on the construction grid.
double cvt_fill(const TriangleMesh& mesh, const InsideTest& inside, double volume, std::size_t count, const SolidFillOptions& o,
                std::vector<Vec3>& centres) {
  const double target = std::max(20000.0, static_cast<double>(o.grid_points_per_sphere) * static_cast<double>(count));
  const double spacing = std::cbrt(volume / target);
  const double cell = std::cbrt(volume / static_cast<double>(count));
  const double margin = 1.5 * cell;
  BoundingBox box = bounding_box(mesh);
  box.lower -= Vec3::Constant(margin);
  box.upper += Vec3::Constant(margin);
  std::array<long, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = std::max(1L, static_cast<long>(std::ceil(box.size()[k] / spacing)));
  // One seeded random point in each grid cell (stratified sampling): no aliasing between the
  // grid and the sphere centres, and far less noise than plain Monte Carlo.
  auto stratified = [&](std::uint64_t seed, std::vector<Vec3>& all, std::vector<Vec3>& interior) {
    Rng rng(seed);
    for (long k = 0; k < n[2]; ++k)
      for (long j = 0; j < n[1]; ++j)
        for (long i = 0; i < n[0]; ++i) {
          const double x = static_cast<double>(i) + rng.uniform(), y = static_cast<double>(j) + rng.uniform(),
                       z = static_cast<double>(k) + rng.uniform();
          const Vec3 p = box.lower + spacing * Vec3(x, y, z);
          all.push_back(p);
          if (inside.inside(p)) interior.push_back(p);
        }
  };
  std::vector<Vec3> interior, all;
  stratified(o.seed, all, interior);
  if (interior.size() < count) throw InputError(fmt::format("the solid holds only {} grid points for {} spheres", interior.size(), count));
  if (count <= 3000) {
    centres = farthest_points(interior, count);
  } else {  // seeded distinct picks (farthest-point sampling is O(N M))
    Rng rng(o.seed);
    std::vector<std::size_t> order(interior.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = 0; i < count; ++i)
      std::swap(order[i], order[i + static_cast<std::size_t>(rng.uniform() * static_cast<double>(order.size() - i))]);
    centres.clear();
    for (std::size_t i = 0; i < count; ++i) centres.push_back(interior[order[i]]);
  }
  lloyd(centres, interior, cell, o.lloyd_iterations, false);
  // Non-convex parts: a cluster mean outside the solid moves to the nearest interior point.
  for (Vec3& c : centres) {
    if (inside.inside(c)) continue;
    double best = std::numeric_limits<double>::infinity();
    Vec3 at = c;
    for (const Vec3& p : interior)
      if ((p - c).squaredNorm() < best) best = (p - c).squaredNorm(), at = p;
    c = at;
  }
  // Common radius: the union covers as many points as lie inside the mesh, counted on a fresh
  // stratified set (the centres were fitted to the first one, which would bias r low).
  all.clear();
  interior.clear();
  stratified(o.seed + 3, all, interior);
  const CentreGrid grid(centres, cell);
  std::vector<double> nearest(all.size());
  for (std::size_t s = 0; s < all.size(); ++s) nearest[s] = std::sqrt(grid.nearest(all[s]).second);
  const std::size_t inside_count = interior.size();
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(inside_count - 1), nearest.end());
  const double radius = nearest[inside_count - 1];
  if (radius >= margin) throw InputError("internal: the sphere radius exceeds the construction grid's margin");
  return radius;
}

// Axis fill: chain of spheres along the long principal axis.
void axis_fill(const TriangleMesh& mesh, std::size_t count, const std::string& source, SphereFill& f) {
  if (count < 2) throw InputError(fmt::format("{}: the axis fill needs a count of at least 2 spheres", source));
  const SolidMoments m = solid_moments(mesh);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.second_moment);
  Vec3 u = eig.eigenvectors().col(2).normalized();
  Eigen::Index largest = 0;
  u.cwiseAbs().maxCoeff(&largest);
  if (u[largest] < 0.0) u = -u;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const Vec3& v : mesh.vertices()) {
    t_min = std::min(t_min, (v - m.centroid).dot(u));
    t_max = std::max(t_max, (v - m.centroid).dot(u));
  }
  const double length = t_max - t_min;
  auto radius_at = [&](double t) { return std::sqrt(cross_section(mesh, m.centroid, u, t).area / pi); };
  const double mid = 0.5 * (t_min + t_max);
  if (radius_at(mid) >= 0.5 * length)
    throw InputError(fmt::format("{}: the solid is not slender enough for the axis fill (use the cvt method)", source));
  // End stations: t + r(t) = t_max and t - r(t) = t_min (bisection; f changes sign once).
  auto solve = [&](double lo, double hi, auto&& f_of) {
    if (f_of(lo) * f_of(hi) > 0.0)
      throw InputError(fmt::format("{}: a tip of the solid is too pointed for the axis fill (end spheres cannot reach it)", source));
    const bool lo_negative = f_of(lo) < 0.0;
    for (int it = 0; it < 200; ++it) {
      const double c = 0.5 * (lo + hi);
      ((f_of(c) < 0.0) == lo_negative ? lo : hi) = c;
    }
    return 0.5 * (lo + hi);
  };
  const double eps = 1e-9 * length;
  const double t_hi = solve(mid, t_max - eps, [&](double t) { return t + radius_at(t) - t_max; });
  const double t_lo = solve(t_min + eps, mid, [&](double t) { return t - radius_at(t) - t_min; });
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t_lo + (t_hi - t_lo) * static_cast<double>(k) / static_cast<double>(count - 1);
    const Section s = cross_section(mesh, m.centroid, u, t);
    f.centres.push_back(s.centroid);
    f.radii.push_back(std::sqrt(s.area / pi));
  }
}

}  // namespace

InsideTest::InsideTest(const TriangleMesh& mesh) : mesh_(&mesh), box_(bounding_box(mesh)) {
  const std::size_t t_count = mesh.triangle_count();
  const Vec3 size = box_.size();
  const int side = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(t_count))), 1, 512);
  const double longest = std::max({size.x(), size.y(), 1e-300});
  nx_ = std::max(1, static_cast<int>(std::ceil(side * size.x() / longest)));
  ny_ = std::max(1, static_cast<int>(std::ceil(side * size.y() / longest)));
  cell_x_ = std::max(size.x() / nx_, 1e-300);
  cell_y_ = std::max(size.y() / ny_, 1e-300);
  auto cell_range = [&](std::size_t t, int& i0, int& i1, int& j0, int& j1) {
    const BoundingBox b = bounding_box(mesh, t);
    i0 = std::clamp(static_cast<int>(std::floor((b.lower.x() - box_.lower.x()) / cell_x_)), 0, nx_ - 1);
    i1 = std::clamp(static_cast<int>(std::floor((b.upper.x() - box_.lower.x()) / cell_x_)), 0, nx_ - 1);
    j0 = std::clamp(static_cast<int>(std::floor((b.lower.y() - box_.lower.y()) / cell_y_)), 0, ny_ - 1);
    j1 = std::clamp(static_cast<int>(std::floor((b.upper.y() - box_.lower.y()) / cell_y_)), 0, ny_ - 1);
  };
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (std::size_t t = 0; t < t_count; ++t) {
    int i0, i1, j0, j1;
    cell_range(t, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++cell_start_[static_cast<std::size_t>(j) * nx_ + i + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
  cell_triangles_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t t = 0; t < t_count; ++t) {
    int i0, i1, j0, j1;
    cell_range(t, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cell_triangles_[fill[static_cast<std::size_t>(j) * nx_ + i]++] = static_cast<std::uint32_t>(t);
  }
}

int InsideTest::winding_number(const Vec3& p) const {
  if (p.x() < box_.lower.x() || p.x() > box_.upper.x() || p.y() < box_.lower.y() || p.y() > box_.upper.y() || p.z() > box_.upper.z()) return 0;
  const int i = std::clamp(static_cast<int>(std::floor((p.x() - box_.lower.x()) / cell_x_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((p.y() - box_.lower.y()) / cell_y_)), 0, ny_ - 1);
  const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
  int winding = 0;
  for (std::uint32_t q = cell_start_[c]; q < cell_start_[c + 1]; ++q) {
    const std::size_t t = cell_triangles_[q];
    Vec3 a = mesh_->corner(t, 0), b = mesh_->corner(t, 1), d = mesh_->corner(t, 2);
    const double area2 = cross2(b.x() - a.x(), b.y() - a.y(), d.x() - a.x(), d.y() - a.y());
    if (area2 == 0.0) continue;  // vertical in projection: the ray runs along it
    int sign = 1;
    if (area2 < 0.0) std::swap(b, d), sign = -1;  // counter-clockwise seen from +z
    // Edge functions of the projected (counter-clockwise) triangle at p.
    const std::array<const Vec3*, 3> v{&a, &b, &d};
    std::array<double, 3> w{};
    bool in = true;
    for (int k = 0; k < 3 && in; ++k) {
      const Vec3& s = *v[k];
      const Vec3& e = *v[(k + 1) % 3];
      const double dx = e.x() - s.x(), dy = e.y() - s.y();
      const double f = cross2(dx, dy, p.x() - s.x(), p.y() - s.y());
      in = f > 0.0 || (f == 0.0 && owns_edge(dx, dy));
      w[(k + 2) % 3] = f;  // weight of the vertex opposite the edge
    }
    if (!in) continue;
    const double total = w[0] + w[1] + w[2];
    const double z = (w[0] * a.z() + w[1] * b.z() + w[2] * d.z()) / total;
    if (z > p.z()) winding += sign;
  }
  return winding;
}

const char* solid_fill_method_name(SolidFillMethod m) { return m == SolidFillMethod::axis ? "axis" : "cvt"; }

SolidFillMethod solid_fill_method_from_name(const std::string& name) {
  if (name == "cvt") return SolidFillMethod::cvt;
  if (name == "axis") return SolidFillMethod::axis;
  throw InputError(fmt::format("unknown fill method '{}' (expected cvt or axis)", name));
}

SolidMoments solid_moments(const TriangleMesh& mesh) {
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3& a = mesh.corner(t, 0);
    const Vec3& b = mesh.corner(t, 1);
    const Vec3& c = mesh.corner(t, 2);
    const double det = a.dot(b.cross(c));  // 6 x signed volume of the tetrahedron (0, a, b, c)
    const Vec3 s = a + b + c;
    volume += det / 6.0;
    first += det / 24.0 * s;
    // int x x^T over a tetrahedron with a vertex at 0 = det / 120 (a a^T + b b^T + c c^T + s s^T).
    second += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (volume < 0.0) volume = -volume, first = -first, second = -second;
  SolidMoments m;
  m.volume = volume;
  if (volume > 0.0) {
    m.centroid = first / volume;
    m.second_moment = second - volume * m.centroid * m.centroid.transpose();
  }
  return m;
}

Section cross_section(const TriangleMesh& mesh, const Vec3& origin, const Vec3& axis, double t) {
  const Vec3 o = origin + t * axis;
  double area = 0.0;
  Vec3 moment = Vec3::Zero();
  for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
    std::array<double, 3> d{};
    for (int k = 0; k < 3; ++k) d[k] = (mesh.corner(tri, k) - o).dot(axis);
    const bool s0 = d[0] >= 0.0, s1 = d[1] >= 0.0, s2 = d[2] >= 0.0;
    if (s0 == s1 && s1 == s2) continue;
    std::array<Vec3, 2> cut;
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      if ((d[k] >= 0.0) == (d[l] >= 0.0)) continue;
      const Vec3& vk = mesh.corner(tri, k);
      const Vec3& vl = mesh.corner(tri, l);
      if (found < 2) cut[found++] = vk + (vl - vk) * (d[k] / (d[k] - d[l]));
    }
    if (found < 2) continue;
    // Orient the segment along axis x normal: every segment of the outline then runs the same
    // way round, and the fan triangles (o, p, q) sum to the polygon's signed area.
    if ((cut[1] - cut[0]).dot(axis.cross(mesh.normal(tri))) < 0.0) std::swap(cut[0], cut[1]);
    const double a = 0.5 * (cut[0] - o).cross(cut[1] - o).dot(axis);
    area += a;
    moment += a * (o + cut[0] + cut[1]) / 3.0;
  }
  Section s;
  s.area = std::abs(area);
  s.centroid = area != 0.0 ? Vec3(moment / area) : o;
  return s;
}

SphereFill fill_solid(const TriangleMesh& mesh, const SolidFillOptions& o, const std::string& source) {
  const MeshReport report = describe(mesh);
  if (!report.watertight)
    throw InputError(
        fmt::format("{}: the mesh is not closed ({} boundary, {} non-manifold, {} inconsistent edges); "
                    "filling a solid needs a closed surface (fill an open one as a shell)",
                    source, report.boundary_edge_count, report.non_manifold_edge_count, report.inconsistent_edge_count));
  if (o.count == 0 && !(o.radius > 0.0 && std::isfinite(o.radius)))
    throw InputError(fmt::format("{}: give a sphere count > 0 or a radius > 0", source));
  SphereFill f;
  f.mesh_area = report.surface_area;
  const SolidMoments moments = solid_moments(mesh);
  f.mesh_volume = moments.volume;
  if (!(f.mesh_volume > 0.0)) throw InputError(fmt::format("{}: the mesh encloses no volume", source));
  const InsideTest inside(mesh);
  if (o.method == SolidFillMethod::axis) {
    if (o.count == 0) throw InputError(fmt::format("{}: the axis fill takes a count, not a radius", source));
    axis_fill(mesh, o.count, source, f);
  } else if (o.count > 0) {
    const double r = cvt_fill(mesh, inside, f.mesh_volume, o.count, o, f.centres);
    f.radii.assign(f.centres.size(), o.radius > 0.0 ? o.radius : r);
  } else {
    // Radius given: the count whose equal-volume radius is the requested one (fixed point of
    // N <- N (r_N / R)^3, starting from the sum-of-volumes count).
    const double sphere = 4.0 / 3.0 * pi * o.radius * o.radius * o.radius;
    std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(f.mesh_volume / sphere)));
    for (int it = 0; it < 6; ++it) {
      const double r = cvt_fill(mesh, inside, f.mesh_volume, n, o, f.centres);
      const auto next = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(static_cast<double>(n) * std::pow(r / o.radius, 3))));
      if (next == n) break;
      if (next > 5'000'000) throw InputError(fmt::format("{}: a radius of {:g} m needs more than 5 million spheres", source, o.radius));
      n = next;
    }
    if (f.centres.size() != n) cvt_fill(mesh, inside, f.mesh_volume, n, o, f.centres);
    f.radii.assign(f.centres.size(), o.radius);
  }
  report_solid(mesh, inside, f, o.coverage_samples, o.seed + 7);
  return f;
}

SphereFill fill_shell(const TriangleMesh& mesh, const ShellFillOptions& o, const std::string& source) {
  if (mesh.empty()) throw InputError(fmt::format("{}: the mesh has no triangles", source));
  SphereFill f;
  f.mesh_area = total_area(mesh);
  f.wall = o.wall;
  if (!(f.mesh_area > 0.0)) throw InputError(fmt::format("{}: the surface has no area", source));
  const double hex = 2.0 * std::sqrt(3.0);  // area per sphere of a hexagonal layer / r^2
  double r = o.radius;
  std::size_t n = o.count;
  if (r > 0.0 && n > 0) {
  } else if (n > 0) {
    r = std::sqrt(f.mesh_area / (hex * static_cast<double>(n)));
  } else {
    if (!(r > 0.0)) {
      if (!(o.wall > 0.0 && std::isfinite(o.wall)))
        throw InputError(fmt::format("{}: a shell fill needs a wall thickness > 0, a radius > 0 or a count", source));
      r = o.wall / 2.0;
    }
    n = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(f.mesh_area / (hex * r * r))));
  }
  if (!(r > 0.0) || !std::isfinite(r)) throw InputError(fmt::format("{}: the sphere radius must be > 0", source));
  if (n > 5'000'000) throw InputError(fmt::format("{}: the shell would need {} spheres (more than 5 million)", source, n));
  const auto cloud_size = std::max<std::size_t>(20000, static_cast<std::size_t>(o.cloud_points_per_sphere) * n);
  std::vector<Vec3> cloud;
  std::vector<std::uint32_t> cloud_triangle, sample_triangle;
  const std::vector<Vec3> raw = surface_samples(mesh, cloud_size, o.seed, &sample_triangle);
  for (std::size_t s = 0; s < raw.size(); ++s) {
    bool keep = true;
    for (const HalfSpace& h : o.keep_to) keep = keep && (raw[s] - h.point).dot(h.normal) >= h.clearance;
    if (keep) cloud.push_back(raw[s]), cloud_triangle.push_back(sample_triangle[s]);
  }
  if (cloud.size() < 4 * n) throw InputError(fmt::format("{}: too little of the surface is left for {} spheres (half-space clearances)", source, n));
  f.centres = farthest_points(cloud, n);
  std::vector<std::size_t> snapped;
  lloyd(f.centres, cloud, 2.0 * r, std::max(1, o.lloyd_iterations), true, &snapped);
  std::vector<std::uint32_t> home(n);
  for (std::size_t c = 0; c < n; ++c) home[c] = cloud_triangle[snapped[c]];
  relax_on_surface(mesh, f.centres, home, o.keep_to, 2.0 * r, o.relaxation_sweeps);
  f.radii.assign(n, r);
  // Report: coverage on independent surface points, spacing.
  const CentreGrid grid(f.centres, 2.0 * r);
  std::size_t hit = 0;
  const auto samples = surface_samples(mesh, o.coverage_samples, o.seed + 1);
  for (const Vec3& p : samples) hit += covered(grid, f.centres, f.radii, r, p);
  f.samples = samples.size();
  f.surface_coverage = static_cast<double>(hit) / static_cast<double>(samples.size());
  f.nominal_coverage = static_cast<double>(n) * pi * r * r / f.mesh_area;
  if (n > 1) {
    double min_d = std::numeric_limits<double>::infinity(), sum_nn = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double nn = std::numeric_limits<double>::infinity();
      grid.for_each_near(f.centres[i], 4.0 * r, [&](std::size_t j) {
        if (j != i) nn = std::min(nn, (f.centres[i] - f.centres[j]).norm());
      });
      if (!std::isfinite(nn))
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) nn = std::min(nn, (f.centres[i] - f.centres[j]).norm());
      min_d = std::min(min_d, nn);
      sum_nn += nn;
    }
    f.min_spacing_ratio = min_d / (2.0 * r);
    f.mean_spacing_ratio = sum_nn / static_cast<double>(n) / (2.0 * r);
  }
  f.sum_volume = static_cast<double>(n) * 4.0 / 3.0 * pi * r * r * r;
  if (o.wall > 0.0) f.wall_volume_ratio = f.sum_volume / (f.mesh_area * o.wall);
  return f;
}

std::string format_fill_report(const SphereFill& f, bool shell) {
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (double r : f.radii) r_min = std::min(r_min, r), r_max = std::max(r_max, r);
  std::string out = fmt::format("{} spheres, radius {:.6g} to {:.6g} mm\n", f.centres.size(), r_min * 1e3, r_max * 1e3);
  if (shell) {
    out += fmt::format("surface {:.6g} mm^2, wall {:.6g} mm\n", f.mesh_area * 1e6, f.wall * 1e3);
    out += fmt::format("surface coverage {:.1f} % measured ({} points), {:.1f} % nominal (N pi r^2 / area)\n", 100 * f.surface_coverage, f.samples,
                       100 * f.nominal_coverage);
    out += fmt::format("spacing: closest pair {:.3f} x 2r, mean nearest neighbour {:.3f} x 2r\n", f.min_spacing_ratio, f.mean_spacing_ratio);
    if (f.wall > 0.0) out += fmt::format("sphere volume / wall volume {:.3f}\n", f.wall_volume_ratio);
  } else {
    out += fmt::format("mesh volume {:.6g} mm^3, union of spheres {:.6g} mm^3 ({:.1f} %; Monte Carlo, {} points)\n", f.mesh_volume * 1e9,
                       f.union_volume * 1e9, 100 * f.union_volume / f.mesh_volume, f.samples);
    out += fmt::format("volume coverage {:.1f} % of the mesh inside the spheres, {:.1f} % (of the mesh volume) outside it\n", 100 * f.volume_coverage,
                       100 * f.volume_outside);
    out += fmt::format("surface coverage {:.1f} % of the surface inside the spheres; sum of sphere volumes {:.3f} x mesh volume\n",
                       100 * f.surface_coverage, f.sum_volume / f.mesh_volume);
  }
  return out;
}

}  // namespace flail::geometry
