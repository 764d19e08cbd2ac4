#pragma once
// The scenario blocks whose keys are plain values, declared once (key_table.hpp): `time`,
// `neighbour`, `output` (less interval_s and probes), `divergence`, `bonds`, `contact`, the
// entries of `materials`, `interactions`, `bond_types`, `walls` (their meshes' primitives
// too), `particles` (fills, size distributions, regions, listed spheres) and `factories`, and
// the `threshing` device (its top level, drum, concave, cover, chute, receiver and feed; the
// STL files, the feed's plant and the tracked particles are read beside them). Read by hand,
// by hand: a lift motion's direction and speed (they make its velocity). scenario_io.cpp reads them,
// scenario_write.cpp writes them, `flail scenario keys` lists them, and a test checks that
// README.md and docs/threshing.md give every default as the struct's.
#include <stdexcept>
#include <string>
#include <vector>

#include "flail/io/key_table.hpp"
#include "flail/plant/plant_spec.hpp"
#include "flail/sim/scenario.hpp"
#include "flail/thresh/threshing_spec.hpp"

namespace flail::io {

const KeyTable<SimulationSpec>& time_keys();
const KeyTable<SimulationSpec>& neighbour_keys();
const KeyTable<SimulationSpec>& output_keys();  // vtk, progress_interval_s, checkpoint_every
const KeyTable<SimulationSpec>& divergence_keys();
const KeyTable<BondsSpec>& bonds_keys();  // less type and list

// The scalar keys of a list's entries.
const KeyTable<Material>& material_keys();
const KeyTable<Interaction>& interaction_keys();  // less materials
const KeyTable<bond::BondType>& bond_type_keys();  // less break_criterion
const KeyTable<PlantSpec>& plant_entry_keys();  // a `plants` entry, less its plant source

const KeyTable<ThreshingSpec>& threshing_keys();  // material, stl_scale, track_interval_s, stop_when_clear
const KeyTable<ThreshingSpec>& drum_keys();
const KeyTable<ThreshingSpec>& concave_keys();
const KeyTable<ThreshingSpec>& cover_keys();
const KeyTable<ThreshingSpec>& chute_keys();
const KeyTable<ThreshingSpec>& receiver_keys();
const KeyTable<ThreshingSpec>& feed_keys();  // less the plant
// A `track` entry: the plant and label, then grain: N, or glume: N with its half.
const KeyTable<ThreshingTrack>& track_keys();  // plant (below the feed's plants), label
const KeyTable<ThreshingTrack>& tracked_grain_keys();
const KeyTable<ThreshingTrack>& tracked_glume_keys();

const KeyTable<ContactSpec>& contact_keys();

// walls: every entry's keys, then its type's (a mesh: stl_keys or the primitive's tables).
const KeyTable<WallSpec>& wall_keys();
const KeyTable<WallSpec>& plane_wall_keys();
const KeyTable<WallSpec>& box_wall_keys();
const KeyTable<MeshSpec>& stl_keys();
const KeyTable<MeshSpec>& mesh_surface_keys();  // surface_velocity_m_s (motion is read beside)
const KeyTable<MeshSpec>& plate_keys();
const KeyTable<MeshSpec>& mesh_box_keys();
const KeyTable<MeshSpec>& round_keys();  // cylinder, cone, drum: base_m, axis, segments
const KeyTable<MeshSpec>& cylinder_size_keys();  // cylinder, drum
const KeyTable<MeshSpec>& cone_size_keys();
const KeyTable<MeshSpec>& capped_keys();  // cylinder, cone: closed, inward
const KeyTable<MeshSpec>& teeth_keys();  // drum
// A mesh's `motion` entries: every entry's times, then its type's keys (a lift's direction and
// speed, which make its velocity, are read beside them).
const KeyTable<MotionSpec>& motion_time_keys();  // start_s, stop_s
const KeyTable<MotionSpec>& rotation_keys();  // axis_point_m, axis
const KeyTable<MotionSpec>& rotation_rate_keys();  // speed_rpm or angular_velocity_rad_s
const KeyTable<MotionSpec>& tilt_keys();  // edge_point_m, edge_direction, rate_deg_s
const KeyTable<MotionSpec>& translation_keys();  // velocity_m_s
// A drum primitive's axis and facet count default to x and 96 (a cylinder's: z and 32).
MeshSpec mesh_defaults(const std::string& shape);

// particles: every group's keys, then its fill's (the size distribution's and region's by type).
const KeyTable<ParticleGroupSpec>& group_keys();
const KeyTable<ParticleGroupSpec>& lattice_keys();  // count (0: fill the region), spacing_m, jitter
const KeyTable<ParticleGroupSpec>& random_fill_keys();  // count (required)
const KeyTable<ParticleGroupSpec>& bond_radius_keys();  // contact_radius_m, contact_radius_scale (at most one)
const KeyTable<SphereSpec>& sphere_keys();  // a `fill: list` sphere, less body
const KeyTable<SizeDistribution>& fixed_size_keys();
const KeyTable<SizeDistribution>& uniform_size_keys();
const KeyTable<SizeDistribution>& normal_size_keys();  // mean_m, std_m (min_m, max_m default to mean -+ 3 std)
const KeyTable<RegionSpec>& box_region_keys();
const KeyTable<RegionSpec>& cylinder_region_keys();

// factories: an entry's keys (less its plant source) and its region's.
const KeyTable<FactorySpec>& factory_keys();
const KeyTable<FactorySpec>& factory_region_keys();

// Writes the one row of `keys` named `name` (the writer keeps the resolved file's key order).
template <class S>
void emit_key(YAML::Emitter& e, const KeyTable<S>& keys, const char* name, const S& s) {
  for (const Key<S>& k : keys)
    if (std::string(k.name) == name) return emit_keys(e, KeyTable<S>{k}, s);
  throw std::logic_error(fmt::format("emit_key: no key '{}' in its table", name));
}

// Every row of the tables above, with its dotted path and default, in reading order.
std::vector<KeyInfo> scenario_keys();

}  // namespace flail::io
