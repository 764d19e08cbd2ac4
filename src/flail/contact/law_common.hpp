#pragma once
// What every normal-tangential contact law of contact/laws.hpp takes and gives, for
// T = double (one contact) or T = simd::Lanes (two contacts, one per SSE2 lane), and the
// Vec3 form of a one-contact result.
#include "flail/contact/tangential.hpp"
#include "flail/core/lanes.hpp"
#include "flail/core/types.hpp"
#include "flail/material/material.hpp"

namespace flail::contact {

template <class T>
struct LaneParameters {
  // E*, G*, Tsuji damping factor 2 sqrt(5/6)|beta|, sqrt(St/Sn), mu_s (the pair pass packs
  // these per contact: a field more costs the Hertz pass its loads)
  T youngs, shear, damping, tangential_scale, friction;
};

inline LaneParameters<double> lane_parameters(const PairParameters& p) {
  return {p.effective_youngs, p.effective_shear, p.damping_factor, p.tangential_damping_scale, p.static_friction};
}
inline LaneParameters<simd::Lanes> lane_parameters(const PairParameters& a, const PairParameters& b) {
  using simd::Lanes;
  return {Lanes{a.effective_youngs, b.effective_youngs}, Lanes{a.effective_shear, b.effective_shear}, Lanes{a.damping_factor, b.damping_factor},
          Lanes{a.tangential_damping_scale, b.tangential_damping_scale}, Lanes{a.static_friction, b.static_friction}};
}

template <class T>
struct LaneContact {
  simd::V3<T> force;  // total contact force on the first sphere (the second receives -force)
  simd::V3<T> tangential;  // its tangential part (for the torque)
  T normal_elastic;  // elastic normal force >= 0 (rolling friction uses it)
  T normal_stiffness;  // tangent normal stiffness dFn_e/ddn (type C rolling uses it)
  LaneMask<T> sliding;  // the tangential spring was at the Coulomb limit
};

// The law's result from its normal force (elastic plus viscous, along n), its tangential
// part, and the elastic force and tangent stiffness the rolling models use.
template <class T>
[[gnu::always_inline]] inline LaneContact<T> make_contact(T normal_total, const simd::V3<T>& normal, const Tangential<T>& t, T normal_elastic,
                                                          T normal_stiffness) {
  return {normal_total * normal + t.force, t.force, normal_elastic, normal_stiffness, t.sliding};
}

// One contact's result in Vec3 form (walls, meshes, tests).
struct ContactResult {
  Vec3 force = Vec3::Zero();
  Vec3 tangential = Vec3::Zero();
  double normal_elastic = 0.0;
  double normal_stiffness = 0.0;
  bool sliding = false;
};

inline ContactResult to_result(const LaneContact<double>& c) {
  return {simd::vec3(c.force), simd::vec3(c.tangential), c.normal_elastic, c.normal_stiffness, c.sliding};
}

}  // namespace flail::contact
