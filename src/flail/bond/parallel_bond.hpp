#pragma once
// Parallel bond between two spheres (Potyondy & Cundall 2004; EDEM "Hertz-Mindlin with
// bonding", legacy and Bonding V2). Pure functions: the pair's kinematics, the resolved bond
// parameters and the bond state in; force and torque on both spheres, the updated state,
// the two rim stresses and the break verdict out. No hidden state. See docs/bonds.md and
// ../shared/reference/physics.md §3.
//
// Geometry. n = (x_i - x_j)/|x_i - x_j| (unit axis from j to i), d = |x_i - x_j|.
// Bonded disk (the bond's cross-section, physics.md §3.3), radius R_B:
//   A = pi R_B^2,   I = pi R_B^4 / 4,   J = pi R_B^4 / 2 = 2 I
// The disk sits on the centre line at the point that divides it in the ratio of the radii:
//   l_i = d R_i / (R_i + R_j) from x_i,  l_j = d R_j / (R_i + R_j) from x_j,  l_i + l_j = d.
// For touching spheres that is the contact point. l_i + l_j = d is what makes the torques
// balance the couple of the shear force exactly (angular momentum of the pair is conserved).
//
// Force and moment laws (all acting on sphere i; sphere j receives the opposite force and
// the opposite moments, plus its own lever-arm torque):
//   axial, TOTAL form:   F_a = Sn A (d - d0)                 (tensile positive; force on i = -F_a n)
//   shear, incremental:  F_s <- F_s - St A v_t dt             (P&C eq. for dF_s)
//   twist, incremental:  M_n <- M_n - St J w_n dt             (about n)
//   bending, incremental M_b <- M_b - Sn I w_t dt             (perpendicular to n)
// with v_t the tangential part of the relative velocity of the two sides of the disk
//   v_rel = (v_i + w_i x (-l_i n)) - (v_j + w_j x (l_j n)),   v_t = v_rel - (v_rel.n) n
// and w_n, w_t the axial and tangential parts of w_i - w_j.
//
// Why the total form for the axial force: the incremental form dF_n = -v_n Sn A dt (EDEM,
// P&C) integrates the velocity and accumulates round-off and time-discretisation error, so a
// bond that returns to its formation length need not return to zero force; the total form
// from the centre distance d0 stored at formation cannot drift. The two agree to O(dt) in the
// small-step limit (LAMMPS BPM, MUSEN and the LIGGGHTS fibre bond use the total form too).
// Shear, twist and bending stay incremental: they have no single reference direction once the
// pair tumbles, which is why P&C integrate them.
//
// Frame rotation of the stored vectors (each step, before the increments): the stored shear
// force and moments are lab-frame vectors that must turn with the bond. With n_old the axis of
// the previous step and n the current one, every stored vector u is turned by
//   1. the smallest rotation taking n_old to n (Rodrigues, axis n_old x n), then
//   2. a rotation about n by the mean spin of the pair about the axis, 1/2 (w_i + w_j).n dt,
// and then re-projected (F_s, M_b onto the disk plane, M_n onto n) to remove round-off. Both
// rotations keep lengths, so a rigidly moving pair keeps its stresses exactly (PFC rotates the
// contact-plane quantities the same way; the LIGGGHTS fibre bond and MUSEN rotate too; the
// EDEM SDK example does not, which lets a tumbling bond's shear force leave the disk plane).
//
// Rim stresses (physics.md §3.5), from the elastic parts of the force and moments:
//   sigma_max = F_a / A + |M_b| R_B / I       Potyondy-Cundall (signed: tension positive)
//   sigma_max = |F_a| / A + |M_b| R_B / I     EDEM-compatible (breaks in compression too)
//   tau_max   = |F_s| / A + |M_n| R_B / J
// The bond breaks when sigma_max >= sigma_c (normal failure) or tau_max >= tau_c (shear
// failure); when both are reached in one step the larger ratio names the failure. A bond that
// breaks carries nothing from that step on (force and torque of the breaking step are zero).
//
// Optional damping (not in EDEM, whose default and only behaviour is no bond damping; the
// LIGGGHTS fibre bond uses the same form): for each of the four channels a viscous term with
// the damping ratio zeta of the two-body oscillator of that channel,
//   F_n,d = -2 zeta sqrt(m* Sn A) v_n n,      F_s,d = -2 zeta sqrt(m* St A) v_t,
//   M_n,d = -2 zeta sqrt(I* St J) w_n,        M_b,d = -2 zeta sqrt(I* Sn I) w_t,
// m* = m_i m_j / (m_i + m_j), I* = I_i I_j / (I_i + I_j). The damping terms are not stored
// and do not enter the stresses (a bond fails on its elastic load, as in P&C).
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>

