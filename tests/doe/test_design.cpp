// Designs: structure, the defining properties (orthogonality, rotatability), coded/actual
// mapping against the study's table 6, and the seeded run order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "flail/doe/csv.hpp"
#include "flail/doe/design.hpp"
#include "flail/doe/error.hpp"
#include "test_support.hpp"

namespace flail::doe {
namespace {

TEST(Design, SingleFactorLevelsOfTables2to4) {
  const auto e = single_factor_levels(0.40, 0.60, 0.05);
  ASSERT_EQ(e.size(), 5U);
  EXPECT_NEAR(e[4], 0.60, 1e-15);
  EXPECT_EQ(single_factor_levels(0.030, 0.050, 0.005).size(), 5U);
  EXPECT_THROW((void)single_factor_levels(0.4, 0.6, -0.05), InputError);
}

TEST(Design, SteepestAscentReproducesTable5) {
  const auto t = read_csv(test::paper_dir() + "/table5-steepest-ascent.csv");
  const auto path = steepest_ascent_path({0.20, 0.85, 0.055}, {0.05, 0.05, 0.005}, 5);
  const auto x1 = t.numeric_column("X1_restitution"), x3 = t.numeric_column("X3_rolling_friction");
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(path[i][0], x1[i], 1e-12);
    EXPECT_NEAR(path[i][2], x3[i], 1e-12);
  }
}

TEST(Design, RotatableCcdStructureAndMoments) {
  const auto d = central_composite(3, {Alpha::Rotatable, 0.0, 6});
  EXPECT_EQ(d.runs(), 8U + 6U + 6U);
  const double alpha = std::pow(8.0, 0.25);
  EXPECT_NEAR(ccd_alpha(3, {}), 1.681792830507429, 1e-15);
  // Rotatability (Box & Hunter 1957): pure fourth moment = 3 x mixed fourth moment,
  // sum x_i^4 = 3 sum x_i^2 x_j^2 over the runs.
  double m4 = 0.0, m22 = 0.0;
  for (const auto& x : d.coded) {
    m4 += std::pow(x[0], 4);
    m22 += x[0] * x[0] * x[1] * x[1];
  }
  EXPECT_NEAR(m4, 3.0 * m22, 1e-12);
  EXPECT_EQ(std::count(d.type.begin(), d.type.end(), PointType::Axial), 6);
  EXPECT_NEAR(*std::max_element(d.coded[8].begin(), d.coded[8].end(), [](double a, double b) { return std::abs(a) < std::abs(b); }) * -1.0, alpha,
              1e-15);
  // Standard order: A alternates fastest.
  EXPECT_EQ(d.coded[0], (std::vector<double>{-1, -1, -1}));
  EXPECT_EQ(d.coded[1], (std::vector<double>{1, -1, -1}));
}

TEST(Design, FaceCentredAndGivenAlpha) {
  EXPECT_DOUBLE_EQ(central_composite(2, {Alpha::FaceCentred, 0, 1}).coded[4][0], -1.0);
  EXPECT_DOUBLE_EQ(central_composite(3, {Alpha::Given, 1.682, 9}).coded[9][0], 1.682);
  EXPECT_EQ(central_composite(3, {Alpha::Given, 1.682, 9}).runs(), 23U);  // the study's CCD
  EXPECT_THROW((void)central_composite(3, {Alpha::Given, -1.0, 1}), InputError);
}

TEST(Design, BoxBehnken) {
  const auto d = box_behnken(3, 3);
  EXPECT_EQ(d.runs(), 15U);
  std::set<std::vector<double>> distinct(d.coded.begin(), d.coded.end());
  EXPECT_EQ(distinct.size(), 13U);
  for (std::size_t i = 0; i < 12; ++i)  // each edge point has exactly one factor at 0
    EXPECT_EQ(std::count(d.coded[i].begin(), d.coded[i].end(), 0.0), 1);
  EXPECT_EQ(box_behnken(4, 0).runs(), 24U);
  EXPECT_EQ(box_behnken(5, 0).runs(), 40U);
  EXPECT_THROW((void)box_behnken(2, 1), InputError);
}

class PlackettBurman : public ::testing::TestWithParam<std::size_t> {};
TEST_P(PlackettBurman, ColumnsAreBalancedAndOrthogonal) {
  const std::size_t n = GetParam();
  const auto d = plackett_burman(n - 1);
  ASSERT_EQ(d.runs(), n);
  for (std::size_t i = 0; i < n - 1; ++i) {
    double sum = 0.0;
    for (const auto& x : d.coded) sum += x[i];
    EXPECT_EQ(sum, 0.0) << "column " << i;
    for (std::size_t j = i + 1; j < n - 1; ++j) {
      double dot = 0.0;
      for (const auto& x : d.coded) dot += x[i] * x[j];
      EXPECT_EQ(dot, 0.0) << "columns " << i << "," << j;
    }
  }
}
INSTANTIATE_TEST_SUITE_P(AllSizes, PlackettBurman, ::testing::Values(4, 8, 12, 16, 20, 24));

TEST(Design, PlackettBurmanPicksSmallestSize) {
  EXPECT_EQ(plackett_burman(7).runs(), 8U);
  EXPECT_EQ(plackett_burman(8).runs(), 12U);
  EXPECT_THROW((void)plackett_burman(24), InputError);
}

TEST(Design, CodedActualMappingReproducesTable6) {
  const auto t = read_csv(test::paper_dir() + "/table6-ccd-coding.csv");
  const auto code = t.numeric_column("code");
  const std::vector<std::string> cols{"X1_restitution", "X2_static_friction", "X3_rolling_friction"};
  const std::vector<Factor> factors{{"X1", 0.22, 0.28}, {"X2", 0.89, 1.01}, {"X3", 0.057, 0.063}};
  for (std::size_t j = 0; j < 3; ++j) {
    const auto actual = t.numeric_column(cols[j]);
    for (std::size_t i = 0; i < code.size(); ++i) {
      // The study prints actual levels rounded to 2 (X3: 3) decimals.
      const double tol = j == 2 ? 0.0005 : 0.005;
      EXPECT_NEAR(factors[j].to_actual(code[i]), actual[i], tol) << cols[j] << " code " << code[i];
      EXPECT_NEAR(factors[j].to_coded(factors[j].to_actual(code[i])), code[i], 1e-12);
    }
  }
  EXPECT_THROW((void)to_actual(central_composite(2, {}), factors), InputError);
}

TEST(Design, RandomisedOrderIsASeededPermutation) {
  const auto a = randomised_order(23, 42), b = randomised_order(23, 42), c = randomised_order(23, 43);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  auto sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(sorted[i], i);
  // Pinned values: std::mt19937_64 is fully specified by the standard and the bounded draw
  // and shuffle are our own, so this order must be the same with every compiler and
  // library (it would change if someone switched to std::shuffle/uniform_int_distribution).
  EXPECT_EQ(randomised_order(8, 1), (std::vector<std::size_t>{4, 6, 3, 5, 1, 7, 2, 0}));
}

}  // namespace
}  // namespace flail::doe
