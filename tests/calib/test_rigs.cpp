// Verification of the calibration rigs against analytic thresholds (docs/calibration.md §6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "flail/calib/rigs.hpp"

using namespace flail;
using namespace flail::calib;

namespace {

// A soft, light specimen material on steel: a long Rayleigh time keeps the runs short.
RigSpec soft_rig(const std::string& rig, const Interaction& contact) {
  RigSpec spec;
  spec.rig = rig;
  spec.physics.materials = {Material{"specimen", 1000.0, 0.3, 1.0e7}, q235_steel()};
  spec.physics.interactions = {InteractionSpec{"specimen", "steel", contact}, InteractionSpec{"specimen", "specimen", contact}};
  spec.specimen.material = "specimen";
  return spec;
}

}  // namespace

TEST(BounceRig, SingleSphereReboundsToRestitutionSquaredTimesHeight) {
  // Tolerance 1 %: at 5 % of the Rayleigh time the restitution is within 0.3 % of its input.
  for (double e : {0.4, 0.6}) {
    RigSpec spec = soft_rig("bounce", Interaction{e, 0.5, 0.0});
    spec.specimen.kind = "sphere";
    spec.specimen.radius = 2e-3;
    spec.physics.rayleigh_fraction = 0.05;
    const BounceResult b = run_bounce(spec, 7);
    const double expected = e * e * spec.bounce.drop_height;
    std::printf("[measured] sphere e %.2f: e^2 H %.4f mm, lowest point %.4f mm, centre of mass %.4f mm\n", e, expected * 1e3,
                b.lowest_point_rebound * 1e3, b.centre_of_mass_rebound * 1e3);
    EXPECT_TRUE(b.returned);
    EXPECT_NEAR(b.lowest_point_rebound / expected, 1.0, 0.01) << "e = " << e;
    // For a sphere the lowest point and the centre of mass rise the same.
    EXPECT_NEAR(b.centre_of_mass_rebound, b.lowest_point_rebound, 1e-3 * expected);
  }
}

TEST(InclineRig, FlatBlockSlidesAtArctanStaticFriction) {
  // Tolerance 0.5 deg on the angle, both modes; they agree within 0.3 deg.
  const double mu = 0.5;
  RigSpec spec = soft_rig("incline", Interaction{0.3, mu, 0.0});
  spec.specimen.kind = "block";
  spec.specimen.radius = 4e-3;
  spec.incline.specimens = 1;
  spec.incline.plate_length = 0.15;
  spec.incline.plate_width = 0.1;
  spec.incline.threshold = 0.2e-3;
  spec.incline.start_angle = 24.0 * deg;
  spec.incline.tilt_rate = 2.0 * deg;
  spec.incline.settle_time = 0.05;
  const double expected = std::atan(mu);
  const InclineResult tilting = run_incline(spec, 1);
  EXPECT_NEAR(tilting.critical_angle / deg, expected / deg, 0.5);

  spec.incline.mode = "bisection";
  spec.incline.bisection_low = 22.0 * deg;
  spec.incline.bisection_high = 30.0 * deg;
  spec.incline.bisection_tolerance = 0.1 * deg;
  spec.incline.hold_time = 0.4;
  const InclineResult bisection = run_incline(spec, 1);
  std::printf("[measured] block mu_s %.2f: expected %.3f deg, tilting %.3f deg, bisection %.3f deg (%d runs)\n", mu, expected / deg,
              tilting.critical_angle / deg, bisection.critical_angle / deg, bisection.runs);
  EXPECT_NEAR(bisection.critical_angle / deg, expected / deg, 0.5);
  EXPECT_NEAR(bisection.critical_angle / deg, tilting.critical_angle / deg, 0.3);
  EXPECT_GT(bisection.runs, 5);
}

