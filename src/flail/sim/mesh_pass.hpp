#pragma once
// Mesh walls as a component of the time step: the machine parts (MeshWall), the triangles
// near each particle (MeshNearList), the contacts of the current step with their history
// (MeshContactList), the deepest overlap of the pass, the loads on each part, and its part of
// the checkpoint. Simulation's mesh pass (mesh_pass.cpp: mesh_contacts_with) computes the
// contact forces through it; everything else here needs only the particles and the skin.
#include <cstdint>
#include <string>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/geometry/mesh.hpp"
#include "flail/geometry/mesh_grid.hpp"
#include "flail/material/material.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/sim/motion.hpp"
#include "flail/sim/worst_overlap.hpp"

namespace flail {

// A machine part as a triangle mesh: geometry in its body frame (its pose at t = 0),
// triangles binned once in that frame; particles are looked up in the body frame, so a
// moving part never needs re-binning.
struct MeshWall {
  std::string name;
  std::uint16_t wall = 0;  // index among the scenario's walls
  geometry::TriangleMesh body;
  geometry::TriangleGrid grid;
  geometry::BoundingBox box;  // body frame
  geometry::MeshReport report;  // counts, watertightness, area (printed at start)
  Motion motion;
  Vec3 surface_velocity = Vec3::Zero();  // conveyor belt (m/s, lab frame)
  MaterialIndex material = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // at the current time
};

// Particle-mesh contacts of the current step, CSR by particle; rebuilt every step (parts
// move fast relative to the particles), with the history looked up from the previous step.
struct MeshContactList {
  std::vector<std::uint32_t> row_offset;
  std::vector<std::uint16_t> mesh;
  std::vector<std::uint32_t> triangle;
  std::vector<Vec3> tangential_history;
  std::vector<Vec3> rolling_history;  // type C only (else empty)
  std::vector<Vec3> force;  // N, on the particle
  std::vector<Vec3> point;  // m, contact point (lab)
};

// Triangles that may touch each particle (a Verlet list for meshes): for every particle, the
// triangles of every mesh within radius + skin of it, in the particle's and the mesh's
// positions at the build, as (mesh, triangle) rows sorted by mesh then triangle. A triangle
// within r of a particle now was within r + skin at the build as long as the particle has
// moved less than d_p and no point of the mesh more than d_m with d_p + d_m <= skin; the list
// is built again before that can fail (and at every neighbour-list rebuild, which reorders
// the particles). The contacts found through it are exactly those of a full grid query (the
// extra candidates are tested and rejected), so when the list is rebuilt never changes a
// result: a resumed run builds it afresh.
struct MeshNearList {
  std::vector<std::uint32_t> row_offset;  // size n + 1 when valid, else empty
  std::vector<std::uint16_t> mesh;
  std::vector<std::uint32_t> triangle;
  std::vector<Vec3> position_at_build;  // m, lab, per particle
  std::vector<Eigen::Isometry3d> pose_at_build;  // per mesh
  double particle_bound = 0.0;  // m, bound of any particle's move since the build
  std::size_t builds = 0;
};

// Load on one machine part from the current contacts (rolling-friction torques excluded,
// as in EDEM's default geometry torque).
struct MeshLoad {
  Vec3 force = Vec3::Zero();  // N
  Vec3 torque = Vec3::Zero();  // N m, about the part's first rotation axis point (or origin)
  double axial_torque = 0.0;  // N m, about that axis
  double power = 0.0;  // W, torque . angular velocity (power the part puts in)
};

class MeshPass {
 public:
  // Every part at its pose at time t.
  void place(double t) {
    for (auto& m : walls) m.pose = m.motion.pose(t);
  }
  // The near-list and contact rows follow their particles to a new order (`order`: the old
  // index of each of the n new ones). Reordering moves no particle, so the near list stays
  // valid as long as its bounds say; its rows keep their order, so the pass finds the same
  // contacts in the same order. With particles inserted since its build (rows of another
  // size) it is cleared and built again before the next pass.
  void reorder(const std::vector<Index>& order, std::size_t n);
  // False when the near list may miss a triangle now (or is empty): build it again. skin: the
  // neighbour skin (m).
  bool near_valid(const ParticleStore& p, double skin);
  // MeshNearList at the current positions and poses (blocks of particles per thread, joined
  // in order: the same list for any thread count).
  void build_near(const ParticleStore& p, double skin);
  // Every particle against every mesh by a full grid query (for tests).
  std::size_t contacts_by_full_query(const ParticleStore& p) const;
  // The loads of the current contacts on each part at time t.
  std::vector<MeshLoad> loads(double t) const;
  // Its part of the checkpoint, both ways: the contact rows with their history and the count
  // (the near list is built afresh by a resumed run; the poses follow from the time).
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& s);

  std::vector<MeshWall> walls;
  MeshContactList contacts;
  MeshNearList near;
  std::size_t contact_count = 0;  // of the last pass
  WorstOverlap worst;  // of the step's pass, merged into the force pass's by Simulation
};

template <class Archive, class Self>
void MeshPass::serialise(Archive& a, Self& s) {
  auto& m = s.contacts;
  a(m.row_offset);
  a(m.mesh);
  a(m.triangle);
  a(m.tangential_history);
  a(m.rolling_history);
  a(m.force);
  a(m.point);
  auto count = static_cast<std::uint64_t>(s.contact_count);
  a(count);
  if constexpr (Archive::reading) s.contact_count = count;
}

}  // namespace flail
