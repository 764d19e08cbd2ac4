#pragma once
// The complete wheat plant (issue 5): stem, rachis (spike shaft), grains and half glumes as
// bonded spheres, built from the organ geometry of Table 1 of the reference study
// (../shared/reference/seed-paper.txt §2) at a chosen fidelity. See docs/plant.md.
//
// Frame of a plant template: the stem stands on the origin along +z, the rachis continues it
// (z from stem length to stem + rachis length); spikelets leave the rachis alternately to +y
// and -y. SI units throughout (mm and g only at the command line and in messages).
#include <cstdint>
#include <string>
#include <vector>

#include "flail/bond/bond_types.hpp"
#include "flail/core/types.hpp"
#include "flail/material/material.hpp"
#include "flail/plant/plant_spec.hpp"
#include "flail/sim/scenario.hpp"

namespace flail::plant {

enum class Organ : std::uint8_t { stem = 0, rachis = 1, grain = 2, glume = 3 };
inline constexpr int organ_count = 4;
const char* organ_name(Organ organ);
Organ organ_from_name(const std::string& name);  // throws InputError if unknown

enum class Fidelity { full, medium, coarse };
const char* fidelity_name(Fidelity f);
Fidelity fidelity_from_name(const std::string& name);  // throws InputError if unknown
int half_glume_spheres(Fidelity f);  // 280 | 120 | 60

// How a grain's spheres hold together: bonded (grain_internal parallel bonds between
// neighbours) or rigid (one rigid multi-sphere body per grain, no internal bonds; cheaper and
// with no internal bond to resolve, for coarse runs). Glume-grain bonds attach to the member
// spheres either way.
enum class GrainModel { bonded, rigid };
const char* grain_model_name(GrainModel m);
GrainModel grain_model_from_name(const std::string& name);  // throws InputError if unknown

// How a half glume's spheres hold together: bonded (glume_internal parallel bonds between
// neighbouring shell spheres, so the shell can flex and tear) or rigid (each half glume one
// rigid multi-sphere body, no glume_internal bonds; the seam, glume-grain and glume-rachis
// bonds attach to the member spheres either way). Rigid halves remove most of a plant's
// bonds and the light single shell spheres that limit the stable time step (docs/plant.md §3b).
enum class GlumeModel { bonded, rigid };
const char* glume_model_name(GlumeModel m);
GlumeModel glume_model_from_name(const std::string& name);  // throws InputError if unknown

// Every number the builder uses; defaults from Table 1 and docs/plant.md.
struct PlantParameters {
  Fidelity fidelity = Fidelity::full;
  // Stem: slender cylinder (Table 1).
  double stem_length = 0.200, stem_diameter = 0.005;
  int stem_spheres = 40;
  // Rachis (spike shaft): slender cylinder (Table 1).
  double rachis_length = 0.066, rachis_diameter = 0.003;
  int rachis_spheres = 33;
  // Grains: ellipsoid-like, length x width x height (Table 1), spheres along the long axis.
  int grain_count = 28;
  double grain_length = 6.8e-3, grain_width = 3.0e-3, grain_height = 2.3e-3;
  int grain_spheres = 8;
  GrainModel grain_model = GrainModel::bonded;
  GlumeModel glume_model = GlumeModel::bonded;
  double thousand_grain_mass = 48.5e-3;  // kg per 1000 grains (Zhengmai 1860, §2.1)
  double grain_density = 0.0;  // kg/m^3 of the ellipsoid; > 0 overrides the TGM
  // Glume: thin-walled elliptic shell (Table 1), split in its middle plane into two halves.
  double glume_length = 10e-3, glume_width = 4e-3, glume_height = 4e-3, glume_wall = 0.2e-3;
  int half_glume_spheres_override = 0;  // 0: from the fidelity
  // Physical (bulk) densities of the other organs, kg/m^3 of the organ's outline volume
  // (solid cylinder, shell wall). Placeholders to calibrate (physics.md §4 has none).
  double stem_density = 250.0, rachis_density = 500.0, glume_density = 400.0;
  // Spikelets: attachment points evenly along the rachis, s_k = L (k + 1/2) / n; sides
  // alternate +y / -y; every second spikelet on a side is turned by +/- side_spread about the
  // rachis so that neighbours on one side do not overlap; the glume axis leans away from
  // the rachis axis by spikelet_angle.
  double spikelet_angle = 40.0 * pi / 180.0;  // rad, from the rachis axis
  double side_spread = 35.0 * pi / 180.0;  // rad, about the rachis
  double clearance = 0.02e-3;  // m, smallest gap between unbonded spheres of different organs
  // Bond topology (docs/plant.md §3).
  double chain_bond_factor = 1.05;  // stem, rachis, grain: d < f (ri + rj)
  double shell_bond_factor = 1.35;  // half glume: d < f (ri + rj)
  int seam_stations = 8;  // half glume <-> half glume bonds per glume
};

struct PlantSphere {
  Organ organ = Organ::stem;
  int instance = 0;  // grain / glume: spikelet index 0..n-1; stem, rachis: 0
  int half = -1;  // glume: 0 (z' > 0 in the glume frame) or 1; other organs: -1
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
  std::string material;
  int body = -1;  // rigid body label (rigid grain: the spikelet index k; rigid half glume:
      // grain count + 2 k + half); -1: a free sphere
};

struct PlantBond {
  std::uint32_t a = 0, b = 0;  // sphere indices (= template ids), a < b
  std::string type;
};

// One row of the organ table.
struct OrganSummary {
  std::string organ;  // stem | rachis | grain | glume
  std::string material;
  int instances = 0;  // glume: half glumes
  std::size_t spheres = 0;
  double mass = 0.0;  // kg, all instances
  std::size_t bonds = 0;  // bonds inside the organ (its internal bond type)
};

struct ShellFillReport {
  int spheres = 0;  // per half glume
  double sphere_radius = 0.0;  // m
  double mid_surface_area = 0.0;  // m^2, half shell
  double nominal_coverage = 0.0;  // N pi r^2 / area
  double measured_coverage = 0.0;  // fraction of surface sample points within r of a centre
  double min_spacing_ratio = 0.0;  // smallest centre distance / (2 r) inside a half
};

struct PlantTemplate {
  int format_version = 1;
  std::string fidelity = "full";
  std::string grain_model = "bonded";  // bonded | rigid
  std::string glume_model = "bonded";  // bonded | rigid
  std::vector<Material> materials;
  std::vector<InteractionSpec> interactions;
  std::vector<bond::BondType> bond_types;
  std::vector<PlantSphere> spheres;  // index = template id
  std::vector<PlantBond> bonds;
  std::vector<OrganSummary> organs;
  ShellFillReport shell;  // how the half glumes were filled (builder only)
  std::size_t bond_count(const std::string& type) const;
};

// Default materials (stem, rachis, glume, grain, steel), interactions and bond types; the
// organ densities are replaced by the builder so that each organ keeps its mass.
std::vector<Material> default_materials();
std::vector<InteractionSpec> default_interactions();
std::vector<bond::BondType> default_bond_types();
// The bond type names, in table order.
const std::vector<std::string>& bond_type_names();

// Builds a plant; throws InputError on inconsistent parameters (e.g. overlapping spikelets).
PlantTemplate build_plant(const PlantParameters& p);

// Recomputes the organ table (masses from the materials' densities) from spheres and bonds.
std::vector<OrganSummary> summarise(const PlantTemplate& t);

// The organ table and the bond counts per type, for people.
std::string format_organ_table(const PlantTemplate& t);
std::string organs_csv(const PlantTemplate& t);

// Mass of the spheres (density of their material x sphere volume) of one organ, one
// instance (instance < 0: all) and one half (half < 0: both). Spheres with a body label count
// as the union of their body's spheres (as the solver's rigid bodies do: overlaps once).
double organ_mass(const PlantTemplate& t, Organ organ, int instance = -1, int half = -1);

}  // namespace flail::plant
