// Built-in organs through the CAD path (half glume: open mesh + shell fill; grain: closed
// mesh + axis fill) and grains as rigid bodies: template, masses, and a short drop.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "flail/core/error.hpp"

#include "flail/geometry/mesh.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/plant/plant.hpp"
#include "flail/plant/scenario_plant.hpp"
#include "flail/plant/shell_fill.hpp"
#include "flail/plant/template_io.hpp"
#include "flail/sim/simulation.hpp"

using namespace flail;
using namespace flail::plant;
namespace fs = std::filesystem;

namespace {

const PlantTemplate& coarse(GrainModel model) {
  static std::map<GrainModel, PlantTemplate> cache;
  auto it = cache.find(model);
  if (it == cache.end()) {
    PlantParameters p;
    p.fidelity = Fidelity::coarse;
    p.grain_model = model;
    it = cache.emplace(model, build_plant(p)).first;
  }
  return it->second;
}

}  // namespace

TEST(CadOrgans, HalfGlumeMeshPathKeeps280SpheresInsideTheEnvelope) {
  const PlantParameters p;
  const HalfShell shell{(p.glume_length - p.glume_wall) / 2, (p.glume_width - p.glume_wall) / 2, (p.glume_height - p.glume_wall) / 2};
  // The mid-surface mesh is an open half ellipsoid with the analytic area (to faceting).
  const geometry::MeshReport mesh = geometry::describe(half_ellipsoid_mesh(shell.a, shell.b, shell.c));
  EXPECT_FALSE(mesh.watertight);
  EXPECT_EQ(mesh.boundary_edge_count, 2u * 128u);  // the split ellipse
  EXPECT_NEAR(mesh.surface_area, half_shell_area(shell), 2e-3 * half_shell_area(shell));
  for (const int n : {280, 120, 60}) {
    const HalfShellFill fill = fill_half_shell(shell, n);
    ASSERT_EQ(fill.centres.size(), static_cast<std::size_t>(n));
    const double r = fill.radius;
    // Envelope: the glume's outer box grown by the sphere's excess over the wall, r - wall/2;
    // centres on the mid-surface; no sphere crosses the split plane z = 0.
    const double excess = r - p.glume_wall / 2;
    for (const Vec3& c : fill.centres) {
      EXPECT_NEAR(c.x() * c.x() / (shell.a * shell.a) + c.y() * c.y() / (shell.b * shell.b) + c.z() * c.z() / (shell.c * shell.c), 1.0, 1e-12);
      EXPECT_GE(c.z(), r);
      EXPECT_LE(std::abs(c.x()) + r, p.glume_length / 2 + excess + 1e-12);
      EXPECT_LE(std::abs(c.y()) + r, p.glume_width / 2 + excess + 1e-12);
      EXPECT_LE(c.z() + r, p.glume_height / 2 + excess + 1e-12);
    }
    // docs/plant.md §1: measured coverage 87 to 88 %, closest pair 0.80 to 0.83 x 2r.
    EXPECT_GT(fill.measured_coverage, 0.85) << n;
    EXPECT_GT(fill.min_spacing_ratio, 0.75) << n;
  }
}

TEST(CadOrgans, GrainMeshPathKeepsTable1Length) {
  const GrainFill g = fill_grain(6.8e-3, 3.0e-3, 2.3e-3, 8);
  ASSERT_EQ(g.centres.size(), 8u);
  EXPECT_NEAR(g.centres.back().x() + g.radii.back() - (g.centres.front().x() - g.radii.front()), 6.8e-3, 1e-12);
  const double s = std::sqrt(3.0e-3 * 2.3e-3) / 2;  // round section of the same area
  for (std::size_t k = 0; k < 8; ++k) {
    const double x = g.centres[k].x();
    EXPECT_NEAR(g.radii[k], s * std::sqrt(1 - x * x / (3.4e-3 * 3.4e-3)), 2e-3 * s) << k;
    EXPECT_NEAR(g.centres[k].y(), 0.0, 1e-12);
    EXPECT_NEAR(g.centres[k].z(), 0.0, 1e-12);
  }
}

