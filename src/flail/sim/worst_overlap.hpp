#pragma once
// The deepest overlap of a force pass, for the health check and its diagnosis
// (diagnostics.cpp): what each thread's contact pass and the mesh pass saw, merged so that the
// contact it names does not depend on the thread count.
#include <cstdint>
#include <utility>

#include "flail/core/types.hpp"

namespace flail {

struct WorstOverlap {
  double fraction = 0.0;  // overlap over the smaller radius (with a wall: over the particle's)
  ParticleId a = 0, b = 0;  // the two particles; with a wall, a and b = 0
  bool with_wall = false;  // a and a wall (plane, cylinder or mesh) rather than a and b
  std::uint16_t wall = 0;  // index among the scenario's walls

  void set_pair(double f, ParticleId i, ParticleId j) {
    fraction = f;
    a = i;
    b = j;
    with_wall = false;
  }
  void set_wall(double f, ParticleId i, std::uint16_t w) {
    fraction = f;
    a = i;
    b = 0;
    with_wall = true;
    wall = w;
  }
  // The deeper of the two; of two equal ones, the one of the smaller pair of ids.
  void merge(const WorstOverlap& o) {
    if (o.fraction > fraction || (o.fraction == fraction && o.fraction > 0.0 && std::make_pair(o.a, o.b) < std::make_pair(a, b))) *this = o;
  }
};

}  // namespace flail
