#pragma once
// Factories (docs/factory.md): when copies of a template are due and where they go. Pure
// functions of the factory, the copy number and the particles already there, so a run that
// resumes from a checkpoint places the same copies at the same poses.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "flail/core/rng.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/sim/scenario.hpp"

namespace flail {

// Due times of a factory's copies, ascending: `count` copies at start + k (end - start) /
// count, or one copy every template mass / mass_rate from start while < end.
std::vector<double> factory_times(const FactorySpec& factory);

// The seed of one copy's placement draws (independent of the thread count and of other copies).
std::uint64_t factory_copy_seed(std::uint64_t factory_seed, std::uint64_t copy);

struct Placement {
  Vec3 position = Vec3::Zero();  // m, template origin in the lab
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  int attempts = 0;  // tries used
};

// A pose whose spheres overlap none of `particles` (nor each other's copies placed before
// in `extra`, lab positions and radii); nullopt after factory.attempts tries.
std::optional<Placement> place_copy(const FactorySpec& factory, std::uint64_t seed, const ParticleStore& particles,
                                    const std::vector<std::pair<Vec3, double>>& extra = {});

// Orientation draw of one try (exposed for tests).
Eigen::Quaterniond draw_orientation(const FactorySpec& factory, Rng& rng);

}  // namespace flail
