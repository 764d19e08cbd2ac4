// Campaign files, the runner (resume, MPI sharing) and `flail calibrate` (exit codes, messages).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "flail/calib/campaign.hpp"
#include "flail/calib/report.hpp"
#include "flail/calib/runner.hpp"
#include "flail/calib/share.hpp"
#include "test_files.hpp"
#include "flail/core/error.hpp"

namespace fs = std::filesystem;
using namespace flail;
using namespace flail::calib;

namespace {

// A block of 2 x 2 spheres dropped in a random orientation: the response depends on the seed,
// so a run done twice or skipped would show in results.csv.
const char* block_campaign = R"(name: block-bounce
rig: bounce
specimen: {kind: block, material: glume, radius_mm: 2, count_x: 2, count_y: 2}
settings: {drop_height_mm: 50}
time: {rayleigh_fraction: 0.1}
materials:
  - {name: glume, density_kg_m3: 400, poisson_ratio: 0.3, shear_modulus_pa: 1.0e7}
interactions:
  - {materials: [glume, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}
factors:
  - {name: x1, parameter: restitution, pairs: [[glume, steel]]}
design: {type: levels, levels: [0.4, 0.6, 0.8]}
repeats: 2
seed: 11
target: {value: 3}
verification: {repeats: 2}
)";

using flail::calib::test::write;

// results.csv without the wall-time column (two separate runs of one run take different times).
std::string without_wall_time(const std::string& csv) {
  std::stringstream in(csv), out;
  std::string line;
  int column = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (column < 0)
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == "wall_time_s") column = static_cast<int>(i);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (static_cast<int>(i) != column) out << cells[i] << ',';
    out << '\n';
  }
  return out.str();
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("flail_calib_" + name);
  fs::remove_all(p);
  return p;
}

struct Cli {
  int code = 0;
  std::string output;
};

Cli flail_cli(const std::string& args, const fs::path& log) {
  const std::string cmd = fmt::format("{} {} > {} 2>&1", FLAIL_BINARY, args, log.string());
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), read_text(log)};
}

}  // namespace

TEST(CampaignFile, ReadsTheDesignAndSeeds) {
  const Campaign c = read_campaign_string(block_campaign, "block.yaml");
  ASSERT_EQ(c.design.points.size(), 3u);
  EXPECT_EQ(c.design.points[1].actual[0], 0.6);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{11, 12}));
  EXPECT_EQ(c.response, "bounce_height_mm");
  EXPECT_DOUBLE_EQ(c.rig.bounce.drop_height, 0.05);
  const RigSpec r = rig_at(c, {0.6});
  EXPECT_EQ(r.physics.interactions[0].values.restitution, 0.6);
}

// The campaign's contact block is the scenario's (io::read_contact_block): the rig's runs use
// the law and rolling model it names, and its errors are the scenario's.
TEST(CampaignFile, ContactBlockIsTheScenariosAndReachesTheRig) {
  std::string text = block_campaign;
  text.insert(text.find("materials:"), "contact: {normal_model: linear_spring, characteristic_velocity_m_s: 1.4, rolling_model: type_c}\n");
  const Campaign c = read_campaign_string(text, "block.yaml");
  const Scenario s = rig_scenario(rig_at(c, {0.6}), 11);
  EXPECT_EQ(s.contact.normal_model, contact::NormalModel::linear_spring);
  EXPECT_EQ(s.contact.characteristic_velocity, 1.4);
  EXPECT_EQ(s.contact.rolling_model, contact::RollingModel::type_c);
  EXPECT_EQ(rig_scenario(rig_at(read_campaign_string(block_campaign, "block.yaml"), {0.6}), 11).contact.normal_model,
            contact::NormalModel::hertz_mindlin);
  std::string bad = block_campaign;
  bad.insert(bad.find("materials:"), "contact: {normal_model: hooke}\n");
  try {
    read_campaign_string(bad, "block.yaml");
    ADD_FAILURE() << "an unknown law was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block.yaml:6:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("contact.normal_model: 'hooke' is not one of: hertz_mindlin, linear_spring"), std::string::npos) << e.what();
  }
}

