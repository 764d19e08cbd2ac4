// The energy report and the memory estimate of Simulation (read-only queries over every
// component; the divergence checks are the health pass, health.cpp).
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

EnergyReport Simulation::energy() const {
  const ParticleStore& p = particles_;
  EnergyReport e;
  for (const auto& b : rigid_.bodies) {
    e.kinetic_translational += 0.5 * b.mass * b.state.velocity.squaredNorm();
    e.kinetic_rotational += rigid::rotational_kinetic_energy(b.state.orientation, b.state.angular_momentum, b.principal_moments);
    e.gravitational -= b.mass * scenario_.gravity.dot(b.state.position);
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;  // counted with its body
    e.kinetic_translational += 0.5 * p.mass(i) * velocity(i).squaredNorm();
    e.kinetic_rotational += 0.5 * p.inertia(i) * angular_velocity(i).squaredNorm();
    e.gravitational -= p.mass(i) * scenario_.gravity.dot(p.position[i]);
  }
  const NeighbourList& list = search_.list();
  // Only pairs that exert a contact force store Hertz energy: not two members of one rigid
  // body, nor an intact bonded pair unless bonds.contact_while_bonded (as in pair_rows).
  const bool skip_bonded = bonds_.skips_bonded_contacts();
  for (std::size_t i = 0; i + 1 < list.row_offset.size(); ++i) {
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
      const Index j = list.partner[k];
      const double reach = p.radius[i] + p.radius[j];
      const double dist = (p.position[i] - p.position[j]).norm();
      if (dist >= reach) continue;
      if (p.body[i] >= 0 && p.body[j] == p.body[i]) continue;
      if (skip_bonded && bonds_.store.joins(static_cast<Index>(i), j)) continue;
      const double r_eff = p.radius[i] * p.radius[j] / reach;
      // m* of the particles' own masses (linear_spring's kn; a rigid member's contact in the
      // pass may see another mass, contact.member_damping): Hertz does not use it.
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      e.elastic += contact_.settings.law.elastic_energy(materials_.pair(p.material[i], p.material[j]), r_eff, m_eff, reach - dist);
    }
  }
  for (std::size_t i = 0; i + 1 < contact_.walls.row_offset.size(); ++i) {
    for (std::uint32_t k = contact_.walls.row_offset[i]; k < contact_.walls.row_offset[i + 1]; ++k) {
      const WallElement& w = elements_[contact_.walls.element[k]];
      Vec3 normal = Vec3::UnitZ();
      const double overlap = p.radius[i] - wall_distance(w, p.position[i], normal);
      if (overlap > 0.0)
        e.elastic += contact_.settings.law.elastic_energy(materials_.pair(p.material[i], w.material), p.radius[i], p.mass(i), overlap);
    }
  }
  // Intact bonds: axial, shear, twisting and bending springs (indices refreshed after every
  // rebuild and break, so valid between steps).
  const BondStore& bonds = bonds_.store;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const double d = (p.position[static_cast<std::size_t>(bonds.index_a[k])] - p.position[static_cast<std::size_t>(bonds.index_b[k])]).norm();
    e.bond_elastic += bond::bond_elastic_energy(bonds.parameters[k], bonds.state[k], d).total();
  }
  return e;
}

std::size_t Simulation::memory_bytes() const {
  return particles_.bytes() + search_.list().bytes() + contact_.bytes() + index_by_id_.capacity() * sizeof(Index) + bonds_.store.bytes();
}

}  // namespace flail
