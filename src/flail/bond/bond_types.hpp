#pragma once
// Named bond types and the stable time step of a bond. A plant has several kinds of bond
// (stem, rachis, glume-glume, glume-grain, glume-rachis), each with its own stiffness and
// strength: a BondType holds them as the user gives them; resolve() turns a type and the two
// radii into the BondParameters that parallel_bond() takes. See docs/bonds.md.
#include <string>
#include <vector>

#include "flail/bond/parallel_bond.hpp"

namespace flail::bond {

struct BondType {
  std::string name;  // e.g. "stem", "glume_grain"
  double normal_stiffness_per_area = 0.0;  // Sn, N/m^3, > 0
  double shear_stiffness_per_area = 0.0;  // St, N/m^3, > 0
  double critical_normal_stress = 0.0;  // sigma_c, Pa, > 0 (+inf: never breaks in tension)
  double critical_shear_stress = 0.0;  // tau_c, Pa, > 0 (+inf: never breaks in shear)
  // Bonded disk radius: exactly one of the two is > 0.
  double bonded_disk_radius = 0.0;  // R_B, m, absolute (EDEM legacy bonding)
  double bonded_disk_scale = 0.0;  // lambda, -, R_B = lambda min(R_i, R_j) (EDEM Bonding V2,
      // Potyondy-Cundall's radius multiplier), in (0, 1]
  double damping_ratio = 0.0;  // zeta, -, in [0, 1]; 0 = EDEM (no bond damping)
  BreakCriterion break_criterion = BreakCriterion::potyondy_cundall;
};

// Throws InputError naming the type, the parameter, its value and the expected range.
void validate(const BondType& type);

// Bond parameters of a bond of `type` between spheres of physical radii r_i, r_j.
BondParameters resolve(const BondType& type, double radius_i, double radius_j);

// The bond types of a scenario, looked up by name (index = the type id a bond stores).
class BondTypeTable {
 public:
  std::size_t add(BondType type);  // validates; throws InputError on a duplicate name
  std::size_t index_of(const std::string& name) const;  // throws InputError if unknown
  bool contains(const std::string& name) const {
    for (const auto& t : types_) {
      if (t.name == name) return true;
    }
    return false;
  }
  const BondType& operator[](std::size_t i) const { return types_[i]; }
  std::size_t size() const { return types_.size(); }

 private:
  std::vector<BondType> types_;
};

// Stability limit of explicit (velocity Verlet / central difference) integration of one
// bond between two free spheres, for each of its vibration modes (docs/bonds.md, "Time
// step"). Each mode is a two-body oscillator with angular frequency w; the limit is
//   dt_crit = 2/w (sqrt(1 + zeta^2) - zeta)     (central difference with viscous damping)
// * axial:   w^2 = Sn A (1/m_i + 1/m_j)
// * twist:   w^2 = St J (1/I_i + 1/I_j)
// * shear-bending (per tangential direction; the shear spring acts at the lever arms and so
//   couples the spins, the bending spring joins the spins): the larger eigenvalue of
//   [[k_s a, sqrt(k_s k_b) c], [sqrt(k_s k_b) c, k_b b]] with
//   a = 1/m_i + 1/m_j + l_i^2/I_i + l_j^2/I_j,  b = 1/I_i + 1/I_j,  c = l_j/I_j - l_i/I_i.
// A sphere with several bonds vibrates faster than one with a single bond (a long chain by
// a factor up to sqrt(2) in the axial mode): the caller takes a fraction of the minimum over
// all bonds (physics.md §3.10 suggests 0.2) and refuses a dt above the minimum itself.
struct BondTimeStep {
  double axial = 0.0;  // s
  double shear_bending = 0.0;  // s
  double twisting = 0.0;  // s
  double critical = 0.0;  // s, the smallest of the three
};

BondTimeStep bond_critical_time_step(const BondParameters& p, double mass_i, double mass_j, double inertia_i, double inertia_j, double radius_i,
                                     double radius_j, double centre_distance);

}  // namespace flail::bond
