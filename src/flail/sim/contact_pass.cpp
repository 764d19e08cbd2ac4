// The contact pass of Simulation: walls, then pairs, row by row, with the scenario's contact
// law compiled in (contact/laws.hpp), and the threads' shares of the rows.
#include "flail/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "flail/contact/laws.hpp"
#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/core/parallel.hpp"
#include "flail/core/rng.hpp"
#include "flail/create/fill.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/geometry/triangle_contact.hpp"
#include "flail/neighbour/slab_phases.hpp"
#include "flail/sim/factory.hpp"

namespace flail {

// Contacts of particle i with the walls. Writes only to particle i.
template <class Law>
[[gnu::always_inline]] inline void Simulation::wall_contacts(const Law& law, std::size_t i, ForceTally& tally) {
  ParticleStore& p = particles_;
  const double dt = dt_;
  const bool type_c = contact_.settings.type_c;
  const double r = p.radius[i];
  for (std::uint32_t k = contact_.walls.row_offset[i]; k < contact_.walls.row_offset[i + 1]; ++k) {
    const WallElement& w = elements_[contact_.walls.element[k]];
    Vec3 normal = Vec3::UnitZ();
    const double dist = wall_distance(w, p.position[i], normal);
    const double overlap = r - dist;
    if (overlap <= 0.0) {
      contact_.walls.tangential_history[k].setZero();
      if (type_c) contact_.walls.rolling_history[k].setZero();
      continue;
    }
    const double lever = r - overlap;  // contact point on the wall surface
    const Vec3 v_rel = p.velocity[i] - lever * p.angular_velocity[i].cross(normal);
    const PairParameters& pp = materials_.pair(p.material[i], w.material);
    const auto res = law(pp, r, 1.0 / damping_inverse_mass(i, normal, pp.effective_youngs, r, overlap), normal, overlap, v_rel, dt,
                         contact_.walls.tangential_history[k]);
    add_wall_loads(i, pp, res, normal, lever, p.angular_velocity[i], type_c ? &contact_.walls.rolling_history[k] : nullptr);
    ++tally.wall_contacts;
    const double fraction = overlap / r;
    if (fraction > tally.worst.fraction) tally.worst.set_wall(fraction, p.id[i], w.wall);
  }
}

struct Simulation::PairPass {
  const Vec3* x;
  const Vec3* v;
  const Vec3* w;
  Vec3* f;
  Vec3* t;
  double* rr;
  const double* radius;
  const double* inv_m;
  const MaterialIndex* material;
  const std::int32_t* body;
  const std::uint32_t* row;
  const Index* partner;
  Vec3* history;
  Vec3* rolling_history;  // type C only
  std::uint8_t* history_set;
  const PairParameters* pair_table;  // material_count x material_count
  std::size_t material_count;
  bool have_bodies, type_c, skip_bonded;
  double dt, eta_r;
  contact::LaneParameters<double> only_pair1;  // the one pair of one material, packed once
  contact::LaneParameters<simd::Lanes> only_pair2;
};

// One contact's results, for its loads on both particles.
struct Simulation::PairLoads {
  Vec3 history, force, n_cross_ft, normal;
  double lever_i, lever_j, normal_elastic, normal_stiffness, r_eff, overlap;
  const PairParameters* pair;
};

Simulation::PairPass Simulation::pair_pass() {
  ParticleStore& p = particles_;
  NeighbourList& list = search_.list();
  const PairParameters* pair_table = &materials_.pair(0, 0);  // particles exist, so materials do
  return {p.position.data(),
          p.velocity.data(),
          p.angular_velocity.data(),
          p.force.data(),
          p.torque.data(),
          p.rolling_resistance.data(),
          p.radius.data(),
          p.inv_mass.data(),
          p.material.data(),
          p.body.data(),
          list.row_offset.data(),
          list.partner.data(),
          list.tangential_history.data(),
          contact_.settings.type_c ? list.rolling_history.data() : nullptr,
          list.history_set.data(),
          pair_table,
          materials_.size(),
          !rigid_.empty(),
          contact_.settings.type_c,
          bonds_.skips_bonded_contacts(),
          dt_,
          contact_.settings.rolling_damping_ratio,
          contact::lane_parameters(*pair_table),
          contact::lane_parameters(*pair_table, *pair_table)};
}

// A contact's loads: its history kept, force and tangential torque on both particles, rolling
// resistance (standard) or torque (type C), the tally and the worst overlap.
[[gnu::always_inline]] inline void Simulation::add_pair_loads(const PairPass& pass, const FoundPair& c, const PairLoads& loads, ForceTally& tally) {
  const ParticleStore& p = particles_;
  const double* __restrict radius = pass.radius;
  Vec3* __restrict f = pass.f;
  Vec3* __restrict t = pass.t;
  const Index i = c.i, j = c.j;
  const std::uint32_t k = c.k;
  pass.history[k] = loads.history;
  pass.history_set[k] = 1;
  f[i] += loads.force;
  f[j] -= loads.force;
  const double li = loads.lever_i, lj = loads.lever_j;
  t[i] -= li * loads.n_cross_ft;
  t[j] -= lj * loads.n_cross_ft;
  const PairParameters& q = *loads.pair;
  if (q.rolling_friction > 0.0) {
    if (!pass.type_c) {
      pass.rr[i] += contact::standard_rolling_magnitude(q.rolling_friction, loads.normal_elastic, li);
      pass.rr[j] += contact::standard_rolling_magnitude(q.rolling_friction, loads.normal_elastic, lj);
    } else {
      const double ii = p.inertia(i) + p.mass(i) * radius[i] * radius[i];
      const double ij = p.inertia(j) + p.mass(j) * radius[j] * radius[j];
      const double rolling_inertia = 1.0 / (1.0 / ii + 1.0 / ij);
      const Vec3 m = contact::type_c_rolling_torque(q.rolling_friction, loads.normal_stiffness, loads.normal_elastic, loads.r_eff, rolling_inertia,
                                                    pass.eta_r, loads.normal, pass.w[i] - pass.w[j], pass.dt, pass.rolling_history[k]);
      t[i] += m;
      t[j] -= m;
    }
  }
  ++tally.contacts;
  const double smaller = std::min(radius[i], radius[j]);
  const double dn = loads.overlap;
  if (dn > tally.worst.fraction * smaller)
    tally.worst.set_pair(std::max(tally.worst.fraction, dn / smaller), p.id[i], p.id[j]);  // divides only for a new worst
}

template <class T, class Law>
[[gnu::always_inline]] inline void Simulation::lane_contacts(const Law& law, const PairPass& pass, const FoundPair* c, ForceTally& tally) {
  using namespace simd;
  using contact::LaneContact, contact::LaneParameters, contact::lane_parameters;
  constexpr int lanes = std::is_same_v<T, double> ? 1 : 2;
  const Vec3* __restrict x = pass.x;
  const Vec3* __restrict v = pass.v;
  const Vec3* __restrict w = pass.w;
  Vec3* __restrict history = pass.history;
  auto gather = [&](const double* field) {
    if constexpr (lanes == 1)
      return T{field[c[0].i]};
    else
      return T{field[c[0].i], field[c[1].i]};
  };
  auto gather_j = [&](const double* field) {
    if constexpr (lanes == 1)
      return T{field[c[0].j]};
    else
      return T{field[c[0].j], field[c[1].j]};
  };
  auto gather3 = [&](const Vec3* field, bool partner_side) {
    if constexpr (lanes == 1)
      return v3(field[partner_side ? c[0].j : c[0].i]);
    else
      return v3(field[partner_side ? c[0].j : c[0].i], field[partner_side ? c[1].j : c[1].i]);
  };
  // One material: one pair of parameters, packed once for the pass.
  const PairParameters* pp[lanes];
  LaneParameters<T> params;
  if (pass.material_count == 1) {
    for (int l = 0; l < lanes; ++l) pp[l] = pass.pair_table;
    if constexpr (lanes == 1)
      params = pass.only_pair1;
    else
      params = pass.only_pair2;
  } else {
    for (int l = 0; l < lanes; ++l)
      pp[l] = &pass.pair_table[static_cast<std::size_t>(pass.material[c[l].i]) * pass.material_count + pass.material[c[l].j]];
    if constexpr (lanes == 1)
      params = lane_parameters(*pp[0]);
    else
      params = lane_parameters(*pp[0], *pp[1]);
  }
  const T ri = gather(pass.radius), rj = gather_j(pass.radius);
  const V3<T> d = gather3(x, false) - gather3(x, true);
  const T reach = ri + rj;
  const T dist = lane_sqrt(dot(d, d));
  const V3<T> n = (1.0 / dist) * d;
  const T overlap = reach - dist;
  const T lever_i = ri - 0.5 * overlap;
  const T lever_j = rj - 0.5 * overlap;
  const V3<T> v_rel = (gather3(v, false) - gather3(v, true)) - cross(lever_i * gather3(w, false) + lever_j * gather3(w, true), n);
  // R* = ri rj / (ri + rj) and m* = 1 / (1/mi + 1/mj) from one division; a member of a
  // rigid body opposes the mass its body has at the contact point, along n.
  T inv_m_sum = gather(pass.inv_m) + gather_j(pass.inv_m);
  auto at = [](const T& value, int l) {
    if constexpr (lanes == 1)
      return value;
    else
      return value[l];
  };
  auto at3 = [](const V3<T>& value, int l) {
    if constexpr (lanes == 1)
      return vec3(value);
    else
      return lane(value, l);
  };
  if (pass.have_bodies) {
    for (int l = 0; l < lanes; ++l) {
      const Vec3 nl = at3(n, l);
      const double rl = at(ri, l) * at(rj, l) / at(reach, l), ol = at(overlap, l);
      const double e_star = pp[l]->effective_youngs;
      const double sum = damping_inverse_mass(c[l].i, nl, e_star, rl, ol) + damping_inverse_mass(c[l].j, nl, e_star, rl, ol);
      if constexpr (lanes == 1)
        inv_m_sum = sum;
      else
        inv_m_sum[l] = sum;
    }
  }
  const T inv_rm = 1.0 / (reach * inv_m_sum);
  const T r_eff = ri * rj * inv_m_sum * inv_rm;
  const T m_eff = reach * inv_rm;
  V3<T> h;
  if constexpr (lanes == 1)
    h = v3(history[c[0].k]);
  else
    h = v3(history[c[0].k], history[c[1].k]);
  const LaneContact<T> res = law(params, r_eff, m_eff, n, overlap, v_rel, pass.dt, h);
  const V3<T> n_cross_ft = cross(n, res.tangential);
  for (int l = 0; l < lanes; ++l)
    add_pair_loads(pass, c[l],
                   {at3(h, l), at3(res.force, l), at3(n_cross_ft, l), at3(n, l), at(lever_i, l), at(lever_j, l), at(res.normal_elastic, l),
                    at(res.normal_stiffness, l), at(r_eff, l), at(overlap, l), pp[l]},
                   tally);
}

// The pruned pass: the pairs the last full pass kept; every other candidate is apart. The
// partners are scattered over two slabs: their positions and radii are prefetched eight pairs
// ahead.
template <class Tested>
[[gnu::always_inline]] inline void Simulation::scan_near(const PairPass& pass, const std::vector<NearPair>& near, Tested& tested) {
  const Vec3* __restrict x = pass.x;
  const double* __restrict radius = pass.radius;
  const NearPair* const first = near.data();
  const std::size_t count = near.size();
  for (std::size_t q = 0; q < count; ++q) {
    if (q + 8 < count) {
      __builtin_prefetch(&x[first[q + 8].j]);
      __builtin_prefetch(&radius[first[q + 8].j]);
    }
    const NearPair* e = first + q;
    const Index i = e->i;
    const std::uint32_t k = e->k;
    const Index j = e->j;
    const Vec3 d = x[i] - x[j];
    const double reach = radius[i] + radius[j];
    tested(i, j, k, d.squaredNorm() < reach * reach ? 1u : 0u);
  }
}

// Contacts of the rows of particles [begin, end): walls, then pairs (the contact law and
// rolling friction). Writes to the row's particles and their partners.
template <class Law>
void Simulation::pair_rows_with(const Law& law, Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan) {
  if (begin >= end) return;
  const PairPass pass = pair_pass();
  // Raw pointers (see step()): stops the compiler reloading base addresses per pair.
  const Vec3* __restrict x = pass.x;
  const Vec3* __restrict v = pass.v;
  const Vec3* __restrict w = pass.w;
  Vec3* __restrict f = pass.f;
  Vec3* __restrict t = pass.t;
  const double* __restrict radius = pass.radius;
  const std::int32_t* __restrict body = pass.body;
  const std::uint32_t* __restrict row = pass.row;
  const Index* __restrict partner = pass.partner;
  Vec3* __restrict history = pass.history;
  Vec3* __restrict rolling_history = pass.rolling_history;
  std::uint8_t* __restrict history_set = pass.history_set;
  const bool type_c = pass.type_c, skip_bonded = pass.skip_bonded;
  // Two passes. A tight pass over each row's candidate partners keeps the touching ones (most
  // candidates are apart; the pass holds few values, so nothing spills to the stack) in a
  // buffer that spans rows. The contact law then runs on the buffer two contacts at a time,
  // one per SSE2 lane (a row seldom has two contacts; its square roots and divisions are most
  // of a contact's cost), and the loads are added in buffer order. The buffer fills and
  // empties at the same contacts for any thread count (pair_rows runs on whole slabs), and a
  // contact's loads are bitwise the same in either lane or alone: the sums do not depend on
  // the thread count.
  constexpr std::size_t capacity = 64;
  FoundPair found[capacity];
  std::size_t pending = 0;
  auto flush = [&] {
    std::size_t q = 0;
    for (; q + 1 < pending; q += 2) {
      if (q + 5 < pending) {  // the partners' loads and stores of the pair after next
        for (std::size_t a = q + 4; a < q + 6; ++a) {
          const Index j = found[a].j;
          __builtin_prefetch(&f[j], 1);
          __builtin_prefetch(&t[j], 1);
          __builtin_prefetch(&v[j]);
          __builtin_prefetch(&w[j]);
          __builtin_prefetch(&history[found[a].k], 1);
        }
      }
      lane_contacts<simd::Lanes>(law, pass, found + q, tally);
    }
    if (q < pending) lane_contacts<double>(law, pass, found + q, tally);
    pending = 0;
  };
  // The touching test is a 0/1 count, not a branch (about a quarter of the candidates touch,
  // in no learnable order); rows that may hold excluded pairs (rigid members, intact bonds)
  // take the scan with the exclusion test, the others the scan without it.
  auto forget = [&](std::uint32_t k) {  // the contact opened: its history is forgotten
    history[k].setZero();
    if (type_c) rolling_history[k].setZero();
    history_set[k] = 0;
  };
  // A tested candidate: into the buffer if touching (a 0/1 count), its history forgotten if
  // the contact opened.
  auto tested = [&](Index i, Index j, std::uint32_t k, std::uint32_t touching) {
    found[pending] = {i, j, k};  // kept only when touching
    pending += touching;
    if (history_set[k] > touching) forget(k);
    if (pending == capacity) flush();
  };
  // Walls first, then the pairs: the same order whichever scan runs. Only the particles
  // with wall candidates are visited.
  for (auto r = std::lower_bound(contact_.walls.rows.begin(), contact_.walls.rows.end(), begin); r != contact_.walls.rows.end() && *r < end; ++r)
    wall_contacts(law, *r, tally);
  if (scan == PairScan::near) {
    scan_near(pass, near, tested);
    flush();
    return;
  }
  // The full scan; with `keep`, the pairs closer than the margin (excluded ones left out) are
  // kept for the pruned passes, through a small buffer appended without a branch.
  const double margin = contact_.near.margin;
  NearPair kept[capacity];
  std::size_t kept_count = 0;
  if (scan == PairScan::full_and_keep_near) near.clear();
  for (Index i = begin; i < end; ++i) {
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const std::int32_t bi = body[i];
    // Members of one rigid body do not collide; an intact bond carries its pair (neither is
    // listed by a rebuild; lists read from older checkpoints may still hold them).
    auto rows = [&]<bool exclusions, bool keep>() {
      for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
        const Index j = partner[k];
        const Vec3 d = xi - x[j];
        const double reach = ri + radius[j];
        const double d_sq = d.squaredNorm();
        std::uint32_t touching = d_sq < reach * reach ? 1u : 0u;
        std::uint32_t close = 0;
        if constexpr (keep) close = d_sq < (reach + margin) * (reach + margin) ? 1u : 0u;
        if constexpr (exclusions) {
          if ((keep ? close : touching) && ((bi >= 0 && body[j] == bi) || (skip_bonded && bonds_.store.joins(i, j)))) touching = close = 0;
        }
        tested(i, j, k, touching);
        if constexpr (keep) {
          kept[kept_count] = {i, k, j};
          kept_count += close;
          if (kept_count == capacity) {
            near.insert(near.end(), kept, kept + capacity);
            kept_count = 0;
          }
        }
      }
    };
    const bool exclusions = bi >= 0 || skip_bonded;
    if (scan == PairScan::full_and_keep_near)
      exclusions ? rows.template operator()<true, true>() : rows.template operator()<false, true>();
    else
      exclusions ? rows.template operator()<true, false>() : rows.template operator()<false, false>();
  }
  if (scan == PairScan::full_and_keep_near) near.insert(near.end(), kept, kept + kept_count);
  flush();
}

