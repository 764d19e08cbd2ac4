// Mass properties of multi-sphere bodies against analytic values: one sphere (I = 2/5 m R^2),
// disjoint spheres (parallel axis theorem), overlapping spheres (lens volume; for centres on a
// line, the exact axisymmetric integrals), and the principal body frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "flail/core/error.hpp"
#include "flail/rigid/mass_properties.hpp"

using namespace flail;
using namespace flail::rigid;

namespace {

constexpr double density = 1300.0;  // kg/m^3
constexpr double tol = 2e-4;  // relative, at the default resolution (64 cells per radius)

// Exact mass properties of spheres whose centres lie on one line (unit `axis` through `base`):
// every cross-section is a set of concentric disks, so the union's section is the largest
// disk, rho(s) = max_k sqrt(r_k^2 - (s - s_k)^2), and the integrals are one-dimensional.
// Integrated piecewise (breaks at the ends and the pairwise switch points) by Simpson's rule.
struct AxisymmetricReference {
  double volume = 0, axial_centre = 0, axial_inertia = 0, transverse_inertia = 0;
};

AxisymmetricReference collinear_reference(const std::vector<double>& s_centre, const std::vector<double>& r) {
  auto section_sq = [&](double s) {
    double best = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) best = std::max(best, r[k] * r[k] - (s - s_centre[k]) * (s - s_centre[k]));
    return best;
  };
  std::vector<double> breaks;
  for (std::size_t k = 0; k < r.size(); ++k) {
    breaks.push_back(s_centre[k] - r[k]);
    breaks.push_back(s_centre[k] + r[k]);
    for (std::size_t l = k + 1; l < r.size(); ++l) {
      breaks.push_back((r[k] * r[k] - r[l] * r[l] + s_centre[l] * s_centre[l] - s_centre[k] * s_centre[k]) / (2 * (s_centre[l] - s_centre[k])));
    }
  }
  std::sort(breaks.begin(), breaks.end());
  auto integrate = [&](auto&& f) {
    double sum = 0.0;
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      const int n = 400;
      const double h = (breaks[b + 1] - breaks[b]) / n;
      if (h <= 0) continue;
      for (int q = 0; q < n; ++q) {
        const double a = breaks[b] + q * h;
        sum += h / 6 * (f(a) + 4 * f(a + h / 2) + f(a + h));
      }
    }
    return sum;
  };
  AxisymmetricReference ref;
  ref.volume = integrate([&](double s) { return pi * section_sq(s); });
  ref.axial_centre = integrate([&](double s) { return pi * section_sq(s) * s; }) / ref.volume;
  const double c = ref.axial_centre;
  ref.axial_inertia = density * integrate([&](double s) { return pi * std::pow(section_sq(s), 2) / 2; });
  ref.transverse_inertia = density * integrate([&](double s) {
                             const double a2 = section_sq(s);
                             return pi * a2 * a2 / 4 + pi * a2 * (s - c) * (s - c);
                           });
  return ref;
}

// Collinear spheres along an oblique axis; the computed tensor is compared with the exact
// one, R diag(I_t, I_t, I_a) R^T.
void check_collinear(const std::vector<double>& s_centre, const std::vector<double>& r, double tolerance) {
  const Vec3 axis = Vec3(1, 2, -0.7).normalized();
  const Vec3 base(0.01, -0.02, 0.005);
  std::vector<MemberSphere> spheres;
  for (std::size_t k = 0; k < r.size(); ++k) spheres.push_back({base + s_centre[k] * axis, r[k]});
  const MassProperties mp = multi_sphere_mass_properties(spheres, density);
  const AxisymmetricReference ref = collinear_reference(s_centre, r);
  EXPECT_NEAR(mp.volume / ref.volume, 1.0, tolerance);
  EXPECT_NEAR(mp.mass / (density * ref.volume), 1.0, tolerance);
  const double size = r[0];
  EXPECT_LT((mp.centre_of_mass - (base + ref.axial_centre * axis)).norm(), tolerance * size);
  const Eigen::Matrix3d exact =
      ref.transverse_inertia * Eigen::Matrix3d::Identity() + (ref.axial_inertia - ref.transverse_inertia) * axis * axis.transpose();
  EXPECT_LT((mp.inertia - exact).norm() / exact.norm(), tolerance);
  std::printf("collinear %zu spheres: volume error %.2e, inertia error %.2e\n", r.size(), mp.volume / ref.volume - 1,
              (mp.inertia - exact).norm() / exact.norm());
}

}  // namespace

