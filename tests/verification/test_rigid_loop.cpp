// Rigid multi-sphere bodies in the time loop.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "flail/rigid/rigid_body.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {

std::string drop_yaml(const std::string& spheres, double restitution, double fraction) {
  test::Materials m;
  m.restitution = restitution;
  m.friction = 0.0;
  return test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: 1.0, rayleigh_fraction: {}}}
walls:
  - {{type: plane, material: plate, point_m: [0, 0, 0], normal: [0, 0, 1]}}
particles:
  - material: ball
    fill: list
    spheres: [{}]
)",
                  fraction, spheres);
}

// Largest height of the lowest point of particle `id` (or the body's centre) after the first impact.
double rebound(Simulation& sim, bool centre_of_body) {
  bool touched = false;
  double top = -1e9;
  for (int s = 0; s < 3000000; ++s) {
    sim.step();
    if (sim.statistics().wall_contacts > 0) touched = true;
    const double z = centre_of_body ? sim.rigid_bodies()[0].state.position.z() : sim.particles().position[0].z();
    if (touched && sim.statistics().wall_contacts == 0) {
      if (z < top) break;  // apex passed
      top = z;
    }
  }
  return top;
}

}  // namespace

TEST(RigidBodyLoop, OneSphereBodyMovesLikeAFreeSphere) {
  Simulation free_sphere(test::scenario_from(drop_yaml("{position_m: [0, 0, 0.021], radius_m: 0.001}", 0.5, 0.05)));
  Simulation body(test::scenario_from(drop_yaml("{position_m: [0, 0, 0.021], radius_m: 0.001, body: 0}", 0.5, 0.05)));
  ASSERT_EQ(body.rigid_bodies().size(), 1u);
  EXPECT_NEAR(body.rigid_bodies()[0].mass / free_sphere.particles().mass(0), 1.0, 2e-4);  // octree volume
  const double a = rebound(free_sphere, false), b = rebound(body, true);
  EXPECT_NEAR(b / a, 1.0, 1e-3) << a << " vs " << b;
}

TEST(RigidBodyLoop, VerticalGrainReboundsWithItsRestitution) {
  // Eight overlapping spheres on a vertical line (a grain falling end first): the lowest
  // member's contact acts through the centre of mass, so the body rebounds to e^2 H
  // (centre of mass), tolerance 2 %, with no spin.
  std::string spheres;
  for (int k = 0; k < 8; ++k) {
    spheres += fmt::format("{}{{position_m: [0, 0, {}], radius_m: 0.0012, body: 3}}", k ? ", " : "", 0.0212 + 0.0008 * k);
  }
  Simulation sim(test::scenario_from(drop_yaml(spheres, 0.5, 0.025)));
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  const double z0 = sim.rigid_bodies()[0].state.position.z();
  const double lowest0 = 0.0212 - 0.0012;  // lowest point above the plate
  const double z_contact = z0 - lowest0;  // centre height when the lowest point touches
  const double top = rebound(sim, true);
  EXPECT_NEAR((top - z_contact) / (0.25 * lowest0), 1.0, 0.02) << top;
  EXPECT_LT(sim.rigid_bodies()[0].state.angular_momentum.norm(), 1e-15);
}

class MemberDampingModes : public ::testing::TestWithParam<const char*> {};

