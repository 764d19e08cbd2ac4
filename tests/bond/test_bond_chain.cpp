// Verification of the parallel bond in small bonded assemblies integrated by the test's own
// velocity Verlet loop: series stiffness of a chain, cantilever deflection against
// Euler-Bernoulli, and breakage of a pulled chain, a bent pair and a twisted pair at the
// loads the break criteria predict.
//
// The loop relaxes towards static equilibrium with bond damping plus a global (mass-
// proportional) viscous damping -c m v, -c I w. Static results do not depend on the masses or
// the damping, so the rotational inertia is scaled up (x10) to bring the stiffest modes closer
// to the slowest one (fewer steps; mass scaling is standard for quasi-static DEM).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "flail/bond/bond_types.hpp"
#include "flail/bond/parallel_bond.hpp"

using namespace flail;
using namespace flail::bond;

namespace {

constexpr double radius = 1e-3;  // m
constexpr double spacing = 2 * radius;  // m, centre distance L (touching spheres)
constexpr double density = 1000.0;  // kg/m^3
const double sphere_mass = 4.0 / 3.0 * pi * radius * radius * radius * density;
const double sphere_inertia = 10 * 0.4 * sphere_mass * radius * radius;  // x10, see above

struct Sphere {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  bool clamped = false;  // position and orientation held
};

struct Bond {
  int i = 0, j = 0;
  BondState state;
  bool intact = true;
};

struct FirstBreak {
  int step = -1;
  int bond = -1;
  BondFailure failure = BondFailure::none;
  double normal_stress = 0.0, shear_stress = 0.0;
};

// Tiny bonded-sphere system: velocity Verlet, bonds only, external loads by callback.
struct BondedSystem {
  BondParameters params;
  std::vector<Sphere> spheres;
  std::vector<Bond> bonds;
  double dt = 0.0;
  double global_damping = 0.0;  // c, 1/s
  std::function<void(double time, std::vector<Sphere>&)> external;
  FirstBreak first_break;
  int steps_done = 0;

  void bond(int i, int j) { bonds.push_back({i, j, form_bond(spheres[i].x, spheres[j].x), true}); }

  void forces() {
    for (auto& s : spheres) s.f = s.t = Vec3::Zero();
    for (std::size_t b = 0; b < bonds.size(); ++b) {
      Bond& bd = bonds[b];
      if (!bd.intact) continue;
      Sphere& si = spheres[bd.i];
      Sphere& sj = spheres[bd.j];
      BondPair k{si.x, sj.x, si.v, sj.v, si.w, sj.w, radius, radius, 0.5 * sphere_mass, 0.5 * sphere_inertia};
      const BondResult r = parallel_bond(params, k, dt, bd.state);
      if (r.failure != BondFailure::none) {
        bd.intact = false;
        if (first_break.step < 0) {
          first_break = {steps_done, static_cast<int>(b), r.failure, r.normal_stress, r.shear_stress};
        }
        continue;
      }
      si.f += r.force_i;
      sj.f += r.force_j;
      si.t += r.torque_i;
      sj.t += r.torque_j;
    }
    for (auto& s : spheres) {
      s.f -= global_damping * sphere_mass * s.v;
      s.t -= global_damping * sphere_inertia * s.w;
    }
    if (external) external(steps_done * dt, spheres);
  }

  void run(int steps) {
    if (steps_done == 0) forces();
    for (int n = 0; n < steps; ++n) {
      for (auto& s : spheres) {
        if (s.clamped) continue;
        s.v += 0.5 * dt / sphere_mass * s.f;
        s.w += 0.5 * dt / sphere_inertia * s.t;
        s.x += dt * s.v;
      }
      ++steps_done;
      forces();
      for (auto& s : spheres) {
        if (s.clamped) continue;
        s.v += 0.5 * dt / sphere_mass * s.f;
        s.w += 0.5 * dt / sphere_inertia * s.t;
      }
    }
  }

