#pragma once
// Prescribed rigid motions of machine parts, composable in time. Each motion acts on the
// part in the order listed (a lab-frame map applied after the earlier ones):
//   rotation:     about the axis through `point` with angular velocity omega (rad/s, along
//                 `axis`; r/min and the slope test's tilting rate are converted on input);
//   translation:  at `velocity` (m/s) (the repose test's lifting is one).
// A motion runs between its start and stop times and holds its displacement afterwards.
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include "flail/core/types.hpp"

namespace flail {

struct MotionSpec {
  enum class Kind { rotation, translation };
  Kind kind = Kind::rotation;
  Vec3 point = Vec3::Zero();  // m, a point on the rotation axis (at time 0)
  Vec3 axis = Vec3::UnitZ();  // unit rotation axis
  double angular_velocity = 0.0;  // rad/s about axis (right-hand rule)
  Vec3 velocity = Vec3::Zero();  // m/s, translation
  double start = 0.0;  // s
  double stop = std::numeric_limits<double>::infinity();  // s
  bool active(double t) const { return t > start && t < stop; }
  double elapsed(double t) const { return std::clamp(t, start, stop) - start; }
};

class Motion {
 public:
  Motion() = default;
  explicit Motion(std::vector<MotionSpec> steps) : steps_(std::move(steps)) {}

  bool moves() const { return !steps_.empty(); }
  const std::vector<MotionSpec>& steps() const { return steps_; }
  // Moves step k to run between start and stop (rigs that start a motion when a pile has
  // settled). Only a step that has not begun may be moved: the poses up to now stay.
  void reschedule(std::size_t k, double start, double stop) {
    steps_.at(k).start = start;
    steps_.at(k).stop = stop;
  }

  // Pose at time t: x_lab = pose(t) * x_body (body frame = the part at time 0).
  Eigen::Isometry3d pose(double t) const;

  // Velocity at time t of the part's material point now at lab position x.
  Vec3 velocity_at(const Vec3& x, double t) const;

  // Angular velocity vector of the part at time t (lab frame).
  Vec3 angular_velocity(double t) const;

  // Upper bound of the speed of any point within `reach` of the part's origin (m) at any
  // time; used to bound how far the part moves between neighbour-list builds.
  double speed_bound(double reach) const;

 private:
  static Eigen::Isometry3d transform(const MotionSpec& m, double t);
  std::vector<MotionSpec> steps_;
};

}  // namespace flail