TEST(CampaignFile, StudyCcdMapsCodedLevelsThroughTable6) {
  const Campaign c = read_campaign_file(std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration/accumulation-ccd.yaml");
  ASSERT_EQ(c.design.points.size(), 23u);
  // Table 7 run 4: (1, -1, -1) -> 0.28, 0.89, 0.057; run 10: (-1.682, 0, 0) -> 0.20, 0.95, 0.060.
  EXPECT_NEAR(c.design.points[3].actual[0], 0.28, 1e-12);
  EXPECT_NEAR(c.design.points[3].actual[1], 0.89, 1e-12);
  EXPECT_NEAR(c.design.points[3].actual[2], 0.057, 1e-12);
  EXPECT_NEAR(c.design.points[9].actual[0], 0.20, 1e-12);
  EXPECT_NEAR(c.design.points[9].actual[2], 0.060, 1e-12);
  EXPECT_EQ(c.design.points[22].coded, (std::vector<double>{0, 0, 0}));
}

TEST(CampaignFile, StudyCampaignsAndTheirCiVariantsRead) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW((void)read_campaign_file(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 10);  // five study campaigns, five CI variants
}

// Every campaign file of the study chain and beside it (scenarios/study/, its full and CI
// scales, the pile-size and time-step piles, the threshing benches) reads without error.
TEST(CampaignFile, EveryCampaignFileOfTheStudyReads) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(FLAIL_SOURCE_DIR) + "/scenarios/study")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string text = read_text(e.path());
    if (text.find("\nrig:") == std::string::npos) continue;  // the study file and the threshing scenario
    EXPECT_NO_THROW((void)read_campaign_file(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 19);
}