  double max_speed() const {
    double m = 0.0;
    for (const auto& s : spheres) m = std::max(m, s.v.norm());
    return m;
  }
};

BondParameters stiff_bond() {
  BondParameters p;
  p.normal_stiffness_per_area = 1e10;  // N/m^3
  p.shear_stiffness_per_area = 4e9;  // N/m^3, Sn/St = 2.5
  p.critical_normal_stress = 1e12;  // Pa, unbreakable unless a test lowers it
  p.critical_shear_stress = 1e12;
  p.bonded_disk_radius = 0.5e-3;  // m, R_B = R/2
  p.damping_ratio = 0.3;
  return p;
}

// Straight chain of n_bonds + 1 spheres along x, sphere 0 clamped.
BondedSystem chain(int n_bonds, const BondParameters& p) {
  BondedSystem s;
  s.params = p;
  for (int k = 0; k <= n_bonds; ++k) {
    Sphere sp;
    sp.x = Vec3(k * spacing, 0, 0);
    sp.clamped = k == 0;
    s.spheres.push_back(sp);
  }
  for (int k = 0; k < n_bonds; ++k) s.bond(k + 1, k);
  const double dt_crit = bond_critical_time_step(p, sphere_mass, sphere_mass, sphere_inertia, sphere_inertia, radius, radius, spacing).critical;
  s.dt = 0.3 * dt_crit;  // 0.3: a chain node has two bonds (about 1/sqrt(2) of the pair limit)
  return s;
}

}  // namespace

// Springs in series: elongation of N bonds under an end force F is N F / (Sn A).
TEST(BondedChain, AxialStiffnessIsSnAPerBondInSeries) {
  const BondParameters p = stiff_bond();
  const int n = 6;
  BondedSystem s = chain(n, p);
  const double k_axial = p.normal_stiffness_per_area * bond_section(p.bonded_disk_radius).area;
  const double load = 1e-3 * k_axial * spacing;  // 0.1 % strain per bond
  s.global_damping = 1.5e4;
  s.external = [&](double, std::vector<Sphere>& sp) { sp[n].f.x() += load; };
  s.run(6000);
  const double elongation = s.spheres[n].x.x() - n * spacing;
  const double expected = n * load / k_axial;
  EXPECT_NEAR(elongation / expected, 1.0, 0.01);
  EXPECT_LT(s.max_speed() * 1e-3, 1e-3 * expected);  // settled: moves < 1e-3 of it per ms
  RecordProperty("axial_elongation_ratio", std::to_string(elongation / expected));
  std::printf("chain: elongation / (N F / Sn A) = %.7f\n", elongation / expected);
}

// Cantilever of N bonds, clamped at sphere 0, tip load P perpendicular to the axis.
// Euler-Bernoulli: delta = P l^3 / (3 E_b I) with l = N L (L = centre distance, the bond's
// effective length), E_b = Sn L, I = pi R_B^4 / 4.
// The discrete chain has an exact static answer too (docs/bonds.md): bond m carries the
// bending moment M_m = P (N - m + 1/2) L at its disk, sphere k turns by
// theta_k = sum_{m<=k} M_m / (Sn I), and each bond adds L (theta_k + theta_{k-1}) / 2 plus the
// shear slip P / (St A): delta = sum_k L (theta_k + theta_{k-1}) / 2 + N P / (St A).
// Against it the test is tight; against Euler-Bernoulli within 5 % (shear slip and the
// trapezoid sum differ from the continuum beam by about 3 Sn R_B^2 / (4 St N^2 L^2) + 1/(4 N^2)).
TEST(BondedChain, CantileverDeflectionMatchesEulerBernoulli) {
  const BondParameters p = stiff_bond();
  const int n = 8;
  BondedSystem s = chain(n, p);
  const BondSection sec = bond_section(p.bonded_disk_radius);
  const double e_b = p.normal_stiffness_per_area * spacing;
  const double length = n * spacing;
  const double load = 1e-4;  // N: tip deflection about 1e-3 of the length (linear range)
  const double euler_bernoulli = load * length * length * length / (3 * e_b * sec.second_moment);
  double theta_prev = 0.0, theta = 0.0, discrete = 0.0;
  for (int m = 1; m <= n; ++m) {
    theta += load * (n - m + 0.5) * spacing / (p.normal_stiffness_per_area * sec.second_moment);
    discrete += 0.5 * spacing * (theta + theta_prev) + load / (p.shear_stiffness_per_area * sec.area);
    theta_prev = theta;
  }
  // Fundamental bending mode: w1 = 3.516 sqrt(E I / (mu l^4)), mu = m / L; damp it near critically.
  const double omega1 = 3.516 * std::sqrt(e_b * sec.second_moment / (sphere_mass / spacing * std::pow(length, 4)));
  s.global_damping = 1.4 * omega1;
  s.external = [&](double, std::vector<Sphere>& sp) { sp[n].f.y() += load; };
  const int steps = static_cast<int>(14.0 / (0.7 * omega1) / s.dt);  // e^-14 of the transient
  s.run(steps);
  const double tip = s.spheres[n].x.y();
  EXPECT_NEAR(tip / euler_bernoulli, 1.0, 0.05);
  EXPECT_NEAR(tip / discrete, 1.0, 2e-3);
  std::printf(
      "cantilever (%d steps): tip / Euler-Bernoulli = %.5f, tip / discrete = %.6f, "
      "discrete / EB = %.5f\n",
      steps, tip / euler_bernoulli, tip / discrete, discrete / euler_bernoulli);
}

