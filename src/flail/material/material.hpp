#pragma once
// Materials (EDEM's intrinsic inputs) and the interaction table per material pair.
#include <cstdint>
#include <string>
#include <vector>

namespace flail {

using MaterialIndex = std::uint16_t;

// Intrinsic parameters as EDEM takes them: density, Poisson's ratio, shear modulus.
struct Material {
  std::string name;
  double density = 0.0;  // kg/m^3
  double poisson_ratio = 0.0;  // -
  double shear_modulus = 0.0;  // Pa

  // E = 2 G (1 + nu)
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

// Interaction parameters of one material pair (particle-particle or particle-wall alike).
struct Interaction {
  double restitution = 0.5;  // coefficient of restitution, (0, 1]
  double static_friction = 0.5;  // sliding friction coefficient, >= 0
  double rolling_friction = 0.0;  // rolling friction coefficient, >= 0 (dimensionless)
};

// Mixed parameters of a pair, computed once per material pair (physics.md §1.1, §1.3).
struct PairParameters {
  double effective_youngs = 0.0;  // E*: 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j
  double effective_shear = 0.0;  // G*: 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j
  double damping_factor = 0.0;  // 2 sqrt(5/6) |beta|, beta = ln e / sqrt(ln^2 e + pi^2)
  // sqrt(St / Sn) = sqrt(4 G* / E*), the same for every overlap: the tangential dashpot
  // sqrt(St m*) is this times the normal one, sqrt(Sn m*) (one square root less per contact).
  double tangential_damping_scale = 0.0;
  double static_friction = 0.0;
  double rolling_friction = 0.0;
  double restitution = 1.0;
};

// Tsuji et al. (1992) / EDEM: beta = ln e / sqrt(ln^2 e + pi^2); returns 2 sqrt(5/6) |beta|.
double damping_factor_from_restitution(double restitution);
// |beta| = |ln e| / sqrt(ln^2 e + pi^2) (0 for e = 1): the damping ratio zeta of a linear
// spring-dashpot that restitutes e, e = exp(-pi zeta / sqrt(1 - zeta^2)).
double damping_ratio_from_restitution(double restitution);

PairParameters mix(const Material& a, const Material& b, const Interaction& interaction);

// All materials of a scenario and the symmetric interaction table.
class MaterialTable {
 public:
  MaterialIndex add(Material material);  // throws InputError on a duplicate name
  MaterialIndex index_of(const std::string& name) const;  // throws InputError if unknown
  bool contains(const std::string& name) const;
  const Material& operator[](MaterialIndex i) const { return materials_[i]; }
  std::size_t size() const { return materials_.size(); }

  void set_interaction(MaterialIndex a, MaterialIndex b, const Interaction& interaction);
  bool has_interaction(MaterialIndex a, MaterialIndex b) const;
  const Interaction& interaction(MaterialIndex a, MaterialIndex b) const;

  // Mixed parameters; call finalise() after the last change.
  void finalise();
  const PairParameters& pair(MaterialIndex a, MaterialIndex b) const { return pairs_[static_cast<std::size_t>(a) * materials_.size() + b]; }

 private:
  std::vector<Material> materials_;
  std::vector<Interaction> interactions_;  // n x n, symmetric
  std::vector<bool> defined_;
  std::vector<PairParameters> pairs_;
};

}  // namespace flail
