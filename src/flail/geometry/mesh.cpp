#include "flail/geometry/mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "flail/core/error.hpp"

namespace flail::geometry {

namespace {

// One directed triangle edge, keyed by its undirected vertex pair.
struct EdgeRecord {
  std::uint32_t low = 0, high = 0;  // vertex indices, low < high (or equal if degenerate)
  std::uint32_t triangle = 0;
  std::uint8_t edge = 0;
  bool forward = false;  // the triangle runs low -> high
};

std::vector<EdgeRecord> sorted_edges(const std::vector<Triangle>& triangles) {
  std::vector<EdgeRecord> edges;
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles[t][k];
      const std::uint32_t b = triangles[t][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), k, a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeRecord& x, const EdgeRecord& y) {
    if (x.low != y.low) return x.low < y.low;
    if (x.high != y.high) return x.high < y.high;
    if (x.triangle != y.triangle) return x.triangle < y.triangle;
    return x.edge < y.edge;
  });
  return edges;
}

// Calls f(first, last) for each group of records sharing an undirected edge.
template <class F>
void for_each_edge_group(const std::vector<EdgeRecord>& edges, F&& f) {
  std::size_t first = 0;
  while (first < edges.size()) {
    std::size_t last = first + 1;
    while (last < edges.size() && edges[last].low == edges[first].low && edges[last].high == edges[first].high) {
      ++last;
    }
    f(first, last);
    first = last;
  }
}

std::string format_point(const Vec3& p) { return fmt::format("({}, {}, {})", p.x(), p.y(), p.z()); }

}  // namespace

TriangleMesh::TriangleMesh(std::string name, std::vector<Vec3> vertices, std::vector<Triangle> triangles, MaterialIndex material,
                           double flat_edge_tolerance)
    : name_(std::move(name)),
      material_(material),
      flat_edge_tolerance_(flat_edge_tolerance),
      vertices_(std::move(vertices)),
      triangles_(std::move(triangles)) {
  derive();
}

void TriangleMesh::derive() {
  const std::size_t n = triangles_.size();
  normals_.assign(n, Vec3::Zero());
  areas_.assign(n, 0.0);
  neighbours_.assign(n, {no_neighbour, no_neighbour, no_neighbour});
  edge_shapes_.assign(n, {EdgeShape::boundary, EdgeShape::boundary, EdgeShape::boundary});
  vertex_triangle_start_.assign(vertices_.size() + 1, 0);
  vertex_triangles_.clear();

  // Any triangle indexing a missing vertex makes the topology meaningless; validate()
  // reports it, the derived data stays empty-but-sized.
  for (const Triangle& tri : triangles_) {
    for (std::uint32_t v : tri) {
      if (v >= vertices_.size()) return;
    }
  }

  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 cross = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
    const double twice_area = cross.norm();
    areas_[t] = 0.5 * twice_area;
    if (twice_area > 0.0 && std::isfinite(twice_area)) normals_[t] = cross / twice_area;
  }

  // Edge neighbours: an undirected edge used by exactly two triangles joins them.
  const std::vector<EdgeRecord> edges = sorted_edges(triangles_);
  for_each_edge_group(edges, [&](std::size_t first, std::size_t last) {
    if (last - first != 2) return;  // open rim or non-manifold: no neighbour
    const EdgeRecord& a = edges[first];
    const EdgeRecord& b = edges[first + 1];
    neighbours_[a.triangle][a.edge] = b.triangle;
    neighbours_[b.triangle][b.edge] = a.triangle;
  });

  // Edge shape from the neighbour's opposite corner q, seen from triangle t with edge p0-p1:
  //   s = n_t . (q - p0),  h = distance of q from the edge line;
  //   flat if |s| <= tol h (bend angle below tol), convex if s < 0, concave if s > 0.
  // This does not depend on the neighbour's own orientation.
  for (std::size_t t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = neighbours_[t][static_cast<std::size_t>(k)];
      if (u == no_neighbour) continue;
      const std::uint32_t a = triangles_[t][static_cast<std::size_t>(k)];
      const std::uint32_t b = triangles_[t][static_cast<std::size_t>((k + 1) % 3)];
      std::uint32_t opposite = triangles_[u][0];
      for (std::uint32_t v : triangles_[u]) {
        if (v != a && v != b) opposite = v;
      }
      const Vec3& p0 = vertices_[a];
      const Vec3 edge = vertices_[b] - p0;
      const Vec3 to_q = vertices_[opposite] - p0;
      const double s = normals_[t].dot(to_q);
      const double edge_sq = edge.squaredNorm();
      const double h = edge_sq > 0.0 ? edge.cross(to_q).norm() / std::sqrt(edge_sq) : 0.0;
      EdgeShape shape = EdgeShape::flat;
      if (std::abs(s) > flat_edge_tolerance_ * h) shape = s < 0.0 ? EdgeShape::convex : EdgeShape::concave;
      edge_shapes_[t][static_cast<std::size_t>(k)] = shape;
    }
  }

  // Triangles around each vertex (CSR, ascending triangle index).
  for (const Triangle& tri : triangles_) {
    for (std::uint32_t v : tri) ++vertex_triangle_start_[v + 1];
  }
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    vertex_triangle_start_[v + 1] += vertex_triangle_start_[v];
  }
  vertex_triangles_.assign(vertex_triangle_start_.back(), 0);
  std::vector<std::uint32_t> fill(vertex_triangle_start_.begin(), vertex_triangle_start_.end() - 1);
  for (std::size_t t = 0; t < n; ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = triangles_[t][k];
      // A triangle using a vertex twice (degenerate) is listed once.
      if (k > 0 && triangles_[t][k - 1] == v) continue;
      if (k == 2 && triangles_[t][0] == v) continue;
      vertex_triangles_[fill[v]++] = static_cast<std::uint32_t>(t);
    }
  }
  // Close the gaps left by skipped duplicates (only degenerate triangles cause them).
  std::vector<std::uint32_t> start(vertices_.size() + 1, 0);
  std::vector<std::uint32_t> packed;
  packed.reserve(vertex_triangles_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    start[v] = static_cast<std::uint32_t>(packed.size());
    for (std::uint32_t i = vertex_triangle_start_[v]; i < fill[v]; ++i) packed.push_back(vertex_triangles_[i]);
  }
  start[vertices_.size()] = static_cast<std::uint32_t>(packed.size());
  vertex_triangle_start_ = std::move(start);
  vertex_triangles_ = std::move(packed);
}

