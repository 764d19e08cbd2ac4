#pragma once
// Hertz-Mindlin (no slip) contact law, as EDEM defines it. Pure functions: the pair's
// kinematics, the mixed parameters and the tangential history in; force out.
//
// Sources: EDEM help "Hertz-Mindlin (no slip) Model"; Tsuji, Tanaka & Ishida (1992) for the
// damping; Mindlin (1949) for the tangential stiffness. See ../shared/reference/physics.md §1.
//
//   Fn_e = 4/3 E* sqrt(R*) dn^(3/2)                 normal elastic force
//   Sn   = 2 E* sqrt(R* dn),  St = 8 G* sqrt(R* dn) tangent normal / tangential stiffness
//   Fn_d = -2 sqrt(5/6) |beta| sqrt(Sn m*) vn       normal damping, vn = v_rel . n
//   Ft   = -St xi - 2 sqrt(5/6) |beta| sqrt(St m*) vt,  |Ft| <= mu_s |Fn|
//
// Tangential history xi (the "tangential overlap"), as flail treats it each step:
//   1. frame rotation: the contact plane turns with n, so xi loses its normal component and
//      is rescaled to its previous length (Luding 2008; LAMMPS and MUSEN do the same; plain
//      projection would let the history shrink while a pair tumbles);
//   2. increment: xi += vt dt;
//   3. Coulomb cap: when the spring force St|xi| exceeds mu_s |Fn| the contact slides: the
//      spring force is scaled down to mu_s |Fn|, xi is rescaled to match (xi = -Ft/St) and the
//      viscous tangential term is dropped for that step (LIGGGHTS' choice, which keeps the
//      sliding force exactly at the Coulomb value). In a sticking step the damped total is
//      capped at mu_s |Fn| as well, so |Ft| <= mu_s |Fn| always holds.
//   |Fn| is the total normal force clamped at zero (a damped contact that pulls has no
//   friction).
#include <algorithm>
#include <cmath>

#include "flail/core/types.hpp"
#include "flail/material/material.hpp"

namespace flail::contact {

struct HertzMindlinResult {
  Vec3 force = Vec3::Zero();  // total contact force on particle i (j receives -force)
  Vec3 tangential = Vec3::Zero();  // tangential part of force (for the torque)
  double normal_elastic = 0.0;  // Fn_e >= 0 (rolling friction uses it)
  double normal_stiffness = 0.0;  // Sn, tangent normal stiffness (type C rolling uses it)
  bool sliding = false;
};

// normal: unit vector from partner j to particle i; overlap > 0;
// relative_velocity: velocity of i's contact point minus j's contact point.
[[gnu::always_inline]] inline HertzMindlinResult hertz_mindlin(const PairParameters& p, double effective_radius, double effective_mass,
                                                               const Vec3& normal, double overlap, const Vec3& relative_velocity, double dt,
                                                               Vec3& tangential_history) {
  HertzMindlinResult r;
  const double contact_radius = std::sqrt(effective_radius * overlap);  // a = sqrt(R* dn)
  const double normal_stiffness = 2.0 * p.effective_youngs * contact_radius;  // Sn
  const double tangential_stiffness = 8.0 * p.effective_shear * contact_radius;  // St

  const double normal_speed = relative_velocity.dot(normal);
  const double normal_elastic = (4.0 / 3.0) * p.effective_youngs * contact_radius * overlap;
  const double normal_dashpot = p.damping_factor * std::sqrt(normal_stiffness * effective_mass);
  const double normal_damping = -normal_dashpot * normal_speed;
  const double normal_total = normal_elastic + normal_damping;

  // Tangential: rotate history into the current contact plane, keeping its length (a zero
  // history stays zero: its projection is zero too).
  const double old_length_sq = tangential_history.squaredNorm();
  tangential_history -= tangential_history.dot(normal) * normal;
  const double new_length_sq = tangential_history.squaredNorm();
  if (old_length_sq > 0.0 && new_length_sq > 0.0) tangential_history *= std::sqrt(old_length_sq / new_length_sq);
  const Vec3 tangential_velocity = relative_velocity - normal_speed * normal;
  tangential_history += tangential_velocity * dt;

  Vec3 tangential_force = -tangential_stiffness * tangential_history;
  const double friction_limit = p.static_friction * std::max(normal_total, 0.0);
  const double spring_sq = tangential_force.squaredNorm();
  if (spring_sq > friction_limit * friction_limit) {
    // Sliding: spring force at the Coulomb limit, history consistent with it.
    r.sliding = true;
    if (spring_sq > 0.0) {
      tangential_force *= friction_limit / std::sqrt(spring_sq);
      tangential_history = tangential_force * (-1.0 / tangential_stiffness);
    }
  } else {
    // Tangential dashpot damping_factor sqrt(St m*) = damping_factor sqrt(Sn m*) sqrt(St/Sn).
    tangential_force -= (normal_dashpot * p.tangential_damping_scale) * tangential_velocity;
    const double total_sq = tangential_force.squaredNorm();
    if (total_sq > friction_limit * friction_limit) {
      tangential_force *= friction_limit / std::sqrt(total_sq);
    }
  }

  r.tangential = tangential_force;
  r.force = normal_total * normal + tangential_force;
  r.normal_elastic = normal_elastic;
  r.normal_stiffness = normal_stiffness;
  return r;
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
