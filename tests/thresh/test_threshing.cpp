// Threshing device and run (issue 8; docs/threshing.md): device geometry against its
// parameters, what passes the grate, a lone grain in the turning drum, the non-threshing
// accounting limits, and the CI scenario end to end.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"
#include "flail/thresh/device.hpp"
#include "flail/thresh/monitor.hpp"

using namespace flail;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The CI scenario's text with replacements (key text -> new text).
std::string ci_text(const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string s = read_text(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing" / "ci.yaml");
  for (const auto& [from, to] : edits) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
  }
  return s;
}

double radial(const Vec3& x) { return std::hypot(x.x(), x.z()); }

const MeshWall& mesh_named(const Simulation& sim, const std::string& name) {
  for (const auto& m : sim.meshes()) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no mesh " + name);
}

// A device with the drum at rest and no plants fed during the test (the feed starts late),
// plus the scenario's own particles.
Scenario still_device(const std::string& particles, double rpm = 0.0) {
  std::string text =
      ci_text({{"speed_rpm: 600", fmt::format("speed_rpm: {}", rpm)}, {"orientation: aligned", "orientation: aligned\n    start_s: 100"}});
  text += particles;
  return io::read_scenario_string(text, "<device test>");
}

}  // namespace

TEST(ThreshingDevice, GeometryMatchesItsParameters) {
  const Scenario s = still_device("");
  const thresh::DeviceGeometry g = thresh::device_geometry(s.threshing);
  EXPECT_DOUBLE_EQ(g.tip_radius, 0.288);  // the study's 576 mm drum
  EXPECT_NEAR(g.concave_radius - g.tip_radius, 0.02, 1e-12);  // the scenarios' clearance (the default)
  const thresh::DeviceGeometry turning = thresh::device_geometry(still_device("", 600.0).threshing);
  EXPECT_NEAR(turning.omega * turning.tip_radius, 18.1, 0.05);  // ~18 m/s at 600 r/min (study §4)
  // Bars: the largest count whose gap is at least the requested opening.
  EXPECT_GE(g.grate.bar_gap, s.threshing.bar_gap);
  const double arc = g.concave_radius * s.threshing.concave_wrap_deg * pi / 180.0;
  EXPECT_LT(arc / g.grate.bars - s.threshing.bar_width, s.threshing.bar_gap);  // one more bar would not fit
  EXPECT_NEAR(g.grate.wire_gap, s.threshing.length / (g.grate.wires - 1) - s.threshing.wire_thickness, 1e-12);

  Scenario with_particle = s;
  Simulation sim(still_device(R"(particles:
  - {name: probe, material: grain, fill: list, spheres: [{position_m: [0, 0.64, 0], radius_m: 0.0015}]}
)"));
  // Tooth tips at the tip radius, drum tube at the drum radius.
  const MeshWall& drum = mesh_named(sim, "drum");
  double r_max = 0.0, r_min = 1.0;
  for (const Vec3& v : drum.body.vertices()) {
    if (v.y() < 0.001 || v.y() > s.threshing.length - 0.001) continue;  // end discs
    r_max = std::max(r_max, radial(v));
    r_min = std::min(r_min, radial(v));
  }
  EXPECT_NEAR(r_max, g.tip_radius, 1e-3);  // tooth corners: tip radius within the tooth's half thickness
  EXPECT_GE(r_max, g.tip_radius - 1e-12);
  EXPECT_LT(r_min, g.drum_radius);  // tooth roots sink below the tube facets
  // Grate: inner surface at the concave radius, outer at + bar depth, within the wrap angle.
  const MeshWall& concave = mesh_named(sim, "concave");
  double c_min = 1.0, c_max = 0.0, a_min = 10.0, a_max = -10.0;
  for (const Vec3& v : concave.body.vertices()) {
    c_min = std::min(c_min, radial(v));
    c_max = std::max(c_max, radial(v));
    double a = std::atan2(v.z(), v.x());
    if (a < 0) a += 2 * pi;
    a_min = std::min(a_min, a);
    a_max = std::max(a_max, a);
  }
  EXPECT_GE(c_min, g.concave_radius - 1e-12);
  EXPECT_LT(c_min, g.concave_radius + 1e-3);
  EXPECT_NEAR(c_max, g.concave_outer, 2e-3);
  EXPECT_NEAR(a_min * 180 / pi, 210.0, 1.0);
  EXPECT_NEAR(a_max * 180 / pi, 330.0, 1.0);
  EXPECT_EQ(concave.body.triangle_count(), static_cast<std::size_t>(12 * (g.grate.bars + 24 * g.grate.wires)));
}

TEST(ThreshingDevice, ClassifiesWhereAPointIs) {
  const thresh::DeviceGeometry g = thresh::device_geometry(still_device("").threshing);
  using thresh::Place;
  EXPECT_EQ(thresh::classify(g, Vec3(0, 0.5, -0.30)).place, Place::drum);
  const auto below = thresh::classify(g, Vec3(0.05, 1.27, -0.45));
  EXPECT_EQ(below.place, Place::concave);
  EXPECT_EQ(below.bin, g.bins - 1);
  EXPECT_EQ(thresh::classify(g, Vec3(0.05, 0.01, -0.45)).bin, 0);
  EXPECT_EQ(thresh::classify(g, Vec3(0.6, 0.5, 0.0)).place, Place::outlet);
  EXPECT_EQ(thresh::classify(g, Vec3(-0.6, 0.5, -0.1)).place, Place::inlet);
}

TEST(ThreshingDevice, AGrainSizedSpherePassesTheGrateAStemDoesNot) {
  omp_set_num_threads(1);
  const thresh::DeviceGeometry g = thresh::device_geometry(still_device("").threshing);
  // Above an opening at the bottom: between two bars, between two wires.
  const double step = (g.concave_to - g.concave_from) / (g.grate.bars - 1);
  const double a = g.concave_from + (std::floor((1.5 * pi - g.concave_from) / step) + 0.5) * step;
  const double pitch = g.length / (g.grate.wires - 1);
  const double y = 16.5 * pitch;
  const double r = g.tip_radius + 0.5 * (g.concave_radius - g.tip_radius);
  // Grain: 3 mm across (Table 1). Stem: the plant's 200 mm x 5 mm stem as one rigid rod
  // along the axis, over the same gap between bars.
  std::string spheres;
  for (int k = 0; k < 40; ++k) {
    spheres += fmt::format("      - {{position_m: [{}, {}, {}], radius_m: 0.0025, body: 0}}\n", (g.concave_radius - 0.004) * std::cos(a),
                           0.3 + 0.005 * k, (g.concave_radius - 0.004) * std::sin(a));
  }
  Simulation sim(still_device(fmt::format(R"(particles:
  - {{name: grain, material: grain, fill: list, spheres: [{{position_m: [{}, {}, {}], radius_m: 0.0015}}]}}
  - name: stem
    material: stem
    fill: list
    spheres:
{})",
                                          r * std::cos(a), y, r * std::sin(a), spheres)));
  sim.run_steps(static_cast<std::uint64_t>(0.12 / sim.time_step()));
  const auto& p = sim.particles();
  const Vec3 grain = p.position[static_cast<std::size_t>(sim.index_of(0))];
  EXPECT_EQ(thresh::classify(g, grain).place, thresh::Place::concave) << grain.transpose();
  for (ParticleId id = 1; id <= 40; ++id) {
    const Vec3 x = p.position[static_cast<std::size_t>(sim.index_of(id))];
    EXPECT_EQ(thresh::classify(g, x).place, thresh::Place::drum) << "stem sphere " << id << " at " << x.transpose();
    EXPECT_LT(radial(x), g.concave_radius);
  }
}

