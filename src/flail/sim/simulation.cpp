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
#include "flail/core/error.hpp"
#include "flail/core/parallel.hpp"
#include "flail/core/rng.hpp"
#include "flail/create/fill.hpp"
#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/geometry/triangle_contact.hpp"
#include "flail/io/binary_stream.hpp"
#include "flail/neighbour/slab_phases.hpp"
#include "flail/sim/factory.hpp"

namespace flail {

double rayleigh_time(double radius, const Material& m) {
  return pi * radius * std::sqrt(m.density / m.shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
}

namespace {

// Builds a mesh wall's geometry from its STL file or primitive (errors name the wall).
MeshWall make_mesh_wall(const WallSpec& spec, MaterialIndex material, std::uint16_t index, const std::string& source) {
  using namespace geometry;
  const MeshSpec& g = spec.mesh;
  MeshWall w;
  w.name = spec.name;
  w.wall = index;
  w.material = material;
  try {
    if (g.generated_mesh) {
      w.body = *g.generated_mesh;
      w.body.set_material(material);
    } else if (!g.stl.empty()) {
      StlReadOptions options;
      options.unit_scale = g.stl_scale;
      options.material = material;
      w.body = read_stl(g.stl, options);
    } else if (g.primitive == "plate") {
      PlateSpec p;
      p.centre = g.centre;
      p.normal = g.normal;
      p.length_direction = g.length_direction;
      p.length = g.length;
      p.width = g.width;
      p.material = material;
      w.body = make_plate(p);
    } else if (g.primitive == "box") {
      BoxSpec b;
      b.centre = g.centre;
      b.size = g.size;
      b.normals = g.inward ? NormalDirection::inward : NormalDirection::outward;
      b.material = material;
      w.body = make_box(b);
    } else if (g.primitive == "cylinder") {
      CylinderSpec c;
      c.base_centre = g.base;
      c.axis = g.axis.normalized();
      c.radius = g.radius;
      c.length = g.length;
      c.segments = g.segments;
      c.closed = g.closed;
      c.normals = g.inward ? NormalDirection::inward : NormalDirection::outward;
      c.material = material;
      w.body = make_cylinder(c);
    } else if (g.primitive == "cone") {
      ConeSpec c;
      c.base_centre = g.base;
      c.axis = g.axis.normalized();
      c.base_radius = g.radius;
      c.top_radius = g.top_radius;
      c.height = g.height;
      c.segments = g.segments;
      c.close_base = c.close_top = g.closed;
      c.normals = g.inward ? NormalDirection::inward : NormalDirection::outward;
      c.material = material;
      w.body = make_cone(c);
    } else {
      ThreshingDrumSpec d;
      d.base_centre = g.base;
      d.axis = g.axis.normalized();
      d.radius = g.radius;
      d.length = g.length;
      d.segments = g.segments;
      d.tooth_columns = g.tooth_columns;
      d.teeth_per_column = g.teeth_per_column;
      d.tooth_axial_spacing = g.tooth_axial_spacing;
      d.tooth_height = g.tooth_height;
      d.tooth_width = g.tooth_width;
      d.tooth_thickness = g.tooth_thickness;
      d.tooth_column_stagger = g.tooth_column_stagger;
      d.material = material;
      w.body = make_threshing_drum(d);
    }
    w.report = validate(w.body, g.stl.empty() ? spec.name : g.stl);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: walls: mesh '{}': {}", source, spec.name, e.what()));
  }
  w.body.set_name(spec.name);
  w.box = bounding_box(w.body);
  w.motion = Motion(g.motion);
  w.surface_velocity = g.surface_velocity;
  return w;
}

}  // namespace

Simulation::Simulation(Scenario scenario) : scenario_(std::move(scenario)), search_(NeighbourSettings{}) {
  const Scenario& s = scenario_;
  for (const auto& m : s.materials) materials_.add(m);
  for (const auto& it : s.interactions) {
    materials_.set_interaction(materials_.index_of(it.material_a), materials_.index_of(it.material_b), it.values);
  }
  materials_.finalise();

  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const WallSpec& spec = s.walls[w];
    WallElement e;
    e.material = materials_.index_of(spec.material);
    e.wall = static_cast<std::uint16_t>(w);
    if (spec.type == "mesh") {
      meshes_.push_back(make_mesh_wall(spec, e.material, e.wall, s.source));
    } else if (spec.type == "plane") {
      e.kind = WallElement::Kind::plane;
      e.point = spec.point;
      e.normal = spec.normal;
      elements_.push_back(e);
    } else if (spec.box_mode == "solid") {
      e.kind = WallElement::Kind::solid_box;
      e.lower = spec.lower;
      e.upper = spec.upper;
      elements_.push_back(e);
    } else {
      // A container is six inward-facing planes.
      for (int a = 0; a < 3; ++a) {
        e.kind = WallElement::Kind::plane;
        e.point = spec.lower;
        e.normal = Vec3::Unit(a);
        elements_.push_back(e);
        e.point = spec.upper;
        e.normal = -Vec3::Unit(a);
        elements_.push_back(e);
      }
    }
  }

  Rng rng(s.seed);
  std::vector<std::size_t> group_ends;
  create_particles(s, materials_, particles_, rng, &group_ends);
  bodies_ = make_rigid_bodies(s, group_ends, materials_, particles_, shape_cache_);
  if (particles_.size() == 0 && s.factories.empty()) throw InputError(fmt::format("{}: particles: the scenario creates no particles", s.source));
  if (particles_.size() >= std::numeric_limits<Index>::max()) throw InputError("too many particles for one process");

  index_by_id_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) index_by_id_[particles_.id[i]] = static_cast<Index>(i);

