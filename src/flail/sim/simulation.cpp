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

// Bonds to form at the formation time: the explicit list, then (with bonds.type) every
// pair whose contact spheres overlap now; a pair in both keeps its listed type. Sorted by ids.
std::vector<Simulation::BondCandidate> Simulation::bond_candidates() const {
  const BondsSpec& spec = scenario_.bonds;
  std::vector<BondCandidate> out;
  for (const auto& e : spec.list) out.push_back({e.id_a, e.id_b, static_cast<std::uint32_t>(bond_types_.index_of(e.type))});
  std::sort(out.begin(), out.end(),
            [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
  if (!spec.type.empty()) {
    const auto type = static_cast<std::uint32_t>(bond_types_.index_of(spec.type));
    const std::size_t listed = out.size();
    for (const auto& [a, b] : overlapping_contact_spheres(particles_, contact_radius_by_id_)) {
      if (b >= initial_count_) continue;  // inserted copies bring their own bonds
      const BondCandidate c{a, b, type};
      const bool in_list =
          std::binary_search(out.begin(), out.begin() + static_cast<long>(listed), c,
                             [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
      if (!in_list) out.push_back(c);
    }
    std::sort(out.begin(), out.end(),
              [](const BondCandidate& x, const BondCandidate& y) { return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b); });
  }
  return out;
}

// The smallest critical step over the given bonds at the current positions (bond_types.hpp:
// axial, shear-bending and twisting modes of each bond as a free two-body oscillator).
Simulation::BondLimit Simulation::bond_limit_of(const std::vector<BondCandidate>& bonds) const {
  const ParticleStore& p = particles_;
  BondLimit limit;
  for (const auto& c : bonds) {
    const auto i = static_cast<std::size_t>(index_by_id_[c.a]), j = static_cast<std::size_t>(index_by_id_[c.b]);
    const bond::BondParameters bp = bond::resolve(bond_types_[c.type], p.radius[i], p.radius[j]);
    const bond::BondTimeStep t = bond::bond_critical_time_step(bp, p.mass(i), p.mass(j), p.inertia(i), p.inertia(j), p.radius[i], p.radius[j],
                                                               (p.position[i] - p.position[j]).norm());
    if (t.critical < limit.time_step) {
      limit.time_step = t.critical;
      limit.type = c.type;
      limit.a = c.a;
      limit.b = c.b;
      limit.mode = t.critical == t.axial ? "axial" : t.critical == t.twisting ? "twisting" : "shear-bending";
    }
  }
  return limit;
}

// Refuses a time step above the bonds' critical step, as the Rayleigh check does.
void Simulation::check_bond_time_step(const char* when) const {
  if (!(dt_ > bond_limit_.time_step) || scenario_.force_time_step) return;
  throw InputError(
      fmt::format("{}: bonds: the time step {:.4g} s exceeds the critical time step {:.4g} s of the bonds{} "
                  "(bond type '{}' between particles {} and {}, {} mode); choose time.time_step_s <= {:.4g} s "
                  "(typical {:g} x that: bonds.time_step_fraction), stiffen less (lower the bond stiffness per area or the bonded disk), "
                  "or set time.force_time_step: true (or --force-dt) to run anyway",
                  scenario_.source, dt_, bond_limit_.time_step, when, bond_types_[bond_limit_.type].name, bond_limit_.a, bond_limit_.b,
                  bond_limit_.mode, bond_limit_.time_step, scenario_.bonds.time_step_fraction));
}

// Forms every bond at the current positions (stress-free: d0 = the current centre distance).
void Simulation::form_bonds() {
  const ParticleStore& p = particles_;
  const std::vector<BondCandidate> candidates = bond_candidates();
  // Bonds of copies inserted before the formation time are already there (formed when
  // their copy came in); the formation adds those of the scenario's own particles.
  for (const auto& c : candidates) {
    const auto i = static_cast<std::size_t>(index_by_id_[c.a]), j = static_cast<std::size_t>(index_by_id_[c.b]);
    bonds_.add(c.a, c.b, c.type, bond::resolve(bond_types_[c.type], p.radius[i], p.radius[j]), bond::form_bond(p.position[i], p.position[j]));
  }
  bonds_.sort_by_ids();
  bonds_.refresh(index_by_id_, p.size());
  bonds_pending_ = false;
  bond_limit_ = bond_limit_of(candidates);
  if (template_bond_limit_.time_step < bond_limit_.time_step) bond_limit_ = template_bond_limit_;
  if (steps_ > 0) check_bond_time_step(fmt::format(" formed at t = {:.6g} s", time_).c_str());
}

// Bond loads added to the contact forces; broken bonds logged and removed.
bool Simulation::bond_forces(double span) {
  if (bonds_.empty()) return false;
  if (bond_pass(bonds_, particles_, span, search_.list().slab_start, &bond_share_speed_) > 0) {
    bonds_.remove_broken(time_, particles_, bond_breaks_);
    bonds_.refresh(index_by_id_, particles_.size());
    return true;
  }
  return false;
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

// Inserts every factory copy due by now; true when one was placed.
bool Simulation::insert_due() {
  bool any = false;
  for (std::uint32_t f = 0; f < factory_times_.size(); ++f) {
    const FactorySpec& spec = scenario_.factories[f];
    FactoryStatus& st = factory_status_[f];
    const std::vector<double>& times = factory_times_[f];
    while (st.next < times.size() && times[st.next] <= time_ + 1e-9 * dt_) {
      const std::uint64_t copy = st.next++;
      const auto placement = place_copy(spec, factory_copy_seed(factory_seed_[f], copy), particles_);
      if (!placement) {
        ++st.failed;
        continue;
      }
      insert_copy(f, copy, placement->position, placement->orientation, false);
      ++st.placed;
      any = true;
    }
  }
  return any;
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
  rec.first_body = static_cast<std::uint32_t>(bodies_.size());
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
  for (const auto& sp : t.spheres) contact_radius_by_id_.push_back(sp.contact_radius > 0.0 ? sp.contact_radius : sp.radius);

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
      bodies_.push_back(make_rigid_body(ids, p, density, v_store, Vec3::Zero(), static_cast<std::int32_t>(bodies_.size()), shape_cache_));
    } else {
      std::vector<ParticleId> ids;
      std::vector<rigid::MemberSphere> spheres;
      for (std::size_t k : members) {
        ids.push_back(rec.first_id + static_cast<ParticleId>(k));
        spheres.push_back({lab[k], t.spheres[k].radius});
      }
      bodies_.push_back(rigid_body_shape(ids, spheres, density, shape_cache_));  // its state comes from the checkpoint
    }
  }
  inserted_.push_back(rec);
  if (restore) return;

  const std::size_t n = p.size();
  index_by_id_.resize(next_id_, std::numeric_limits<Index>::max());
  for (std::size_t i = old_n; i < n; ++i) index_by_id_[p.id[i]] = static_cast<Index>(i);
  // New particles have empty rows in the lists until the rebuild that follows.
  auto extend = [&](std::vector<std::uint32_t>& rows) {
    if (rows.size() == old_n + 1) rows.resize(n + 1, rows.back());
  };
  extend(walls_.row_offset);
  extend(mesh_contacts_.row_offset);
  extend(search_.list().row_offset);
  for (const auto& b : t.bonds) {
    const ParticleId a = rec.first_id + b.a, c = rec.first_id + b.b;
    const auto ia = static_cast<std::size_t>(index_by_id_[a]), ic = static_cast<std::size_t>(index_by_id_[c]);
    const auto type = static_cast<std::uint32_t>(bond_types_.index_of(b.type));
    bonds_.add(a, c, type, bond::resolve(bond_types_[type], p.radius[ia], p.radius[ic]), bond::form_bond(p.position[ia], p.position[ic]));
  }
  if (!t.bonds.empty()) {
    bonds_.sort_by_ids();
    bonds_.refresh(index_by_id_, n);
  }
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

// Contacts of particle i with the walls. Writes only to particle i.
[[gnu::always_inline]] inline void Simulation::wall_contacts(std::size_t i, ForceTally& tally) {
  ParticleStore& p = particles_;
  const double dt = dt_;
  const bool type_c = type_c_;
  const double r = p.radius[i];
  for (std::uint32_t k = walls_.row_offset[i]; k < walls_.row_offset[i + 1]; ++k) {
    const WallElement& w = elements_[walls_.element[k]];
    Vec3 normal = Vec3::UnitZ();
    const double dist = wall_distance(w, p.position[i], normal);
    const double overlap = r - dist;
    if (overlap <= 0.0) {
      walls_.tangential_history[k].setZero();
      if (type_c) walls_.rolling_history[k].setZero();
      continue;
    }
    const double lever = r - overlap;  // contact point on the wall surface
    const Vec3 v_rel = p.velocity[i] - lever * p.angular_velocity[i].cross(normal);
    const PairParameters& pp = materials_.pair(p.material[i], w.material);
    const auto res =
        law_(pp, r, 1.0 / damping_inverse_mass(i, normal, pp.effective_youngs, r, overlap), normal, overlap, v_rel, dt, walls_.tangential_history[k]);
    p.force[i] += res.force;
    p.torque[i] -= lever * normal.cross(res.tangential);
    if (pp.rolling_friction > 0.0) {
      if (!type_c) {
        p.rolling_resistance[i] += contact::standard_rolling_magnitude(pp.rolling_friction, res.normal_elastic, lever);
      } else {
        const double rolling_inertia = p.inertia(i) + p.mass(i) * r * r;
        p.torque[i] +=
            contact::type_c_rolling_torque(pp.rolling_friction, res.normal_stiffness, res.normal_elastic, r, rolling_inertia,
                                           scenario_.contact.rolling_damping_ratio, normal, p.angular_velocity[i], dt, walls_.rolling_history[k]);
      }
    }
    ++tally.wall_contacts;
    const double fraction = overlap / r;
    if (fraction > tally.worst_fraction) {
      tally.worst_fraction = fraction;
      tally.worst_a = p.id[i];
      tally.worst_is_wall = true;
      tally.worst_wall = w.wall;
    }
  }
}

// Contacts of the rows of particles [begin, end): walls, then pairs (the contact law and
// rolling friction). Writes to the row's particles and their partners.
template <class Law>
void Simulation::pair_rows_with(const Law& law, Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan) {
  ParticleStore& p = particles_;
  NeighbourList& list = search_.list();
  const double dt = dt_;
  const bool type_c = type_c_;
  const double eta_r = scenario_.contact.rolling_damping_ratio;
  // Raw pointers (see step()): stops the compiler reloading base addresses per pair.
  const Vec3* __restrict x = p.position.data();
  const Vec3* __restrict v = p.velocity.data();
  const Vec3* __restrict w = p.angular_velocity.data();
  Vec3* __restrict f = p.force.data();
  Vec3* __restrict t = p.torque.data();
  double* __restrict rr = p.rolling_resistance.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict inv_m = p.inv_mass.data();
  const MaterialIndex* __restrict material = p.material.data();
  const std::int32_t* __restrict body = p.body.data();
  const bool skip_bonded = !bonds_.empty() && !scenario_.bonds.contact_while_bonded;
  const std::uint32_t* __restrict row = list.row_offset.data();
  const Index* __restrict partner = list.partner.data();
  Vec3* __restrict history = list.tangential_history.data();
  Vec3* __restrict rolling_history = type_c ? list.rolling_history.data() : nullptr;
  std::uint8_t* __restrict history_set = list.history_set.data();
  // Two passes. A tight pass over each row's candidate partners keeps the touching ones (most
  // candidates are apart; the pass holds few values, so nothing spills to the stack) in a
  // buffer that spans rows. The contact law then runs on the buffer two contacts at a time,
  // one per SSE2 lane (a row seldom has two contacts; its square roots and divisions are most
  // of a contact's cost), and the loads are added in buffer order. The buffer fills and
  // empties at the same contacts for any thread count (pair_rows runs on whole slabs), and a
  // contact's loads are bitwise the same in either lane or alone: the sums do not depend on
  // the thread count.
  struct Found {
    Index i, j;
    std::uint32_t k;
  };
  constexpr std::size_t capacity = 64;
  Found found[capacity];
  std::size_t pending = 0;
  if (begin >= end) return;
  const PairParameters* pair_table = &materials_.pair(0, 0);  // particles exist, so materials do
  const bool have_bodies = !bodies_.empty();
  const std::size_t material_count = materials_.size();
  const contact::LaneParameters<double> only_pair1 = contact::lane_parameters(*pair_table);
  const contact::LaneParameters<simd::Lanes> only_pair2 = contact::lane_parameters(*pair_table, *pair_table);
  // The contacts found[q .. q + lanes): T = double for one, simd::Lanes for two.
  auto contacts = [&]<class T>(const Found* c) {
    using namespace simd;
    using contact::LaneContact, contact::LaneParameters, contact::lane_parameters;
    constexpr int lanes = std::is_same_v<T, double> ? 1 : 2;
    auto gather = [&](const auto& field) {
      if constexpr (lanes == 1)
        return T{field[c[0].i]};
      else
        return T{field[c[0].i], field[c[1].i]};
    };
    auto gather_j = [&](const auto& field) {
      if constexpr (lanes == 1)
        return T{field[c[0].j]};
      else
        return T{field[c[0].j], field[c[1].j]};
    };
    auto gather3 = [&](const Vec3* field, bool partner_side) {
      if constexpr (lanes == 1)
        return v3(field[partner_side ? c[0].j : c[0].i]);
      else
        return v3(field[partner_side ? c[0].j : c[0].i], field[partner_side ? c[1].j : c[1].i]);
    };
    // One material: one pair of parameters, packed once for the pass.
    const PairParameters* pp[lanes];
    LaneParameters<T> params;
    if (material_count == 1) {
      for (int l = 0; l < lanes; ++l) pp[l] = pair_table;
      if constexpr (lanes == 1)
        params = only_pair1;
      else
        params = only_pair2;
    } else {
      for (int l = 0; l < lanes; ++l) pp[l] = &pair_table[static_cast<std::size_t>(material[c[l].i]) * material_count + material[c[l].j]];
      if constexpr (lanes == 1)
        params = lane_parameters(*pp[0]);
      else
        params = lane_parameters(*pp[0], *pp[1]);
    }
    const T ri = gather(radius), rj = gather_j(radius);
    const V3<T> d = gather3(x, false) - gather3(x, true);
    const T reach = ri + rj;
    const T dist = lane_sqrt(dot(d, d));
    const V3<T> n = (1.0 / dist) * d;
    const T overlap = reach - dist;
    const T lever_i = ri - 0.5 * overlap;
    const T lever_j = rj - 0.5 * overlap;
    const V3<T> v_rel = (gather3(v, false) - gather3(v, true)) - cross(lever_i * gather3(w, false) + lever_j * gather3(w, true), n);
    // R* = ri rj / (ri + rj) and m* = 1 / (1/mi + 1/mj) from one division; a member of a
    // rigid body opposes the mass its body has at the contact point, along n.
    T inv_m_sum = gather(inv_m) + gather_j(inv_m);
    if (have_bodies) {
      for (int l = 0; l < lanes; ++l) {
        Vec3 nl;
        if constexpr (lanes == 1)
          nl = vec3(n);
        else
          nl = lane(n, l);
        double rl, ol;
        if constexpr (lanes == 1)
          rl = ri * rj / reach, ol = overlap;
        else
          rl = ri[l] * rj[l] / reach[l], ol = overlap[l];
        const double e_star = pp[l]->effective_youngs;
        const double sum = damping_inverse_mass(c[l].i, nl, e_star, rl, ol) + damping_inverse_mass(c[l].j, nl, e_star, rl, ol);
        if constexpr (lanes == 1)
          inv_m_sum = sum;
        else
          inv_m_sum[l] = sum;
      }
    }
    const T inv_rm = 1.0 / (reach * inv_m_sum);
    const T r_eff = ri * rj * inv_m_sum * inv_rm;
    const T m_eff = reach * inv_rm;
    V3<T> h;
    if constexpr (lanes == 1)
      h = v3(history[c[0].k]);
    else
      h = v3(history[c[0].k], history[c[1].k]);
    const LaneContact<T> res = law(params, r_eff, m_eff, n, overlap, v_rel, dt, h);
    const V3<T> n_cross_ft = cross(n, res.tangential);
    for (int l = 0; l < lanes; ++l) {
      auto at = [&](const T& value) {
        if constexpr (lanes == 1)
          return value;
        else
          return value[l];
      };
      auto at3 = [&](const V3<T>& value) {
        if constexpr (lanes == 1)
          return vec3(value);
        else
          return lane(value, l);
      };
      const Index i = c[l].i, j = c[l].j;
      const std::uint32_t k = c[l].k;
      history[k] = at3(h);
      history_set[k] = 1;
      const Vec3 force = at3(res.force);
      f[i] += force;
      f[j] -= force;
      const Vec3 nf = at3(n_cross_ft);
      const double li = at(lever_i), lj = at(lever_j);
      t[i] -= li * nf;
      t[j] -= lj * nf;
      const PairParameters& q = *pp[l];
      if (q.rolling_friction > 0.0) {
        if (!type_c) {
          rr[i] += contact::standard_rolling_magnitude(q.rolling_friction, at(res.normal_elastic), li);
          rr[j] += contact::standard_rolling_magnitude(q.rolling_friction, at(res.normal_elastic), lj);
        } else {
          const double ii = p.inertia(i) + p.mass(i) * radius[i] * radius[i];
          const double ij = p.inertia(j) + p.mass(j) * radius[j] * radius[j];
          const double rolling_inertia = 1.0 / (1.0 / ii + 1.0 / ij);
          const Vec3 m = contact::type_c_rolling_torque(q.rolling_friction, at(res.normal_stiffness), at(res.normal_elastic), at(r_eff),
                                                        rolling_inertia, eta_r, at3(n), w[i] - w[j], dt, rolling_history[k]);
          t[i] += m;
          t[j] -= m;
        }
      }
      ++tally.contacts;
      const double smaller = std::min(radius[i], radius[j]);
      const double dn = at(overlap);
      if (dn > tally.worst_fraction * smaller) {  // divides only for a new worst
        tally.worst_fraction = std::max(tally.worst_fraction, dn / smaller);
        tally.worst_a = p.id[i];
        tally.worst_b = p.id[j];
        tally.worst_is_wall = false;
      }
    }
  };
  auto flush = [&] {
    std::size_t q = 0;
    for (; q + 1 < pending; q += 2) {
      if (q + 5 < pending) {  // the partners' loads and stores of the pair after next
        for (std::size_t a = q + 4; a < q + 6; ++a) {
          const Index j = found[a].j;
          __builtin_prefetch(&f[j], 1);
          __builtin_prefetch(&t[j], 1);
          __builtin_prefetch(&v[j]);
          __builtin_prefetch(&w[j]);
          __builtin_prefetch(&history[found[a].k], 1);
        }
      }
      contacts.template operator()<simd::Lanes>(found + q);
    }
    if (q < pending) contacts.template operator()<double>(found + q);
    pending = 0;
  };
  // The touching test is a 0/1 count, not a branch (about a quarter of the candidates touch,
  // in no learnable order); rows that may hold excluded pairs (rigid members, intact bonds)
  // take the scan with the exclusion test, the others the scan without it.
  auto forget = [&](std::uint32_t k) {  // the contact opened: its history is forgotten
    history[k].setZero();
    if (type_c) rolling_history[k].setZero();
    history_set[k] = 0;
  };
  // A tested candidate: into the buffer if touching (a 0/1 count), its history forgotten if
  // the contact opened.
  auto tested = [&](Index i, Index j, std::uint32_t k, std::uint32_t touching) {
    found[pending] = {i, j, k};  // kept only when touching
    pending += touching;
    if (history_set[k] > touching) forget(k);
    if (pending == capacity) flush();
  };
  // Walls first, then the pairs: the same order whichever scan runs. Only the particles
  // with wall candidates are visited.
  for (auto r = std::lower_bound(walls_.rows.begin(), walls_.rows.end(), begin); r != walls_.rows.end() && *r < end; ++r) wall_contacts(*r, tally);
  if (scan == PairScan::near) {
    // Only the pairs the last full pass kept (in its order); every other candidate is apart.
    // The partners are scattered over two slabs: their positions and radii are prefetched
    // eight pairs ahead.
    const NearPair* const first = near.data();
    const std::size_t count = near.size();
    for (std::size_t q = 0; q < count; ++q) {
      if (q + 8 < count) {
        __builtin_prefetch(&x[first[q + 8].j]);
        __builtin_prefetch(&radius[first[q + 8].j]);
      }
      const NearPair* e = first + q;
      const Index i = e->i;
      const std::uint32_t k = e->k;
      const Index j = e->j;
      const Vec3 d = x[i] - x[j];
      const double reach = radius[i] + radius[j];
      tested(i, j, k, d.squaredNorm() < reach * reach ? 1u : 0u);
    }
    flush();
    return;
  }
  // The full scan; with `keep`, the pairs closer than the margin (excluded ones left out) are
  // kept for the pruned passes, through a small buffer appended without a branch.
  const double margin = near_margin_;
  NearPair kept[capacity];
  std::size_t kept_count = 0;
  if (scan == PairScan::full_and_keep_near) near.clear();
  for (Index i = begin; i < end; ++i) {
    const Vec3 xi = x[i];
    const double ri = radius[i];
    const std::int32_t bi = body[i];
    // Members of one rigid body do not collide; an intact bond carries its pair (neither is
    // listed by a rebuild; lists read from older checkpoints may still hold them).
    auto rows = [&]<bool exclusions, bool keep>() {
      for (std::uint32_t k = row[i]; k < row[i + 1]; ++k) {
        const Index j = partner[k];
        const Vec3 d = xi - x[j];
        const double reach = ri + radius[j];
        const double d_sq = d.squaredNorm();
        std::uint32_t touching = d_sq < reach * reach ? 1u : 0u;
        std::uint32_t close = 0;
        if constexpr (keep) close = d_sq < (reach + margin) * (reach + margin) ? 1u : 0u;
        if constexpr (exclusions) {
          if ((keep ? close : touching) && ((bi >= 0 && body[j] == bi) || (skip_bonded && bonds_.joins(i, j)))) touching = close = 0;
        }
        tested(i, j, k, touching);
        if constexpr (keep) {
          kept[kept_count] = {i, k, j};
          kept_count += close;
          if (kept_count == capacity) {
            near.insert(near.end(), kept, kept + capacity);
            kept_count = 0;
          }
        }
      }
    };
    const bool exclusions = bi >= 0 || skip_bonded;
    if (scan == PairScan::full_and_keep_near) {
      if (exclusions)
        rows.template operator()<true, true>();
      else
        rows.template operator()<false, true>();
    } else {
      if (exclusions)
        rows.template operator()<true, false>();
      else
        rows.template operator()<false, false>();
    }
  }
  if (scan == PairScan::full_and_keep_near) near.insert(near.end(), kept, kept + kept_count);
  flush();
}

void Simulation::pair_rows(Index begin, Index end, ForceTally& tally, std::vector<NearPair>& near, PairScan scan) {
  law_.with_law([&](const auto& law) { pair_rows_with(law, begin, end, tally, near, scan); });
}

// The threads' shares of the particles for this step's contact pass and the next sweep
// (slab_phases.hpp): the work of each slab estimated from its particles, candidate pairs and
// the contacts it had at the last pass. (The bond pass balances its bonds by itself.)
void Simulation::balance_threads(bool pruned) {
  const std::size_t n = particles_.size();
  const NeighbourList& list = search_.list();
  const std::size_t slabs = list.slab_count();
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (slab_contacts_.size() != slabs) slab_contacts_.assign(slabs, 0);
  slab_cost_.resize(slabs);
  for (std::size_t s = 0; s < slabs; ++s) {
    const std::uint32_t a = list.slab_start[s], b = list.slab_start[s + 1];
    const double tested = pruned ? static_cast<double>(near_[s].size()) : list.row_offset[b] - list.row_offset[a];
    slab_cost_[s] = SlabWork::per_particle * (b - a) + SlabWork::per_candidate * tested + SlabWork::per_contact * slab_contacts_[s];
  }
  if (share_speed_.size() != threads) share_speed_.assign(threads, 1.0);
  split_ = balanced_split(list.slab_start, slab_cost_, threads, n, share_speed_);
}

std::vector<std::size_t> Simulation::thread_split() const {
  const std::size_t n = particles_.size();
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (split_.size() == threads + 1 && split_.back() == n) return split_;
  std::vector<std::size_t> even(threads + 1);
  for (std::size_t t = 0; t <= threads; ++t) even[t] = n * t / threads;
  return even;
}

// Contact forces and torques of the current positions. Forces, torques and rolling sums
// must be zero on entry.
void Simulation::compute_forces() {
  const std::size_t n = particles_.size();
  const auto& slab_start = search_.list().slab_start;
  ForceTally total;
  // A pruned pass while the near lists are valid and no gap can have closed by the margin
  // (with a tenth of it spare for round-off), else a full one that builds them again.
  const std::size_t lists = n < parallel_threshold ? 1 : search_.list().slab_count();
  const bool prune = bodies_.empty() && near_margin_ > 0.0;
  const bool use_near = prune && near_valid_ && near_.size() == lists && near_drift_ < 0.9 * near_margin_;
  const PairScan scan = use_near ? PairScan::near : prune ? PairScan::full_and_keep_near : PairScan::full;
  if (use_near) {
    ++pass_counts_.pruned;
    for (const auto& l : near_) pass_counts_.pruned_tests += l.size();
  } else {
    ++pass_counts_.full;
    near_.resize(prune ? lists : 0);
    near_drift_ = 0.0;
    near_valid_ = prune;
  }
  std::vector<NearPair> none;  // no near lists kept
  if (n < parallel_threshold) {
    pair_rows(0, static_cast<Index>(n), total, prune ? near_[0] : none, scan);
  } else {
    // Even slabs, then odd slabs (slab_phases.hpp), each thread on its own share of the
    // particles, the share it sweeps at the next step; the tallies merged in thread order.
    balance_threads(use_near);
    std::vector<PerThread<ForceTally>> tallies(split_.size() - 1);
    std::vector<PerThread<double>> busy(split_.size() - 1);
    slab_phases(slab_start, split_, [&](std::size_t s, std::size_t me) {
      ForceTally& mine = tallies[me].value;
      const std::size_t before = mine.contacts + mine.wall_contacts;
      const double start = omp_get_wtime();
      pair_rows(slab_start[s], slab_start[s + 1], mine, prune ? near_[s] : none, scan);
      busy[me].value += omp_get_wtime() - start;
      slab_contacts_[s] = static_cast<std::uint32_t>(mine.contacts + mine.wall_contacts - before);
    });
    for (const auto& t : tallies) total.merge(t.value);
    update_share_speeds(split_, slab_start, slab_cost_, values_of(busy), share_speed_);
  }
  stats_.contacts = total.contacts;
  stats_.wall_contacts = total.wall_contacts;
  stats_.max_overlap_fraction = total.worst_fraction;
  worst_a_ = total.worst_a;
  worst_b_ = total.worst_b;
  worst_is_wall_ = total.worst_is_wall;
  if (worst_is_wall_ && total.worst_wall < scenario_.walls.size()) worst_wall_name_ = scenario_.walls[total.worst_wall].name;
  stats_.wall_contacts += mesh_contact_count_;
  if (mesh_worst_ > stats_.max_overlap_fraction) {
    stats_.max_overlap_fraction = mesh_worst_;
    worst_a_ = mesh_worst_id_;
    worst_wall_name_ = meshes_[mesh_worst_mesh_].name;
    worst_is_wall_ = true;
  }
  mesh_worst_ = 0.0;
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

void Simulation::check_health() {
  if (non_finite_ >= 0) {
    throw DivergenceError(fmt::format("diverged at t = {:.6g} s (step {}): particle {} has a non-finite position or velocity", time_, steps_,
                                      particles_.id[static_cast<std::size_t>(non_finite_)]));
  }
  if (steps_ == 0 && stats_.max_overlap_fraction > scenario_.max_overlap_fraction) {
    // Not a blow-up: the initial state is wrong (a fill region crossing a wall, say).
    const std::string who = worst_is_wall_ ? fmt::format("particle {} and the wall '{}'", worst_a_, worst_wall_name_)
                                           : fmt::format("particles {} and {}", worst_a_, worst_b_);
    throw InputError(
        fmt::format("{}: particles: at t = 0 {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
                    "check that the fill regions and listed spheres lie inside the walls and do not overlap",
                    scenario_.source, who, stats_.max_overlap_fraction, scenario_.max_overlap_fraction));
  }
  if (stats_.max_overlap_fraction > scenario_.max_overlap_fraction) {
    const std::string who = worst_is_wall_ ? fmt::format("particle {} and the wall '{}'", worst_a_, worst_wall_name_)
                                           : fmt::format("particles {} and {}", worst_a_, worst_b_);
    throw DivergenceError(
        fmt::format("diverged at t = {:.6g} s (step {}): {} overlap by {:.3g} of the smaller radius (limit divergence.max_overlap_fraction = {:g}); "
                    "the time step {:.3g} s is probably too large for the impact speeds (Rayleigh time {:.3g} s){}",
                    time_, steps_, who, stats_.max_overlap_fraction, scenario_.max_overlap_fraction, dt_, rayleigh_, contact_step_hint()));
  }
}

// The stable step of the worst contact on its own: a mass m on the tangent Hertz stiffness
// Sn = 2 E* sqrt(R* dn) at the overlap reached, with its viscous damping (ratio zeta), is
// stable under central differences for dt < 2 / omega (sqrt(1 + zeta^2) - zeta),
// omega = sqrt(Sn / m). Sn grows with the overlap, so a light particle pressed deep into a
// hard part (or between two) needs a smaller step than the Rayleigh estimate, which assumes
// small overlaps. Empty when the contact cannot be found any more.
std::string Simulation::contact_step_hint() const {
  const ParticleStore& p = particles_;
  const long ia = index_of(worst_a_);
  if (ia < 0) return {};
  const auto a = static_cast<std::size_t>(ia);
  double r_eff = p.radius[a], r_small = p.radius[a], m_light = p.mass(a);
  MaterialIndex other = p.material[a];
  if (worst_is_wall_) {
    const auto spec = std::find_if(scenario_.walls.begin(), scenario_.walls.end(), [&](const WallSpec& w) { return w.name == worst_wall_name_; });
    if (spec == scenario_.walls.end() || !materials_.contains(spec->material)) return {};
    other = materials_.index_of(spec->material);
  } else {
    const long ib = index_of(worst_b_);
    if (ib < 0) return {};
    const auto b = static_cast<std::size_t>(ib);
    r_eff = p.radius[a] * p.radius[b] / (p.radius[a] + p.radius[b]);
    r_small = std::min(p.radius[a], p.radius[b]);
    m_light = std::min(m_light, p.mass(b));
    other = p.material[b];
  }
  const PairParameters& pp = materials_.pair(p.material[a], other);
  const double overlap = stats_.max_overlap_fraction * r_small;
  const double stiffness = 2.0 * pp.effective_youngs * std::sqrt(r_eff * overlap);
  const double zeta = 0.5 * pp.damping_factor;
  const double limit = 2.0 / std::sqrt(stiffness / m_light) * (std::sqrt(1.0 + zeta * zeta) - zeta);
  return fmt::format(
      ". At that overlap the contact alone (Sn = {:.3g} N/m on {:.3g} kg, damping ratio {:.2f}) is stable only for a step "
      "below {:.3g} s ({:.0f} % of the Rayleigh time), less when the particle is pressed between several parts: "
      "lower time.rayleigh_fraction (0.2 or below for light, soft particles struck by hard parts)",
      stiffness, m_light, zeta, limit, 100.0 * limit / rayleigh_);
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

EnergyReport Simulation::energy() const {
  const ParticleStore& p = particles_;
  EnergyReport e;
  for (const auto& b : bodies_) {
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
  const bool skip_bonded = !bonds_.empty() && !scenario_.bonds.contact_while_bonded;
  for (std::size_t i = 0; i + 1 < list.row_offset.size(); ++i) {
    for (std::uint32_t k = list.row_offset[i]; k < list.row_offset[i + 1]; ++k) {
      const Index j = list.partner[k];
      const double reach = p.radius[i] + p.radius[j];
      const double dist = (p.position[i] - p.position[j]).norm();
      if (dist >= reach) continue;
      if (p.body[i] >= 0 && p.body[j] == p.body[i]) continue;
      if (skip_bonded && bonds_.joins(static_cast<Index>(i), j)) continue;
      const double r_eff = p.radius[i] * p.radius[j] / reach;
      // m* of the particles' own masses (linear_spring's kn; a rigid member's contact in the
      // pass may see another mass, contact.member_damping): Hertz does not use it.
      const double m_eff = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      e.elastic += law_.elastic_energy(materials_.pair(p.material[i], p.material[j]), r_eff, m_eff, reach - dist);
    }
  }
  for (std::size_t i = 0; i + 1 < walls_.row_offset.size(); ++i) {
    for (std::uint32_t k = walls_.row_offset[i]; k < walls_.row_offset[i + 1]; ++k) {
      const WallElement& w = elements_[walls_.element[k]];
      Vec3 normal = Vec3::UnitZ();
      const double overlap = p.radius[i] - wall_distance(w, p.position[i], normal);
      if (overlap > 0.0) e.elastic += law_.elastic_energy(materials_.pair(p.material[i], w.material), p.radius[i], p.mass(i), overlap);
    }
  }
  // Intact bonds: axial, shear, twisting and bending springs (indices refreshed after every
  // rebuild and break, so valid between steps).
  for (std::size_t k = 0; k < bonds_.size(); ++k) {
    const double d = (p.position[static_cast<std::size_t>(bonds_.index_a[k])] - p.position[static_cast<std::size_t>(bonds_.index_b[k])]).norm();
    e.bond_elastic += bond::bond_elastic_energy(bonds_.parameters[k], bonds_.state[k], d).total();
  }
  return e;
}

std::size_t Simulation::memory_bytes() const {
  std::size_t near = near_.capacity() * sizeof(near_[0]);
  for (const auto& l : near_) near += l.capacity() * sizeof(NearPair);
  return particles_.bytes() + search_.list().bytes() + near + walls_.row_offset.capacity() * 4 + walls_.element.capacity() * 2 +
      walls_.rows.capacity() * sizeof(Index) + (walls_.tangential_history.capacity() + walls_.rolling_history.capacity()) * sizeof(Vec3) +
      index_by_id_.capacity() * sizeof(Index) + bonds_.bytes();
}

}  // namespace flail

namespace flail {

void Simulation::reschedule_motion(const std::string& name, std::size_t k, double start, double stop) {
  auto mesh = std::find_if(meshes_.begin(), meshes_.end(), [&](const MeshWall& m) { return m.name == name; });
  if (mesh == meshes_.end()) throw InputError(fmt::format("reschedule_motion: no mesh '{}'", name));
  if (k >= mesh->motion.steps().size()) throw InputError(fmt::format("reschedule_motion: mesh '{}' has no motion step {}", name, k));
  if (mesh->motion.steps()[k].start < time_ || start < time_ || !(stop >= start))
    throw InputError(fmt::format("reschedule_motion: mesh '{}' step {}: only a step that has not begun can move, to start >= now", name, k));
  mesh->motion.reschedule(k, start, stop);
  MotionSpec& spec = scenario_.walls[mesh->wall].mesh.motion[k];
  spec.start = start;
  spec.stop = stop;
}

void Simulation::place_meshes(double t) {
  for (auto& m : meshes_) m.pose = m.motion.pose(t);
}

// Contacts of every particle with every mesh at the current positions and poses. Each
// thread takes a contiguous block of particles and collects its contacts in order; the
// blocks are then joined, so the list is in particle order whatever the thread count. The
// history of a contact is taken from the previous step's row of the same particle.
void Simulation::mesh_contacts() {
  if (meshes_.empty()) return;
  ParticleStore& p = particles_;
  const std::size_t n = p.size();
  const double dt = dt_;
  const double t_now = time_;
  const bool type_c = type_c_;
  const MeshContactList& old = mesh_contacts_;
  const bool have_old = old.row_offset.size() == n + 1;

  struct alignas(cache_line) Block {  // one per thread, each on its own cache lines
    MeshContactList part;  // rows of the block (row_offset relative to the block)
    std::size_t contacts = 0;
    double worst = 0.0;
    ParticleId worst_id = 0;
    std::size_t worst_mesh = 0;
  };
  if (!mesh_near_valid()) build_mesh_near();
  const MeshNearList& near = mesh_near_;
  // Lab-to-body transforms of this step, once per mesh rather than once per particle.
  std::vector<Eigen::Isometry3d> to_body(meshes_.size());
  for (std::size_t mi = 0; mi < meshes_.size(); ++mi) to_body[mi] = meshes_[mi].pose.inverse();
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
        const MeshWall& m = meshes_[mi];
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
              law_(pp, r, 1.0 / damping_inverse_mass(i, normal, pp.effective_youngs, r, c.overlap), normal, c.overlap, v_rel, dt, history);
          p.force[i] += res.force;
          p.torque[i] -= lever * normal.cross(res.tangential);
          if (pp.rolling_friction > 0.0) {
            if (!type_c) {
              p.rolling_resistance[i] += contact::standard_rolling_magnitude(pp.rolling_friction, res.normal_elastic, lever);
            } else {
              const double rolling_inertia = p.inertia(i) + p.mass(i) * r * r;
              p.torque[i] += contact::type_c_rolling_torque(pp.rolling_friction, res.normal_stiffness, res.normal_elastic, r, rolling_inertia,
                                                            scenario_.contact.rolling_damping_ratio, normal,
                                                            p.angular_velocity[i] - m.motion.angular_velocity(t_now), dt, rolling);
            }
          }
          b.part.mesh.push_back(static_cast<std::uint16_t>(mi));
          b.part.triangle.push_back(c.triangle);
          b.part.tangential_history.push_back(history);
          if (type_c) b.part.rolling_history.push_back(rolling);
          b.part.force.push_back(res.force);
          b.part.point.push_back(point);
          ++b.contacts;
          if (c.overlap / r > b.worst) {
            b.worst = c.overlap / r;
            b.worst_id = p.id[i];
            b.worst_mesh = mi;
          }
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
    if (b.worst > mesh_worst_) {
      mesh_worst_ = b.worst;
      mesh_worst_id_ = b.worst_id;
      mesh_worst_mesh_ = b.worst_mesh;
    }
  }
  mesh_contacts_ = std::move(joined);
  mesh_contact_count_ = contacts;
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

std::size_t Simulation::mesh_contacts_by_full_query() const {
  const ParticleStore& p = particles_;
  std::vector<std::uint32_t> candidates;
  std::vector<geometry::TriangleContact> found;
  std::size_t count = 0;
  for (std::size_t mi = 0; mi < meshes_.size(); ++mi) {
    const MeshWall& m = meshes_[mi];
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

bool Simulation::mesh_near_valid() {
  MeshNearList& near = mesh_near_;
  const std::size_t n = particles_.size();
  if (near.row_offset.size() != n + 1 || near.pose_at_build.size() != meshes_.size()) return false;
  const double skin = search_.settings().skin;
  double mesh_moved = 0.0;
  for (std::size_t mi = 0; mi < meshes_.size(); ++mi) {
    if (meshes_[mi].motion.moves())
      mesh_moved = std::max(mesh_moved, mesh_displacement_bound(meshes_[mi].box, near.pose_at_build[mi], meshes_[mi].pose));
  }
  if (near.particle_bound + mesh_moved <= skin) return true;
  // The bound (fastest speed times dt, summed) has passed: the true largest move decides.
  near.particle_bound = displacement_extent(particles_.position, near.position_at_build).largest;
  return near.particle_bound + mesh_moved <= skin;
}

// For each particle, the triangles within r + skin: the grid's candidates of the inflated
// sphere, kept when their closest point is within reach. Blocks of particles per thread,
// joined in order (the same list for any thread count).
void Simulation::build_mesh_near() {
  MeshNearList& near = mesh_near_;
  const ParticleStore& p = particles_;
  const std::size_t n = p.size();
  const double skin = search_.settings().skin;
  std::vector<Eigen::Isometry3d> to_body(meshes_.size());
  for (std::size_t mi = 0; mi < meshes_.size(); ++mi) to_body[mi] = meshes_[mi].pose.inverse();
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
      for (std::size_t mi = 0; mi < meshes_.size(); ++mi) {
        const MeshWall& m = meshes_[mi];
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
  near.pose_at_build.resize(meshes_.size());
  for (std::size_t mi = 0; mi < meshes_.size(); ++mi) near.pose_at_build[mi] = meshes_[mi].pose;
  near.particle_bound = 0.0;
  ++near.builds;
}

std::vector<MeshLoad> Simulation::mesh_loads() const {
  std::vector<MeshLoad> loads(meshes_.size());
  std::vector<Vec3> origin(meshes_.size(), Vec3::Zero()), axis(meshes_.size(), Vec3::Zero());
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    for (const auto& step : meshes_[m].motion.steps()) {
      if (step.kind == MotionSpec::Kind::rotation) {
        origin[m] = step.point;
        axis[m] = step.axis;
        break;
      }
    }
  }
  const MeshContactList& c = mesh_contacts_;
  for (std::size_t k = 0; k < c.mesh.size(); ++k) {
    const std::size_t m = c.mesh[k];
    const Vec3 on_part = -c.force[k];
    loads[m].force += on_part;
    loads[m].torque += (c.point[k] - origin[m]).cross(on_part);
  }
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    loads[m].axial_torque = loads[m].torque.dot(axis[m]);
    // Power delivered by the part to the particles: -(torque of the particles' load) . omega.
    loads[m].power = -loads[m].torque.dot(meshes_[m].motion.angular_velocity(time_));
    for (const auto& step : meshes_[m].motion.steps()) {
      if (step.kind == MotionSpec::Kind::translation && step.active(time_)) loads[m].power -= loads[m].force.dot(step.velocity);
    }
  }
  return loads;
}

namespace {
constexpr std::uint64_t state_magic = 0x32544e5054484346ULL;  // "FCHPTNT2"
// Version 1 (until the rebuild criterion's spread): one displacement bound, any particle's.
constexpr std::uint64_t state_magic_v1 = 0x31544e5054484346ULL;  // "FCHPTNT1"
}  // namespace

void Simulation::write_state(std::ostream& out) const {
  io::write_pod(out, state_magic);
  io::write_pod(out, static_cast<std::uint64_t>(particles_.size()));
  io::write_pod(out, dt_);
  io::write_pod(out, steps_);
  io::write_pod(out, time_);
  io::write_pod(out, static_cast<std::uint8_t>(forces_ready_));
  io::write_pod(out, static_cast<std::uint8_t>(half_step_));
  io::write_pod(out, spread_bound_);
  io::write_pod(out, wall_bound_);
  io::write_pod(out, reference_velocity_);
  // Factories before the store: a resumed run re-creates the inserted copies' bodies first.
  io::write_pod(out, static_cast<std::uint64_t>(factory_status_.size()));
  for (const auto& st : factory_status_) io::write_pod(out, st);
  io::write_pod(out, static_cast<std::uint64_t>(inserted_.size()));
  for (const auto& c : inserted_) {
    io::write_pod(out, c.factory);
    io::write_pod(out, c.copy);
    io::write_pod(out, c.time);
    io::write_pod(out, c.first_id);
    io::write_pod(out, c.position);
    io::write_pod(out, c.orientation);
    io::write_pod(out, c.first_body);
  }
  const_cast<ParticleStore&>(particles_).for_each_field([&](auto& field) { io::write_vector(out, field); });
  io::write_pod(out, static_cast<std::uint64_t>(particles_.owned));
  search_.write_state(out);
  io::write_vector(out, walls_.row_offset);
  io::write_vector(out, walls_.element);
  io::write_vector(out, walls_.tangential_history);
  io::write_vector(out, walls_.rolling_history);
  io::write_vector(out, index_by_id_);
  io::write_vector(out, mesh_contacts_.row_offset);
  io::write_vector(out, mesh_contacts_.mesh);
  io::write_vector(out, mesh_contacts_.triangle);
  io::write_vector(out, mesh_contacts_.tangential_history);
  io::write_vector(out, mesh_contacts_.rolling_history);
  io::write_vector(out, mesh_contacts_.force);
  io::write_vector(out, mesh_contacts_.point);
  io::write_pod(out, static_cast<std::uint64_t>(mesh_contact_count_));
  io::write_pod(out, static_cast<std::uint64_t>(bodies_.size()));
  for (const auto& b : bodies_) {
    io::write_pod(out, b.state.position);
    io::write_pod(out, b.state.velocity);
    io::write_pod(out, b.state.orientation.coeffs().eval());
    io::write_pod(out, b.state.angular_momentum);
  }
  if (member_damping_ == MemberDamping::shared) {
    // The stiffness the next pass will use: the bodies' sums of the last pass if the bodies
    // have not summed it yet (they do when they next advance; a resumed run reads it summed).
    std::vector<StiffnessTensor> next = body_stiffness_;
    if (stiffness_pending_) {
      next.assign(bodies_.size(), StiffnessTensor{});
      for (std::size_t k = 0; k < bodies_.size(); ++k)
        for (ParticleId id : bodies_[k].members) next[k].add(member_stiffness_[index_by_id_[id]]);
    }
    io::write_vector(out, next);
  }
  io::write_pod(out, stats_);
  // Bonds: pending flag, the intact bonds and their state, the break log.
  io::write_pod(out, static_cast<std::uint8_t>(bonds_pending_));
  io::write_vector(out, bonds_.id_a);
  io::write_vector(out, bonds_.id_b);
  io::write_vector(out, bonds_.type);
  io::write_vector(out, bonds_.parameters);
  for (const auto& st : bonds_.state) {
    io::write_pod(out, st.reference_length);
    io::write_pod(out, st.axis);
    io::write_pod(out, st.shear_force);
    io::write_pod(out, st.twisting_moment);
    io::write_pod(out, st.bending_moment);
  }
  io::write_vector(out, bond_breaks_);
  io::write_pod(out, state_magic);
}

void Simulation::read_state(std::istream& in) {
  std::uint64_t magic = 0, count = 0;
  io::read_pod(in, magic);
  if (magic != state_magic && magic != state_magic_v1) throw std::runtime_error("not a flail checkpoint");
  const std::uint64_t version_magic = magic;
  io::read_pod(in, count);
  double dt = 0.0;
  io::read_pod(in, dt);
  if (dt != dt_) {
    throw std::runtime_error(fmt::format("checkpoint was written at dt = {:.6g} s; the scenario has dt = {:.6g} s", dt, dt_));
  }
  if (!inserted_.empty() || particles_.size() != initial_count_) throw std::runtime_error("read_state needs a fresh simulation");
  io::read_pod(in, steps_);
  io::read_pod(in, time_);
  std::uint8_t flag = 0;
  io::read_pod(in, flag);
  forces_ready_ = flag != 0;
  io::read_pod(in, flag);
  half_step_ = flag != 0;
  io::read_pod(in, spread_bound_);
  // A version 1 bound is of every displacement: it bounds their spread (about 0) as well.
  wall_bound_ = spread_bound_;
  reference_velocity_.setZero();
  if (version_magic == state_magic) {
    io::read_pod(in, wall_bound_);
    io::read_pod(in, reference_velocity_);
  }
  std::uint64_t factory_count = 0, copy_count = 0;
  io::read_pod(in, factory_count);
  if (factory_count != factory_status_.size()) throw std::runtime_error("checkpoint holds another number of factories");
  for (auto& st : factory_status_) io::read_pod(in, st);
  io::read_pod(in, copy_count);
  std::size_t expected = initial_count_;
  for (std::uint64_t k = 0; k < copy_count; ++k) {
    InsertedCopy c;
    io::read_pod(in, c.factory);
    io::read_pod(in, c.copy);
    io::read_pod(in, c.time);
    io::read_pod(in, c.first_id);
    io::read_pod(in, c.position);
    io::read_pod(in, c.orientation);
    io::read_pod(in, c.first_body);
    if (c.factory >= factory_status_.size() || c.first_id != next_id_) throw std::runtime_error("checkpoint is damaged (factory copies)");
    Eigen::Quaterniond q;
    q.coeffs() = c.orientation;
    insert_copy(c.factory, c.copy, c.position, q, true);
    inserted_.back().time = c.time;
    expected += scenario_.factories[c.factory].resolved.spheres.size();
  }
  if (count != expected) {
    throw std::runtime_error(fmt::format("checkpoint holds {} particles; the scenario has {} at this point", count, expected));
  }
  particles_.for_each_field([&](auto& field) { io::read_vector(in, field); });
  std::uint64_t owned = 0;
  io::read_pod(in, owned);
  particles_.owned = owned;
  search_.read_state(in);
  near_valid_ = false;
  io::read_vector(in, walls_.row_offset);
  io::read_vector(in, walls_.element);
  walls_.index_rows();
  io::read_vector(in, walls_.tangential_history);
  io::read_vector(in, walls_.rolling_history);
  io::read_vector(in, index_by_id_);
  io::read_vector(in, mesh_contacts_.row_offset);
  io::read_vector(in, mesh_contacts_.mesh);
  io::read_vector(in, mesh_contacts_.triangle);
  io::read_vector(in, mesh_contacts_.tangential_history);
  io::read_vector(in, mesh_contacts_.rolling_history);
  io::read_vector(in, mesh_contacts_.force);
  io::read_vector(in, mesh_contacts_.point);
  std::uint64_t mesh_count = 0;
  io::read_pod(in, mesh_count);
  mesh_contact_count_ = mesh_count;
  std::uint64_t body_count = 0;
  io::read_pod(in, body_count);
  if (body_count != bodies_.size()) throw std::runtime_error("checkpoint holds another number of rigid bodies");
  for (auto& b : bodies_) {
    io::read_pod(in, b.state.position);
    io::read_pod(in, b.state.velocity);
    Eigen::Vector4d q;
    io::read_pod(in, q);
    b.state.orientation.coeffs() = q;
    io::read_pod(in, b.state.angular_momentum);
  }
  if (member_damping_ == MemberDamping::shared) {
    io::read_vector(in, body_stiffness_);
    if (body_stiffness_.size() != bodies_.size()) throw std::runtime_error("checkpoint is damaged (body stiffness)");
    member_stiffness_.assign(particles_.size(), StiffnessTensor{});
    stiffness_pending_ = false;
  }
  io::read_pod(in, stats_);
  io::read_pod(in, flag);
  bonds_pending_ = flag != 0;
  io::read_vector(in, bonds_.id_a);
  io::read_vector(in, bonds_.id_b);
  io::read_vector(in, bonds_.type);
  io::read_vector(in, bonds_.parameters);
  const std::size_t bond_count = bonds_.id_a.size();
  if (bonds_.id_b.size() != bond_count || bonds_.type.size() != bond_count || bonds_.parameters.size() != bond_count) {
    throw std::runtime_error("checkpoint is damaged (bond arrays)");
  }
  bonds_.rebuild_constants();
  bonds_.state.resize(bond_count);
  for (auto& st : bonds_.state) {
    io::read_pod(in, st.reference_length);
    io::read_pod(in, st.axis);
    io::read_pod(in, st.shear_force);
    io::read_pod(in, st.twisting_moment);
    io::read_pod(in, st.bending_moment);
  }
  io::read_vector(in, bond_breaks_);
  // Indices from the file are used to index the store: each in range (or the absent mark).
  constexpr Index absent = std::numeric_limits<Index>::max();
  if (owned > count) throw std::runtime_error("checkpoint is damaged (owned particles)");
  for (const Index i : index_by_id_) {
    if (i != absent && i >= count) throw std::runtime_error("checkpoint is damaged (particle index)");
  }
  for (std::size_t k = 0; k < bond_count; ++k) {
    if (bonds_.id_a[k] >= index_by_id_.size() || bonds_.id_b[k] >= index_by_id_.size() || bonds_.type[k] >= bond_types_.size() ||
        index_by_id_[bonds_.id_a[k]] == absent || index_by_id_[bonds_.id_b[k]] == absent) {
      throw std::runtime_error("checkpoint is damaged (bond ids)");
    }
  }
  bonds_.refresh(index_by_id_, particles_.size());
  place_meshes(time_);
  io::read_pod(in, magic);
  if (magic != version_magic) throw std::runtime_error("checkpoint is damaged (no end marker)");
  for (const auto& field_size : {particles_.position.size(), particles_.velocity.size(), particles_.radius.size()}) {
    if (field_size != count) throw std::runtime_error("checkpoint is damaged (field sizes)");
  }
}

}  // namespace flail