TEST(ThreshingDevice, ALoneGrainIsCarriedAtAboutTheToothSpeed) {
  omp_set_num_threads(1);
  // A grain-sized sphere released in the threshing space above the drum, in the path of the
  // tooth columns; the study sees grains at about 18 m/s at 600 r/min (tip radius x omega).
  const thresh::DeviceGeometry g = thresh::device_geometry(still_device("").threshing);
  const double r = g.tip_radius + 0.01;
  const Scenario turning_device = still_device(fmt::format(R"(particles:
  - {{name: grain, material: grain, fill: list, spheres: [{{position_m: [{}, 0.61, {}], radius_m: 0.0015}}]}}
)",
                                                           r * std::cos(0.5 * pi), r * std::sin(0.5 * pi)),
                                               600.0);
  Simulation sim(turning_device);
  const thresh::DeviceGeometry turning = thresh::device_geometry(turning_device.threshing);
  const double tip_speed = turning.omega * turning.tip_radius;
  // Speeds while the grain is in the threshing space after the first tooth hit, sampled
  // every 0.2 ms until it leaves through the grate (a free grain is smaller than the openings).
  std::vector<double> speeds;
  double peak = 0.0;
  const auto per_sample = static_cast<std::uint64_t>(std::max(1.0, std::round(2e-4 / sim.time_step())));
  for (int k = 0; k < 1000; ++k) {
    sim.run_steps(per_sample);
    const double v = sim.velocity(0).norm();
    const Vec3 x = sim.particles().position[0];
    if (thresh::classify(turning, x).place != thresh::Place::drum) break;
    peak = std::max(peak, v);
    if (peak > 2.0) speeds.push_back(v);
  }
  ASSERT_GT(speeds.size(), 20u) << "the grain was not hit or left at once";
  std::sort(speeds.begin(), speeds.end());
  const double median = speeds[speeds.size() / 2];
  std::printf("[measured] lone grain: median speed %.2f m/s over %zu samples in the threshing space, peak %.2f m/s, tooth tip speed %.2f m/s\n",
              median, speeds.size(), peak, tip_speed);
  EXPECT_GT(median, 0.6 * tip_speed);
  EXPECT_LT(median, 1.3 * tip_speed);
  EXPECT_GT(peak, 0.9 * tip_speed);
  EXPECT_LT(peak, 2.0 * tip_speed);  // a hit gives at most (1 + e) times the tooth speed
}