TEST(MassProperties, SingleSphereIsTwoFifthsMR2) {
  const double r = 1.7e-3;
  const std::vector<MemberSphere> one{{Vec3(0.3, -0.1, 0.2), r}};
  const MassProperties mp = multi_sphere_mass_properties(one, density);
  const double volume = 4.0 / 3.0 * pi * r * r * r;
  const double m = density * volume;
  EXPECT_NEAR(mp.volume / volume, 1.0, tol);
  EXPECT_NEAR(mp.mass / m, 1.0, tol);
  EXPECT_LT((mp.centre_of_mass - one[0].centre).norm(), 1e-6 * r);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mp.principal_moments[k] / (0.4 * m * r * r), 1.0, tol);
  const Eigen::Matrix3d off = mp.inertia - Eigen::Matrix3d(mp.inertia.diagonal().asDiagonal());
  EXPECT_LT(off.norm(), 1e-6 * 0.4 * m * r * r);
  std::printf("single sphere: volume error %.2e, moment error %.2e\n", mp.volume / volume - 1, mp.principal_moments[0] / (0.4 * m * r * r) - 1);
}

TEST(MassProperties, LensVolume) {
  const double r = 1.0;
  EXPECT_DOUBLE_EQ(lens_volume(r, r, 2.0), 0.0);
  EXPECT_NEAR(lens_volume(r, r, 0.0), 4.0 / 3.0 * pi, 1e-12);
  EXPECT_NEAR(lens_volume(2.0, 0.5, 1.0), 4.0 / 3.0 * pi * 0.125, 1e-12);  // contained
  // Equal spheres: lens = 2 caps of height h = r - d/2, cap = pi h^2 (3r - h) / 3.
  const double d = 1.2, h = r - d / 2;
  EXPECT_NEAR(lens_volume(r, r, d), 2 * pi * h * h * (3 * r - h) / 3, 1e-12);
  // Unequal: the union volume from the exact axisymmetric integral.
  const AxisymmetricReference ref = collinear_reference({0.0, 1.1}, {1.0, 0.6});
  EXPECT_NEAR(4.0 / 3.0 * pi * (1.0 + 0.216) - lens_volume(1.0, 0.6, 1.1), ref.volume, 1e-9);
}

// Two equal spheres overlapping (centre distance 1.2 R): volume = 2 V - lens, and the exact
// inertia of the union.
TEST(MassProperties, TwoOverlappingEqualSpheres) {
  const double r = 1e-3, d = 1.2e-3;
  const std::vector<MemberSphere> pair{{Vec3(0, 0, 0), r}, {Vec3(d, 0, 0), r}};
  const MassProperties mp = multi_sphere_mass_properties(pair, density);
  const double union_volume = 2 * 4.0 / 3.0 * pi * r * r * r - lens_volume(r, r, d);
  EXPECT_NEAR(mp.volume / union_volume, 1.0, tol);
  EXPECT_LT((mp.centre_of_mass - Vec3(d / 2, 0, 0)).norm(), tol * r);
  check_collinear({0.0, d}, {r, r}, tol);
}

// Three unequal spheres in a row, the outer two overlapping each other too (triple overlap).
TEST(MassProperties, ThreeCollinearSpheresWithTripleOverlap) { check_collinear({0.0, 0.7e-3, 1.2e-3}, {1e-3, 0.8e-3, 0.9e-3}, tol); }

