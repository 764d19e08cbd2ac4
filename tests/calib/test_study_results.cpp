// The committed study results (docs/results/study/, docs/study.md): the report is complete
// (every step of scenarios/study/study.yaml is there, and a step that did not finish says so
// in the folder's README) and consistent with the committed CSVs (each point's mean, n and
// sd recomputed from results.csv; the verification; each calibrated value fed to the later
// steps' campaign texts; the tables of report.md carry the same numbers at 4 digits).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "flail/calib/campaign.hpp"
#include "flail/calib/study.hpp"
#include "flail/calib/text_util.hpp"
#include "flail/doe/csv.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path results = fs::path(FLAIL_SOURCE_DIR) / "docs" / "results" / "study";

using flail::calib::read_text;  // calib/text_util.hpp

struct Stats {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

void expect_close(double a, double b, const std::string& what) { EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(b))) << what; }

}  // namespace

TEST(StudyResults, TheCommittedReportHasEveryStepAndItsNumbersAreThoseOfTheCommittedCsv) {
  ASSERT_TRUE(fs::exists(results / "report.json")) << "docs/results/study/report.json is missing";
  const flail::calib::Study study = flail::calib::read_study_file(std::string(FLAIL_SOURCE_DIR) + "/scenarios/study/study.yaml");
  const auto report = nlohmann::json::parse(read_text(results / "report.json"));
  const std::string report_md = read_text(results / "report.md");
  const std::string readme = read_text(results / "README.md");
  EXPECT_NE(readme.find("flail study scenarios/study/study.yaml"), std::string::npos) << "the README names the command";
  ASSERT_EQ(report["steps"].size(), study.steps.size());
  std::map<std::string, double> calibrated;  // "parameter a-b" -> value, as the steps go
  std::size_t complete = 0;
  for (std::size_t k = 0; k < study.steps.size(); ++k) {
    const auto& step = report["steps"][k];
    const std::string name = study.steps[k].name;
    ASSERT_EQ(step["name"].get<std::string>(), name);
    if (step["status"] != "complete") {
      // An unfinished step is said to be so.
      EXPECT_NE(readme.find(name), std::string::npos) << name << " is not complete and the README does not say what ran";
      continue;
    }
    ++complete;
    const fs::path dir = results / name;
    for (const char* f : {"campaign.yaml", "results.csv", "report.md", "report.json"}) EXPECT_TRUE(fs::exists(dir / f)) << name << "/" << f;
    // The campaign that ran reads back, and carries the values fed from the steps before.
    const flail::calib::Campaign c = flail::calib::read_campaign_string(read_text(dir / "campaign.yaml"), study.steps[k].campaign);
    for (const auto& fed : step["fed_in"]) {
      const std::string key = fed["parameter"].get<std::string>();
      bool found = false;
      for (const auto& [pk, value] : calibrated) {
        if (pk.rfind(key + " ", 0) != 0 || value != fed["value"].get<double>()) continue;
        found = true;
        // ... and the campaign text that ran holds it in that pair's interaction.
        const std::string pair = pk.substr(key.size() + 1);
        bool held = false;
        for (const auto& it : c.rig.physics.interactions) {
          if (it.material_a + "-" + it.material_b != pair && it.material_b + "-" + it.material_a != pair) continue;
          const double v = key == "restitution" ? it.values.restitution
              : key == "static_friction"        ? it.values.static_friction
                                                : it.values.rolling_friction;
          held = held || v == value;
        }
        EXPECT_TRUE(held) << name << "/campaign.yaml does not hold " << key << " " << pair << " = " << value;
      }
      EXPECT_TRUE(found) << name << ": fed " << key << " = " << fed["value"] << " is no earlier step's calibrated value";
    }
    // Every point's mean, n and sd recomputed from results.csv.
    const flail::doe::CsvTable csv = flail::doe::read_csv(dir / "results.csv");
    const std::size_t phase = csv.column_index("phase"), point = csv.column_index("point"), status = csv.column_index("status"),
                      response = csv.column_index(c.response);
    std::map<std::size_t, std::vector<double>> by_point;  // the measured responses (ok and finite)
    std::map<std::size_t, std::size_t> rows_of_point;  // every run of the point, measured or not
    std::vector<double> verification;
    // The report's verification is at the design's condition (a sweep's other values are a
    // table of their own).
    const std::size_t condition = c.sweep.any() ? csv.column_index(c.sweep.name) : 0;
    for (const auto& row : csv.rows) {
      if (row[phase] == "design") ++rows_of_point[std::stoul(row[point])];
      if (row[phase] == "verification" && c.sweep.any() && std::stod(row[condition]) != c.sweep.base) continue;
      if (row[status] != "ok") continue;
      const double y = std::stod(row[response]);
      if (!std::isfinite(y)) continue;
      if (row[phase] == "design") by_point[std::stoul(row[point])].push_back(y);
      if (row[phase] == "verification") verification.push_back(y);
    }
    const auto& r = step["report"];
    ASSERT_EQ(r["points"].size(), c.design.points.size()) << name;
    for (std::size_t p = 0; p < c.design.points.size(); ++p) {
      const Stats s = stats(by_point[p + 1]);
      const auto& jp = r["points"][p];
      EXPECT_EQ(jp["n"].get<std::size_t>(), s.n) << name << " point " << p + 1;
      EXPECT_EQ(rows_of_point[p + 1], static_cast<std::size_t>(c.repeats)) << name << " point " << p + 1 << ": every repeat ran";
      if (s.n == 0) {
        EXPECT_TRUE(jp["mean"].is_null()) << name << " point " << p + 1 << ": no response, no mean";
        continue;
      }
      expect_close(jp["mean"].get<double>(), s.mean, fmt::format("{} point {} mean", name, p + 1));
      if (s.n > 1) expect_close(jp["sd"].get<double>(), s.sd, fmt::format("{} point {} sd", name, p + 1));
      // The study report's table shows the mean at 4 significant digits (a CCD fitted to the
      // relative error: that of the mean, Y = |mean - target| / target, in %).
      const bool y = c.design.type == "ccd" && c.analysis.rsm_response == "relative_error_pct";
      const double shown = y ? 100.0 * std::abs(s.mean - c.target) / c.target : s.mean;
      EXPECT_NE(report_md.find(fmt::format("| {:.4g} |", shown)), std::string::npos) << name << " point " << p + 1 << " shows " << shown;
    }
    if (!verification.empty()) {
      ASSERT_TRUE(r.contains("verification") && !r["verification"].is_null()) << name;
      const Stats v = stats(verification);
      EXPECT_EQ(r["verification"]["n"].get<std::size_t>(), v.n) << name;
      expect_close(r["verification"]["mean"].get<double>(), v.mean, name + " verification mean");
    }
    // What it calibrated, for the steps after it.
    if (r.contains("calibrated") && r["calibrated"].is_array())
      for (std::size_t f = 0; f < r["calibrated"].size() && f < c.factors.size(); ++f)
        for (const auto& feed : study.steps[k].feeds)
          if (feed.factor == c.factors[f].name)
            calibrated[feed.parameter + " " + feed.pairs.front().first + "-" + feed.pairs.front().second] = r["calibrated"][f].get<double>();
    EXPECT_NE(report_md.find("## " + name), std::string::npos) << name;
  }
  EXPECT_GE(complete, 3u) << "Tables 2-4 at least";
}

