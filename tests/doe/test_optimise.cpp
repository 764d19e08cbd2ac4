// Optimum of the table-7 model against scipy SLSQP multi-start (reference script), and
// the tolerance region against an analytic case.
#include <gtest/gtest.h>

#include "flail/doe/csv.hpp"
#include "flail/doe/optimise.hpp"
#include "test_support.hpp"

namespace flail::doe {
namespace {

ResponseSurface table7_model() {
  const auto t = read_csv(test::paper_dir() + "/table7-ccd-results.csv");
  const auto a = t.numeric_column("A"), b = t.numeric_column("B"), c = t.numeric_column("C");
  std::vector<std::vector<double>> runs;
  for (std::size_t i = 0; i < a.size(); ++i) runs.push_back({a[i], b[i], c[i]});
  return fit_response_surface(runs, t.numeric_column("Y_relative_error_pct")).model;
}

void expect_optimum(const Optimum& o, const nlohmann::json& ref) {
  // Optimum value: relative 1e-6. Location: 1e-4 coded units (the optimum of a smooth
  // function is flat, so its location is determined only to ~sqrt(tolerance)).
  EXPECT_TRUE(test::close(o.predicted, ref["value"], 1e-6));
  for (std::size_t j = 0; j < o.coded.size(); ++j) EXPECT_NEAR(o.coded[j], ref["coded"][j].get<double>(), 1e-4) << "factor " << j;
}

TEST(Optimise, Table7MinimumAndMaximumInCube) {
  const auto m = table7_model();
  const auto& ref = test::reference()["table7"]["optimum"];
  expect_optimum(optimise(m, {Goal::Minimise, 0, Region::Cube, 1.0}), ref["min_cube"]);
  expect_optimum(optimise(m, {Goal::Maximise, 0, Region::Cube, 1.0}), ref["max_cube"]);
}

TEST(Optimise, Table7MinimumAndMaximumInSphere) {
  const auto m = table7_model();
  const auto& ref = test::reference()["table7"]["optimum"];
  expect_optimum(optimise(m, {Goal::Minimise, 0, Region::Sphere, 1.682}), ref["min_sphere"]);
  expect_optimum(optimise(m, {Goal::Maximise, 0, Region::Sphere, 1.682}), ref["max_sphere"]);
}

TEST(Optimise, TargetIsHit) {
  const auto m = table7_model();
  const auto o = optimise(m, {Goal::Target, 2.0, Region::Cube, 1.0});
  EXPECT_NEAR(o.predicted, 2.0, 1e-6);
  for (const double v : o.coded) EXPECT_LE(std::abs(v), 1.0 + 1e-9);
}

TEST(Optimise, TargetIsTheReachingPointNearestTheCentre) {
  // y = A + B: the points with y = 1 form the line A + B = 1, whose point nearest the
  // centre is (0.5, 0.5). y = A^2 + B^2 = 0.25: the circle of radius 0.5, every point of it
  // equally near. Tolerance 1e-6 on the coordinates (SLSQP converged to 1e-12).
  ResponseSurface plane;
  plane.factors = 2;
  plane.terms = model_terms(2, ModelOrder::Linear);
  plane.coefficients = {1, 1};
  for (const Region region : {Region::Cube, Region::Sphere}) {
    const auto o = optimise(plane, {Goal::Target, 1.0, region, 1.0});
    EXPECT_NEAR(o.predicted, 1.0, 1e-6);
    ASSERT_EQ(o.coded.size(), 2U);
    EXPECT_NEAR(o.coded[0], 0.5, 1e-6);
    EXPECT_NEAR(o.coded[1], 0.5, 1e-6);
  }
  ResponseSurface bowl;
  bowl.factors = 2;
  bowl.terms = model_terms(2, ModelOrder::Quadratic);
  bowl.coefficients = {0, 0, 0, 1, 1};
  const auto o = optimise(bowl, {Goal::Target, 0.25, Region::Cube, 1.0});
  EXPECT_NEAR(o.predicted, 0.25, 1e-6);
  EXPECT_NEAR(std::hypot(o.coded[0], o.coded[1]), 0.5, 1e-6);
  // Out of reach (y <= 2 in the cube): the corner nearest the target, as before.
  const auto far = optimise(plane, {Goal::Target, 5.0, Region::Cube, 1.0});
  EXPECT_NEAR(far.predicted, 2.0, 1e-9);
}

TEST(Optimise, ToleranceRegionOfAParaboloid) {
  // y = A^2 + B^2: |y - 0| <= 0.25 is the disc of radius 0.5; with a fine grid the
  // fraction of the [-1,1]^2 square is pi 0.25 / 4 = 0.19635.
  ResponseSurface m;
  m.factors = 2;
  m.terms = model_terms(2, ModelOrder::Quadratic);
  m.coefficients = {0, 0, 0, 1, 1};
  const auto r = tolerance_region(m, 0.0, 0.25, Region::Cube, 1.0, 401);
  EXPECT_NEAR(r.fraction, 0.19635, 2e-3);
  ASSERT_EQ(r.coded_min.size(), 2U);
  EXPECT_NEAR(r.coded_min[0], -0.5, 0.006);
  EXPECT_NEAR(r.coded_max[1], 0.5, 0.006);
  EXPECT_EQ(tolerance_region(m, 5.0, 0.1, Region::Cube, 1.0, 11).points_inside, 0U);
}

}  // namespace
}  // namespace flail::doe
