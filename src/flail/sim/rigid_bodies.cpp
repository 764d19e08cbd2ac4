#include "flail/sim/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <fmt/format.h>

#include "flail/contact/rolling_friction.hpp"
#include "flail/core/error.hpp"
#include "flail/core/parallel.hpp"
#include "flail/rigid/mass_properties.hpp"

namespace flail {

namespace {
// The integrations of this process at density 1, by the exact bits of their spheres.
struct KeptIntegrations {
  std::mutex mutex;
  std::map<std::string, rigid::MassProperties> by_spheres;
  std::size_t runs = 0;
};
KeptIntegrations& kept_integrations() {
  static KeptIntegrations kept;
  return kept;
}
constexpr std::size_t kept_limit = 4096;  // shapes (a campaign meets a handful)

rigid::MassProperties integrated_at_unit_density(std::span<const rigid::MemberSphere> spheres) {
  std::string key(spheres.size() * 4 * sizeof(double), '\0');
  char* out = key.data();
  for (const auto& s : spheres) {
    const double v[4] = {s.centre.x(), s.centre.y(), s.centre.z(), s.radius};
    std::memcpy(out, v, sizeof v);
    out += sizeof v;
  }
  KeptIntegrations& kept = kept_integrations();
  {
    const std::lock_guard<std::mutex> lock(kept.mutex);
    const auto found = kept.by_spheres.find(key);
    if (found != kept.by_spheres.end()) return found->second;
  }
  rigid::MassProperties unit = rigid::multi_sphere_mass_properties(spheres, 1.0);  // outside the lock: seconds for a glume
  const std::lock_guard<std::mutex> lock(kept.mutex);
  ++kept.runs;
  if (kept.by_spheres.size() < kept_limit) kept.by_spheres.emplace(std::move(key), unit);
  return unit;
}

// Properties integrated at density 1 (and perhaps moved) at `density`.
rigid::MassProperties at_density(rigid::MassProperties unit, double density) {
  unit.mass = density * unit.volume;
  unit.inertia = density * unit.inertia;
  unit.principal_moments = density * unit.principal_moments;
  return unit;
}
}  // namespace

rigid::MassProperties RigidShapeCache::mass_properties(std::span<const rigid::MemberSphere> spheres, double density) {
  if (!(density > 0.0)) return rigid::multi_sphere_mass_properties(spheres, density);  // its error message
  const auto n = static_cast<Eigen::Index>(spheres.size());
  Eigen::Matrix3Xd to(3, n);
  for (Eigen::Index k = 0; k < n; ++k) to.col(k) = spheres[static_cast<std::size_t>(k)].centre;
  for (const Shape& s : shapes_) {
    if (s.spheres.size() != spheres.size()) continue;
    bool same_radii = true;
    for (std::size_t k = 0; k < spheres.size() && same_radii; ++k) same_radii = s.spheres[k].radius == spheres[k].radius;
    if (!same_radii) continue;
    Eigen::Matrix3Xd from(3, n);
    for (Eigen::Index k = 0; k < n; ++k) from.col(k) = s.spheres[static_cast<std::size_t>(k)].centre;
    const Eigen::Matrix4d m = Eigen::umeyama(from, to, false);
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    const Vec3 t = m.topRightCorner<3, 1>();
    double size = 0.0, off = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      size = std::max(size, (from.col(k) - from.col(0)).norm() + s.spheres[static_cast<std::size_t>(k)].radius);
      off = std::max(off, (r * from.col(k) + t - to.col(k)).norm());
    }
    if (!(r.determinant() > 0.0) || !(off <= 1e-9 * size)) continue;
    rigid::MassProperties moved = s.unit;  // member_positions_body: the same in the moved body frame
    moved.centre_of_mass = r * s.unit.centre_of_mass + t;
    moved.inertia = r * s.unit.inertia * r.transpose();
    moved.principal_axes = r * s.unit.principal_axes;
    moved.orientation = Eigen::Quaterniond(r) * s.unit.orientation;
    moved.orientation.normalize();
    ++hits_;
    return at_density(moved, density);
  }
  Shape s;
  s.spheres.assign(spheres.begin(), spheres.end());
  s.unit = integrated_at_unit_density(spheres);
  shapes_.push_back(s);
  return at_density(s.unit, density);
}