// The campaigns beside the chain (docs/study.md §2, §3.4, §3.5): the three pile sizes, Table 5's
// steepest ascent on the full pile (one pile per group), the
// 100-glume pile's time-step and stiffness variants, the 20-plant threshing bench at 600
// r/min and at 500 and 700 r/min (at 86 989 Pa and at the 20-plant calibration), and the 3-plant bench at the study's step and a quarter of it. Each committed report's point means, sds and ns are those of
// its results.csv, its campaign.yaml is the scenario file's text, and (threshing) the pooled
// rate of each point's bootstrap row is the grain-weighted mean of its runs' rates.
TEST(StudyResults, TheCampaignsBesideTheChainAreThoseOfTheirCsvAndFiles) {
  struct Side {
    const char* folder;
    const char* campaign;
    std::size_t runs = 2;  // the fewest runs of a point (one: a campaign of one seed per point)
  };
  for (const Side& side :
       {Side{"pile-size/pile-100", "pile-size/pile-100.yaml"}, Side{"pile-size/pile-200", "pile-size/pile-200.yaml"},
        Side{"pile-size/pile-1000", "pile-size/pile-1000.yaml"}, Side{"pile-size/pile-100-dt4", "pile-size/pile-100-dt4.yaml"},
        Side{"pile-size/pile-100-g1mpa", "pile-size/pile-100-g1mpa.yaml"}, Side{"pile-size/pile-100-g100mpa", "pile-size/pile-100-g100mpa.yaml"},
        Side{"threshing-20-plants", "threshing-20-plants.yaml"}, Side{"threshing-20-plants-speeds", "threshing-20-plants-speeds.yaml"},
        Side{"threshing-dt/bench-dt", "threshing-dt/bench-dt.yaml"}, Side{"threshing-dt/bench-dt4", "threshing-dt/bench-dt4.yaml"},
        Side{"threshing-20-plants-seam", "threshing-20-plants-seam.yaml"},
        Side{"threshing-20-plants-calibrated", "threshing-20-plants-calibrated.yaml"},
        Side{"full-steepest-ascent-1-repeat", "full/accumulation-steepest-ascent-1-repeat.yaml", 1}}) {
    const fs::path dir = results / side.folder;
    ASSERT_TRUE(fs::exists(dir / "report.json")) << dir;
    EXPECT_EQ(read_text(dir / "campaign.yaml"), read_text(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "study" / side.campaign)) << side.folder;
    const auto report = nlohmann::json::parse(read_text(dir / "report.json"));
    const flail::doe::CsvTable t = flail::doe::read_csv(dir / "results.csv");
    const std::string response = report["response"].get<std::string>();
    const auto status = t.column_index("status"), value = t.column_index(response), phase = t.column_index("phase"), point = t.column_index("point");
    const bool threshing = report.contains("non_threshing_bootstrap");
    const std::vector<double> grains = threshing ? t.numeric_column("grains_fed") : std::vector<double>{};
    // Per design point (results.csv's `point`, 1-based; the report's points in that order).
    std::map<std::size_t, std::vector<double>> v;
    std::map<std::size_t, std::pair<double, double>> pooled;  // sum of rate x grains, sum of grains
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto& row = t.rows[r];
      EXPECT_EQ(row[status], "ok") << side.folder;
      double x = 0;
      if (row[phase] != "design" || !flail::doe::parse_number(row[value], x)) continue;
      const auto k = static_cast<std::size_t>(std::stoul(row[point])) - 1;
      v[k].push_back(x);
      if (threshing) pooled[k].first += x * grains[r], pooled[k].second += grains[r];
    }
    ASSERT_EQ(report["points"].size(), v.size()) << side.folder;
    for (const auto& [k, values] : v) {
      const std::string what = fmt::format("{} point {}", side.folder, k + 1);
      ASSERT_LT(k, report["points"].size()) << what;
      const auto& pt = report["points"][k];
      const Stats st = stats(values);
      EXPECT_EQ(pt["n"].get<std::size_t>(), st.n) << what;
      EXPECT_GE(st.n, side.runs) << what;  // every point beside the chain has repeats, but where the side says
      expect_close(pt["mean"].get<double>(), st.mean, what + " mean");
      if (st.n > 1) expect_close(pt["sd"].get<double>(), st.sd, what + " sd");
      if (threshing) {
        const auto& b = report["non_threshing_bootstrap"][k];
        expect_close(b["rate_pct"].get<double>(), pooled[k].first / pooled[k].second, what + " pooled rate");
        EXPECT_LE(b["ci95_low_pct"].get<double>(), b["rate_pct"].get<double>()) << what;
        EXPECT_GE(b["ci95_high_pct"].get<double>(), b["rate_pct"].get<double>()) << what;
        EXPECT_EQ(b["runs"].get<std::size_t>(), values.size()) << what;
      }
    }
  }
}

