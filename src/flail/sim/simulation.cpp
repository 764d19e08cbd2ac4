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

Simulation::Simulation(SimulationSpec scenario) : scenario_(std::move(scenario)), search_(NeighbourSettings{}) {
  const SimulationSpec& s = scenario_;
  for (const auto& m : s.materials) materials_.add(m);
  for (const auto& it : s.interactions) {
    materials_.set_interaction(materials_.index_of(it.material_a), materials_.index_of(it.material_b), it.values);
  }
  materials_.finalise();
  set_up_walls();
  health_.settings = HealthCheck::settings_of(s);

  Rng rng(s.seed);
  std::vector<std::size_t> group_ends;
  create_particles(s.groups, s.source, materials_, particles_, rng, &group_ends);
  rigid_.bodies = make_rigid_bodies(s, group_ends, materials_, particles_, rigid_.shape_cache);
  if (particles_.size() == 0 && s.factories.empty()) throw InputError(fmt::format("{}: particles: the scenario creates no particles", s.source));
  if (particles_.size() >= std::numeric_limits<Index>::max()) throw InputError("too many particles for one process");

  index_by_id_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) index_by_id_[particles_.id[i]] = static_cast<Index>(i);

  initial_count_ = particles_.size();
  next_id_ = static_cast<ParticleId>(particles_.size());

  const std::size_t planned_ids = set_up_factories();
  const SizeLimits limits = resolve_rayleigh_steps();
  check_probes(planned_ids);
  set_up_bonds(group_ends);
  choose_time_step(limits.smallest_what);
  bonds_.check_time_step(dt_, scenario_.force_time_step, scenario_.source, "");
  set_up_search(limits.largest);
}

// Analytic walls as elements (a container box: six inward planes), mesh walls as parts.
void Simulation::set_up_walls() {
  const SimulationSpec& s = scenario_;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const WallSpec& spec = s.walls[w];
    WallElement e;
    e.material = materials_.index_of(spec.material);
    e.wall = static_cast<std::uint16_t>(w);
    if (spec.type == "mesh") {
      mesh_.walls.push_back(make_mesh_wall(spec, e.material, e.wall, s.source));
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
}

// Factories: due times, seeds, and the spheres they will insert (they count for the
// Rayleigh step, the skin and the ids the probes may name). Returns the ids planned in all.
std::size_t Simulation::set_up_factories() {
  const SimulationSpec& s = scenario_;
  std::size_t planned_ids = particles_.size();
  for (std::size_t f = 0; f < s.factories.size(); ++f) {
    const FactorySpec& spec = s.factories[f];
    if (spec.resolved.spheres.empty()) throw InputError(fmt::format("{}: factories[{}] '{}': the template has no spheres", s.source, f, spec.name));
    for (const auto& sp : spec.resolved.spheres) {
      if (!materials_.contains(sp.material))
        throw InputError(fmt::format("{}: factories[{}] '{}': unknown material '{}'", s.source, f, spec.name, sp.material));
    }
    planned_ids += schedule_.add(spec, s.seed) * spec.resolved.spheres.size();
  }
  return planned_ids;
}

// Rayleigh time steps. rayleigh_: of every sphere with its own density, the scale of
// time.rayleigh_fraction (as EDEM's). rayleigh_limit_: the same, but a member of a rigid body
// with the density that gives its sphere the least mass its body opposes to a contact on it
// (member_least_mass: a contact on a member moves the body, not the sphere alone); a time
// step above it is refused. For free spheres the two agree. Returns the largest radius and
// which sphere sets rayleigh_limit_.
Simulation::SizeLimits Simulation::resolve_rayleigh_steps() {
  const SimulationSpec& s = scenario_;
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
    for (const RigidBody& b : rigid_.bodies)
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
      const RigidBody shape = rigid_body_shape({}, spheres, density, rigid_.shape_cache);
      for (std::size_t q = 0; q < members.size(); ++q) member_mass[members[q]] = member_least_mass(shape, q);
    }
    for (std::size_t k = 0; k < t.spheres.size(); ++k)
      consider(t.spheres[k].radius, materials_.index_of(t.spheres[k].material), fmt::format("sphere {} of factory '{}'", k, s.factories[f].name),
               member_mass[k]);
  }
  return {largest, smallest_what};
}

