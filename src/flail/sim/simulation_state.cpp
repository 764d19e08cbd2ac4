// Checkpoint state of Simulation: write_state / read_state (output/checkpoint_file.hpp frames
// them in a file).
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

namespace {
constexpr std::uint64_t state_magic = 0x32544e5054484346ULL;  // "FCHPTNT2"
// Version 1 (until the rebuild criterion's spread): one displacement bound, any particle's.
constexpr std::uint64_t state_magic_v1 = 0x31544e5054484346ULL;  // "FCHPTNT1"

}  // namespace

void Simulation::write_state(std::ostream& out) const {
  io::StateWriter a(out);
  serialise(a, *this);
}

void Simulation::read_state(std::istream& in) {
  if (!schedule_.inserted().empty() || particles_.size() != initial_count_) throw std::runtime_error("read_state needs a fresh simulation");
  io::StateReader a(in);
  serialise(a, *this);
}

// The whole state in file order: header, integrator, factories (before the store: a resumed
// run re-creates the inserted copies' bodies first), particles, neighbour list, walls, mesh
// contacts, bodies, shared stiffness, statistics, bonds, break log, end marker.
template <class Archive, class Self>
void Simulation::serialise(Archive& a, Self& s) {
  constexpr bool reading = Archive::reading;
  std::uint64_t magic = state_magic;
  a(magic);
  if (reading && magic != state_magic && magic != state_magic_v1) throw std::runtime_error("not a flail checkpoint");
  const std::uint64_t version_magic = magic;
  auto count = static_cast<std::uint64_t>(s.particles_.size());
  a(count);
  double dt = s.dt_;
  a(dt);
  if (reading && dt != s.dt_) {
    throw std::runtime_error(fmt::format("checkpoint was written at dt = {:.6g} s; the scenario has dt = {:.6g} s", dt, s.dt_));
  }
  // Integrator: step, time, phase, rebuild bounds.
  a(s.steps_);
  a(s.time_);
  a.flag(s.forces_ready_);
  a.flag(s.half_step_);
  RebuildBounds::serialise(a, s.bounds_, version_magic == state_magic);
  // Factories: their progress and the copies inserted so far (read: inserted again).
  std::size_t expected = s.initial_count_;
  InsertionSchedule::serialise(a, s.schedule_, [&](const InsertedCopy& c) {
    if constexpr (reading) {
      if (c.first_id != s.next_id_) throw std::runtime_error("checkpoint is damaged (factory copies)");
      Eigen::Quaterniond q;
      q.coeffs() = c.orientation;
      s.insert_copy(c.factory, c.copy, c.position, q, true);
      s.schedule_.last().time = c.time;
      expected += s.scenario_.factories[c.factory].resolved.spheres.size();
    }
  });
  if (reading && count != expected) {
    throw std::runtime_error(fmt::format("checkpoint holds {} particles; the scenario has {} at this point", count, expected));
  }
  // Particles (every field of the store), the neighbour list, walls, mesh contacts, bodies.
  const_cast<ParticleStore&>(s.particles_).for_each_field([&](auto& field) { a(field); });
  auto owned = static_cast<std::uint64_t>(s.particles_.owned);
  a(owned);
  if constexpr (reading) s.particles_.owned = owned;
  NeighbourSearch::serialise(a, s.search_);
  ContactPass::serialise(a, s.contact_);
  a(s.index_by_id_);
  MeshPass::serialise(a, s.mesh_);
  RigidBodies::serialise(a, s.rigid_, s.index_by_id_, s.particles_.size());
  HealthCheck::serialise(a, s.health_);
  // Bonds: pending flag, the intact bonds and their state, the break log.
  BondPass::serialise(a, s.bonds_);
  if constexpr (reading) {
    // Indices from the file are used to index the store: each in range (or the absent mark).
    constexpr Index absent = std::numeric_limits<Index>::max();
    if (owned > count) throw std::runtime_error("checkpoint is damaged (owned particles)");
    for (const Index i : s.index_by_id_) {
      if (i != absent && i >= count) throw std::runtime_error("checkpoint is damaged (particle index)");
    }
    const auto& b = s.bonds_.store;
    for (std::size_t k = 0; k < b.id_a.size(); ++k) {
      if (b.id_a[k] >= s.index_by_id_.size() || b.id_b[k] >= s.index_by_id_.size() || b.type[k] >= s.bonds_.types.size() ||
          s.index_by_id_[b.id_a[k]] == absent || s.index_by_id_[b.id_b[k]] == absent) {
        throw std::runtime_error("checkpoint is damaged (bond ids)");
      }
    }
    s.bonds_.store.refresh(s.index_by_id_, s.particles_.size());
    s.place_meshes(s.time_);
  }
  magic = version_magic;
  a(magic);
  if constexpr (reading) {
    if (magic != version_magic) throw std::runtime_error("checkpoint is damaged (no end marker)");
    for (const auto& field_size : {s.particles_.position.size(), s.particles_.velocity.size(), s.particles_.radius.size()}) {
      if (field_size != count) throw std::runtime_error("checkpoint is damaged (field sizes)");
    }
  }
}

}  // namespace flail
