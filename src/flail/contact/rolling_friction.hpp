#pragma once
// Rolling friction laws. See ../shared/reference/physics.md §2.
#include <algorithm>
#include <cmath>

#include "flail/core/types.hpp"

namespace flail::contact {

enum class RollingModel {
  standard,  // EDEM "standard" = Ai et al. (2011) type A, constant directional torque
  type_c,  // elastic-plastic spring-dashpot, Ai et al. (2011) type C (EDEM Type C, LIGGGHTS epsd)
};

// EDEM standard rolling friction (Sakaguchi et al. 1993; Ai et al. 2011 type A):
//   tau_i = -mu_r Fn_e R_i omega_i/|omega_i|
// per particle, with R_i the distance from the centre of i to the contact point and Fn_e the
// elastic normal force (EDEM SDK example). The pair loop sums the magnitude mu_r Fn_e R_i over
// a particle's contacts; standard_rolling_torque() turns that sum into the torque, with the
// guard against sign chatter near omega = 0: the torque never exceeds what would bring the
// particle's spin to rest at the end of the current step.
inline double standard_rolling_magnitude(double rolling_friction, double normal_elastic, double lever) {
  return rolling_friction * normal_elastic * lever;
}

// standard_rolling_torque() with the rate spin_per_torque = half_dt / inertia (rad/s per N m):
// the torque that stops the spin is spin / spin_per_torque. Written with one square root and
// one division (the particle sweep runs it for every particle in contact).
inline Vec3 capped_rolling_torque(double magnitude_sum, const Vec3& spin_at_end, double spin_per_torque) {
  const double spin_sq = spin_at_end.squaredNorm();
  if (magnitude_sum <= 0.0 || spin_sq == 0.0) return Vec3::Zero();
  const double spin = std::sqrt(spin_sq);
  if (magnitude_sum * spin_per_torque >= spin) return spin_at_end * (-1.0 / spin_per_torque);  // stops it
  return -spin_at_end * (magnitude_sum / spin);
}

// magnitude_sum: sum of mu_r Fn_e R_i over the particle's contacts (N m);
// spin_at_end: angular velocity the particle would have at the end of the step without the
// rolling torque (rad/s); inertia: moment of inertia (kg m^2); half_dt: dt/2, the time over
// which the torque acts before the end of the step in velocity Verlet.
inline Vec3 standard_rolling_torque(double magnitude_sum, const Vec3& spin_at_end, double inertia, double half_dt) {
  return capped_rolling_torque(magnitude_sum, spin_at_end, half_dt / inertia);
}

// The standard rolling torque of one sphere for a velocity update lasting `span`, from its
// rolling sum, spin, torque so far and inverse inertia: the particle sweep and the
// synchronised angular velocity (Simulation::angular_velocity()) both call this.
inline Vec3 sphere_rolling_torque(double magnitude_sum, const Vec3& spin, const Vec3& torque, double inv_inertia, double span) {
  if (magnitude_sum <= 0.0) return Vec3::Zero();
  const double rate = span * inv_inertia;
  return capped_rolling_torque(magnitude_sum, spin + rate * torque, rate);
}

// Type C (elastic-plastic spring-dashpot; Ai et al. 2011, LIGGGHTS `rolling_friction epsd`):
//   kr = 2.25 Sn mu_r^2 R*^2                      rolling stiffness
//   M_k <- M_k - kr (omega_rel,t dt),  |M_k| <= mu_r R* |Fn|
//   M_d = -eta_r 2 sqrt(I_r kr) omega_rel,t       only while |M_k| below the limit
//   1/I_r = 1/(I_i + m_i R_i^2) + 1/(I_j + m_j R_j^2)
// Returns the torque on i (j receives the opposite). The spring torque is kept in the
// tangent plane (re-projected each step, as LAMMPS `rolling sds` does).
inline Vec3 type_c_rolling_torque(double rolling_friction, double normal_stiffness, double normal_force, double effective_radius,
                                  double rolling_inertia, double damping_ratio, const Vec3& normal, const Vec3& relative_spin, double dt,
                                  Vec3& spring_torque) {
  const Vec3 rolling_spin = relative_spin - relative_spin.dot(normal) * normal;
  const double stiffness = 2.25 * normal_stiffness * rolling_friction * rolling_friction * effective_radius * effective_radius;
  const double length_sq = spring_torque.squaredNorm();
  if (length_sq > 0.0) {
    spring_torque -= spring_torque.dot(normal) * normal;
    const double new_sq = spring_torque.squaredNorm();
    if (new_sq > 0.0) spring_torque *= std::sqrt(length_sq / new_sq);
  }
  spring_torque -= stiffness * dt * rolling_spin;
  const double limit = rolling_friction * effective_radius * std::abs(normal_force);
  const double spring = spring_torque.norm();
  if (spring > limit) {
    spring_torque *= (spring > 0.0 ? limit / spring : 0.0);
    return spring_torque;  // full mobilisation: no viscous part
  }
  const double damping = damping_ratio * 2.0 * std::sqrt(rolling_inertia * stiffness);
  return spring_torque - damping * rolling_spin;
}

}  // namespace flail::contact
