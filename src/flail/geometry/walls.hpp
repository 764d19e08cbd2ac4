#pragma once
// Analytic walls: infinite planes and axis-aligned boxes. A wall is expanded into wall
// elements, each of which a particle touches at most once (a container box is six planes;
// a solid box is one element whose closest point may lie on a face, an edge or a corner).
// Walls use the same material and interaction tables as particles; as contact partners
// they have infinite radius and mass (physics.md §1.5).
#include <limits>
#include <string>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/material/material.hpp"

namespace flail {

struct WallElement {
  enum class Kind { plane, solid_box };
  Kind kind = Kind::plane;
  Vec3 point = Vec3::Zero();  // m, a point on the plane
  Vec3 normal = Vec3::UnitZ();  // unit normal pointing to the side where particles live
  Vec3 lower = Vec3::Zero();  // m, solid box corners
  Vec3 upper = Vec3::Zero();
  MaterialIndex material = 0;
  std::uint16_t wall = 0;  // index of the user-level wall it belongs to
};

struct Wall {
  std::string name;
  std::string type;  // "plane" or "box"
};

// The solid box's part of wall_distance().
inline double solid_box_distance(const WallElement& w, const Vec3& x, Vec3& normal) {
  const Vec3 closest = x.cwiseMax(w.lower).cwiseMin(w.upper);
  const Vec3 d = x - closest;
  const double dist = d.norm();
  if (dist > 0.0) {
    normal = d / dist;
    return dist;
  }
  // Centre inside the solid: leave through the nearest face (negative distance).
  double best = std::numeric_limits<double>::max();
  for (int a = 0; a < 3; ++a) {
    const double to_lower = x[a] - w.lower[a];
    const double to_upper = w.upper[a] - x[a];
    if (to_lower < best) {
      best = to_lower;
      normal = -Vec3::Unit(a);
    }
    if (to_upper < best) {
      best = to_upper;
      normal = Vec3::Unit(a);
    }
  }
  return -best;
}

// Signed distance from the particle centre to the element surface and the contact normal
// (unit, from the wall towards the particle centre). The plane, the common case, always
// inline (the list rebuild tests every particle against every element).
[[gnu::always_inline]] inline double wall_distance(const WallElement& w, const Vec3& x, Vec3& normal) {
  if (w.kind == WallElement::Kind::plane) {
    normal = w.normal;
    return (x - w.point).dot(w.normal);
  }
  return solid_box_distance(w, x, normal);
}

}  // namespace flail
