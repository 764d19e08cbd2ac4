#pragma once
// Rigid-body rotation: quaternion orientation, angular momentum and a drift-free integrator.
// See docs/bonds.md ("Rigid multi-sphere bodies").
//
// State: orientation q (unit quaternion, body -> lab: x_lab = x_c + q x_body) and the
// angular momentum L in the lab frame. The body frame is the principal frame
// (mass_properties.hpp), so the body-frame inertia is diag(I1, I2, I3) and
//   L_body = q^-1 L,   w_body = L_body / I  (componentwise),   w = q w_body,
//   E_rot = 1/2 sum_k L_body,k^2 / I_k.
//
// Free rotation (NO_SQUISH, Miller, Strange & Doherty, J. Chem. Phys. 116 (2002) 8649;
// the same splitting as Dullweber, Leimkuhler & McLachlan, J. Chem. Phys. 107 (1997) 5840):
// the free-rotor Hamiltonian T = sum_k L_body,k^2 / (2 I_k) is split into its three terms.
// Each term alone is a rotation about one body axis e_k at constant rate L_body,k / I_k,
// solved exactly:
//   phi = dt L_body,k / I_k,   q <- q (cos(phi/2), sin(phi/2) e_k),   L_body <- Rot(e_k, -phi) L_body
// and the step composes them symmetrically: R1(dt/2) R2(dt/2) R3(dt) R2(dt/2) R1(dt/2).
// Each sub-step is an exact rotation, so the composition is symplectic and time-reversible
// (second order): the energy error stays bounded, with no drift, over any number of steps;
// the lab-frame L is unchanged by construction (q_new L_body,new = q L_body); and q stays
// unit up to round-off (renormalised each step). Miller et al. write the same maps with a
// 4-vector conjugate momentum; the rotation form here is equivalent and needs no 4x4 matrices.
//
// With a torque T (lab frame; for a multi-sphere body the sum over members of the member
// torques plus (x_member - x_c) x F_member): half kick L += T dt/2, free rotation, half kick.
// In velocity Verlet the second half kick uses the torque of the new positions.
#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flail/core/types.hpp"

namespace flail::rigid {

using Quaternion = Eigen::Quaterniond;

struct RigidBodyState {
  Vec3 position = Vec3::Zero();  // m, centre of mass
  Vec3 velocity = Vec3::Zero();  // m/s
  Quaternion orientation = Quaternion::Identity();  // body -> lab
  Vec3 angular_momentum = Vec3::Zero();  // kg m^2/s, lab frame
};

// w_body = I^-1 q^-1 L.
inline Vec3 body_angular_velocity(const Quaternion& q, const Vec3& angular_momentum, const Vec3& principal_moments) {
  return (q.conjugate() * angular_momentum).cwiseQuotient(principal_moments);
}

// w = q w_body (lab frame).
inline Vec3 angular_velocity(const Quaternion& q, const Vec3& angular_momentum, const Vec3& principal_moments) {
  return q * body_angular_velocity(q, angular_momentum, principal_moments);
}

// L = q (I w_body), w given in the lab frame.
inline Vec3 angular_momentum_from(const Quaternion& q, const Vec3& angular_velocity_lab, const Vec3& principal_moments) {
  return q * (principal_moments.cwiseProduct(q.conjugate() * angular_velocity_lab));
}

// E_rot = 1/2 L_body . I^-1 L_body.
inline double rotational_kinetic_energy(const Quaternion& q, const Vec3& angular_momentum, const Vec3& principal_moments) {
  const Vec3 lb = q.conjugate() * angular_momentum;
  return 0.5 * lb.cwiseProduct(lb).cwiseQuotient(principal_moments).sum();
}

// Torque-free rotation over dt (NO_SQUISH splitting), `substeps` equal sub-steps.
void rotate_free(Quaternion& orientation, const Vec3& angular_momentum, const Vec3& principal_moments, double dt, int substeps = 1);

// One step with a lab-frame torque held over the step: L += T dt/2, free rotation, L += T dt/2.
void step_rotation(Quaternion& orientation, Vec3& angular_momentum, const Vec3& principal_moments, const Vec3& torque, double dt);

// Lab-frame centre and velocity of a member sphere at body-frame position r_body.
inline Vec3 member_position(const RigidBodyState& b, const Vec3& r_body) { return b.position + b.orientation * r_body; }
inline Vec3 member_velocity(const RigidBodyState& b, const Vec3& r_body, const Vec3& principal_moments) {
  return b.velocity + angular_velocity(b.orientation, b.angular_momentum, principal_moments).cross(b.orientation * r_body);
}

// Total force and torque about the centre of mass from forces and torques on the members
// (member_centres in the lab frame). Summed in member order (deterministic).
struct BodyLoad {
  Vec3 force = Vec3::Zero();  // N
  Vec3 torque = Vec3::Zero();  // N m, about the centre of mass
};
BodyLoad sum_member_loads(const Vec3& centre_of_mass, std::span<const Vec3> member_centres, std::span<const Vec3> member_forces,
                          std::span<const Vec3> member_torques);

}  // namespace flail::rigid
