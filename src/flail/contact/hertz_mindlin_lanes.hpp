#pragma once
// Hertz-Mindlin (no slip) for sphere pairs, written once for T = double (one contact) or
// T = simd::Lanes (two contacts, one per SSE2 lane). The same IEEE operations in the same order
// as contact::hertz_mindlin (hertz_mindlin.hpp), with the branches as lane selects, so a
// contact's force is bitwise the same whether it is computed alone or beside another
// (tests/unit/test_hertz_mindlin.cpp checks both). The pair pass computes its contacts two at
// a time with it: the square roots and divisions, most of a contact's cost, then serve two.
#include "flail/core/lanes.hpp"
#include "flail/material/material.hpp"

namespace flail::contact {

template <class T>
struct LaneParameters {
  T youngs, shear, damping, tangential_scale, friction;  // E*, G*, damping factor, sqrt(St/Sn), mu_s
};

inline LaneParameters<double> lane_parameters(const PairParameters& p) {
  return {p.effective_youngs, p.effective_shear, p.damping_factor, p.tangential_damping_scale, p.static_friction};
}
inline LaneParameters<simd::Lanes> lane_parameters(const PairParameters& a, const PairParameters& b) {
  using simd::Lanes;
  return {Lanes{a.effective_youngs, b.effective_youngs}, Lanes{a.effective_shear, b.effective_shear}, Lanes{a.damping_factor, b.damping_factor},
          Lanes{a.tangential_damping_scale, b.tangential_damping_scale}, Lanes{a.static_friction, b.static_friction}};
}

template <class T>
struct LaneContact {
  simd::V3<T> force;  // total contact force on the first sphere
  simd::V3<T> tangential;  // its tangential part
  T normal_elastic;  // Hertz force 4/3 E* a dn
  T normal_stiffness;  // Sn = 2 E* a
};

// As hertz_mindlin(): history in and out (rotated into the contact plane keeping its length,
// incremented by vt dt, capped at the Coulomb limit with the spring part rescaled).
template <class T>
[[gnu::always_inline]] inline LaneContact<T> hertz_mindlin_lanes(const LaneParameters<T>& p, T effective_radius, T effective_mass,
                                                                 const simd::V3<T>& normal, T overlap, const simd::V3<T>& relative_velocity,
                                                                 double dt, simd::V3<T>& history) {
  using namespace simd;
  LaneContact<T> r;
  const T contact_radius = lane_sqrt(effective_radius * overlap);
  const T normal_stiffness = 2.0 * p.youngs * contact_radius;
  const T tangential_stiffness = 8.0 * p.shear * contact_radius;
  const T normal_speed = dot(relative_velocity, normal);
  const T normal_elastic = (4.0 / 3.0) * p.youngs * contact_radius * overlap;
  const T normal_dashpot = p.damping * lane_sqrt(normal_stiffness * effective_mass);
  const T normal_total = normal_elastic + -normal_dashpot * normal_speed;

  // History into the contact plane, its length kept (where it had one and keeps one). The
  // factor is exactly 1 where there is nothing to rescale, so no select is needed after it.
  const T old_length_sq = dot(history, history);
  const V3<T> projected = history - dot(history, normal) * normal;
  const T new_length_sq = dot(projected, projected);
  const auto rescale = (old_length_sq > 0.0) & (new_length_sq > 0.0);
  const T factor = lane_sqrt(lane_select(rescale, old_length_sq, splat<T>(1.0)) / lane_select(rescale, new_length_sq, splat<T>(1.0)));
  const V3<T> tangential_velocity = relative_velocity - normal_speed * normal;
  const V3<T> spring_history = factor * projected + splat<T>(dt) * tangential_velocity;

  const V3<T> spring = -tangential_stiffness * spring_history;
  const T friction_limit = p.friction * lane_max(normal_total, splat<T>(0.0));
  const T limit_sq = friction_limit * friction_limit;
  const T spring_sq = dot(spring, spring);
  // Sliding (then spring_sq > limit_sq >= 0): the spring force at the Coulomb limit, the
  // history consistent with it. Its square root and divisions run only when a lane needs them
  // (most contacts stick): the selects below pick the same values either way.
  const auto sliding = spring_sq > limit_sq;
  V3<T> at_limit = spring;
  V3<T> capped_history = spring_history;
  if (any_lane(sliding)) {
    at_limit = (friction_limit / lane_sqrt(lane_select(sliding, spring_sq, splat<T>(1.0)))) * spring;
    capped_history = select(sliding, (-1.0 / tangential_stiffness) * at_limit, spring_history);
  }
  // Sticking: spring plus dashpot, capped at the limit as a whole.
  const V3<T> damped = spring - (normal_dashpot * p.tangential_scale) * tangential_velocity;
  const T damped_sq = dot(damped, damped);
  const auto over = damped_sq > limit_sq;
  V3<T> damped_capped = damped;
  if (any_lane(over)) damped_capped = select(over, (friction_limit / lane_sqrt(lane_select(over, damped_sq, splat<T>(1.0)))) * damped, damped);
  const V3<T> tangential = select(sliding, at_limit, damped_capped);
  history = capped_history;

  r.tangential = tangential;
  r.force = normal_total * normal + tangential;
  r.normal_elastic = normal_elastic;
  r.normal_stiffness = normal_stiffness;
  return r;
}

}  // namespace flail::contact
