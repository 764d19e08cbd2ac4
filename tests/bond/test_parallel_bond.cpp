// Parallel bond law against analytic values: stiffness of each channel, stress formulas,
// break criteria, damping, action = reaction, moment balance, rigid-motion invariance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flail/bond/parallel_bond.hpp"

using namespace flail;
using namespace flail::bond;

namespace {

constexpr double radius = 1e-3;  // m

BondParameters params(BreakCriterion c = BreakCriterion::potyondy_cundall) {
  BondParameters p;
  p.normal_stiffness_per_area = 1e10;
  p.shear_stiffness_per_area = 4e9;
  p.critical_normal_stress = 1e7;
  p.critical_shear_stress = 1e7;
  p.bonded_disk_radius = 0.5e-3;
  p.break_criterion = c;
  return p;
}

BondPair pair_along(const Vec3& axis, double distance) {
  BondPair k;
  k.position_j = Vec3(0.1, -0.2, 0.3);
  k.position_i = k.position_j + distance * axis.normalized();
  k.radius_i = k.radius_j = radius;
  return k;
}

}  // namespace

TEST(ParallelBond, SectionProperties) {
  const BondSection s = bond_section(2e-3);
  EXPECT_DOUBLE_EQ(s.area, pi * 4e-6);
  EXPECT_DOUBLE_EQ(s.second_moment, pi * 16e-12 / 4);
  EXPECT_DOUBLE_EQ(s.polar_moment, 2 * s.second_moment);
}