// docs/study.md §3.5's and the README's claim on the drum speed over twenty plants: the pooled
// rate falls from 500 to 600 to 700 r/min, the 500 r/min interval lies wholly above the 600 r/min
// one, and the 500 and 700 r/min points have three seeds each (the 600 r/min campaign five).
TEST(StudyResults, OnTwentyPlantsTheRateFallsWithTheDrumSpeed) {
  auto bootstrap = [&](const char* folder) { return nlohmann::json::parse(read_text(results / folder / "report.json"))["non_threshing_bootstrap"]; };
  const auto at600 = bootstrap("threshing-20-plants");
  const auto speeds = bootstrap("threshing-20-plants-speeds");
  ASSERT_EQ(at600.size(), 1u);
  ASSERT_EQ(speeds.size(), 2u);  // 500, then 700 r/min (the campaign's design order)
  const auto &b500 = speeds[0], &b600 = at600[0], &b700 = speeds[1];
  EXPECT_GT(b500["rate_pct"].get<double>(), b600["rate_pct"].get<double>());
  EXPECT_GT(b600["rate_pct"].get<double>(), b700["rate_pct"].get<double>());
  EXPECT_GT(b500["ci95_low_pct"].get<double>(), b600["ci95_high_pct"].get<double>());
  EXPECT_EQ(b500["runs"].get<std::size_t>(), 3u);
  EXPECT_EQ(b700["runs"].get<std::size_t>(), 3u);
  EXPECT_EQ(b600["runs"].get<std::size_t>(), 5u);
}

