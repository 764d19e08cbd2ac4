#pragma once
// Sphere-triangle contact geometry. Pure functions: a point or sphere and triangles in,
// closest points and contacts out; no hidden state (the caller owns every buffer).
//
// 1. closest_point_on_triangle: Ericson, "Real-Time Collision Detection" (2005), §5.1.5,
//    "Closest point on triangle to point": Voronoi-region tests with the dot products
//        d1 = ab.ap, d2 = ac.ap, d3 = ab.bp, d4 = ac.bp, d5 = ab.cp, d6 = ac.cp,
//        vc = d1 d4 - d3 d2, vb = d5 d2 - d1 d6, va = d3 d6 - d5 d4,
//    and, in the face region, barycentric coordinates (va, vb, vc) / (va + vb + vc).
//    It also says on which feature (face, edge k, vertex k) the closest point lies.
//
// 2. sphere_mesh_contacts: the contacts of a sphere with one mesh, counted ONCE per flat or
//    convex region. Each candidate triangle within reach yields a raw contact at its closest
//    point; a triangle is a polygon of the surface, not a body of its own, so a sphere on a
//    triangulated plane must not feel the seam between two triangles. The filter (docs/
//    geometry.md, "Contact with a mesh"):
//      order raw contacts by key = (distance, feature rank face < edge < vertex, triangle);
//      a contact on an edge or vertex f of triangle t is dropped when another triangle that
//      also contains f has a contact of smaller key (that triangle's closest point is at
//      least as near, since f is part of it) -- this covers
//        (a) a face contact wins over the edge/vertex contacts of its own edges and vertices,
//        (b) an edge reported from both of its triangles counts once,
//        (c) a vertex reported from several triangles, or lying on a triangle in face or
//            edge contact, counts once or not at all;
//      and any contact of t is dropped when a triangle across a FLAT edge of t has a contact
//      of smaller key (one plane, one contact, even where rounding puts the centre in both
//      face regions). Contacts on faces across convex or concave edges are all kept: on a
//      concave valley (a sphere in an inner corner of a box) two or three faces legitimately
//      push; across a convex ridge two face regions do not overlap.
//    The smallest-key contact is never dropped, so a sphere touching the mesh always gets at
//    least one contact.
//    Sources: this is the feature-based pruning of "duplicate" edge and vertex contacts used
//    by triangle-mesh contact generators: LIGGGHTS' surface meshes deactivate edges and
//    corners shared with coplanar neighbours (fix mesh/surface with fix wall/gran; Kloss et
//    al. 2012, Prog. Comput. Fluid Dyn. 12:140); Hu et al. (2013), "contact detection with
//    triangulated walls" in DEM (as cited in the issue; reference not checked); and the
//    contact-triangle collectors of game physics engines, which prune edge contacts whose
//    edge belongs to a face contact, then vertex contacts whose vertex belongs to a face or
//    edge contact. The distance ordering is flail's: it makes the result independent of the
//    candidate order and of ties between features.
//
// Feature snapping: a closest point within feature_snap_tolerance (in barycentric units, i.e.
// relative to the triangle's size) of an edge or vertex is reported on that edge or vertex,
// so that the two triangles of a seam agree on the feature despite rounding.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

// Where a closest point lies: the face interior, edge k (corner k to corner k+1 mod 3), or
// vertex k (corner k).
enum class TriangleFeature : std::uint8_t { face, edge0, edge1, edge2, vertex0, vertex1, vertex2 };

inline constexpr bool is_edge(TriangleFeature f) { return f == TriangleFeature::edge0 || f == TriangleFeature::edge1 || f == TriangleFeature::edge2; }
inline constexpr bool is_vertex(TriangleFeature f) {
  return f == TriangleFeature::vertex0 || f == TriangleFeature::vertex1 || f == TriangleFeature::vertex2;
}
// 0 face, 1 edge, 2 vertex: the filter's tie-break between features at equal distance.
inline constexpr int feature_rank(TriangleFeature f) { return is_edge(f) ? 1 : (is_vertex(f) ? 2 : 0); }
inline constexpr int edge_index(TriangleFeature f) { return static_cast<int>(f) - 1; }  // edge k
inline constexpr int vertex_index(TriangleFeature f) { return static_cast<int>(f) - 4; }  // vertex k
inline constexpr TriangleFeature edge_feature(int k) { return static_cast<TriangleFeature>(1 + k); }
inline constexpr TriangleFeature vertex_feature(int k) { return static_cast<TriangleFeature>(4 + k); }

