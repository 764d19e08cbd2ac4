// The threshing rig and the glume-bond campaign (docs/calibration.md §8): the campaign file
// (rig, factors, log-spaced levels, drum-speed sweep, errors with file:line), the rig's
// scenario (factors and overrides reach the bonds and the drum), the log-scale fit and the
// sweep statistics on known data, and the CI campaign end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "flail/calib/campaign.hpp"
#include "flail/calib/report.hpp"
#include "flail/calib/runner.hpp"
#include "flail/calib/share.hpp"
#include "test_files.hpp"
#include "flail/core/error.hpp"
#include "flail/doe/csv.hpp"

namespace fs = std::filesystem;
using namespace flail;
using namespace flail::calib;

namespace {

const std::string ci_campaign = std::string(FLAIL_SOURCE_DIR) + "/scenarios/threshing/calibrate-glume-bond-ci.yaml";
const std::string study_campaign = std::string(FLAIL_SOURCE_DIR) + "/scenarios/threshing/calibrate-glume-bond.yaml";

using flail::calib::test::write;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / fmt::format("flail_tcal_{}_{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

// A campaign text in the scenarios/threshing folder (its scenario path is relative to it).
std::string campaign_text(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string s = read_text(ci_campaign);
  for (const auto& [from, to] : edits) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  }
  return s;
}

// Reads a campaign text as if it were the file scenarios/threshing/<name>.
Campaign read_here(const std::string& text, const std::string& name = "bad.yaml") {
  return read_campaign_string(text, std::string(FLAIL_SOURCE_DIR) + "/scenarios/threshing/" + name);
}

std::string error_of(const std::string& text) {
  try {
    (void)read_here(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Least squares y = c0 + c1 x + ... + cd x^d by the normal equations (x scaled to [0, 1]),
// independent of the DOE library, for the recomputation from results.csv.
std::vector<double> least_squares(const std::vector<double>& x, const std::vector<double>& y, int d, double scale) {
  const int n = d + 1;
  std::vector<std::vector<double>> a(n, std::vector<double>(n + 1, 0.0));
  for (std::size_t k = 0; k < x.size(); ++k)
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a[i][j] += std::pow(x[k] / scale, i + j);
      a[i][n] += y[k] * std::pow(x[k] / scale, i);
    }
  for (int i = 0; i < n; ++i)
    for (int r = i + 1; r < n; ++r) {
      const double f = a[r][i] / a[i][i];
      for (int j = i; j <= n; ++j) a[r][j] -= f * a[i][j];
    }
  std::vector<double> c(n);
  for (int i = n - 1; i >= 0; --i) {
    double s = a[i][n];
    for (int j = i + 1; j < n; ++j) s -= a[i][j] * c[j];
    c[i] = s / a[i][i];
  }
  return c;  // in powers of x / scale
}

double evaluate(const std::vector<double>& c, double x, double scale) {
  double y = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) y += c[i] * std::pow(x / scale, static_cast<double>(i));
  return y;
}

RunRecord record(std::size_t point, double strength, double rate, double condition = std::nan("")) {
  RunRecord r;
  r.phase = std::isnan(condition) ? "design" : "verification";
  r.point = point;
  r.actual = {strength};
  r.condition = condition;
  r.values = {{"non_threshing_rate_pct", rate}, {"attached_to_rachis_pct", 2 * rate}};
  return r;
}

}  // namespace

TEST(ThreshingCampaignFile, ReadsTheRigTheFactorAndTheSweep) {
  const Campaign c = read_campaign_file(ci_campaign);
  EXPECT_EQ(c.rig.rig, "threshing");
  EXPECT_EQ(fs::path(c.rig.threshing.scenario), fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing" / "ci.yaml");
  EXPECT_EQ(c.response, "non_threshing_rate_pct");
  ASSERT_EQ(c.factors.size(), 1u);
  EXPECT_EQ(c.factors[0].bond_types, std::vector<std::string>{"half_glume_half_glume"});
  EXPECT_EQ(c.sweep.name, "drum_speed_rpm");
  EXPECT_EQ(c.sweep.base, 600.0);
  EXPECT_EQ(verification_conditions(c), (std::vector<double>{500, 600, 700}));
  // A sweep without the design's speed runs it too, first.
  const Campaign other = read_here(campaign_text({{"drum_speed_rpm: [500, 600, 700]", "drum_speed_rpm: [500, 700]"}}));
  EXPECT_EQ(verification_conditions(other), (std::vector<double>{600, 500, 700}));
  // Both campaign files read (the study campaign's scenario is the workstation one).
  const Campaign study = read_campaign_file(study_campaign);
  EXPECT_EQ(fs::path(study.rig.threshing.scenario).filename(), "workstation.yaml");
  EXPECT_EQ(study.analysis.fit_scale, "log");
  ASSERT_GE(study.design.points.size(), 3u);
}

TEST(ThreshingCampaignFile, LogSpacedLevels) {
  const Campaign c = read_here(campaign_text(
      {{"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "from: 1.0e4, to: 1.0e6, points: 5, spacing: log"}, {"fit_scale: linear", "fit_scale: log"}}));
  ASSERT_EQ(c.design.points.size(), 5u);
  const double expected[] = {1e4, 1e4 * std::sqrt(10.0), 1e5, 1e5 * std::sqrt(10.0), 1e6};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(c.design.points[i].actual[0] / expected[i], 1.0, 1e-11) << i;
  EXPECT_EQ(c.design.points.front().actual[0], 1e4);
  EXPECT_EQ(c.design.points.back().actual[0], 1e6);
}

TEST(ThreshingCampaignFile, FactorsAndOverridesReachTheBondsAndTheDrum) {
  const Campaign c = read_campaign_file(ci_campaign);
  const RigSpec r = rig_at(c, {2.5e6}, 500.0);
  ASSERT_EQ(r.physics.bond_strengths.size(), 1u);
  EXPECT_EQ(r.physics.bond_strengths[0].first, "half_glume_half_glume");
  const Scenario s = threshing_scenario(r, 7);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.duration, 0.0002);
  EXPECT_FALSE(s.write_vtk);
  EXPECT_EQ(s.checkpoint_every, 0u);
  EXPECT_DOUBLE_EQ(s.threshing.speed_rpm, 500.0);
  int seams = 0;
  for (const auto& b : s.bond_types) {
    if (b.name == "half_glume_half_glume") {
      ++seams;
      EXPECT_EQ(b.critical_normal_stress, 2.5e6);
      EXPECT_EQ(b.critical_shear_stress, 2.5e6);
    } else {
      EXPECT_NE(b.critical_normal_stress, 2.5e6) << b.name;  // the others keep the scenario's
    }
  }
  EXPECT_EQ(seams, 1);
  // The regenerated drum turns at the new speed; one drum, one feed factory.
  int drums = 0;
  for (const auto& w : s.walls) {
    if (!(w.generated && w.name == "drum")) continue;
    ++drums;
    ASSERT_FALSE(w.mesh.motion.empty());
    EXPECT_NEAR(std::abs(w.mesh.motion[0].angular_velocity), 500.0 * 2 * pi / 60.0, 1e-9);
  }
  EXPECT_EQ(drums, 1);
  EXPECT_EQ(std::count_if(s.factories.begin(), s.factories.end(), [](const FactorySpec& f) { return f.generated; }), 1);
  // Plants fed: the override regenerates the feed.
  RigSpec three = r;
  three.threshing.plants = 3;
  const Scenario s3 = threshing_scenario(three, 7);
  const auto feed = std::find_if(s3.factories.begin(), s3.factories.end(), [](const FactorySpec& f) { return f.generated; });
  ASSERT_NE(feed, s3.factories.end());
  EXPECT_EQ(feed->count, 3u);
  EXPECT_EQ(s3.walls.size(), s.walls.size());
}

TEST(ThreshingCampaignFile, TheTimeStepSettingOverridesTheScenariosStep) {
  // A time-step study of the bench (scenarios/study/threshing-dt/): settings.time_step_s
  // replaces the scenario's time.time_step_s in every run and nothing else; absent, the
  // scenario's step stays.
  const Scenario plain = threshing_scenario(rig_at(read_campaign_file(ci_campaign), {2.5e6}, 600.0), 3);
  const Campaign c = read_here(campaign_text({{"settings:\n", "settings:\n  time_step_s: 1.5e-7\n"}}));
  EXPECT_EQ(c.rig.threshing.time_step, 1.5e-7);
  const Scenario s = threshing_scenario(rig_at(c, {2.5e6}, 600.0), 3);
  EXPECT_EQ(s.time_step, 1.5e-7);
  EXPECT_NE(plain.time_step, 1.5e-7);
  EXPECT_EQ(s.duration, plain.duration);
  EXPECT_EQ(s.threshing.plants, plain.threshing.plants);
  EXPECT_EQ(s.walls.size(), plain.walls.size());
  // A negative step is refused with the key's place.
  const std::string m = error_of(campaign_text({{"settings:\n", "settings:\n  time_step_s: -1.0e-6\n"}}));
  EXPECT_NE(m.find("time_step_s"), std::string::npos) << m;
  EXPECT_NE(m.find("bad.yaml:"), std::string::npos) << m;
}

TEST(ThreshingCampaignFile, RunsUseTheScenarioAsReadWithTheCampaign) {
  // A campaign runs for an hour or more; an edit of its scenario file meanwhile (or a newer
  // flail that rejects a key) must not change, or fail, the runs still to come.
  const fs::path dir = scratch("snapshot");
  const fs::path scenario = dir / "bench.yaml";
  write(scenario, read_text(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing" / "ci.yaml"));
  const Campaign c = read_campaign_string(campaign_text({{"scenario: ci.yaml", "scenario: " + scenario.string()}}), (dir / "c.yaml").string());
  write(scenario, "name: [not a scenario\n");  // the file now is broken
  const Scenario s = threshing_scenario(rig_at(c, {2.5e6}, 600.0), 3);
  EXPECT_TRUE(s.threshing.enabled);
  EXPECT_EQ(s.threshing.plants, 1u);
  EXPECT_DOUBLE_EQ(s.duration, 0.0002);
  fs::remove_all(dir);
}

TEST(ThreshingCampaignFile, AResumeWithAnEditedScenarioIsRefused) {
  // The campaign folder keeps the scenario it ran (scenario.yaml); resuming after the scenario
  // file was edited would mix two benches, so it is refused (and --overwrite starts afresh).
  const fs::path dir = scratch("resume-edited");
  const fs::path scenario = dir / "bench.yaml";
  const std::string original = read_text(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing" / "ci.yaml");
  write(scenario, original);
  const std::string text = campaign_text({{"scenario: ci.yaml", "scenario: " + scenario.string()},
                                          {"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "levels: [0, 1.0e6]"},
                                          {"verification: {repeats: 1, drum_speed_rpm: [500, 600, 700]}", "verification: {enabled: false}"}});
  Communicator one;
  CampaignOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = (dir / "out").string();
  ASSERT_TRUE(run_campaign(read_campaign_string(text, (dir / "c.yaml").string()), o, one).complete);
  EXPECT_EQ(read_text(dir / "out" / "scenario.yaml"), original);
  EXPECT_TRUE(run_campaign(read_campaign_string(text, (dir / "c.yaml").string()), o, one).complete);  // unchanged: resumes
  write(scenario, original + "# edited\n");
  const Campaign edited = read_campaign_string(text, (dir / "c.yaml").string());
  try {
    (void)run_campaign(edited, o, one);
    FAIL() << "resumed with an edited scenario";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the scenario was edited"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(dir / "out" / "scenario.yaml"), original);  // nothing lost
  EXPECT_TRUE(fs::exists(dir / "out" / "results.csv"));
  fs::remove_all(dir);
}

TEST(ThreshingCampaignFile, ErrorsNameFileLineKeyAndExpectation) {
  std::string m = error_of(campaign_text({{"bond_types: [half_glume_half_glume]", "bond_types: [half_glume_half_glum]"}}));
  EXPECT_NE(m.find("bad.yaml:18:"), std::string::npos) << m;
  EXPECT_NE(m.find("factors[0].bond_types"), std::string::npos) << m;
  EXPECT_NE(m.find("half_glume_half_glum'"), std::string::npos) << m;
  EXPECT_NE(m.find("glume_grain"), std::string::npos) << m;  // the types there are

  m = error_of(campaign_text({{"scenario: ci.yaml", "scenario: no-such.yaml"}}));
  EXPECT_NE(m.find("bad.yaml:13:"), std::string::npos) << m;
  EXPECT_NE(m.find("settings.scenario"), std::string::npos) << m;

  m = error_of(campaign_text({{"duration_s: 0.0002", "duration_s: 0.0002\n  plants_fed: 2"}}));
  EXPECT_NE(m.find("settings.plants_fed"), std::string::npos) << m;

  m = error_of(campaign_text({{"seed: 1", "seed: 1\ntime: {rayleigh_fraction: 0.2}"}}));
  EXPECT_NE(m.find("bad.yaml:22:"), std::string::npos) << m;
  EXPECT_NE(m.find("time"), std::string::npos) << m;
  EXPECT_NE(m.find("settings.time_step_s"), std::string::npos) << m;  // the step has a key of its own
  EXPECT_NE(m.find("set them in the scenario"), std::string::npos) << m;

  m = error_of(campaign_text({{"fit_scale: linear", "fit_scale: log"}}));
  EXPECT_NE(m.find("analysis.fit_scale"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;

  m = error_of(campaign_text({{"drum_speed_rpm: [500, 600, 700]", "drum_speed_rpm: [500, fast]"}}));
  EXPECT_NE(m.find("verification.drum_speed_rpm"), std::string::npos) << m;

  m = error_of(campaign_text({{"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "levels: [-1, 1.0e6, 2.0e6]"}}));
  EXPECT_NE(m.find("bond_critical_stress_pa"), std::string::npos) << m;

  // A threshing parameter on another rig; a drum-speed sweep on another rig.
  const std::string bounce = R"(name: b
rig: bounce
specimen: {kind: sphere, material: glume, radius_mm: 2}
materials:
  - {name: glume, density_kg_m3: 400, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.5, static_friction: 0.5}
factors:
  - {name: s, parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]}
design: {type: levels, levels: [1, 2, 3]}
target: {value: 3}
)";
  m = error_of(bounce);
  EXPECT_NE(m.find("bad.yaml:9:"), std::string::npos) << m;
  EXPECT_NE(m.find("threshing rig"), std::string::npos) << m;
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  std::string sweep =
      replaced(bounce, "parameter: bond_critical_stress_pa, bond_types: [half_glume_half_glume]", "parameter: restitution, pairs: [[glume, steel]]");
  sweep = replaced(sweep, "levels: [1, 2, 3]", "levels: [0.4, 0.5, 0.6]") + "verification: {repeats: 1, drum_speed_rpm: [500]}\n";
  m = error_of(sweep);
  EXPECT_NE(m.find("verification.drum_speed_rpm"), std::string::npos) << m;
  EXPECT_NE(m.find("threshing rig"), std::string::npos) << m;
}

TEST(ThreshingAnalysis, LogFitInvertsARateLinearInLogStrengthAndTheSweepKeepsItsConditions) {
  // rate = 40 (log10 s - 5): a straight line in log10 s, so the degree-1 fit in log10 is
  // exact and the inverse for 8.25 % is s = 10^(5 + 8.25/40); a fit in s itself is not.
  const Campaign c = read_here(campaign_text({{"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "from: 1.0e5, to: 1.0e7, points: 5, spacing: log"},
                                              {"fit_degree: 2, fit_scale: linear", "fit_degree: 1, fit_scale: log"}}));
  std::vector<RunRecord> design;
  for (std::size_t i = 0; i < c.design.points.size(); ++i) {
    const double s = c.design.points[i].actual[0];
    design.push_back(record(i, s, 40.0 * (std::log10(s) - 5.0)));
  }
  CampaignAnalysis a = analyse(c, design);
  ASSERT_EQ(a.calibrated.size(), 1u) << a.note;
  EXPECT_NEAR(std::log10(a.calibrated[0]), 5.0 + 8.25 / 40.0, 1e-9);
  ASSERT_TRUE(a.fit);
  EXPECT_NEAR(a.fit->r2, 1.0, 1e-12);
  Campaign linear = c;
  linear.analysis.fit_scale = "linear";
  const CampaignAnalysis b = analyse(linear, design);  // a line in s misses the curve's foot
  EXPECT_TRUE(b.calibrated.empty() || std::abs(std::log10(b.calibrated[0]) - std::log10(a.calibrated[0])) > 0.05);

  // Verification: 600 r/min is the design's speed; the sweep keeps each speed's runs apart.
  const std::vector<RunRecord> verification = {record(0, a.calibrated[0], 12.0, 500), record(0, a.calibrated[0], 8.0, 600),
                                               record(0, a.calibrated[0], 4.0, 700)};
  add_verification(a, c, verification);
  EXPECT_EQ(a.verification_n, 1);
  EXPECT_DOUBLE_EQ(a.verification_mean, 8.0);
  EXPECT_NEAR(a.verification_error_pct, 100.0 * 0.25 / 8.25, 1e-12);
  ASSERT_EQ(a.sweep.size(), 3u);
  EXPECT_EQ(a.sweep[0].condition, 500.0);
  EXPECT_DOUBLE_EQ(a.sweep[0].mean, 12.0);
  EXPECT_DOUBLE_EQ(a.sweep[2].mean, 4.0);
  EXPECT_DOUBLE_EQ(a.sweep[2].output_means[1], 8.0);  // attached_to_rachis_pct of the 700 r/min run
  // Listed out of order and without the design's speed: run 600 first, report ascending.
  const Campaign unordered = read_here(campaign_text({{"drum_speed_rpm: [500, 600, 700]", "drum_speed_rpm: [700, 500]"}}));
  EXPECT_EQ(verification_conditions(unordered), (std::vector<double>{600, 700, 500}));
  CampaignAnalysis u;
  add_verification(u, unordered, {verification[2], verification[0], verification[1]});
  ASSERT_EQ(u.sweep.size(), 3u);
  EXPECT_EQ(u.sweep[0].condition, 500.0);
  EXPECT_EQ(u.sweep[1].condition, 600.0);
  EXPECT_DOUBLE_EQ(u.sweep[1].mean, 8.0);
  EXPECT_DOUBLE_EQ(u.verification_mean, 8.0);
  // Not reached: the report says so and nothing is calibrated.
  for (auto& r : design) r.values[0].second += 50.0;
  const CampaignAnalysis none = analyse(c, design);
  EXPECT_TRUE(none.calibrated.empty());
  EXPECT_NE(none.note.find("not reached"), std::string::npos) << none.note;
  // The measured 1-plant sweep (docs/calibration.md §8.6): 0, 78.6, 100 % at 1e3, 1e5, 1e7 Pa.
  // A line in log10 misses 8.25 % inside the range, but the means cross it: the note says where.
  const Campaign three = read_here(campaign_text({{"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "levels: [1.0e3, 1.0e5, 1.0e7]"},
                                                  {"fit_degree: 2, fit_scale: linear", "fit_degree: 1, fit_scale: log"}}));
  const CampaignAnalysis bracket = analyse(three, {record(0, 1e3, 0.0), record(1, 1e5, 78.57), record(2, 1e7, 100.0)});
  EXPECT_TRUE(bracket.calibrated.empty());
  EXPECT_NE(bracket.note.find("between seam_strength_pa = 1000 and 1e+05"), std::string::npos) << bracket.note;
}

TEST(ThreshingAnalysis, LogisticFitInvertsARateLogisticInLogStrengthAndReportsIt) {
  // rate = 100 / (1 + exp(-(log10 s - 4.9) / 0.12)): the fraction of grains whose peak seam
  // stress stays below s when log10 of that stress is logistic. The logistic fit in log10 s
  // recovers it and inverts 8.25 % exactly: s = 10^(4.9 + 0.12 ln(8.25 / 91.75)); a quadratic
  // in log10 s over the same points is off.
  const Campaign c = read_here(campaign_text({{"levels: [0, 1.0e6, 2.0e6, 3.0e6]", "levels: [3.0e4, 4.5e4, 6.5e4, 1.0e5, 1.5e5, 2.2e5]"},
                                              {"fit_degree: 2, fit_scale: linear", "fit_model: logistic, fit_scale: log"}}));
  EXPECT_EQ(c.analysis.fit_model, "logistic");
  EXPECT_EQ(c.analysis.fit_lower, 0.0);
  EXPECT_EQ(c.analysis.fit_upper, 100.0);
  std::vector<RunRecord> design;
  for (std::size_t i = 0; i < c.design.points.size(); ++i) {
    const double s = c.design.points[i].actual[0];
    design.push_back(record(i, s, 100.0 / (1.0 + std::exp(-(std::log10(s) - 4.9) / 0.12))));
  }
  const CampaignAnalysis a = analyse(c, design);
  EXPECT_EQ(a.method, "logistic_fit");
  ASSERT_TRUE(a.logistic);
  ASSERT_EQ(a.calibrated.size(), 1u) << a.note;
  const double expected = 4.9 + 0.12 * std::log(8.25 / 91.75);
  EXPECT_NEAR(std::log10(a.calibrated[0]), expected, 1e-7);
  EXPECT_NEAR(a.logistic->midpoint, 4.9, 1e-7);
  Campaign quadratic = c;
  quadratic.analysis.fit_model = "polynomial";
  quadratic.analysis.fit_degree = 2;
  const CampaignAnalysis q = analyse(quadratic, design);
  ASSERT_EQ(q.calibrated.size(), 1u) << q.note;
  EXPECT_GT(std::abs(std::log10(q.calibrated[0]) - expected), 0.01);

  // The report states the curve, its midpoint in Pa and the inverse; report.json holds them.
  const fs::path dir = scratch("logistic-report");
  fs::create_directories(dir);
  write_report(c, a, design, {}, dir);
  const std::string text = read_text(dir / "report.md");
  EXPECT_NE(text.find("logistic curve"), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("{:.5g}", a.calibrated[0])), std::string::npos) << text;
  const nlohmann::json j = nlohmann::json::parse(read_text(dir / "report.json"));
  EXPECT_EQ(j["fit"]["model"], "logistic");
  EXPECT_NEAR(j["fit"]["width"].get<double>(), 0.12, 1e-7);
  EXPECT_NEAR(std::log10(j["calibrated"][0].get<double>()), expected, 1e-7);

  // A step between two levels determines no curve: nothing calibrated, the note says where.
  const CampaignAnalysis step = analyse(c,
                                        {record(0, 3.0e4, 0.0), record(1, 4.5e4, 0.0), record(2, 6.5e4, 100.0), record(3, 1.0e5, 100.0),
                                         record(4, 1.5e5, 100.0), record(5, 2.2e5, 100.0)});
  EXPECT_TRUE(step.calibrated.empty());
  EXPECT_FALSE(step.logistic);
  EXPECT_NE(step.note.find("steps between seam_strength_pa = 45000 and 65000"), std::string::npos) << step.note;
  EXPECT_NE(step.note.find("put levels between them"), std::string::npos) << step.note;
  const fs::path none_dir = scratch("logistic-step-report");
  fs::create_directories(none_dir);
  write_report(c, step, design, {}, none_dir);
  const std::string none_text = read_text(none_dir / "report.md");
  EXPECT_NE(none_text.find("**Note:** no point mean lies strictly between"), std::string::npos) << none_text;
  EXPECT_EQ(none_text.find("closest to the target"), std::string::npos) << none_text;  // not a best-point campaign
  EXPECT_NE(none_text.find("No calibrated value."), std::string::npos) << none_text;
  fs::remove_all(none_dir);

  // Wrong use is refused where it is written.
  std::string m = error_of(campaign_text({{"fit_degree: 2, fit_scale: linear", "fit_model: logistic, fit_bounds: [100, 0]"}}));
  EXPECT_NE(m.find("analysis.fit_bounds"), std::string::npos) << m;
  m = error_of(campaign_text({{"fit_degree: 2, fit_scale: linear", "fit_bounds: [0, 100]"}}));
  EXPECT_NE(m.find("fit_model: logistic"), std::string::npos) << m;
  m = error_of(campaign_text({{"fit_degree: 2, fit_scale: linear", "fit_model: sigmoid"}}));
  EXPECT_NE(m.find("analysis.fit_model"), std::string::npos) << m;
}

TEST(CiThreshingCampaign, CalibratesWhereTheFitCrossesTheTargetAndSweepsTheDrumSpeed) {
  const Campaign c = read_campaign_file(ci_campaign);
  const fs::path dir = scratch("ci");
  Communicator one;
  CampaignOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = dir.string();
  const CampaignOutcome out = run_campaign(c, o, one);
  ASSERT_TRUE(out.complete) << out.message;

  const doe::CsvTable t = doe::read_csv(dir / "results.csv");
  const auto phase = t.column_index("phase"), strength = t.column_index("seam_strength_pa"), speed = t.column_index("drum_speed_rpm"),
             rate = t.column_index("non_threshing_rate_pct"), status = t.column_index("status");
  std::vector<double> x, y;
  std::map<double, double> sweep;  // drum speed -> rate
  double calibrated = std::nan("");
  for (const auto& row : t.rows) {
    EXPECT_EQ(row[status], "ok") << fmt::format("{}", fmt::join(row, ","));
    if (row[phase] == "design") {
      x.push_back(std::stod(row[strength]));
      y.push_back(std::stod(row[rate]));
      EXPECT_EQ(std::stod(row[speed]), 600.0);
    } else {
      ASSERT_EQ(row[phase], "verification");
      calibrated = std::stod(row[strength]);
      sweep[std::stod(row[speed])] = std::stod(row[rate]);
    }
  }
  ASSERT_EQ(x.size(), 4u);
  // The two known limits in the CI time (tests/thresh ThreshingAccounting): a zero-strength
  // seam breaks at once, a positive one holds while the plant touches nothing.
  EXPECT_EQ(y[0], 0.0);
  for (std::size_t i = 1; i < y.size(); ++i) EXPECT_EQ(y[i], 100.0) << x[i];

  // The calibrated strength is where the quadratic through the point means crosses 8.25 %,
  // recomputed here from results.csv, inside the swept range, on the rising branch.
  const auto coefficients = least_squares(x, y, 2, 3e6);
  ASSERT_TRUE(std::isfinite(calibrated));
  EXPECT_GT(calibrated, x.front());
  EXPECT_LT(calibrated, x.back());
  EXPECT_NEAR(evaluate(coefficients, calibrated, 3e6), 8.25, 1e-6);
  EXPECT_GT(evaluate(coefficients, calibrated * 1.01, 3e6), 8.25);
  const auto report_json = nlohmann::json::parse(read_text(dir / "report.json"));
  EXPECT_NEAR(report_json["calibrated"][0].get<double>(), calibrated, 1e-9 * calibrated);

  // The speed sweep: three runs at the calibrated strength, each run at its own speed.
  ASSERT_EQ(sweep.size(), 3u);
  EXPECT_EQ(sweep.begin()->first, 500.0);
  EXPECT_EQ(sweep.rbegin()->first, 700.0);
  ASSERT_EQ(out.verification.size(), 3u);
  for (const auto& r : out.verification) {
    const fs::path run = dir / r.folder;
    const auto summary = nlohmann::json::parse(read_text(run / "summary.json"));
    EXPECT_EQ(summary["threshing"]["device"]["speed_rpm"].get<double>(), r.condition) << r.folder;
    EXPECT_NEAR(100.0 * summary["threshing"]["non_threshing_rate"].get<double>(), r.value("non_threshing_rate_pct"), 1e-9);
    for (const char* f : {"threshing.csv", "report.md", "scenario.resolved.yaml", "trace.csv", "result.json"})
      EXPECT_TRUE(fs::exists(run / f)) << run / f;
    EXPECT_FALSE(fs::exists(run / "checkpoint.bin"));
    EXPECT_FALSE(fs::exists(run / "vtk"));
  }
  // The relative error at 600 r/min against the bench, from results.csv.
  const double error600 = 100.0 * std::abs(sweep[600.0] - 8.25) / 8.25;
  EXPECT_NEAR(report_json["verification"]["relative_error_pct"].get<double>(), error600, 1e-9);
  ASSERT_EQ(report_json["sweep"]["points"].size(), 3u);
  // The bootstrap table: one row per design point and per verification speed, each the pooled
  // rate of its runs' plants (one run of one plant here: the rate itself, a point interval).
  const auto& boot = report_json["non_threshing_bootstrap"];
  ASSERT_EQ(boot.size(), 4u + 3u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(boot[i]["phase"], "design");
    EXPECT_EQ(boot[i]["runs"], 1);
    EXPECT_EQ(boot[i]["plants"], 1);
    EXPECT_NEAR(boot[i]["rate_pct"].get<double>(), y[i], 1e-9);
    EXPECT_NEAR(boot[i]["ci95_low_pct"].get<double>(), y[i], 1e-9);
    EXPECT_NEAR(boot[i]["ci95_high_pct"].get<double>(), y[i], 1e-9);
  }
  EXPECT_NEAR(boot[5]["rate_pct"].get<double>(), sweep[600.0], 1e-9);
  EXPECT_EQ(boot[5]["condition"].get<double>(), 600.0);

  const std::string report = read_text(dir / "report.md");
  for (const char* section : {"## Design and responses", "## Statistics", "## Calibrated value and verification", "## Sweep over drum_speed_rpm",
                              "## Non-threshing rate over runs and plants"})
    EXPECT_NE(report.find(section), std::string::npos) << section;
  for (const char* row : {"\n| 500 | 1 |", "\n| 600 | 1 |", "\n| 700 | 1 |"}) EXPECT_NE(report.find(row), std::string::npos) << row << report;
  EXPECT_NE(report.find("4.36 %"), std::string::npos) << report;
  if (std::system("gnuplot --version > /dev/null 2>&1") == 0) {
    for (const char* f : {"fit.png", "sweep.png"}) EXPECT_TRUE(fs::exists(dir / "figures" / f)) << f;
  }

  // Resumed: nothing is run again, the table is the same.
  const std::string before = read_text(dir / "results.csv");
  const CampaignOutcome again = run_campaign(c, o, one);
  ASSERT_TRUE(again.complete);
  EXPECT_EQ(read_text(dir / "results.csv"), before);
  fs::remove_all(dir);
}

TEST(CalibrateCli, ThreshingCampaignBadInputAndPrintedScenario) {
  const fs::path dir = scratch("cli");
  const std::string bad = campaign_text({{"bond_types: [half_glume_half_glume]", "bond_types: [seam]"}});
  // The campaign's scenario path is relative to the campaign file: write it beside ci.yaml's copy.
  write(dir / "ci.yaml", read_text(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing" / "ci.yaml"));
  write(dir / "bad.yaml", bad);
  write(dir / "out" / "keep.txt", "earlier results");
  const std::string cmd = fmt::format("{} calibrate {} --out {} > {} 2>&1", FLAIL_BINARY, (dir / "bad.yaml").string(), (dir / "out").string(),
                                      (dir / "log.txt").string());
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  const std::string log = read_text(dir / "log.txt");
  EXPECT_NE(log.find("bad.yaml:18:"), std::string::npos) << log;
  EXPECT_NE(log.find("'seam'"), std::string::npos) << log;
  EXPECT_EQ(read_text(dir / "out" / "keep.txt"), "earlier results");

  const std::string print = fmt::format("{} calibrate {} --print-scenario > {} 2>&1", FLAIL_BINARY, ci_campaign, (dir / "rig.yaml").string());
  ASSERT_EQ(WEXITSTATUS(std::system(print.c_str())), 0) << read_text(dir / "rig.yaml");
  const std::string yaml = read_text(dir / "rig.yaml");
  EXPECT_NE(yaml.find("threshing:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("speed_rpm: 600"), std::string::npos) << yaml;
  fs::remove_all(dir);
}