TEST_P(MemberDampingModes, TiltedRodStrikingWithOneEndReboundsThereWithItsRestitution) {
  // Three touching spheres on a line tilted 30 degrees from the plate, falling at 1 m/s
  // without gravity or friction: the lowest sphere strikes and the rod starts to turn. The
  // contact point opposes the mass m_eff = 1 / (1/M + (r x n)^2 / I), here about half the
  // rod's mass; its normal velocity must come back at e times the approach speed (2 %), as a
  // sphere's does. Sizing the damping on the rod's mass M instead (as LIGGGHTS' multisphere
  // does) over-damps the impact: e about 0.37 for an input of 0.5.
  const double r = 1e-3, tilt = pi / 6.0, e = 0.5;
  const Vec3 axis(std::cos(tilt), 0.0, std::sin(tilt));
  const double centre_z = r + 2.0 * r * std::sin(tilt) + 2e-4;  // lowest point 0.2 mm above the plate
  std::string spheres;
  for (int k = -1; k <= 1; ++k) {
    const Vec3 c = Vec3(0, 0, centre_z) + (2.0 * r * k) * axis;
    spheres +=
        fmt::format("{}{{position_m: [{}, {}, {}], radius_m: {}, body: 0, velocity_m_s: [0, 0, -1]}}", k > -1 ? ", " : "", c.x(), c.y(), c.z(), r);
  }
  std::string yaml = drop_yaml(spheres, e, 0.02);
  yaml += fmt::format("gravity_m_s2: [0, 0, 0]\ncontact: {{member_damping: {}}}\n", GetParam());
  Simulation sim(test::scenario_from(yaml));
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  const RigidBody& body = sim.rigid_bodies()[0];
  // Normal velocity of the lowest point of the striking sphere (id 0), from the body's motion.
  auto contact_point_speed = [&]() {
    const Vec3 w = rigid::angular_velocity(body.state.orientation, body.state.angular_momentum, body.principal_moments);
    const Vec3 point = sim.particles().position[static_cast<std::size_t>(sim.index_of(0))] - Vec3(0, 0, r);
    return (body.state.velocity + w.cross(point - body.state.position)).z();  // no force outside the contact
  };
  bool touched = false;
  double before = 0.0, after = 0.0;
  for (int s = 0; s < 200000; ++s) {
    if (!touched) before = contact_point_speed();
    sim.step();
    if (sim.statistics().wall_contacts > 0) touched = true;
    if (touched && sim.statistics().wall_contacts == 0) {
      after = contact_point_speed();
      break;
    }
  }
  ASSERT_TRUE(touched);
  ASSERT_LT(before, 0.0);
  const double restitution = -after / before;
  std::printf("tilted rod (%s): contact-point restitution %.4f (input %.2f)\n", GetParam(), restitution, e);
  EXPECT_NEAR(restitution / e, 1.0, 0.02);
}

// One contact carries the body: the shared model's share is 1 and it damps as contact_point.
INSTANTIATE_TEST_SUITE_P(SingleContact, MemberDampingModes, ::testing::Values("contact_point", "shared"));

namespace {

// A flat 4 x 4 layer of touching spheres (one rigid body) falls flat from `height` (lowest
// point above the plate) without spin: all 16 members strike at once. Returns the rise of
// the body's centre after the impact over the fall height.
double flat_layer_rebound(const char* damping, double e, double height) {
  const double r = 1e-3;
  std::string spheres;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      spheres += fmt::format("{}{{position_m: [{}, {}, {}], radius_m: {}, body: 0}}", i + j ? ", " : "", 2 * r * i, 2 * r * j, r + height, r);
  std::string yaml = drop_yaml(spheres, e, 0.05);
  yaml += fmt::format("contact: {{member_damping: {}}}\n", damping);
  Simulation sim(test::scenario_from(yaml));
  // Highest centre after the first impact, until the body lands again (or rests: an
  // over-damped layer never leaves the plate).
  bool touched = false, flying = false;
  double top = 0.0;
  for (int s = 0; s < 400000; ++s) {
    sim.step();
    const double z = sim.rigid_bodies()[0].state.position.z();
    const bool contact = sim.statistics().wall_contacts > 0;
    if (contact && flying) break;
    if (contact) touched = true;
    if (touched && !contact) flying = true;
    if (touched) top = std::max(top, z);
  }
  return (top - r) / height;
}

}  // namespace

TEST(RigidBodyLoop, FlatLayerLandingOnSixteenSpheresReboundsWithItsRestitutionWhenTheContactsShareTheBody) {
  // Sixteen equal contacts in parallel carry the body: together a stiffness 16 S on the mass
  // M. Damping each with the body's mass (body) or the mass at its contact point (about M
  // here: the levers are small) gives each contact the damping of one that carries M alone,
  // sqrt(16) = 4 times what the sixteen need together, so the layer keeps far less than e^2
  // of its height. The shared model gives contact k the mass M S_k / sum S: the sum of the
  // dampings is that of one contact of stiffness 16 S on M, and the layer rebounds to
  // e^2 H like a sphere, up to the levers' rotational compliance that the shared model keeps
  // per contact (measured 5.5 % high at e = 0.4, 3.1 % at 0.6; tolerance 7 %, i.e. the
  // restitution within 3.5 %).
  for (const double e : {0.4, 0.6}) {
    const double height = 0.01;
    const double shared = flat_layer_rebound("shared", e, height);
    const double body = flat_layer_rebound("body", e, height);
    const double point = flat_layer_rebound("contact_point", e, height);
    std::printf("flat layer, e = %.1f: rebound / (e^2 H) shared %.4f, body %.4f, contact_point %.4f\n", e, shared / (e * e), body / (e * e),
                point / (e * e));
    EXPECT_NEAR(shared / (e * e), 1.0, 0.07);
    EXPECT_LT(body / (e * e), 0.6);
    EXPECT_LT(point / (e * e), 0.6);
  }
}

