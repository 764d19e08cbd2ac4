#include "flail/plant/scenario_plant.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include "flail/create/fill.hpp"
#include "flail/particles/particle_store.hpp"

namespace flail::plant {

std::size_t scenario_particle_count(const Scenario& scenario) {
  bool all_lists = true;
  std::size_t n = 0;
  for (const auto& g : scenario.groups) {
    if (g.fill != "list") all_lists = false;
    n += g.spheres.size();
  }
  if (all_lists) return n;
  MaterialTable materials;
  for (const auto& m : scenario.materials) materials.add(m);
  ParticleStore store;
  Rng rng(scenario.seed);
  create_particles(scenario, materials, store, rng);
  return store.size();
}

void add_plant_to_scenario(const PlantTemplate& plant, const Eigen::Isometry3d& placement, Scenario& scenario,
                           const std::string& name_prefix) {
  // Materials: organ materials must agree with a same-named one; others (steel) may differ.
  for (const auto& m : plant.materials) {
    const auto it = std::find_if(scenario.materials.begin(), scenario.materials.end(), [&](const Material& x) { return x.name == m.name; });
    if (it == scenario.materials.end()) {
      scenario.materials.push_back(m);
      continue;
    }
    const bool organ_material = std::any_of(plant.spheres.begin(), plant.spheres.end(), [&](const PlantSphere& s) { return s.material == m.name; });
    if (organ_material && (it->density != m.density || it->poisson_ratio != m.poisson_ratio || it->shear_modulus != m.shear_modulus))
      throw InputError(fmt::format("plant: the scenario already has a material '{}' with other values (density {:g} kg/m^3, "
                                   "the plant's {:g}); rename one of them",
                                   m.name, it->density, m.density));
  }
  for (const auto& i : plant.interactions) {
    const bool known = std::any_of(scenario.interactions.begin(), scenario.interactions.end(), [&](const InteractionSpec& x) {
      return (x.material_a == i.material_a && x.material_b == i.material_b) || (x.material_a == i.material_b && x.material_b == i.material_a);
    });
    if (!known) scenario.interactions.push_back(i);
  }
  for (const auto& b : plant.bond_types) {
    const bool known = std::any_of(scenario.bond_types.begin(), scenario.bond_types.end(), [&](const bond::BondType& x) { return x.name == b.name; });
    if (!known) scenario.bond_types.push_back(b);
  }
  // Groups in organ order; the template id -> scenario id map follows the creation order.
  const std::size_t base = scenario_particle_count(scenario);
  std::vector<ParticleId> id_of(plant.spheres.size());
  std::size_t next = base;
  for (int o = 0; o < organ_count; ++o) {
    const auto organ = static_cast<Organ>(o);
    ParticleGroupSpec group;
    group.name = name_prefix + organ_name(organ);
    group.fill = "list";
    for (std::size_t i = 0; i < plant.spheres.size(); ++i) {
      const auto& s = plant.spheres[i];
      if (s.organ != organ) continue;
      if (group.material.empty()) group.material = s.material;
      if (s.material != group.material)
        throw InputError(fmt::format("plant: organ {} has spheres of two materials ({}, {})", organ_name(organ), group.material, s.material));
      SphereSpec sphere;
      sphere.position = placement * s.position;
      sphere.radius = s.radius;
      sphere.body = s.body;  // rigid grains: one body per grain (labels are per group)
      group.spheres.push_back(sphere);
      id_of[i] = static_cast<ParticleId>(next++);
    }
    if (group.spheres.empty()) continue;
    group.radius.kind = "fixed";
    group.radius.value = std::max_element(group.spheres.begin(), group.spheres.end(),
                                          [](const SphereSpec& a, const SphereSpec& b) { return a.radius < b.radius; })->radius;
    scenario.groups.push_back(std::move(group));
  }
  for (const auto& b : plant.bonds) scenario.bonds.list.push_back({id_of[b.a], id_of[b.b], b.type});
}

}  // namespace flail::plant
