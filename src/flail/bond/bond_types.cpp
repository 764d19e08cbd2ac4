#include "flail/bond/bond_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail::bond {

namespace {

void require(bool ok, const BondType& t, const char* parameter, double value, const char* range) {
  if (!ok) {
    throw InputError(fmt::format("bond type '{}': {} = {} is out of range; expected {}", t.name, parameter, value, range));
  }
}

bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }
bool non_negative_or_infinite(double x) { return !std::isnan(x) && x >= 0.0; }

// Critical step of an oscillator of angular frequency w with damping ratio zeta, integrated by
// central differences (Belytschko, Liu & Moran, Nonlinear Finite Elements, §6.2).
double oscillator_critical_step(double omega_sq, double zeta) {
  if (!(omega_sq > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(omega_sq) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

}  // namespace

void validate(const BondType& t) {
  if (t.name.empty()) throw InputError("bond type: the name is empty; give every bond type a name");
  require(positive_finite(t.normal_stiffness_per_area), t, "normal_stiffness_per_area (N/m^3)", t.normal_stiffness_per_area,
          "a finite value > 0 (typical 1e8 to 1e12)");
  require(positive_finite(t.shear_stiffness_per_area), t, "shear_stiffness_per_area (N/m^3)", t.shear_stiffness_per_area,
          "a finite value > 0 (typical 0.3 to 1 times the normal one)");
  require(non_negative_or_infinite(t.critical_normal_stress), t, "critical_normal_stress (Pa)", t.critical_normal_stress,
          ">= 0 (0: breaks at its first pass; inf: never breaks)");
  require(non_negative_or_infinite(t.critical_shear_stress), t, "critical_shear_stress (Pa)", t.critical_shear_stress,
          ">= 0 (0: breaks at its first pass; inf: never breaks)");
  const bool absolute = t.bonded_disk_radius != 0.0;
  const bool scaled = t.bonded_disk_scale != 0.0;
  if (absolute == scaled) {
    throw InputError(
        fmt::format("bond type '{}': give exactly one of bonded_disk_radius (m, absolute) and "
                    "bonded_disk_scale (-, times the smaller radius); got bonded_disk_radius = {} and "
                    "bonded_disk_scale = {}",
                    t.name, t.bonded_disk_radius, t.bonded_disk_scale));
  }
  if (absolute) {
    require(positive_finite(t.bonded_disk_radius), t, "bonded_disk_radius (m)", t.bonded_disk_radius, "a finite value > 0");
  } else {
    require(positive_finite(t.bonded_disk_scale) && t.bonded_disk_scale <= 1.0, t, "bonded_disk_scale (-)", t.bonded_disk_scale, "(0, 1]");
  }
  require(std::isfinite(t.damping_ratio) && t.damping_ratio >= 0.0 && t.damping_ratio <= 1.0, t, "damping_ratio (-)", t.damping_ratio,
          "[0, 1] (0 = no bond damping, as in EDEM)");
}

BondParameters resolve(const BondType& t, double radius_i, double radius_j) {
  BondParameters p;
  p.normal_stiffness_per_area = t.normal_stiffness_per_area;
  p.shear_stiffness_per_area = t.shear_stiffness_per_area;
  p.critical_normal_stress = t.critical_normal_stress;
  p.critical_shear_stress = t.critical_shear_stress;
  p.bonded_disk_radius = t.bonded_disk_radius > 0.0 ? t.bonded_disk_radius : t.bonded_disk_scale * std::min(radius_i, radius_j);
  p.damping_ratio = t.damping_ratio;
  p.break_criterion = t.break_criterion;
  return p;
}

std::size_t BondTypeTable::add(BondType type) {
  validate(type);
  for (const auto& t : types_) {
    if (t.name == type.name) throw InputError(fmt::format("bond type '{}' is defined twice", type.name));
  }
  types_.push_back(std::move(type));
  return types_.size() - 1;
}

std::size_t BondTypeTable::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < types_.size(); ++i) {
    if (types_[i].name == name) return i;
  }
  std::string known;
  for (const auto& t : types_) known += (known.empty() ? "" : ", ") + t.name;
  throw InputError(fmt::format("unknown bond type '{}' (defined: {})", name, known.empty() ? std::string("none") : known));
}

BondTimeStep bond_critical_time_step(const BondParameters& p, double mass_i, double mass_j, double inertia_i, double inertia_j, double radius_i,
                                     double radius_j, double centre_distance) {
  const BondSection s = bond_section(p.bonded_disk_radius);
  const double k_axial = p.normal_stiffness_per_area * s.area;
  const double k_shear = p.shear_stiffness_per_area * s.area;
  const double k_twist = p.shear_stiffness_per_area * s.polar_moment;
  const double k_bend = p.normal_stiffness_per_area * s.second_moment;
  const double inv_m = 1.0 / mass_i + 1.0 / mass_j;
  const double inv_i = 1.0 / inertia_i + 1.0 / inertia_j;
  const double lever_i = centre_distance * radius_i / (radius_i + radius_j);
  const double lever_j = centre_distance - lever_i;

  // Shear-bending: the nonzero eigenvalues of M^-1 K with K = k_s g g^T + k_b h h^T are those
  // of the 2x2 matrix G = D^1/2 B^T M^-1 B D^1/2, B = [g h], D = diag(k_s, k_b), where
  // g = (1, -1, -l_i, -l_j) (relative tangential motion of the disk faces) and
  // h = (0, 0, 1, -1) (relative rotation), in (y_i, y_j, theta_i, theta_j).
  const double a = inv_m + lever_i * lever_i / inertia_i + lever_j * lever_j / inertia_j;
  const double c = lever_j / inertia_j - lever_i / inertia_i;
  const double g11 = k_shear * a, g22 = k_bend * inv_i, g12 = std::sqrt(k_shear * k_bend) * c;
  const double half_trace = 0.5 * (g11 + g22);
  const double half_gap = 0.5 * (g11 - g22);
  const double shear_bending_sq = half_trace + std::sqrt(half_gap * half_gap + g12 * g12);

  BondTimeStep t;
  t.axial = oscillator_critical_step(k_axial * inv_m, p.damping_ratio);
  t.shear_bending = oscillator_critical_step(shear_bending_sq, p.damping_ratio);
  t.twisting = oscillator_critical_step(k_twist * inv_i, p.damping_ratio);
  t.critical = std::min({t.axial, t.shear_bending, t.twisting});
  return t;
}

}  // namespace flail::bond