void Simulation::check_probes(std::size_t planned_ids) const {
  const SimulationSpec& s = scenario_;
  for (ParticleId probe : s.probes) {
    if (probe >= planned_ids) {
      throw InputError(fmt::format("{}: output.probes: particle id {} does not exist; the scenario creates {} particles (ids 0 to {}){}", s.source,
                                   probe, planned_ids, planned_ids - 1, s.factories.empty() ? "" : ", factories included"));
    }
  }
}

// Bonds: types, contact radii (by id, from each particle's group), explicit list checks,
// and the critical time step of the bonds the initial state would form and of the
// factories' templates.
void Simulation::set_up_bonds(const std::vector<std::size_t>& group_ends) {
  const SimulationSpec& s = scenario_;
  BondPass& bp = bonds_;
  bp.settings = BondPass::settings_of(s.bonds);
  for (auto t : s.bond_types) {
    if (!s.bonds.breakable) {  // breakage off: every type unbreakable, stiffness and damping kept
      t.critical_normal_stress = std::numeric_limits<double>::infinity();
      t.critical_shear_stress = std::numeric_limits<double>::infinity();
    }
    bp.types.add(t);
  }
  bp.contact_radius_by_id = particles_.radius;  // ids are 0..n-1 in creation order here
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
          if (g.contact_radius > 0.0) bp.contact_radius_by_id[id] = g.contact_radius;
          if (g.contact_radius_scale > 0.0) bp.contact_radius_by_id[id] = g.contact_radius_scale * particles_.radius[id];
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
  bp.pending = s.bonds.any();
  if (bp.pending) bp.limit = bp.limit_of(bp.candidates(particles_, initial_count_, s.bonds.list), particles_, index_by_id_);
  // Bonds of the factories' templates: their critical step from the template geometry
  // (each sphere's own mass: a rigid member's body is heavier, so this errs on the safe side).
  for (std::size_t f = 0; f < s.factories.size(); ++f) {
    const auto& t = s.factories[f].resolved;
    for (const auto& b : t.bonds) {
      if (!bp.types.contains(b.type))
        throw InputError(fmt::format("{}: factories[{}] '{}': unknown bond type '{}'", s.source, f, s.factories[f].name, b.type));
      const auto type = static_cast<std::uint32_t>(bp.types.index_of(b.type));
      const TemplateSphere& sa = t.spheres[b.a];
      const TemplateSphere& sb = t.spheres[b.b];
      auto mass = [&](const TemplateSphere& x) {
        return materials_[materials_.index_of(x.material)].density * 4.0 / 3.0 * pi * x.radius * x.radius * x.radius;
      };
      const double ma = mass(sa), mb = mass(sb);
      const bond::BondParameters params = bond::resolve(bp.types[type], sa.radius, sb.radius);
      bp.template_limit.offer(bond::bond_critical_time_step(params, ma, mb, 0.4 * ma * sa.radius * sa.radius, 0.4 * mb * sb.radius * sb.radius,
                                                            sa.radius, sb.radius, (sa.position - sb.position).norm()),
                              type, b.a, b.b);
    }
    bp.configured = bp.configured || !t.bonds.empty();
  }
  bp.configured = bp.configured || s.bonds.any();
  bp.limit.keep_smaller(bp.template_limit);
}

