// Insertion of Simulation: the factory copies due by now, placed and appended with their
// bonds and rigid bodies (sim/factory.hpp places them).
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

// Inserts every factory copy due by now; true when one was placed.
bool Simulation::insert_due() {
  return schedule_.insert_due(time_, dt_, [&](std::uint32_t f, std::uint64_t copy, std::uint64_t seed) {
    const auto placement = place_copy(scenario_.factories[f], seed, particles_);
    if (placement) insert_copy(f, copy, placement->position, placement->orientation, false);
    return placement.has_value();
  });
}

// Appends one copy's spheres, rigid bodies and bonds. With `restore` (reading a checkpoint)
// only what the checkpoint does not hold is rebuilt: the bodies' mass properties and the
// contact radii (the store, the bonds and the body states are read from the file).
void Simulation::insert_copy(std::uint32_t f, std::uint64_t copy, const Vec3& position, const Eigen::Quaterniond& orientation, bool restore) {
  const FactorySpec& spec = scenario_.factories[f];
  const InsertTemplate& t = spec.resolved;
  ParticleStore& p = particles_;
  InsertedCopy rec;
  rec.factory = f;
  rec.copy = copy;
  rec.time = time_;
  rec.first_id = next_id_;
  rec.position = position;
  rec.orientation = orientation.coeffs();
  rec.first_body = static_cast<std::uint32_t>(rigid_.bodies.size());
  // The store holds half-step velocities after the first step: v(n + 1/2) = v0 - dt/2 g
  // gives v = v0 at the insertion time.
  const Vec3 v_store = half_step_ ? Vec3(spec.velocity - 0.5 * dt_ * scenario_.gravity) : spec.velocity;
  std::vector<Vec3> lab(t.spheres.size());
  for (std::size_t k = 0; k < t.spheres.size(); ++k) lab[k] = position + orientation * t.spheres[k].position;
  const std::size_t old_n = p.size();
  if (!restore) {
    for (std::size_t k = 0; k < t.spheres.size(); ++k) {
      const TemplateSphere& sp = t.spheres[k];
      const MaterialIndex mat = materials_.index_of(sp.material);
      p.add_sphere(next_id_ + static_cast<ParticleId>(k), mat, sp.radius, materials_[mat].density, lab[k], v_store, Vec3::Zero());
    }
  }
  next_id_ += static_cast<ParticleId>(t.spheres.size());
  for (const auto& sp : t.spheres) bonds_.contact_radius_by_id.push_back(sp.contact_radius > 0.0 ? sp.contact_radius : sp.radius);

  // Rigid bodies by label, in label order; from the copy's lab positions (bitwise the same
  // when restored, so the principal frames agree).
  std::map<long, std::vector<std::size_t>> by_label;
  for (std::size_t k = 0; k < t.spheres.size(); ++k) {
    if (t.spheres[k].body >= 0) by_label[t.spheres[k].body].push_back(k);
  }
  for (const auto& [label, members] : by_label) {
    const double density = materials_[materials_.index_of(t.spheres[members.front()].material)].density;
    if (!restore) {
      std::vector<std::size_t> ids;
      for (std::size_t k : members) ids.push_back(old_n + k);
      rigid_.bodies.push_back(
          make_rigid_body(ids, p, density, v_store, Vec3::Zero(), static_cast<std::int32_t>(rigid_.bodies.size()), rigid_.shape_cache));
    } else {
      std::vector<ParticleId> ids;
      std::vector<rigid::MemberSphere> spheres;
      for (std::size_t k : members) {
        ids.push_back(rec.first_id + static_cast<ParticleId>(k));
        spheres.push_back({lab[k], t.spheres[k].radius});
      }
      rigid_.bodies.push_back(rigid_body_shape(ids, spheres, density, rigid_.shape_cache));  // its state comes from the checkpoint
    }
  }
  schedule_.record(rec);
  if (restore) return;

  const std::size_t n = p.size();
  index_by_id_.resize(next_id_, std::numeric_limits<Index>::max());
  for (std::size_t i = old_n; i < n; ++i) index_by_id_[p.id[i]] = static_cast<Index>(i);
  // New particles have empty rows in the lists until the rebuild that follows.
  auto extend = [&](std::vector<std::uint32_t>& rows) {
    if (rows.size() == old_n + 1) rows.resize(n + 1, rows.back());
  };
  extend(contact_.walls.row_offset);
  extend(mesh_.contacts.row_offset);
  extend(search_.list().row_offset);
  for (const auto& b : t.bonds) {
    const ParticleId a = rec.first_id + b.a, c = rec.first_id + b.b;
    const auto ia = static_cast<std::size_t>(index_by_id_[a]), ic = static_cast<std::size_t>(index_by_id_[c]);
    const auto type = static_cast<std::uint32_t>(bonds_.types.index_of(b.type));
    bonds_.store.add(a, c, type, bond::resolve(bonds_.types[type], p.radius[ia], p.radius[ic]), bond::form_bond(p.position[ia], p.position[ic]));
  }
  if (!t.bonds.empty()) {
    bonds_.store.sort_by_ids();
    bonds_.store.refresh(index_by_id_, n);
  }
}

}  // namespace flail
