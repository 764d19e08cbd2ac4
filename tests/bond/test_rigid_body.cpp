// Rigid-body rotation: conservation for an asymmetric free top over 1000 periods, accuracy
// against an independent fine RK4 solution of Euler's equations, the analytic precession of
// a symmetric top, a constant torque about a principal axis, and member-sphere kinematics.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "flail/rigid/rigid_body.hpp"

using namespace flail;
using namespace flail::rigid;

namespace {

// Independent reference: RK4 on Euler's equations I dw/dt = (I w) x w and q' = q (0, w_body)/2.
struct Rk4Top {
  Vec3 moments;
  Quaternion q;
  Vec3 w;  // body frame

  void derivative(const Quaternion& qq, const Vec3& ww, Eigen::Vector4d& dq, Vec3& dw) const {
    dw = (moments.cwiseProduct(ww)).cross(ww).cwiseQuotient(moments);
    const Quaternion p = qq * Quaternion(0, ww.x(), ww.y(), ww.z());
    dq = 0.5 * p.coeffs();
  }
  void step(double h) {
    Eigen::Vector4d k1q, k2q, k3q, k4q;
    Vec3 k1w, k2w, k3w, k4w;
    auto add = [](const Quaternion& a, const Eigen::Vector4d& d, double s) {
      Quaternion r;
      r.coeffs() = a.coeffs() + s * d;
      return r;
    };
    derivative(q, w, k1q, k1w);
    derivative(add(q, k1q, h / 2), w + h / 2 * k1w, k2q, k2w);
    derivative(add(q, k2q, h / 2), w + h / 2 * k2w, k3q, k3w);
    derivative(add(q, k3q, h), w + h * k3w, k4q, k4w);
    q.coeffs() += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    q.normalize();
    w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
  }
};

double angle_between(const Quaternion& a, const Quaternion& b) { return a.angularDistance(b); }

const Vec3 asymmetric_moments(1.0e-9, 2.0e-9, 3.0e-9);  // kg m^2, three different

}  // namespace

// Torque-free asymmetric top at dt = T/100 for 1000 periods (T = 2 pi / |w|): lab-frame L and
// E_rot within 0.1 %, |q| = 1 within 1e-12. Two starts: near the intermediate (unstable) axis,
// which tumbles (Dzhanibekov flips), and a generic spin.
TEST(RigidBody, AsymmetricTopConservesMomentumAndEnergyOver1000Periods) {
  const std::array<Vec3, 2> starts = {Vec3(0.01, 1.0, 0.02), Vec3(0.6, -0.5, 0.7)};
  for (const Vec3& direction : starts) {
    const Vec3 w_body = 100.0 * direction.normalized();  // rad/s
    Quaternion q(Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized()));
    const Vec3 angular_momentum = angular_momentum_from(q, q * w_body, asymmetric_moments);
    Vec3 l = angular_momentum;
    const double e0 = rotational_kinetic_energy(q, l, asymmetric_moments);
    const double period = 2 * pi / w_body.norm();
    const double dt = period / 100;
    double worst_energy = 0, worst_momentum = 0, worst_norm = 0;
    double min_w2 = 1e300, max_w2 = -1e300;  // the intermediate start must really tumble
    for (int n = 0; n < 100 * 1000; ++n) {
      step_rotation(q, l, asymmetric_moments, Vec3::Zero(), dt);
      worst_energy = std::max(worst_energy, std::abs(rotational_kinetic_energy(q, l, asymmetric_moments) / e0 - 1));
      // L recomputed from the state's spin, as a contact model would see it.
      const Vec3 w = angular_velocity(q, l, asymmetric_moments);
      worst_momentum =
          std::max(worst_momentum, (angular_momentum_from(q, w, asymmetric_moments) - angular_momentum).norm() / angular_momentum.norm());
      worst_norm = std::max(worst_norm, std::abs(q.norm() - 1));
      const double w2 = body_angular_velocity(q, l, asymmetric_moments).y();
      min_w2 = std::min(min_w2, w2);
      max_w2 = std::max(max_w2, w2);
    }
    EXPECT_LT(worst_energy, 1e-3);
    EXPECT_LT(worst_momentum, 1e-3);
    EXPECT_LT(worst_norm, 1e-12);
    if (direction.y() == 1.0) {
      EXPECT_LT(min_w2 * max_w2, 0.0) << "the top did not flip";
    }
    std::printf("top start (%.2f, %.2f, %.2f): max |dE/E| = %.3e, max |dL|/|L| = %.3e, max ||q|-1| = %.1e\n", direction.x(), direction.y(),
                direction.z(), worst_energy, worst_momentum, worst_norm);
  }
}