// The time step: the scenario's, or the Rayleigh fraction's (and, with bonds, at most a
// fraction of their critical step); above the Rayleigh limit only when forced.
void Simulation::choose_time_step(const std::string& smallest_what) {
  const SimulationSpec& s = scenario_;
  dt_ = s.time_step > 0.0 ? s.time_step : s.rayleigh_fraction * rayleigh_;
  // With bonds the automatic step is also at most a fraction (default 0.2, physics.md
  // §3.10) of the smallest bond critical step: a sphere with several bonds vibrates faster
  // than the two-body limit (a chain by up to sqrt(2)), so the limit itself is not enough.
  if (s.time_step <= 0.0 && std::isfinite(bonds_.limit.time_step)) {
    dt_ = std::min(dt_, s.bonds.time_step_fraction * bonds_.limit.time_step);
  }
  if (dt_ > rayleigh_limit_ && !s.force_time_step) {
    throw InputError(
        fmt::format("{}: time: the time step {:.4g} s exceeds the Rayleigh time step {:.4g} s of this scenario "
                    "({}); choose time.time_step_s <= {:.4g} s or "
                    "time.rayleigh_fraction <= 1 (typical 0.1 to 0.4), or set time.force_time_step: true (or --force-dt) to run anyway",
                    s.source, dt_, rayleigh_limit_, smallest_what, rayleigh_limit_));
  }
}

void Simulation::change_skin(double skin) {
  if (!(skin > 0.0) || !std::isfinite(skin)) throw InputError(fmt::format("neighbour skin {:g} m: expected a number > 0", skin));
  search_.set_skin(skin);
  scenario_.skin = skin;
  contact_.set_skin(skin);
  rebuild_requested_ = true;
}

// Contact model, neighbour search (skin: the scenario's or 0.2 x the largest radius) and
// the meshes' triangle grids; the resolved skin and step go back into the scenario.
void Simulation::set_up_search(double largest) {
  const SimulationSpec& s = scenario_;
  contact_.settings = ContactPass::settings_of(s.contact, s.prune_fraction);
  rigid_.damping = s.contact.member_damping;
  NeighbourSettings ns;
  ns.skin = s.skin > 0.0 ? s.skin : 0.2 * largest;
  ns.rolling_history = contact_.settings.type_c;
  search_ = NeighbourSearch(ns);
  contact_.set_skin(ns.skin);
  // Mesh triangles binned at about the particle size (looked up every step with radius r).
  for (auto& m : mesh_.walls) {
    const double extent = m.box.size().maxCoeff();
    const double cell = std::max(2.0 * largest, extent / 256.0);
    m.grid = geometry::TriangleGrid(m.body, cell);
  }
  place_meshes(0.0);
  scenario_.skin = ns.skin;
  scenario_.time_step = dt_;  // the resolved scenario reproduces the exact step
}

long Simulation::index_of(ParticleId id) const {
  if (id >= index_by_id_.size()) return -1;
  return static_cast<long>(index_by_id_[id]);
}

void Simulation::rebuild_lists() {
  if (particles_.size() == 0) {  // nothing yet (factories insert later)
    contact_.walls = WallContactList{};
    contact_.walls.row_offset.assign(1, 0);
    bounds_.reset();
    return;
  }
  // Bonded pairs stay out of the list (the contact pass skips them anyway; a fibre's spheres
  // touch their bonded neighbours, so those would be tested every step): asked of the bonds
  // as they are before this rebuild (index_by_id_ and the bonds' rows are of the old order).
  // A pair whose bond breaks is put into its row at the end of that step (step()).
  NeighbourSearch::Exclusion exclude;
  const BondStore& bonds = bonds_.store;
  if (!bonds.empty() && bonds_.excludes_bonded() && bonds.row_offset.size() == particles_.size() + 1) {
    exclude = [this, &bonds](ParticleId a, ParticleId b) {
      if (a >= index_by_id_.size() || b >= index_by_id_.size()) return false;
      const Index ia = index_by_id_[a], ib = index_by_id_[b];
      return ia < particles_.size() && bonds.joins(ia, ib);
    };
  }
  const std::vector<Index> order = search_.rebuild(particles_, exclude);
  bounds_.reset(box_centre(particles_.velocity));
  contact_.near.valid = false;  // new rows
  const std::size_t n = particles_.size();
  mesh_.reorder(order, n);  // the mesh near-list and contact rows follow their particles
  ParticleId max_id = 0;
  for (std::size_t i = 0; i < n; ++i) max_id = std::max(max_id, particles_.id[i]);
  index_by_id_.assign(max_id + 1, std::numeric_limits<Index>::max());
  for (std::size_t i = 0; i < n; ++i) index_by_id_[particles_.id[i]] = static_cast<Index>(i);
  if (!bonds_.store.empty()) bonds_.store.refresh(index_by_id_, n);  // bonds follow their particles

  rebuild_wall_list(order);
}