// A chain pulled by a slowly rising end force breaks when F / A reaches sigma_c.
TEST(BondedChain, PulledChainBreaksAtCriticalNormalStress) {
  BondParameters p = stiff_bond();
  p.critical_normal_stress = 1e5;  // Pa: breaking stretch sigma_c / Sn = 1e-5 m per bond
  const int n = 3;
  BondedSystem s = chain(n, p);
  const double critical_load = p.critical_normal_stress * bond_section(p.bonded_disk_radius).area;
  const double ramp_time = 0.02;  // s, load rises to 1.5 x critical over it
  s.global_damping = 1e4;
  double load_at = 0.0;
  s.external = [&](double t, std::vector<Sphere>& sp) {
    load_at = 1.5 * critical_load * t / ramp_time;
    sp[n].f.x() += load_at;
  };
  double load_at_break = -1.0;
  while (s.steps_done * s.dt < ramp_time && s.first_break.step < 0) {
    s.run(1);
    if (s.first_break.step >= 0) load_at_break = load_at;
  }
  ASSERT_GE(s.first_break.step, 0) << "the chain did not break";
  EXPECT_EQ(s.first_break.failure, BondFailure::normal);
  EXPECT_NEAR(load_at_break / critical_load, 1.0, 0.01);
  std::printf("pulled chain: load at break / (sigma_c A) = %.5f (bond %d)\n", load_at_break / critical_load, s.first_break.bond);
}

// A pair, sphere j clamped, sphere i loaded by a rising couple about an axis across the bond
// breaks in bending at M = sigma_c I / R_B; about the bond axis, in torsion at M = tau_c J / R_B.
TEST(BondedChain, BentPairBreaksAtCriticalBendingMoment) {
  for (const bool twist : {false, true}) {
    BondParameters p = stiff_bond();
    p.critical_normal_stress = 1e5;
    p.critical_shear_stress = 1e5;
    if (twist)
      p.critical_normal_stress = 1e12;
    else
      p.critical_shear_stress = 1e12;
    BondedSystem s = chain(1, p);
    const BondSection sec = bond_section(p.bonded_disk_radius);
    const double critical_moment = twist ? p.critical_shear_stress * sec.polar_moment / p.bonded_disk_radius
                                         : p.critical_normal_stress * sec.second_moment / p.bonded_disk_radius;
    const Vec3 axis = twist ? Vec3::UnitX() : Vec3::UnitZ();
    const double ramp_time = 0.05;  // s; bond damping only: a global one would take up the moment
    double moment_at = 0.0;
    s.external = [&](double t, std::vector<Sphere>& sp) {
      moment_at = 1.5 * critical_moment * t / ramp_time;
      sp[1].t += moment_at * axis;
    };
    double moment_at_break = -1.0;
    while (s.steps_done * s.dt < ramp_time && s.first_break.step < 0) {
      s.run(1);
      if (s.first_break.step >= 0) moment_at_break = moment_at;
    }
    ASSERT_GE(s.first_break.step, 0) << "the pair did not break";
    EXPECT_EQ(s.first_break.failure, twist ? BondFailure::shear : BondFailure::normal);
    EXPECT_NEAR(moment_at_break / critical_moment, 1.0, 0.01);
    std::printf("%s pair: moment at break / critical = %.5f\n", twist ? "twisted" : "bent", moment_at_break / critical_moment);
  }
}