TEST(CampaignFile, ErrorsNameFileLineKeyAndExpectation) {
  auto message = [](const std::string& text) {
    try {
      (void)read_campaign_string(text, "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string bad = block_campaign;
  bad.replace(bad.find("repeats: 2"), 10, "repeats: 2\nrepeat_count: 3");
  EXPECT_NE(message(bad).find("bad.yaml:"), std::string::npos) << message(bad);
  EXPECT_NE(message(bad).find("repeat_count"), std::string::npos) << message(bad);

  bad = block_campaign;
  bad.replace(bad.find("[[glume, steel]]"), 16, "[[glume, brass]]");
  EXPECT_NE(message(bad).find("bad.yaml:11:"), std::string::npos) << message(bad);
  EXPECT_NE(message(bad).find("factors[0].pairs"), std::string::npos) << message(bad);
  EXPECT_NE(message(bad).find("brass"), std::string::npos) << message(bad);

  bad = block_campaign;
  bad.replace(bad.find("levels: [0.4, 0.6, 0.8]"), 23, "levels: [0.4, 1.6, 0.8]");
  EXPECT_NE(message(bad).find("restitution"), std::string::npos) << message(bad);

  bad = block_campaign;
  bad.replace(bad.find("{value: 3}"), 10, "{value: three}");
  const std::string m = message(bad);
  EXPECT_NE(m.find("bad.yaml:15:"), std::string::npos) << m;
  EXPECT_NE(m.find("target.value"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number"), std::string::npos) << m;

  // The campaign's materials and interactions are read by the scenario's rows (their ranges,
  // their required keys).
  bad = block_campaign;
  bad.replace(bad.find("poisson_ratio: 0.3, "), 20, "");
  EXPECT_NE(message(bad).find("bad.yaml:7:5: materials[0].poisson_ratio: required key is missing"), std::string::npos) << message(bad);
  bad = block_campaign;
  bad.replace(bad.find("restitution: 0.5"), 16, "restitution: 1.5");
  EXPECT_NE(message(bad).find("interactions[0].restitution: 1.5 is out of range; expected a value in (0, 1]"), std::string::npos) << message(bad);
}

TEST(CampaignRunner, InterruptedAndResumedGivesTheSameResults) {
  const fs::path dir = scratch("resume");
  const Campaign c = read_campaign_string(block_campaign, "block.yaml");
  Communicator one;
  CampaignOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = (dir / "straight").string();
  const CampaignOutcome straight = run_campaign(c, o, one);
  ASSERT_TRUE(straight.complete) << straight.message;

  o.out_dir = (dir / "resumed").string();
  o.stop_after_runs = 2;
  const CampaignOutcome first = run_campaign(c, o, one);
  EXPECT_FALSE(first.complete);
  ASSERT_EQ(first.design.size(), 2u);
  const std::string partial = read_text(dir / "resumed" / "results.csv");
  o.stop_after_runs = 3;  // a second interruption
  EXPECT_FALSE(run_campaign(c, o, one).complete);
  o.stop_after_runs = 0;
  const CampaignOutcome resumed = run_campaign(c, o, one);
  ASSERT_TRUE(resumed.complete) << resumed.message;

  const std::string a = read_text(dir / "straight" / "results.csv"), b = read_text(dir / "resumed" / "results.csv");
  EXPECT_EQ(without_wall_time(a), without_wall_time(b));
  EXPECT_EQ(std::count(b.begin(), b.end(), '\n'), 1 + 6 + 2);
  // The runs finished before the interruption were not run again: their rows, wall time
  // included, are unchanged.
  std::stringstream p(partial), r(b);
  std::string lp, lr;
  for (int i = 0; i < 3; ++i) {
    std::getline(p, lp);
    std::getline(r, lr);
    EXPECT_EQ(lp, lr);
  }
  // Distinct seeds give distinct responses (the comparison above can fail).
  EXPECT_NE(straight.design[0].value("bounce_height_mm"), straight.design[1].value("bounce_height_mm"));
  EXPECT_TRUE(fs::exists(dir / "resumed" / "report.md"));
  EXPECT_TRUE(fs::exists(dir / "resumed" / "runs" / "p002_r1" / "trace.csv"));

  // A run killed half way leaves a folder without result.json: only that run is done again.
  fs::remove(dir / "resumed" / "runs" / "p003_r2" / "result.json");
  write(dir / "resumed" / "runs" / "p003_r2" / "trace.csv", "half written");
  const CampaignOutcome again = run_campaign(c, o, one);
  ASSERT_TRUE(again.complete);
  const std::string after = read_text(dir / "resumed" / "results.csv");
  EXPECT_EQ(without_wall_time(after), without_wall_time(a));
  std::stringstream x(b), y(after);
  int differing = 0;
  for (std::string lx, ly; std::getline(x, lx) && std::getline(y, ly);) differing += lx != ly;
  EXPECT_LE(differing, 1);  // at most the rerun's wall time
  EXPECT_NE(read_text(dir / "resumed" / "runs" / "p003_r2" / "trace.csv"), "half written");
  fs::remove_all(dir);
}

TEST(CampaignRunner, ReanalysedFromResultsCsvAloneGivesTheSameReport) {
  // A finished campaign's report rewritten from results.csv, its runs/ folders gone (what
  // `flail calibrate --reanalyse` does with a committed result): the same report.json.
  const fs::path dir = scratch("reanalyse");
  const Campaign c = read_campaign_string(block_campaign, "block.yaml");
  Communicator one;
  CampaignOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = (dir / "ran").string();
  ASSERT_TRUE(run_campaign(c, o, one).complete);
  fs::create_directories(dir / "copy");
  const std::string csv = read_text(dir / "ran" / "results.csv");
  write(dir / "copy" / "results.csv", csv);
  const CampaignOutcome again = reanalyse_campaign(c, (dir / "copy").string());
  ASSERT_TRUE(again.complete);
  EXPECT_EQ(read_text(dir / "copy" / "report.json"), read_text(dir / "ran" / "report.json"));
  EXPECT_EQ(read_text(dir / "copy" / "results.csv"), csv);  // not rewritten
  EXPECT_FALSE(fs::exists(dir / "copy" / "runs"));
  // A row of another campaign (a seed moved) and a missing row are refused, naming the file.
  std::string moved = csv;
  const std::size_t second_row = moved.find('\n', moved.find('\n') + 1) + 1;  // point 1, repeat 2
  std::size_t seed_field = second_row;
  for (int comma = 0; comma < 5; ++comma) seed_field = moved.find(',', seed_field) + 1;  // phase,point,label,x1,repeat,seed
  moved.insert(seed_field, "9");
  write(dir / "copy" / "results.csv", moved);
  try {
    (void)reanalyse_campaign(c, (dir / "copy").string());
    ADD_FAILURE() << "a foreign row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run the campaign instead"), std::string::npos) << e.what();
  }
  write(dir / "copy" / "results.csv", "phase,point\ndesign,1\n");
  EXPECT_THROW((void)reanalyse_campaign(c, (dir / "copy").string()), InputError);
  fs::remove_all(dir);
}

TEST(CalibrateCli, BadCampaignExitsTwoAndTouchesNothing) {
  const fs::path dir = scratch("cli_bad");
  std::string bad = block_campaign;
  bad.replace(bad.find("rig: bounce"), 11, "rig: bounse");
  write(dir / "bad.yaml", bad);
  write(dir / "out" / "keep.txt", "earlier results");
  const Cli r = flail_cli(fmt::format("calibrate {} --out {} --overwrite", (dir / "bad.yaml").string(), (dir / "out").string()), dir / "log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:2:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rig"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bounse"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out" / "keep.txt"), "earlier results");
  fs::remove_all(dir);
}

TEST(CalibrateCli, ForeignFolderIsRefusedWithoutOverwrite) {
  const fs::path dir = scratch("cli_foreign");
  write(dir / "c.yaml", block_campaign);
  write(dir / "out" / "keep.txt", "earlier results");
  const Cli r = flail_cli(fmt::format("calibrate {} --out {} -q", (dir / "c.yaml").string(), (dir / "out").string()), dir / "log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out" / "keep.txt"), "earlier results");
  fs::remove_all(dir);
}

// A run under way is reported every --progress-s of wall time: its folder, the runs done, its
// simulated time against the run's length, its stage and the time left; --progress-s 0 and -q
// print none of these lines (the line per finished run stays without -q).
TEST(CalibrateCli, RunsUnderWayReportTheirSimulatedTimeStageAndTimeLeft) {
  const fs::path dir = scratch("cli_progress");
  std::string c = block_campaign;
  c.replace(c.find("drop_height_mm: 50"), 18, "drop_height_mm: 300");
  write(dir / "c.yaml", c);
  const Cli r =
      flail_cli(fmt::format("calibrate {} --out {} --jobs 1 --stop-after-runs 1 --progress-s 0.002", (dir / "c.yaml").string(), (dir / "a").string()),
                dir / "log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::regex line(
      R"(flail calibrate: runs/p001_r1 under way \(0 of 6 done here\): t = ([0-9.e+-]+) of at most ([0-9.e+-]+) s, drop, [0-9]+s so far, about [0-9]+s left at the rate so far)");
  std::size_t lines = 0;
  double last = 0.0;
  for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), line); it != std::sregex_iterator(); ++it) {
    const double t = std::stod((*it)[1]), end = std::stod((*it)[2]);
    EXPECT_GE(t, last);  // the simulated time only grows
    EXPECT_GT(end, 0.3);  // a 300 mm drop falls for 0.25 s, and the run watches the rebound
    EXPECT_LE(t, end);
    last = t;
    ++lines;
  }
  EXPECT_GE(lines, 2u) << r.output;
  EXPECT_GT(last, 0.0) << r.output;
  EXPECT_NE(r.output.find("runs/p001_r1 ok:"), std::string::npos) << r.output;
  for (auto [quiet, out] : {std::pair{"--progress-s 0", "none"}, {"-q", "quiet"}}) {
    const Cli q =
        flail_cli(fmt::format("calibrate {} --out {} --jobs 1 --stop-after-runs 1 {}", (dir / "c.yaml").string(), (dir / out).string(), quiet),
                  dir / "log2.txt");
    ASSERT_EQ(q.code, 0) << q.output;
    EXPECT_EQ(q.output.find("under way"), std::string::npos) << q.output;
  }
  const Cli bad = flail_cli(fmt::format("calibrate {} --out {} --progress-s -1", (dir / "c.yaml").string(), (dir / "b").string()), dir / "log3.txt");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("--progress-s"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "b"));
  fs::remove_all(dir);
}

