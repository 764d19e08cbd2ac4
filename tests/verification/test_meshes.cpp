// Triangle-mesh walls in motion: a tilted two-triangle plate against the analytic plane, a
// sphere in a rotating drum below and above the critical speed, the torque on a drum.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_builder.hpp"

using namespace flail;

namespace {

// Drops a sphere onto a plate tilted by 20 degrees about y, as an analytic plane or as a
// two-triangle mesh; returns the apex of the first rebound (centre position).
Vec3 rebound_apex(bool as_mesh) {
  test::Materials m;
  m.restitution = 0.6;
  m.friction = 0.3;
  const double tilt = 20.0 * pi / 180.0;
  const Vec3 normal(std::sin(tilt), 0.0, std::cos(tilt));
  const std::string wall = as_mesh
      ? fmt::format(
            "  - {{type: mesh, material: plate, primitive: {{shape: plate, centre_m: [0, 0, 0], normal: [{}, 0, {}], length_m: 0.2, width_m: "
            "0.2}}}}\n",
            normal.x(), normal.z())
      : fmt::format("  - {{type: plane, material: plate, point_m: [0, 0, 0], normal: [{}, 0, {}]}}\n", normal.x(), normal.z());
  const std::string yaml = test::materials_yaml(m, 7.9e10) + R"(
time: {duration_s: 1, rayleigh_fraction: 0.1}
walls:
)" + wall +
      R"(particles:
  - material: ball
    fill: list
    spheres: [{position_m: [0.003, 0.002, 0.03], radius_m: 0.001}]
)";
  Simulation sim(test::scenario_from(yaml));
  bool touched = false;
  for (int s = 0; s < 2000000; ++s) {
    sim.step();
    if (sim.statistics().wall_contacts > 0) touched = true;
    if (touched && sim.statistics().wall_contacts == 0 && sim.velocity(0).z() < 0.0) break;
  }
  EXPECT_TRUE(touched);
  return sim.particles().position[0];
}

struct DrumRun {
  double min_height = 1e9, max_height = -1e9;  // centre height relative to the axis
  double mean_axial_torque = 0.0;  // N m, over the last third
  double mean_angle = 0.0;  // rad, particle's angle from the bottom, last third
  double mass = 0.0;
};

// One sphere (r = 2 mm) inside an open tube (R = 50 mm) turning about the y axis.
DrumRun drum(double omega, double friction, double rolling, double duration) {
  test::Materials m;
  m.density = 1000;
  m.shear = 1e7;
  m.restitution = 0.3;
  m.friction = friction;
  m.rolling = rolling;
  const std::string yaml = test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: {}, rayleigh_fraction: 0.2}}
walls:
  - name: drum
    type: mesh
    material: plate
    primitive: {{shape: cylinder, base_m: [0, -0.02, 0], axis: [0, 1, 0], radius_m: 0.05, length_m: 0.04, segments: 256, inward: true}}
    motion: [{{type: rotation, axis_point_m: [0, 0, 0], axis: [0, 1, 0], angular_velocity_rad_s: {}}}]
  - {{type: plane, material: plate, point_m: [0, -0.01, 0], normal: [0, 1, 0]}}
  - {{type: plane, material: plate, point_m: [0, 0.01, 0], normal: [0, -1, 0]}}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, -0.047], radius_m: 0.002}}]
)",
                  duration, omega);
  Simulation sim(test::scenario_from(yaml));
  DrumRun r;
  r.mass = sim.particles().mass(0);
  const auto steps = static_cast<std::uint64_t>(duration / sim.time_step());
  std::uint64_t averaged = 0;
  for (std::uint64_t s = 0; s < steps; ++s) {
    sim.step();
    const Vec3 x = sim.particles().position[0];
    r.min_height = std::min(r.min_height, x.z());
    r.max_height = std::max(r.max_height, x.z());
    if (s > 2 * steps / 3) {
      r.mean_axial_torque += sim.mesh_loads()[0].axial_torque;
      r.mean_angle += std::atan2(x.x(), -x.z());
      ++averaged;
    }
  }
  r.mean_axial_torque /= static_cast<double>(averaged);
  r.mean_angle /= static_cast<double>(averaged);
  return r;
}

}  // namespace

