// Mesh walls (mesh_pass.hpp): the near list per particle, its reordering, the loads on each
// mesh; and Simulation's mesh pass, the contacts of every particle with every mesh.
#include "flail/sim/mesh_pass.hpp"

#include "flail/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "flail/contact/laws.hpp"
#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/core/parallel.hpp"
#include "flail/core/rng.hpp"
#include "flail/create/fill.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/geometry/triangle_contact.hpp"
#include "flail/neighbour/slab_phases.hpp"
#include "flail/sim/factory.hpp"

namespace flail {

void Simulation::reschedule_motion(const std::string& name, std::size_t k, double start, double stop) {
  std::vector<MeshWall>& meshes = mesh_.walls;
  auto mesh = std::find_if(meshes.begin(), meshes.end(), [&](const MeshWall& m) { return m.name == name; });
  if (mesh == meshes.end()) throw InputError(fmt::format("reschedule_motion: no mesh '{}'", name));
  if (k >= mesh->motion.steps().size()) throw InputError(fmt::format("reschedule_motion: mesh '{}' has no motion step {}", name, k));
  if (mesh->motion.steps()[k].start < time_ || start < time_ || !(stop >= start))
    throw InputError(fmt::format("reschedule_motion: mesh '{}' step {}: only a step that has not begun can move, to start >= now", name, k));
  mesh->motion.reschedule(k, start, stop);
  MotionSpec& spec = scenario_.walls[mesh->wall].mesh.motion[k];
  spec.start = start;
  spec.stop = stop;
}

// Contacts of every particle with every mesh at the current positions and poses. Each
// thread takes a contiguous block of particles and collects its contacts in order; the
// blocks are then joined, so the list is in particle order whatever the thread count. The
// history of a contact is taken from the previous step's row of the same particle.
template <class Law>
void Simulation::mesh_contacts_with(const Law& law) {
  const std::vector<MeshWall>& meshes = mesh_.walls;
  if (meshes.empty()) return;
  ParticleStore& p = particles_;
  const std::size_t n = p.size();
  const double dt = dt_;
  const double t_now = time_;
  const bool type_c = contact_.settings.type_c;
  const MeshContactList& old = mesh_.contacts;
  const bool have_old = old.row_offset.size() == n + 1;

  struct alignas(cache_line) Block {  // one per thread, each on its own cache lines
    MeshContactList part;  // rows of the block (row_offset relative to the block)
    std::size_t contacts = 0;
    WorstOverlap worst;
  };
  if (!mesh_.near_valid(p, search_.settings().skin)) mesh_.build_near(p, search_.settings().skin);
  const MeshNearList& near = mesh_.near;
  // Lab-to-body transforms of this step, once per mesh rather than once per particle.
  std::vector<Eigen::Isometry3d> to_body(meshes.size());
  for (std::size_t mi = 0; mi < meshes.size(); ++mi) to_body[mi] = meshes[mi].pose.inverse();
  auto run_block = [&](std::size_t begin, std::size_t end, Block& b) {
    std::vector<geometry::TriangleContact> found;
    b.part.row_offset.assign(end - begin + 1, 0);
    for (std::size_t i = begin; i < end; ++i) {
      const double r = p.radius[i];
      // The row's triangles, one mesh at a time (sorted by mesh).
      for (std::uint32_t k0 = near.row_offset[i]; k0 < near.row_offset[i + 1];) {
        const std::size_t mi = near.mesh[k0];
        std::uint32_t k1 = k0 + 1;
        while (k1 < near.row_offset[i + 1] && near.mesh[k1] == mi) ++k1;
        const std::span<const std::uint32_t> candidates(near.triangle.data() + k0, k1 - k0);
        k0 = k1;
        const MeshWall& m = meshes[mi];
        const Vec3 x_body = to_body[mi] * p.position[i];
        geometry::sphere_mesh_contacts(m.body, x_body, r, candidates, found);
        for (const auto& c : found) {
          Vec3 history = Vec3::Zero(), rolling = Vec3::Zero();
          if (have_old) {
            for (std::uint32_t k = old.row_offset[i]; k < old.row_offset[i + 1]; ++k) {
              if (old.mesh[k] == mi && old.triangle[k] == c.triangle) {
                history = old.tangential_history[k];
                if (type_c) rolling = old.rolling_history[k];
              }
            }
          }
          const Vec3 normal = m.pose.linear() * c.normal;
          const Vec3 point = m.pose * c.point;
          const double lever = c.distance;
          Vec3 wall_velocity = m.motion.velocity_at(point, t_now);
          if (m.surface_velocity != Vec3::Zero()) wall_velocity += m.surface_velocity - m.surface_velocity.dot(normal) * normal;
          const Vec3 v_rel = p.velocity[i] - lever * p.angular_velocity[i].cross(normal) - wall_velocity;
          const PairParameters& pp = materials_.pair(p.material[i], m.material);
          const auto res =
              law(pp, r, 1.0 / damping_inverse_mass(i, normal, pp.effective_youngs, r, c.overlap), normal, c.overlap, v_rel, dt, history);
          add_wall_loads(i, pp, res, normal, lever, p.angular_velocity[i] - m.motion.angular_velocity(t_now), &rolling);
          b.part.mesh.push_back(static_cast<std::uint16_t>(mi));
          b.part.triangle.push_back(c.triangle);
          b.part.tangential_history.push_back(history);
          if (type_c) b.part.rolling_history.push_back(rolling);
          b.part.force.push_back(res.force);
          b.part.point.push_back(point);
          ++b.contacts;
          if (c.overlap / r > b.worst.fraction) b.worst.set_wall(c.overlap / r, p.id[i], m.wall);
        }
      }
      b.part.row_offset[i - begin + 1] = static_cast<std::uint32_t>(b.part.mesh.size());
    }
  };

  const std::size_t threads = n < parallel_threshold ? 1 : static_cast<std::size_t>(omp_get_max_threads());
  std::vector<Block> blocks(threads);
  if (threads == 1) {
    run_block(0, n, blocks[0]);
  } else {
#pragma omp parallel num_threads(static_cast <int>(threads))
    {
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      // Blocks follow the team size actually granted; unused blocks stay empty.
      run_block(n * me / team, n * (me + 1) / team, blocks[me]);
    }
  }
  // Join the blocks in order. A block that did not run (smaller team) is empty and owns
  // no particles, so join by particle ranges recorded in the row offsets.
  MeshContactList joined;
  joined.row_offset.assign(n + 1, 0);
  std::size_t i0 = 0;
  std::size_t contacts = 0;
  for (auto& b : blocks) {
    const std::size_t rows = b.part.row_offset.empty() ? 0 : b.part.row_offset.size() - 1;
    const auto base = static_cast<std::uint32_t>(joined.mesh.size());
    for (std::size_t r = 0; r < rows; ++r) joined.row_offset[i0 + r + 1] = base + b.part.row_offset[r + 1];
    i0 += rows;
    joined.mesh.insert(joined.mesh.end(), b.part.mesh.begin(), b.part.mesh.end());
    joined.triangle.insert(joined.triangle.end(), b.part.triangle.begin(), b.part.triangle.end());
    joined.tangential_history.insert(joined.tangential_history.end(), b.part.tangential_history.begin(), b.part.tangential_history.end());
    joined.rolling_history.insert(joined.rolling_history.end(), b.part.rolling_history.begin(), b.part.rolling_history.end());
    joined.force.insert(joined.force.end(), b.part.force.begin(), b.part.force.end());
    joined.point.insert(joined.point.end(), b.part.point.begin(), b.part.point.end());
    contacts += b.contacts;
    if (b.worst.fraction > mesh_.worst.fraction) mesh_.worst = b.worst;
  }
  mesh_.contacts = std::move(joined);
  mesh_.contact_count = contacts;
}

void Simulation::mesh_contacts() {
  contact_.settings.law.with_law([&](const auto& law) { mesh_contacts_with(law); });
}

// Largest displacement of any point of mesh m between its pose at the last near-list build
// and now. For rigid motions the displacement P1 x - P0 x is affine in x, so its norm is
// convex and largest at a corner of the mesh's (body-frame) bounding box.
namespace {
double mesh_displacement_bound(const geometry::BoundingBox& box, const Eigen::Isometry3d& then, const Eigen::Isometry3d& now) {
  double worst = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x((c & 1) ? box.upper.x() : box.lower.x(), (c & 2) ? box.upper.y() : box.lower.y(), (c & 4) ? box.upper.z() : box.lower.z());
    worst = std::max(worst, (now * x - then * x).norm());
  }
  return worst;
}
}  // namespace