// docs/study.md §3.5's drum speed at the seam strength calibrated on twenty plants: the campaign
// runs at the seam campaign's calibrated value (its report.json), seeds 1 and 2 per speed; every
// run at 500 r/min lies above the bench's 8.25 % and every one at 700 r/min below it, the pooled
// rates and intervals are those the docs quote, the 500 r/min interval lies wholly above the
// 700 r/min one, and with each seed the calibrated seam leaves more grains unthreshed than the
// 3-plant calibration's 86 989 Pa does (the same plants; threshing-20-plants-speeds' seeds).
TEST(StudyResults, OnTwentyPlantsAtTheCalibratedSeamTheRateFallsWithTheDrumSpeed) {
  const auto seam = nlohmann::json::parse(read_text(results / "threshing-20-plants-seam" / "report.json"));
  const double calibrated = seam["calibrated"][0].get<double>();
  const fs::path dir = results / "threshing-20-plants-calibrated";
  const flail::doe::CsvTable t = flail::doe::read_csv(dir / "results.csv");
  const flail::doe::CsvTable weaker = flail::doe::read_csv(results / "threshing-20-plants-speeds" / "results.csv");
  const std::vector<double> strength = t.numeric_column("seam_strength_pa"), speed = t.numeric_column("drum_speed_rpm"),
                            rate = t.numeric_column("non_threshing_rate_pct"), seed = t.numeric_column("seed");
  ASSERT_EQ(rate.size(), 4u);
  // Rows: 500 r/min seeds 1 and 2, then 700 r/min (the campaign's design order).
  const double speeds[4] = {500, 500, 700, 700}, seeds[4] = {1, 2, 1, 2};
  const double quoted[4] = {28.93, 33.21, 7.14, 3.04};  // docs/study.md, per seed
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_NEAR(strength[r], calibrated, 1e-9 * calibrated);
    EXPECT_EQ(speed[r], speeds[r]);
    EXPECT_EQ(seed[r], seeds[r]);
    EXPECT_NEAR(rate[r], quoted[r], 0.005) << r;
    if (speed[r] == 500.0) {
      EXPECT_GT(rate[r], 8.25) << r;
    } else {
      EXPECT_LT(rate[r], 8.25) << r;
    }
  }
  const auto boot = nlohmann::json::parse(read_text(dir / "report.json"))["non_threshing_bootstrap"];
  ASSERT_EQ(boot.size(), 2u);
  const double pooled[2] = {31.07, 5.09}, low[2] = {25.45, 2.23}, high[2] = {36.79, 8.75};  // docs/study.md
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(boot[k]["rate_pct"].get<double>(), pooled[k], 0.005) << k;
    EXPECT_NEAR(boot[k]["ci95_low_pct"].get<double>(), low[k], 0.005) << k;
    EXPECT_NEAR(boot[k]["ci95_high_pct"].get<double>(), high[k], 0.005) << k;
    EXPECT_EQ(boot[k]["runs"].get<std::size_t>(), 2u) << k;
  }
  EXPECT_GT(boot[0]["ci95_low_pct"].get<double>(), boot[1]["ci95_high_pct"].get<double>());
  // The 86 989 Pa campaign's run with the same speed and seed.
  const std::vector<double> w_speed = weaker.numeric_column("drum_speed_rpm"), w_rate = weaker.numeric_column("non_threshing_rate_pct"),
                            w_seed = weaker.numeric_column("seed");
  for (std::size_t k = 0; k < 4; ++k) {
    bool found = false;
    for (std::size_t r = 0; r < w_rate.size(); ++r) {
      if (w_speed[r] != speed[k] || w_seed[r] != seed[k]) continue;
      found = true;
      EXPECT_GT(rate[k], w_rate[r]) << speed[k] << " r/min, seed " << seed[k];
    }
    EXPECT_TRUE(found) << speed[k] << " r/min, seed " << seed[k];
  }
}