TEST(MeshPlate, BouncesLikeTheAnalyticPlane) {
  // Issue #3: same rebound height and direction within 0.5 %.
  const Vec3 plane = rebound_apex(false);
  const Vec3 mesh = rebound_apex(true);
  const Vec3 start(0.003, 0.002, 0.03);
  const Vec3 d_plane = plane - start, d_mesh = mesh - start;
  EXPECT_NEAR(mesh.z() / plane.z(), 1.0, 0.005) << mesh.transpose() << " vs " << plane.transpose();
  EXPECT_NEAR(d_mesh.norm() / d_plane.norm(), 1.0, 0.005);
  EXPECT_NEAR(d_mesh.normalized().dot(d_plane.normalized()), 1.0, 1e-4);
  EXPECT_GT(std::abs(d_plane.x()), 1e-3);  // the tilt throws the sphere sideways
}

TEST(MeshDrum, SlowDrumSphereRollsAtTheBottom) {
  // Below the critical speed sqrt(g/R) a rolling sphere stays in the lower part.
  const double critical = std::sqrt(9.81 / 0.05);
  const DrumRun r = drum(0.3 * critical, 0.5, 0.0, 1.0);
  EXPECT_LT(r.max_height, -0.03) << "rose to " << r.max_height;
}

TEST(MeshDrum, FastDrumCarriesTheSphereRound) {
  // Above the critical speed a sphere that cannot roll or slide is carried over the top.
  const double critical = std::sqrt(9.81 / 0.05);
  const DrumRun r = drum(2.0 * critical, 1.0, 1.0, 0.5);
  EXPECT_GT(r.max_height, 0.04) << "rose only to " << r.max_height;
  // The same sphere below the critical speed slides back before the top.
  const DrumRun slow = drum(0.5 * critical, 1.0, 1.0, 0.5);
  EXPECT_LT(slow.max_height, 0.0) << "rose to " << slow.max_height;
}

TEST(MeshDrum, AxialTorqueOfASlidingParticle) {
  // A non-rolling sphere dragged up the wall of a slowly turning drum slides at the angle
  // where friction holds gravity's tangential part: friction = m g sin(theta) at radius R,
  // so the torque on the drum is m g R sin(theta) (rolling torques excluded, as EDEM does),
  // with theta < 0: the drum turns +y, carries the sphere towards -x, and the load brakes it.
  // Tolerance 2 % (issue #3). The angle itself is atan(mu) for a quasi-static slide.
  const double mu = 0.3, omega = 0.5;
  const DrumRun r = drum(omega, mu, 0.6, 1.5);
  const double expected = r.mass * 9.81 * 0.05 * std::sin(r.mean_angle);
  EXPECT_LT(r.mean_axial_torque, 0.0);  // opposes the rotation
  EXPECT_NEAR(r.mean_axial_torque / expected, 1.0, 0.02) << r.mean_axial_torque << " vs " << expected;
  EXPECT_NEAR(-r.mean_angle / std::atan(mu), 1.0, 0.05) << r.mean_angle;
}

namespace {

// A sphere at rest on a horizontal plate mesh (static overlap), with the given plate
// motion and surface velocity; returns the simulation after `duration`.
Simulation on_plate(const std::string& motion, const std::string& surface, double duration, double friction = 0.4) {
  test::Materials m;
  m.restitution = 0.5;
  m.friction = friction;
  const double r = 2e-3;
  const double overlap = test::resting_overlap(m, r);
  const std::string yaml = test::materials_yaml(m, 7.9e10) +
      fmt::format(R"(
time: {{duration_s: {}, rayleigh_fraction: 0.2}}
walls:
  - name: belt
    type: mesh
    material: plate
    primitive: {{shape: plate, centre_m: [0, 0, 0], normal: [0, 0, 1], length_m: 0.5, width_m: 0.5}}
    motion: [{}]
    surface_velocity_m_s: {}
particles:
  - material: ball
    fill: list
    spheres: [{{position_m: [0, 0, {}], radius_m: {}}}]
)",
                  duration, motion, surface, r - overlap, r);
  Simulation sim(test::scenario_from(yaml));
  sim.run_steps(static_cast<std::uint64_t>(duration / sim.time_step()));
  return sim;
}

}  // namespace