std::size_t MeshPass::contacts_by_full_query(const ParticleStore& p) const {
  std::vector<std::uint32_t> candidates;
  std::vector<geometry::TriangleContact> found;
  std::size_t count = 0;
  for (const MeshWall& m : walls) {
    const Eigen::Isometry3d to_body = m.pose.inverse();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 x_body = to_body * p.position[i];
      m.grid.candidates(x_body, p.radius[i], candidates);
      geometry::sphere_mesh_contacts(m.body, x_body, p.radius[i], candidates, found);
      count += found.size();
    }
  }
  return count;
}

bool MeshPass::near_valid(const ParticleStore& p, double skin) {
  const std::size_t n = p.size();
  if (near.row_offset.size() != n + 1 || near.pose_at_build.size() != walls.size()) return false;
  double mesh_moved = 0.0;
  for (std::size_t mi = 0; mi < walls.size(); ++mi) {
    if (walls[mi].motion.moves()) mesh_moved = std::max(mesh_moved, mesh_displacement_bound(walls[mi].box, near.pose_at_build[mi], walls[mi].pose));
  }
  if (near.particle_bound + mesh_moved <= skin) return true;
  // The bound (fastest speed times dt, summed) has passed: the true largest move decides.
  near.particle_bound = displacement_extent(p.position, near.position_at_build).largest;
  return near.particle_bound + mesh_moved <= skin;
}

