#pragma once
// The plant template file (JSON, docs/plant.md §5) and the plant's VTK.
// Versions: 1 (bonded grains); 2 adds the top-level "grain_model" and a sphere's "body" label
// (rigid grains) and an optional top-level "glume_model" (rigid half glumes; bonded when
// absent). The writer writes version 1 whenever the plant has no body labels, so such
// files stay readable by older flail; the reader reads both.
#include <string>

#include "flail/plant/plant.hpp"

namespace flail::plant {

inline constexpr int template_format_version = 2;  // newest this flail reads and writes

std::string write_template_json(const PlantTemplate& t);
// `source` names the file in messages: "<source>: <field>: <what was expected>".
PlantTemplate read_template_json(const std::string& text, const std::string& source);
PlantTemplate read_template_file(const std::string& path);  // throws InputError

// VTK XML PolyData (ASCII): spheres as vertices (point data organ, instance, half, body, radius)
// and bonds as lines; cell data bond_type (index into t.bond_types; -1 for the vertices).
std::string plant_vtp(const PlantTemplate& t);

}  // namespace flail::plant