// docs/study.md §3.5's seam calibration on twenty plants: seeds 1 and 2 of the first two
// strengths (grain-weighted, from results.csv) straddle the bench's 8.25 %, and the straight line
// in log10 of the strength through them gives 8.25 % at 95.1 kPa, the third level. Over all
// its seeds the pooled rates rise with the strength, the bench's 8.25 % lies inside the
// 100 kPa and 95.1 kPa intervals and above the 86 989 Pa one; the campaign's own line through
// the three point means puts 8.25 % at 99.1 kPa.
TEST(StudyResults, OnTwentyPlantsTheSeamCalibratedBetweenTwoStrengthsIsVerifiedAtItsValue) {
  const fs::path dir = results / "threshing-20-plants-seam";
  const flail::doe::CsvTable t = flail::doe::read_csv(dir / "results.csv");
  const std::vector<double> strength = t.numeric_column("seam_strength_pa"), rate = t.numeric_column("non_threshing_rate_pct"),
                            grains = t.numeric_column("grains_fed"), seed = t.numeric_column("seed");
  constexpr std::size_t seeds = 5;
  ASSERT_EQ(rate.size(), 3 * seeds);
  // strength: sum of rate x grains, sum of grains (of seeds 1 and 2; of all)
  std::map<double, std::pair<double, double>> first_two, pooled;
  for (std::size_t r = 0; r < rate.size(); ++r) {
    EXPECT_EQ(seed[r], static_cast<double>(r % seeds + 1));  // seeds 1 to 5 at every level
    pooled[strength[r]].first += rate[r] * grains[r], pooled[strength[r]].second += grains[r];
    if (seed[r] <= 2) first_two[strength[r]].first += rate[r] * grains[r], first_two[strength[r]].second += grains[r];
  }
  ASSERT_EQ(pooled.size(), 3u);
  const auto at = [](const auto& sums, double s) { return sums.at(s).first / sums.at(s).second; };
  const double s1 = 86989.1180750098, s2 = 1.0e5, s3 = 95126.5;
  const double f1 = at(first_two, s1), f2 = at(first_two, s2);
  EXPECT_LT(f1, 8.25);
  EXPECT_GT(f2, 8.25);
  const double chosen = std::pow(10.0, std::log10(s1) + (8.25 - f1) / (f2 - f1) * (std::log10(s2) - std::log10(s1)));
  EXPECT_NEAR(chosen, s3, 0.5);  // the third level is that value, to the pascal
  EXPECT_NEAR(at(first_two, s3), 7.32, 0.005);  // docs/study.md: 7.32 % with seeds 1 and 2
  const double y1 = at(pooled, s1), y2 = at(pooled, s2), y3 = at(pooled, s3);
  EXPECT_LT(y1, y3);
  EXPECT_LT(y3, y2);
  EXPECT_NEAR(y1, 3.82, 0.005);  // docs/study.md: 3.82, 6.32 and 8.86 % pooled over five seeds
  EXPECT_NEAR(y3, 6.32, 0.005);
  EXPECT_NEAR(y2, 8.86, 0.005);
  const auto report = nlohmann::json::parse(read_text(dir / "report.json"));
  const auto b = report["non_threshing_bootstrap"];
  ASSERT_EQ(b.size(), 3u);
  EXPECT_LT(b[0]["ci95_high_pct"].get<double>(), 8.25);
  EXPECT_LT(b[1]["ci95_low_pct"].get<double>(), 8.25);
  EXPECT_GT(b[1]["ci95_high_pct"].get<double>(), 8.25);
  EXPECT_LT(b[2]["ci95_low_pct"].get<double>(), 8.25);
  EXPECT_GT(b[2]["ci95_high_pct"].get<double>(), 8.25);
  EXPECT_NEAR(b[2]["rate_pct"].get<double>(), y3, 1e-9);
  for (const auto& point : b) EXPECT_EQ(point["runs"].get<std::size_t>(), seeds);
  // The campaign's fit: a line in log10 strength through the three means, 8.25 % at 99.1 kPa.
  const auto fit = report["fit"];
  EXPECT_EQ(fit["scale"], "log");
  ASSERT_EQ(fit["coefficients"].size(), 2u);
  const double c0 = fit["coefficients"][0].get<double>(), c1 = fit["coefficients"][1].get<double>();
  const double calibrated = report["calibrated"][0].get<double>();
  EXPECT_NEAR(c0 + c1 * std::log10(calibrated), 8.25, 1e-6);
  EXPECT_NEAR(calibrated, 99.14e3, 0.05e3);
  // The first level is the 600 r/min campaign's seeds, reused: the same rates.
  const flail::doe::CsvTable at600 = flail::doe::read_csv(results / "threshing-20-plants" / "results.csv");
  for (std::size_t r = 0; r < seeds; ++r) EXPECT_EQ(rate[r], at600.numeric_column("non_threshing_rate_pct")[r]);
}