  initial_count_ = particles_.size();
  next_id_ = static_cast<ParticleId>(particles_.size());

  // Factories: due times, seeds, and the spheres they will insert (they count for the
  // Rayleigh step, the skin and the ids the probes may name).
  std::size_t planned_ids = particles_.size();
  for (std::size_t f = 0; f < s.factories.size(); ++f) {
    const FactorySpec& spec = s.factories[f];
    if (spec.resolved.spheres.empty()) throw InputError(fmt::format("{}: factories[{}] '{}': the template has no spheres", s.source, f, spec.name));
    for (const auto& sp : spec.resolved.spheres) {
      if (!materials_.contains(sp.material))
        throw InputError(fmt::format("{}: factories[{}] '{}': unknown material '{}'", s.source, f, spec.name, sp.material));
    }
    factory_times_.push_back(factory_times(spec));
    factory_seed_.push_back(spec.seed != 0 ? spec.seed : factory_copy_seed(s.seed, 1000 + f));
    FactoryStatus st;
    st.planned = factory_times_.back().size();
    factory_status_.push_back(st);
    planned_ids += st.planned * spec.resolved.spheres.size();
  }

  // Rayleigh time steps. rayleigh_: of every sphere with its own density, the scale of
  // time.rayleigh_fraction (as EDEM's). rayleigh_limit_: the same, but a member of a rigid body
  // with the density that gives its sphere the least mass its body opposes to a contact on it
  // (member_least_mass: a contact on a member moves the body, not the sphere alone); a time
  // step above it is refused. For free spheres the two agree.
  double largest = 0.0;
  rayleigh_ = rayleigh_limit_ = std::numeric_limits<double>::max();
  std::string smallest_what;
  auto consider = [&](double radius, MaterialIndex material, const std::string& what, double member_mass) {
    largest = std::max(largest, radius);
    Material m = materials_[material];
    rayleigh_ = std::min(rayleigh_, rayleigh_time(radius, m));
    if (member_mass > 0.0) m.density = member_mass / (4.0 / 3.0 * pi * radius * radius * radius);
    const double t = rayleigh_time(radius, m);
    if (t < rayleigh_limit_) {
      rayleigh_limit_ = t;
      smallest_what = fmt::format("{} of material '{}', radius {:.4g} m{}", what, m.name, radius,
                                  member_mass > 0.0 ? fmt::format(", a rigid member whose body opposes at least {:.3g} kg", member_mass) : "");
    }
  };
  {
    std::vector<double> member_mass(particles_.size(), 0.0);  // by id = index here
    for (const RigidBody& b : bodies_)
      for (std::size_t k = 0; k < b.members.size(); ++k) member_mass[b.members[k]] = member_least_mass(b, k);
    for (std::size_t i = 0; i < particles_.size(); ++i)
      consider(particles_.radius[i], particles_.material[i], fmt::format("particle {}", particles_.id[i]), member_mass[particles_.id[i]]);
  }
  for (std::size_t f = 0; f < s.factories.size(); ++f) {
    const auto& t = s.factories[f].resolved;
    // The template's bodies, in label order, as its copies will make them: their shapes enter
    // the cache here (in the template frame), and every copy is fitted to them.
    std::vector<double> member_mass(t.spheres.size(), 0.0);
    std::map<long, std::vector<std::size_t>> by_label;
    for (std::size_t k = 0; k < t.spheres.size(); ++k)
      if (t.spheres[k].body >= 0) by_label[t.spheres[k].body].push_back(k);
    for (const auto& [label, members] : by_label) {
      std::vector<rigid::MemberSphere> spheres;
      for (std::size_t k : members) spheres.push_back({t.spheres[k].position, t.spheres[k].radius});
      const double density = materials_[materials_.index_of(t.spheres[members.front()].material)].density;
      const RigidBody shape = rigid_body_shape({}, spheres, density, shape_cache_);
      for (std::size_t q = 0; q < members.size(); ++q) member_mass[members[q]] = member_least_mass(shape, q);
    }
    for (std::size_t k = 0; k < t.spheres.size(); ++k)
      consider(t.spheres[k].radius, materials_.index_of(t.spheres[k].material), fmt::format("sphere {} of factory '{}'", k, s.factories[f].name),
               member_mass[k]);
  }
  for (ParticleId probe : s.probes) {
    if (probe >= planned_ids) {
      throw InputError(fmt::format("{}: output.probes: particle id {} does not exist; the scenario creates {} particles (ids 0 to {}){}", s.source,
                                   probe, planned_ids, planned_ids - 1, s.factories.empty() ? "" : ", factories included"));
    }
  }

