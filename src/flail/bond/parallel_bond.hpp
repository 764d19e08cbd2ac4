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

#include "flail/core/lanes.hpp"
#include "flail/core/types.hpp"

namespace flail::bond {

// Which maximum normal stress the break test uses (physics.md §3.5).
enum class BreakCriterion : std::uint8_t {
  potyondy_cundall,  // sigma = F_a/A + |M_b| R_B/I, F_a tensile positive: compression never breaks
  edem_compatible,  // sigma = |F_a|/A + |M_b| R_B/I: breaks in compression too (EDEM, LIGGGHTS fibre)
};

enum class BondFailure : std::uint8_t {
  none,
  normal,  // tensile (or compressive) plus bending stress reached sigma_c
  shear,  // shear plus torsion stress reached tau_c
};

// Parameters of one bond, resolved for its pair (bond_types.hpp turns a named BondType and
// the two radii into these). SI units.
struct BondParameters {
  double normal_stiffness_per_area = 0.0;  // Sn, N/m^3
  double shear_stiffness_per_area = 0.0;  // St, N/m^3
  double critical_normal_stress = 0.0;  // sigma_c, Pa
  double critical_shear_stress = 0.0;  // tau_c, Pa
  double bonded_disk_radius = 0.0;  // R_B, m (absolute, already resolved)
  double damping_ratio = 0.0;  // zeta, -, 0 = undamped (EDEM)
  BreakCriterion break_criterion = BreakCriterion::potyondy_cundall;
};

// Section properties of the bonded disk (physics.md §3.3).
struct BondSection {
  double area = 0.0;  // A = pi R_B^2, m^2
  double second_moment = 0.0;  // I = pi R_B^4 / 4, m^4 (bending)
  double polar_moment = 0.0;  // J = pi R_B^4 / 2, m^4 (torsion)
};

inline BondSection bond_section(double bonded_disk_radius) {
  const double r2 = bonded_disk_radius * bonded_disk_radius;
  return {pi * r2, 0.25 * pi * r2 * r2, 0.5 * pi * r2 * r2};
}

// State carried by one intact bond from step to step. All vectors are lab-frame, act on
// sphere i, and are kept consistent with the rotating bond frame (see the header comment).
struct BondState {
  double reference_length = 0.0;  // d0, m: centre distance at formation
  Vec3 axis = Vec3::UnitX();  // unit axis n (from j to i) at the last update
  Vec3 shear_force = Vec3::Zero();  // F_s, N, in the disk plane
  Vec3 twisting_moment = Vec3::Zero();  // M_n, N m, along the axis
  Vec3 bending_moment = Vec3::Zero();  // M_b, N m, in the disk plane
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
  Vec3 position_i = Vec3::Zero(), position_j = Vec3::Zero();  // m
  Vec3 velocity_i = Vec3::Zero(), velocity_j = Vec3::Zero();  // m/s
  Vec3 angular_velocity_i = Vec3::Zero(), angular_velocity_j = Vec3::Zero();  // rad/s
  double radius_i = 0.0, radius_j = 0.0;  // m, physical radii (they place the bonded disk)
  double effective_mass = 0.0;  // m*, kg; only read when damping_ratio > 0
  double effective_inertia = 0.0;  // I*, kg m^2; only read when damping_ratio > 0
};

struct BondResult {
  Vec3 force_i = Vec3::Zero();  // N, on sphere i (force_j = -force_i)
  Vec3 force_j = Vec3::Zero();
  Vec3 torque_i = Vec3::Zero();  // N m, on sphere i about its centre
  Vec3 torque_j = Vec3::Zero();
  double axial_force = 0.0;  // F_a, N, elastic, tensile positive
  double normal_stress = 0.0;  // sigma_max, Pa (criterion's definition)
  double shear_stress = 0.0;  // tau_max, Pa
  BondFailure failure = BondFailure::none;
};

// Rim stresses of a bond carrying axial force F_a (tensile positive), shear force F_s,
// twisting moment M_n and bending moment M_b (physics.md §3.5).
inline void bond_stresses(const BondParameters& p, const BondSection& s, double axial_force, double shear_force, double twisting_moment,
                          double bending_moment, double& normal_stress, double& shear_stress) {
  const double axial = p.break_criterion == BreakCriterion::edem_compatible ? std::abs(axial_force) : axial_force;
  normal_stress = axial / s.area + std::abs(bending_moment) * p.bonded_disk_radius / s.second_moment;
  shear_stress = std::abs(shear_force) / s.area + std::abs(twisting_moment) * p.bonded_disk_radius / s.polar_moment;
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

// Per-bond constants of the law, derived once from the resolved parameters (at formation or
// when a checkpoint is read) so that a step divides by nothing: the four stiffnesses, the
// section reciprocals of the rim stresses and the break thresholds.
struct BondConstants {
  double k_axial = 0.0;  // Sn A, N/m
  double k_shear = 0.0;  // St A, N/m
  double k_twist = 0.0;  // St J, N m/rad
  double k_bend = 0.0;  // Sn I, N m/rad
  double inv_area = 0.0;  // 1/A, 1/m^2
  double rim_over_bending = 0.0;  // R_B / I, 1/m^3
  double rim_over_polar = 0.0;  // R_B / J, 1/m^3
  // sigma_c and tau_c; -inf for a zero strength, so the test `stress >= threshold` always
  // breaks it (the "zero strength" limit: the bond breaks at its first pass).
  double normal_threshold = 0.0;  // Pa
  double shear_threshold = 0.0;  // Pa
  double damping_ratio = 0.0;  // zeta
  bool edem_compatible = false;  // |F_a| in the normal stress
};

inline BondConstants bond_constants(const BondParameters& p) {
  const BondSection sec = bond_section(p.bonded_disk_radius);
  BondConstants c;
  c.k_axial = p.normal_stiffness_per_area * sec.area;
  c.k_shear = p.shear_stiffness_per_area * sec.area;
  c.k_twist = p.shear_stiffness_per_area * sec.polar_moment;
  c.k_bend = p.normal_stiffness_per_area * sec.second_moment;
  c.inv_area = 1.0 / sec.area;
  c.rim_over_bending = p.bonded_disk_radius / sec.second_moment;
  c.rim_over_polar = p.bonded_disk_radius / sec.polar_moment;
  constexpr double minus_inf = -std::numeric_limits<double>::infinity();
  c.normal_threshold = p.critical_normal_stress > 0.0 ? p.critical_normal_stress : minus_inf;
  c.shear_threshold = p.critical_shear_stress > 0.0 ? p.critical_shear_stress : minus_inf;
  c.damping_ratio = p.damping_ratio;
  c.edem_compatible = p.break_criterion == BreakCriterion::edem_compatible;
  return c;
}

// Rim stresses from the elastic loads of a bond (the same formulas as bond_stresses(), with
// the constants' reciprocals): the pass, the output and the break log all use this one.
struct BondStresses {
  double axial_force = 0.0;  // F_a, N, tensile positive
  double normal_stress = 0.0;  // sigma_max, Pa
  double shear_stress = 0.0;  // tau_max, Pa
};

// Which failure a bond with these stresses suffers (none below both strengths; when both are
// reached the larger ratio names it).
inline BondFailure bond_failure(const BondConstants& c, const BondStresses& st) {
  if (!(st.normal_stress >= c.normal_threshold || st.shear_stress >= c.shear_threshold)) return BondFailure::none;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double normal_ratio = c.normal_threshold > -inf ? st.normal_stress / c.normal_threshold : inf;
  const double shear_ratio = c.shear_threshold > -inf ? st.shear_stress / c.shear_threshold : inf;
  return normal_ratio >= shear_ratio ? BondFailure::normal : BondFailure::shear;
}

// Loads of one bond step on its two spheres (the force on j is -force_i).
struct BondLoad {
  Vec3 force_i = Vec3::Zero();  // N, on sphere i
  Vec3 torque_i = Vec3::Zero();  // N m, on sphere i about its centre
  Vec3 torque_j = Vec3::Zero();  // N m, on sphere j about its centre
};

namespace detail {

// The law is written once, for a number type T: double (one bond) or Lanes (two bonds in the
// two lanes of an SSE2 register), with the primitives of flail/core/lanes.hpp; a bond's loads
// are bitwise the same whichever way, and with whichever partner, it is computed.
using namespace flail::simd;

// cos and sin of a small angle: Taylor polynomials whose truncation error is below 1e-18 of
// the result (so rounded like the library's; the spin of a bond per step is a tiny angle),
// short ones for |x| < 1e-4, longer ones for |x| < 1e-2, the library beyond.
template <class T>
inline void short_sincos(T x, T& c, T& s) {
  const T x2 = x * x;
  s = x - x * x2 * (1.0 / 6.0);
  c = 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0));
}
inline void small_sincos(double x, double& c, double& s) {
  const double ax = std::abs(x);
  if (ax < 1e-4) {
    short_sincos(x, c, s);
    return;
  }
  if (ax < 1e-2) {
    const double x2 = x * x;
    s = x * (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 * (1.0 / 5040.0))));
    c = 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0 - x2 * (1.0 / 40320.0))));
    return;
  }
  c = std::cos(x);
  s = std::sin(x);
}
inline void small_sincos(Lanes x, Lanes& c, Lanes& s) {
  if (x[0] < 1e-4 && x[0] > -1e-4 && x[1] < 1e-4 && x[1] > -1e-4) {
    short_sincos(x, c, s);
    return;
  }
  for (int l = 0; l < 2; ++l) {
    double cl, sl;
    small_sincos(x[l], cl, sl);
    c[l] = cl;
    s[l] = sl;
  }
}

