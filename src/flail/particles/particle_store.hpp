#pragma once
// Particles as a structure of arrays. Every field is declared once, in for_each_field(),
// with its unit and meaning; resizing, permuting (spatial sort) and copying (checkpoints,
// later: migration between MPI ranks) all go through that one list.
//
// Layout for domain decomposition: the first `owned` entries are particles this rank
// integrates; entries after them are ghosts (copies of a neighbour rank's particles, read
// only in the force pass). With one rank there are no ghosts.
#include <cstdint>
#include <span>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/material/material.hpp"

namespace flail {

struct ParticleStore {
  std::vector<ParticleId> id;  // -, stable global id
  std::vector<MaterialIndex> material;  // -, index into the MaterialTable
  std::vector<double> radius;  // m, physical radius
  std::vector<double> inv_mass;  // 1/kg (the integrator multiplies; 0 would fix a particle)
  std::vector<double> inv_inertia;  // 1/(kg m^2), inverse moment of inertia (sphere: I = 2/5 m R^2)
  std::vector<Vec3> position;  // m
  std::vector<Vec3> velocity;  // m/s
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;  // N, total force of the current step
  std::vector<Vec3> torque;  // N m, total torque of the current step
  std::vector<double> rolling_resistance;  // N m, sum of mu_r Fn_e R_i (standard rolling)
  std::vector<Vec3> position_at_build;  // m, position when the neighbour list was built
  std::vector<std::int32_t> body;  // -, rigid body of a member sphere, -1 for a free sphere

  std::size_t owned = 0;  // entries [0, owned) are owned; [owned, size()) are ghosts

  std::size_t size() const { return id.size(); }
  double mass(std::size_t i) const { return 1.0 / inv_mass[i]; }
  double inertia(std::size_t i) const { return 1.0 / inv_inertia[i]; }

  template <class Fn>
  void for_each_field(Fn&& fn) {
    fn(id);
    fn(material);
    fn(radius);
    fn(inv_mass);
    fn(inv_inertia);
    fn(position);
    fn(velocity);
    fn(angular_velocity);
    fn(force);
    fn(torque);
    fn(rolling_resistance);
    fn(position_at_build);
    fn(body);
  }

  void resize(std::size_t n) {
    for_each_field([n](auto& field) { field.resize(n); });
    owned = n;
  }

  void reserve(std::size_t n) {
    for_each_field([n](auto& field) { field.reserve(n); });
  }

  // Append one sphere; returns its index.
  Index add_sphere(ParticleId pid, MaterialIndex mat, double r, double density, const Vec3& x, const Vec3& v, const Vec3& w);

  // new_order[k] = old index of the particle that goes to slot k.
  void permute(std::span<const Index> new_order);

  std::size_t bytes() const;
};

}  // namespace flail
