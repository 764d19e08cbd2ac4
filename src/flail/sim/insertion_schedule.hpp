#pragma once
// Insertion (factories), one part of the step (ARCHITECTURE.md): when each factory's copies are
// due, the seed of each copy's placement, each factory's progress and the record of the copies
// inserted so far, with its part of the checkpoint. Placing a copy and appending its spheres,
// bodies and bonds is the solver's (insertion.cpp); this part says which copies are due.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "flail/core/types.hpp"
#include "flail/sim/factory.hpp"
#include "flail/sim/scenario.hpp"

namespace flail {

// One copy a factory inserted.
struct InsertedCopy {
  std::uint32_t factory = 0;  // index among the scenario's factories
  std::uint64_t copy = 0;  // index among the factory's due copies
  double time = 0.0;  // s
  ParticleId first_id = 0;  // its spheres have ids first_id + template index
  Vec3 position = Vec3::Zero();  // m, template origin
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);  // quaternion (x, y, z, w)
  std::uint32_t first_body = 0;  // index of its first rigid body (if any)
};

// Progress of one factory.
struct FactoryStatus {
  std::uint64_t planned = 0;  // copies due over the whole run
  std::uint64_t next = 0;  // copies due so far (the next one's index)
  std::uint64_t placed = 0;
  std::uint64_t failed = 0;  // due but not placed (no free pose in `attempts` tries)
};

class InsertionSchedule {
 public:
  // Factory f of the scenario (its index is the order of the calls): its due times and its
  // seed (the factory's own, else one drawn from the scenario's seed). Returns the copies due.
  std::uint64_t add(const FactorySpec& spec, std::uint64_t scenario_seed) {
    const auto f = static_cast<std::uint64_t>(times_.size());
    times_.push_back(factory_times(spec));
    seed_.push_back(spec.seed != 0 ? spec.seed : factory_copy_seed(scenario_seed, 1000 + f));
    FactoryStatus st;
    st.planned = times_.back().size();
    status_.push_back(st);
    return st.planned;
  }
  bool empty() const { return times_.empty(); }

  // Calls place(f, copy, seed) for every copy due by `time` (a copy due within 1e-9 dt of it
  // counts), factory by factory in due order; place returns whether the copy was placed.
  // True when one was.
  template <class Place>
  bool insert_due(double time, double dt, Place&& place) {
    bool any = false;
    for (std::uint32_t f = 0; f < times_.size(); ++f) {
      FactoryStatus& st = status_[f];
      const std::vector<double>& times = times_[f];
      while (st.next < times.size() && times[st.next] <= time + 1e-9 * dt) {
        const std::uint64_t copy = st.next++;
        if (!place(f, copy, factory_copy_seed(seed_[f], copy))) {
          ++st.failed;
          continue;
        }
        ++st.placed;
        any = true;
      }
    }
    return any;
  }

  const std::vector<FactoryStatus>& status() const { return status_; }
  const std::vector<InsertedCopy>& inserted() const { return inserted_; }
  void record(const InsertedCopy& c) { inserted_.push_back(c); }
  InsertedCopy& last() { return inserted_.back(); }

  // Checkpoint part (simulation_state.cpp): the factories' progress, then the copies. Reading,
  // each copy is handed to restore(copy) in order (the solver rebuilds its bodies; restore
  // records it again).
  template <class Archive, class Self, class Restore>
  static void serialise(Archive& a, Self& s, Restore&& restore) {
    auto factories = static_cast<std::uint64_t>(s.status_.size());
    a(factories);
    if (Archive::reading && factories != s.status_.size()) throw std::runtime_error("checkpoint holds another number of factories");
    for (auto& st : s.status_) a(st);
    auto copies = static_cast<std::uint64_t>(s.inserted_.size());
    a(copies);
    if constexpr (Archive::reading) {
      for (std::uint64_t k = 0; k < copies; ++k) {
        InsertedCopy c;
        serialise_copy(a, c);
        if (c.factory >= s.status_.size()) throw std::runtime_error("checkpoint is damaged (factory copies)");
        restore(c);
      }
    } else {
      for (const auto& c : s.inserted_) serialise_copy(a, c);
    }
  }

 private:
  template <class Archive, class Copy>
  static void serialise_copy(Archive& a, Copy& c) {
    a(c.factory);
    a(c.copy);
    a(c.time);
    a(c.first_id);
    a(c.position);
    a(c.orientation);
    a(c.first_body);
  }

  std::vector<std::vector<double>> times_;
  std::vector<std::uint64_t> seed_;
  std::vector<FactoryStatus> status_;
  std::vector<InsertedCopy> inserted_;
};

}  // namespace flail