TEST(MeshConveyor, SphereOnABeltReachesTwoSeventhsOfTheBeltSpeed) {
  // A sphere at rest on a belt moving at u slides until it rolls: v = 2/7 u (the 5/7 rule
  // seen from the belt). Tolerance 2 %.
  const double u = 0.5;
  const Simulation sim = on_plate("", fmt::format("[{}, 0, 0]", u), 0.2);
  EXPECT_NEAR(sim.velocity(0).x() / (2.0 / 7.0 * u), 1.0, 0.02) << sim.velocity(0).transpose();
  EXPECT_NEAR(sim.velocity(0).y(), 0.0, 1e-9);
}

TEST(MeshMotion, LiftingPlateCarriesTheSphere) {
  // A plate lifted at 0.05 m/s from t = 0.02 s carries the resting sphere at that speed.
  const Simulation sim = on_plate("{type: lift, speed_m_s: 0.05, start_s: 0.02}", "[0, 0, 0]", 0.1);
  EXPECT_NEAR(sim.velocity(0).z(), 0.05, 0.05 * 0.01);
  EXPECT_NEAR(sim.particles().position[0].z() - 2e-3, 0.05 * 0.08, 2e-5);  // lifted 4 mm
}

TEST(MeshMotion, TiltingPlateTurnsAboutItsEdge) {
  // Tilting at 10 deg/s about the y axis through x = -0.25 m for 1 s: the pose is a 10 degree
  // rotation about that edge, and the plate's velocity at a point is omega x r.
  MotionSpec tilt;
  tilt.point = Vec3(-0.25, 0, 0);
  tilt.axis = Vec3::UnitY();
  tilt.angular_velocity = -10.0 * pi / 180.0;
  tilt.stop = 1.0;
  const Motion motion({tilt});
  const Eigen::Isometry3d pose = motion.pose(2.0);
  const Vec3 far_edge = pose * Vec3(0.25, 0, 0);
  const double angle = 10.0 * pi / 180.0;
  EXPECT_NEAR(far_edge.x(), -0.25 + 0.5 * std::cos(angle), 1e-12);
  EXPECT_NEAR(far_edge.z(), 0.5 * std::sin(angle), 1e-12);
  EXPECT_NEAR((motion.velocity_at(Vec3(0.25, 0, 0), 0.5) - Vec3(0, 0, 0.5 * 10.0 * pi / 180.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(motion.velocity_at(Vec3(0.25, 0, 0), 1.5), Vec3::Zero());  // stopped
}

TEST(MeshNearList, NeverMissesAContactOfAFastMovingMesh) {
  // A paddle (plate mesh) spinning at 3 000 r/min through a cloud of falling spheres, with a
  // small skin: the near list is built again whenever the paddle or a sphere may have moved
  // too far, and at every step the contacts found through it equal a full grid query.
  test::Materials m;
  const std::string yaml = test::materials_yaml(m, 7.9e10) + R"(
seed: 3
time: {duration_s: 1, rayleigh_fraction: 0.2}
neighbour: {skin_m: 0.0002}
walls:
  - name: paddle
    type: mesh
    material: plate
    primitive: {shape: plate, centre_m: [0.02, 0.02, 0.015], normal: [1, 0, 0], length_direction: [0, 1, 0], length_m: 0.036, width_m: 0.02}
    motion: [{type: rotation, axis_point_m: [0.02, 0.02, 0.015], axis: [0, 0, 1], speed_rpm: 3000}]
  - {type: box, material: plate, min_m: [0, 0, 0], max_m: [0.04, 0.04, 0.06]}
particles:
  - material: ball
    fill: random
    count: 600
    radius: {distribution: uniform, min_m: 0.0008, max_m: 0.0012}
    region: {type: box, min_m: [0.001, 0.001, 0.028], max_m: [0.039, 0.039, 0.058]}
    velocity_m_s: [0, 0, -3]
)";
  Simulation sim(test::scenario_from(yaml));
  std::size_t touched = 0, checked = 0;
  for (int s = 0; s < 4000; ++s) {
    sim.step();
    if (s % 4 != 0) continue;
    ASSERT_EQ(sim.mesh_contact_count(), sim.mesh_contacts_by_full_query()) << "step " << s;
    touched += sim.mesh_contact_count();
    ++checked;
  }
  EXPECT_GT(touched, 200u);  // the paddle hits spheres
  // The paddle's motion alone forces builds (hundreds in 4 000 steps); the rows follow the
  // particles through the neighbour list's reorderings instead of being built again.
  EXPECT_GT(sim.mesh_near_list_builds(), 300u);
  EXPECT_EQ(checked, 1000u);
}