TEST(RigidBodyLoop, CollidingBodiesConserveMomentum) {
  // Two dumbbells meet off-centre in free space (friction on, e = 0.5): total linear and
  // angular momentum are conserved (1e-9 relative), and the collision makes them spin.
  test::Materials m;
  m.restitution = 0.5;
  m.friction = 0.5;
  const std::string yaml = test::materials_yaml(m) + R"(
gravity_m_s2: [0, 0, 0]
time: {duration_s: 1.0, rayleigh_fraction: 0.05}
particles:
  - material: ball
    fill: list
    spheres:
      - {position_m: [-0.004, 0.0005, 0], radius_m: 0.001, body: 0, velocity_m_s: [0.5, 0, 0]}
      - {position_m: [-0.004, 0.0020, 0], radius_m: 0.001, body: 0, velocity_m_s: [0.5, 0, 0]}
      - {position_m: [0.004, -0.0005, 0], radius_m: 0.001, body: 1, velocity_m_s: [-0.5, 0, 0]}
      - {position_m: [0.004, -0.0020, 0], radius_m: 0.001, body: 1, velocity_m_s: [-0.5, 0, 0]}
)";
  Simulation sim(test::scenario_from(yaml));
  ASSERT_EQ(sim.rigid_bodies().size(), 2u);
  auto momentum = [&]() {
    Vec3 p = Vec3::Zero(), l = Vec3::Zero();
    for (const auto& b : sim.rigid_bodies()) {
      p += b.mass * b.state.velocity;
      l += b.state.angular_momentum + b.state.position.cross(b.mass * b.state.velocity);
    }
    return std::make_pair(p, l);
  };
  sim.step();
  const auto [p0, l0] = momentum();
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    sim.step();
    touched = touched || sim.statistics().contacts > 0;
    if (touched && sim.statistics().contacts == 0) break;
  }
  ASSERT_TRUE(touched);
  const auto [p1, l1] = momentum();
  const double scale_p = sim.rigid_bodies()[0].mass * 0.5, scale_l = scale_p * 0.004;
  EXPECT_LT((p1 - p0).norm() / scale_p, 1e-9);
  EXPECT_LT((l1 - l0).norm() / scale_l, 1e-9);
  EXPECT_GT(sim.rigid_bodies()[0].state.angular_momentum.norm(), 1e-3 * scale_l);  // it spins
}

namespace {

// A rigid body of two touching spheres (ids 0, 1; radius 1 mm) on the x axis and a free
// sphere (id 2) 0.2 mm beyond the body's second member, bonded to it (bond 1-2 along the line
// of the three centres). The body moves at -v, the free sphere at +v. Gravity off.
std::string body_bonded_to_sphere_yaml(double v, double sigma_c, double rayleigh_fraction) {
  test::Materials m;
  m.friction = 0.0;
  const double r = 1e-3, x0 = r + 1e-4;
  return test::materials_yaml(m) +
      fmt::format(R"(
gravity_m_s2: [0, 0, 0]
time: {{duration_s: 1.0, rayleigh_fraction: {}}}
particles:
  - material: ball
    fill: list
    spheres:
      - {{position_m: [{}, 0, 0], radius_m: {}, body: 0, velocity_m_s: [{}, 0, 0]}}
      - {{position_m: [{}, 0, 0], radius_m: {}, body: 0, velocity_m_s: [{}, 0, 0]}}
      - {{position_m: [{}, 0, 0], radius_m: {}, velocity_m_s: [{}, 0, 0]}}
bond_types:
  - {{name: glue, normal_stiffness_per_area_n_m3: 1e10, shear_stiffness_per_area_n_m3: 5e9, critical_normal_stress_pa: {},
     critical_shear_stress_pa: 1e9, bonded_disk_scale: 0.5}}
bonds:
  list: [{{ids: [1, 2], type: glue}}]
)",
                  rayleigh_fraction, -x0 - 2 * r, r, -v, -x0, r, -v, x0, r, v, sigma_c);
}

constexpr double body_sphere_mass = 2500.0 * 4.0 / 3.0 * pi * 1e-9;  // kg, one 1 mm sphere
constexpr double body_bond_stiffness = 1e10 * pi * 0.25e-6;  // Sn A, N/m (R_B = 0.5 mm)

}  // namespace

