#include "flail/rigid/mass_properties.hpp"

#include <algorithm>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <cstdint>
#include <vector>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail::rigid {

namespace {

// Zeroth, first and second moments of a region, relative to a reference point.
struct Moments {
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();

  void add_cube(const Vec3& c, double h, double fraction = 1.0) {
    const double v = fraction * h * h * h;
    volume += v;
    first += v * c;
    second += v * (c * c.transpose());
    second.diagonal().array() += v * h * h / 12.0;
  }
};

struct Octree {
  std::span<const MemberSphere> spheres;  // centres relative to the reference point
  int max_depth = 0;
  Moments moments;

  std::vector<std::vector<std::uint32_t>> near;  // per depth: the spheres a cell's children test

  // Signed distance bounds: < -half_diag inside some sphere, > half_diag outside all. A
  // cell tests only the spheres that reach into its parent (dist <= the parent's half
  // diagonal), in their original order: another sphere is more than the cell's own half
  // diagonal away from its centre, so it can neither contain the cell, nor touch it, nor be
  // the nearest surface of a cut cell. The sums are bitwise those of testing every sphere.
  void visit(const Vec3& c, double h, int depth, const std::vector<std::uint32_t>& candidates) {
    const double half_diag = 0.5 * std::sqrt(3.0) * h;
    bool outside_all = true;
    double nearest = std::numeric_limits<double>::infinity();
    Vec3 outward = Vec3::UnitX();
    std::vector<std::uint32_t>& reach = near[static_cast<std::size_t>(depth)];
    reach.clear();
    for (const std::uint32_t k : candidates) {
      const MemberSphere& s = spheres[k];
      const Vec3 r = c - s.centre;
      const double dist = r.norm() - s.radius;
      if (dist < nearest) {
        nearest = dist;
        outward = r;
      }
      if (dist < -half_diag) {
        moments.add_cube(c, h);
        return;
      }
      if (dist <= half_diag) {
        outside_all = false;
        reach.push_back(k);
      }
    }
    if (outside_all) return;
    if (depth == max_depth) {
      // Surface cell: a slab model of the cut. Across the surface (outward unit normal u,
      // signed distance `nearest` of the centre) the cell is taken as a slab of width h, so
      // the inside fraction is f = 1/2 - nearest/h and its centroid sits (1 - f) h/2 inwards.
      // Width h gives the slab the cube's variance along any u (h^2/12), which is what makes
      // the volume and the first and second moments unbiased to first order in h.
      const double f = std::clamp(0.5 - nearest / h, 0.0, 1.0);
      if (f > 0.0) {
        const Vec3 u = outward / std::max(outward.norm(), 1e-300);
        moments.add_cube(c - (0.5 * (1.0 - f) * h) * u, h, f);
      }
      return;
    }
    const double q = 0.25 * h;
    for (int k = 0; k < 8; ++k) {
      const Vec3 offset((k & 1) ? q : -q, (k & 2) ? q : -q, (k & 4) ? q : -q);
      visit(c + offset, 0.5 * h, depth + 1, reach);
    }
  }
};

}  // namespace

double lens_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double small = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return 4.0 / 3.0 * pi * small * small * small;
  const double gap = r1 + r2 - d;
  return pi * gap * gap * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 * r1 + r2 * r2) + 6.0 * r1 * r2) / (12.0 * d);
}

namespace {

// Results of recent integrations, keyed by their exact input bytes: the integration is a pure
// function of its input, so a hit returns bitwise what integrating again would. Calibration
// campaigns build the same specimen in the same pose run after run (flat bounce drops,
// fixed-angle incline tries), each in a new Simulation.
class Memo {
 public:
  static std::string key(std::span<const MemberSphere> spheres, double density, int resolution) {
    std::string k;
    k.reserve(spheres.size() * 4 * sizeof(double) + sizeof(double) + sizeof(int));
    auto put = [&](const auto& v) { k.append(reinterpret_cast<const char*>(&v), sizeof v); };
    for (const auto& s : spheres) put(s.centre.x()), put(s.centre.y()), put(s.centre.z()), put(s.radius);
    put(density);
    put(resolution);
    return k;
  }
  std::optional<MassProperties> find(const std::string& k) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [key, value] : entries_)
      if (key == k) return value;
    return std::nullopt;
  }
  void add(std::string k, const MassProperties& value) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() >= capacity) entries_.pop_front();
    entries_.emplace_back(std::move(k), value);
  }

 private:
  static constexpr std::size_t capacity = 32;
  std::mutex mutex_;
  std::deque<std::pair<std::string, MassProperties>> entries_;
};

Memo& memo() {
  static Memo m;
  return m;
}

MassProperties integrate(std::span<const MemberSphere> spheres, double density, int resolution);

}  // namespace

MassProperties multi_sphere_mass_properties(std::span<const MemberSphere> spheres, double density, int resolution) {
  std::string key = Memo::key(spheres, density, resolution);
  if (auto hit = memo().find(key)) return *hit;
  MassProperties p = integrate(spheres, density, resolution);
  memo().add(std::move(key), p);
  return p;
}

