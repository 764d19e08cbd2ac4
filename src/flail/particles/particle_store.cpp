#include "flail/particles/particle_store.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>

#include "flail/core/parallel.hpp"

namespace flail {

Index ParticleStore::add_sphere(ParticleId pid, MaterialIndex mat, double r, double density, const Vec3& x, const Vec3& v, const Vec3& w) {
  const double m = density * (4.0 / 3.0) * pi * r * r * r;
  id.push_back(pid);
  material.push_back(mat);
  radius.push_back(r);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  position.push_back(x);
  velocity.push_back(v);
  angular_velocity.push_back(w);
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  rolling_resistance.push_back(0.0);
  position_at_build.push_back(x);
  body.push_back(-1);
  owned = id.size();
  return static_cast<Index>(id.size() - 1);
}

// Each field gathered into one scratch buffer and copied back, both in parallel: a new
// vector per field would be zero-filled first, serially, and freed after (the permutation
// was half serial).
void ParticleStore::permute(std::span<const Index> new_order) {
  const std::size_t n = new_order.size();
  std::size_t widest = 0;
  for_each_field([&](auto& field) { widest = std::max(widest, sizeof(field[0])); });
  std::unique_ptr<std::byte[]> scratch(new std::byte[std::max<std::size_t>(widest * n, 1)]);  // left uninitialised
  for_each_field([&](auto& field) {
    using T = typename std::remove_reference_t<decltype(field)>::value_type;
    static_assert(std::is_trivially_destructible_v<T> && alignof(T) <= alignof(std::max_align_t));  // never destroyed
    T* sorted = reinterpret_cast<T*>(scratch.get());
    parallel_for(n, [&](std::size_t k) { new (sorted + k) T(field[new_order[k]]); });
    parallel_for(n, [&](std::size_t k) { field[k] = sorted[k]; });
  });
}

std::size_t ParticleStore::bytes() const {
  std::size_t total = 0;
  const_cast<ParticleStore*>(this)->for_each_field([&](auto& field) { total += field.capacity() * sizeof(field[0]); });
  return total;
}

}  // namespace flail