void TriangleMesh::apply_rigid_motion(const Eigen::Isometry3d& motion) {
  const Eigen::Matrix3d rotation = motion.linear();
  for (Vec3& v : vertices_) v = motion * v;
  for (Vec3& nrm : normals_) nrm = rotation * nrm;
}

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest_sq = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  const double twice_area = (b - a).cross(c - a).norm();
  return !(longest_sq > 0.0) || !(twice_area > degenerate_triangle_tolerance * longest_sq);
}

MeshReport describe(const TriangleMesh& mesh) {
  MeshReport r;
  r.triangle_count = mesh.triangle_count();
  r.vertex_count = mesh.vertex_count();
  r.bounds = bounding_box(mesh);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) r.surface_area += mesh.area(t);

  const std::vector<EdgeRecord> edges = sorted_edges(mesh.triangles());
  for_each_edge_group(edges, [&](std::size_t first, std::size_t last) {
    const std::size_t uses = last - first;
    if (uses == 1)
      ++r.boundary_edge_count;
    else if (uses > 2)
      ++r.non_manifold_edge_count;
    else if (edges[first].forward == edges[first + 1].forward)
      ++r.inconsistent_edge_count;
  });
  r.watertight = !mesh.empty() && r.boundary_edge_count == 0 && r.non_manifold_edge_count == 0 && r.inconsistent_edge_count == 0;
  if (r.watertight) {
    double six_volume = 0.0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      six_volume += mesh.corner(t, 0).dot(mesh.corner(t, 1).cross(mesh.corner(t, 2)));
    }
    r.enclosed_volume = six_volume / 6.0;
  }
  return r;
}

MeshReport validate(const TriangleMesh& mesh, std::string_view source_name) {
  if (mesh.empty()) throw InputError(fmt::format("{}: the mesh has no triangles", source_name));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = tri[static_cast<std::size_t>(k)];
      if (v >= mesh.vertex_count()) {
        throw InputError(fmt::format("{}: facet {}: vertex index {} out of range ({} vertices)", source_name, t, v, mesh.vertex_count()));
      }
      if (!mesh.vertices()[v].allFinite()) {
        throw InputError(
            fmt::format("{}: facet {}: vertex {} has a NaN or infinite coordinate {}", source_name, t, k + 1, format_point(mesh.vertices()[v])));
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || is_degenerate_triangle(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2))) {
      throw InputError(fmt::format("{}: facet {}: zero-area (degenerate) triangle {} {} {}", source_name, t, format_point(mesh.corner(t, 0)),
                                   format_point(mesh.corner(t, 1)), format_point(mesh.corner(t, 2))));
    }
  }
  return describe(mesh);
}

