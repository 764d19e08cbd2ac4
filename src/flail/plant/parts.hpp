#pragma once
// Specimens cut from a plant template for the calibration rigs (docs/calibration.md §2):
// the bench tests of the study (§3) use an intact glume with its grain (bounce, inclined
// plate) and half glumes after peeling the grain (accumulation).
#include <string>
#include <vector>

#include "flail/plant/plant.hpp"

namespace flail::plant {

enum class PartKind {
  glume_with_grain,  // the grain and both half glumes of one spikelet
  half_glume,  // one half glume
  grain,  // one grain
};
PartKind part_kind_from_name(const std::string& name);  // throws InputError if unknown
const char* part_kind_name(PartKind kind);

// A part in its own frame: the centroid of the sphere volumes at the origin, the principal
// axes of the sphere centres (largest spread first) along x, y, z, so a part lies
// "longitudinally" along x. Bonds: those of the template with both spheres in the part,
// re-indexed to `spheres`.
struct PlantPart {
  PartKind kind = PartKind::glume_with_grain;
  std::vector<PlantSphere> spheres;
  std::vector<PlantBond> bonds;
  std::vector<Material> materials;  // those the part's spheres use
  std::vector<InteractionSpec> interactions;  // the template's, between those materials
  std::vector<bond::BondType> bond_types;  // those the part's bonds use
};

// Cuts the part of spikelet `spikelet` (and half `half` for a half glume) out of a
// template; throws InputError when the template has no such spikelet or half.
PlantPart cut_part(const PlantTemplate& plant, PartKind kind, int spikelet = 0, int half = 0);

}  // namespace flail::plant