std::size_t RigidShapeCache::integrations() {
  KeptIntegrations& kept = kept_integrations();
  const std::lock_guard<std::mutex> lock(kept.mutex);
  return kept.runs;
}

std::vector<RigidBody> make_rigid_bodies(const SimulationSpec& s, const std::vector<std::size_t>& group_ends, const MaterialTable& materials,
                                         ParticleStore& p, RigidShapeCache& cache) {
  std::vector<RigidBody> bodies;
  std::size_t begin = 0;
  for (std::size_t gi = 0; gi < s.groups.size(); ++gi) {
    const ParticleGroupSpec& g = s.groups[gi];
    const std::size_t end = group_ends[gi];
    if (g.fill == "list") {
      std::map<long, std::vector<std::size_t>> by_label;  // ids of each label, in list order
      for (std::size_t k = 0; k < g.spheres.size(); ++k) {
        if (g.spheres[k].body >= 0) by_label[g.spheres[k].body].push_back(begin + k);
      }
      for (const auto& [label, ids] : by_label) {
        const SphereSpec& first = g.spheres[ids.front() - begin];
        const double density = materials[p.material[ids.front()]].density;
        try {
          bodies.push_back(make_rigid_body(ids, p, density, first.velocity, first.angular_velocity, static_cast<std::int32_t>(bodies.size()), cache));
        } catch (const InputError& e) {
          throw InputError(fmt::format("{}: particles group '{}': body {}: {}", s.source, g.name, label, e.what()));
        }
      }
    }
    begin = end;
  }
  return bodies;
}

RigidBody rigid_body_shape(const std::vector<ParticleId>& members, const std::vector<rigid::MemberSphere>& spheres, double density,
                           RigidShapeCache& cache) {
  const rigid::MassProperties mp = cache.mass_properties(spheres, density);
  RigidBody b;
  b.members = members;
  b.mass = mp.mass;
  b.principal_moments = mp.principal_moments;
  b.member_offsets = mp.member_positions_body;
  for (const Vec3& r : b.member_offsets) b.reach = std::max(b.reach, r.norm());
  b.state.position = mp.centre_of_mass;
  b.state.orientation = mp.orientation;
  return b;
}

RigidBody make_rigid_body(const std::vector<std::size_t>& ids, ParticleStore& p, double density, const Vec3& velocity, const Vec3& angular_velocity,
                          std::int32_t index, RigidShapeCache& cache) {
  std::vector<ParticleId> members;
  std::vector<rigid::MemberSphere> spheres;
  for (std::size_t i : ids) {
    members.push_back(p.id[i]);
    spheres.push_back({p.position[i], p.radius[i]});
  }
  RigidBody b = rigid_body_shape(members, spheres, density, cache);
  b.state.velocity = velocity;
  b.state.angular_momentum = rigid::angular_momentum_from(b.state.orientation, angular_velocity, b.principal_moments);
  for (std::size_t i : ids) {
    p.body[i] = index;
    p.inv_mass[i] = 1.0 / b.mass;
    p.inv_inertia[i] = 1.0 / b.principal_moments.minCoeff();
    // Members move with the body from the start.
    p.velocity[i] = velocity + angular_velocity.cross(p.position[i] - b.state.position);
    p.angular_velocity[i] = angular_velocity;
  }
  return b;
}

double member_least_mass(const RigidBody& b, std::size_t k) {
  const Vec3& r = b.member_offsets[k];  // principal frame: I is diagonal there
  Eigen::Matrix3d skew;
  skew << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  // (r x n)^T I^-1 (r x n) = n^T [r]x^T I^-1 [r]x n: its largest value over unit n is the
  // largest eigenvalue of that symmetric matrix.
  const Eigen::Matrix3d a = skew.transpose() * b.principal_moments.cwiseInverse().asDiagonal() * skew;
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  return 1.0 / (1.0 / b.mass + std::max(0.0, largest));
}