// The per-bond constants the law reads, as numbers of type T.
template <class T>
struct LawConstants {
  T k_axial, k_shear, k_twist, k_bend, inv_area, rim_over_bending, rim_over_polar;
  T normal_threshold, shear_threshold;
  T edem;  // 1 for the EDEM-compatible criterion, else 0
};
inline LawConstants<double> law_constants(const BondConstants& c) {
  return {c.k_axial,          c.k_shear,        c.k_twist,          c.k_bend,          c.inv_area,
          c.rim_over_bending, c.rim_over_polar, c.normal_threshold, c.shear_threshold, c.edem_compatible ? 1.0 : 0.0};
}
inline LawConstants<Lanes> law_constants(const BondConstants& a, const BondConstants& b) {
  return {Lanes{a.k_axial, b.k_axial},
          Lanes{a.k_shear, b.k_shear},
          Lanes{a.k_twist, b.k_twist},
          Lanes{a.k_bend, b.k_bend},
          Lanes{a.inv_area, b.inv_area},
          Lanes{a.rim_over_bending, b.rim_over_bending},
          Lanes{a.rim_over_polar, b.rim_over_polar},
          Lanes{a.normal_threshold, b.normal_threshold},
          Lanes{a.shear_threshold, b.shear_threshold},
          Lanes{a.edem_compatible ? 1.0 : 0.0, b.edem_compatible ? 1.0 : 0.0}};
}

