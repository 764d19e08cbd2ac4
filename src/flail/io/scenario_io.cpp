#include "flail/io/scenario_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "flail/core/error.hpp"
#include "flail/io/default_scenario.hpp"
#include "flail/io/scenario_keys.hpp"
#include "flail/io/yaml_reader.hpp"
#include "flail/plant/plant.hpp"
#include "flail/plant/scenario_plant.hpp"
#include "flail/plant/template_io.hpp"
#include "flail/thresh/device.hpp"

namespace flail::io {

namespace {

SizeDistribution read_size(const YamlMap& m) {
  SizeDistribution d;
  d.kind = m.choice("distribution", "fixed", {"fixed", "uniform", "normal"});
  if (d.kind == "fixed") {
    read_keys(m, fixed_size_keys(), d);
  } else if (d.kind == "uniform") {
    read_keys(m, uniform_size_keys(), d);
    if (d.max < d.min) m.fail("max_m", fmt::format("must be >= min_m ({:g})", d.min));
  } else {
    read_keys(m, normal_size_keys(), d);
    d.min = m.number("min_m", std::max(1e-12, d.mean - 3.0 * d.std_dev), Range::positive());
    d.max = m.number("max_m", d.mean + 3.0 * d.std_dev, Range::positive());
    if (d.max < d.min) m.fail("max_m", fmt::format("must be >= min_m ({:g})", d.min));
    if (d.mean < d.min || d.mean > d.max) m.fail("mean_m", "must lie between min_m and max_m");
  }
  m.reject_unknown_keys();
  return d;
}

RegionSpec read_region(const YamlMap& m) {
  RegionSpec r;
  r.type = m.choice("type", "box", {"box", "cylinder"});
  if (r.type == "box") {
    read_keys(m, box_region_keys(), r);
    for (int a = 0; a < 3; ++a) {
      if (!(r.upper[a] > r.lower[a])) m.fail("max_m", "every component must be larger than min_m's");
    }
  } else {
    read_keys(m, cylinder_region_keys(), r);
  }
  m.reject_unknown_keys();
  return r;
}

ParticleGroupSpec read_group(const YamlMap& m, std::size_t index) {
  ParticleGroupSpec g;
  g.name = fmt::format("group{}", index);
  read_keys(m, group_keys(), g);
  if (g.fill == "list") {
    for (const auto& s : m.list_of_maps("spheres")) {
      SphereSpec sp;
      sp.velocity = g.velocity;
      sp.angular_velocity = g.angular_velocity;
      read_keys(s, sphere_keys(), sp);
      sp.body = s.has("body") ? static_cast<long>(s.integer("body", 0, 0, 1'000'000'000)) : -1;
      s.reject_unknown_keys();
      g.spheres.push_back(sp);
    }
    if (g.spheres.empty()) m.fail("spheres", "fill: list needs at least one sphere");
  } else {
    if (!m.has("radius")) m.fail("radius", "required key is missing; expected a size distribution, e.g. {distribution: fixed, value_m: 0.001}");
    g.radius = read_size(m.map("radius"));
    if (!m.has("region")) m.fail("region", "required key is missing; expected a box or cylinder region");
    g.region = read_region(m.map("region"));
    if (g.fill == "random") {
      read_keys(m, random_fill_keys(), g);
    } else {
      read_keys(m, lattice_keys(), g);
      if (g.spacing > 0.0 && g.spacing < 2.0 * g.radius.largest()) {
        m.fail(
            "spacing_m",
            fmt::format("{:g} m is smaller than the largest diameter ({:g} m); lattice spheres would overlap", g.spacing, 2.0 * g.radius.largest()));
      }
    }
  }
  // Contact radius for bond formation: absolute or a scale of each sphere's radius.
  double largest = g.radius.largest();
  for (const auto& sp : g.spheres) largest = std::max(largest, sp.radius);
  read_keys(m, bond_radius_keys(), g);
  if (m.has("contact_radius_m") && g.contact_radius < largest) {
    m.fail("contact_radius_m",
           fmt::format("{:g} m is smaller than the group's largest radius ({:g} m); the contact radius must be >= the physical radius",
                       g.contact_radius, largest));
  }
  m.reject_unknown_keys();
  return g;
}

// bond_types: the named parallel-bond types (docs/bonds.md §1.5).
std::vector<bond::BondType> read_bond_types(const YamlMap& root) {
  std::vector<bond::BondType> out;
  for (const auto& m : root.list_of_maps("bond_types")) {
    bond::BondType t;
    read_keys(m, bond_type_keys(), t);
    const std::string criterion = m.choice("break_criterion", "potyondy_cundall", {"potyondy_cundall", "edem_compatible"});
    t.break_criterion = criterion == "potyondy_cundall" ? bond::BreakCriterion::potyondy_cundall : bond::BreakCriterion::edem_compatible;
    m.reject_unknown_keys();
    for (const auto& other : out) {
      if (other.name == t.name) m.fail("name", fmt::format("bond type '{}' is defined twice", t.name));
    }
    try {
      bond::validate(t);
    } catch (const InputError& e) {
      m.fail_here(e.what());
    }
    out.push_back(t);
  }
  return out;
}

// bonds: formation time, the type of automatically formed bonds, the explicit list.
BondsSpec read_bonds(const YamlMap& root, const std::vector<bond::BondType>& types) {
  BondsSpec b;
  const YamlMap m = root.map("bonds");
  auto check_type = [&](const YamlMap& where, const std::string& key, const std::string& name) {
    for (const auto& t : types) {
      if (t.name == name) return;
    }
    std::vector<std::string> names;
    for (const auto& t : types) names.push_back(t.name);
    where.fail(key,
               fmt::format("unknown bond type '{}'; defined bond types: {}", name,
                           names.empty() ? std::string("none (add bond_types)") : fmt::format("{}", fmt::join(names, ", "))));
  };
  read_keys(m, bonds_keys(), b);
  b.type = m.text("type", "");
  if (!b.type.empty()) check_type(m, "type", b.type);
  for (const auto& e : m.list_of_maps("list")) {
    BondListEntry entry;
    const auto ids = e.list_of_integers("ids");
    if (ids.size() != 2) e.fail("ids", "expected a list of two particle ids, e.g. [0, 1]");
    if (ids[0] == ids[1]) e.fail("ids", fmt::format("a particle cannot be bonded to itself (id {})", ids[0]));
    entry.id_a = static_cast<ParticleId>(std::min(ids[0], ids[1]));
    entry.id_b = static_cast<ParticleId>(std::max(ids[0], ids[1]));
    entry.type = e.text("type");
    check_type(e, "type", entry.type);
    e.reject_unknown_keys();
    for (const auto& other : b.list) {
      if (other.id_a == entry.id_a && other.id_b == entry.id_b)
        e.fail("ids", fmt::format("particles {} and {} are bonded twice", entry.id_a, entry.id_b));
    }
    b.list.push_back(entry);
  }
  m.reject_unknown_keys();
  return b;
}

std::vector<MotionSpec> read_motion(const YamlMap& wall) {
  std::vector<MotionSpec> out;
  for (const auto& m : wall.list_of_maps("motion")) {
    MotionSpec spec;
    const std::string type = m.choice("type", "rotation", {"rotation", "translation", "tilt", "lift"});
    read_keys(m, motion_time_keys(), spec);
    if (spec.stop <= spec.start) m.fail("stop_s", "must be later than start_s");
    if (type == "rotation" || type == "tilt") {
      spec.kind = MotionSpec::Kind::rotation;
      if (type == "tilt") {
        read_keys(m, tilt_keys(), spec);
      } else {
        read_keys(m, rotation_keys(), spec);
        read_keys(m, rotation_rate_keys(), spec);
      }
      if (spec.axis.norm() < 1e-12) m.fail(type == "tilt" ? "edge_direction" : "axis", "must not be the zero vector");
      spec.axis.normalize();
    } else {
      spec.kind = MotionSpec::Kind::translation;
      if (type == "lift") {  // by hand: direction and speed make the velocity
        const Vec3 direction = m.vector3("direction", Vec3::UnitZ());
        if (direction.norm() < 1e-12) m.fail("direction", "must not be the zero vector");
        spec.velocity = direction.normalized() * m.number("speed_m_s", Range::open(-1e6, 1e6));
      } else {
        read_keys(m, translation_keys(), spec);
      }
    }
    m.reject_unknown_keys();
    out.push_back(spec);
  }
  return out;
}

MeshSpec read_mesh(const YamlMap& m) {
  MeshSpec g;
  if (m.has("stl")) {
    read_keys(m, stl_keys(), g);
  } else {
    const YamlMap p = m.map("primitive");
    if (!m.has("primitive")) m.fail("primitive", "a mesh wall needs `stl: FILE` or `primitive: {shape: plate|box|cylinder|cone|drum, ...}`");
    g = mesh_defaults(p.choice("shape", "plate", {"plate", "box", "cylinder", "cone", "drum"}));
    if (g.primitive == "plate") {
      read_keys(p, plate_keys(), g);
    } else if (g.primitive == "box") {
      read_keys(p, mesh_box_keys(), g);
    } else {
      read_keys(p, round_keys(), g);
      read_keys(p, g.primitive == "cone" ? cone_size_keys() : cylinder_size_keys(), g);
      read_keys(p, g.primitive == "drum" ? teeth_keys() : capped_keys(), g);
    }
    p.reject_unknown_keys();
  }
  g.motion = read_motion(m);
  read_keys(m, mesh_surface_keys(), g);
  return g;
}

// The template of each `plants` entry: read from its file or built.
std::vector<plant::PlantTemplate> load_plant_templates_of(const std::vector<PlantSpec>& specs) {
  std::vector<plant::PlantTemplate> out;
  for (const PlantSpec& spec : specs) {
    if (!spec.template_file.empty()) {
      out.push_back(plant::read_template_file(spec.template_file));
    } else {
      plant::PlantParameters parameters;
      parameters.fidelity = plant::fidelity_from_name(spec.fidelity);
      parameters.grain_model = plant::grain_model_from_name(spec.grain_model);
      parameters.glume_model = plant::glume_model_from_name(spec.glume_model);
      parameters.thousand_grain_mass = spec.thousand_grain_mass_g * 1e-3;
      out.push_back(plant::build_plant(parameters));
    }
  }
  return out;
}

std::vector<plant::PlantTemplate> load_plant_templates(const Scenario& s) { return load_plant_templates_of(s.plants); }

// A file named in the scenario: relative paths are relative to the scenario file's folder
// (a scenario read from a string, "<...>", leaves them as they are).
std::string relative_to_scenario(const std::string& path, const std::string& scenario_file) {
  if (path.empty() || !std::filesystem::path(path).is_relative() || scenario_file.find('<') == 0) return path;
  return (std::filesystem::path(scenario_file).parent_path() / path).string();
}

// The `plant` block of a plants or factories entry: a template file or a fidelity.
void read_plant_source(const YamlMap& m, const std::string& file, PlantSpec& p) {
  p.template_file = relative_to_scenario(m.text("template", ""), file);
  p.fidelity = m.choice("fidelity", "coarse", {"full", "medium", "coarse"});
  p.grain_model = m.choice("grain_model", "bonded", {"bonded", "rigid"});
  if (!p.template_file.empty() && m.has("grain_model"))
    m.fail("grain_model", "a template file has its own grain model; give it when building the template (flail plant build --grain-model)");
  p.glume_model = m.choice("glume_model", "bonded", {"bonded", "rigid"});
  if (!p.template_file.empty() && m.has("glume_model"))
    m.fail("glume_model", "a template file has its own glume model; give it when building the template (flail plant build --glume-model)");
  p.thousand_grain_mass_g = m.number("thousand_grain_mass_g", 48.5, Range::positive());
}

// factories: templates inserted during the run (docs/factory.md).
FactorySpec read_factory(const YamlMap& m, std::size_t index, const std::string& file, PlantSpec& plant) {
  FactorySpec f;
  f.name = fmt::format("factory{}", index);
  const YamlMap plant_block = m.map("plant");
  read_plant_source(plant_block, file, plant);
  plant_block.reject_unknown_keys();
  read_keys(m, factory_keys(), f);
  if (!(f.end > f.start)) m.fail("end_s", fmt::format("must be larger than start_s ({:g} s)", f.start));
  if (f.direction.norm() < 1e-12) m.fail("direction", "must not be the zero vector");
  const YamlMap region = m.map("region");
  if (!m.has("region")) m.fail("region", "required key is missing; expected {min_m: [x, y, z], max_m: [x, y, z]}");
  read_keys(region, factory_region_keys(), f);
  for (int a = 0; a < 3; ++a) {
    if (f.upper[a] < f.lower[a]) region.fail("max_m", "every component must be >= min_m's (equal: a plane patch or a line)");
  }
  region.reject_unknown_keys();
  m.reject_unknown_keys();
  return f;
}

// threshing: the device, its feed and the tracked particles (docs/threshing.md).
ThreshingSpec read_threshing(const YamlMap& root) {
  ThreshingSpec t;
  if (!root.has("threshing")) return t;
  const YamlMap m = root.map("threshing");
  t.enabled = true;
  read_keys(m, threshing_keys(), t);
  // The parts: their keys (scenario_keys.cpp), each with an optional CAD file instead.
  auto part = [&](const char* name, const KeyTable<ThreshingSpec>& keys, std::string* stl) {
    const YamlMap block = m.map(name);
    read_keys(block, keys, t);
    if (stl) *stl = relative_to_scenario(block.text("stl", ""), root.file());
    block.reject_unknown_keys();
  };
  part("drum", drum_keys(), &t.drum_stl);
  part("concave", concave_keys(), &t.concave_stl);
  part("cover", cover_keys(), &t.cover_stl);
  part("chute", chute_keys(), nullptr);
  part("receiver", receiver_keys(), nullptr);
  const YamlMap feed = m.map("feed");
  const YamlMap plant_block = feed.map("plant");
  read_plant_source(plant_block, root.file(), t.plant);
  plant_block.reject_unknown_keys();
  read_keys(feed, feed_keys(), t);
  feed.reject_unknown_keys();
  for (const auto& k : m.list_of_maps("track")) {
    ThreshingTrack tr;
    if (k.has("grain") == k.has("glume")) k.fail("grain", "give exactly one of grain: N (a grain) and glume: N (a half glume, with half: 0 or 1)");
    tr.organ = k.has("grain") ? "grain" : "glume";
    if (tr.organ == "glume") tr.half = 0;
    read_keys(k, tr.organ == "grain" ? tracked_grain_keys() : tracked_glume_keys(), tr);
    read_keys(k, track_keys(), tr);
    if (tr.plant >= t.plants)
      k.fail("plant", fmt::format("{} is out of range; expected a whole number in [0, {}] (the feed's plants)", tr.plant, t.plants - 1));
    if (!k.has("label"))
      tr.label = tr.organ == "grain" ? fmt::format("grain {} of plant {}", tr.spikelet, tr.plant)
                                     : fmt::format("glume {} half {} of plant {}", tr.spikelet, tr.half, tr.plant);
    k.reject_unknown_keys();
    t.track.push_back(tr);
  }
  m.reject_unknown_keys();
  return t;
}

// Plants become ordinary groups and bond-list entries, marked generated.
void expand_plants(Scenario& s, const std::vector<plant::PlantTemplate>& templates) {
  std::size_t k = 0;
  for (std::size_t e = 0; e < s.plants.size(); ++e) {
    const PlantSpec& spec = s.plants[e];
    const plant::PlantTemplate& tpl = templates[e];
    for (std::uint64_t c = 0; c < spec.count; ++c, ++k) {
      const std::size_t groups_before = s.groups.size(), bonds_before = s.bonds.list.size();
      Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
      placement.translation() = spec.origin + static_cast<double>(c) * spec.spacing;
      plant::add_plant_to_scenario(tpl, placement, s, fmt::format("plant{}_", k));
      for (std::size_t g = groups_before; g < s.groups.size(); ++g) {
        s.groups[g].generated = true;
        for (auto& sphere : s.groups[g].spheres) sphere.velocity = spec.velocity;
      }
      for (std::size_t b = bonds_before; b < s.bonds.list.size(); ++b) s.bonds.list[b].generated = true;
    }
  }
}

void read_time(const YamlMap& root, Scenario& s) {
  const YamlMap time = root.map("time");
  read_keys(time, time_keys(), static_cast<SimulationSpec&>(s));
  time.reject_unknown_keys();
}

void read_materials(const YamlMap& root, Scenario& s) {
  for (const auto& m : root.list_of_maps("materials")) {
    Material mat;  // a plant organ's may leave the density out (scenario_keys.cpp)
    read_keys(m, material_keys(), mat);
    m.reject_unknown_keys();
    for (const auto& other : s.materials) {
      if (other.name == mat.name) m.fail("name", fmt::format("material '{}' is defined twice", mat.name));
    }
    s.materials.push_back(mat);
  }
}

void read_plant_entries(const YamlMap& root, Scenario& s) {
  for (const auto& m : root.list_of_maps("plants")) {
    PlantSpec p;
    read_plant_source(m, root.file(), p);
    read_keys(m, plant_entry_keys(), p);
    m.reject_unknown_keys();
    s.plants.push_back(p);
  }
}

// The `factories` entries with their resolved templates, then the threshing block; returns
// the plant templates they insert (factories' in order, then the threshing feed's) and sets
// `threshing_feed`.
std::vector<plant::PlantTemplate> read_factories_and_threshing(const YamlMap& root, Scenario& s, InsertTemplate& threshing_feed) {
  std::vector<plant::PlantTemplate> factory_templates;
  std::size_t index = 0;
  for (const auto& m : root.list_of_maps("factories")) {
    PlantSpec plant;
    FactorySpec f = read_factory(m, index++, root.file(), plant);
    try {
      factory_templates.push_back(load_plant_templates_of({plant}).front());
      f.resolved = plant::make_insert_template(factory_templates.back(), f.part);
    } catch (const InputError& e) {
      m.fail("plant", e.what());
    }
    s.factories.push_back(std::move(f));
    s.factory_plants.push_back(plant);
  }
  s.threshing = read_threshing(root);
  if (s.threshing.enabled) {
    try {
      factory_templates.push_back(load_plant_templates_of({s.threshing.plant}).front());
      threshing_feed = plant::make_insert_template(factory_templates.back(), "plant");
    } catch (const InputError& e) {
      root.map("threshing").map("feed").fail("plant", e.what());
    }
  }
  return factory_templates;
}

// Plant organ materials: a listed one without a density takes the plant's; the plants'
// other materials are added (a material of the same name defined in the file wins).
void add_plant_materials(const YamlMap& root, Scenario& s, const std::vector<plant::PlantTemplate>& templates) {
  for (std::size_t k = 0; k < s.materials.size(); ++k) {
    Material& mat = s.materials[k];
    if (mat.density > 0.0) continue;
    for (const auto& t : templates) {
      for (const auto& tm : t.materials) {
        if (tm.name == mat.name) mat.density = tm.density;
      }
    }
    if (!(mat.density > 0.0)) {
      root.list_of_maps("materials")[k].fail(
          "density_kg_m3",
          "required key is missing; expected a value in (0, inf) (only the materials of plant organs take their density from the plant)");
    }
  }
  for (const auto& t : templates) {
    for (const auto& mat : t.materials) {
      bool known = false;
      for (const auto& have : s.materials) known = known || have.name == mat.name;
      if (!known) s.materials.push_back(mat);
    }
  }
  if (s.materials.empty()) root.fail("materials", "at least one material is required");
}

// Fails at `key` of `m` unless `name` is a material of the scenario.
void check_material(const Scenario& s, const YamlMap& m, const std::string& key, const std::string& name) {
  for (const auto& mat : s.materials) {
    if (mat.name == name) return;
  }
  std::vector<std::string> names;
  for (const auto& mat : s.materials) names.push_back(mat.name);
  m.fail(key, fmt::format("unknown material '{}'; defined materials: {}", name, fmt::join(names, ", ")));
}

void read_interactions(const YamlMap& root, Scenario& s) {
  for (const auto& m : root.list_of_maps("interactions")) {
    InteractionSpec it;
    const auto pair = m.list_of_text("materials");
    if (pair.size() != 2) m.fail("materials", "expected a list of two material names, e.g. [glass, steel]");
    it.material_a = pair[0];
    it.material_b = pair[1];
    check_material(s, m, "materials", it.material_a);
    check_material(s, m, "materials", it.material_b);
    read_keys(m, interaction_keys(), it.values);
    m.reject_unknown_keys();
    s.interactions.push_back(it);
  }
}

void read_walls(const YamlMap& root, Scenario& s) {
  std::size_t wall_index = 0;
  for (const auto& m : root.list_of_maps("walls")) {
    WallSpec w;
    w.name = fmt::format("wall{}", wall_index++);
    read_keys(m, wall_keys(), w);
    check_material(s, m, "material", w.material);
    if (w.type == "mesh") {
      w.mesh = read_mesh(m);
      w.mesh.stl = relative_to_scenario(w.mesh.stl, root.file());
    } else if (w.type == "plane") {
      read_keys(m, plane_wall_keys(), w);
      if (w.normal.norm() < 1e-12) m.fail("normal", "must not be the zero vector");
      w.normal.normalize();
    } else {
      read_keys(m, box_wall_keys(), w);
      for (int a = 0; a < 3; ++a) {
        if (!(w.upper[a] > w.lower[a])) m.fail("max_m", "every component must be larger than min_m's");
      }
    }
    m.reject_unknown_keys();
    s.walls.push_back(w);
  }
}

// Every pair of materials that can meet needs its interaction parameters: the groups' with
// each other and the walls, a factory's with everything (fails at `interactions`).
void check_interaction_pairs(const YamlMap& root, const Scenario& s) {
  auto has_pair = [&](const std::string& a, const std::string& b) {
    for (const auto& it : s.interactions) {
      if ((it.material_a == a && it.material_b == b) || (it.material_a == b && it.material_b == a)) return true;
    }
    return false;
  };
  // Factories' materials meet everything too.
  for (const auto& f : s.factories) {
    std::vector<std::string> used;
    for (const auto& sp : f.resolved.spheres) {
      if (std::find(used.begin(), used.end(), sp.material) == used.end()) used.push_back(sp.material);
    }
    std::vector<std::string> others = used;
    for (const auto& g : s.groups) others.push_back(g.material);
    for (const auto& o : s.factories) {
      for (const auto& sp : o.resolved.spheres) others.push_back(sp.material);
    }
    for (const auto& a : used) {
      for (const auto& b : others) {
        if (!has_pair(a, b))
          root.fail("interactions", fmt::format("missing the interaction of materials [{}, {}] (factory '{}' inserts '{}')", a, b, f.name, a));
      }
      for (const auto& w : s.walls) {
        if (!has_pair(a, w.material))
          root.fail("interactions",
                    fmt::format("missing the interaction of materials [{}, {}] (factory '{}' and wall '{}')", a, w.material, f.name, w.name));
      }
    }
  }
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    for (std::size_t j = i; j < s.groups.size(); ++j) {
      if (!has_pair(s.groups[i].material, s.groups[j].material)) {
        root.fail("interactions",
                  fmt::format("missing the interaction of materials [{}, {}] (particle groups '{}' and '{}' can touch)", s.groups[i].material,
                              s.groups[j].material, s.groups[i].name, s.groups[j].name));
      }
    }
    for (const auto& w : s.walls) {
      if (!has_pair(s.groups[i].material, w.material)) {
        root.fail("interactions",
                  fmt::format("missing the interaction of materials [{}, {}] (particle group '{}' and wall '{}')", s.groups[i].material, w.material,
                              s.groups[i].name, w.name));
      }
    }
  }
}

void read_output_and_divergence(const YamlMap& root, Scenario& s) {
  const YamlMap output = root.map("output");
  s.output_interval = output.number("interval_s", std::min(0.01, s.duration), Range::positive());
  s.probes = output.list_of_integers("probes");
  read_keys(output, output_keys(), static_cast<SimulationSpec&>(s));
  output.reject_unknown_keys();

  const YamlMap divergence = root.map("divergence");
  read_keys(divergence, divergence_keys(), static_cast<SimulationSpec&>(s));
  divergence.reject_unknown_keys();
}

// The blocks in the order their checks depend on: materials (and the plants' and factories'
// templates, which bring materials) before everything that names one; the threshing device
// and the plants expanded last.
Scenario read(const YamlMap& root) {
  Scenario s;
  s.source = root.file();
  s.name = root.text("name", "scenario");
  s.seed = root.integer("seed", 1, 0, UINT64_MAX >> 1);
  read_time(root, s);
  s.gravity = root.vector3("gravity_m_s2", Vec3(0.0, 0.0, -9.81));
  read_materials(root, s);
  read_plant_entries(root, s);
  std::vector<plant::PlantTemplate> templates;
  try {
    templates = load_plant_templates(s);
  } catch (const InputError& e) {
    root.fail("plants", e.what());
  }
  InsertTemplate threshing_feed;
  const std::vector<plant::PlantTemplate> factory_templates = read_factories_and_threshing(root, s, threshing_feed);
  for (const auto& t : factory_templates) templates.push_back(t);  // their materials too
  add_plant_materials(root, s, templates);
  read_interactions(root, s);
  s.contact = read_contact_block(root.map("contact"), ContactSpec{});
  const YamlMap neighbour = root.map("neighbour");
  read_keys(neighbour, neighbour_keys(), static_cast<SimulationSpec&>(s));
  neighbour.reject_unknown_keys();
  read_walls(root, s);
  std::size_t group_index = 0;
  for (const auto& m : root.list_of_maps("particles")) {
    ParticleGroupSpec g = read_group(m, group_index++);
    check_material(s, m, "material", g.material);
    s.groups.push_back(std::move(g));
  }
  if (s.threshing.enabled) {
    check_material(s, root.map("threshing"), "material", s.threshing.material);
    try {
      thresh::expand_threshing(s, s.threshing, threshing_feed, root.file());
    } catch (const InputError& e) {
      root.fail("threshing", e.what());
    }
  }
  s.bond_types = read_bond_types(root);
  s.bonds = read_bonds(root, s.bond_types);
  try {
    expand_plants(s, templates);
    for (const auto& t : factory_templates) plant::add_plant_definitions(t, s);
  } catch (const InputError& e) {
    root.fail("plants", e.what());
  }
  if (s.groups.empty() && s.factories.empty()) root.fail("particles", "at least one particle group (or plants or factories entry) is required");
  check_interaction_pairs(root, s);
  read_output_and_divergence(root, s);
  root.reject_unknown_keys();
  return s;
}

}  // namespace

ContactSpec read_contact_block(const YamlMap& m, const ContactSpec& defaults) {
  ContactSpec c = defaults;
  read_keys(m, contact_keys(), c);
  if (c.normal_model == contact::NormalModel::linear_spring && c.member_damping == MemberDamping::shared)
    m.fail("member_damping",
           "'shared' weighs a member's contacts by their Hertz stiffness; with normal_model linear_spring use contact_point or body");
  m.reject_unknown_keys();
  return c;
}

Scenario read_scenario_file(const std::string& path) { return read(load_yaml_file(path)); }

Scenario read_scenario_string(const std::string& text, const std::string& name) { return read(load_yaml_string(text, name)); }

std::string default_scenario_text() { return std::string(embedded::default_scenario); }

}  // namespace flail::io
