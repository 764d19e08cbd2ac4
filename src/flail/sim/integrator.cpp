// The integrator sweep of Simulation (ARCHITECTURE.md, step 1): the rigid bodies, then the
// free particles, kicked and drifted (velocity Verlet written as leapfrog), their loads
// cleared; the bounds of the rebuild criterion that the sweep's speeds give.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <omp.h>

#include "flail/contact/rolling_friction.hpp"
#include "flail/core/lanes.hpp"
#include "flail/sim/simulation.hpp"

namespace flail {

// Rigid bodies first: they read and clear their members' forces and place them. Each body
// writes only its own members, so bodies run in parallel with the same results. The members
// skip the particle sweep: each body bounds its members' |v - u| for the rebuild criterion
// and says whether its state is finite.
Simulation::Sweep Simulation::advance_bodies(double span) {
  ParticleStore& p = particles_;
  const double dt = dt_;
  const Vec3 g = scenario_.gravity;
  double body_fastest = 0.0;
  std::vector<RigidBody>& bodies = rigid_.bodies;
  std::size_t bad_body = bodies.size();
  if (!bodies.empty()) {
    const auto nb = static_cast<std::ptrdiff_t>(bodies.size());
    const bool gather = rigid_.stiffness_pending;
    if (gather) rigid_.body_stiffness.resize(bodies.size());
    auto advance = [&](std::size_t k) {
      return advance_rigid_body(bodies[k], p, index_by_id_, span, dt, g, bounds_.reference_velocity, gather ? &rigid_.member_stiffness : nullptr,
                                gather ? &rigid_.body_stiffness[k] : nullptr);
    };
    if (p.size() < parallel_threshold || nb < 8) {
      for (std::size_t k = 0; k < bodies.size(); ++k) {
        const double bound = advance(k);
        if (!(bound >= 0.0)) bad_body = std::min(bad_body, k);
        body_fastest = std::max(body_fastest, bound);
      }
    } else {
#pragma omp parallel for schedule(static) reduction(max : body_fastest) reduction(min : bad_body)
      for (std::ptrdiff_t k = 0; k < nb; ++k) {
        const double bound = advance(static_cast<std::size_t>(k));
        if (!(bound >= 0.0)) bad_body = std::min(bad_body, static_cast<std::size_t>(k));
        body_fastest = std::max(body_fastest, bound);
      }
    }
    rigid_.stiffness_pending = false;
  }
  return {body_fastest, bad_body};
}

// Kick and drift of the free particles [begin, end); returns the largest squared |v - u| and
// records a non-finite particle (NaN and infinities propagate into the sums; the culprit is
// searched only when one is found). The pointers are locals: Eigen's vector stores may alias
// anything, so pointers read through a member would be loaded again after every store
// (measured: the sweep was a third of the settling run).
double Simulation::sweep_range(std::size_t begin, std::size_t end, double span, std::size_t& first_bad) {
  ParticleStore& p = particles_;
  Vec3* __restrict xs = p.position.data();
  Vec3* __restrict vs = p.velocity.data();
  Vec3* __restrict ws = p.angular_velocity.data();
  Vec3* __restrict fs = p.force.data();
  Vec3* __restrict ts = p.torque.data();
  double* __restrict rs = p.rolling_resistance.data();
  const double* __restrict im = p.inv_mass.data();
  const double* __restrict ii = p.inv_inertia.data();
  const std::int32_t* __restrict body = p.body.data();
  const Vec3 gravity = scenario_.gravity;
  const Vec3 u = bounds_.reference_velocity;
  const double kick = span, drift = dt_;
  double fastest = 0.0;
  Vec3 sum_x = Vec3::Zero(), sum_v = Vec3::Zero(), sum_w = Vec3::Zero();
  auto rolling = [&](std::size_t i) {
    if (rs[i] > 0.0) ts[i] += contact::sphere_rolling_torque(rs[i], ws[i], ts[i], ii[i], kick);
  };
  auto one = [&](std::size_t i) {
    if (body[i] >= 0) return;  // members move with their body, which bounds their speed
    rolling(i);
    vs[i] += kick * (im[i] * fs[i] + gravity);
    ws[i] += (kick * ii[i]) * ts[i];
    xs[i] += drift * vs[i];
    fs[i].setZero();
    ts[i].setZero();
    rs[i] = 0.0;
    fastest = std::max(fastest, (vs[i] - u).squaredNorm());
    sum_x += xs[i];
    sum_v += vs[i];
    sum_w += ws[i];
  };
  // Two free particles at a time: their six coordinates of a field are three SSE2 registers,
  // and each coordinate gets the same IEEE operations in the same order as in one(), so the
  // results are bitwise those of one() whichever particles are paired.
  using simd::Lanes;
  auto load = [](const double* a) {
    Lanes r;
    std::memcpy(&r, a, sizeof r);
    return r;
  };
  auto store = [](double* a, const Lanes& r) { std::memcpy(a, &r, sizeof r); };
  const Lanes k2 = {kick, kick}, d2 = {drift, drift}, zero = {0.0, 0.0};
  const Lanes g0 = {gravity.x(), gravity.y()}, g1 = {gravity.z(), gravity.x()}, g2 = {gravity.y(), gravity.z()};
  Lanes fastest2 = zero, check = zero;
  const Lanes u0 = {u.x(), u.y()}, u1 = {u.z(), u.x()}, u2 = {u.y(), u.z()};
  std::size_t pair = begin;
  for (; pair + 1 < end; pair += 2) {
    const std::size_t i = pair;
    if (!((body[i] & body[i + 1]) < 0)) {  // not both free
      one(i);
      one(i + 1);
      continue;
    }
    rolling(i);
    rolling(i + 1);
    double* X = xs[i].data();
    double* V = vs[i].data();
    double* W = ws[i].data();
    double* F = fs[i].data();
    double* T = ts[i].data();
    const Lanes m = load(im + i), m0 = simd::shuffle<0, 0>(m, m), m2 = simd::shuffle<1, 1>(m, m);
    const Lanes s = k2 * load(ii + i), s0 = simd::shuffle<0, 0>(s, s), s2 = simd::shuffle<1, 1>(s, s);
    const Lanes v0 = load(V) + k2 * (m0 * load(F) + g0);
    const Lanes v1 = load(V + 2) + k2 * (m * load(F + 2) + g1);
    const Lanes v2 = load(V + 4) + k2 * (m2 * load(F + 4) + g2);
    const Lanes w0 = load(W) + s0 * load(T), w1 = load(W + 2) + s * load(T + 2), w2 = load(W + 4) + s2 * load(T + 4);
    const Lanes x0 = load(X) + d2 * v0, x1 = load(X + 2) + d2 * v1, x2 = load(X + 4) + d2 * v2;
    store(V, v0), store(V + 2, v1), store(V + 4, v2);
    store(W, w0), store(W + 2, w1), store(W + 4, w2);
    store(X, x0), store(X + 2, x1), store(X + 4, x2);
    store(F, zero), store(F + 2, zero), store(F + 4, zero);
    store(T, zero), store(T + 2, zero), store(T + 4, zero);
    store(rs + i, zero);
    // |v - u|^2 of both as (x^2 + y^2) + z^2, as squaredNorm() sums a Vec3.
    const Lanes e0 = v0 - u0, e1 = v1 - u1, e2 = v2 - u2;
    const Lanes sq0 = e0 * e0, sq1 = e1 * e1, sq2 = e2 * e2;
    const Lanes sq = (simd::shuffle<0, 3>(sq0, sq1) + simd::shuffle<1, 2>(sq0, sq2)) + simd::shuffle<0, 3>(sq1, sq2);
    fastest2 = fastest2 < sq ? sq : fastest2;
    check += ((x0 + x1) + (x2 + v0)) + ((v1 + v2) + (w0 + (w1 + w2)));
  }
  if (pair < end) one(pair);
  fastest = std::max({fastest, fastest2[0], fastest2[1]});
  if (!(sum_x + sum_v + sum_w).allFinite() || !std::isfinite(check[0] + check[1])) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!xs[i].allFinite() || !vs[i].allFinite() || !ws[i].allFinite()) {
        first_bad = std::min(first_bad, i);
        break;
      }
    }
  }
  return fastest;
}