// Rim stresses from the elastic loads (physics.md §3.5) with the constants' reciprocals.
template <class T>
inline void law_stresses(const LawConstants<T>& c, T distance, T reference_length, const V3<T>& axis, const V3<T>& fs, const V3<T>& mn,
                         const V3<T>& mb, T& axial_force, T& normal_stress, T& shear_stress) {
  axial_force = c.k_axial * (distance - reference_length);
  const T axial = lane_select(c.edem > 0.0, lane_abs(axial_force), axial_force);
  normal_stress = axial * c.inv_area + lane_sqrt(dot(mb, mb)) * c.rim_over_bending;
  // The twisting moment lies along the axis: its length is |M_n . n|.
  shear_stress = lane_sqrt(dot(fs, fs)) * c.inv_area + lane_abs(dot(mn, axis)) * c.rim_over_polar;
}

// Kinematics of the pair and the state, as numbers of type T.
template <class T>
struct LawState {
  T reference_length;
  V3<T> axis, shear_force, twisting_moment, bending_moment;
};

// One undamped step of the law (the damping terms are the caller's, see parallel_bond_step).
// Writes the elastic loads' force and moment on sphere i, the levers, the stresses, and
// updates the state. The break test and the loads on the spheres follow in the caller.
template <class T>
struct LawStep {
  V3<T> n, v_t, w_n, w_t;
  T v_n, lever_i, lever_j, distance;
  T axial_force, normal_stress, shear_stress;
};