TEST(CalibrateCli, TwoMpiRanksShareTheRunsAndWriteOneResultsTable) {
  if (!built_with_mpi()) GTEST_SKIP() << "flail built without MPI";
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const fs::path dir = scratch("mpi");
  write(dir / "c.yaml", block_campaign);
  const Cli serial =
      flail_cli(fmt::format("calibrate {} --out {} -q --jobs 1", (dir / "c.yaml").string(), (dir / "serial").string()), dir / "log1.txt");
  ASSERT_EQ(serial.code, 0) << serial.output;
  const std::string mpirun =
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun --oversubscribe -np 2";
  const std::string cmd = fmt::format("{} {} calibrate {} --out {} --jobs 1 > {} 2>&1", mpirun, FLAIL_BINARY, (dir / "c.yaml").string(),
                                      (dir / "mpi").string(), (dir / "log2.txt").string());
  const int status = std::system(cmd.c_str());
  const std::string log = read_text(dir / "log2.txt");
  ASSERT_EQ(WEXITSTATUS(status), 0) << log;
  EXPECT_NE(log.find("on 2 processes"), std::string::npos) << log;
  EXPECT_EQ(without_wall_time(read_text(dir / "serial" / "results.csv")), without_wall_time(read_text(dir / "mpi" / "results.csv")));
  EXPECT_TRUE(fs::exists(dir / "mpi" / "report.md"));
  fs::remove_all(dir);
}