class ThreshingAccounting : public ::testing::TestWithParam<const char*> {};

// Bonded half glumes (the CI scenario) and rigid ones (the workstation's) count alike.
TEST_P(ThreshingAccounting, UnbreakableGlumesGiveAllAndZeroStrengthNone) {
  omp_set_num_threads(2);
  const std::string glumes = GetParam();
  auto run = [&](const std::string& strength) {
    const Scenario s = io::read_scenario_string(
        ci_text({{"name: half_glume_half_glume, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, "
                  "critical_normal_stress_pa: 1.0e6, critical_shear_stress_pa: 1.0e6",
                  "name: half_glume_half_glume, normal_stiffness_per_area_n_m3: 3.125e8, shear_stiffness_per_area_n_m3: 1.5625e8, "
                  "critical_normal_stress_pa: " +
                      strength + ", critical_shear_stress_pa: " + strength},
                 {"plant: {fidelity: coarse, grain_model: rigid}", "plant: {fidelity: coarse, grain_model: rigid, glume_model: " + glumes + "}"}}),
        "<accounting>");
    Simulation sim(s);
    const thresh::ThreshingMonitor monitor(sim.scenario(), s.threshing);
    sim.run_steps(50);
    // Rigid halves: 28 grains + 56 half glumes are bodies, and no glume_internal bond formed.
    EXPECT_EQ(sim.rigid_bodies().size(), glumes == "rigid" ? 84u : 28u);
    return monitor.measure(sim);
  };
  const thresh::ThreshingState strong = run("1.0e30");
  ASSERT_EQ(strong.plants_fed, 1u);
  EXPECT_EQ(strong.grains_fed, 28u);
  EXPECT_EQ(strong.unthreshed, 28u);
  EXPECT_DOUBLE_EQ(strong.non_threshing_rate(), 1.0);
  const thresh::ThreshingState none = run("0");
  EXPECT_EQ(none.grains_fed, 28u);
  EXPECT_EQ(none.unthreshed, 0u);
  EXPECT_DOUBLE_EQ(none.non_threshing_rate(), 0.0);
  EXPECT_EQ(none.attached_to_rachis, 28u);  // the other bonds hold
  // Per plant (the bootstrap's clusters): the one plant holds every unthreshed grain.
  EXPECT_EQ(strong.plant_index, std::vector<std::size_t>{0});
  EXPECT_EQ(strong.unthreshed_by_plant, std::vector<std::size_t>{28});
  EXPECT_EQ(none.unthreshed_by_plant, std::vector<std::size_t>{0});
  for (const auto* st : {&strong, &none}) {
    std::size_t grains = 0, glumes_counted = 0;
    for (int p = 0; p < thresh::place_count; ++p) {
      grains += st->grains.count[static_cast<std::size_t>(p)];
      glumes_counted += st->half_glumes.count[static_cast<std::size_t>(p)];
    }
    EXPECT_EQ(grains, st->grains_fed);
    EXPECT_EQ(glumes_counted, 2 * st->grains_fed);
  }
}