#include "flail/core/types.hpp"

namespace flail::bond {

// Which maximum normal stress the break test uses (physics.md §3.5).
enum class BreakCriterion : std::uint8_t {
  potyondy_cundall,  // sigma = F_a/A + |M_b| R_B/I, F_a tensile positive: compression never breaks
  edem_compatible,   // sigma = |F_a|/A + |M_b| R_B/I: breaks in compression too (EDEM, LIGGGHTS fibre)
};

enum class BondFailure : std::uint8_t {
  none,
  normal,  // tensile (or compressive) plus bending stress reached sigma_c
  shear,   // shear plus torsion stress reached tau_c
};

// Parameters of one bond, resolved for its pair (bond_types.hpp turns a named BondType and
// the two radii into these). SI units.
struct BondParameters {
  double normal_stiffness_per_area = 0.0;  // Sn, N/m^3
  double shear_stiffness_per_area = 0.0;   // St, N/m^3
  double critical_normal_stress = 0.0;     // sigma_c, Pa
  double critical_shear_stress = 0.0;      // tau_c, Pa
  double bonded_disk_radius = 0.0;         // R_B, m (absolute, already resolved)
  double damping_ratio = 0.0;              // zeta, -, 0 = undamped (EDEM)
  BreakCriterion break_criterion = BreakCriterion::potyondy_cundall;
};

// Section properties of the bonded disk (physics.md §3.3).
struct BondSection {
  double area = 0.0;                  // A = pi R_B^2, m^2
  double second_moment = 0.0;         // I = pi R_B^4 / 4, m^4 (bending)
  double polar_moment = 0.0;          // J = pi R_B^4 / 2, m^4 (torsion)
};

inline BondSection bond_section(double bonded_disk_radius) {
  const double r2 = bonded_disk_radius * bonded_disk_radius;
  return {pi * r2, 0.25 * pi * r2 * r2, 0.5 * pi * r2 * r2};
}

// State carried by one intact bond from step to step. All vectors are lab-frame, act on
// sphere i, and are kept consistent with the rotating bond frame (see the header comment).
struct BondState {
  double reference_length = 0.0;          // d0, m: centre distance at formation
  Vec3 axis = Vec3::UnitX();              // unit axis n (from j to i) at the last update
  Vec3 shear_force = Vec3::Zero();        // F_s, N, in the disk plane
  Vec3 twisting_moment = Vec3::Zero();    // M_n, N m, along the axis
  Vec3 bending_moment = Vec3::Zero();     // M_b, N m, in the disk plane
};

// Stress-free bond formed between spheres at x_i and x_j (physics.md §3.2).
inline BondState form_bond(const Vec3& position_i, const Vec3& position_j) {
  BondState s;
  const Vec3 r = position_i - position_j;
  s.reference_length = r.norm();
  if (s.reference_length > 0.0) s.axis = r / s.reference_length;
  return s;
}

// Kinematics of the two spheres the bond joins (their centres; for a member sphere of a
// rigid body, the member's centre, the body's velocity at that point and the body's spin).
struct BondPair {
  Vec3 position_i = Vec3::Zero(), position_j = Vec3::Zero();                  // m
  Vec3 velocity_i = Vec3::Zero(), velocity_j = Vec3::Zero();                  // m/s
  Vec3 angular_velocity_i = Vec3::Zero(), angular_velocity_j = Vec3::Zero();  // rad/s
  double radius_i = 0.0, radius_j = 0.0;  // m, physical radii (they place the bonded disk)
  double effective_mass = 0.0;            // m*, kg; only read when damping_ratio > 0
  double effective_inertia = 0.0;         // I*, kg m^2; only read when damping_ratio > 0
};

struct BondResult {
  Vec3 force_i = Vec3::Zero();   // N, on sphere i (force_j = -force_i)
  Vec3 force_j = Vec3::Zero();
  Vec3 torque_i = Vec3::Zero();  // N m, on sphere i about its centre
  Vec3 torque_j = Vec3::Zero();
  double axial_force = 0.0;           // F_a, N, elastic, tensile positive
  double normal_stress = 0.0;         // sigma_max, Pa (criterion's definition)
  double shear_stress = 0.0;          // tau_max, Pa
  BondFailure failure = BondFailure::none;
};

namespace detail {

// Rotation of u by the smallest rotation taking unit a onto unit b (Rodrigues). For
// a = -b (axis flipped in one step, physically impossible for a bond) u is returned as is.
inline Vec3 rotate_between(const Vec3& u, const Vec3& a, const Vec3& b) {
  const Vec3 axis = a.cross(b);     // |axis| = sin(theta)
  const double cos_t = a.dot(b);
  if (cos_t <= -1.0 + 1e-12) return u;
  // u' = u cos + (k x u) sin + k (k.u)(1 - cos) with k = axis/sin; written without dividing.
  return u * cos_t + axis.cross(u) + axis * (axis.dot(u) / (1.0 + cos_t));
}

// Rotation of u about unit axis k by the angle whose cosine and sine are c and s.
inline Vec3 rotate_about(const Vec3& u, const Vec3& k, double c, double s) {
  return u * c + k.cross(u) * s + k * (k.dot(u) * (1.0 - c));
}

}  // namespace detail

// Rim stresses of a bond carrying axial force F_a (tensile positive), shear force F_s,
// twisting moment M_n and bending moment M_b (physics.md §3.5).
inline void bond_stresses(const BondParameters& p, const BondSection& s, double axial_force,
                          double shear_force, double twisting_moment, double bending_moment,
                          double& normal_stress, double& shear_stress) {
  const double axial = p.break_criterion == BreakCriterion::edem_compatible
                           ? std::abs(axial_force)
                           : axial_force;
  normal_stress = axial / s.area + std::abs(bending_moment) * p.bonded_disk_radius / s.second_moment;
  shear_stress = std::abs(shear_force) / s.area +
                 std::abs(twisting_moment) * p.bonded_disk_radius / s.polar_moment;
}

// Elastic energy stored in an intact bond, J: the four linear springs of the bond law,
//   axial     1/2 k_n (d - d0)^2      (= 1/2 F_a^2 / k_n; k_n = Sn A)
//   shear     1/2 |F_s|^2 / k_s       (k_s = St A)
//   twisting  1/2 |M_n|^2 / k_t       (k_t = St J)
//   bending   1/2 |M_b|^2 / k_b       (k_b = Sn I)
// For the incremental channels F = -k (integral of the relative motion), so 1/2 F^2 / k is
// the work stored in the spring; the frame rotation keeps |F| and so the energy. The damping
// terms store nothing. `distance` is the current centre distance d.
struct BondEnergy {
  double axial = 0.0, shear = 0.0, twisting = 0.0, bending = 0.0;  // J
  double total() const { return axial + shear + twisting + bending; }
};

inline BondEnergy bond_elastic_energy(const BondParameters& p, const BondState& state, double distance) {
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const double k_axial = p.normal_stiffness_per_area * sec.area;
  const double k_shear = p.shear_stiffness_per_area * sec.area;
  const double k_twist = p.shear_stiffness_per_area * sec.polar_moment;
  const double k_bend = p.normal_stiffness_per_area * sec.second_moment;
  // A channel without stiffness carries no load and stores nothing.
  auto stored = [](double squared, double k) { return k > 0.0 ? 0.5 * squared / k : 0.0; };
  const double elongation = distance - state.reference_length;
  BondEnergy e;
  e.axial = 0.5 * k_axial * elongation * elongation;
  e.shear = stored(state.shear_force.squaredNorm(), k_shear);
  e.twisting = stored(state.twisting_moment.squaredNorm(), k_twist);
  e.bending = stored(state.bending_moment.squaredNorm(), k_bend);
  return e;
}

// One step of an intact bond. `dt` is the time step over which the incremental parts are
// integrated; the velocities are those the integrator pairs with the current positions
// (half-step velocities in flail's velocity Verlet). Updates `state`; when the result says
// the bond failed, `state` holds the loads at failure and the caller removes the bond.
inline BondResult parallel_bond(const BondParameters& p, const BondPair& k, double dt,
                                BondState& state) {
  BondResult r;
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const Vec3 separation = k.position_i - k.position_j;
  const double distance = separation.norm();
  const Vec3 n = distance > 0.0 ? Vec3(separation / distance) : state.axis;

  const Vec3 spin_rel = k.angular_velocity_i - k.angular_velocity_j;
  const Vec3 spin_mean = 0.5 * (k.angular_velocity_i + k.angular_velocity_j);

  // 1. Turn the stored vectors with the bond frame, keep them in their subspaces.
  {
    const double spin_angle = spin_mean.dot(n) * dt;
    const double c = std::cos(spin_angle), s = std::sin(spin_angle);  // once for the three vectors
    auto turn = [&](const Vec3& u) {
      return detail::rotate_about(detail::rotate_between(u, state.axis, n), n, c, s);
    };
    Vec3 fs = turn(state.shear_force);
    Vec3 mb = turn(state.bending_moment);
    fs -= fs.dot(n) * n;
    mb -= mb.dot(n) * n;
    state.shear_force = fs;
    state.bending_moment = mb;
    // The twisting moment lies along the axis, which the spin about n leaves in place.
    state.twisting_moment = detail::rotate_between(state.twisting_moment, state.axis, n).dot(n) * n;
    state.axis = n;
  }

  // 2. Relative motion of the two faces of the bonded disk.
  const double lever_i = distance * k.radius_i / (k.radius_i + k.radius_j);
  const double lever_j = distance - lever_i;
  const Vec3 v_rel = (k.velocity_i - lever_i * k.angular_velocity_i.cross(n)) -
                     (k.velocity_j + lever_j * k.angular_velocity_j.cross(n));
  const double v_n = v_rel.dot(n);
  const Vec3 v_t = v_rel - v_n * n;
  const Vec3 w_n = spin_rel.dot(n) * n;
  const Vec3 w_t = spin_rel - w_n;

  // 3. Elastic loads: axial in total form, the rest incremental.
  const double k_axial = p.normal_stiffness_per_area * sec.area;         // Sn A, N/m
  const double k_shear = p.shear_stiffness_per_area * sec.area;          // St A, N/m
  const double k_twist = p.shear_stiffness_per_area * sec.polar_moment;  // St J, N m/rad
  const double k_bend = p.normal_stiffness_per_area * sec.second_moment; // Sn I, N m/rad
  const double axial_force = k_axial * (distance - state.reference_length);
  state.shear_force -= (k_shear * dt) * v_t;
  state.twisting_moment -= (k_twist * dt) * w_n;
  state.bending_moment -= (k_bend * dt) * w_t;

  // 4. Stresses and the break test.
  r.axial_force = axial_force;
  bond_stresses(p, sec, axial_force, state.shear_force.norm(), state.twisting_moment.norm(),
                state.bending_moment.norm(), r.normal_stress, r.shear_stress);
  // A strength of 0 means the bond breaks at its first pass (the "zero strength" limit).
  const double normal_ratio = p.critical_normal_stress > 0.0 ? r.normal_stress / p.critical_normal_stress
                                                             : std::numeric_limits<double>::infinity();
  const double shear_ratio = p.critical_shear_stress > 0.0 ? r.shear_stress / p.critical_shear_stress
                                                           : std::numeric_limits<double>::infinity();
  if (normal_ratio >= 1.0 || shear_ratio >= 1.0) {
    r.failure = normal_ratio >= shear_ratio ? BondFailure::normal : BondFailure::shear;
    return r;  // a broken bond carries nothing
  }

  // 5. Optional viscous damping per channel (not stored, not in the stresses).
  Vec3 force = -axial_force * n + state.shear_force;
  Vec3 moment = state.twisting_moment + state.bending_moment;
  if (p.damping_ratio > 0.0) {
    const double two_zeta = 2.0 * p.damping_ratio;
    force -= two_zeta * std::sqrt(k.effective_mass * k_axial) * v_n * n +
             two_zeta * std::sqrt(k.effective_mass * k_shear) * v_t;
    moment -= two_zeta * std::sqrt(k.effective_inertia * k_twist) * w_n +
              two_zeta * std::sqrt(k.effective_inertia * k_bend) * w_t;
  }

  // 6. Force and torque on both spheres. The force acts at the disk centre:
  //    torque_i = (-l_i n) x F + M,  torque_j = (l_j n) x (-F) - M.
  const Vec3 n_cross_f = n.cross(force);
  r.force_i = force;
  r.force_j = -force;
  r.torque_i = -lever_i * n_cross_f + moment;
  r.torque_j = -lever_j * n_cross_f - moment;
  return r;
}

}  // namespace flail::bond
