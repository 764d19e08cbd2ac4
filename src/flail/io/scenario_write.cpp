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
    e << YAML::BeginMap << YAML::Key << "plant" << YAML::Value << k.plant << YAML::Key << k.organ << YAML::Value << k.spikelet;
    if (k.organ == "glume") e << YAML::Key << "half" << YAML::Value << k.half;
    e << YAML::Key << "label" << YAML::Value << k.label << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
}

void emit_vec(YAML::Emitter& e, const Vec3& v) { e << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq; }

void emit_mesh(YAML::Emitter& e, const MeshSpec& g) {
  if (!g.stl.empty()) {
    e << YAML::Key << "stl" << YAML::Value << std::filesystem::absolute(g.stl).string() << YAML::Key << "stl_scale" << YAML::Value << g.stl_scale;
  } else {
    e << YAML::Key << "primitive" << YAML::Value << YAML::BeginMap << YAML::Key << "shape" << YAML::Value << g.primitive;
    if (g.primitive == "plate") {
      e << YAML::Key << "centre_m" << YAML::Value;
      emit_vec(e, g.centre);
      e << YAML::Key << "normal" << YAML::Value;
      emit_vec(e, g.normal);
      e << YAML::Key << "length_direction" << YAML::Value;
      emit_vec(e, g.length_direction);
      e << YAML::Key << "length_m" << YAML::Value << g.length << YAML::Key << "width_m" << YAML::Value << g.width;
    } else if (g.primitive == "box") {
      e << YAML::Key << "centre_m" << YAML::Value;
      emit_vec(e, g.centre);
      e << YAML::Key << "size_m" << YAML::Value;
      emit_vec(e, g.size);
      e << YAML::Key << "inward" << YAML::Value << g.inward;
    } else {
      e << YAML::Key << "base_m" << YAML::Value;
      emit_vec(e, g.base);
      e << YAML::Key << "axis" << YAML::Value;
      emit_vec(e, g.axis);
      e << YAML::Key << "segments" << YAML::Value << g.segments;
      if (g.primitive == "cone") {
        e << YAML::Key << "base_radius_m" << YAML::Value << g.radius << YAML::Key << "top_radius_m" << YAML::Value << g.top_radius << YAML::Key
          << "height_m" << YAML::Value << g.height;
      } else {
        e << YAML::Key << "radius_m" << YAML::Value << g.radius << YAML::Key << "length_m" << YAML::Value << g.length;
      }
      if (g.primitive != "drum") {
        e << YAML::Key << "closed" << YAML::Value << g.closed << YAML::Key << "inward" << YAML::Value << g.inward;
      } else {
        e << YAML::Key << "tooth_columns" << YAML::Value << g.tooth_columns << YAML::Key << "teeth_per_column" << YAML::Value << g.teeth_per_column
          << YAML::Key << "tooth_axial_spacing_m" << YAML::Value << g.tooth_axial_spacing << YAML::Key << "tooth_height_m" << YAML::Value
          << g.tooth_height << YAML::Key << "tooth_width_m" << YAML::Value << g.tooth_width << YAML::Key << "tooth_thickness_m" << YAML::Value
          << g.tooth_thickness << YAML::Key << "tooth_column_stagger_m" << YAML::Value << g.tooth_column_stagger;
      }
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "motion" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : g.motion) {
    e << YAML::BeginMap;
    if (m.kind == MotionSpec::Kind::rotation) {
      e << YAML::Key << "type" << YAML::Value << "rotation" << YAML::Key << "axis_point_m" << YAML::Value;
      emit_vec(e, m.point);
      e << YAML::Key << "axis" << YAML::Value;
      emit_vec(e, m.axis);
      e << YAML::Key << "angular_velocity_rad_s" << YAML::Value << m.angular_velocity;
    } else {
      e << YAML::Key << "type" << YAML::Value << "translation" << YAML::Key << "velocity_m_s" << YAML::Value;
      emit_vec(e, m.velocity);
    }
    e << YAML::Key << "start_s" << YAML::Value << m.start;
    if (std::isfinite(m.stop)) e << YAML::Key << "stop_s" << YAML::Value << m.stop;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "surface_velocity_m_s" << YAML::Value;
  emit_vec(e, g.surface_velocity);
}

}  // namespace

// walls: the listed ones (a threshing block's generated walls are written as the block).
void emit_walls(YAML::Emitter& e, const Scenario& s) {
  e << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : s.walls) {
    if (w.generated) continue;  // written as its `threshing` block
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << w.name << YAML::Key << "type" << YAML::Value << w.type << YAML::Key << "material"
      << YAML::Value << w.material;
    if (w.type == "mesh") {
      emit_mesh(e, w.mesh);
    } else if (w.type == "plane") {
      e << YAML::Key << "point_m" << YAML::Value;
      emit_vec(e, w.point);
      e << YAML::Key << "normal" << YAML::Value;
      emit_vec(e, w.normal);
    } else {
      e << YAML::Key << "min_m" << YAML::Value;
      emit_vec(e, w.lower);
      e << YAML::Key << "max_m" << YAML::Value;
      emit_vec(e, w.upper);
      e << YAML::Key << "mode" << YAML::Value << w.box_mode;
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
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << g.name << YAML::Key << "material" << YAML::Value << g.material << YAML::Key << "fill"
      << YAML::Value << g.fill;
    e << YAML::Key << "velocity_m_s" << YAML::Value;
    emit_vec(e, g.velocity);
    e << YAML::Key << "angular_velocity_rad_s" << YAML::Value;
    emit_vec(e, g.angular_velocity);
    if (g.fill == "list") {
      e << YAML::Key << "spheres" << YAML::Value << YAML::BeginSeq;
      for (const auto& sp : g.spheres) {
        e << YAML::BeginMap << YAML::Key << "position_m" << YAML::Value;
        emit_vec(e, sp.position);
        e << YAML::Key << "radius_m" << YAML::Value << sp.radius;
        e << YAML::Key << "velocity_m_s" << YAML::Value;
        emit_vec(e, sp.velocity);
        e << YAML::Key << "angular_velocity_rad_s" << YAML::Value;
        emit_vec(e, sp.angular_velocity);
        if (sp.body >= 0) e << YAML::Key << "body" << YAML::Value << sp.body;
        e << YAML::EndMap;
      }
      e << YAML::EndSeq;
    } else {
      e << YAML::Key << "radius" << YAML::Value << YAML::BeginMap << YAML::Key << "distribution" << YAML::Value << g.radius.kind;
      if (g.radius.kind == "fixed") {
        e << YAML::Key << "value_m" << YAML::Value << g.radius.value;
      } else if (g.radius.kind == "uniform") {
        e << YAML::Key << "min_m" << YAML::Value << g.radius.min << YAML::Key << "max_m" << YAML::Value << g.radius.max;
      } else {
        e << YAML::Key << "mean_m" << YAML::Value << g.radius.mean << YAML::Key << "std_m" << YAML::Value << g.radius.std_dev << YAML::Key << "min_m"
          << YAML::Value << g.radius.min << YAML::Key << "max_m" << YAML::Value << g.radius.max;
      }
      e << YAML::EndMap;
      e << YAML::Key << "region" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value << g.region.type;
      if (g.region.type == "box") {
        e << YAML::Key << "min_m" << YAML::Value;
        emit_vec(e, g.region.lower);
        e << YAML::Key << "max_m" << YAML::Value;
        emit_vec(e, g.region.upper);
      } else {
        e << YAML::Key << "base_m" << YAML::Value;
        emit_vec(e, g.region.base);
        e << YAML::Key << "axis" << YAML::Value << g.region.axis << YAML::Key << "radius_m" << YAML::Value << g.region.radius << YAML::Key
          << "height_m" << YAML::Value << g.region.height;
      }
      e << YAML::EndMap;
      e << YAML::Key << "count" << YAML::Value << g.count;
      if (g.fill == "lattice") {
        e << YAML::Key << "spacing_m" << YAML::Value << g.spacing << YAML::Key << "jitter" << YAML::Value << g.jitter;
      }
    }
    if (g.contact_radius > 0.0) e << YAML::Key << "contact_radius_m" << YAML::Value << g.contact_radius;
    if (g.contact_radius_scale > 0.0) e << YAML::Key << "contact_radius_scale" << YAML::Value << g.contact_radius_scale;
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
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << f.name << YAML::Key << "plant" << YAML::Value << YAML::BeginMap;
    emit_plant_source(e, s.factory_plants[k]);
    e << YAML::EndMap << YAML::Key << "part" << YAML::Value << f.part;
    if (f.count > 0) {
      e << YAML::Key << "count" << YAML::Value << f.count;
    } else {
      e << YAML::Key << "mass_rate_kg_s" << YAML::Value << f.mass_rate;
    }
    e << YAML::Key << "start_s" << YAML::Value << f.start << YAML::Key << "end_s" << YAML::Value << f.end;
    e << YAML::Key << "region" << YAML::Value << YAML::BeginMap << YAML::Key << "min_m" << YAML::Value;
    emit_vec(e, f.lower);
    e << YAML::Key << "max_m" << YAML::Value;
    emit_vec(e, f.upper);
    e << YAML::EndMap << YAML::Key << "velocity_m_s" << YAML::Value;
    emit_vec(e, f.velocity);
    e << YAML::Key << "orientation" << YAML::Value << f.orientation << YAML::Key << "direction" << YAML::Value;
    emit_vec(e, f.direction);
    e << YAML::Key << "cone_angle_deg" << YAML::Value << f.cone_angle_deg << YAML::Key << "spin" << YAML::Value << f.spin << YAML::Key << "seed"
      << YAML::Value << f.seed << YAML::Key << "attempts" << YAML::Value << f.attempts << YAML::EndMap;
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
  e << YAML::Key << "normal_model" << YAML::Value << std::string(contact::model_name(contact::normal_models, s.contact.normal_model));
  e << YAML::Key << "characteristic_velocity_m_s" << YAML::Value << s.contact.characteristic_velocity;
  e << YAML::Key << "rolling_model" << YAML::Value << std::string(contact::model_name(contact::rolling_models, s.contact.rolling_model));
  e << YAML::Key << "rolling_damping_ratio" << YAML::Value << s.contact.rolling_damping_ratio;
  e << YAML::Key << "member_damping" << YAML::Value << member_damping_name(s.contact.member_damping) << YAML::EndMap;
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