namespace {

MassProperties integrate(std::span<const MemberSphere> spheres, double density, int resolution) {
  if (spheres.empty()) throw InputError("rigid body: no member spheres");
  if (!(density > 0.0) || !std::isfinite(density)) {
    throw InputError(fmt::format("rigid body: density = {} kg/m^3; expected a finite value > 0", density));
  }
  if (resolution < 2) {
    throw InputError(fmt::format("rigid body: mass-property resolution = {}; expected >= 2 cells per radius", resolution));
  }
  Vec3 reference = Vec3::Zero();
  double min_radius = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const auto& s = spheres[k];
    if (!(s.radius > 0.0) || !std::isfinite(s.radius) || !s.centre.allFinite()) {
      throw InputError(fmt::format("rigid body: member sphere {} has radius {} m; expected a finite value > 0", k, s.radius));
    }
    reference += s.centre;
    min_radius = std::min(min_radius, s.radius);
  }
  reference /= static_cast<double>(spheres.size());

  std::vector<MemberSphere> local(spheres.begin(), spheres.end());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (auto& s : local) {
    s.centre -= reference;
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius));
  }

  // Base cells of edge min_radius/2, refined max_depth times to edge <= min_radius/resolution.
  const double base = 0.5 * min_radius;
  Octree tree{local, 0, {}, {}};
  while ((1 << tree.max_depth) * 2 < resolution) ++tree.max_depth;
  tree.near.resize(static_cast<std::size_t>(tree.max_depth) + 1);
  const Eigen::Vector3i cells = ((hi - lo) / base).array().ceil().cast<int>().max(1);
  const Vec3 origin = 0.5 * (lo + hi) - 0.5 * base * cells.cast<double>();
  // Each base cell tests only the spheres that can reach it: a sphere is listed in every
  // base cell whose centre lies in its box grown by the cell's half diagonal, in sphere
  // order. visit() keeps, of any list, the spheres within the half diagonal in their order,
  // and a sphere farther away can neither contain the cell, nor touch it, nor be the nearest
  // surface of a cell that something touches: the sums are bitwise those of testing every
  // sphere in every base cell (which cost most of the time for shells of many small spheres).
  const double reach = 0.5 * std::sqrt(3.0) * base;
  const auto cell_count = static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(cells.y()) * static_cast<std::size_t>(cells.z());
  auto cell_of = [&](int x, int y, int z) {
    return (static_cast<std::size_t>(x) * static_cast<std::size_t>(cells.y()) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(cells.z()) +
        static_cast<std::size_t>(z);
  };
  std::vector<std::uint32_t> count(cell_count + 1, 0);
  auto for_cells_of = [&](const MemberSphere& sph, auto&& visit_cell) {
    const Vec3 a = (sph.centre - Vec3::Constant(sph.radius + reach) - origin) / base - Vec3::Constant(0.5);
    const Vec3 b = (sph.centre + Vec3::Constant(sph.radius + reach) - origin) / base - Vec3::Constant(0.5);
    const Eigen::Vector3i from = a.array().ceil().cast<int>().max(0);
    const Eigen::Vector3i to = b.array().floor().cast<int>().min(cells.array() - 1);
    for (int x = from.x(); x <= to.x(); ++x)
      for (int y = from.y(); y <= to.y(); ++y)
        for (int z = from.z(); z <= to.z(); ++z) visit_cell(cell_of(x, y, z));
  };
  for (const auto& sph : local) for_cells_of(sph, [&](std::size_t c) { ++count[c + 1]; });
  for (std::size_t c = 0; c < cell_count; ++c) count[c + 1] += count[c];
  std::vector<std::uint32_t> listed(count[cell_count]);
  {
    std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
    for (std::size_t k = 0; k < local.size(); ++k) for_cells_of(local[k], [&](std::size_t c) { listed[fill[c]++] = static_cast<std::uint32_t>(k); });
  }
  std::vector<std::uint32_t> candidates;
  for (int x = 0; x < cells.x(); ++x) {
    for (int y = 0; y < cells.y(); ++y) {
      for (int z = 0; z < cells.z(); ++z) {
        const std::size_t c = cell_of(x, y, z);
        if (count[c] == count[c + 1]) continue;  // nothing reaches it: an empty cell
        candidates.assign(listed.begin() + count[c], listed.begin() + count[c + 1]);
        tree.visit(origin + base * Vec3(x + 0.5, y + 0.5, z + 0.5), base, 0, candidates);
      }
    }
  }

  const Moments& m = tree.moments;
  MassProperties p;
  p.volume = m.volume;
  p.mass = density * m.volume;
  const Vec3 centroid = m.first / m.volume;  // relative to the reference point
  p.centre_of_mass = reference + centroid;
  // Second moment about the centroid, then I = rho (tr(S) Id - S).
  const Eigen::Matrix3d s = m.second - m.volume * (centroid * centroid.transpose());
  p.inertia = density * (s.trace() * Eigen::Matrix3d::Identity() - s);
  p.inertia = 0.5 * (p.inertia + p.inertia.transpose()).eval();

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia);
  p.principal_moments = eig.eigenvalues();
  p.principal_axes = eig.eigenvectors();
  if (p.principal_axes.determinant() < 0.0) p.principal_axes.col(2) *= -1.0;
  p.orientation = Eigen::Quaterniond(p.principal_axes).normalized();
  p.member_positions_body.reserve(spheres.size());
  for (const auto& sph : spheres) {
    p.member_positions_body.push_back(p.principal_axes.transpose() * (sph.centre - p.centre_of_mass));
  }
  return p;
}

}  // namespace

}  // namespace flail::rigid