// docs/study.md §2's claim on the threshing bench's time step: the two campaigns differ only in
// the step (the same seeds, plants, strength and speed), and at a quarter of the step the
// non-threshing rate, every grain fate and the seam breaks lie within the run-to-run scatter:
// |t| < 2.10 (two-sided 5 % for 18 degrees of freedom), t = (mean2 - mean1) / sqrt(s1^2/n1 +
// s2^2/n2) over the ten runs of each, recomputed from the committed results.csv.
TEST(StudyResults, TheThreshingBenchAtAQuarterOfTheStepIsWithinTheScatter) {
  const fs::path scenarios = fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "study" / "threshing-dt";
  const flail::calib::Campaign coarse = flail::calib::read_campaign_file((scenarios / "bench-dt.yaml").string());
  const flail::calib::Campaign fine = flail::calib::read_campaign_file((scenarios / "bench-dt4.yaml").string());
  EXPECT_EQ(coarse.rig.threshing.time_step, 2.5e-6);
  EXPECT_EQ(fine.rig.threshing.time_step, 6.25e-7);
  EXPECT_EQ(coarse.seeds, fine.seeds);
  EXPECT_EQ(coarse.rig.threshing.plants, fine.rig.threshing.plants);
  EXPECT_EQ(coarse.rig.threshing.drum_speed_rpm, fine.rig.threshing.drum_speed_rpm);
  EXPECT_EQ(coarse.design.points[0].actual, fine.design.points[0].actual);
  const flail::doe::CsvTable a = flail::doe::read_csv(results / "threshing-dt" / "bench-dt" / "results.csv");
  const flail::doe::CsvTable b = flail::doe::read_csv(results / "threshing-dt" / "bench-dt4" / "results.csv");
  for (const char* column : {"non_threshing_rate_pct", "attached_to_rachis_pct", "free_grains_pct", "through_concave_pct", "straw_outlet_pct",
                             "in_drum_pct", "seam_breaks"}) {
    const Stats sa = stats(a.numeric_column(column)), sb = stats(b.numeric_column(column));
    ASSERT_EQ(sa.n, 10u) << column;
    ASSERT_EQ(sb.n, 10u) << column;
    const double t = (sb.mean - sa.mean) / std::sqrt(sa.sd * sa.sd / 10.0 + sb.sd * sb.sd / 10.0);
    EXPECT_LT(std::abs(t), 2.10) << column << ": " << sa.mean << " against " << sb.mean;
  }
  EXPECT_EQ(a.numeric_column("seed"), b.numeric_column("seed"));
}

