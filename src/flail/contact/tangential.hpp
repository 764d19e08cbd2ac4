#pragma once
// The tangential part every contact law of contact/laws.hpp shares: a Coulomb-capped spring
// with history and a dashpot (Cundall & Strack 1979; Mindlin 1949 for the Hertz-Mindlin
// stiffness). Written once for T = double (one contact) or T = simd::Lanes (two, one per SSE2
// lane), with the branches as lane selects, so a contact's result is bitwise the same whether
// it is computed alone or beside another.
//
// History xi (the "tangential overlap"), each step:
//   1. frame rotation: the contact plane turns with n, so xi loses its normal component and
//      is rescaled to its previous length (Luding 2008; LAMMPS and MUSEN do the same; plain
//      projection would let the history shrink while a pair tumbles);
//   2. increment: xi += vt dt;
//   3. Coulomb cap: when the spring force kt|xi| exceeds mu_s |Fn| the contact slides: the
//      spring force is scaled down to mu_s |Fn|, xi is rescaled to match (xi = -Ft/kt) and the
//      viscous tangential term is dropped for that step (LIGGGHTS' choice, which keeps the
//      sliding force exactly at the Coulomb value). In a sticking step the damped total is
//      capped at mu_s |Fn| as well, so |Ft| <= mu_s |Fn| always holds.
#include <cmath>
#include <type_traits>

#include "flail/core/lanes.hpp"

namespace flail::contact {

template <class T>
using LaneMask = decltype(T{} > T{});

template <class T>
struct Tangential {
  simd::V3<T> force;  // on the first body of the pair
  LaneMask<T> sliding;  // the spring was at the Coulomb limit
};

// stiffness: kt; dashpot: the tangential viscous coefficient (N s/m); friction_limit:
// mu_s max(Fn, 0); tangential_velocity: vt = v_rel - (v_rel . n) n.
template <class T>
[[gnu::always_inline]] inline Tangential<T> coulomb_tangential(T stiffness, T dashpot, T friction_limit, const simd::V3<T>& normal,
                                                               const simd::V3<T>& tangential_velocity, double dt, simd::V3<T>& history) {
  using namespace simd;
  // History into the contact plane, its length kept (where it had one and keeps one). The
  // factor is exactly 1 where there is nothing to rescale, so no select is needed after it.
  const T old_length_sq = dot(history, history);
  const V3<T> projected = history - dot(history, normal) * normal;
  const T new_length_sq = dot(projected, projected);
  const auto rescale = (old_length_sq > 0.0) & (new_length_sq > 0.0);
  T factor;
  if constexpr (std::is_same_v<T, double>) {
    factor = rescale ? std::sqrt(old_length_sq / new_length_sq) : 1.0;  // one contact: the work only where it is needed
  } else {
    factor = lane_sqrt(lane_select(rescale, old_length_sq, splat<T>(1.0)) / lane_select(rescale, new_length_sq, splat<T>(1.0)));
  }
  const V3<T> spring_history = factor * projected + splat<T>(dt) * tangential_velocity;

  const V3<T> spring = -stiffness * spring_history;
  const T limit_sq = friction_limit * friction_limit;
  const T spring_sq = dot(spring, spring);
  if constexpr (std::is_same_v<T, double>) {
    // One contact (walls, meshes): the same operations as the lanes below, as branches, so
    // that a contact computes only the path it takes.
    if (spring_sq > limit_sq) {
      const V3<T> at_limit = (friction_limit / std::sqrt(spring_sq)) * spring;
      history = (-1.0 / stiffness) * at_limit;
      return {at_limit, true};
    }
    history = spring_history;
    const V3<T> damped = spring - dashpot * tangential_velocity;
    const T damped_sq = dot(damped, damped);
    if (damped_sq > limit_sq) return {(friction_limit / std::sqrt(damped_sq)) * damped, false};
    return {damped, false};
  }
  // Sliding (then spring_sq > limit_sq >= 0): the spring force at the Coulomb limit, the
  // history consistent with it. Its square root and divisions run only when a lane needs them
  // (most contacts stick): the selects below pick the same values either way.
  const auto sliding = spring_sq > limit_sq;
  V3<T> at_limit = spring;
  V3<T> capped_history = spring_history;
  if (any_lane(sliding)) {
    at_limit = (friction_limit / lane_sqrt(lane_select(sliding, spring_sq, splat<T>(1.0)))) * spring;
    capped_history = select(sliding, (-1.0 / stiffness) * at_limit, spring_history);
  }
  // Sticking: spring plus dashpot, capped at the limit as a whole.
  const V3<T> damped = spring - dashpot * tangential_velocity;
  const T damped_sq = dot(damped, damped);
  const auto over = damped_sq > limit_sq;
  V3<T> damped_capped = damped;
  if (any_lane(over)) damped_capped = select(over, (friction_limit / lane_sqrt(lane_select(over, damped_sq, splat<T>(1.0)))) * damped, damped);
  history = capped_history;
  return {select(sliding, at_limit, damped_capped), sliding};
}

}  // namespace flail::contact
