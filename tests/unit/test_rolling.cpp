// Rolling friction laws: standard (type A) with its chatter guard, and type C.
#include <gtest/gtest.h>

#include "flail/contact/rolling_friction.hpp"

using namespace flail;
using namespace flail::contact;

TEST(StandardRolling, MagnitudeIsMuFnR) { EXPECT_DOUBLE_EQ(standard_rolling_magnitude(0.05, 2.0, 1e-3), 0.05 * 2.0 * 1e-3); }

TEST(StandardRolling, ConstantTorqueOpposesSpin) {
  const Vec3 spin(0, 10.0, 0);
  const Vec3 t = standard_rolling_torque(1e-6, spin, 1e-9, 1e-6);  // stopping torque 1e-2 >> 1e-6
  EXPECT_NEAR(t.y(), -1e-6, 1e-18);
  EXPECT_EQ(t.x(), 0.0);
}

TEST(StandardRolling, NeverReversesTheSpin) {
  // Near omega = 0 the torque is capped at the value that stops the spin within the step.
  const double inertia = 1e-9, half_dt = 1e-6;
  const Vec3 spin(1e-3, 0, 0);
  const Vec3 t = standard_rolling_torque(1.0, spin, inertia, half_dt);
  const Vec3 after = spin + (half_dt / inertia) * t;
  EXPECT_NEAR(after.norm(), 0.0, 1e-15);
  EXPECT_EQ(standard_rolling_torque(1.0, Vec3::Zero(), inertia, half_dt), Vec3::Zero());
}

TEST(TypeCRolling, SpringThenLimit) {
  Vec3 spring = Vec3::Zero();
  const Vec3 n = Vec3::UnitZ();
  const Vec3 spin(0, 1.0, 0);
  const double kn = 1e5, mu = 0.1, r = 1e-3, fn = 1.0, dt = 1e-6;
  const double kr = 2.25 * kn * mu * mu * r * r;
  const Vec3 t1 = type_c_rolling_torque(mu, kn, fn, r, 1e-9, 0.0, n, spin, dt, spring);
  EXPECT_NEAR(t1.y(), -kr * dt, 1e-18);
  for (int i = 0; i < 100000; ++i) type_c_rolling_torque(mu, kn, fn, r, 1e-9, 0.0, n, spin, dt, spring);
  EXPECT_NEAR(spring.norm(), mu * r * fn, 1e-15);  // fully mobilised: |M| = mu_r R* Fn
  EXPECT_LT(spring.y(), 0.0);
}
