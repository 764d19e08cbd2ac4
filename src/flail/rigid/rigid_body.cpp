#include "flail/rigid/rigid_body.hpp"

#include <cmath>

namespace flail::rigid {

namespace {

// Exact rotation about body axis k for time tau (one term of the split free-rotor flow).
void rotate_about_body_axis(Quaternion& q, Vec3& l_body, const Vec3& moments, int k, double tau) {
  const double phi = tau * l_body[k] / moments[k];
  const double c = std::cos(phi), s = std::sin(phi);
  // Body turns by +phi about e_k: q <- q (cos phi/2, sin phi/2 e_k).
  Vec3 axis = Vec3::Zero();
  axis[k] = std::sin(0.5 * phi);
  q = q * Quaternion(std::cos(0.5 * phi), axis.x(), axis.y(), axis.z());
  // The lab-frame L is fixed, so in the body frame it turns by -phi about e_k.
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const double la = l_body[a], lb = l_body[b];
  l_body[a] = c * la + s * lb;
  l_body[b] = -s * la + c * lb;
}

}  // namespace

void rotate_free(Quaternion& orientation, const Vec3& angular_momentum, const Vec3& principal_moments, double dt, int substeps) {
  const int n = substeps < 1 ? 1 : substeps;
  const double h = dt / n;
  Vec3 l_body = orientation.conjugate() * angular_momentum;
  for (int step = 0; step < n; ++step) {
    rotate_about_body_axis(orientation, l_body, principal_moments, 0, 0.5 * h);
    rotate_about_body_axis(orientation, l_body, principal_moments, 1, 0.5 * h);
    rotate_about_body_axis(orientation, l_body, principal_moments, 2, h);
    rotate_about_body_axis(orientation, l_body, principal_moments, 1, 0.5 * h);
    rotate_about_body_axis(orientation, l_body, principal_moments, 0, 0.5 * h);
  }
  orientation.normalize();
}

void step_rotation(Quaternion& orientation, Vec3& angular_momentum, const Vec3& principal_moments, const Vec3& torque, double dt) {
  angular_momentum += 0.5 * dt * torque;
  rotate_free(orientation, angular_momentum, principal_moments, dt);
  angular_momentum += 0.5 * dt * torque;
}

BodyLoad sum_member_loads(const Vec3& centre_of_mass, std::span<const Vec3> member_centres, std::span<const Vec3> member_forces,
                          std::span<const Vec3> member_torques) {
  BodyLoad load;
  for (std::size_t k = 0; k < member_centres.size(); ++k) {
    load.force += member_forces[k];
    load.torque += (member_centres[k] - centre_of_mass).cross(member_forces[k]);
    if (k < member_torques.size()) load.torque += member_torques[k];
  }
  return load;
}

}  // namespace flail::rigid