TEST(RigidGrains, OneBodyPerGrainNoInternalBondsSameMasses) {
  const PlantTemplate& bonded = coarse(GrainModel::bonded);
  const PlantTemplate& rigid = coarse(GrainModel::rigid);
  EXPECT_EQ(rigid.grain_model, "rigid");
  ASSERT_EQ(rigid.spheres.size(), bonded.spheres.size());
  std::set<int> labels;
  for (const auto& s : rigid.spheres) {
    if (s.organ == Organ::grain) {
      EXPECT_EQ(s.body, s.instance);
      labels.insert(s.body);
    } else {
      EXPECT_EQ(s.body, -1);
    }
  }
  EXPECT_EQ(labels.size(), 28u);
  EXPECT_EQ(rigid.bond_count("grain_internal"), 0u);
  EXPECT_EQ(bonded.bond_count("grain_internal"), 28u * 18u);
  for (const char* type : {"stem", "rachis", "stem_rachis", "glume_rachis", "half_glume_half_glume", "glume_grain", "glume_internal"})
    EXPECT_EQ(rigid.bond_count(type), bonded.bond_count(type)) << type;
  // The grain keeps its mass as a rigid body: density x union volume (overlaps once).
  for (int k = 0; k < 28; k += 9) EXPECT_NEAR(organ_mass(rigid, Organ::grain, k), 48.5e-6, 1e-9 * 48.5e-6) << k;
  for (const Organ o : {Organ::stem, Organ::rachis, Organ::glume}) EXPECT_EQ(organ_mass(rigid, o), organ_mass(bonded, o));
  // Factory templates keep the body labels (one rigid body per grain) and the union mass.
  const InsertTemplate part = make_insert_template(rigid, "glume_with_grain");
  std::size_t members = 0;
  for (const auto& s : part.spheres) members += s.body >= 0 ? 1u : 0u;
  EXPECT_EQ(members, 8u);
  EXPECT_NEAR(part.mass, organ_mass(rigid, Organ::grain, 0) + organ_mass(rigid, Organ::glume, 0), 1e-12);
  for (const auto& s : make_insert_template(bonded, "glume_with_grain").spheres) EXPECT_LT(s.body, 0);
}

TEST(RigidGrains, TemplateVersion2KeepsBodyLabels) {
  const std::string text = write_template_json(coarse(GrainModel::rigid));
  EXPECT_NE(text.find("\"format_version\": 2"), std::string::npos);
  EXPECT_NE(text.find("\"grain_model\": \"rigid\""), std::string::npos);
  const PlantTemplate back = read_template_json(text, "rigid.json");
  for (std::size_t i = 0; i < back.spheres.size(); ++i) EXPECT_EQ(back.spheres[i].body, coarse(GrainModel::rigid).spheres[i].body);
  EXPECT_EQ(write_template_json(back), text);
  EXPECT_NE(plant_vtp(back).find("Name=\"body\""), std::string::npos);  // colour by body in ParaView
  // Bonded plants stay version 1 (readable by older flail).
  EXPECT_NE(write_template_json(coarse(GrainModel::bonded)).find("\"format_version\": 1"), std::string::npos);
  // Body labels in a version 1 file, or a body spanning two organs, are refused.
  nlohmann::json j = nlohmann::json::parse(text);
  j["format_version"] = 1;
  EXPECT_THROW(read_template_json(j.dump(), "v1.json"), InputError);
  j = nlohmann::json::parse(text);
  j["spheres"][0]["body"] = 3;  // a stem sphere joining grain 3's body
  try {
    read_template_json(j.dump(), "mixed.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mixed.json: spheres["), std::string::npos) << e.what();
  }
}

// A rigid-grain plant from a template file in a scenario: 28 rigid bodies, glume-grain bonds on
// member spheres; standing on its stem 20 um above a plate at 0.5 m/s, it lands, nothing breaks, every grain stays rigid, and the run is
// bitwise identical on 1 and 2 threads.
TEST(RigidGrains, PlantFromTemplateDropsOntoPlate) {
  const fs::path dir = fs::path(::testing::TempDir()) / "flail_rigid_grains";
  fs::create_directories(dir);
  { std::ofstream(dir / "plant.json") << write_template_json(coarse(GrainModel::rigid)); }
  const std::string yaml = R"(name: rigid-grain-drop
walls:
  - {type: plane, material: steel, point_m: [0, 0, -0.00002]}
plants:
  - {template: plant.json, count: 1, velocity_m_s: [0, 0, -0.5]}
)";
  { std::ofstream(dir / "drop.yaml") << yaml; }
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(io::read_scenario_file((dir / "drop.yaml").string()));
    sim.initialise();
    EXPECT_EQ(sim.rigid_bodies().size(), 28u);
    const std::size_t formed = sim.bonds().size();
    EXPECT_EQ(formed, coarse(GrainModel::rigid).bonds.size());
    const auto& grain = sim.rigid_bodies()[5];
    // The solver integrates the union in the body's own axes: the mass agrees to ~1e-4.
    EXPECT_NEAR(grain.mass, 48.5e-6, 2e-4 * 48.5e-6);
    auto distances = [&] {
      std::vector<double> d;
      for (std::size_t a = 0; a < grain.members.size(); ++a)
        for (std::size_t b = a + 1; b < grain.members.size(); ++b)
          d.push_back((sim.particles().position[sim.index_of(grain.members[a])] - sim.particles().position[sim.index_of(grain.members[b])]).norm());
      return d;
    };
    const std::vector<double> before = distances();
    const double z0 = grain.state.position.z();
    std::size_t wall_contacts = 0;  // the stem's foot lands after ~30 steps
    for (int chunk = 0; chunk < 6; ++chunk) {
      sim.run_steps(50);
      wall_contacts = std::max(wall_contacts, sim.statistics().wall_contacts);
    }
    EXPECT_GT(wall_contacts, 0u);
    EXPECT_EQ(sim.bonds().size(), formed);  // nothing breaks
    const std::vector<double> after = distances();
    for (std::size_t k = 0; k < before.size(); ++k) EXPECT_NEAR(after[k], before[k], 1e-12 * before[k]);
    EXPECT_LT(sim.rigid_bodies()[5].state.position.z(), z0);  // it fell
    std::vector<double> state;
    for (ParticleId id = 0; id < sim.particles().size(); ++id) {
      const Vec3& x = sim.particles().position[sim.index_of(id)];
      state.insert(state.end(), x.data(), x.data() + 3);
    }
    return state;
  };
  const auto one = run(1);
  const auto two = run(2);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
}