  // Bonds: types, contact radii (by id, from each particle's group), explicit list checks,
  // and the critical time step of the bonds the initial state would form.
  for (auto t : s.bond_types) {
    if (!s.bonds.breakable) {  // breakage off: every type unbreakable, stiffness and damping kept
      t.critical_normal_stress = std::numeric_limits<double>::infinity();
      t.critical_shear_stress = std::numeric_limits<double>::infinity();
    }
    bond_types_.add(t);
  }
  contact_radius_by_id_ = particles_.radius;  // ids are 0..n-1 in creation order here
  {
    bool scaled = false;
    for (const auto& g : s.groups) scaled = scaled || g.contact_radius > 0.0 || g.contact_radius_scale > 0.0;
    if (scaled) {
      // Ids run group by group, in creation order.
      std::size_t begin = 0;
      for (std::size_t gi = 0; gi < s.groups.size(); ++gi) {
        const ParticleGroupSpec& g = s.groups[gi];
        const std::size_t end = group_ends[gi];
        for (std::size_t id = begin; id < end; ++id) {
          if (g.contact_radius > 0.0) contact_radius_by_id_[id] = g.contact_radius;
          if (g.contact_radius_scale > 0.0) contact_radius_by_id_[id] = g.contact_radius_scale * particles_.radius[id];
        }
        begin = end;
      }
    }
  }
  for (std::size_t k = 0; k < s.bonds.list.size(); ++k) {
    const BondListEntry& e = s.bonds.list[k];
    if (e.id_b >= particles_.size()) {
      throw InputError(fmt::format("{}: bonds.list[{}]: particle id {} does not exist; the scenario creates {} particles (ids 0 to {})", s.source, k,
                                   e.id_b, particles_.size(), particles_.size() - 1));
    }
  }
  bonds_pending_ = s.bonds.any();
  if (bonds_pending_) bond_limit_ = bond_limit_of(bond_candidates());
  // Bonds of the factories' templates: their critical step from the template geometry
  // (each sphere's own mass: a rigid member's body is heavier, so this errs on the safe side).
  for (std::size_t f = 0; f < s.factories.size(); ++f) {
    const auto& t = s.factories[f].resolved;
    for (const auto& b : t.bonds) {
      if (!bond_types_.contains(b.type))
        throw InputError(fmt::format("{}: factories[{}] '{}': unknown bond type '{}'", s.source, f, s.factories[f].name, b.type));
      const auto type = static_cast<std::uint32_t>(bond_types_.index_of(b.type));
      const TemplateSphere& sa = t.spheres[b.a];
      const TemplateSphere& sb = t.spheres[b.b];
      auto mass = [&](const TemplateSphere& x) {
        return materials_[materials_.index_of(x.material)].density * 4.0 / 3.0 * pi * x.radius * x.radius * x.radius;
      };
      const double ma = mass(sa), mb = mass(sb);
      const bond::BondParameters bp = bond::resolve(bond_types_[type], sa.radius, sb.radius);
      const bond::BondTimeStep ts = bond::bond_critical_time_step(bp, ma, mb, 0.4 * ma * sa.radius * sa.radius, 0.4 * mb * sb.radius * sb.radius,
                                                                  sa.radius, sb.radius, (sa.position - sb.position).norm());
      if (ts.critical < template_bond_limit_.time_step) {
        template_bond_limit_.time_step = ts.critical;
        template_bond_limit_.type = type;
        template_bond_limit_.a = b.a;
        template_bond_limit_.b = b.b;
        template_bond_limit_.mode = ts.critical == ts.axial ? "axial" : ts.critical == ts.twisting ? "twisting" : "shear-bending";
      }
    }
    uses_bonds_ = uses_bonds_ || !t.bonds.empty();
  }
  uses_bonds_ = uses_bonds_ || s.bonds.any();
  if (template_bond_limit_.time_step < bond_limit_.time_step) bond_limit_ = template_bond_limit_;