void Simulation::pair_rows(Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan) {
  contact_.settings.law.with_law([&](const auto& law) { pair_rows_with(law, begin, end, tally, near, scan); });
}

// The threads' shares of the particles for this step's contact pass and the next sweep
// (slab_phases.hpp): the work of each slab estimated from its particles, candidate pairs and
// the contacts it had at the last pass. (The bond pass balances its bonds by itself.)
void Simulation::balance_threads(bool pruned) {
  shares_.balance(search_.list(), particles_.size(), static_cast<std::size_t>(omp_get_max_threads()), pruned ? &contact_.near : nullptr);
}

std::vector<std::size_t> Simulation::thread_split() const {
  return shares_.current(particles_.size(), static_cast<std::size_t>(omp_get_max_threads()));
}

// Contact forces and torques of the current positions. Forces, torques and rolling sums
// must be zero on entry.
void Simulation::compute_forces() {
  const std::size_t n = particles_.size();
  const auto& slab_start = search_.list().slab_start;
  ForceTally total;
  // A pruned pass while the near lists are valid and no gap can have closed by the margin
  // (with a tenth of it spare for round-off), else a full one that builds them again.
  const std::size_t lists = n < parallel_threshold ? 1 : search_.list().slab_count();
  const bool prune = rigid_.empty() && contact_.near.margin > 0.0;
  const bool use_near = contact_.near.usable(prune, lists);
  const PairScan scan = use_near ? PairScan::near : prune ? PairScan::full_and_keep_near : PairScan::full;
  if (use_near) {
    ++contact_.counts.pruned;
    contact_.counts.pruned_tests += contact_.near.tests();
  } else {
    ++contact_.counts.full;
    contact_.near.start_full(prune, lists);
  }
  std::vector<NearPair> none;  // no near lists kept
  if (n < parallel_threshold) {
    pair_rows(0, static_cast<Index>(n), total, prune ? contact_.near.lists[0] : none, scan);
  } else {
    // Even slabs, then odd slabs (slab_phases.hpp), each thread on its own share of the
    // particles, the share it sweeps at the next step; the tallies merged in thread order.
    balance_threads(use_near);
    const std::vector<std::size_t>& split = shares_.split();
    std::vector<PerThread<ForceTally>> tallies(split.size() - 1);
    std::vector<PerThread<double>> busy(split.size() - 1);
    slab_phases(slab_start, split, [&](std::size_t s, std::size_t me) {
      ForceTally& mine = tallies[me].value;
      const std::size_t before = mine.contacts + mine.wall_contacts;
      const double start = omp_get_wtime();
      pair_rows(slab_start[s], slab_start[s + 1], mine, prune ? contact_.near.lists[s] : none, scan);
      busy[me].value += omp_get_wtime() - start;
      shares_.slab_contacts(s) = static_cast<std::uint32_t>(mine.contacts + mine.wall_contacts - before);
    });
    for (const auto& t : tallies) total.merge(t.value);
    shares_.measured(slab_start, values_of(busy));
  }
  health_.record_pass(total.contacts, total.wall_contacts + mesh_.contact_count, total.worst, mesh_.worst);
  mesh_.worst = WorstOverlap{};
}

}  // namespace flail