// The sweep of every particle: the bodies, then the free particles in the threads' shares of
// the last force pass (balance_threads()), so each thread sweeps the particles whose
// contacts it computed. Returns the largest squared |v - u| of all and the first non-finite
// particle (the size when none).
Simulation::Sweep Simulation::sweep(double span) {
  const std::size_t n = particles_.size();
  Sweep bodies;
  std::size_t bad_body = rigid_.bodies.size();
  if (!rigid_.empty()) {
    bodies = advance_bodies(span);
    bad_body = bodies.first_bad;
  }
  double fastest_sq = 0.0;  // of the velocities' deviation from u
  std::size_t first_bad = n;
  if (n < parallel_threshold) {
    fastest_sq = sweep_range(0, n, span, first_bad);
  } else {
    const std::vector<std::size_t> share = thread_split();
#pragma omp parallel reduction(max : fastest_sq) reduction(min : first_bad)
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t shares = share.size() - 1;
      if (team == shares) {
        fastest_sq = sweep_range(share[me], share[me + 1], span, first_bad);
      } else {
        fastest_sq = sweep_range(n * me / team, n * (me + 1) / team, span, first_bad);
      }
    }
  }
  fastest_sq = std::max(fastest_sq, bodies.fastest_sq * bodies.fastest_sq);
  if (bad_body < rigid_.bodies.size())
    first_bad = std::min(first_bad, static_cast<std::size_t>(index_by_id_[rigid_.bodies[bad_body].members.front()]));
  return {fastest_sq, first_bad};
}

// The rebuild criterion's bounds after a sweep whose largest squared |v - u| was fastest_sq;
// true when the lists must be built again.
bool Simulation::advance_rebuild_bounds(double fastest_sq) {
  const double pair_limit = 0.5 * search_.settings().skin, wall_limit = search_.settings().skin;
  ParticleStore& p = particles_;
  // Rebuild criterion (neighbour_list.hpp): the pairs' list holds while the displacements
  // since the build stay within skin/2 of a vector common to all (bounds_.spread), the walls'
  // lists while no particle moved a whole skin (bounds_.wall: they list the elements within
  // radius + skin). This step moved each particle by v dt, which lies within `spread` of the
  // common u dt (u: the reference velocity, fixed at the build), and within |u| dt + spread
  // of where it was. The exact test, which reads every particle's position at the build,
  // runs only once a bound passes its limit, and then tightens both.
  const RebuildBounds::Step moved_by = bounds_.advance(std::sqrt(fastest_sq), dt_);
  contact_.near.drift += 2.0 * moved_by.spread;  // two particles closing on each other
  mesh_.near.particle_bound += moved_by.furthest;
  bool moved = false;
  if (bounds_.exceeded(pair_limit, wall_limit)) {
    const Displacements d = search_.displacements(p);
    bounds_.spread = d.spread;
    bounds_.wall = d.largest;
    moved = bounds_.exceeded(pair_limit, wall_limit);
  }
  return moved;
}

}  // namespace flail