  dt_ = s.time_step > 0.0 ? s.time_step : s.rayleigh_fraction * rayleigh_;
  // With bonds the automatic step is also at most a fraction (default 0.2, physics.md
  // §3.10) of the smallest bond critical step: a sphere with several bonds vibrates faster
  // than the two-body limit (a chain by up to sqrt(2)), so the limit itself is not enough.
  if (s.time_step <= 0.0 && std::isfinite(bond_limit_.time_step)) {
    dt_ = std::min(dt_, s.bonds.time_step_fraction * bond_limit_.time_step);
  }
  if (dt_ > rayleigh_limit_ && !s.force_time_step) {
    throw InputError(
        fmt::format("{}: time: the time step {:.4g} s exceeds the Rayleigh time step {:.4g} s of this scenario "
                    "({}); choose time.time_step_s <= {:.4g} s or "
                    "time.rayleigh_fraction <= 1 (typical 0.1 to 0.4), or set time.force_time_step: true (or --force-dt) to run anyway",
                    s.source, dt_, rayleigh_limit_, smallest_what, rayleigh_limit_));
  }

  check_bond_time_step("");

  type_c_ = s.contact.rolling_model == contact::RollingModel::type_c;
  member_damping_ = s.contact.member_damping;
  law_.model = s.contact.normal_model;
  law_.characteristic_velocity = s.contact.characteristic_velocity;
  NeighbourSettings ns;
  ns.skin = s.skin > 0.0 ? s.skin : 0.2 * largest;
  ns.rolling_history = type_c_;
  search_ = NeighbourSearch(ns);
  near_margin_ = s.prune_fraction * ns.skin;
  // Mesh triangles binned at about the particle size (looked up every step with radius r).
  for (auto& m : meshes_) {
    const double extent = m.box.size().maxCoeff();
    const double cell = std::max(2.0 * largest, extent / 256.0);
    m.grid = geometry::TriangleGrid(m.body, cell);
  }
  place_meshes(0.0);
  scenario_.skin = ns.skin;
  scenario_.time_step = dt_;  // the resolved scenario reproduces the exact step
}

void Simulation::update_body_frames() {
  body_frames_.resize(bodies_.size());
  parallel_for(bodies_.size(), [&](std::size_t k) {
    const RigidBody& b = bodies_[k];
    const Eigen::Matrix3d rotation = b.state.orientation.toRotationMatrix();
    body_frames_[k].centre = b.state.position;
    body_frames_[k].inverse_inertia = rotation * b.principal_moments.cwiseInverse().asDiagonal() * rotation.transpose();
  });
}

bool Simulation::list_excludes_bonds() const { return !scenario_.bonds.contact_while_bonded; }

std::vector<std::size_t> Simulation::intact_bonds_per_type() const {
  std::vector<std::size_t> count(bond_types_.size(), 0);
  for (std::uint32_t t : bonds_.type) ++count[t];
  return count;
}

long Simulation::index_of(ParticleId id) const {
  if (id >= index_by_id_.size()) return -1;
  return static_cast<long>(index_by_id_[id]);
}

