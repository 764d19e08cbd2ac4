#include "flail/sim/motion.hpp"

#include <cmath>

namespace flail {

Eigen::Isometry3d Motion::transform(const MotionSpec& m, double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double s = m.elapsed(t);
  if (m.kind == MotionSpec::Kind::rotation) {
    const Eigen::AngleAxisd turn(m.angular_velocity * s, m.axis);
    // x -> R (x - p) + p
    T.linear() = turn.toRotationMatrix();
    T.translation() = m.point - T.linear() * m.point;
  } else {
    T.translation() = m.velocity * s;
  }
  return T;
}

Eigen::Isometry3d Motion::pose(double t) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (const auto& m : steps_) T = transform(m, t) * T;
  return T;
}

Vec3 Motion::velocity_at(const Vec3& x, double t) const {
  // pose = T_k ... T_1. Motion m moves points as they are after T_1..T_m; its velocity
  // field u_m(z) = omega_m x (z - p_m) (or v_m) is carried to the lab by the later maps:
  //   v(x) = sum_m R(B_m) u_m(B_m^-1 x),  B_m = T_k ... T_{m+1}.
  Vec3 v = Vec3::Zero();
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();  // B_m, built from the last motion back
  for (std::size_t k = steps_.size(); k-- > 0;) {
    const MotionSpec& m = steps_[k];
    if (m.active(t)) {
      const Vec3 z = after.inverse() * x;
      const Vec3 u = m.kind == MotionSpec::Kind::rotation ? Vec3((m.angular_velocity * m.axis).cross(z - m.point)) : m.velocity;
      v += after.linear() * u;
    }
    after = after * transform(m, t);
  }
  return v;
}

Vec3 Motion::angular_velocity(double t) const {
  Vec3 w = Vec3::Zero();
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
  for (std::size_t k = steps_.size(); k-- > 0;) {
    const MotionSpec& m = steps_[k];
    if (m.active(t) && m.kind == MotionSpec::Kind::rotation) w += after.linear() * (m.angular_velocity * m.axis);
    after = after * transform(m, t);
  }
  return w;
}

double Motion::speed_bound(double reach) const {
  double bound = 0.0;
  for (const auto& m : steps_) {
    bound += m.kind == MotionSpec::Kind::rotation ? std::abs(m.angular_velocity) * (reach + m.point.norm()) : m.velocity.norm();
  }
  return bound;
}

}  // namespace flail
