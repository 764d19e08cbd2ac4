#pragma once
// The health pass as a component of the time step (step 7 of ARCHITECTURE.md's step): what the
// last sweep and force pass saw (the contact counts, the deepest overlap and the contact that
// made it, the first non-finite particle), the divergence checks on it, and the diagnosis that
// a failed check gives (the contact named, its own stable step). Its settings are the
// scenario's divergence limit and the names it reports (the file, the walls); it owns the step
// statistics in the checkpoint. Simulation records each pass into it and calls check().
#include <cstdint>
#include <string>
#include <vector>

#include "flail/core/types.hpp"
#include "flail/material/material.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/sim/scenario.hpp"
#include "flail/sim/worst_overlap.hpp"

namespace flail {

struct StepStatistics {
  std::size_t contacts = 0;  // particle-particle pairs in contact
  std::size_t wall_contacts = 0;  // particle-wall pairs in contact
  double max_overlap_fraction = 0;  // largest overlap / smaller radius
};

class HealthCheck {
 public:
  struct Settings {
    std::string source;  // the scenario file, for the message on a bad initial state
    double max_overlap_fraction = 0.3;  // divergence.max_overlap_fraction
    std::vector<std::string> wall_names, wall_materials;  // by index among the scenario's walls
  };
  static Settings settings_of(const SimulationSpec& s);

  // Where the run stands when checked, for the messages.
  struct Moment {
    double time = 0.0;  // s
    std::uint64_t steps = 0;
    double time_step = 0.0;  // s
    double rayleigh = 0.0;  // s, the Rayleigh time of the smallest sphere
  };
  // What a check reads of the particles: their store, their indices by id, the pair parameters.
  struct View {
    const ParticleStore& particles;
    const std::vector<Index>& index_by_id;
    const MaterialTable& materials;
  };

  // The sweep's first non-finite particle (its index; -1: none).
  void record_sweep(long first_bad) { non_finite_ = first_bad; }
  bool non_finite() const { return non_finite_ >= 0; }
  // The force pass: its contact counts and its deepest overlap (the pairs' and walls', then the
  // mesh pass's where deeper).
  void record_pass(std::size_t contacts, std::size_t wall_contacts, const WorstOverlap& worst, const WorstOverlap& mesh_worst);
  // Throws DivergenceError on a non-finite particle or an overlap beyond the limit, InputError
  // when the initial state (step 0) already overlaps beyond it.
  void check(const Moment& now, const View& v) const;
  // "particles 3 and 7" or "particle 3 and the wall 'drum'".
  std::string worst_contact() const;
  // For an overlap divergence: the worst contact's own stable step (empty when the contact
  // cannot be found any more).
  std::string contact_step_hint(const Moment& now, const View& v) const;

  const StepStatistics& statistics() const { return stats_; }
  const WorstOverlap& worst() const { return worst_; }

  // Its part of the checkpoint, both ways: the step statistics.
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& s) {
    a(s.stats_);
  }

  Settings settings;

 private:
  StepStatistics stats_;
  WorstOverlap worst_;  // of the last force pass
  long non_finite_ = -1;
};

}  // namespace flail