TEST(RigidGlumes, OneBodyPerHalfGlumeNoInternalBondsSameMasses) {
  PlantParameters p;
  p.fidelity = Fidelity::coarse;
  p.grain_model = GrainModel::rigid;
  p.glume_model = GlumeModel::rigid;
  const PlantTemplate rigid = build_plant(p);
  const PlantTemplate& bonded = coarse(GrainModel::rigid);  // rigid grains, bonded glumes
  EXPECT_EQ(rigid.glume_model, "rigid");
  EXPECT_EQ(bonded.glume_model, "bonded");
  ASSERT_EQ(rigid.spheres.size(), bonded.spheres.size());
  // Labels: grain k -> k, half h of glume k -> 28 + 2k + h; one label per organ instance.
  std::map<int, std::set<std::pair<int, int>>> owner;  // label -> (instance, half) of its spheres
  std::map<int, std::size_t> members;
  for (const auto& s : rigid.spheres) {
    if (s.organ == Organ::glume) {
      EXPECT_EQ(s.body, 28 + 2 * s.instance + s.half);
    } else if (s.organ == Organ::grain) {
      EXPECT_EQ(s.body, s.instance);
    } else {
      EXPECT_EQ(s.body, -1);
    }
    if (s.body >= 0) {
      owner[s.body].insert({s.instance, s.half});
      ++members[s.body];
    }
  }
  EXPECT_EQ(owner.size(), 28u * 3u);
  for (const auto& [label, who] : owner) EXPECT_EQ(who.size(), 1u) << label;
  EXPECT_EQ(members.at(28), 60u);  // a coarse half glume: 60 spheres
  // No glume_internal bonds; every other bond of the plant stays, on the same spheres.
  EXPECT_EQ(rigid.bond_count("glume_internal"), 0u);
  EXPECT_GT(bonded.bond_count("glume_internal"), 8000u);
  for (const char* type : {"stem", "rachis", "stem_rachis", "glume_rachis", "half_glume_half_glume", "glume_grain"})
    EXPECT_EQ(rigid.bond_count(type), bonded.bond_count(type)) << type;
  // A rigid half keeps the half glume's mass: density x union volume of its spheres.
  const double half = organ_mass(bonded, Organ::glume, 0, 0);
  for (int k = 0; k < 28; k += 9)
    for (int h = 0; h < 2; ++h) EXPECT_NEAR(organ_mass(rigid, Organ::glume, k, h), half, 1e-9 * half) << k << " " << h;
  for (const Organ o : {Organ::stem, Organ::rachis}) EXPECT_EQ(organ_mass(rigid, o), organ_mass(bonded, o));
  // The template file keeps the model and the labels; older files read as bonded.
  const std::string text = write_template_json(rigid);
  EXPECT_NE(text.find("\"glume_model\": \"rigid\""), std::string::npos);
  const PlantTemplate back = read_template_json(text, "rigid-glumes.json");
  EXPECT_EQ(back.glume_model, "rigid");
  for (std::size_t i = 0; i < back.spheres.size(); i += 97) EXPECT_EQ(back.spheres[i].body, rigid.spheres[i].body);
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("glume_model");
  EXPECT_EQ(read_template_json(j.dump(), "old.json").glume_model, "bonded");
  j["glume_model"] = "soft";
  try {
    read_template_json(j.dump(), "bad.json");
    ADD_FAILURE() << "an unknown glume model was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("glume_model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(glume_model_from_name("soft"), InputError);
}