TEST(ParallelBond, FormationIsStressFree) {
  const BondParameters p = params();
  BondPair k = pair_along(Vec3(1, 2, 3), 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  EXPECT_NEAR(st.reference_length, 2 * radius, 1e-15);
  const BondResult r = parallel_bond(p, k, 1e-6, st);
  EXPECT_EQ(r.force_i.norm(), 0.0);
  EXPECT_EQ(r.torque_i.norm(), 0.0);
  EXPECT_EQ(r.normal_stress, 0.0);
  EXPECT_EQ(r.failure, BondFailure::none);
}

// Total form: F_a = Sn A (d - d0), force on i = -F_a n (pulls i back towards j).
TEST(ParallelBond, AxialForceIsSnATimesElongation) {
  const BondParameters p = params();
  const Vec3 n = Vec3(1, -2, 0.5).normalized();
  BondPair k = pair_along(n, 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  const double stretch = 1e-7;
  k.position_i += stretch * n;
  const BondResult r = parallel_bond(p, k, 1e-6, st);
  const double expected = p.normal_stiffness_per_area * pi * 0.25e-6 * stretch;
  EXPECT_NEAR(r.axial_force / expected, 1.0, 1e-8);
  EXPECT_NEAR((r.force_i + expected * n).norm() / expected, 0.0, 1e-8);
  EXPECT_NEAR(r.normal_stress, expected / (pi * 0.25e-6), 1e-8 * r.normal_stress);
  // Total form: back at d0 the axial force is zero whatever happened in between.
  for (int s = 0; s < 100; ++s) {
    k.position_i += 1e-9 * std::sin(s) * n;
    parallel_bond(p, k, 1e-6, st);
  }
  k.position_i = k.position_j + 2 * radius * n;
  EXPECT_NEAR(parallel_bond(p, k, 1e-6, st).axial_force, 0.0, 1e-12 * expected);
}

// Incremental shear: F_s = -St A delta_t for a tangential slide delta_t of sphere i.
TEST(ParallelBond, ShearStiffnessIsStA) {
  const BondParameters p = params();
  BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  const double dt = 1e-6, speed = 1e-3;
  k.velocity_i = Vec3(0, speed, 0);
  BondResult r;
  const int steps = 100;  // slide 1e-7 m = 5e-5 of the bond length
  for (int s = 0; s < steps; ++s) {
    k.position_i += dt * k.velocity_i;
    r = parallel_bond(p, k, dt, st);
  }
  const double expected = p.shear_stiffness_per_area * pi * 0.25e-6 * speed * dt * steps;
  EXPECT_NEAR(st.shear_force.norm() / expected, 1.0, 1e-6);
  EXPECT_LT(st.shear_force.y(), 0.0);  // opposes the slide
  EXPECT_NEAR(r.shear_stress, expected / (pi * 0.25e-6), 1e-6 * r.shear_stress);
  // The shear force acts at the disk centre (lever l = d/2 for equal spheres).
  EXPECT_NEAR((r.torque_i - (-radius * Vec3::UnitX().cross(r.force_i))).norm(), 0.0, 1e-9 * r.torque_i.norm());
}

// Twisting: M_n = -St J theta_n; relative spin only about the axis.
TEST(ParallelBond, TwistingStiffnessIsStJ) {
  const BondParameters p = params();
  const Vec3 n = Vec3(0.3, 0.4, -1).normalized();
  BondPair k = pair_along(n, 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  const double dt = 1e-6, spin = 2.0;
  k.angular_velocity_i = spin * n;
  BondResult r;
  for (int s = 0; s < 50; ++s) r = parallel_bond(p, k, dt, st);
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const double expected = p.shear_stiffness_per_area * sec.polar_moment * spin * dt * 50;
  EXPECT_NEAR(st.twisting_moment.dot(n) / -expected, 1.0, 1e-12);
  EXPECT_NEAR((r.torque_i + expected * n).norm() / expected, 0.0, 1e-12);
  EXPECT_NEAR((r.torque_j - expected * n).norm() / expected, 0.0, 1e-12);
  EXPECT_NEAR(r.shear_stress, expected * p.bonded_disk_radius / sec.polar_moment, 1e-9 * r.shear_stress);
  EXPECT_LT(r.force_i.norm() * 2 * radius, 1e-12 * expected);  // round-off only
}

// Bending: M_b = -Sn I theta_b. Equal and opposite spins keep the disk faces in place
// (no shear), so the relative rotation is pure bending.
TEST(ParallelBond, BendingStiffnessIsSnI) {
  const BondParameters p = params();
  BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  const double dt = 1e-6, spin = 1.5;
  k.angular_velocity_i = Vec3(0, 0, spin);
  k.angular_velocity_j = Vec3(0, 0, -spin);
  BondResult r;
  for (int s = 0; s < 40; ++s) r = parallel_bond(p, k, dt, st);
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const double expected = p.normal_stiffness_per_area * sec.second_moment * 2 * spin * dt * 40;
  EXPECT_NEAR(-st.bending_moment.z() / expected, 1.0, 1e-12);
  EXPECT_EQ(st.shear_force.norm(), 0.0);
  EXPECT_NEAR(r.normal_stress, expected * p.bonded_disk_radius / sec.second_moment, 1e-9 * r.normal_stress);
}

TEST(ParallelBond, StressFormulasOfBothCriteria) {
  const BondSection s = bond_section(1e-3);
  double sigma = 0, tau = 0;
  BondParameters pc = params(BreakCriterion::potyondy_cundall);
  pc.bonded_disk_radius = 1e-3;
  bond_stresses(pc, s, -2.0, 3.0, 4e-4, 5e-4, sigma, tau);
  EXPECT_DOUBLE_EQ(sigma, -2.0 / s.area + 5e-4 * 1e-3 / s.second_moment);
  EXPECT_DOUBLE_EQ(tau, 3.0 / s.area + 4e-4 * 1e-3 / s.polar_moment);
  BondParameters edem = pc;
  edem.break_criterion = BreakCriterion::edem_compatible;
  bond_stresses(edem, s, -2.0, 3.0, 4e-4, 5e-4, sigma, tau);
  EXPECT_DOUBLE_EQ(sigma, 2.0 / s.area + 5e-4 * 1e-3 / s.second_moment);
}

// Tension breaks under both criteria; compression only under the EDEM-compatible one.
TEST(ParallelBond, BreaksInTensionAndEdemVariantInCompression) {
  for (const auto criterion : {BreakCriterion::potyondy_cundall, BreakCriterion::edem_compatible}) {
    const BondParameters p = params(criterion);
    const double critical_stretch = p.critical_normal_stress / p.normal_stiffness_per_area;  // 1e-3 m
    for (const double sign : {1.0, -1.0}) {
      BondPair k = pair_along(Vec3::UnitZ(), 4 * radius);
      BondState st = form_bond(k.position_i, k.position_j);
      k.position_i.z() += sign * 0.999 * critical_stretch;
      EXPECT_EQ(parallel_bond(p, k, 1e-6, st).failure, BondFailure::none);
      k.position_i.z() += sign * 0.002 * critical_stretch;
      const BondResult r = parallel_bond(p, k, 1e-6, st);
      const bool should_break = sign > 0 || criterion == BreakCriterion::edem_compatible;
      EXPECT_EQ(r.failure, should_break ? BondFailure::normal : BondFailure::none);
      if (should_break) {
        EXPECT_EQ(r.force_i.norm(), 0.0);  // a broken bond carries nothing
        EXPECT_EQ(r.torque_i.norm(), 0.0);
      }
    }
  }
}

TEST(ParallelBond, TorsionBreaksInShear) {
  const BondParameters p = params();
  BondPair k = pair_along(Vec3::UnitY(), 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  const BondSection sec = bond_section(p.bonded_disk_radius);
  // tau = |M_n| R_B / J reaches tau_c at twist angle theta_c = tau_c J / (R_B St J).
  const double theta_c = p.critical_shear_stress / (p.bonded_disk_radius * p.shear_stiffness_per_area);
  const double dt = 1e-6;
  k.angular_velocity_i = Vec3(0, theta_c / (1000.5 * dt), 0);
  int broke_at = -1;
  BondResult r;
  for (int s = 1; s <= 2000 && broke_at < 0; ++s) {
    r = parallel_bond(p, k, dt, st);
    if (r.failure != BondFailure::none) broke_at = s;
  }
  EXPECT_EQ(broke_at, 1001);
  EXPECT_EQ(r.failure, BondFailure::shear);
  EXPECT_NEAR(r.shear_stress / p.critical_shear_stress, 1.0, 1e-3);
  EXPECT_GT(sec.polar_moment, 0.0);
}

// Viscous damping per channel: F_n,d = -2 zeta sqrt(m* Sn A) v_n.
TEST(ParallelBond, AxialDampingForce) {
  BondParameters p = params();
  p.damping_ratio = 0.3;
  BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
  k.effective_mass = 2e-6;
  k.effective_inertia = 1e-12;
  BondState st = form_bond(k.position_i, k.position_j);
  k.velocity_i = Vec3(0.01, 0, 0);
  const BondResult r = parallel_bond(p, k, 1e-9, st);
  const double k_axial = p.normal_stiffness_per_area * bond_section(p.bonded_disk_radius).area;
  const double expected = -2 * 0.3 * std::sqrt(2e-6 * k_axial) * 0.01;
  EXPECT_NEAR(r.force_i.x() / expected, 1.0, 1e-9);
  EXPECT_EQ(r.axial_force, 0.0);  // damping is not an elastic load
}

// f_i = -f_j and the torques balance the couple: tau_i + tau_j + (x_i - x_j) x f_i = 0.
TEST(ParallelBond, ActionReactionAndMomentBalance) {
  BondParameters p = params();
  p.damping_ratio = 0.2;
  p.critical_normal_stress = p.critical_shear_stress = 1e12;
  BondPair k;
  k.position_j = Vec3(0, 0, 0);
  k.position_i = Vec3(1.1e-3, 0.9e-3, -0.4e-3);
  k.radius_i = 0.8e-3;
  k.radius_j = 1.1e-3;
  k.effective_mass = 1e-6;
  k.effective_inertia = 3e-13;
  BondState st = form_bond(k.position_i, k.position_j);
  const double dt = 1e-6;
  for (int s = 0; s < 200; ++s) {
    const double t = s * dt;
    k.velocity_i = Vec3(0.01 * std::cos(3e3 * t), -0.02, 0.005);
    k.velocity_j = Vec3(-0.003, 0.01 * std::sin(2e3 * t), 0.0);
    k.angular_velocity_i = Vec3(3, -5, 2 * std::cos(1e3 * t));
    k.angular_velocity_j = Vec3(-1, 4, 7);
    k.position_i += dt * k.velocity_i;
    k.position_j += dt * k.velocity_j;
    const BondResult r = parallel_bond(p, k, dt, st);
    const double scale = r.force_i.norm() * 2e-3 + r.torque_i.norm();
    ASSERT_GT(scale, 0.0);
    EXPECT_EQ((r.force_i + r.force_j).norm(), 0.0);
    EXPECT_LT((r.torque_i + r.torque_j + (k.position_i - k.position_j).cross(r.force_i)).norm(), 1e-12 * scale);
  }
  EXPECT_GT(st.shear_force.norm(), 0.0);
  EXPECT_GT(st.bending_moment.norm(), 0.0);
  EXPECT_GT(st.twisting_moment.norm(), 0.0);
  // Stored vectors stay in their subspaces of the current frame.
  const Vec3 n = (k.position_i - k.position_j).normalized();
  EXPECT_LT(std::abs(st.shear_force.dot(n)), 1e-12 * st.shear_force.norm());
  EXPECT_LT(std::abs(st.bending_moment.dot(n)), 1e-12 * st.bending_moment.norm());
  EXPECT_NEAR(std::abs(st.twisting_moment.dot(n)), st.twisting_moment.norm(), 1e-12 * st.twisting_moment.norm());
}

// Swapping i and j gives the mirrored result (the law does not prefer one side).
TEST(ParallelBond, SwappingTheSpheresMirrorsTheResult) {
  const BondParameters p = params();
  BondPair a;
  a.position_j = Vec3(0, 0, 0);
  a.position_i = Vec3(2e-3, 0.1e-3, 0);
  a.radius_i = a.radius_j = radius;
  a.velocity_i = Vec3(0.01, 0.02, -0.01);
  a.angular_velocity_i = Vec3(1, 2, 3);
  a.angular_velocity_j = Vec3(-2, 0.5, 1);
  BondPair b = a;
  std::swap(b.position_i, b.position_j);
  std::swap(b.velocity_i, b.velocity_j);
  std::swap(b.angular_velocity_i, b.angular_velocity_j);
  BondState sa = form_bond(a.position_i, a.position_j), sb = form_bond(b.position_i, b.position_j);
  BondResult ra, rb;
  for (int s = 0; s < 30; ++s) {
    ra = parallel_bond(p, a, 1e-6, sa);
    rb = parallel_bond(p, b, 1e-6, sb);
  }
  const double f = ra.force_i.norm(), t = ra.torque_i.norm();
  EXPECT_LT((ra.force_i - rb.force_j).norm(), 1e-12 * f);
  EXPECT_LT((ra.torque_i - rb.torque_j).norm(), 1e-12 * t);
  EXPECT_LT((ra.torque_j - rb.torque_i).norm(), 1e-12 * t);
  EXPECT_NEAR(ra.normal_stress, rb.normal_stress, 1e-12 * ra.normal_stress);
  EXPECT_NEAR(ra.shear_stress, rb.shear_stress, 1e-12 * ra.shear_stress);
}

// A loaded bond carried through a rigid rotation (no relative motion) keeps its stresses,
// and its stored vectors turn with the pair.
TEST(ParallelBond, RigidRotationLeavesStressesUnchanged) {
  BondParameters p = params();
  p.critical_normal_stress = p.critical_shear_stress = 1e12;
  BondPair k;
  k.radius_i = k.radius_j = radius;
  const Vec3 centre(0.01, 0.02, -0.01);
  const Vec3 xi0 = centre + Vec3(1e-3, 0.2e-3, 0), xj0 = centre - Vec3(1e-3, 0.2e-3, 0);
  k.position_i = xi0;
  k.position_j = xj0;
  BondState st = form_bond(xi0, xj0);
  // Preload: stretch, slide, twist and bend.
  const double dt = 1e-6;
  k.velocity_i = Vec3(0.02, -0.03, 0.01);
  k.angular_velocity_i = Vec3(5, -3, 4);
  for (int s = 0; s < 20; ++s) {
    k.position_i += dt * k.velocity_i;
    parallel_bond(p, k, dt, st);
  }
  const Vec3 xi1 = k.position_i, xj1 = k.position_j;
  k.velocity_i = k.velocity_j = k.angular_velocity_i = k.angular_velocity_j = Vec3::Zero();
  const BondResult loaded = parallel_bond(p, k, dt, st);
  const BondState st0 = st;
  ASSERT_GT(loaded.normal_stress, 0.0);
  ASSERT_GT(st0.shear_force.norm(), 0.0);
  ASSERT_GT(st0.twisting_moment.norm(), 0.0);
  ASSERT_GT(st0.bending_moment.norm(), 0.0);

  // One full turn about an axis oblique to the bond (it has a component along the bond too).
  const Vec3 spin_axis = Vec3(0.3, 0.5, 0.8).normalized();
  const double rate = 200.0;  // rad/s
  const int steps = static_cast<int>(std::round(2 * pi / (rate * dt)));
  const Vec3 omega = rate * spin_axis;
  BondResult r;
  double worst = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const Eigen::AngleAxisd rot(rate * s * dt, spin_axis);
    k.position_i = centre + rot * (xi1 - centre);
    k.position_j = centre + rot * (xj1 - centre);
    k.velocity_i = omega.cross(k.position_i - centre);
    k.velocity_j = omega.cross(k.position_j - centre);
    k.angular_velocity_i = k.angular_velocity_j = omega;
    r = parallel_bond(p, k, dt, st);
    worst = std::max({worst, std::abs(r.normal_stress / loaded.normal_stress - 1.0), std::abs(r.shear_stress / loaded.shear_stress - 1.0)});
    if (s == steps / 3) {  // the stored shear force has turned with the pair
      const Vec3 expected = rot * st0.shear_force;
      EXPECT_LT((st.shear_force - expected).norm(), 1e-3 * expected.norm());
      const Vec3 expected_b = rot * st0.bending_moment;
      EXPECT_LT((st.bending_moment - expected_b).norm(), 1e-3 * expected_b.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  // After the turn the stored vectors have turned with the pair.
  const Eigen::AngleAxisd rot(rate * steps * dt, spin_axis);
  const double shear_error = (st.shear_force - rot * st0.shear_force).norm() / st0.shear_force.norm();
  EXPECT_LT(shear_error, 1e-3);
  EXPECT_LT((st.twisting_moment - rot * st0.twisting_moment).norm(), 1e-9 * st0.twisting_moment.norm());
  EXPECT_LT((st.bending_moment - rot * st0.bending_moment).norm(), 1e-3 * st0.bending_moment.norm());
  std::printf("rigid turn: worst stress change %.2e, stored shear force direction error %.2e\n", worst, shear_error);
}

TEST(ParallelBond, ZeroStrengthBreaksAtTheFirstPassEvenUnloaded) {
  BondParameters p = params();
  p.critical_normal_stress = 0.0;
  BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
  BondState st = form_bond(k.position_i, k.position_j);
  EXPECT_EQ(parallel_bond(p, k, 1e-6, st).failure, BondFailure::normal);  // no load at all
  p = params();
  p.critical_shear_stress = 0.0;
  st = form_bond(k.position_i, k.position_j);
  EXPECT_EQ(parallel_bond(p, k, 1e-6, st).failure, BondFailure::shear);
  p = params();  // positive strength, unloaded: intact
  st = form_bond(k.position_i, k.position_j);
  EXPECT_EQ(parallel_bond(p, k, 1e-6, st).failure, BondFailure::none);
}

// Elastic energy of each channel after a prescribed motion, against the work of a linear
// spring over the known displacement: 1/2 k x^2 with x the stretch, slide, twist or bend
// angle integrated here from the prescribed velocities (not read from the bond state).
TEST(ParallelBond, ElasticEnergyOfEachChannel) {
  const BondParameters p = params();
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const double k_n = p.normal_stiffness_per_area * sec.area, k_s = p.shear_stiffness_per_area * sec.area;
  const double k_t = p.shear_stiffness_per_area * sec.polar_moment, k_b = p.normal_stiffness_per_area * sec.second_moment;
  const double dt = 1e-6;
  {  // axial: stretched by delta (total form)
    const Vec3 n = Vec3(1, -2, 0.5).normalized();
    BondPair k = pair_along(n, 2 * radius);
    BondState st = form_bond(k.position_i, k.position_j);
    const double delta = 3e-7;
    k.position_i += delta * n;
    parallel_bond(p, k, dt, st);
    const BondEnergy e = bond_elastic_energy(p, st, (k.position_i - k.position_j).norm());
    EXPECT_NEAR(e.axial / (0.5 * k_n * delta * delta), 1.0, 1e-8);
    EXPECT_EQ(e.shear + e.twisting + e.bending, 0.0);
  }
  {  // shear: sphere i slides across the axis by s = v dt steps
    BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
    BondState st = form_bond(k.position_i, k.position_j);
    const double speed = 1e-3;
    const int steps = 100;
    k.velocity_i = Vec3(0, speed, 0);
    for (int s = 0; s < steps; ++s) {
      k.position_i += dt * k.velocity_i;
      parallel_bond(p, k, dt, st);
    }
    const double slide = speed * dt * steps;
    const BondEnergy e = bond_elastic_energy(p, st, (k.position_i - k.position_j).norm());
    EXPECT_NEAR(e.shear / (0.5 * k_s * slide * slide), 1.0, 2e-6);  // the slide tilts the axis by 5e-5 rad
    // The slide also lengthens the bond a little: d = sqrt(d0^2 + slide^2) (round-off of d
    // relative to the elongation of 2.5e-12 m: 1e-7).
    const double stretch = std::sqrt(4 * radius * radius + slide * slide) - 2 * radius;
    EXPECT_NEAR(e.axial / (0.5 * k_n * stretch * stretch), 1.0, 1e-6);
  }
  {  // twisting: sphere i turns about the axis by phi
    const Vec3 n = Vec3(0.3, 0.4, -1).normalized();
    BondPair k = pair_along(n, 2 * radius);
    BondState st = form_bond(k.position_i, k.position_j);
    const double spin = 2.0;
    const int steps = 50;
    k.angular_velocity_i = spin * n;
    for (int s = 0; s < steps; ++s) parallel_bond(p, k, dt, st);
    const double phi = spin * dt * steps;
    const BondEnergy e = bond_elastic_energy(p, st, (k.position_i - k.position_j).norm());
    EXPECT_NEAR(e.twisting / (0.5 * k_t * phi * phi), 1.0, 1e-12);
    EXPECT_LT(e.shear + e.bending, 1e-20 * e.twisting);
  }
  {  // bent pair: sphere i alone turns by theta about z, perpendicular to the axis: the bond
    // bends by theta and its face on i slides by l_i theta (l_i = R for equal spheres at 2R)
    BondPair k = pair_along(Vec3::UnitX(), 2 * radius);
    BondState st = form_bond(k.position_i, k.position_j);
    const double spin = 1.5;
    const int steps = 40;
    k.angular_velocity_i = Vec3(0, 0, spin);
    for (int s = 0; s < steps; ++s) parallel_bond(p, k, dt, st);
    const double theta = spin * dt * steps;
    const BondEnergy e = bond_elastic_energy(p, st, (k.position_i - k.position_j).norm());
    EXPECT_NEAR(e.bending / (0.5 * k_b * theta * theta), 1.0, 1e-12);
    EXPECT_NEAR(e.shear / (0.5 * k_s * std::pow(radius * theta, 2)), 1.0, 1e-12);
    EXPECT_NEAR(e.total() / (0.5 * k_b * theta * theta + 0.5 * k_s * std::pow(radius * theta, 2)), 1.0, 1e-12);
    EXPECT_EQ(e.twisting, 0.0);
  }
}
