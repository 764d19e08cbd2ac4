#include "flail/plant/shell_fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "flail/core/error.hpp"
#include "flail/geometry/sphere_fill.hpp"

namespace flail::plant {
namespace {

constexpr int table_steps = 4096;

// Meridian angle phi in [0, pi]: x = -a cos(phi), rho = R sin(phi), R = sqrt(b c).
// Half-ring area element dA = pi R sin(phi) sqrt(a^2 sin^2 + R^2 cos^2) dphi.
struct AreaTable {
  std::vector<double> cumulative;  // at phi_i = pi i / steps
  double total = 0.0;
  explicit AreaTable(const HalfShell& s) : cumulative(table_steps + 1, 0.0) {
    const double r = std::sqrt(s.b * s.c);
    auto element = [&](double phi) {
      const double sn = std::sin(phi), cs = std::cos(phi);
      return pi * r * sn * std::sqrt(s.a * s.a * sn * sn + r * r * cs * cs);
    };
    const double h = pi / table_steps;
    for (int i = 0; i < table_steps; ++i) {
      const double mid = (i + 0.5) * h;  // midpoint rule, exact enough at 4096 steps
      cumulative[i + 1] = cumulative[i] + element(mid) * h;
    }
    total = cumulative.back();
  }
  double phi_at(double fraction) const {
    const double target = fraction * total;
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const auto i = std::clamp<std::ptrdiff_t>(it - cumulative.begin(), 1, table_steps);
    const double lo = cumulative[i - 1], hi = cumulative[i];
    const double w = hi > lo ? (target - lo) / (hi - lo) : 0.0;
    return (static_cast<double>(i - 1) + w) * pi / table_steps;
  }
};

Vec3 surface_point(const HalfShell& s, double phi, double theta) {
  const double sn = std::sin(phi);
  return {-s.a * std::cos(phi), s.b * sn * std::cos(theta), s.c * sn * std::sin(theta)};
}

}  // namespace

double half_shell_area(const HalfShell& shell) { return AreaTable(shell).total; }

HalfShellFill fill_half_shell(const HalfShell& shell, int spheres) {
  if (spheres < 4) throw InputError("half glume: at least 4 spheres are needed");
  const AreaTable table(shell);
  HalfShellFill out;
  out.area = table.total;
  const double n = spheres;
  out.radius = std::sqrt(out.area / (2.0 * std::sqrt(3.0) * n));
  const double r = out.radius;
  // The generic shell filler on the meshed half mid-surface, keeping z >= r.
  geometry::ShellFillOptions options;
  options.count = static_cast<std::size_t>(spheres);
  options.radius = r;
  options.keep_to.push_back({Vec3::Zero(), Vec3::UnitZ(), r});
  const geometry::SphereFill fill = geometry::fill_shell(half_ellipsoid_mesh(shell.a, shell.b, shell.c), options, "half glume");
  // From the facets onto the exact ellipsoid, radially: the facets lie inside it, so every
  // centre moves outwards and z only grows.
  out.centres.reserve(fill.centres.size());
  for (const Vec3& c : fill.centres) {
    const double q = c.x() * c.x() / (shell.a * shell.a) + c.y() * c.y() / (shell.b * shell.b) + c.z() * c.z() / (shell.c * shell.c);
    out.centres.push_back(c / std::sqrt(q));
  }
  const double target = 2.0 * r;
  double min_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < spheres; ++i)
    for (int j = i + 1; j < spheres; ++j) min_d = std::min(min_d, (out.centres[i] - out.centres[j]).norm());
  out.min_spacing_ratio = min_d / target;
  out.nominal_coverage = n * pi * r * r / out.area;
  // Coverage: area-uniform samples (another irrational sequence) within r of a centre.
  const int samples = 20000;
  const double alpha = std::sqrt(2.0) - 1.0;
  int covered = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) / samples;
    const double frac = std::fmod((k + 0.5) * alpha, 1.0);
    const Vec3 q = surface_point(shell, table.phi_at(t), pi * frac);
    for (const Vec3& c : out.centres) {
      if ((q - c).squaredNorm() <= r * r) {
        ++covered;
        break;
      }
    }
  }
  out.measured_coverage = static_cast<double>(covered) / samples;
  return out;
}

namespace {

// Ellipsoid surface x = -a cos(phi), y = b sin(phi) cos(theta), z = c sin(phi) sin(theta);
// phi in [0, pi] (poles on the x axis), theta over [0, 2 pi) (closed) or [0, pi] (half z >= 0).
geometry::TriangleMesh ellipsoid_surface(double a, double b, double c, int rings, int segments, bool half, const char* name) {
  if (rings < 2 || segments < 3) throw InputError("ellipsoid mesh: at least 2 rings and 3 segments");
  std::vector<Vec3> v;
  std::vector<geometry::Triangle> t;
  const int per_ring = half ? segments + 1 : segments;
  v.emplace_back(-a, 0.0, 0.0);
  for (int i = 1; i < rings; ++i) {
    const double phi = pi * i / rings;
    for (int j = 0; j < per_ring; ++j) {
      const double theta = (half ? pi : 2.0 * pi) * j / segments;
      v.emplace_back(-a * std::cos(phi), b * std::sin(phi) * std::cos(theta), c * std::sin(phi) * std::sin(theta));
    }
  }
  v.emplace_back(a, 0.0, 0.0);
  const auto south = 0u, north = static_cast<std::uint32_t>(v.size() - 1);
  auto at = [&](int ring, int j) { return static_cast<std::uint32_t>(1 + (ring - 1) * per_ring + (half ? j : j % segments)); };
  auto add = [&](std::uint32_t p, std::uint32_t q, std::uint32_t s) {
    // Outward: the normal agrees with the gradient of the ellipsoid at the centroid.
    const Vec3 m = (v[p] + v[q] + v[s]) / 3.0;
    const Vec3 n = (v[q] - v[p]).cross(v[s] - v[p]);
    const Vec3 grad(m.x() / (a * a), m.y() / (b * b), m.z() / (c * c));
    if (n.dot(grad) >= 0.0)
      t.push_back({p, q, s});
    else
      t.push_back({p, s, q});
  };
  for (int j = 0; j < segments; ++j) {
    add(south, at(1, j), at(1, j + 1));
    add(north, at(rings - 1, j + 1), at(rings - 1, j));
    for (int i = 1; i + 1 < rings; ++i) {
      add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      add(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  return geometry::TriangleMesh(name, std::move(v), std::move(t));
}

}  // namespace

geometry::TriangleMesh ellipsoid_mesh(double a, double b, double c, int rings, int segments) {
  return ellipsoid_surface(a, b, c, rings, segments, false, "ellipsoid");
}

geometry::TriangleMesh half_ellipsoid_mesh(double a, double b, double c, int rings, int segments) {
  return ellipsoid_surface(a, b, c, rings, segments, true, "half_ellipsoid");
}

GrainFill fill_grain(double length, double width, double height, int spheres) {
  if (spheres < 2) throw InputError("plant: a grain needs at least 2 spheres");
  if (std::sqrt(width * height) >= length) throw InputError("plant: the grain must be longer than it is wide");
  geometry::SolidFillOptions options;
  options.method = geometry::SolidFillMethod::axis;
  options.count = static_cast<std::size_t>(spheres);
  options.coverage_samples = 2000;  // the builder does not report the grain's coverage
  const geometry::SphereFill fill = geometry::fill_solid(ellipsoid_mesh(length / 2.0, width / 2.0, height / 2.0), options, "grain");
  return {fill.centres, fill.radii};
}

}  // namespace flail::plant