inline constexpr double feature_snap_tolerance = 1e-9;

struct ClosestPoint {
  Vec3 point = Vec3::Zero();
  TriangleFeature feature = TriangleFeature::face;
};

// Closest point to p on triangle (a, b, c), Ericson §5.1.5, with feature snapping.
inline ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  constexpr double snap = feature_snap_tolerance;
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::vertex0};  // vertex region A

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::vertex1};  // vertex region B

  // Edge AB (edge 0): p projects onto a + v ab.
  auto on_edge = [](const Vec3& start, const Vec3& end, double v, int k) -> ClosestPoint {
    if (v <= snap) return {start, vertex_feature(k)};
    if (v >= 1.0 - snap) return {end, vertex_feature((k + 1) % 3)};
    return {start + v * (end - start), edge_feature(k)};
  };
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return on_edge(a, b, d1 / (d1 - d3), 0);

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::vertex2};  // vertex region C

  // Edge AC, which is edge 2 (C -> A): p projects onto a + w ac = c + (1 - w) (a - c).
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return on_edge(c, a, 1.0 - d2 / (d2 - d6), 2);

  // Edge BC (edge 1).
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return on_edge(b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 1);
  }

  // Face region: barycentric (u, v, w) = (va, vb, vc) / (va + vb + vc).
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom;
  const double w = vc * denom;
  const double u = 1.0 - v - w;
  const Vec3 q = a + ab * v + ac * w;
  // Within snap of an edge: report the edge (u ~ 0: edge BC, v ~ 0: edge CA, w ~ 0: edge AB);
  // of two edges: report their common vertex.
  const bool near_bc = u <= snap, near_ca = v <= snap, near_ab = w <= snap;
  if (near_bc && near_ca) return {c, TriangleFeature::vertex2};
  if (near_bc && near_ab) return {b, TriangleFeature::vertex1};
  if (near_ca && near_ab) return {a, TriangleFeature::vertex0};
  if (near_bc) return {q, TriangleFeature::edge1};
  if (near_ca) return {q, TriangleFeature::edge2};
  if (near_ab) return {q, TriangleFeature::edge0};
  return {q, TriangleFeature::face};
}

// One contact of a sphere with a mesh triangle.
struct TriangleContact {
  Vec3 point = Vec3::Zero();  // m, closest point on the triangle (the wall's contact point)
  Vec3 normal = Vec3::UnitZ();  // unit, from the wall towards the sphere centre
  double overlap = 0.0;  // m, radius - distance > 0
  double distance = 0.0;  // m, centre to contact point
  std::uint32_t triangle = 0;
  TriangleFeature feature = TriangleFeature::face;
};