template <class T>
inline LawStep<T> law_step(const LawConstants<T>& c, const V3<T>& x_i, const V3<T>& x_j, const V3<T>& v_i, const V3<T>& v_j, const V3<T>& w_i,
                           const V3<T>& w_j, T r_i, T r_j, T dt, LawState<T>& st) {
  LawStep<T> o;
  const V3<T> separation = x_i - x_j;
  o.distance = lane_sqrt(dot(separation, separation));
  const T inv_d = 1.0 / o.distance;
  const V3<T> n = select(o.distance > 0.0, inv_d * separation, st.axis);
  o.n = n;
  const V3<T> spin_rel = w_i - w_j;

  // 1. Turn the stored vectors with the bond frame, keep them in their subspaces. The
  //    smallest rotation a -> n in the form R u = u - ((a + n).u)/(1 + cos) (a + n) + 2 (a.u) n
  //    (the same rotation as Rodrigues' about a x n), then the spin about n; its term along
  //    n is left out because the projection onto the disk plane removes it anyway.
  {
    const V3<T>& a = st.axis;
    const T cos_t = dot(a, n);
    const T spin_angle = dot(splat<T>(0.5) * (w_i + w_j), n) * dt;
    T cs, sn;
    small_sincos(spin_angle, cs, sn);
    V3<T> fs = st.shear_force, mb = st.bending_moment;
    // a = -n (axis flipped in one step) leaves them as they are.
    const auto turns = cos_t > -1.0 + 1e-12;
    const T inv = 1.0 / (1.0 + cos_t);
    const V3<T> h = a + n;
    fs = select(turns, fs + (2.0 * dot(a, fs)) * n - (dot(h, fs) * inv) * h, fs);
    mb = select(turns, mb + (2.0 * dot(a, mb)) * n - (dot(h, mb) * inv) * h, mb);
    fs = cs * fs + sn * cross(n, fs);
    mb = cs * mb + sn * cross(n, mb);
    fs = fs - dot(fs, n) * n;
    mb = mb - dot(mb, n) * n;
    st.shear_force = fs;
    st.bending_moment = mb;
    // The twisting moment lies along the axis: the rotation a -> n takes it to (M_n . a) n,
    // and the spin about n leaves it in place.
    st.twisting_moment = dot(st.twisting_moment, a) * n;
    st.axis = n;
  }

  // 2. Relative motion of the two faces of the bonded disk.
  o.lever_i = o.distance * r_i / (r_i + r_j);
  o.lever_j = o.distance - o.lever_i;
  const V3<T> v_rel = (v_i - o.lever_i * cross(w_i, n)) - (v_j + o.lever_j * cross(w_j, n));
  o.v_n = dot(v_rel, n);
  o.v_t = v_rel - o.v_n * n;
  o.w_n = dot(spin_rel, n) * n;
  o.w_t = spin_rel - o.w_n;

  // 3. Elastic loads: axial in total form, the rest incremental.
  st.shear_force = st.shear_force - (c.k_shear * dt) * o.v_t;
  st.twisting_moment = st.twisting_moment - (c.k_twist * dt) * o.w_n;
  st.bending_moment = st.bending_moment - (c.k_bend * dt) * o.w_t;

  // 4. Stresses.
  law_stresses(c, o.distance, st.reference_length, n, st.shear_force, st.twisting_moment, st.bending_moment, o.axial_force, o.normal_stress,
               o.shear_stress);
  return o;
}