// docs/study.md §3.4's steepest ascent on the full pile (1 000 coarse half glumes, R = 20 mm, one
// pile per group): every group's angle stands above Table 5's by more than twice one full pile's
// repeat scatter (the sd of pile-size/pile-1000's five piles), so the study's path lies wholly
// above the measured 22.86 deg; the best group (least |Y|) is A, the path's start; and one pile
// per group does not resolve the path's trend: the least-squares slope over the groups is within
// two of its standard errors (one pile's sd as the error of each group) both of zero and of
// Table 5's own slope (0.746 deg per group).
TEST(StudyResults, OnTheFullPileTheStudysSteepestAscentStandsAboveTheMeasuredAngle) {
  auto angles = [&](const char* folder) { return flail::doe::read_csv(results / folder / "results.csv").numeric_column("repose_angle_deg"); };
  // Least-squares slope of the angle on the group index 0..4: sum (k - 2)(y - mean) / sum (k - 2)^2.
  auto slope_over_groups = [](const std::vector<double>& y) {
    const double mean = stats(y).mean;
    double sxy = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) sxy += (static_cast<double>(k) - 2.0) * (y[k] - mean);
    return sxy / 10.0;
  };
  const Stats one_pile = stats(angles("pile-size/pile-1000"));
  ASSERT_EQ(one_pile.n, 5u);
  const std::vector<double> path = angles("full-steepest-ascent-1-repeat");
  const auto report = nlohmann::json::parse(read_text(results / "full-steepest-ascent-1-repeat" / "report.json"));
  const auto study = report["study"]["responses"];
  ASSERT_EQ(path.size(), 5u);  // A-E, one pile each, every one read
  ASSERT_EQ(study.size(), 5u);
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_GT(path[k] - study[k].get<double>(), 2.0 * one_pile.sd) << "group " << k;
    EXPECT_GT(path[k], report["target"].get<double>()) << "group " << k;
  }
  EXPECT_EQ(report["best_point"].get<std::string>(), "A");
  // The slope's standard error with one pile's sd per group: sd / sqrt(sum (k - 2)^2) = sd / sqrt(10).
  const double slope = slope_over_groups(path), error = one_pile.sd / std::sqrt(10.0);
  std::vector<double> table5;
  for (const auto& v : study) table5.push_back(v.get<double>());
  const double study_slope = slope_over_groups(table5);
  EXPECT_LT(std::abs(slope), 2.0 * error) << "slope " << slope << " deg per group";
  EXPECT_LT(std::abs(slope - study_slope), 2.0 * error) << "slope " << slope << " against Table 5's " << study_slope;
}