// Bond between a rigid-body member and a free sphere: the axial mode is the two-body
// oscillator of the body's mass M = 2m and the sphere's m, T = 2 pi sqrt(m* / (Sn A)) with
// m* = M m / (M + m) = 2m/3. With the member's own mass in m* (m/2) the period would be 13 %
// shorter. Tolerance 1 % (as BondsInLoop.BondedPairOscillatesWithTheAxialPeriod). The axial
// force passes through the body's centre of mass: the body must not turn.
TEST(RigidBodyLoop, BodyBondedToAFreeSphereOscillatesWithTheBodyMass) {
  omp_set_num_threads(1);
  Simulation sim(test::scenario_from(body_bonded_to_sphere_yaml(0.01, 1e9, 0.2)));
  sim.initialise();
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  ASSERT_EQ(sim.bonds().size(), 1u);
  const double body_mass = sim.rigid_bodies()[0].mass;
  EXPECT_NEAR(body_mass / (2 * body_sphere_mass), 1.0, 1e-3);  // octree volume of the union
  const double m_eff = 2.0 * body_sphere_mass / 3.0;
  const double period = 2.0 * pi * std::sqrt(m_eff / body_bond_stiffness);
  const double d0 = sim.bonds().state[0].reference_length;
  const auto& p = sim.particles();
  std::vector<double> crossings;
  double previous = 0.0;
  while (crossings.size() < 6 && sim.time() < 20 * period) {
    sim.step();
    const double elongation =
        (p.position[static_cast<std::size_t>(sim.index_of(1))] - p.position[static_cast<std::size_t>(sim.index_of(2))]).norm() - d0;
    if (previous < 0.0 && elongation >= 0.0) crossings.push_back(sim.time() - sim.time_step() * elongation / (elongation - previous));
    previous = elongation;
  }
  ASSERT_EQ(crossings.size(), 6u);
  const double measured = (crossings.back() - crossings.front()) / 5.0;
  std::printf("period measured %.6e s, analytic (body mass) %.6e s, ratio %.6f; with the member's own mass %.6e s\n", measured, period,
              measured / period, 2.0 * pi * std::sqrt(0.5 * body_sphere_mass / body_bond_stiffness));
  EXPECT_NEAR(measured / period, 1.0, 0.01);
  const double spin_scale = body_sphere_mass * 0.01 * 1e-3;  // m v R
  std::printf("body angular momentum %.2e of m v R\n", sim.rigid_bodies()[0].state.angular_momentum.norm() / spin_scale);
  EXPECT_LT(sim.rigid_bodies()[0].state.angular_momentum.norm(), 1e-9 * spin_scale);
  EXPECT_EQ(sim.statistics().contacts, 0u);
  EXPECT_TRUE(sim.bond_breaks().empty());
}

// Pulled apart, the bond between the member and the free sphere breaks in tension with
// sigma_c <= sigma <= sigma_c + Sn v_rel dt (one step's increment), and the momentum of body
// plus sphere is the same before and after (1e-9 relative): the bond's force on the member
// reaches the whole body.
TEST(RigidBodyLoop, BondToAFreeSphereBreaksAtTheCriticalStress) {
  omp_set_num_threads(1);
  const double sigma_c = 1e5, v = 0.5;
  Simulation sim(test::scenario_from(body_bonded_to_sphere_yaml(v, sigma_c, 0.02)));
  sim.initialise();
  ASSERT_EQ(sim.bonds().size(), 1u);
  auto momentum = [&]() {
    const auto free_index = static_cast<std::size_t>(sim.index_of(2));
    return Vec3(sim.rigid_bodies()[0].mass * sim.rigid_bodies()[0].state.velocity + sim.particles().mass(free_index) * sim.velocity(free_index));
  };
  const Vec3 p0 = momentum();
  for (int s = 0; s < 5000 && sim.bond_breaks().empty(); ++s) sim.step();
  ASSERT_EQ(sim.bond_breaks().size(), 1u);
  const BondBreak& b = sim.bond_breaks()[0];
  EXPECT_EQ(b.criterion, bond::BondFailure::normal);
  EXPECT_EQ(b.id_a, 1u);
  EXPECT_EQ(b.id_b, 2u);
  EXPECT_GE(b.normal_stress, sigma_c);
  EXPECT_LE(b.normal_stress, sigma_c + 1e10 * 2.0 * v * sim.time_step());
  EXPECT_TRUE(sim.bonds().empty());
  sim.run_steps(10);  // apart: no load, the pair drifts
  const Vec3 p1 = momentum();
  const double scale = body_sphere_mass * v;
  std::printf("break at t = %.6g s, sigma/sigma_c = %.4f; momentum change %.2e of m v\n", b.time, b.normal_stress / sigma_c,
              (p1 - p0).norm() / scale);
  EXPECT_LT((p1 - p0).norm() / scale, 1e-9);
  EXPECT_GT(sim.velocity(static_cast<std::size_t>(sim.index_of(2))).x(), 0.0);  // still moving away
}