void Simulation::rebuild_lists() {
  if (particles_.size() == 0) {  // nothing yet (factories insert later)
    walls_ = WallContactList{};
    walls_.row_offset.assign(1, 0);
    spread_bound_ = wall_bound_ = 0.0;
    reference_velocity_.setZero();
    return;
  }
  // Bonded pairs stay out of the list (the contact pass skips them anyway; a fibre's spheres
  // touch their bonded neighbours, so those would be tested every step): asked of the bonds
  // as they are before this rebuild (index_by_id_ and the bonds' rows are of the old order).
  // A pair whose bond breaks is put into its row at the end of that step (step()).
  NeighbourSearch::Exclusion exclude;
  if (!bonds_.empty() && list_excludes_bonds() && bonds_.row_offset.size() == particles_.size() + 1) {
    exclude = [this](ParticleId a, ParticleId b) {
      if (a >= index_by_id_.size() || b >= index_by_id_.size()) return false;
      const Index ia = index_by_id_[a], ib = index_by_id_[b];
      return ia < particles_.size() && bonds_.joins(ia, ib);
    };
  }
  const std::vector<Index> order = search_.rebuild(particles_, exclude);
  spread_bound_ = wall_bound_ = 0.0;
  reference_velocity_ = box_centre(particles_.velocity);
  near_valid_ = false;  // new rows
  const std::size_t n = particles_.size();
  // The mesh near-list rows follow their particles to the new order (reordering moves no
  // particle, so the list stays valid as long as its bounds say; the rows keep their order,
  // so the mesh pass finds the same contacts in the same order). With particles inserted
  // since its build it is built again before the next mesh pass.
  if (mesh_near_.row_offset.size() == n + 1 && order.size() == n) {
    MeshNearList& near = mesh_near_;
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
    mesh_near_.row_offset.clear();  // built again before the next mesh pass
  }

  // Mesh contact rows follow their particles to the new order.
  if (mesh_contacts_.row_offset.size() == n + 1) {
    const MeshContactList& old = mesh_contacts_;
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
    mesh_contacts_ = std::move(moved);
  }

  ParticleId max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, particles_.id[i]);
  index_by_id_.assign(max_id + 1, std::numeric_limits<Index>::max());
  for (std::size_t i = 0; i < n; ++i) index_by_id_[particles_.id[i]] = static_cast<Index>(i);
  if (!bonds_.empty()) bonds_.refresh(index_by_id_, n);  // bonds follow their particles

  // Wall candidates within radius + skin, history carried over from the old list. Each
  // particle's elements are tested once (kept as a bit mask while there are at most 8; a box
  // is 6), counted, then filled, each in parallel over particles (rows in particle order).
  WallContactList old = std::move(walls_);
  walls_ = WallContactList{};
  const bool have_old = old.row_offset.size() == n + 1;
  const double skin = search_.settings().skin;
  const std::size_t elements = elements_.size();
  auto near = [&](std::size_t i, std::size_t e) {
    Vec3 normal = Vec3::UnitZ();
    return wall_distance(elements_[e], particles_.position[i], normal) < particles_.radius[i] + skin;
  };
  constexpr std::size_t mask_bits = 8;
  const bool masked = elements <= mask_bits;
  std::vector<std::uint8_t> mask(masked ? n : 0);
  std::vector<std::uint32_t> count(n + 1, 0);
  parallel_for(n, [&](std::size_t i) {
    std::uint32_t c = 0, m = 0;
    for (std::size_t e = 0; e < elements; ++e) {
      const std::uint32_t hit = near(i, e) ? 1u : 0u;
      c += hit;
      m |= hit << e;
    }
    count[i + 1] = c;
    if (masked) mask[i] = static_cast<std::uint8_t>(m);
  });
  walls_.row_offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) walls_.row_offset[i + 1] = walls_.row_offset[i] + count[i + 1];
  walls_.index_rows();
  const std::size_t entries = walls_.row_offset[n];
  walls_.element.resize(entries);
  walls_.tangential_history.assign(entries, Vec3::Zero());
  if (type_c_) walls_.rolling_history.assign(entries, Vec3::Zero());
  parallel_for(n, [&](std::size_t i) {
    if (count[i + 1] == 0) return;
    std::uint32_t k = walls_.row_offset[i];
    for (std::size_t e = 0; e < elements; ++e) {
      if (masked ? ((mask[i] >> e) & 1u) == 0 : !near(i, e)) continue;
      walls_.element[k] = static_cast<std::uint16_t>(e);
      if (have_old) {
        const Index oi = order[i];
        for (std::uint32_t q = old.row_offset[oi]; q < old.row_offset[oi + 1]; ++q) {
          if (old.element[q] != e) continue;
          walls_.tangential_history[k] = old.tangential_history[q];
          if (type_c_) walls_.rolling_history[k] = old.rolling_history[q];
        }
      }
      ++k;
    }
  });
}

// The standard rolling torque of particle i for a velocity update lasting `span`.
[[gnu::always_inline]] inline Vec3 Simulation::rolling_torque(std::size_t i, double span) const {
  const ParticleStore& p = particles_;
  return contact::sphere_rolling_torque(p.rolling_resistance[i], p.angular_velocity[i], p.torque[i], p.inv_inertia[i], span);
}

Vec3 Simulation::velocity(std::size_t i) const {
  const ParticleStore& p = particles_;
  if (!half_step_ || p.body[i] >= 0) return p.velocity[i];  // members: the body's half-step field
  return p.velocity[i] + (0.5 * dt_) * (p.inv_mass[i] * p.force[i] + scenario_.gravity);
}

Vec3 Simulation::angular_velocity(std::size_t i) const {
  const ParticleStore& p = particles_;
  if (!half_step_ || p.body[i] >= 0) return p.angular_velocity[i];
  const double half_dt = 0.5 * dt_;
  return p.angular_velocity[i] + (half_dt * p.inv_inertia[i]) * (p.torque[i] + rolling_torque(i, half_dt));
}