// Orientation agrees with a fine RK4 solution of Euler's equations, and the error falls as
// dt^2 (second-order splitting).
TEST(RigidBody, FreeRotationMatchesEulerEquations) {
  const Vec3 w_body(40.0, -70.0, 55.0);
  const Quaternion q0(Eigen::AngleAxisd(1.1, Vec3(0.3, -0.2, 0.9).normalized()));
  const double period = 2 * pi / w_body.norm();
  const double duration = 5 * period;
  Rk4Top ref{asymmetric_moments, q0, w_body};
  const int ref_steps = 20000;
  for (int n = 0; n < ref_steps; ++n) ref.step(duration / ref_steps);
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    const int steps = 500 * (1 << k);  // dt = T/100 and T/200
    Quaternion q = q0;
    Vec3 l = angular_momentum_from(q0, q0 * w_body, asymmetric_moments);
    for (int n = 0; n < steps; ++n) rotate_free(q, l, asymmetric_moments, duration / steps);
    errors[k] = angle_between(q, ref.q);
  }
  EXPECT_LT(errors[0], 0.05);  // rad, after 5 periods at dt = T/100
  EXPECT_NEAR(errors[0] / errors[1], 4.0, 0.5);
  std::printf("orientation error after 5 periods: %.3e rad (T/100), %.3e rad (T/200)\n", errors[0], errors[1]);
}

// Symmetric top (I1 = I2): the body-frame spin precesses about e3 at W = (I3 - I1)/I1 w3.
TEST(RigidBody, SymmetricTopPrecessesAtTheAnalyticRate) {
  const Vec3 moments(2e-9, 2e-9, 3e-9);
  const Vec3 w0(30.0, 0.0, 80.0);
  Quaternion q = Quaternion::Identity();
  Vec3 l = angular_momentum_from(q, w0, moments);
  const double precession = (moments.z() - moments.x()) / moments.x() * w0.z();
  const double t_end = 3.0 * 2 * pi / precession;
  const int steps = 6000;
  for (int n = 0; n < steps; ++n) rotate_free(q, l, moments, t_end / steps);
  const Vec3 w = body_angular_velocity(q, l, moments);
  const double angle = precession * t_end;
  const Vec3 expected(w0.x() * std::cos(angle), w0.x() * std::sin(angle), w0.z());
  EXPECT_LT((w - expected).norm() / w0.norm(), 1e-3);
}

// Constant lab torque along a principal axis of a body spinning about it:
// L = L0 + T t, theta = w0 t + T t^2 / (2 I3) (the half kicks make this exact).
TEST(RigidBody, ConstantTorqueAboutAPrincipalAxis) {
  const Vec3 moments(1e-9, 2e-9, 3e-9);
  const Quaternion q0(Eigen::AngleAxisd(0.5, Vec3(1, 0, 1).normalized()));
  const Vec3 axis = q0 * Vec3::UnitZ();  // body axis 3 in the lab
  const double w0 = 10.0, torque = 2e-8;  // rad/s, N m
  Quaternion q = q0;
  Vec3 l = moments.z() * w0 * axis;
  const double dt = 1e-4;
  const int steps = 5000;
  for (int n = 0; n < steps; ++n) step_rotation(q, l, moments, torque * axis, dt);
  const double t = steps * dt;
  EXPECT_NEAR(l.dot(axis), moments.z() * w0 + torque * t, 1e-12 * moments.z() * w0);
  const double theta = w0 * t + torque * t * t / (2 * moments.z());
  const Quaternion expected = q0 * Quaternion(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  EXPECT_LT(angle_between(q, expected), 1e-9);
  EXPECT_NEAR(angular_velocity(q, l, moments).dot(axis), w0 + torque * t / moments.z(), 1e-9);
}

TEST(RigidBody, MemberKinematicsAndSummedLoads) {
  const Vec3 moments(1e-9, 2e-9, 3e-9);
  RigidBodyState b;
  b.position = Vec3(0.1, 0.2, 0.3);
  b.velocity = Vec3(1, 0, 0);
  b.orientation = Quaternion(Eigen::AngleAxisd(pi / 2, Vec3::UnitZ()));
  b.angular_momentum = angular_momentum_from(b.orientation, Vec3(0, 0, 5), moments);
  const Vec3 r_body(1e-3, 0, 0);
  EXPECT_LT((member_position(b, r_body) - (b.position + Vec3(0, 1e-3, 0))).norm(), 1e-15);
  // v = v_c + w x r = (1, 0, 0) + (0, 0, 5) x (0, 1e-3, 0) = (1 - 5e-3, 0, 0).
  EXPECT_LT((member_velocity(b, r_body, moments) - Vec3(1 - 5e-3, 0, 0)).norm(), 1e-12);

  const std::vector<Vec3> centres{b.position + Vec3(1e-3, 0, 0), b.position + Vec3(0, -2e-3, 0)};
  const std::vector<Vec3> forces{Vec3(0, 1, 0), Vec3(0, 0, 2)};
  const std::vector<Vec3> torques{Vec3(0, 0, 1e-4), Vec3::Zero()};
  const BodyLoad load = sum_member_loads(b.position, centres, forces, torques);
  EXPECT_LT((load.force - Vec3(0, 1, 2)).norm(), 1e-15);
  // (1e-3,0,0) x (0,1,0) = (0,0,1e-3); (0,-2e-3,0) x (0,0,2) = (-4e-3,0,0); + (0,0,1e-4).
  EXPECT_LT((load.torque - Vec3(-4e-3, 0, 1.1e-3)).norm(), 1e-15);
}