INSTANTIATE_TEST_SUITE_P(GlumeModels, ThreshingAccounting, ::testing::Values("bonded", "rigid"));

TEST(ThreshingRun, CiScenarioEndToEndWithEveryReportSection) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("flail_thresh_ci_{}", ::getpid());
  fs::remove_all(dir);
  const std::string cmd = fmt::format("{} run -q {}/scenarios/threshing/ci.yaml --out {} 2>&1", FLAIL_BINARY, FLAIL_SOURCE_DIR, dir.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  ASSERT_TRUE(summary.contains("threshing"));
  const auto& t = summary["threshing"];
  EXPECT_EQ(t["plants_fed"], 1);
  EXPECT_EQ(t["grains_fed"], 28);
  std::size_t placed = 0;
  for (const char* p : {"in_drum", "through_concave", "straw_outlet", "inlet"}) placed += t["grains"][p]["count"].get<std::size_t>();
  EXPECT_EQ(placed, 28u);
  ASSERT_EQ(t["per_plant"].size(), 1u);
  EXPECT_EQ(t["per_plant"][0]["grains"], 28);
  EXPECT_EQ(t["per_plant"][0]["unthreshed"], t["unthreshed_grains"]);
  EXPECT_TRUE(t["non_threshing_rate_ci95"].is_null());  // one plant: no interval over plants
  EXPECT_EQ(t["tracked"].size(), 7u);
  const std::string report = read_text(dir / "report.md");
  for (const char* section : {"## Device", "## Run", "## Non-threshing rate", "## Where the grains went", "## Glumes and straw",
                              "## Drum torque and power", "## Velocity traces", "## Bond breaks", "## Files"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  // Numbers rounded to meaningful digits: no run of 7 or more decimals (0.020000000000000018).
  std::smatch long_number;
  EXPECT_FALSE(std::regex_search(report, long_number, std::regex("[0-9]\\.[0-9]{7,}"))) << long_number.str();
  EXPECT_NE(report.find("| concave_clearance_m | 0.02 |"), std::string::npos) << report;
  for (const char* f : {"threshing.csv", "tracked.csv", "bond_breaks.csv", "mesh_forces.csv", "particles.pvd", "scenario.resolved.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  if (std::system("gnuplot --version > /dev/null 2>&1") == 0) {
    for (const char* f : {"non_threshing.png", "drum_torque_power.png", "velocity_traces.png", "grain_bins.png"})
      EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  // Traces: one row per tracked object every threshing.track_interval_s (0.25 ms, a quarter of
  // the output interval): 4 samples per output interval over 4 ms, and at t = 0 and at the end
  // (the last step, a little after the last whole interval: 6 outputs), the outputs among them.
  const std::string traces = read_text(dir / "tracked.csv");
  EXPECT_NE(traces.find("grain 5 of plant 0"), std::string::npos);
  EXPECT_NE(traces.find("glume 5 half 1 of plant 0"), std::string::npos);
  auto times_of = [&](const std::string& file) {
    std::set<std::string> times;
    std::istringstream in(read_text(dir / file));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) times.insert(line.substr(0, line.find(',')));
    return times;
  };
  const std::set<std::string> trace_times = times_of("tracked.csv"), output_times = times_of("threshing.csv");
  EXPECT_EQ(trace_times.size(), 18u);
  EXPECT_EQ(output_times.size(), 6u);
  for (const auto& when : output_times) EXPECT_TRUE(trace_times.count(when)) << when;
  std::size_t rows = 0;
  for (char ch : traces) rows += ch == '\n' ? 1 : 0;
  EXPECT_EQ(rows, 1 + 18 * 7u);  // header, 7 tracked objects at each sample
  fs::remove_all(dir);
}

TEST(ThreshingState, TheCropHasPassedTheDrumOnlyWhenEveryGrainIsThroughTheConcaveOrOut) {
  flail::thresh::ThreshingState s;
  s.plants_fed = 3;
  s.grains_fed = 84;
  auto at = [&](flail::thresh::Place p) -> std::size_t& { return s.grains.count[static_cast<std::size_t>(p)]; };
  at(flail::thresh::Place::concave) = 4;
  at(flail::thresh::Place::outlet) = 80;
  EXPECT_TRUE(s.crop_passed(3));
  EXPECT_FALSE(s.crop_passed(4)) << "a plant not fed yet";
  at(flail::thresh::Place::outlet) = 79;
  at(flail::thresh::Place::drum) = 1;
  EXPECT_FALSE(s.crop_passed(3)) << "a grain in the drum";
  at(flail::thresh::Place::drum) = 0;
  at(flail::thresh::Place::inlet) = 1;
  EXPECT_FALSE(s.crop_passed(3)) << "a grain in front of the drum (on the chute, or thrown back out)";
  flail::thresh::ThreshingState none;
  none.plants_fed = 3;
  EXPECT_FALSE(none.crop_passed(3)) << "no grain fed";
}

TEST(ThreshingRun, StopWhenClearDoesNotEndTheRunWhileTheCropIsStillOnTheChute) {
  // The plant is fed at rest (speed 0): it lies on the chute in front of the inlet, every plant
  // is fed and no grain is in the drum, but the crop has not passed it: with
  // threshing.stop_when_clear the run goes on to time.duration_s like one without, and says
  // the crop did not pass (crop_passed_drum false). The stopping itself: RunWriter calls
  // ThreshingState::crop_passed at each output (test above); the study's threshing campaign
  // (docs/results/study) ends its runs this way.
  for (const bool stop : {true, false}) {
    const fs::path dir = fs::temp_directory_path() / fmt::format("flail_thresh_clear_{}_{}", ::getpid(), stop);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string text = ci_text({{"speed_m_s: 8", "speed_m_s: 0"},
                                      {"  track_interval_s: 0.00025", fmt::format("  stop_when_clear: {}\n  track_interval_s: 0.00025", stop)},
                                      {"output: {interval_s: 0.001, vtk: true}", "output: {interval_s: 0.001, vtk: false}"}});
    std::ofstream(dir / "clear.yaml") << text;
    const std::string cmd = fmt::format("{} run -q {} --out {} 2>&1", FLAIL_BINARY, (dir / "clear.yaml").string(), (dir / "run").string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto summary = nlohmann::json::parse(read_text(dir / "run" / "summary.json"));
    EXPECT_EQ(summary["status"], "completed");
    EXPECT_EQ(summary["threshing"]["grains"]["in_drum"]["count"], 0);
    EXPECT_GT(summary["threshing"]["grains"]["inlet"]["count"].get<int>(), 0);
    EXPECT_EQ(summary["threshing"]["crop_passed_drum"], false);
    EXPECT_GT(summary["simulated_time_s"].get<double>(), 0.0039);
    EXPECT_FALSE(summary.contains("message")) << summary["message"];
    fs::remove_all(dir);
  }
}

TEST(ThreshingRun, PaperScaleScenarioStartsAndPrintsItsSize) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("flail_thresh_paper_{}", ::getpid());
  fs::remove_all(dir);
  const std::string cmd =
      fmt::format("{} run {}/scenarios/threshing/paper.yaml --out {} --stop-after-steps 3 -t 2 2>&1", FLAIL_BINARY, FLAIL_SOURCE_DIR, dir.string());
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  ASSERT_EQ(pclose(pipe), 0) << out;
  EXPECT_NE(out.find("100 copies of plant (15977 spheres"), std::string::npos) << out;
  EXPECT_NE(out.find("at full feed"), std::string::npos) << out;
  EXPECT_NE(out.find("estimated wall time"), std::string::npos) << out;
  fs::remove_all(dir);
}

// The two paper-scale scenarios read, and they are what docs/threshing.md says: paper.yaml the
// study's model (full plants with rigid grains and half glumes, the study's 2.5e-6 s, member
// damping shared, the chain's seam strength, the glume's bonds on the coarse glume's disk),
// paper-bonded.yaml the bonded plants at their own 20 % Rayleigh step.
TEST(ThreshingScenarios, ThePaperScaleFilesHaveTheStudysModelAndTheBondedOne) {
  const fs::path dir = fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "threshing";
  const Scenario study = io::read_scenario_file((dir / "paper.yaml").string());
  const Scenario bonded = io::read_scenario_file((dir / "paper-bonded.yaml").string());
  for (const Scenario* s : {&study, &bonded}) {
    EXPECT_TRUE(s->threshing.enabled);
    EXPECT_EQ(s->threshing.plants, 100u);
    EXPECT_EQ(s->threshing.plant.fidelity, "full");
    EXPECT_EQ(s->threshing.feed_rate, 12.0);
    EXPECT_EQ(s->threshing.speed_rpm, 600.0);
    EXPECT_EQ(s->duration, 0.5);
  }
  EXPECT_EQ(study.threshing.plant.grain_model, "rigid");
  EXPECT_EQ(study.threshing.plant.glume_model, "rigid");
  EXPECT_EQ(study.time_step, 2.5e-6);
  EXPECT_EQ(study.contact.member_damping, MemberDamping::shared);
  EXPECT_TRUE(study.threshing.stop_when_clear);
  EXPECT_EQ(bonded.threshing.plant.grain_model, "bonded");
  EXPECT_EQ(bonded.threshing.plant.glume_model, "bonded");
  EXPECT_EQ(bonded.time_step, 0.0);  // its Rayleigh fraction sets it
  const double coarse_glume_sphere = 0.0004833011465755714;  // `flail plant build --fidelity coarse`: the half glume's spheres
  std::set<std::string> on_coarse_disk;
  for (const auto& b : study.bond_types) {
    if (b.name == "half_glume_half_glume") {
      EXPECT_EQ(b.critical_normal_stress, 86989.1180750098);  // docs/results/study/threshing-glume-bond
      EXPECT_EQ(b.critical_shear_stress, 86989.1180750098);
    }
    if (b.bonded_disk_radius == coarse_glume_sphere) on_coarse_disk.insert(b.name);
  }
  EXPECT_EQ(on_coarse_disk, (std::set<std::string>{"glume_rachis", "half_glume_half_glume", "glume_grain"}));
}
