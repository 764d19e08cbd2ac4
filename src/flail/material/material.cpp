#include "flail/material/material.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/types.hpp"

namespace flail {

double damping_factor_from_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double log_e = std::log(restitution);
  const double beta = log_e / std::sqrt(log_e * log_e + pi * pi);
  return 2.0 * std::sqrt(5.0 / 6.0) * std::abs(beta);
}

double damping_ratio_from_restitution(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double log_e = std::log(restitution);
  return std::abs(log_e / std::sqrt(log_e * log_e + pi * pi));
}

PairParameters mix(const Material& a, const Material& b, const Interaction& interaction) {
  PairParameters p;
  const double inv_e =
      (1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus() + (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus();
  const double inv_g = (2.0 - a.poisson_ratio) / a.shear_modulus + (2.0 - b.poisson_ratio) / b.shear_modulus;
  p.effective_youngs = 1.0 / inv_e;
  p.effective_shear = 1.0 / inv_g;
  p.tangential_damping_scale = std::sqrt(4.0 * p.effective_shear / p.effective_youngs);
  p.damping_factor = damping_factor_from_restitution(interaction.restitution);
  p.static_friction = interaction.static_friction;
  p.rolling_friction = interaction.rolling_friction;
  p.restitution = interaction.restitution;
  return p;
}

MaterialIndex MaterialTable::add(Material material) {
  if (contains(material.name)) {
    throw InputError(fmt::format("material '{}' is defined twice", material.name));
  }
  materials_.push_back(std::move(material));
  const std::size_t n = materials_.size();
  std::vector<Interaction> interactions(n * n);
  std::vector<bool> defined(n * n, false);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t j = 0; j + 1 < n; ++j) {
      interactions[i * n + j] = interactions_[i * (n - 1) + j];
      defined[i * n + j] = defined_[i * (n - 1) + j];
    }
  }
  interactions_ = std::move(interactions);
  defined_ = std::move(defined);
  return static_cast<MaterialIndex>(n - 1);
}

bool MaterialTable::contains(const std::string& name) const {
  for (const auto& m : materials_) {
    if (m.name == name) return true;
  }
  return false;
}

MaterialIndex MaterialTable::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < materials_.size(); ++i) {
    if (materials_[i].name == name) return static_cast<MaterialIndex>(i);
  }
  throw InputError(fmt::format("unknown material '{}'", name));
}

void MaterialTable::set_interaction(MaterialIndex a, MaterialIndex b, const Interaction& interaction) {
  const std::size_t n = materials_.size();
  interactions_[a * n + b] = interaction;
  interactions_[b * n + a] = interaction;
  defined_[a * n + b] = true;
  defined_[b * n + a] = true;
}

bool MaterialTable::has_interaction(MaterialIndex a, MaterialIndex b) const { return defined_[static_cast<std::size_t>(a) * materials_.size() + b]; }

const Interaction& MaterialTable::interaction(MaterialIndex a, MaterialIndex b) const {
  return interactions_[static_cast<std::size_t>(a) * materials_.size() + b];
}

void MaterialTable::finalise() {
  const std::size_t n = materials_.size();
  pairs_.assign(n * n, PairParameters{});
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      pairs_[i * n + j] = mix(materials_[i], materials_[j], interactions_[i * n + j]);
    }
  }
}

}  // namespace flail
