#pragma once
// Triangle meshes for machine parts (drums, plates, concaves, hoppers). A mesh is a list of
// vertices and of triangles indexing them; everything the contact search needs per triangle
// (unit normal, area, edge neighbours, edge convexity, the triangles around each vertex) is
// derived once when the mesh is built and carried along by rigid motions.
//
// Conventions (docs/geometry.md):
//   - SI units (m) inside; file units are converted on input (stl.hpp).
//   - Triangle t has corners vertices[triangles[t][k]], k = 0, 1, 2. Its normal follows the
//     right-hand rule, n = (v1 - v0) x (v2 - v0) / |...| (the STL convention), and for a
//     solid part points out of the material, towards where particles live.
//   - Edge k of a triangle runs from its corner k to corner (k + 1) % 3; vertex k is corner k.
//   - Adjacency needs shared vertex indices: weld STL's per-facet duplicates first
//     (merge_vertices; read_stl does it).
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/material/material.hpp"

namespace flail::geometry {

using Triangle = std::array<std::uint32_t, 3>;  // vertex indices, counter-clockwise seen from
    // the side the normal points to

inline constexpr std::uint32_t no_neighbour = std::numeric_limits<std::uint32_t>::max();

// Shape of the surface across an edge, from the dihedral angle between the two triangles.
//   boundary: the edge has no neighbour (open mesh rim) or more than one (non-manifold);
//   flat:     the normals differ by less than the flat-edge tolerance;
//   convex:   the neighbour bends away from the normal side (a ridge, e.g. a box edge);
//   concave:  the neighbour bends towards the normal side (a valley, e.g. inside a box).
enum class EdgeShape : std::uint8_t { boundary, flat, convex, concave };

// Default flat-edge tolerance: 1e-4 rad (0.0057 degrees). Coplanar triangles from float STL
// data differ by ~1e-7 rad; the coarsest useful faceting of a curved part (a 256-segment
// drum) bends 0.0245 rad per edge, far above it.
inline constexpr double default_flat_edge_tolerance = 1e-4;

// A triangle is degenerate (zero area) when its height is below this fraction of its
// longest edge: |(v1 - v0) x (v2 - v0)| <= tol * (longest edge)^2.
inline constexpr double degenerate_triangle_tolerance = 1e-10;

struct BoundingBox {
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 upper = Vec3::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return (lower.array() > upper.array()).any(); }
  void extend(const Vec3& p) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(upper - lower); }
};

class TriangleMesh {
 public:
  TriangleMesh() = default;
  // Builds the derived data. Does not validate: call validate() on untrusted data (a
  // degenerate triangle gets a zero normal and zero area here).
  TriangleMesh(std::string name, std::vector<Vec3> vertices, std::vector<Triangle> triangles, MaterialIndex material = 0,
               double flat_edge_tolerance = default_flat_edge_tolerance);

  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  MaterialIndex material() const { return material_; }
  void set_material(MaterialIndex material) { material_ = material; }
  double flat_edge_tolerance() const { return flat_edge_tolerance_; }

  std::size_t vertex_count() const { return vertices_.size(); }
  std::size_t triangle_count() const { return triangles_.size(); }
  bool empty() const { return triangles_.empty(); }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const Triangle& triangle(std::size_t t) const { return triangles_[t]; }
  // Corner k of triangle t, m.
  const Vec3& corner(std::size_t t, int k) const { return vertices_[triangles_[t][static_cast<std::size_t>(k)]]; }

  const Vec3& normal(std::size_t t) const { return normals_[t]; }  // unit (zero if degenerate)
  double area(std::size_t t) const { return areas_[t]; }  // m^2
  // Triangle across edge k of t, or no_neighbour (open rim or non-manifold edge).
  std::uint32_t neighbour(std::size_t t, int edge) const { return neighbours_[t][static_cast<std::size_t>(edge)]; }
  EdgeShape edge_shape(std::size_t t, int edge) const { return edge_shapes_[t][static_cast<std::size_t>(edge)]; }
  // Triangles having vertex v as a corner, ascending.
  std::span<const std::uint32_t> triangles_at_vertex(std::size_t v) const {
    return {vertex_triangles_.data() + vertex_triangle_start_[v], vertex_triangle_start_[v + 1] - vertex_triangle_start_[v]};
  }

  // Rigid motion x -> R x + t applied in place: vertices move, normals rotate, topology and
  // edge shapes are kept (they are invariant under rigid motion). R must be a rotation.
  void apply_rigid_motion(const Eigen::Isometry3d& motion);

 private:
  void derive();

  std::string name_;
  MaterialIndex material_ = 0;
  double flat_edge_tolerance_ = default_flat_edge_tolerance;
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Vec3> normals_;
  std::vector<double> areas_;
  std::vector<std::array<std::uint32_t, 3>> neighbours_;
  std::vector<std::array<EdgeShape, 3>> edge_shapes_;
  std::vector<std::uint32_t> vertex_triangle_start_;  // CSR over vertices
  std::vector<std::uint32_t> vertex_triangles_;
};

// What a user should know about a mesh; open meshes are allowed and reported, not refused.
struct MeshReport {
  std::size_t triangle_count = 0;
  std::size_t vertex_count = 0;
  std::size_t boundary_edge_count = 0;  // edges used by one triangle only (open rim)
  std::size_t non_manifold_edge_count = 0;  // edges used by three or more triangles
  std::size_t inconsistent_edge_count = 0;  // edges whose two triangles disagree on orientation
  // Closed: every edge shared by exactly two triangles with consistent orientation.
  bool watertight = false;
  double surface_area = 0.0;  // m^2
  BoundingBox bounds;  // m
  // For watertight meshes: V = 1/6 sum_t v0 . (v1 x v2) (divergence theorem), m^3; positive
  // for outward normals, negative for an inward-facing container.
  std::optional<double> enclosed_volume;
};

// Describes the mesh (never throws).
MeshReport describe(const TriangleMesh& mesh);

// Refuses, with InputError naming source_name and the facet (counted from 0), an empty mesh,
// a vertex with a NaN or infinite coordinate, a triangle indexing a missing vertex or using
// a vertex twice, and a degenerate (zero-area) triangle. Returns describe(mesh).
MeshReport validate(const TriangleMesh& mesh, std::string_view source_name);

// True if triangle (a, b, c) has zero area in the sense of degenerate_triangle_tolerance.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

// Welds vertices closer than tolerance (m; 0 welds exact duplicates only), keeping the first
// occurrence of each vertex in order (deterministic) and re-indexing the triangles. Triangles
// are kept in order, even if welding collapses one (validate() then refuses it).
TriangleMesh merge_vertices(const TriangleMesh& mesh, double tolerance);

// Rigid transforms returning a new mesh.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& motion);
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Vec3& translation);
// Uniform scale about the origin (unit conversion), rebuilds the derived data.
TriangleMesh scaled(const TriangleMesh& mesh, double factor);
// The mesh with every triangle's orientation reversed (normals flipped).
TriangleMesh flipped(const TriangleMesh& mesh);
// Several meshes as one (vertices and triangles concatenated in order; name and material of
// the first).
TriangleMesh combined(std::span<const TriangleMesh> meshes);

BoundingBox bounding_box(const TriangleMesh& mesh);
BoundingBox bounding_box(const TriangleMesh& mesh, std::size_t triangle);

}  // namespace flail::geometry
