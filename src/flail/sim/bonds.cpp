#include "flail/sim/bonds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <omp.h>

#include "flail/core/parallel.hpp"
#include "flail/neighbour/neighbour_list.hpp"
#include "flail/neighbour/slab_phases.hpp"

namespace flail {

void BondStore::add(ParticleId a, ParticleId b, std::uint32_t type_index, const bond::BondParameters& p, const bond::BondState& s) {
  id_a.push_back(a);
  id_b.push_back(b);
  type.push_back(type_index);
  parameters.push_back(p);
  constants.push_back(bond::bond_constants(p));
  state.push_back(s);
}

void BondStore::rebuild_constants() {
  constants.resize(parameters.size());
  for (std::size_t k = 0; k < parameters.size(); ++k) constants[k] = bond::bond_constants(parameters[k]);
}

bond::BondStresses BondStore::stresses(std::size_t k, const ParticleStore& p) const {
  return bond::bond_stresses(constants[k], state[k], bond::bond_distance(p.position[index_a[k]], p.position[index_b[k]]));
}

void BondStore::sort_by_ids() {
  std::vector<std::uint32_t> order(size());
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t x, std::uint32_t y) { return std::make_pair(id_a[x], id_b[x]) < std::make_pair(id_a[y], id_b[y]); });
  permute(order);
}

void BondStore::permute(std::span<const std::uint32_t> order) {
  auto apply = [&](auto& field) {
    if (field.size() != order.size()) return;  // a derived field not built yet
    auto copy = field;
    for (std::size_t k = 0; k < order.size(); ++k) field[k] = copy[order[k]];
  };
  apply(id_a);
  apply(id_b);
  apply(type);
  apply(parameters);
  apply(constants);
  apply(state);
  apply(index_a);
  apply(index_b);
  apply(failure);
}

void BondStore::refresh(const std::vector<Index>& index_by_id, std::size_t particle_count) {
  const std::size_t m = size();
  index_a.resize(m);
  index_b.resize(m);
  if (constants.size() != m) rebuild_constants();
  failure.resize(m, bond::BondFailure::none);
  bucketed = false;
  for (std::size_t k = 0; k < m; ++k) {
    index_a[k] = index_by_id[id_a[k]];
    index_b[k] = index_by_id[id_b[k]];
  }
  build_rows(particle_count);
}