// For each particle, the triangles within r + skin: the grid's candidates of the inflated
// sphere, kept when their closest point is within reach.
void MeshPass::build_near(const ParticleStore& p, double skin) {
  const std::size_t n = p.size();
  std::vector<Eigen::Isometry3d> to_body(walls.size());
  for (std::size_t mi = 0; mi < walls.size(); ++mi) to_body[mi] = walls[mi].pose.inverse();
  struct alignas(cache_line) Block {  // one per thread, each on its own cache lines
    std::vector<std::uint32_t> count;
    std::vector<std::uint16_t> mesh;
    std::vector<std::uint32_t> triangle;
  };
  auto run_block = [&](std::size_t begin, std::size_t end, Block& b) {
    std::vector<std::uint32_t> candidates;
    b.count.assign(end - begin, 0);
    for (std::size_t i = begin; i < end; ++i) {
      const double reach = p.radius[i] + skin;
      const std::size_t before = b.triangle.size();
      for (std::size_t mi = 0; mi < walls.size(); ++mi) {
        const MeshWall& m = walls[mi];
        const Vec3 x_body = to_body[mi] * p.position[i];
        if (((x_body.array() < m.box.lower.array() - reach) || (x_body.array() > m.box.upper.array() + reach)).any()) continue;
        m.grid.candidates(x_body, reach, candidates);
        for (std::uint32_t t : candidates) {
          const geometry::ClosestPoint q = geometry::closest_point_on_triangle(x_body, m.body.corner(t, 0), m.body.corner(t, 1), m.body.corner(t, 2));
          if ((q.point - x_body).squaredNorm() > reach * reach) continue;
          b.mesh.push_back(static_cast<std::uint16_t>(mi));
          b.triangle.push_back(t);
        }
      }
      b.count[i - begin] = static_cast<std::uint32_t>(b.triangle.size() - before);
    }
  };
  const std::size_t threads = n < parallel_threshold ? 1 : static_cast<std::size_t>(omp_get_max_threads());
  std::vector<Block> blocks(threads);
  std::vector<std::size_t> first(threads + 1, n);
  if (threads == 1) {
    first[0] = 0;
    run_block(0, n, blocks[0]);
  } else {
#pragma omp parallel num_threads(static_cast <int>(threads))
    {
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      first[me] = n * me / team;
      run_block(n * me / team, n * (me + 1) / team, blocks[me]);
    }
  }
  near.row_offset.assign(n + 1, 0);
  near.mesh.clear();
  near.triangle.clear();
  for (std::size_t b = 0; b < threads; ++b) {
    for (std::size_t k = 0; k < blocks[b].count.size(); ++k) near.row_offset[first[b] + k + 1] = blocks[b].count[k];
    near.mesh.insert(near.mesh.end(), blocks[b].mesh.begin(), blocks[b].mesh.end());
    near.triangle.insert(near.triangle.end(), blocks[b].triangle.begin(), blocks[b].triangle.end());
  }
  for (std::size_t i = 0; i < n; ++i) near.row_offset[i + 1] += near.row_offset[i];
  near.position_at_build.assign(p.position.begin(), p.position.end());
  near.pose_at_build.resize(walls.size());
  for (std::size_t mi = 0; mi < walls.size(); ++mi) near.pose_at_build[mi] = walls[mi].pose;
  near.particle_bound = 0.0;
  ++near.builds;
}