// Loads on both spheres from the force and moment on sphere i. The force acts at the disk
// centre: torque_i = (-l_i n) x F + M,  torque_j = (l_j n) x (-F) - M.
template <class T>
inline void law_loads(const LawStep<T>& o, const V3<T>& force, const V3<T>& moment, V3<T>& torque_i, V3<T>& torque_j) {
  const V3<T> n_cross_f = cross(o.n, force);
  torque_i = moment - o.lever_i * n_cross_f;
  torque_j = -(o.lever_j * n_cross_f) - moment;
}

inline LawState<double> law_state(const BondState& s) {
  return {s.reference_length, v3(s.axis), v3(s.shear_force), v3(s.twisting_moment), v3(s.bending_moment)};
}
inline void store_state(const LawState<double>& l, BondState& s) {
  s.axis = vec3(l.axis);
  s.shear_force = vec3(l.shear_force);
  s.twisting_moment = vec3(l.twisting_moment);
  s.bending_moment = vec3(l.bending_moment);
}

}  // namespace detail

inline BondStresses bond_stresses(const BondConstants& c, const BondState& s, double distance) {
  BondStresses r;
  const detail::LawState<double> l = detail::law_state(s);
  detail::law_stresses(detail::law_constants(c), distance, l.reference_length, l.axis, l.shear_force, l.twisting_moment, l.bending_moment,
                       r.axial_force, r.normal_stress, r.shear_stress);
  return r;
}

// Centre distance as the law computes it.
inline double bond_distance(const Vec3& x_i, const Vec3& x_j) {
  const detail::V3<double> s = detail::v3(x_i) - detail::v3(x_j);
  return std::sqrt(detail::dot(s, s));
}

// One step of an intact bond. `dt` is the time step over which the incremental parts are
// integrated; the velocities are those the integrator pairs with the current positions
// (half-step velocities in flail's velocity Verlet). Updates `state` and writes the loads
// into `load` (all zero when the bond failed; `state` then holds the loads at failure and
// the caller removes the bond). Returns the failure verdict; `stresses` gets the rim stresses.
// `k.effective_mass/inertia` are read only when the bond is damped.
inline BondFailure parallel_bond_step(const BondConstants& c, const BondPair& k, double dt, BondState& state, BondLoad& load,
                                      BondStresses& stresses) {
  using namespace detail;
  LawState<double> st = law_state(state);
  const LawStep<double> o = law_step(law_constants(c), v3(k.position_i), v3(k.position_j), v3(k.velocity_i), v3(k.velocity_j),
                                     v3(k.angular_velocity_i), v3(k.angular_velocity_j), k.radius_i, k.radius_j, dt, st);
  store_state(st, state);
  stresses = {o.axial_force, o.normal_stress, o.shear_stress};
  const BondFailure failure = bond_failure(c, stresses);
  if (failure != BondFailure::none) {
    load = BondLoad{};
    return failure;  // a broken bond carries nothing
  }
  // 5. Optional viscous damping per channel (not stored, not in the stresses).
  V3<double> force = (-o.axial_force) * o.n + st.shear_force;
  V3<double> moment = st.twisting_moment + st.bending_moment;
  if (c.damping_ratio > 0.0) {
    const double two_zeta = 2.0 * c.damping_ratio;
    force =
        force - ((two_zeta * std::sqrt(k.effective_mass * c.k_axial) * o.v_n) * o.n + (two_zeta * std::sqrt(k.effective_mass * c.k_shear)) * o.v_t);
    moment =
        moment - ((two_zeta * std::sqrt(k.effective_inertia * c.k_twist)) * o.w_n + (two_zeta * std::sqrt(k.effective_inertia * c.k_bend)) * o.w_t);
  }
  V3<double> torque_i, torque_j;
  law_loads(o, force, moment, torque_i, torque_j);
  load.force_i = vec3(force);
  load.torque_i = vec3(torque_i);
  load.torque_j = vec3(torque_j);
  return BondFailure::none;
}