double advance_rigid_body(RigidBody& b, ParticleStore& p, const std::vector<Index>& index_by_id, double span, double dt, const Vec3& gravity,
                          const Vec3& u, MemberStiffness* member_stiffness, StiffnessTensor* stiffness) {
  rigid::RigidBodyState& st = b.state;
  // The members lie scattered through the store (it is sorted by cell, and a body spans
  // several cells among other bodies' members), so these loops wait on memory: the arrays
  // are read through local pointers (a store through one of the vectors could alias the
  // others' base addresses, which would then be loaded again per member) and each member's
  // data is prefetched a few members ahead. The same operations in the same order.
  Vec3* __restrict xs = p.position.data();
  Vec3* __restrict vs = p.velocity.data();
  Vec3* __restrict ws = p.angular_velocity.data();
  Vec3* __restrict fs = p.force.data();
  Vec3* __restrict ts = p.torque.data();
  double* __restrict rs = p.rolling_resistance.data();
  const Index* __restrict where = index_by_id.data();
  const ParticleId* __restrict ids = b.members.data();
  const std::size_t m = b.members.size();
  constexpr std::size_t ahead = 6;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  double rolling = 0.0;
  const bool gather = member_stiffness != nullptr;
  if (gather) *stiffness = StiffnessTensor{};
  for (std::size_t k = 0; k < m; ++k) {
    if (k + ahead < m) {
      const std::size_t f = where[ids[k + ahead]];
      __builtin_prefetch(fs + f, 1);
      __builtin_prefetch(ts + f, 1);
      __builtin_prefetch(xs + f);
      __builtin_prefetch(rs + f, 1);
    }
    const std::size_t i = where[ids[k]];
    force += fs[i];
    torque += ts[i] + (xs[i] - st.position).cross(fs[i]);
    rolling += rs[i];
    fs[i].setZero();
    ts[i].setZero();
    rs[i] = 0.0;
    if (gather) member_stiffness->take(i, *stiffness);
  }
  // Standard rolling friction on the body: opposes its spin, never reverses it in one kick
  // (the cap uses the smallest principal moment, the most easily stopped axis).
  if (rolling > 0.0) {
    const Vec3 w_end = rigid::angular_velocity(st.orientation, st.angular_momentum + span * torque, b.principal_moments);
    torque += contact::standard_rolling_torque(rolling, w_end, b.principal_moments.minCoeff(), span);
  }
  st.velocity += span * (force / b.mass + gravity);
  st.angular_momentum += span * torque;
  rigid::rotate_free(st.orientation, st.angular_momentum, b.principal_moments, dt);
  st.position += dt * st.velocity;
  const Vec3 w = rigid::angular_velocity(st.orientation, st.angular_momentum, b.principal_moments);
  // One rotation matrix per body: cheaper per member than a quaternion product (and it
  // avoids the store-forwarding stall of Eigen's quaternion-vector code in this loop).
  const Eigen::Matrix3d rotation = st.orientation.toRotationMatrix();
  const Vec3* __restrict offsets = b.member_offsets.data();
  for (std::size_t k = 0; k < m; ++k) {
    if (k + ahead < m) {
      const std::size_t f = where[ids[k + ahead]];
      __builtin_prefetch(vs + f, 1);
      __builtin_prefetch(ws + f, 1);
    }
    const std::size_t i = where[ids[k]];
    const Vec3 arm = rotation * offsets[k];
    xs[i] = st.position + arm;
    vs[i] = st.velocity + w.cross(arm);
    ws[i] = w;
  }
  const double bound = (st.velocity - u).norm() + w.norm() * b.reach;
  return std::isfinite(bound) && st.position.allFinite() ? bound : std::numeric_limits<double>::quiet_NaN();
}

void RigidBodies::update_frames() {
  frames.resize(bodies.size());
  parallel_for(bodies.size(), [&](std::size_t k) {
    const RigidBody& b = bodies[k];
    const Eigen::Matrix3d rotation = b.state.orientation.toRotationMatrix();
    frames[k].centre = b.state.position;
    frames[k].inverse_inertia = rotation * b.principal_moments.cwiseInverse().asDiagonal() * rotation.transpose();
  });
}

}  // namespace flail