// Wall candidates within radius + skin, history carried over from the old list. Each
// particle's elements are tested once (kept as a bit mask while there are at most 8; a box
// is 6), counted, then filled, each in parallel over particles (rows in particle order).
void Simulation::rebuild_wall_list(const std::vector<Index>& order) {
  const std::size_t n = particles_.size();
  WallContactList old = std::move(contact_.walls);
  contact_.walls = WallContactList{};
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
  contact_.walls.row_offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) contact_.walls.row_offset[i + 1] = contact_.walls.row_offset[i] + count[i + 1];
  contact_.walls.index_rows();
  const std::size_t entries = contact_.walls.row_offset[n];
  contact_.walls.element.resize(entries);
  contact_.walls.tangential_history.assign(entries, Vec3::Zero());
  if (contact_.settings.type_c) contact_.walls.rolling_history.assign(entries, Vec3::Zero());
  parallel_for(n, [&](std::size_t i) {
    if (count[i + 1] == 0) return;
    std::uint32_t k = contact_.walls.row_offset[i];
    for (std::size_t e = 0; e < elements; ++e) {
      if (masked ? ((mask[i] >> e) & 1u) == 0 : !near(i, e)) continue;
      contact_.walls.element[k] = static_cast<std::uint16_t>(e);
      if (have_old) {
        const Index oi = order[i];
        for (std::uint32_t q = old.row_offset[oi]; q < old.row_offset[oi + 1]; ++q) {
          if (old.element[q] != e) continue;
          contact_.walls.tangential_history[k] = old.tangential_history[q];
          if (contact_.settings.type_c) contact_.walls.rolling_history[k] = old.rolling_history[q];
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
  if (bonds_.pending && bonds_.settings.formation_time <= 1e-9 * dt_) {
    form_bonds();
    if (bonds_.excludes_bonded()) rebuild_lists();  // the new bonds leave the list
  }
  place_meshes(time_);
  rigid_.update_frames();
  rigid_.begin_pass(particles_.size());
  mesh_contacts();
  compute_forces();
  rigid_.end_pass();
  bond_forces(0.0);
  check_health();
  forces_ready_ = true;
}

void Simulation::step() {
  if (!forces_ready_) initialise();
  // Velocity Verlet written as leapfrog: the second half kick of the last step and the
  // first half kick of this one are one update, v(n+1/2) = v(n-1/2) + dt a(n), so the
  // particles are swept once per step. Between steps the store holds half-step
  // velocities; velocity(i) and angular_velocity(i) give the synchronised ones. The very
  // first kick is a half kick. The rolling torque is capped for the length of the kick.
  const double span = half_step_ ? dt_ : 0.5 * dt_;
  // 1. Sweep (integrator.cpp): rigid bodies, then free particles; the rebuild bounds.
  const Sweep swept = sweep(span);
  bool moved = advance_rebuild_bounds(swept.fastest_sq);
  half_step_ = true;
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;
  health_.record_sweep(swept.first_bad < particles_.size() ? static_cast<long>(swept.first_bad) : -1);
  if (health_.non_finite()) check_health();
  // 2. Factories (insertion.cpp), 3. neighbour rebuild when due.
  if (!schedule_.empty() && insert_due()) moved = true;
  if (moved || rebuild_requested_) rebuild_lists();
  rebuild_requested_ = false;
  // 4. Mesh contacts (mesh_pass.cpp) at the new poses, 5. walls and pairs (contact_pass.cpp).
  place_meshes(time_);
  rigid_.update_frames();
  rigid_.begin_pass(particles_.size());
  mesh_contacts();
  compute_forces();
  rigid_.end_pass();
  // 6. Bonds (bond_pass.cpp), 7. health.
  bond_step();
  check_health();
}

void Simulation::run_steps(std::uint64_t count) {
  for (std::uint64_t s = 0; s < count; ++s) step();
}

}  // namespace flail