// Two undamped bonds at once in the two lanes (bitwise the same as two parallel_bond_step
// calls). Returns true when neither failed; otherwise the loads are not written and the
// caller redoes both bonds one at a time from the states it passed in (kept untouched).
inline bool parallel_bond_step2(const BondConstants& c0, const BondConstants& c1, const BondPair& k0, const BondPair& k1, double dt, BondState& s0,
                                BondState& s1, BondLoad& l0, BondLoad& l1) {
  using namespace detail;
  LawState<Lanes> st{Lanes{s0.reference_length, s1.reference_length}, v3(s0.axis, s1.axis), v3(s0.shear_force, s1.shear_force),
                     v3(s0.twisting_moment, s1.twisting_moment), v3(s0.bending_moment, s1.bending_moment)};
  const LawConstants<Lanes> c = law_constants(c0, c1);
  const LawStep<Lanes> o =
      law_step(c, v3(k0.position_i, k1.position_i), v3(k0.position_j, k1.position_j), v3(k0.velocity_i, k1.velocity_i),
               v3(k0.velocity_j, k1.velocity_j), v3(k0.angular_velocity_i, k1.angular_velocity_i), v3(k0.angular_velocity_j, k1.angular_velocity_j),
               Lanes{k0.radius_i, k1.radius_i}, Lanes{k0.radius_j, k1.radius_j}, Lanes{dt, dt}, st);
  // The break test (both strengths as thresholds; NaN stresses do not break, as one at a time).
  for (int l = 0; l < 2; ++l) {
    if (o.normal_stress[l] >= c.normal_threshold[l] || o.shear_stress[l] >= c.shear_threshold[l]) return false;
  }
  const V3<Lanes> force = (-o.axial_force) * o.n + st.shear_force;
  const V3<Lanes> moment = st.twisting_moment + st.bending_moment;
  V3<Lanes> torque_i, torque_j;
  law_loads(o, force, moment, torque_i, torque_j);
  s0.axis = lane(st.axis, 0);
  s1.axis = lane(st.axis, 1);
  s0.shear_force = lane(st.shear_force, 0);
  s1.shear_force = lane(st.shear_force, 1);
  s0.twisting_moment = lane(st.twisting_moment, 0);
  s1.twisting_moment = lane(st.twisting_moment, 1);
  s0.bending_moment = lane(st.bending_moment, 0);
  s1.bending_moment = lane(st.bending_moment, 1);
  l0.force_i = lane(force, 0);
  l1.force_i = lane(force, 1);
  l0.torque_i = lane(torque_i, 0);
  l1.torque_i = lane(torque_i, 1);
  l0.torque_j = lane(torque_j, 0);
  l1.torque_j = lane(torque_j, 1);
  return true;
}

// The same step with the parameters as given and the full result (both forces, stresses).
inline BondResult parallel_bond(const BondParameters& p, const BondPair& k, double dt, BondState& state) {
  const BondConstants c = bond_constants(p);
  BondLoad load;
  BondStresses st;
  BondResult r;
  r.failure = parallel_bond_step(c, k, dt, state, load, st);
  r.force_i = load.force_i;
  r.force_j = -load.force_i;
  r.torque_i = load.torque_i;
  r.torque_j = load.torque_j;
  r.axial_force = st.axial_force;
  r.normal_stress = st.normal_stress;
  r.shear_stress = st.shear_stress;
  return r;
}

}  // namespace flail::bond