void Simulation::initialise() {
  if (forces_ready_) return;
  ParticleStore& p = particles_;
  insert_due();
  rebuild_lists();
  parallel_for(p.size(), [&](std::size_t i) {
    p.force[i].setZero();
    p.torque[i].setZero();
    p.rolling_resistance[i] = 0.0;
  });
  // Bonds formed at t = 0 carry nothing at their formation state; the pass at the initial
  // state integrates no increment (span 0): the first step's v(1/2) dt is the first one.
  // They form before the first contact pass, which skips bonded pairs.
  if (bonds_pending_ && scenario_.bonds.formation_time <= 1e-9 * dt_) {
    form_bonds();
    if (list_excludes_bonds()) rebuild_lists();  // the new bonds leave the list
  }
  place_meshes(time_);
  update_body_frames();
  if (member_damping_ == MemberDamping::shared && !bodies_.empty()) {
    if (member_stiffness_.size() != particles_.size()) member_stiffness_.assign(particles_.size(), StiffnessTensor{});
    body_stiffness_.resize(bodies_.size());
  }
  mesh_contacts();
  compute_forces();
  stiffness_pending_ = member_damping_ == MemberDamping::shared && !bodies_.empty();
  bond_forces(0.0);
  check_health();
  forces_ready_ = true;
}

