#pragma once
// Hertz-Mindlin (no slip) contact law, as EDEM defines it. Pure functions: the pair's
// kinematics, the mixed parameters and the tangential history in; force out. Written once as
// a template on the number type: T = double for one contact, T = simd::Lanes for two (the pair
// pass), with the branches as lane selects and the same IEEE operations in the same order, so
// a contact's force is bitwise the same whether it is computed alone or beside another
// (tests/unit/test_hertz_mindlin.cpp checks both).
//
// Sources: EDEM help "Hertz-Mindlin (no slip) Model"; Tsuji, Tanaka & Ishida (1992) for the
// damping; Mindlin (1949) for the tangential stiffness. See ../shared/reference/physics.md §1.
//
//   Fn_e = 4/3 E* sqrt(R*) dn^(3/2)                 normal elastic force
//   Sn   = 2 E* sqrt(R* dn),  St = 8 G* sqrt(R* dn) tangent normal / tangential stiffness
//   Fn_d = -2 sqrt(5/6) |beta| sqrt(Sn m*) vn       normal damping, vn = v_rel . n
//   Ft   = -St xi - 2 sqrt(5/6) |beta| sqrt(St m*) vt,  |Ft| <= mu_s |Fn|
//
// The tangential history and its Coulomb cap: contact/tangential.hpp. |Fn| is the total
// normal force clamped at zero (a damped contact that pulls has no friction).
#include <cmath>

#include "flail/contact/law_common.hpp"

namespace flail::contact {

// normal: unit vector from partner j to particle i; overlap > 0; relative_velocity: velocity
// of i's contact point minus j's contact point; history in and out.
template <class T>
[[gnu::always_inline]] inline LaneContact<T> hertz_mindlin_lanes(const LaneParameters<T>& p, T effective_radius, T effective_mass,
                                                                 const simd::V3<T>& normal, T overlap, const simd::V3<T>& relative_velocity,
                                                                 double dt, simd::V3<T>& history) {
  using namespace simd;
  const T contact_radius = lane_sqrt(effective_radius * overlap);  // a = sqrt(R* dn)
  const T normal_stiffness = 2.0 * p.youngs * contact_radius;  // Sn
  const T tangential_stiffness = 8.0 * p.shear * contact_radius;  // St
  const T normal_speed = dot(relative_velocity, normal);
  const T normal_elastic = (4.0 / 3.0) * p.youngs * contact_radius * overlap;
  const T normal_dashpot = p.damping * lane_sqrt(normal_stiffness * effective_mass);
  const T normal_total = normal_elastic + -normal_dashpot * normal_speed;
  const V3<T> tangential_velocity = relative_velocity - normal_speed * normal;
  // Tangential dashpot damping sqrt(St m*) = damping sqrt(Sn m*) sqrt(St/Sn).
  const Tangential<T> t = coulomb_tangential(tangential_stiffness, normal_dashpot * p.tangential_scale,
                                             p.friction * lane_max(normal_total, splat<T>(0.0)), normal, tangential_velocity, dt, history);
  return make_contact(normal_total, normal, t, normal_elastic, normal_stiffness);
}

// One contact in Vec3 form (walls, meshes): the same law with T = double.
[[gnu::always_inline]] inline ContactResult hertz_mindlin(const PairParameters& p, double effective_radius, double effective_mass, const Vec3& normal,
                                                          double overlap, const Vec3& relative_velocity, double dt, Vec3& tangential_history) {
  simd::V3<double> h = simd::v3(tangential_history);
  const auto c =
      hertz_mindlin_lanes(lane_parameters(p), effective_radius, effective_mass, simd::v3(normal), overlap, simd::v3(relative_velocity), dt, h);
  tangential_history = simd::vec3(h);
  return to_result(c);
}

// Elastic energy stored in a Hertz contact: integral of Fn_e = 8/15 E* sqrt(R*) dn^(5/2).
inline double hertz_elastic_energy(const PairParameters& p, double effective_radius, double overlap) {
  return (8.0 / 15.0) * p.effective_youngs * std::sqrt(effective_radius) * std::pow(overlap, 2.5);
}

// Hertz contact duration of an elastic normal impact (EDEM "Estimate simulation time";
// Johnson, Contact Mechanics §11.4): T_H = 2.87 (m*^2 / (R* E*^2 v))^(1/5).
inline double hertz_contact_time(double effective_youngs, double effective_radius, double effective_mass, double impact_speed) {
  return 2.87 * std::pow(effective_mass * effective_mass / (effective_radius * effective_youngs * effective_youngs * impact_speed), 0.2);
}

}  // namespace flail::contact
