#pragma once
// The scenario blocks whose keys are plain values, declared once (key_table.hpp): `time`,
// `neighbour`, `output` (less interval_s and probes), `divergence`, `bonds`, the entries of
// `materials`, `interactions` and `bond_types`, and the `threshing`
// device (its top level, drum, concave, cover, chute, receiver and feed; the STL files, the
// feed's plant and the tracked particles are read beside them). scenario_io.cpp reads them,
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