TriangleMesh merge_vertices(const TriangleMesh& mesh, double tolerance) {
  const std::vector<Vec3>& in = mesh.vertices();
  std::vector<Vec3> out;
  std::vector<std::uint32_t> map(in.size(), 0);

  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
      std::uint64_t h = 1469598103934665603ull;
      for (std::int64_t x : c) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>, CellHash> cells;
  // Exact welding uses the coordinates' bit patterns (+0.0 added so that -0 == +0); with a
  // tolerance, cells of that size and a search of the 27 cells around the vertex.
  const bool exact = !(tolerance > 0.0);
  auto cell_of = [&](const Vec3& p) {
    std::array<std::int64_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double x = p[a] + 0.0;
      if (exact) {
        std::int64_t bits = 0;
        std::memcpy(&bits, &x, sizeof bits);
        c[static_cast<std::size_t>(a)] = bits;
      } else {
        // Clamped: a coordinate beyond 2^62 tolerances would overflow the cell index (such
        // vertices share the edge cells, where the distance test still decides).
        const double cell = std::clamp(std::floor(x / tolerance), -0x1p62, 0x1p62);
        c[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(cell);
      }
    }
    return c;
  };

  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec3& p = in[i];
    std::uint32_t found = no_neighbour;
    if (p.allFinite()) {
      const std::array<std::int64_t, 3> c = cell_of(p);
      const int reach = exact ? 0 : 1;
      for (int dx = -reach; dx <= reach; ++dx) {
        for (int dy = -reach; dy <= reach; ++dy) {
          for (int dz = -reach; dz <= reach; ++dz) {
            const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (std::uint32_t rep : it->second) {
              const bool same = exact ? out[rep] == p : (out[rep] - p).norm() <= tolerance;
              if (same && rep < found) found = rep;
            }
          }
        }
      }
      if (found == no_neighbour) {
        found = static_cast<std::uint32_t>(out.size());
        out.push_back(p);
        cells[c].push_back(found);
      }
    } else {
      // Non-finite vertices are never welded (validate() names them).
      found = static_cast<std::uint32_t>(out.size());
      out.push_back(p);
    }
    map[i] = found;
  }

  std::vector<Triangle> triangles = mesh.triangles();
  for (Triangle& tri : triangles) {
    for (std::uint32_t& v : tri) {
      if (v < map.size()) v = map[v];
    }
  }
  return TriangleMesh(mesh.name(), std::move(out), std::move(triangles), mesh.material(), mesh.flat_edge_tolerance());
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& motion) {
  TriangleMesh moved = mesh;
  moved.apply_rigid_motion(motion);
  return moved;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Vec3& translation) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = rotation;
  motion.translation() = translation;
  return transformed(mesh, motion);
}

TriangleMesh scaled(const TriangleMesh& mesh, double factor) {
  std::vector<Vec3> vertices = mesh.vertices();
  for (Vec3& v : vertices) v *= factor;
  return TriangleMesh(mesh.name(), std::move(vertices), mesh.triangles(), mesh.material(), mesh.flat_edge_tolerance());
}

TriangleMesh flipped(const TriangleMesh& mesh) {
  std::vector<Triangle> triangles = mesh.triangles();
  for (Triangle& tri : triangles) std::swap(tri[1], tri[2]);
  return TriangleMesh(mesh.name(), mesh.vertices(), std::move(triangles), mesh.material(), mesh.flat_edge_tolerance());
}

TriangleMesh combined(std::span<const TriangleMesh> meshes) {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  for (const TriangleMesh& m : meshes) {
    const auto offset = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), m.vertices().begin(), m.vertices().end());
    for (Triangle tri : m.triangles()) {
      for (std::uint32_t& v : tri) v += offset;
      triangles.push_back(tri);
    }
  }
  if (meshes.empty()) return {};
  return TriangleMesh(meshes.front().name(), std::move(vertices), std::move(triangles), meshes.front().material(),
                      meshes.front().flat_edge_tolerance());
}

BoundingBox bounding_box(const TriangleMesh& mesh) {
  BoundingBox box;
  for (const Triangle& tri : mesh.triangles()) {
    for (std::uint32_t v : tri) {
      if (v < mesh.vertex_count()) box.extend(mesh.vertices()[v]);
    }
  }
  return box;
}

BoundingBox bounding_box(const TriangleMesh& mesh, std::size_t triangle) {
  BoundingBox box;
  for (int k = 0; k < 3; ++k) box.extend(mesh.corner(triangle, k));
  return box;
}

}  // namespace flail::geometry
