// `flail doe ...` end to end, in process: exit codes, messages, JSON documents, plots.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>

#include "cmd_doe.hpp"
#include "flail/doe/csv.hpp"
#include "flail/doe/plot.hpp"
#include <fmt/format.h>
#include <map>
#include <set>
#include "test_support.hpp"

namespace {

struct Outcome {
  int code = 0;
  std::string out, err;
};

// Parse and run like `flail <args>`; exit code as main() would return it.
Outcome run(std::vector<std::string> args) {
  CLI::App app{"flail", "flail"};
  app.require_subcommand(1);
  flail::cli::add_doe_command(app);
  std::vector<const char*> argv{"flail"};
  for (const auto& a : args) argv.push_back(a.c_str());
  Outcome o;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  } catch (const CLI::ParseError& e) {
    o.code = e.get_exit_code();
  }
  o.out = ::testing::internal::GetCapturedStdout();
  o.err = ::testing::internal::GetCapturedStderr();
  return o;
}

std::string paper(const std::string& f) { return flail::doe::test::paper_dir() + "/" + f; }

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  const auto p = std::filesystem::temp_directory_path() / ("flail_doe_cli_" + name);
  std::ofstream(p) << content;
  return p;
}

bool is_png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(Cli, FitJsonMatchesReference) {
  const auto& ref = flail::doe::test::reference()["polynomial"]["table2"];
  const auto o = run({"doe", "fit", "--csv", paper("table2-bounce-restitution.csv"), "--x", "x1_restitution_glume_steel", "--y",
                      "y1_bounce_height_mm", "--degree", "2", "--target", "23.04", "--verify", "23.91", "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(flail::doe::test::close(j["coefficients"]["x^2"], ref["fits"]["2"]["coefficients"][2]));
  EXPECT_TRUE(flail::doe::test::close(j["r2"], ref["fits"]["2"]["r2"]));
  EXPECT_TRUE(flail::doe::test::close(j["adj_r2"], ref["fits"]["2"]["adj_r2"]));
  ASSERT_EQ(j["inverse_solutions"].size(), 1U);
  EXPECT_TRUE(flail::doe::test::close(j["inverse_solutions"][0], ref["fits"]["2"]["inverse"][0]));
  EXPECT_TRUE(flail::doe::test::close(100.0 * j["verification"]["relative_error"].get<double>(), ref["relative_error_pct"]));
}

TEST(Cli, FitTableIsReadable) {
  const auto o = run({"doe", "fit", "--csv", paper("table3-slope-static-friction.csv"), "--x", "x2_static_friction_glume_steel", "--y",
                      "y2_critical_angle_deg", "--degree", "2", "--target", "32.48"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("R^2 = 0.990259"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("x2_static_friction_glume_steel = 0.614113"), std::string::npos) << o.out;
}

TEST(Cli, AnalyzeJsonMatchesReference) {
  const auto& ref = flail::doe::test::reference()["table7"];
  const auto coded =
      run({"doe", "analyze", "--csv", paper("table7-ccd-results.csv"), "--factors", "A,B,C", "--response", "Y_relative_error_pct", "--json"});
  ASSERT_EQ(coded.code, 0) << coded.err;
  const auto j = nlohmann::json::parse(coded.out);
  for (const auto& [name, value] : ref["coefficients"].items()) EXPECT_TRUE(flail::doe::test::close(j["coefficients"][name], value)) << name;
  for (const char* key : {"r2", "adj_r2", "pred_r2", "adeq_precision"}) EXPECT_TRUE(flail::doe::test::close(j[key], ref[key])) << key;
  EXPECT_TRUE(flail::doe::test::close(j["lack_of_fit"]["p"], ref["lack_of_fit"]["p"]));
  bool saw_b = false;
  for (const auto& row : j["anova"])
    if (row["source"] == "B") {
      saw_b = true;
      EXPECT_TRUE(flail::doe::test::close(row["p"], ref["anova"]["B"]["p"]));
    }
  EXPECT_TRUE(saw_b);
  EXPECT_TRUE(j["anova"].back()["f"].is_null());  // Cor Total has no test
  EXPECT_TRUE(flail::doe::test::close(j["optimum"]["predicted"], ref["optimum"]["min_cube"]["value"]));
}

TEST(Cli, AnalyzeActualUnitsGiveTheCodedModel) {
  // Table 7 rewritten in actual units (via table 6's +-1 levels) must give the same model.
  std::string csv = "X1,X2,X3,Y\n";
  const auto t = flail::doe::read_csv(paper("table7-ccd-results.csv"));
  const auto a = t.numeric_column("A"), b = t.numeric_column("B"), c = t.numeric_column("C"), y = t.numeric_column("Y_relative_error_pct");
  for (std::size_t i = 0; i < a.size(); ++i)
    csv += fmt::format("{:.17g},{:.17g},{:.17g},{}\n", 0.25 + 0.03 * a[i], 0.95 + 0.06 * b[i], 0.06 + 0.003 * c[i], y[i]);
  const auto path = temp_file("actual.csv", csv);
  const auto o = run({"doe", "analyze", "--csv", path.string(), "--factors", "X1,X2,X3", "--response", "Y", "--json", "--range", "X1:0.22:0.28",
                      "--range", "X2:0.89:1.01", "--range", "X3:0.057:0.063"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  const auto& ref = flail::doe::test::reference()["table7"];
  EXPECT_TRUE(flail::doe::test::close(j["coefficients"]["BC"], ref["coefficients"]["BC"], 1e-6));
  EXPECT_TRUE(flail::doe::test::close(j["optimum"]["actual"]["X2"], 0.95 + 0.06 * ref["optimum"]["min_cube"]["coded"][1].get<double>(), 1e-6));
}

TEST(Cli, BadInputExitsWithCode2AndNamesFileRowColumn) {
  const auto bad = temp_file("bad.csv", "x,y\n0.4,18.2\n0.45,oops\n0.5,27\n0.55,32\n");
  auto o = run({"doe", "fit", "--csv", bad.string(), "--x", "x", "--y", "y", "--degree", "2"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find(bad.string() + ":3:2"), std::string::npos) << o.err;

  o = run({"doe", "fit", "--csv", paper("table2-bounce-restitution.csv"), "--x", "nope", "--y", "y", "--degree", "2"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("no column named 'nope'"), std::string::npos) << o.err;

  o = run({"doe", "fit", "--csv", paper("table2-bounce-restitution.csv"), "--x", "x1_restitution_glume_steel", "--y", "y1_bounce_height_mm",
           "--degree", "4"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("too few points"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("table2-bounce-restitution.csv"), std::string::npos) << o.err;

  const auto singular = temp_file("singular.csv", "A,B,Y\n-1,-1,1\n1,-1,2\n-1,1,3\n1,1,4\n0,0,2\n0,0,2.1\n0,0,1.9\n");
  o = run({"doe", "analyze", "--csv", singular.string(), "--factors", "A,B", "--response", "Y"});
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("singular design"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(singular.string()), std::string::npos) << o.err;

  o = run({"doe", "analyze", "--csv", "/nonexistent.csv", "--factors", "A", "--response", "Y"});
  EXPECT_EQ(o.code, 2);
}

TEST(Cli, DesignCcdJsonWithSeededOrder) {
  const auto o = run({"doe", "design", "ccd", "--k", "3", "--centre", "9", "--alpha", "1.682", "--seed", "7", "--factor", "X1:0.22:0.28", "--factor",
                      "X2:0.89:1.01", "--factor", "X3:0.057:0.063", "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["runs"].size(), 23U);
  const auto again = nlohmann::json::parse(run({"doe", "design", "ccd", "--k", "3", "--centre", "9", "--alpha", "1.682", "--seed", "7", "--factor",
                                                "X1:0.22:0.28", "--factor", "X2:0.89:1.01", "--factor", "X3:0.057:0.063", "--json"})
                                               .out);
  EXPECT_EQ(j, again);
  std::set<int> std_orders;
  for (const auto& r : j["runs"]) {
    std_orders.insert(r["std_order"].get<int>());
    if (r["type"] == "axial" && r["coded"]["X1"].get<double>() > 1.0) {
      EXPECT_NEAR(r["actual"]["X1"].get<double>(), 0.30046, 1e-9);
    }
  }
  EXPECT_EQ(std_orders.size(), 23U);
  EXPECT_EQ(run({"doe", "design", "bbd", "--k", "2"}).code, 2);
  EXPECT_EQ(run({"doe", "design", "ccd", "--alpha", "wide"}).code, 2);
}

TEST(Cli, PaperReportFlagsTheStudysErrors) {
  const auto o = run({"doe", "paper-report", "--data", flail::doe::test::paper_dir(), "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  std::map<std::string, std::string> verdict;
  for (const auto& f : j["figures"]) verdict[f["table"].get<std::string>() + "|" + f["quantity"].get<std::string>()] = f["verdict"];
  EXPECT_EQ(verdict.at("Table 2 / Eq. y1|coefficient of x^2"), "agrees");
  EXPECT_EQ(verdict.at("Table 2 / Eq. y1|R^2"), "DIFFERS");  // 0.9975 printed, 0.99946 true
  EXPECT_EQ(verdict.at("Table 2 / Eq. y1|x giving target 23.04 (fitted equation)"), "DIFFERS");
  EXPECT_EQ(verdict.at("Table 3 / Eq. y2|coefficient of x^2"), "DIFFERS");
  EXPECT_EQ(verdict.at("Table 4 / Eq. y3|R^2"), "agrees");
  EXPECT_EQ(verdict.at("Eq. Y (sec. 3.2.2)|R^2"), "DIFFERS");  // 0.94 printed, 0.489 true
  EXPECT_EQ(verdict.at("Table 8|Model sum of squares"), "agrees");
  EXPECT_EQ(verdict.at("Table 8|Model p"), "DIFFERS");
  EXPECT_EQ(verdict.at("Table 8|Lack of Fit F"), "agrees");
  EXPECT_EQ(verdict.at("Table 8|Lack of Fit p"), "DIFFERS");
  EXPECT_EQ(verdict.at("Table 5|Y % group D"), "agrees");
  EXPECT_EQ(run({"doe", "paper-report", "--data", "/nonexistent"}).code, 2);
}

TEST(Cli, PlotsArePngWhenGnuplotIsAvailable) {
  if (!flail::doe::gnuplot_available()) GTEST_SKIP() << "gnuplot with a PNG terminal not installed";
  const auto dir = std::filesystem::temp_directory_path() / "flail_doe_cli_plots";
  std::filesystem::remove_all(dir);
  auto o = run({"doe", "fit", "--csv", paper("table4-slope-rolling-friction.csv"), "--x", "x3_rolling_friction_glume_steel", "--y",
                "y3_critical_angle_deg", "--degree", "2", "--target", "2.78", "--plot", (dir / "fit.png").string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(is_png(dir / "fit.png"));
  o = run({"doe", "analyze", "--csv", paper("table7-ccd-results.csv"), "--factors", "A,B,C", "--response", "Y_relative_error_pct", "--plot-dir",
           dir.string()});
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* f : {"contour_AB.png", "contour_AC.png", "contour_BC.png"}) EXPECT_TRUE(is_png(dir / f)) << f;
}

TEST(Plot, ARelativeOutputPathLandsWhereTheCallerMeantIt) {
  // gnuplot runs in a temporary folder; a relative output path once landed (and failed) there.
  if (!flail::doe::gnuplot_available()) GTEST_SKIP() << "gnuplot with a PNG terminal not installed";
  const auto dir = std::filesystem::temp_directory_path() / "flail_doe_relative_plot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  const auto outcome =
      flail::doe::plot_with_gnuplot("plot 'data.dat' using 1:2 with lines notitle\n", "0 0\n1 1\n", std::filesystem::path("figures") / "line.png");
  std::filesystem::current_path(previous);
  EXPECT_TRUE(outcome.written) << outcome.message;
  EXPECT_TRUE(is_png(dir / "figures" / "line.png"));
}

}  // namespace