void MeshPass::reorder(const std::vector<Index>& order, std::size_t n) {
  if (near.row_offset.size() == n + 1 && order.size() == n) {
    std::vector<std::uint32_t> row(n + 1, 0);
    std::vector<std::uint16_t> mesh(near.mesh.size());
    std::vector<std::uint32_t> triangle(near.triangle.size());
    std::vector<Vec3> at_build(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Index oi = order[i];
      const std::uint32_t from = near.row_offset[oi], to = near.row_offset[oi + 1];
      std::copy(near.mesh.begin() + from, near.mesh.begin() + to, mesh.begin() + row[i]);
      std::copy(near.triangle.begin() + from, near.triangle.begin() + to, triangle.begin() + row[i]);
      row[i + 1] = row[i] + (to - from);
      at_build[i] = near.position_at_build[oi];
    }
    near.row_offset = std::move(row);
    near.mesh = std::move(mesh);
    near.triangle = std::move(triangle);
    near.position_at_build = std::move(at_build);
  } else {
    near.row_offset.clear();  // built again before the next mesh pass
  }
  if (contacts.row_offset.size() == n + 1) {
    const MeshContactList& old = contacts;
    MeshContactList moved;
    moved.row_offset.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const Index oi = order[i];
      for (std::uint32_t k = old.row_offset[oi]; k < old.row_offset[oi + 1]; ++k) {
        moved.mesh.push_back(old.mesh[k]);
        moved.triangle.push_back(old.triangle[k]);
        moved.tangential_history.push_back(old.tangential_history[k]);
        if (!old.rolling_history.empty()) moved.rolling_history.push_back(old.rolling_history[k]);
        moved.force.push_back(old.force[k]);
        moved.point.push_back(old.point[k]);
      }
      moved.row_offset[i + 1] = static_cast<std::uint32_t>(moved.mesh.size());
    }
    contacts = std::move(moved);
  }
}

std::vector<MeshLoad> MeshPass::loads(double t) const {
  std::vector<MeshLoad> loads(walls.size());
  std::vector<Vec3> origin(walls.size(), Vec3::Zero()), axis(walls.size(), Vec3::Zero());
  for (std::size_t m = 0; m < walls.size(); ++m) {
    for (const auto& step : walls[m].motion.steps()) {
      if (step.kind == MotionSpec::Kind::rotation) {
        origin[m] = step.point;
        axis[m] = step.axis;
        break;
      }
    }
  }
  const MeshContactList& c = contacts;
  for (std::size_t k = 0; k < c.mesh.size(); ++k) {
    const std::size_t m = c.mesh[k];
    const Vec3 on_part = -c.force[k];
    loads[m].force += on_part;
    loads[m].torque += (c.point[k] - origin[m]).cross(on_part);
  }
  for (std::size_t m = 0; m < walls.size(); ++m) {
    loads[m].axial_torque = loads[m].torque.dot(axis[m]);
    // Power delivered by the part to the particles: -(torque of the particles' load) . omega.
    loads[m].power = -loads[m].torque.dot(walls[m].motion.angular_velocity(t));
    for (const auto& step : walls[m].motion.steps()) {
      if (step.kind == MotionSpec::Kind::translation && step.active(t)) loads[m].power -= loads[m].force.dot(step.velocity);
    }
  }
  return loads;
}

}  // namespace flail
