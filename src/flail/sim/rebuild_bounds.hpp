#pragma once
// The rebuild criterion's state (neighbour_list.hpp), one part of the step (ARCHITECTURE.md):
// upper bounds, since the last neighbour build, of the displacements' distance from a vector
// common to all (the pairs' list is valid while it is below skin/2) and of any displacement
// (the walls' lists, valid while below the skin). The sweep advances them by its fastest
// |v - u|; the exact test, which reads every particle's position at the build, runs only once a
// bound passes its limit, and then tightens both.
#include "flail/core/types.hpp"

namespace flail {

struct RebuildBounds {
  double spread = 0.0;  // m
  double wall = 0.0;  // m
  // The velocity the spread is measured from until the next build: the centre of the
  // velocities' bounding box at the build (any vector is valid; this one keeps the spread small
  // when the particles move together).
  Vec3 reference_velocity = Vec3::Zero();  // m/s

  // A new build, its velocities centred on u.
  void reset(const Vec3& u = Vec3::Zero()) {
    spread = wall = 0.0;
    reference_velocity = u;
  }
  // One step of dt whose largest |v - u| was `fastest`: each particle moved within
  // `fastest dt` of the common u dt, and within |u| dt + fastest dt of where it was. Returns
  // {spread step, furthest step} for the other bounds that follow the particles.
  struct Step {
    double spread, furthest;
  };
  Step advance(double fastest, double dt) {
    const double s = fastest * dt;
    const double furthest = reference_velocity.norm() * dt + s;  // no particle moved further this step
    spread += s;
    wall += furthest;
    return {s, furthest};
  }
  bool exceeded(double pair_limit, double wall_limit) const { return spread > pair_limit || wall > wall_limit; }

  // Checkpoint part (simulation_state.cpp): spread; with `full` (format 2) the wall bound and
  // the reference velocity too. A format-1 bound was of every displacement: it bounds their
  // spread (about 0) as well.
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& b, bool full) {
    a(b.spread);
    if (full) {
      a(b.wall);
      a(b.reference_velocity);
    } else if constexpr (Archive::reading) {
      b.wall = b.spread;
      b.reference_velocity.setZero();
    }
  }
};

}  // namespace flail
