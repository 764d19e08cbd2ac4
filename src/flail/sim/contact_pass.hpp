#pragma once
// The contact pass as a component of the time step (step 5 of ARCHITECTURE.md's step): its
// settings (the contact law of contact.normal_model, the rolling model and its damping, the
// pruning fraction), the state it owns (the particle-wall contact list with its tangential and
// rolling history, the near lists of the pruned passes, the pass counts), and its part of the
// checkpoint. The pass itself (contact_pass.cpp) runs as Simulation's functions, templated on
// the law: it reads the neighbour list and writes the particles' loads through the rigid
// bodies' member damping, in the threads' shares of the rows.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flail/contact/laws.hpp"
#include "flail/core/types.hpp"
#include "flail/sim/near_lists.hpp"
#include "flail/sim/scenario.hpp"

namespace flail {

// Candidate particle-wall contacts, rebuilt with the neighbour list (CSR by particle).
struct WallContactList {
  std::vector<std::uint32_t> row_offset;
  std::vector<std::uint16_t> element;
  std::vector<Vec3> tangential_history;
  std::vector<Vec3> rolling_history;  // type C only
  std::vector<Index> rows;  // the particles whose rows are not empty, ascending
  void index_rows() {
    rows.clear();
    for (std::size_t i = 0; i + 1 < row_offset.size(); ++i)
      if (row_offset[i + 1] != row_offset[i]) rows.push_back(static_cast<Index>(i));
  }
  std::size_t bytes() const {
    return row_offset.capacity() * sizeof(std::uint32_t) + element.capacity() * sizeof(std::uint16_t) + rows.capacity() * sizeof(Index) +
        (tangential_history.capacity() + rolling_history.capacity()) * sizeof(Vec3);
  }
};

// Contact passes so far that tested every candidate pair, that tested only the near ones
// (pruned), and the near pairs those tested in all (near_lists.hpp).
struct PairPassCounts {
  std::uint64_t full = 0, pruned = 0, pruned_tests = 0;
};

struct ContactPass {
  struct Settings {
    contact::ContactLaw law;  // contact.normal_model and its settings
    bool type_c = false;  // contact.rolling_model: type C (a spring torque with history) or the standard model
    double rolling_damping_ratio = 0.3;  // type C's eta_r
    double prune_fraction = 0.0;  // neighbour.prune_fraction: the near lists' margin over the skin
  };
  static Settings settings_of(const ContactSpec& c, double prune_fraction) {
    Settings s;
    s.law.model = c.normal_model;
    s.law.characteristic_velocity = c.characteristic_velocity;
    s.type_c = c.rolling_model == contact::RollingModel::type_c;
    s.rolling_damping_ratio = c.rolling_damping_ratio;
    s.prune_fraction = prune_fraction;
    return s;
  }
  // The neighbour skin now in use (m): the near lists keep the pairs within its pruning share.
  void set_skin(double skin) { near.margin = settings.prune_fraction * skin; }
  std::size_t bytes() const { return walls.bytes() + near.bytes(); }

  // Its part of the checkpoint, both ways: the wall contacts with their history (the near
  // lists are not kept: a resumed run starts with a full pass).
  template <class Archive, class Self>
  static void serialise(Archive& a, Self& s) {
    if constexpr (Archive::reading) s.near.valid = false;
    auto& w = s.walls;
    a(w.row_offset);
    a(w.element);
    if constexpr (Archive::reading) w.index_rows();
    a(w.tangential_history);
    a(w.rolling_history);
  }

  Settings settings;
  WallContactList walls;
  NearLists near;
  PairPassCounts counts;
};

}  // namespace flail