TEST(InclineRig, TransverseCylinderRollsAtArctanRollingFriction) {
  // Tolerance 5 % on tan(theta) = mu_r, both modes.
  const double mu_r = 0.05;
  RigSpec spec = soft_rig("incline", Interaction{0.3, 0.8, mu_r});
  spec.specimen.kind = "cylinder";
  spec.specimen.radius = 4e-3;
  spec.specimen.spheres = 4;
  spec.incline.placement = "transverse";
  spec.incline.specimens = 1;
  spec.incline.plate_length = 0.15;
  spec.incline.plate_width = 0.1;
  spec.incline.threshold = 0.2e-3;
  spec.incline.start_angle = 2.0 * deg;
  spec.incline.tilt_rate = 0.5 * deg;
  const InclineResult tilting = run_incline(spec, 1);
  EXPECT_NEAR(std::tan(tilting.critical_angle) / mu_r, 1.0, 0.05) << tilting.critical_angle / deg << " deg";

  spec.incline.mode = "bisection";
  spec.incline.bisection_low = 1.0 * deg;
  spec.incline.bisection_high = 6.0 * deg;
  spec.incline.bisection_tolerance = 0.04 * deg;
  spec.incline.hold_time = 0.5;
  const InclineResult bisection = run_incline(spec, 1);
  std::printf("[measured] cylinder mu_r %.3f: expected %.3f deg, tilting %.3f deg, bisection %.3f deg (%d runs)\n", mu_r, std::atan(mu_r) / deg,
              tilting.critical_angle / deg, bisection.critical_angle / deg, bisection.runs);
  EXPECT_NEAR(std::tan(bisection.critical_angle) / mu_r, 1.0, 0.05) << bisection.critical_angle / deg << " deg";
  EXPECT_NEAR(bisection.critical_angle / deg, tilting.critical_angle / deg, 0.15);
}

TEST(AccumulationRig, ASphereCarriedUpByTheCylinderDoesNotHoldTheLiftUp) {
  // The lift ends when the cylinder's lower edge clears the pile's top. A glume wedged in the
  // cylinder rises with it (issue #21: steepest-ascent group C, whose lift then ran to its end
  // and whose pile image held the carried glume): it is not the pile's top. Edge at 30 mm,
  // lift 50 mm/s; radii 1 mm.
  ParticleStore p;
  const double r = 1e-3, edge = 0.030, lift = 0.05;
  p.add_sphere(0, 0, r, 500, Vec3(0, 0, 0.010), Vec3::Zero(), Vec3::Zero());  // the pile
  p.add_sphere(1, 0, r, 500, Vec3(0, 0, 0.020), Vec3(0, 0, -0.2), Vec3::Zero());  // falling out of the cylinder
  EXPECT_DOUBLE_EQ(pile_top(p, edge, lift), 0.021);
  p.add_sphere(2, 0, r, 500, Vec3(0.005, 0, 0.045), Vec3(0, 0, lift), Vec3::Zero());  // carried: wholly above, rising
  EXPECT_DOUBLE_EQ(pile_top(p, edge, lift), 0.021);
  EXPECT_DOUBLE_EQ(pile_top(p, std::numeric_limits<double>::infinity(), lift), 0.046);  // no edge: every sphere
  p.add_sphere(3, 0, r, 500, Vec3(0, 0, 0.040), Vec3::Zero(), Vec3::Zero());  // at rest above the edge: still inside
  EXPECT_DOUBLE_EQ(pile_top(p, edge, lift), 0.041);
  // The rule at its bounds: half the lift speed, and a sphere that straddles the edge.
  EXPECT_FALSE(carried_by_cylinder(0.045, r, 0.5 * lift, edge, lift));
  EXPECT_TRUE(carried_by_cylinder(0.045, r, 0.51 * lift, edge, lift));
  EXPECT_FALSE(carried_by_cylinder(edge + 0.5 * r, r, lift, edge, lift));
  // A plug: more than max_carried_fraction of the spheres carried off (group C: 7740 of 12000).
  EXPECT_FALSE(fill_jammed(60, 12000, 0.05));  // one glume of 200
  EXPECT_FALSE(fill_jammed(600, 12000, 0.05));  // 5 %: still read
  EXPECT_TRUE(fill_jammed(601, 12000, 0.05));
  EXPECT_TRUE(fill_jammed(7740, 12000, 0.05));
  EXPECT_FALSE(fill_jammed(0, 12000, 0.0));
}

