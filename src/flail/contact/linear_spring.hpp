#pragma once
// Linear spring-dashpot contact law (Cundall & Strack 1979): a constant normal stiffness, a
// viscous dashpot and a Coulomb-capped tangential spring, as LIGGGHTS `model hooke` and EDEM's
// "Linear Spring" define it. Written once as a template on the number type, as
// hertz_mindlin.hpp is (T = double: one contact; T = simd::Lanes: two).
//
//   kn   = 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5)    (LIGGGHTS hooke)
//   kt   = kn                                                        (LIGGGHTS' default)
//   Fn   = kn dn - gn vn,   gn = 2 zeta sqrt(kn m*)
//   Ft   = -kt xi - gt vt,  gt = gn,  |Ft| <= mu_s |Fn|  (contact/tangential.hpp)
//   zeta = |ln e| / sqrt(ln^2 e + pi^2)
//
// V is the characteristic impact velocity (scenario key contact.characteristic_velocity_m_s):
// kn is chosen so that an impact at V reaches the same largest overlap as Hertz would,
// kn dn_H^2 = m* V^2. The damped oscillator then restitutes exactly e (the normal force is
// not clamped at zero, as LIGGGHTS' default limitForce off), and a contact lasts
// t_c = pi / sqrt(kn/m* - (gn / 2m*)^2) at any impact speed.
#include <cmath>

#include "flail/contact/law_common.hpp"

namespace flail::contact {

// kn of the law (N/m). sqrt_radius: sqrt(R*).
template <class T>
[[gnu::always_inline]] inline T linear_normal_stiffness(T youngs, T sqrt_radius, T effective_mass, double characteristic_velocity) {
  using namespace simd;
  const T hertz = (16.0 / 15.0) * sqrt_radius * youngs;  // 16/15 sqrt(R*) E*
  return hertz * lane_pow(splat<T>(characteristic_velocity * characteristic_velocity) * effective_mass / hertz, 0.2);
}

template <class T>
[[gnu::always_inline]] inline LaneContact<T> linear_spring_lanes(const LaneParameters<T>& p, double characteristic_velocity, T effective_radius,
                                                                 T effective_mass, const simd::V3<T>& normal, T overlap,
                                                                 const simd::V3<T>& relative_velocity, double dt, simd::V3<T>& history) {
  using namespace simd;
  const T stiffness = linear_normal_stiffness(p.youngs, lane_sqrt(effective_radius), effective_mass, characteristic_velocity);
  const T normal_speed = dot(relative_velocity, normal);
  const T normal_elastic = stiffness * overlap;
  // 2 zeta = damping / sqrt(5/6): the Tsuji factor 2 sqrt(5/6)|beta| without its Hertz factor.
  const T dashpot = (p.damping * (1.0 / std::sqrt(5.0 / 6.0))) * lane_sqrt(stiffness * effective_mass);
  const T normal_total = normal_elastic + -dashpot * normal_speed;
  const V3<T> tangential_velocity = relative_velocity - normal_speed * normal;
  const Tangential<T> t =
      coulomb_tangential(stiffness, dashpot, p.friction * lane_max(normal_total, splat<T>(0.0)), normal, tangential_velocity, dt, history);
  return make_contact(normal_total, normal, t, normal_elastic, stiffness);
}

// One contact in Vec3 form.
inline ContactResult linear_spring(const PairParameters& p, double characteristic_velocity, double effective_radius, double effective_mass,
                                   const Vec3& normal, double overlap, const Vec3& relative_velocity, double dt, Vec3& tangential_history) {
  simd::V3<double> h = simd::v3(tangential_history);
  const auto c = linear_spring_lanes(lane_parameters(p), characteristic_velocity, effective_radius, effective_mass, simd::v3(normal), overlap,
                                     simd::v3(relative_velocity), dt, h);
  tangential_history = simd::vec3(h);
  return to_result(c);
}

inline double linear_normal_stiffness(const PairParameters& p, double effective_radius, double effective_mass, double characteristic_velocity) {
  return linear_normal_stiffness(p.effective_youngs, std::sqrt(effective_radius), effective_mass, characteristic_velocity);
}

// Elastic energy of the normal spring: kn dn^2 / 2.
inline double linear_elastic_energy(const PairParameters& p, double characteristic_velocity, double effective_radius, double effective_mass,
                                    double overlap) {
  return 0.5 * linear_normal_stiffness(p, effective_radius, effective_mass, characteristic_velocity) * overlap * overlap;
}

// Duration of a normal impact, the same at every speed: pi / omega_d,
// omega_d = omega_0 sqrt(1 - zeta^2), omega_0 = sqrt(kn / m*).
inline double linear_contact_time(double stiffness, double effective_mass, double damping_ratio) {
  return 3.14159265358979323846 / (std::sqrt(stiffness / effective_mass) * std::sqrt(1.0 - damping_ratio * damping_ratio));
}

}  // namespace flail::contact