namespace {

struct CiCase {
  const char* file;
  double expected_calibrated;  // NaN: no analytic value (accumulation)
  double tolerance;
};

// Test names in ctest show the file, not the bytes of the struct.
[[maybe_unused]] void PrintTo(const CiCase& c, std::ostream* os) { *os << c.file; }

}  // namespace

class CiCampaign : public ::testing::TestWithParam<CiCase> {};

TEST_P(CiCampaign, RunsToAReportAndCalibratesTheAnalyticValue) {
  // The reduced campaigns use stand-in specimens with analytic answers: a sphere's bounce
  // e = sqrt(h/H) (dt 0.1 Rayleigh: restitution 1-2 % low, tolerance 0.01), a block slides
  // at mu_s = tan(theta) and a cylinder rolls at mu_r = tan(theta) (tolerance 1.5 %).
  const CiCase p = GetParam();
  const Campaign c = read_campaign_file(std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration/ci/" + p.file);
  const fs::path dir = scratch(std::string("ci_") + p.file);
  Communicator one;
  CampaignOptions o;
  o.quiet = true;
  o.jobs = 2;
  o.out_dir = dir.string();
  const CampaignOutcome out = run_campaign(c, o, one);
  ASSERT_TRUE(out.complete) << out.message;
  EXPECT_EQ(out.design.size(), c.design.points.size() * static_cast<std::size_t>(c.repeats));
  for (const auto& r : out.design) EXPECT_EQ(r.status, "ok") << r.folder << ": " << r.note;
  const std::string report = read_text(dir / "report.md");
  EXPECT_NE(report.find("## Design and responses"), std::string::npos);
  if (c.design.type == "ccd") {
    EXPECT_NE(report.find("| Model |"), std::string::npos) << report;
  }
  if (c.rig.rig == "accumulation") {
    EXPECT_TRUE(fs::exists(dir / "figures" / "pile.png"));
  }
  if (c.verify) {
    ASSERT_EQ(out.verification.size(), static_cast<std::size_t>(c.verification_repeats));
    EXPECT_NE(report.find("Verification at the calibrated values"), std::string::npos);
  }
  if (std::isfinite(p.expected_calibrated)) {
    ASSERT_EQ(out.verification.size(), static_cast<std::size_t>(c.verification_repeats));
    const double calibrated = out.verification.front().actual[0];
    std::printf("[measured] %s: calibrated %.5f (analytic %.5f), verification %s = %.4f (target %.4f)\n", p.file, calibrated, p.expected_calibrated,
                c.response.c_str(), out.verification.front().value(c.response), c.target);
    EXPECT_NEAR(calibrated, p.expected_calibrated, p.tolerance);
    EXPECT_NEAR(out.verification.front().value(c.response) / c.target, 1.0, 0.02);
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Reduced, CiCampaign,
    ::testing::Values(CiCase{"bounce-restitution-ci.yaml", std::sqrt(23.04 / 100.0), 0.01},
                      CiCase{"incline-static-friction-ci.yaml", std::tan(32.48 * flail::pi / 180.0), 0.015 * std::tan(32.48 * flail::pi / 180.0)},
                      CiCase{"incline-rolling-friction-ci.yaml", std::tan(2.78 * flail::pi / 180.0), 0.015 * std::tan(2.78 * flail::pi / 180.0)},
                      CiCase{"accumulation-steepest-ascent-ci.yaml", std::nan(""), 0.0}, CiCase{"accumulation-ccd-ci.yaml", std::nan(""), 0.0}),
    [](const ::testing::TestParamInfo<CiCase>& param_info) {
      std::string n = param_info.param.file;
      n = n.substr(0, n.find('.'));
      std::replace(n.begin(), n.end(), '-', '_');
      return n;
    });

TEST(CalibrateCli, PrintedRigScenarioRunsWithFlailRun) {
  // The rigs are scenarios: --print-scenario gives YAML that `flail run` accepts.
  const fs::path dir = scratch("print");
  fs::create_directories(dir);
  const std::string campaign = std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration/ci/incline-static-friction-ci.yaml";
  const Cli printed = flail_cli(fmt::format("calibrate {} --print-scenario", campaign), dir / "rig.yaml");
  ASSERT_EQ(printed.code, 0) << printed.output;
  EXPECT_NE(printed.output.find("shape: plate"), std::string::npos) << printed.output;
  EXPECT_NE(printed.output.find("body: 0"), std::string::npos) << printed.output;
  const Cli run = flail_cli(fmt::format("run {} --out {} --quiet", (dir / "rig.yaml").string(), (dir / "run").string()), dir / "log.txt");
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
  fs::remove_all(dir);
}

TEST(CampaignDesign, CentrePointsAreReplicatesWithSeedsOfTheirOwn) {
  // A CCD's centre points repeat one set of values: each recurrence runs with other seeds
  // (identical runs would leave the ANOVA no pure error); distinct points share the seeds.
  std::string text = read_text(std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration/ci/accumulation-ccd-ci.yaml");
  const auto at = text.find("centre_points: 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "centre_points: 3");
  const fs::path dir = scratch(fmt::format("centre_{}", ::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "c.yaml") << text;
  const Campaign c = read_campaign_file((dir / "c.yaml").string());
  const std::vector<flail::calib::RunRecord> runs = flail::calib::design_runs(c);
  ASSERT_EQ(runs.size(), c.design.points.size() * static_cast<std::size_t>(c.repeats));
  std::map<std::vector<double>, std::set<std::uint64_t>> seeds;
  for (const auto& r : runs) EXPECT_TRUE(seeds[r.actual].insert(r.seed).second) << "two runs of the same values with seed " << r.seed;
  std::size_t most = 0;
  for (const auto& [values, s] : seeds) most = std::max(most, s.size());
  EXPECT_EQ(most, 3u * static_cast<std::size_t>(c.repeats));  // the centre
  EXPECT_EQ(seeds.size(), c.design.points.size() - 2);  // the other points once each
  EXPECT_EQ(runs.front().seed, c.seeds.front());  // a first occurrence keeps the campaign's seeds
  std::set<std::uint64_t> all;
  for (const auto& [values, s] : seeds) all.insert(s.begin(), s.end());
  EXPECT_EQ(*all.rbegin(), c.seeds.back() + 20000);
  fs::remove_all(dir);
}

TEST(CampaignAnalysis, APointWithoutAResponseIsNeverTheSteepestAscentsBest) {
  // A group whose run measured no angle (NaN) has no relative error: the best point is the
  // least error among the others (a NaN compared as "not worse" once made it the best, and
  // then every later point beat it).
  const Campaign c = read_campaign_file(std::string(FLAIL_SOURCE_DIR) + "/scenarios/calibration/ci/accumulation-steepest-ascent-ci.yaml");
  ASSERT_EQ(c.design.points.size(), 3u);
  std::vector<flail::calib::RunRecord> runs = flail::calib::design_runs(c);
  ASSERT_EQ(runs.size(), 3u);
  const double angle[3] = {23.0, std::nan(""), 30.0};  // A: 0.6 % from 22.86, C: none, E: 31 %
  for (std::size_t k = 0; k < 3; ++k) runs[k].values = {{c.response, angle[k]}};
  const flail::calib::CampaignAnalysis a = flail::calib::analyse(c, runs);
  EXPECT_EQ(a.points[a.best_point].label, "A");
  EXPECT_EQ(a.calibrated, c.design.points[0].actual);
  // The report says that this value is a design point, not a fitted optimum.
  const fs::path dir = fs::temp_directory_path() / "flail_steepest_report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  flail::calib::write_report(c, a, runs, {}, dir);
  const std::string md = read_text(dir / "report.md");
  EXPECT_NE(md.find("the value below is its point **A**, the one whose mean response came nearest the target"), std::string::npos) << md;
  EXPECT_NE(md.find("| factor | nearest point | study |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| factor | calibrated | study |"), std::string::npos) << md;
  fs::remove_all(dir);
}