void Simulation::step() {
  ParticleStore& p = particles_;
  const std::size_t n = p.size();
  if (!forces_ready_) initialise();
  // Velocity Verlet written as leapfrog: the second half kick of the last step and the
  // first half kick of this one are one update, v(n+1/2) = v(n-1/2) + dt a(n), so the
  // particles are swept once per step. Between steps the store holds half-step
  // velocities; velocity(i) and angular_velocity(i) give the synchronised ones. The very
  // first kick is a half kick. The rolling torque is capped for the length of the kick.
  const double dt = dt_;
  const double span = half_step_ ? dt_ : 0.5 * dt_;
  const Vec3 g = scenario_.gravity;
  const double pair_limit = 0.5 * search_.settings().skin, wall_limit = search_.settings().skin;
  // Raw pointers: the compiler cannot otherwise tell that writing a force does not move
  // the vectors' storage, and would reload every base address in every iteration.
  Vec3* __restrict x = p.position.data();
  Vec3* __restrict v = p.velocity.data();
  Vec3* __restrict w = p.angular_velocity.data();
  Vec3* __restrict f = p.force.data();
  Vec3* __restrict t = p.torque.data();
  double* __restrict rr = p.rolling_resistance.data();
  const double* __restrict inv_m = p.inv_mass.data();
  const double* __restrict inv_i = p.inv_inertia.data();
  // Rigid bodies first: they read and clear their members' forces and place them. Each body
  // writes only its own members, so bodies run in parallel with the same results.
  // The members skip the sweep below: each body bounds its members' |v - u| for the rebuild
  // criterion (body_fastest) and says whether its state is finite.
  double body_fastest = 0.0;
  std::size_t bad_body = bodies_.size();
  if (!bodies_.empty()) {
    const auto nb = static_cast<std::ptrdiff_t>(bodies_.size());
    const bool gather = stiffness_pending_;
    if (gather) body_stiffness_.resize(bodies_.size());
    auto advance = [&](std::size_t k) {
      return advance_rigid_body(bodies_[k], p, index_by_id_, span, dt, g, reference_velocity_,
                                gather ? std::span<StiffnessTensor>(member_stiffness_) : std::span<StiffnessTensor>(),
                                gather ? &body_stiffness_[k] : nullptr);
    };
    if (p.size() < parallel_threshold || nb < 8) {
      for (std::size_t k = 0; k < bodies_.size(); ++k) {
        const double bound = advance(k);
        if (!(bound >= 0.0)) bad_body = std::min(bad_body, k);
        body_fastest = std::max(body_fastest, bound);
      }
    } else {
#pragma omp parallel for schedule(static) reduction(max : body_fastest) reduction(min : bad_body)
      for (std::ptrdiff_t k = 0; k < nb; ++k) {
        const double bound = advance(static_cast<std::size_t>(k));
        if (!(bound >= 0.0)) bad_body = std::min(bad_body, static_cast<std::size_t>(k));
        body_fastest = std::max(body_fastest, bound);
      }
    }
    stiffness_pending_ = false;
  }
  const std::int32_t* __restrict member_of = p.body.data();
  // Runs the kick and drift over [begin, end); returns the largest squared speed and records
  // a non-finite particle (NaN and infinities propagate into the sums; the culprit is
  // searched only when one is found). The pointers are copied into the lambda's own locals:
  // Eigen's vector stores may alias anything, so pointers read through a capture would be
  // loaded again after every store (measured: the sweep was a third of the settling run).
  const Vec3 u = reference_velocity_;
  auto sweep = [=, this](std::size_t begin, std::size_t end, std::size_t& first_bad) {
    Vec3* __restrict xs = x;
    Vec3* __restrict vs = v;
    Vec3* __restrict ws = w;
    Vec3* __restrict fs = f;
    Vec3* __restrict ts = t;
    double* __restrict rs = rr;
    const double* __restrict im = inv_m;
    const double* __restrict ii = inv_i;
    const std::int32_t* __restrict body = member_of;
    const Vec3 gravity = g;
    const double kick = span, drift = dt;
    double fastest = 0.0;
    Vec3 sum_x = Vec3::Zero(), sum_v = Vec3::Zero(), sum_w = Vec3::Zero();
    auto rolling = [&](std::size_t i) {
      if (rs[i] > 0.0) ts[i] += contact::sphere_rolling_torque(rs[i], ws[i], ts[i], ii[i], kick);
    };
    auto one = [&](std::size_t i) {
      if (body[i] >= 0) return;  // members move with their body, which bounds their speed
      rolling(i);
      vs[i] += kick * (im[i] * fs[i] + gravity);
      ws[i] += (kick * ii[i]) * ts[i];
      xs[i] += drift * vs[i];
      fs[i].setZero();
      ts[i].setZero();
      rs[i] = 0.0;
      fastest = std::max(fastest, (vs[i] - u).squaredNorm());
      sum_x += xs[i];
      sum_v += vs[i];
      sum_w += ws[i];
    };
    // Two free particles at a time: their six coordinates of a field are three SSE2 registers,
    // and each coordinate gets the same IEEE operations in the same order as in one(), so the
    // results are bitwise those of one() whichever particles are paired.
    using simd::Lanes;
    auto load = [](const double* a) {
      Lanes r;
      std::memcpy(&r, a, sizeof r);
      return r;
    };
    auto store = [](double* a, const Lanes& r) { std::memcpy(a, &r, sizeof r); };
    const Lanes k2 = {kick, kick}, d2 = {drift, drift}, zero = {0.0, 0.0};
    const Lanes g0 = {gravity.x(), gravity.y()}, g1 = {gravity.z(), gravity.x()}, g2 = {gravity.y(), gravity.z()};
    Lanes fastest2 = zero, check = zero;
    const Lanes u0 = {u.x(), u.y()}, u1 = {u.z(), u.x()}, u2 = {u.y(), u.z()};
    std::size_t pair = begin;
    for (; pair + 1 < end; pair += 2) {
      const std::size_t i = pair;
      if (!((body[i] & body[i + 1]) < 0)) {  // not both free
        one(i);
        one(i + 1);
        continue;
      }
      rolling(i);
      rolling(i + 1);
      double* X = xs[i].data();
      double* V = vs[i].data();
      double* W = ws[i].data();
      double* F = fs[i].data();
      double* T = ts[i].data();
      const Lanes m = load(im + i), m0 = simd::shuffle<0, 0>(m, m), m2 = simd::shuffle<1, 1>(m, m);
      const Lanes s = k2 * load(ii + i), s0 = simd::shuffle<0, 0>(s, s), s2 = simd::shuffle<1, 1>(s, s);
      const Lanes v0 = load(V) + k2 * (m0 * load(F) + g0);
      const Lanes v1 = load(V + 2) + k2 * (m * load(F + 2) + g1);
      const Lanes v2 = load(V + 4) + k2 * (m2 * load(F + 4) + g2);
      const Lanes w0 = load(W) + s0 * load(T), w1 = load(W + 2) + s * load(T + 2), w2 = load(W + 4) + s2 * load(T + 4);
      const Lanes x0 = load(X) + d2 * v0, x1 = load(X + 2) + d2 * v1, x2 = load(X + 4) + d2 * v2;
      store(V, v0), store(V + 2, v1), store(V + 4, v2);
      store(W, w0), store(W + 2, w1), store(W + 4, w2);
      store(X, x0), store(X + 2, x1), store(X + 4, x2);
      store(F, zero), store(F + 2, zero), store(F + 4, zero);
      store(T, zero), store(T + 2, zero), store(T + 4, zero);
      store(rs + i, zero);
      // |v - u|^2 of both as (x^2 + y^2) + z^2, as squaredNorm() sums a Vec3.
      const Lanes e0 = v0 - u0, e1 = v1 - u1, e2 = v2 - u2;
      const Lanes sq0 = e0 * e0, sq1 = e1 * e1, sq2 = e2 * e2;
      const Lanes sq = (simd::shuffle<0, 3>(sq0, sq1) + simd::shuffle<1, 2>(sq0, sq2)) + simd::shuffle<0, 3>(sq1, sq2);
      fastest2 = fastest2 < sq ? sq : fastest2;
      check += ((x0 + x1) + (x2 + v0)) + ((v1 + v2) + (w0 + (w1 + w2)));
    }
    if (pair < end) one(pair);
    fastest = std::max({fastest, fastest2[0], fastest2[1]});
    if (!(sum_x + sum_v + sum_w).allFinite() || !std::isfinite(check[0] + check[1])) {
      for (std::size_t i = begin; i < end; ++i) {
        if (!xs[i].allFinite() || !vs[i].allFinite() || !ws[i].allFinite()) {
          first_bad = std::min(first_bad, i);
          break;
        }
      }
    }
    return fastest;
  };
  double fastest_sq = 0.0;  // of the velocities' deviation from u
  std::size_t first_bad = n;
  if (n < parallel_threshold) {
    fastest_sq = sweep(0, n, first_bad);
  } else {
    // The shares of the last force pass (balance_threads()), so each thread sweeps the
    // particles whose contacts it computed.
    const std::vector<std::size_t> share = thread_split();
#pragma omp parallel reduction(max : fastest_sq) reduction(min : first_bad)
    {
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t shares = share.size() - 1;
      if (team == shares) {
        fastest_sq = sweep(share[me], share[me + 1], first_bad);
      } else {
        fastest_sq = sweep(n * me / team, n * (me + 1) / team, first_bad);
      }
    }
  }
  // Rebuild criterion (neighbour_list.hpp): the pairs' list holds while the displacements
  // since the build stay within skin/2 of a vector common to all (spread_bound_), the walls'
  // lists while no particle moved a whole skin (wall_bound_: they list the elements within
  // radius + skin). This step moved each particle by v dt, which lies within `spread` of the
  // common u dt (u: the reference velocity, fixed at the build), and within |u| dt + spread
  // of where it was. The exact test, which reads every particle's position at the build,
  // runs only once a bound passes its limit, and then tightens both.
  fastest_sq = std::max(fastest_sq, body_fastest * body_fastest);
  if (bad_body < bodies_.size()) first_bad = std::min(first_bad, static_cast<std::size_t>(index_by_id_[bodies_[bad_body].members.front()]));
  const double spread = std::sqrt(fastest_sq) * dt;
  const double furthest = u.norm() * dt + spread;  // no particle moved further this step
  spread_bound_ += spread;
  wall_bound_ += furthest;
  near_drift_ += 2.0 * spread;  // two particles closing on each other
  mesh_near_.particle_bound += furthest;
  bool moved = false;
  if (spread_bound_ > pair_limit || wall_bound_ > wall_limit) {
    const Displacements d = search_.displacements(p);
    spread_bound_ = d.spread;
    wall_bound_ = d.largest;
    moved = spread_bound_ > pair_limit || wall_bound_ > wall_limit;
  }
  half_step_ = true;
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;
  non_finite_ = first_bad < n ? static_cast<long>(first_bad) : -1;
  if (non_finite_ >= 0) check_health();
  if (!factory_times_.empty() && insert_due()) moved = true;
  if (moved) rebuild_lists();
  place_meshes(time_);
  update_body_frames();
  if (member_damping_ == MemberDamping::shared && !bodies_.empty()) {
    if (member_stiffness_.size() != particles_.size()) member_stiffness_.assign(particles_.size(), StiffnessTensor{});
    body_stiffness_.resize(bodies_.size());
  }
  mesh_contacts();
  compute_forces();
  stiffness_pending_ = member_damping_ == MemberDamping::shared && !bodies_.empty();
  // Bonds: loads at x(n+1) with the half-step velocities v(n+1/2), whose v dt is exactly the
  // displacement of this step (incremental shear, twist and bending). On the step of
  // formation the new bonds are stress-free and integrate nothing.
  double bond_span = dt;
  bool formed = false;
  if (bonds_pending_ && time_ + 1e-9 * dt_ >= scenario_.bonds.formation_time) {
    form_bonds();
    bond_span = 0.0;
    formed = true;
  }
  const std::size_t breaks_before = bond_breaks_.size();
  const bool broke = bond_forces(bond_span);
  // The list leaves bonded pairs out: new bonds leave it (a rebuild), the pairs of broken
  // ones come into their rows for the next step's contact pass, the first that should see
  // them (no rebuild: a plant run breaks bonds at thousands of steps).
  if (list_excludes_bonds()) {
    if (formed) {
      rebuild_lists();
    } else if (broke) {
      std::vector<std::pair<Index, Index>> released;
      for (std::size_t q = breaks_before; q < bond_breaks_.size(); ++q)
        released.emplace_back(index_by_id_[bond_breaks_[q].id_a], index_by_id_[bond_breaks_[q].id_b]);
      if (!search_.insert_pairs(std::move(released))) rebuild_lists();
      near_valid_ = false;  // the new pairs are in no near list
    }
  }
  check_health();
}

void Simulation::run_steps(std::uint64_t count) {
  for (std::uint64_t s = 0; s < count; ++s) step();
}

}  // namespace flail
