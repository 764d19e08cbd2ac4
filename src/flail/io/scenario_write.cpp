// The resolved scenario written back as YAML (scenario.resolved.yaml): every default filled
// in, read_scenario_* accepts it as it is (the reader is scenario_io.cpp).
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "flail/io/scenario_io.hpp"
#include "flail/io/scenario_keys.hpp"
#include "flail/thresh/device.hpp"

namespace flail::io {

namespace {

// The keys read_plant_source reads: a template file (absolute) or fidelity, grain and glume
// models and thousand-grain mass.
void emit_plant_source(YAML::Emitter& e, const PlantSpec& p) {
  if (!p.template_file.empty()) {
    e << YAML::Key << "template" << YAML::Value << std::filesystem::absolute(p.template_file).string();
  } else {
    e << YAML::Key << "fidelity" << YAML::Value << p.fidelity << YAML::Key << "grain_model" << YAML::Value << p.grain_model << YAML::Key
      << "glume_model" << YAML::Value << p.glume_model << YAML::Key << "thousand_grain_mass_g" << YAML::Value << p.thousand_grain_mass_g;
  }
}

void emit_threshing(YAML::Emitter& e, const ThreshingSpec& t) {
  // Each part's keys, then its CAD file (if any).
  auto part = [&](const char* name, const KeyTable<ThreshingSpec>& keys, const std::string* stl) {
    e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    emit_keys(e, keys, t);
    if (stl && !stl->empty()) e << YAML::Key << "stl" << YAML::Value << std::filesystem::absolute(*stl).string();
    e << YAML::EndMap;
  };
  e << YAML::Key << "threshing" << YAML::Value << YAML::BeginMap;
  emit_key(e, threshing_keys(), "material", t);
  part("drum", drum_keys(), &t.drum_stl);
  part("concave", concave_keys(), &t.concave_stl);
  part("cover", cover_keys(), &t.cover_stl);
  part("chute", chute_keys(), nullptr);
  part("receiver", receiver_keys(), nullptr);
  emit_key(e, threshing_keys(), "stl_scale", t);
  e << YAML::Key << "feed" << YAML::Value << YAML::BeginMap << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
  emit_plant_source(e, t.plant);
  e << YAML::EndMap;
  emit_keys(e, feed_keys(), t);
  e << YAML::EndMap;
  emit_key(e, threshing_keys(), "track_interval_s", t);
  emit_key(e, threshing_keys(), "stop_when_clear", t);
  e << YAML::Key << "track" << YAML::Value << YAML::BeginSeq;
  for (const auto& k : t.track) {
    e << YAML::BeginMap;
    emit_key(e, track_keys(), "plant", k);
    emit_keys(e, k.organ == "grain" ? tracked_grain_keys() : tracked_glume_keys(), k);
    emit_key(e, track_keys(), "label", k);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
}

void emit_vec(YAML::Emitter& e, const Vec3& v) { e << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq; }

void emit_mesh(YAML::Emitter& e, const MeshSpec& g) {
  if (!g.stl.empty()) {
    e << YAML::Key << "stl" << YAML::Value << std::filesystem::absolute(g.stl).string();
    emit_key(e, stl_keys(), "stl_scale", g);
  } else {
    e << YAML::Key << "primitive" << YAML::Value << YAML::BeginMap << YAML::Key << "shape" << YAML::Value << g.primitive;
    if (g.primitive == "plate") {
      emit_keys(e, plate_keys(), g);
    } else if (g.primitive == "box") {
      emit_keys(e, mesh_box_keys(), g);
    } else {
      emit_keys(e, round_keys(), g);
      emit_keys(e, g.primitive == "cone" ? cone_size_keys() : cylinder_size_keys(), g);
      emit_keys(e, g.primitive == "drum" ? teeth_keys() : capped_keys(), g);
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "motion" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : g.motion) {
    e << YAML::BeginMap;
    // A tilt is written as the rotation it is, a lift as its translation.
    if (m.kind == MotionSpec::Kind::rotation) {
      e << YAML::Key << "type" << YAML::Value << "rotation";
      emit_keys(e, rotation_keys(), m);
      emit_key(e, rotation_rate_keys(), "angular_velocity_rad_s", m);
    } else {
      e << YAML::Key << "type" << YAML::Value << "translation";
      emit_keys(e, translation_keys(), m);
    }
    emit_key(e, motion_time_keys(), "start_s", m);
    if (std::isfinite(m.stop)) emit_key(e, motion_time_keys(), "stop_s", m);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  emit_keys(e, mesh_surface_keys(), g);
}

}  // namespace

// walls: the listed ones (a threshing block's generated walls are written as the block).
void emit_walls(YAML::Emitter& e, const Scenario& s) {
  e << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : s.walls) {
    if (w.generated) continue;  // written as its `threshing` block
    e << YAML::BeginMap;
    emit_keys(e, wall_keys(), w);
    if (w.type == "mesh") {
      emit_mesh(e, w.mesh);
    } else {
      emit_keys(e, w.type == "plane" ? plane_wall_keys() : box_wall_keys(), w);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

// particles: the listed groups (a plants entry's groups are written as the entry).
void emit_groups(YAML::Emitter& e, const Scenario& s) {
  e << YAML::Key << "particles" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : s.groups) {
    if (g.generated) continue;  // written as its `plants` entry
    e << YAML::BeginMap;
    emit_keys(e, group_keys(), g);
    if (g.fill == "list") {
      e << YAML::Key << "spheres" << YAML::Value << YAML::BeginSeq;
      for (const auto& sp : g.spheres) {
        e << YAML::BeginMap;
        emit_keys(e, sphere_keys(), sp);
        if (sp.body >= 0) e << YAML::Key << "body" << YAML::Value << sp.body;
        e << YAML::EndMap;
      }
      e << YAML::EndSeq;
    } else {
      e << YAML::Key << "radius" << YAML::Value << YAML::BeginMap << YAML::Key << "distribution" << YAML::Value << g.radius.kind;
      if (g.radius.kind == "fixed") {
        emit_keys(e, fixed_size_keys(), g.radius);
      } else if (g.radius.kind == "uniform") {
        emit_keys(e, uniform_size_keys(), g.radius);
      } else {
        emit_keys(e, normal_size_keys(), g.radius);
        emit_keys(e, uniform_size_keys(), g.radius);  // the truncation bounds
      }
      e << YAML::EndMap;
      e << YAML::Key << "region" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value << g.region.type;
      emit_keys(e, g.region.type == "box" ? box_region_keys() : cylinder_region_keys(), g.region);
      e << YAML::EndMap;
      emit_keys(e, g.fill == "lattice" ? lattice_keys() : random_fill_keys(), g);
    }
    if (g.contact_radius > 0.0) emit_key(e, bond_radius_keys(), "contact_radius_m", g);  // the one given, if any
    if (g.contact_radius_scale > 0.0) emit_key(e, bond_radius_keys(), "contact_radius_scale", g);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

// bond_types and bonds (the listed bonds; those of plants entries are written as the entries).
void emit_bonds(YAML::Emitter& e, const Scenario& s) {
  if (!s.bond_types.empty()) {
    e << YAML::Key << "bond_types" << YAML::Value << YAML::BeginSeq;
    for (const auto& t : s.bond_types) {
      const auto& keys = bond_type_keys();
      e << YAML::BeginMap;
      for (const char* k :
           {"name", "normal_stiffness_per_area_n_m3", "shear_stiffness_per_area_n_m3", "critical_normal_stress_pa", "critical_shear_stress_pa"})
        emit_key(e, keys, k, t);
      emit_key(e, keys, t.bonded_disk_radius > 0.0 ? "bonded_disk_radius_m" : "bonded_disk_scale", t);  // the one given
      emit_key(e, keys, "damping_ratio", t);
      e << YAML::Key << "break_criterion" << YAML::Value
        << (t.break_criterion == bond::BreakCriterion::potyondy_cundall ? "potyondy_cundall" : "edem_compatible") << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  if (s.bonds.any() || s.bonds.formation_time != 0.0 || !s.bonds.breakable) {
    e << YAML::Key << "bonds" << YAML::Value << YAML::BeginMap;
    emit_key(e, bonds_keys(), "formation_time_s", s.bonds);
    if (!s.bonds.type.empty()) e << YAML::Key << "type" << YAML::Value << s.bonds.type;
    for (const char* k : {"time_step_fraction", "contact_while_bonded", "breakable"}) emit_key(e, bonds_keys(), k, s.bonds);
    e << YAML::Key << "list" << YAML::Value << YAML::BeginSeq;
    for (const auto& b : s.bonds.list) {
      if (b.generated) continue;
      e << YAML::BeginMap << YAML::Key << "ids" << YAML::Value << YAML::Flow << YAML::BeginSeq << b.id_a << b.id_b << YAML::EndSeq << YAML::Key
        << "type" << YAML::Value << b.type << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
}

// plants: the entries, not their expansion.
void emit_plants(YAML::Emitter& e, const Scenario& s) {
  e << YAML::Key << "plants" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : s.plants) {
    e << YAML::BeginMap;
    emit_plant_source(e, p);
    emit_keys(e, plant_entry_keys(), p);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

// factories: each with its plant source (a threshing block's feed is written as the block).
void emit_factories(YAML::Emitter& e, const Scenario& s) {
  e << YAML::Key << "factories" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < s.factories.size(); ++k) {
    const FactorySpec& f = s.factories[k];
    if (f.generated) continue;  // written as its `threshing` block
    if (k >= s.factory_plants.size())
      throw std::logic_error(
          fmt::format("write_scenario: factory '{}' has no plant source (Scenario::factory_plants holds {})", f.name, s.factory_plants.size()));
    const KeyTable<FactorySpec>& keys = factory_keys();
    e << YAML::BeginMap;
    emit_key(e, keys, "name", f);
    e << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
    emit_plant_source(e, s.factory_plants[k]);
    e << YAML::EndMap;
    for (const char* key : {"part", f.count > 0 ? "count" : "mass_rate_kg_s", "start_s", "end_s"}) emit_key(e, keys, key, f);
    e << YAML::Key << "region" << YAML::Value << YAML::BeginMap;
    emit_keys(e, factory_region_keys(), f);
    e << YAML::EndMap;
    for (const char* key : {"velocity_m_s", "orientation", "direction", "cone_angle_deg", "spin", "seed", "attempts"}) emit_key(e, keys, key, f);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

std::string write_scenario(const Scenario& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "seed" << YAML::Value << s.seed;
  const SimulationSpec& sim = s;
  e << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
  emit_keys(e, time_keys(), sim);
  e << YAML::EndMap;
  e << YAML::Key << "gravity_m_s2" << YAML::Value;
  emit_vec(e, s.gravity);
  e << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : s.materials) {
    e << YAML::BeginMap;
    emit_keys(e, material_keys(), m);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "interactions" << YAML::Value << YAML::BeginSeq;
  for (const auto& it : s.interactions) {
    e << YAML::BeginMap << YAML::Key << "materials" << YAML::Value << YAML::Flow << YAML::BeginSeq << it.material_a << it.material_b << YAML::EndSeq;
    emit_keys(e, interaction_keys(), it.values);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  emit_keys(e, contact_keys(), s.contact);
  e << YAML::EndMap;
  e << YAML::Key << "neighbour" << YAML::Value << YAML::BeginMap;
  emit_keys(e, neighbour_keys(), sim);
  e << YAML::EndMap;
  emit_walls(e, s);
  emit_groups(e, s);
  emit_bonds(e, s);
  emit_plants(e, s);
  emit_factories(e, s);
  if (s.threshing.enabled) emit_threshing(e, s.threshing);
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "interval_s" << YAML::Value << s.output_interval;
  emit_key(e, output_keys(), "vtk", sim);
  e << YAML::Key << "probes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto p : s.probes) e << p;
  e << YAML::EndSeq;
  emit_key(e, output_keys(), "progress_interval_s", sim);
  emit_key(e, output_keys(), "checkpoint_every", sim);
  e << YAML::EndMap;
  e << YAML::Key << "divergence" << YAML::Value << YAML::BeginMap;
  emit_keys(e, divergence_keys(), sim);
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace flail::io