// Disjoint spheres: sum of spheres plus the parallel axis terms, exactly.
TEST(MassProperties, DisjointSpheresFollowTheParallelAxisTheorem) {
  const double r = 1e-3;
  const std::vector<MemberSphere> two{{Vec3(0, 0, 0), r}, {Vec3(0, 3e-3, 0), r}};
  const MassProperties mp = multi_sphere_mass_properties(two, density);
  const double m = density * 4.0 / 3.0 * pi * r * r * r;
  const double own = 0.4 * m * r * r, offset = m * 1.5e-3 * 1.5e-3;
  EXPECT_NEAR(mp.inertia(1, 1) / (2 * own), 1.0, tol);
  EXPECT_NEAR(mp.inertia(0, 0) / (2 * own + 2 * offset), 1.0, tol);
  EXPECT_NEAR(mp.inertia(2, 2) / (2 * own + 2 * offset), 1.0, tol);
}

// An 8-sphere "grain": the principal frame diagonalises the tensor, is right-handed, maps the
// body-frame member positions back onto the input centres, and does not depend on how the
// input is rotated.
TEST(MassProperties, PrincipalFrameOfAnEightSphereGrain) {
  std::vector<MemberSphere> grain;
  for (int k = 0; k < 8; ++k) {
    const double s = (k - 3.5) * 0.5e-3;  // along the grain's long axis
    const double r = 1.2e-3 * std::sqrt(1.0 - std::pow(s / 2.4e-3, 2));
    grain.push_back({Vec3(s, 0.1e-3 * std::sin(k), 0.3e-3 * (k % 2)), r});
  }
  const MassProperties mp = multi_sphere_mass_properties(grain, density);
  EXPECT_LE(mp.principal_moments[0], mp.principal_moments[1]);
  EXPECT_LE(mp.principal_moments[1], mp.principal_moments[2]);
  EXPECT_NEAR(mp.principal_axes.determinant(), 1.0, 1e-12);
  const Eigen::Matrix3d body = mp.principal_axes.transpose() * mp.inertia * mp.principal_axes;
  EXPECT_LT((body - Eigen::Matrix3d(mp.principal_moments.asDiagonal())).norm(), 1e-9 * body.norm());
  ASSERT_EQ(mp.member_positions_body.size(), grain.size());
  for (std::size_t k = 0; k < grain.size(); ++k) {
    EXPECT_LT((mp.centre_of_mass + mp.orientation * mp.member_positions_body[k] - grain[k].centre).norm(), 1e-12);
  }
  // The long axis (x) has the smallest moment.
  EXPECT_GT(std::abs(mp.principal_axes.col(0).x()), 0.99);

  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3(0.2, -1, 0.4).normalized()).toRotationMatrix();
  std::vector<MemberSphere> turned = grain;
  for (auto& s : turned) s.centre = rot * s.centre;
  const MassProperties mt = multi_sphere_mass_properties(turned, density);
  EXPECT_NEAR(mt.volume / mp.volume, 1.0, tol);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mt.principal_moments[k] / mp.principal_moments[k], 1.0, 2 * tol);
  EXPECT_LT((mt.centre_of_mass - rot * mp.centre_of_mass).norm(), tol * 1e-3);
}

TEST(MassProperties, ErrorsNameTheProblem) {
  EXPECT_THROW(multi_sphere_mass_properties({}, density), InputError);
  const std::vector<MemberSphere> bad{{Vec3::Zero(), -1.0}};
  EXPECT_THROW(multi_sphere_mass_properties(bad, density), InputError);
  const std::vector<MemberSphere> good{{Vec3::Zero(), 1.0}};
  EXPECT_THROW(multi_sphere_mass_properties(good, 0.0), InputError);
  EXPECT_THROW(multi_sphere_mass_properties(good, density, 1), InputError);
}