// Raw contact of a sphere (centre x, radius r) with triangle t, if the triangle is nearer than
// r. Normal (x - q)/|x - q|; when the centre lies on the triangle (|x - q| below 1e-12 r) the
// face normal is used.
inline bool sphere_triangle_contact(const TriangleMesh& mesh, std::uint32_t t, const Vec3& centre, double radius, TriangleContact& contact) {
  const ClosestPoint cp = closest_point_on_triangle(centre, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
  const Vec3 d = centre - cp.point;
  const double distance_sq = d.squaredNorm();
  if (!(distance_sq < radius * radius)) return false;
  const double distance = std::sqrt(distance_sq);
  contact.point = cp.point;
  contact.distance = distance;
  contact.overlap = radius - distance;
  contact.triangle = t;
  contact.feature = cp.feature;
  contact.normal = distance > 1e-12 * radius ? Vec3(d / distance) : mesh.normal(t);
  return true;
}

namespace detail {

inline bool key_less(const TriangleContact& x, const TriangleContact& y) {
  if (x.distance != y.distance) return x.distance < y.distance;
  const int rx = feature_rank(x.feature);
  const int ry = feature_rank(y.feature);
  if (rx != ry) return rx < ry;
  return x.triangle < y.triangle;
}

inline bool has_vertex(const Triangle& tri, std::uint32_t v) { return tri[0] == v || tri[1] == v || tri[2] == v; }

// Does triangle u contain the edge or vertex feature f of triangle t?
inline bool contains_feature(const TriangleMesh& mesh, std::uint32_t u, std::uint32_t t, TriangleFeature f) {
  const Triangle& tri_t = mesh.triangle(t);
  const Triangle& tri_u = mesh.triangle(u);
  if (is_vertex(f)) return has_vertex(tri_u, tri_t[static_cast<std::size_t>(vertex_index(f))]);
  if (is_edge(f)) {
    const int k = edge_index(f);
    return has_vertex(tri_u, tri_t[static_cast<std::size_t>(k)]) && has_vertex(tri_u, tri_t[static_cast<std::size_t>((k + 1) % 3)]);
  }
  return false;
}

inline bool flat_neighbours(const TriangleMesh& mesh, std::uint32_t t, std::uint32_t u) {
  for (int k = 0; k < 3; ++k) {
    if (mesh.neighbour(t, k) == u && mesh.edge_shape(t, k) == EdgeShape::flat) return true;
  }
  return false;
}

}  // namespace detail

// Contacts of a sphere (centre, radius) with one mesh, filtered as described at the top:
// one contact per flat or convex region touched, several in concave corners. candidates: the
// triangles to test (e.g. TriangleGrid::candidates), any order, duplicates allowed. contacts
// is cleared and filled in ascending triangle order (deterministic). O(k^2) in the number k of
// raw contacts, which is a handful.
inline void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius, std::span<const std::uint32_t> candidates,
                                 std::vector<TriangleContact>& contacts) {
  contacts.clear();
  TriangleContact c;
  for (std::uint32_t t : candidates) {
    if (sphere_triangle_contact(mesh, t, centre, radius, c)) contacts.push_back(c);
  }
  if (contacts.size() < 2) return;
  std::sort(contacts.begin(), contacts.end(), [](const TriangleContact& x, const TriangleContact& y) { return x.triangle < y.triangle; });
  contacts.erase(
      std::unique(contacts.begin(), contacts.end(), [](const TriangleContact& x, const TriangleContact& y) { return x.triangle == y.triangle; }),
      contacts.end());

  // Decide every drop against the unfiltered set (order-independent), then compact. The
  // flags live on the stack for up to 64 raw contacts, far more than a sphere ever has.
  const std::size_t n = contacts.size();
  std::vector<char> heap_flags;
  std::array<char, 64> stack_flags{};
  char* dropped = stack_flags.data();
  if (n > stack_flags.size()) {
    heap_flags.assign(n, 0);
    dropped = heap_flags.data();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const TriangleContact& ci = contacts[i];
    for (std::size_t j = 0; j < n; ++j) {
      const TriangleContact& cj = contacts[j];
      if (j == i || !detail::key_less(cj, ci)) continue;
      if ((ci.feature != TriangleFeature::face && detail::contains_feature(mesh, cj.triangle, ci.triangle, ci.feature)) ||
          detail::flat_neighbours(mesh, ci.triangle, cj.triangle)) {
        dropped[i] = 1;
        break;
      }
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!dropped[i]) contacts[kept++] = contacts[i];
  }
  contacts.resize(kept);
}

inline std::vector<TriangleContact> sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& centre, double radius,
                                                         std::span<const std::uint32_t> candidates) {
  std::vector<TriangleContact> contacts;
  sphere_mesh_contacts(mesh, centre, radius, candidates, contacts);
  return contacts;
}

}  // namespace flail::geometry