void BondStore::build_rows(std::size_t particle_count) {
  const std::size_t m = size();
  row_offset.assign(particle_count + 1, 0);
  for (std::size_t k = 0; k < m; ++k) {
    ++row_offset[index_a[k] + 1];
    ++row_offset[index_b[k] + 1];
  }
  for (std::size_t i = 0; i < particle_count; ++i) row_offset[i + 1] += row_offset[i];
  entry.resize(2 * m);
  std::vector<std::uint32_t> fill(row_offset.begin(), row_offset.end() - 1);
  // Bonds in store order, so each particle's row lists its bonds in store order.
  for (std::size_t k = 0; k < m; ++k) {
    entry[fill[index_a[k]]++] = static_cast<std::uint32_t>(2 * k);
    entry[fill[index_b[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
}

std::size_t BondStore::remove_broken(double time, const ParticleStore& p, std::vector<BondBreak>& log) {
  std::size_t kept = 0;
  const std::size_t m = size();
  for (std::size_t k = 0; k < m; ++k) {
    if (failure[k] != bond::BondFailure::none) {
      const bond::BondStresses st = stresses(k, p);
      log.push_back(BondBreak{time, id_a[k], id_b[k], type[k], failure[k], st.normal_stress, st.shear_stress});
      continue;
    }
    if (kept != k) {
      id_a[kept] = id_a[k];
      id_b[kept] = id_b[k];
      type[kept] = type[k];
      parameters[kept] = parameters[k];
      constants[kept] = constants[k];
      state[kept] = state[k];
      index_a[kept] = index_a[k];
      index_b[kept] = index_b[k];
    }
    ++kept;
  }
  id_a.resize(kept);
  id_b.resize(kept);
  type.resize(kept);
  parameters.resize(kept);
  constants.resize(kept);
  state.resize(kept);
  index_a.resize(kept);
  index_b.resize(kept);
  failure.assign(kept, bond::BondFailure::none);
  bucketed = false;
  return m - kept;
}

std::size_t BondStore::bytes() const {
  return id_a.capacity() * sizeof(ParticleId) * 2 + type.capacity() * 4 + parameters.capacity() * sizeof(bond::BondParameters) +
      constants.capacity() * sizeof(bond::BondConstants) + state.capacity() * sizeof(bond::BondState) +
      (index_a.capacity() + index_b.capacity()) * sizeof(Index) + (row_offset.capacity() + entry.capacity()) * 4 + slab_bond_start.capacity() * 4 +
      failure.capacity();
}

std::vector<std::pair<ParticleId, ParticleId>> overlapping_contact_spheres(const ParticleStore& p, const std::vector<double>& contact_radius_by_id) {
  std::vector<std::pair<ParticleId, ParticleId>> pairs;
  const std::size_t n = p.size();
  if (n < 2) return pairs;
  double largest = 0.0;
  Vec3 lo = p.position[0], hi = p.position[0];
  for (std::size_t i = 0; i < n; ++i) {
    largest = std::max(largest, contact_radius_by_id[p.id[i]]);
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
  }
  // Cells of edge 2 max(Rc): overlapping contact spheres lie in the same or adjacent cells.
  const double cell = 2.0 * largest;
  std::array<std::int64_t, 3> dims{};
  for (int a = 0; a < 3; ++a) dims[a] = static_cast<std::int64_t>(std::floor((hi[a] - lo[a]) / cell)) + 1;
  auto coord = [&](const Vec3& x, int a) { return static_cast<std::int64_t>(std::floor((x[a] - lo[a]) / cell)); };
  auto key = [&](std::int64_t cx, std::int64_t cy, std::int64_t cz) { return (cz * dims[1] + cy) * dims[0] + cx; };
  std::vector<std::pair<std::int64_t, std::size_t>> binned(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    binned[i] = {key(coord(x, 0), coord(x, 1), coord(x, 2)), i};
  }
  std::sort(binned.begin(), binned.end());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& xi = p.position[i];
    const double ri = contact_radius_by_id[p.id[i]];
    const std::int64_t cx = coord(xi, 0), cy = coord(xi, 1), cz = coord(xi, 2);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t x = cx + dx, y = cy + dy, z = cz + dz;
          if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) continue;
          const std::int64_t k = key(x, y, z);
          auto it = std::lower_bound(binned.begin(), binned.end(), std::make_pair(k, std::size_t{0}));
          for (; it != binned.end() && it->first == k; ++it) {
            const std::size_t j = it->second;
            if (p.id[j] <= p.id[i]) continue;  // each pair once, from its lower id
            const double reach = ri + contact_radius_by_id[p.id[j]];
            if ((xi - p.position[j]).squaredNorm() < reach * reach) pairs.emplace_back(p.id[i], p.id[j]);
          }
        }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

namespace {

inline bond::BondPair pair_of(const ParticleStore& p, Index i, Index j) {
  bond::BondPair pair;
  pair.position_i = p.position[i];
  pair.position_j = p.position[j];
  pair.velocity_i = p.velocity[i];
  pair.velocity_j = p.velocity[j];
  pair.angular_velocity_i = p.angular_velocity[i];
  pair.angular_velocity_j = p.angular_velocity[j];
  pair.radius_i = p.radius[i];
  pair.radius_j = p.radius[j];
  return pair;
}

// Bond k's step: its pair's kinematics from the store (m*, I* only for a damped bond).
inline bond::BondFailure bond_step(BondStore& b, const ParticleStore& p, std::size_t k, double dt, bond::BondLoad& load) {
  const Index i = b.index_a[k], j = b.index_b[k];
  const bond::BondConstants& c = b.constants[k];
  bond::BondPair pair = pair_of(p, i, j);
  if (c.damping_ratio > 0.0) {
    // Two-body reduced mass and inertia for the damping terms: m* = 1/(1/m_i + 1/m_j).
    pair.effective_mass = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
    pair.effective_inertia = 1.0 / (p.inv_inertia[i] + p.inv_inertia[j]);
  }
  bond::BondStresses stresses;
  return bond::parallel_bond_step(c, pair, dt, b.state[k], load, stresses);
}

// Bonds k0 and k1: both in the two lanes when neither is damped nor breaks, else one after
// the other (bitwise the same loads either way).
inline void bond_step2(BondStore& b, const ParticleStore& p, std::size_t k0, std::size_t k1, double dt, bond::BondLoad& l0, bond::BondLoad& l1) {
  const bond::BondConstants& c0 = b.constants[k0];
  const bond::BondConstants& c1 = b.constants[k1];
  if (!(c0.damping_ratio > 0.0) && !(c1.damping_ratio > 0.0) &&
      bond::parallel_bond_step2(c0, c1, pair_of(p, b.index_a[k0], b.index_b[k0]), pair_of(p, b.index_a[k1], b.index_b[k1]), dt, b.state[k0],
                                b.state[k1], l0, l1)) {
    b.failure[k0] = bond::BondFailure::none;
    b.failure[k1] = bond::BondFailure::none;
    return;
  }
  b.failure[k0] = bond_step(b, p, k0, dt, l0);
  b.failure[k1] = bond_step(b, p, k1, dt, l1);
}

// Bonds [begin, end): each one's loads straight onto its two particles, in store order, two
// bonds at a time in the lanes.
inline void run_bonds(BondStore& b, ParticleStore& p, std::size_t begin, std::size_t end, double dt) {
  auto add = [&](std::size_t k, const bond::BondLoad& load) {
    const Index i = b.index_a[k], j = b.index_b[k];
    p.force[i] += load.force_i;
    p.torque[i] += load.torque_i;
    p.force[j] += Vec3(-load.force_i);
    p.torque[j] += load.torque_j;
  };
  std::size_t k = begin;
  for (; k + 1 < end; k += 2) {
    bond::BondLoad l0, l1;
    bond_step2(b, p, k, k + 1, dt, l0, l1);
    add(k, l0);
    add(k + 1, l1);
  }
  if (k < end) {
    bond::BondLoad l0;
    b.failure[k] = bond_step(b, p, k, dt, l0);
    add(k, l0);
  }
}

}  // namespace

void BondStore::bucket_by_slab(std::span<const std::uint32_t> slab_start) {
  const std::size_t m = size();
  const std::size_t slabs = slab_start.empty() ? 0 : slab_start.size() - 1;
  // Home slab of each bond: that of its lower particle, when the other lies in the same slab
  // or the next; else `slabs` (far).
  std::vector<std::uint32_t> home(m);
  slab_bond_start.assign(slabs + 2, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t sa = slab_of(slab_start, index_a[k]), sb = slab_of(slab_start, index_b[k]);
    const std::size_t lo = std::min(sa, sb), hi = std::max(sa, sb);
    home[k] = static_cast<std::uint32_t>((hi < slabs && hi <= lo + 1) ? lo : slabs);
    ++slab_bond_start[home[k] + 1];
  }
  for (std::size_t s = 0; s <= slabs; ++s) slab_bond_start[s + 1] += slab_bond_start[s];
  // The store itself in home order (stable: bonds keep their order within a slab), so the
  // pass reads the bonds' data in sequence; usually only a few bonds change slab between
  // rebuilds, and none when nothing moved.
  std::vector<std::uint32_t> order(m);
  {
    std::vector<std::uint32_t> fill(slab_bond_start.begin(), slab_bond_start.end() - 1);
    for (std::size_t k = 0; k < m; ++k) order[fill[home[k]]++] = static_cast<std::uint32_t>(k);
  }
  bool identity = true;
  for (std::size_t k = 0; k < m && identity; ++k) identity = order[k] == k;
  if (!identity) {
    permute(order);
    build_rows(row_offset.empty() ? 0 : row_offset.size() - 1);
  }
  slab_bond_start.pop_back();  // [slabs] .. m are the far bonds
  bucketed = true;
}

std::size_t bond_pass(BondStore& b, ParticleStore& p, double dt, std::span<const std::uint32_t> slab_start, std::vector<double>* share_speed) {
  const std::size_t m = b.size();
  if (m == 0) return 0;
  const std::size_t n = p.size();
  if (!b.bucketed) b.bucket_by_slab(slab_start);
  // Bonds by the slab of their lower particle, the other particle in the same slab or the
  // next: the bonds of even slabs, then those of odd slabs, write to disjoint particles
  // within each phase (as the contact pass's rows do), so a thread takes the slabs that start
  // in its share of the particles and adds the loads directly. The shares balance the bonds
  // (slab_phases.hpp), not the contacts: a plant or a fibre bed has them in other places.
  // Every particle gets its loads in the same order for any thread count: phase by phase,
  // each slab's bonds in store order, then the few bonds spanning more slabs, serially.
  const std::size_t slabs = b.slab_bond_start.size() - 1;
  auto run_slab = [&](std::size_t s) { run_bonds(b, p, b.slab_bond_start[s], b.slab_bond_start[s + 1], dt); };
  if (omp_get_max_threads() == 1 || (m < parallel_threshold && n < parallel_threshold)) {
    for (std::size_t parity = 0; parity < 2; ++parity)
      for (std::size_t s = parity; s < slabs; s += 2) run_slab(s);
  } else {
    const auto threads = static_cast<std::size_t>(omp_get_max_threads());
    std::vector<double> cost(slabs);
    for (std::size_t s = 0; s < slabs; ++s) cost[s] = b.slab_bond_start[s + 1] - b.slab_bond_start[s];
    std::vector<double> equal;
    std::vector<double>& speed = share_speed ? *share_speed : equal;
    if (speed.size() != threads) speed.assign(threads, 1.0);
    const std::vector<std::size_t> split = balanced_split(slab_start.first(slabs + 1), cost, threads, n, speed);
    std::vector<PerThread<double>> busy(split.size() - 1);
    slab_phases(slab_start.first(slabs + 1), split, [&](std::size_t s, std::size_t me) {
      const double start = omp_get_wtime();
      run_slab(s);
      busy[me].value += omp_get_wtime() - start;
    });
    update_share_speeds(split, slab_start.first(slabs + 1), cost, values_of(busy), speed);
  }
  run_bonds(b, p, b.slab_bond_start[slabs], m, dt);  // the far bonds
  std::size_t broken = 0;
  for (std::size_t k = 0; k < m; ++k) broken += b.failure[k] != bond::BondFailure::none ? 1 : 0;
  return broken;
}

}  // namespace flail
