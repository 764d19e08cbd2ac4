#pragma once
// The contact-law table: every normal-tangential law and rolling sub-model a scenario can
// name (contact.normal_model, contact.rolling_model), as LAMMPS' granular sub-model registry.
// Adding a law: its header (the law as a template on the number type, as hertz_mindlin.hpp
// and linear_spring.hpp), one row in normal_models below, one Law functor, one case in
// with_law(). The contact passes (sim/contact_pass.cpp, mesh_pass.cpp) are templates on the Law; the scenario
// reader takes the names from this table.
#include <array>
#include <string_view>

#include "flail/contact/hertz_mindlin.hpp"
#include "flail/contact/linear_spring.hpp"
#include "flail/contact/rolling_friction.hpp"

namespace flail::contact {

enum class NormalModel {
  hertz_mindlin,  // EDEM "Hertz-Mindlin (no slip)", LIGGGHTS `model hertz tangential history`
  linear_spring,  // Cundall-Strack linear spring-dashpot, LIGGGHTS `model hooke tangential history`
};

template <class Model>
struct ModelEntry {
  std::string_view name;  // the scenario's spelling
  Model model;
  std::string_view summary;  // one line for messages and docs
};

inline constexpr std::array<ModelEntry<NormalModel>, 2> normal_models = {{
    {"hertz_mindlin", NormalModel::hertz_mindlin, "Hertz normal, Mindlin tangential stiffness, Tsuji damping (EDEM's default)"},
    {"linear_spring", NormalModel::linear_spring,
     "linear spring-dashpot, kn from E*, R*, m* and contact.characteristic_velocity_m_s, kt = kn (LIGGGHTS hooke)"},
}};

inline constexpr std::array<ModelEntry<RollingModel>, 2> rolling_models = {{
    {"standard", RollingModel::standard, "constant directional torque (EDEM standard, Ai et al. type A)"},
    {"type_c", RollingModel::type_c, "elastic-plastic spring-dashpot (EDEM type C, LIGGGHTS epsd)"},
}};

// The row named `name`, or nullptr.
template <class Model, std::size_t N>
constexpr const ModelEntry<Model>* find_model(const std::array<ModelEntry<Model>, N>& table, std::string_view name) {
  for (const auto& e : table) {
    if (e.name == name) return &e;
  }
  return nullptr;
}
template <class Model, std::size_t N>
constexpr std::string_view model_name(const std::array<ModelEntry<Model>, N>& table, Model model) {
  for (const auto& e : table) {
    if (e.model == model) return e.name;
  }
  return "?";
}

// The laws as functors with one call shape, for the contact pass templated on its law.
struct HertzMindlinLaw {
  template <class T>
  [[gnu::always_inline]] LaneContact<T> operator()(const LaneParameters<T>& p, T r, T m, const simd::V3<T>& n, T overlap, const simd::V3<T>& v,
                                                   double dt, simd::V3<T>& history) const {
    return hertz_mindlin_lanes(p, r, m, n, overlap, v, dt, history);
  }
  // One contact in Vec3 form (walls, meshes).
  [[gnu::always_inline]] ContactResult operator()(const PairParameters& p, double r, double m, const Vec3& n, double overlap, const Vec3& v,
                                                  double dt, Vec3& history) const {
    return hertz_mindlin(p, r, m, n, overlap, v, dt, history);
  }
  double elastic_energy(const PairParameters& p, double r, double /*m*/, double overlap) const { return hertz_elastic_energy(p, r, overlap); }
};

struct LinearSpringLaw {
  double characteristic_velocity = 1.0;  // m/s
  template <class T>
  [[gnu::always_inline]] LaneContact<T> operator()(const LaneParameters<T>& p, T r, T m, const simd::V3<T>& n, T overlap, const simd::V3<T>& v,
                                                   double dt, simd::V3<T>& history) const {
    return linear_spring_lanes(p, characteristic_velocity, r, m, n, overlap, v, dt, history);
  }
  [[gnu::always_inline]] ContactResult operator()(const PairParameters& p, double r, double m, const Vec3& n, double overlap, const Vec3& v,
                                                  double dt, Vec3& history) const {
    return linear_spring(p, characteristic_velocity, r, m, n, overlap, v, dt, history);
  }
  double elastic_energy(const PairParameters& p, double r, double m, double overlap) const {
    return linear_elastic_energy(p, characteristic_velocity, r, m, overlap);
  }
};

// The law a scenario chose: with_law() hands the passes its functor (they are templates on
// it); one contact or the energy of one through the same functors.
struct ContactLaw {
  NormalModel model = NormalModel::hertz_mindlin;
  double characteristic_velocity = 1.0;  // m/s (linear_spring)

  // Calls f with the law's functor (HertzMindlinLaw or LinearSpringLaw).
  template <class F>
  decltype(auto) with_law(F&& f) const {
    switch (model) {
      case NormalModel::linear_spring:
        return f(LinearSpringLaw{characteristic_velocity});
      case NormalModel::hertz_mindlin:
        break;
    }
    return f(HertzMindlinLaw{});
  }
  ContactResult operator()(const PairParameters& p, double r, double m, const Vec3& n, double overlap, const Vec3& v, double dt,
                           Vec3& history) const {
    return with_law([&](const auto& law) { return law(p, r, m, n, overlap, v, dt, history); });
  }
  double elastic_energy(const PairParameters& p, double r, double m, double overlap) const {
    return with_law([&](const auto& law) { return law.elastic_energy(p, r, m, overlap); });
  }
};

}  // namespace flail::contact