TEST(AccumulationRig, LiftedCylinderLeavesAPileWithBothFlanksMeasured) {
  // A pile exists and is measured; the angle grows with rolling friction (no analytic target).
  auto angle = [](double mu_r, const std::filesystem::path& png_dir) {
    RigSpec spec = soft_rig("accumulation", Interaction{0.3, 0.6, mu_r});
    spec.specimen.kind = "sphere";
    spec.specimen.radius = 2e-3;
    spec.accumulation.specimens = 150;
    spec.accumulation.cylinder_radius = 0.012;
    spec.accumulation.cylinder_height = 0.08;
    spec.accumulation.settle_time = 0.25;
    spec.accumulation.lift_speed = 0.25;
    spec.accumulation.rest_time = 0.3;
    spec.accumulation.image.pixel_size = 0.25e-3;
    const RigOutcome out = run_rig(spec, 3, png_dir);
    return out;
  };
  const auto dir = std::filesystem::temp_directory_path() / "flail_calib_accumulation";
  std::filesystem::create_directories(dir);
  const RigOutcome low = angle(0.05, "");
  const RigOutcome high = angle(0.4, dir);
  std::printf("[measured] pile of 150 spheres: mu_r 0.05 -> %.2f deg, mu_r 0.4 -> %.2f deg (3-D %.2f)\n", low.values[0].second, high.values[0].second,
              high.values[3].second);
  EXPECT_GT(high.values[0].second, low.values[0].second + 2.0);
  EXPECT_GT(high.values[0].second, 10.0);
  EXPECT_LT(high.values[0].second, 60.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "pile.png"));
  if (!std::getenv("FLAIL_KEEP")) std::filesystem::remove_all(dir);
}

TEST(BounceRig, GlumeWithGrainDropsAsOneRigidBodyAndReboundsBelowRestitutionSquaredHeight) {
  // The study's specimen (coarse): one rigid body of 128 spheres; dropped in a random
  // orientation it turns at the impact, so its lowest point rises less than e^2 H.
  RigSpec spec;
  spec.rig = "bounce";
  spec.specimen.kind = "glume_with_grain";
  spec.specimen.fidelity = "coarse";
  spec.bounce.drop_height = 0.02;
  spec.physics.rayleigh_fraction = 0.2;
  spec.physics.interactions = {InteractionSpec{"glume", "steel", Interaction{0.6, 0.625, 0.048}}};
  const BounceResult b = run_bounce(spec, 5);
  std::printf("[measured] glume with grain from 20 mm, e 0.6: lowest point %.3f mm, centre of mass %.3f mm (e^2 H %.1f mm)\n",
              b.lowest_point_rebound * 1e3, b.centre_of_mass_rebound * 1e3, 0.36 * 20.0);
  EXPECT_NEAR(b.first_contact_time, std::sqrt(2 * 0.02 / 9.81), 2e-3);
  EXPECT_GT(b.lowest_point_rebound, 0.0);
  EXPECT_LT(b.lowest_point_rebound, 0.36 * 0.02);
  EXPECT_GE(b.centre_of_mass_rebound, 0.0);
}

TEST(AccumulationRig, FunnelDischargeLeavesAPileBelowTheOutlet) {
  // The funnel option: spheres held by a gate, discharged onto the floor; a pile forms
  // under the outlet (both flanks measured; no analytic target).
  RigSpec spec = soft_rig("accumulation", Interaction{0.3, 0.5, 0.15});
  spec.specimen.kind = "sphere";
  spec.specimen.radius = 2e-3;
  spec.accumulation.method = "funnel";
  spec.accumulation.specimens = 150;
  spec.accumulation.funnel_outlet_radius = 0.012;
  spec.accumulation.funnel_top_radius = 0.04;
  spec.accumulation.funnel_height = 0.05;
  spec.accumulation.outlet_height = 0.03;
  spec.accumulation.settle_time = 0.15;
  spec.accumulation.discharge_time = 0.5;
  spec.accumulation.rest_time = 0.2;
  spec.accumulation.image.pixel_size = 0.25e-3;
  const auto dir = std::filesystem::temp_directory_path() / "flail_calib_funnel";
  std::filesystem::create_directories(dir);
  const RigOutcome out = run_rig(spec, 4, dir);
  std::printf("[measured] funnel pile of 150 spheres: left %.2f, right %.2f, mean %.2f deg, height %.2f mm\n", out.values[1].second,
              out.values[2].second, out.values[0].second, out.values[4].second);
  EXPECT_GT(out.values[1].second, 5.0);
  EXPECT_GT(out.values[2].second, 5.0);
  EXPECT_LT(out.values[0].second, 60.0);
  // The pile is below the outlet: everything left the funnel.
  EXPECT_LT(out.values[4].second, 30.0);
  EXPECT_EQ(out.note.find("funnel"), std::string::npos) << out.note;
  EXPECT_TRUE(std::filesystem::exists(dir / "pile.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "final.vtp"));
  if (!std::getenv("FLAIL_KEEP")) std::filesystem::remove_all(dir);
}
