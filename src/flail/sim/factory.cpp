#include "flail/sim/factory.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "flail/core/rng.hpp"

namespace flail {

std::vector<double> factory_times(const FactorySpec& f) {
  std::vector<double> t;
  if (f.count > 0) {
    const double interval = (f.end - f.start) / static_cast<double>(f.count);
    for (std::uint64_t k = 0; k < f.count; ++k) t.push_back(f.start + static_cast<double>(k) * interval);
  } else if (f.mass_rate > 0.0 && f.resolved.mass > 0.0) {
    const double interval = f.resolved.mass / f.mass_rate;
    for (std::uint64_t k = 0;; ++k) {
      const double tk = f.start + static_cast<double>(k) * interval;
      if (tk >= f.end || k >= 100'000'000) break;
      t.push_back(tk);
    }
  }
  return t;
}

std::uint64_t factory_copy_seed(std::uint64_t factory_seed, std::uint64_t copy) {
  // splitmix64 of the pair: neighbouring copies get unrelated streams.
  std::uint64_t z = factory_seed + 0x9e3779b97f4a7c15ULL * (copy + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

Eigen::Quaterniond draw_orientation(const FactorySpec& f, Rng& rng) {
  const Vec3 dir = f.direction.normalized();
  if (f.orientation == "random") {
    // Uniform on SO(3) (Shoemake's method).
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return Eigen::Quaterniond(a * std::sin(2 * pi * u2), a * std::cos(2 * pi * u2), b * std::sin(2 * pi * u3), b * std::cos(2 * pi * u3))
        .normalized();
  }
  Vec3 axis = dir;
  if (f.orientation == "cone" && f.cone_angle_deg > 0.0) {
    // Uniform over the spherical cap of half angle cone_angle about dir.
    const double c = rng.uniform(std::cos(f.cone_angle_deg * pi / 180.0), 1.0);
    const double phi = rng.uniform(0.0, 2.0 * pi);
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const Vec3 helper = std::abs(dir.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = dir.cross(helper).normalized(), e2 = dir.cross(e1);
    axis = (c * dir + s * std::cos(phi) * e1 + s * std::sin(phi) * e2).normalized();
  }
  Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis);
  if (f.spin) q = Eigen::Quaterniond(Eigen::AngleAxisd(rng.uniform(0.0, 2.0 * pi), axis)) * q;
  return q.normalized();
}

std::optional<Placement> place_copy(const FactorySpec& f, std::uint64_t seed, const ParticleStore& p,
                                    const std::vector<std::pair<Vec3, double>>& extra) {
  const InsertTemplate& t = f.resolved;
  double largest = 0.0;
  for (const auto& s : t.spheres) largest = std::max(largest, s.radius);
  // Obstacles near the region, hashed in cells of twice the largest radius met.
  const double reach = t.bounding_radius + largest;
  const Vec3 lo = f.lower - Vec3::Constant(reach), hi = f.upper + Vec3::Constant(reach);
  std::vector<std::pair<Vec3, double>> obstacles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) obstacles.emplace_back(x, p.radius[i]);
  }
  for (const auto& e : extra) {
    if ((e.first.array() >= lo.array()).all() && (e.first.array() <= hi.array()).all()) obstacles.push_back(e);
  }
  double obstacle_largest = largest;
  for (const auto& o : obstacles) obstacle_largest = std::max(obstacle_largest, o.second);
  const double cell = 2.0 * obstacle_largest;
  auto key = [&](const Vec3& x) {
    const auto c = ((x - lo) / cell).array().floor().cast<long long>();
    return (c[0] * 1'000'003LL + c[1]) * 1'000'033LL + c[2];
  };
  std::unordered_map<long long, std::vector<std::uint32_t>> cells;
  for (std::uint32_t k = 0; k < obstacles.size(); ++k) cells[key(obstacles[k].first)].push_back(k);

  Rng rng(seed);
  for (int attempt = 1; attempt <= f.attempts; ++attempt) {
    Placement pl;
    pl.orientation = draw_orientation(f, rng);
    for (int a = 0; a < 3; ++a) pl.position[a] = rng.uniform(f.lower[a], f.upper[a]);
    pl.attempts = attempt;
    bool free = true;
    for (std::size_t s = 0; s < t.spheres.size() && free; ++s) {
      const Vec3 x = pl.position + pl.orientation * t.spheres[s].position;
      const double r = t.spheres[s].radius;
      const auto c = ((x - lo) / cell).array().floor().cast<long long>();
      for (long long dx = -1; dx <= 1 && free; ++dx)
        for (long long dy = -1; dy <= 1 && free; ++dy)
          for (long long dz = -1; dz <= 1 && free; ++dz) {
            const auto it = cells.find(((c[0] + dx) * 1'000'003LL + (c[1] + dy)) * 1'000'033LL + (c[2] + dz));
            if (it == cells.end()) continue;
            for (std::uint32_t k : it->second) {
              const double d = r + obstacles[k].second;
              if ((obstacles[k].first - x).squaredNorm() < d * d) {
                free = false;
                break;
              }
            }
          }
    }
    if (free) return pl;
  }
  return std::nullopt;
}

}  // namespace flail
