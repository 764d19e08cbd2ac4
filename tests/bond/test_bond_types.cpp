// Bond types: validation messages, resolution of the bonded disk radius, the type table, and
// the critical time step checked against the actual stability limit of velocity Verlet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "flail/bond/bond_types.hpp"
#include "flail/core/error.hpp"

using namespace flail;
using namespace flail::bond;

namespace {

BondType stem() {
  BondType t;
  t.name = "stem";
  t.normal_stiffness_per_area = 5e10;
  t.shear_stiffness_per_area = 2e10;
  t.critical_normal_stress = 2e6;
  t.critical_shear_stress = 1e6;
  t.bonded_disk_scale = 0.8;
  return t;
}

std::string message_of(const BondType& t) {
  try {
    validate(t);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BondType, ValidTypePasses) {
  EXPECT_NO_THROW(validate(stem()));
  BondType unbreakable = stem();
  unbreakable.critical_normal_stress = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(validate(unbreakable));
}

TEST(BondType, MessagesNameTheParameterAndRange) {
  BondType t = stem();
  t.normal_stiffness_per_area = -1;
  std::string m = message_of(t);
  EXPECT_NE(m.find("'stem'"), std::string::npos) << m;
  EXPECT_NE(m.find("normal_stiffness_per_area"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;

  t = stem();
  t.shear_stiffness_per_area = std::nan("");
  EXPECT_NE(message_of(t).find("shear_stiffness_per_area"), std::string::npos);
  t = stem();
  t.critical_shear_stress = std::nan("");
  EXPECT_NE(message_of(t).find("critical_shear_stress"), std::string::npos);
  t = stem();
  t.critical_shear_stress = 0;  // zero strength: allowed, breaks at its first pass
  EXPECT_EQ(message_of(t), "");
  t = stem();
  t.critical_normal_stress = -5;
  EXPECT_NE(message_of(t).find("critical_normal_stress"), std::string::npos);
  t = stem();
  t.bonded_disk_scale = 1.5;
  m = message_of(t);
  EXPECT_NE(m.find("bonded_disk_scale"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1]"), std::string::npos) << m;
  t = stem();
  t.bonded_disk_radius = 1e-3;  // both given
  EXPECT_NE(message_of(t).find("exactly one"), std::string::npos);
  t = stem();
  t.bonded_disk_scale = 0;  // neither given
  EXPECT_NE(message_of(t).find("exactly one"), std::string::npos);
  t = stem();
  t.damping_ratio = 2;
  EXPECT_NE(message_of(t).find("damping_ratio"), std::string::npos);
  t = stem();
  t.name = "";
  EXPECT_NE(message_of(t).find("name"), std::string::npos);
}

TEST(BondType, ResolvesDiskRadiusAbsoluteOrScaled) {
  BondType t = stem();
  EXPECT_DOUBLE_EQ(resolve(t, 2e-3, 1.5e-3).bonded_disk_radius, 0.8 * 1.5e-3);
  t.bonded_disk_scale = 0;
  t.bonded_disk_radius = 0.7e-3;
  const BondParameters p = resolve(t, 2e-3, 1.5e-3);
  EXPECT_DOUBLE_EQ(p.bonded_disk_radius, 0.7e-3);
  EXPECT_DOUBLE_EQ(p.normal_stiffness_per_area, t.normal_stiffness_per_area);
  EXPECT_DOUBLE_EQ(p.critical_shear_stress, t.critical_shear_stress);
}

TEST(BondType, TableLooksUpByNameAndRejectsDuplicates) {
  BondTypeTable table;
  EXPECT_EQ(table.add(stem()), 0u);
  BondType grain = stem();
  grain.name = "glume_grain";
  EXPECT_EQ(table.add(grain), 1u);
  EXPECT_EQ(table.index_of("glume_grain"), 1u);
  EXPECT_THROW(table.add(stem()), InputError);
  try {
    table.index_of("rachis");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stem, glume_grain"), std::string::npos) << e.what();
  }
  BondType bad = stem();
  bad.name = "bad";
  bad.normal_stiffness_per_area = 0;
  EXPECT_THROW(table.add(bad), InputError);
}

namespace {

enum class Mode { axial, shear_bending, twisting };

// Free pair joined by one undamped bond, integrated by velocity Verlet at step dt from a small
// perturbation of one mode family; returns the growth of the kinetic energy (max over 4000
// steps over the max of the first 20). An unstable run overflows the stresses and so breaks
// the bond: the growth then stays at the (huge) value reached.
double growth(const BondParameters& p, double r_i, double r_j, Mode mode, double dt) {
  const double rho = 1000.0;
  const double m_i = 4.0 / 3.0 * pi * r_i * r_i * r_i * rho, m_j = 4.0 / 3.0 * pi * r_j * r_j * r_j * rho;
  const double in_i = 0.4 * m_i * r_i * r_i, in_j = 0.4 * m_j * r_j * r_j;
  Vec3 x[2] = {Vec3(r_i + r_j, 0, 0), Vec3::Zero()};
  Vec3 v[2] = {Vec3::Zero(), Vec3::Zero()}, w[2] = {Vec3::Zero(), Vec3::Zero()};
  const double m[2] = {m_i, m_j}, in[2] = {in_i, in_j};
  BondState st = form_bond(x[0], x[1]);
  const double a = 1e-9 * (r_i + r_j);  // amplitude: linear range
  if (mode == Mode::axial) {
    x[0].x() += a;
  } else if (mode == Mode::shear_bending) {
    x[0].y() += a;
    w[0].z() = 3e3 * a / r_i;
    w[1].z() = -1e3 * a / r_j;
  } else {
    w[0].x() = 1e4 * a / r_i;
  }
  Vec3 f[2], t[2];
  auto forces = [&] {
    BondPair k{x[0], x[1], v[0], v[1], w[0], w[1], r_i, r_j, 0.0, 0.0};
    const BondResult r = parallel_bond(p, k, dt, st);
    f[0] = r.force_i;
    f[1] = r.force_j;
    t[0] = r.torque_i;
    t[1] = r.torque_j;
  };
  auto kinetic = [&] {
    double e = 0.0;
    for (int s = 0; s < 2; ++s) e += m[s] * v[s].squaredNorm() + in[s] * w[s].squaredNorm();
    return e;
  };
  forces();
  double start = 0.0, end = 0.0;
  for (int n = 0; n < 4000; ++n) {
    for (int s = 0; s < 2; ++s) {
      v[s] += 0.5 * dt / m[s] * f[s];
      w[s] += 0.5 * dt / in[s] * t[s];
      x[s] += dt * v[s];
    }
    forces();
    for (int s = 0; s < 2; ++s) {
      v[s] += 0.5 * dt / m[s] * f[s];
      w[s] += 0.5 * dt / in[s] * t[s];
    }
    const double e = kinetic();
    if (!std::isfinite(e)) break;
    if (n < 20) start = std::max(start, e);  // 20 steps: several periods of every mode
    end = std::max(end, e);
  }
  return end / start;
}

}  // namespace

// Each mode's critical step is the true stability limit: 2 % below it the pair stays bounded,
// 2 % above it that mode grows without bound.
TEST(BondTimeStep, IsTheStabilityLimitOfEachMode) {
  BondParameters p;
  p.normal_stiffness_per_area = 1e10;
  p.shear_stiffness_per_area = 4e9;
  p.critical_normal_stress = p.critical_shear_stress = 1e300;
  p.bonded_disk_radius = 0.6e-3;
  const double r_i = 1.3e-3, r_j = 0.8e-3;  // unequal: shear and bending couple
  const double rho = 1000.0;
  const double m_i = 4.0 / 3.0 * pi * r_i * r_i * r_i * rho, m_j = 4.0 / 3.0 * pi * r_j * r_j * r_j * rho;
  const BondTimeStep ts = bond_critical_time_step(p, m_i, m_j, 0.4 * m_i * r_i * r_i, 0.4 * m_j * r_j * r_j, r_i, r_j, r_i + r_j);
  EXPECT_EQ(ts.critical, std::min({ts.axial, ts.shear_bending, ts.twisting}));
  const std::pair<Mode, double> modes[] = {{Mode::axial, ts.axial}, {Mode::shear_bending, ts.shear_bending}, {Mode::twisting, ts.twisting}};
  for (const auto& [mode, limit] : modes) {
    const double below = growth(p, r_i, r_j, mode, 0.98 * limit);
    const double above = growth(p, r_i, r_j, mode, 1.02 * limit);
    EXPECT_LT(below, 100.0) << "mode " << static_cast<int>(mode);
    EXPECT_GT(above, 1e6) << "mode " << static_cast<int>(mode);
    std::printf("mode %d: dt_crit = %.4g s, growth at 0.98 dt_crit = %.3g, at 1.02 dt_crit = %.3g\n", static_cast<int>(mode), limit, below, above);
  }
  // Damping lowers the limit: 2/w (sqrt(1 + zeta^2) - zeta).
  p.damping_ratio = 0.5;
  const BondTimeStep damped = bond_critical_time_step(p, m_i, m_j, 0.4 * m_i * r_i * r_i, 0.4 * m_j * r_j * r_j, r_i, r_j, r_i + r_j);
  EXPECT_NEAR(damped.axial / ts.axial, std::sqrt(1.25) - 0.5, 1e-12);
}

// physics.md §3.10 example: Sn = 1e9 N/m^3, R_B = 1 mm, R = 1.5 mm, rho = 300 kg/m^3:
// 2 sqrt(m*/k_ax) = 5.2e-5 s.
TEST(BondTimeStep, MatchesTheReferenceExample) {
  BondParameters p;
  p.normal_stiffness_per_area = 1e9;
  p.shear_stiffness_per_area = 1e9;
  p.bonded_disk_radius = 1e-3;
  const double r = 1.5e-3, m = 4.0 / 3.0 * pi * r * r * r * 300.0;
  const BondTimeStep ts = bond_critical_time_step(p, m, m, 0.4 * m * r * r, 0.4 * m * r * r, r, r, 2 * r);
  EXPECT_NEAR(ts.axial, 5.2e-5, 0.05e-5);
}
