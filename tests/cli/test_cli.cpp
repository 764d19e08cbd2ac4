// The `flail` command line: exit codes, messages, the run folder and its files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::read;
using cli_test::Result;
using cli_test::run_flail;
using cli_test::temp_dir;
using cli_test::write;

std::string fmt_number(double duration) {
  char text[64];
  std::snprintf(text, sizeof text, "duration_s: %g", duration);
  return text;
}

std::string fmt_frame(long k) {
  char name[64];
  std::snprintf(name, sizeof name, "vtk/particles_%06ld.vtp", k);
  return name;
}

const std::string small_scenario = R"(name: small
seed: 3
time: {duration_s: 0.02, rayleigh_fraction: 0.2}
)" + cli_test::glass_and_steel +
    R"(walls:
  - {name: bin, type: box, material: steel, min_m: [0, 0, 0], max_m: [0.02, 0.02, 0.05]}
particles:
  - name: beads
    material: glass
    fill: lattice
    radius: {distribution: fixed, value_m: 0.001}
    region: {type: box, min_m: [0, 0, 0], max_m: [0.02, 0.02, 0.02]}
    count: 200
output:
  interval_s: 0.005
  probes: [0, 7]
)";

}  // namespace

TEST(Cli, HelpListsCommandsAndExitsZero) {
  const Result r = run_flail("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("run"), std::string::npos);
  const Result run_help = run_flail("run --help");
  EXPECT_EQ(run_help.code, 0);
  EXPECT_NE(run_help.output.find("--threads"), std::string::npos);
  EXPECT_NE(run_help.output.find("Exit codes"), std::string::npos);
}

TEST(Cli, UnknownOptionIsExitTwo) {
  EXPECT_EQ(run_flail("run --no-such-option").code, 2);
  EXPECT_EQ(run_flail("").code, 2);
}

TEST(Cli, RunWritesACompleteRunFolder) {
  const fs::path dir = temp_dir("run");
  write(dir / "s.yaml", small_scenario);
  const Result r = run_flail("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string() + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Rayleigh time step"), std::string::npos);
  const fs::path out = dir / "out";
  for (const char* f : {"scenario.resolved.yaml", "summary.json", "timeseries.csv", "probes.csv", "particles.pvd", "vtk/particles_000000.vtp",
                        "vtk/particles_000004.vtp"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  EXPECT_EQ(summary["particles"], 200);
  EXPECT_GT(summary["steps"].get<int>(), 100);
  EXPECT_NEAR(summary["simulated_time_s"].get<double>(), 0.02, 1e-5);
  EXPECT_GT(summary["particle_steps_per_second"].get<double>(), 0.0);
  EXPECT_GT(summary["contacts"].get<int>(), 0);
  // Snapshots at t = 0, 5, 10, 15 ms and the final state (a last partial interval may add
  // one): time series, probes and the .pvd series hold the same frames.
  const std::string series = read(out / "timeseries.csv");
  const auto frames = std::count(series.begin(), series.end(), '\n') - 1;
  EXPECT_TRUE(frames == 5 || frames == 6) << frames;
  const std::string pvd = read(out / "particles.pvd");
  EXPECT_NE(pvd.find(fmt_frame(frames - 1)), std::string::npos);
  EXPECT_EQ(pvd.find(fmt_frame(frames)), std::string::npos);
  const std::string probes = read(out / "probes.csv");
  EXPECT_EQ(std::count(probes.begin(), probes.end(), '\n'), 1 + frames * 2);
  EXPECT_NE(series.substr(series.rfind('\n', series.size() - 2) + 1).find("0.02"), std::string::npos);
  // The VTK file declares 200 points and its appended block holds the declared bytes.
  const std::string vtp = read(out / "vtk/particles_000004.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"200\""), std::string::npos);
  const auto start = vtp.find("<AppendedData encoding=\"raw\">");
  ASSERT_NE(start, std::string::npos);
  const auto underscore = vtp.find('_', start);
  std::uint64_t first_block = 0;
  std::memcpy(&first_block, vtp.data() + underscore + 1, 8);
  EXPECT_EQ(first_block, 200u * 3u * 8u);  // Points: 200 x 3 Float64
  // The resolved scenario runs again with identical results.
  const Result again = run_flail("run " + (out / "scenario.resolved.yaml").string() + " --out " + (dir / "again").string() + " -q");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(read(dir / "again" / "probes.csv"), probes);
}

TEST(Cli, RefusesNonEmptyFolderUnlessOverwrite) {
  const fs::path dir = temp_dir("exists");
  write(dir / "s.yaml", small_scenario);
  fs::create_directories(dir / "out");
  write(dir / "out" / "precious.txt", "keep me");
  const Result r = run_flail("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not empty"), std::string::npos) << r.output;
  EXPECT_EQ(read(dir / "out" / "precious.txt"), "keep me");
  EXPECT_EQ(run_flail("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string() + " --overwrite -q").code, 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "precious.txt"));
}

TEST(Cli, BadScenarioIsExitTwoAndTouchesNothing) {
  const fs::path dir = temp_dir("bad");
  std::string bad = small_scenario;
  bad.replace(bad.find("poisson_ratio: 0.25"), 19, "poisson_ratio: 0.75");
  write(dir / "bad.yaml", bad);
  fs::create_directories(dir / "out");
  write(dir / "out" / "old.txt", "earlier results");
  const Result r = run_flail("run " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string() + " --overwrite");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.yaml:5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("materials[0].poisson_ratio: 0.75 is out of range; expected a value in (-1, 0.5)"), std::string::npos) << r.output;
  EXPECT_EQ(read(dir / "out" / "old.txt"), "earlier results");
  EXPECT_EQ(run_flail("run " + (dir / "missing.yaml").string()).code, 2);
}

TEST(Cli, TimeStepAboveRayleighNeedsForce) {
  const fs::path dir = temp_dir("dt");
  std::string s = small_scenario;
  s.replace(s.find("rayleigh_fraction: 0.2"), 22, "rayleigh_fraction: 1.5");
  write(dir / "s.yaml", s);
  const Result r = run_flail("run " + (dir / "s.yaml").string() + " --out " + (dir / "a").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("exceeds the Rayleigh time step"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a"));
}

TEST(Cli, DivergedRunIsExitThreeAndKeepsLastGoodSnapshot) {
  // A far too large (forced) time step: spheres fired at each other overlap past the limit.
  const fs::path dir = temp_dir("diverge");
  std::string s = small_scenario;
  s.replace(s.find("rayleigh_fraction: 0.2"), 22, "time_step_s: 2.0e-4, force_time_step: true");
  s.replace(s.find("count: 200"), 10, "count: 200\n    velocity_m_s: [0, 0, -3]");
  write(dir / "s.yaml", s);
  const Result r = run_flail("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("diverged at t ="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("overlap by"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is stable only for a step below"), std::string::npos) << r.output;  // the contact's own limit
  const auto summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  const std::string last = summary["last_snapshot"];
  ASSERT_FALSE(last.empty());
  EXPECT_TRUE(fs::exists(dir / "out" / last));
}

TEST(Cli, DefaultScenarioPrints) {
  const Result r = run_flail("scenario default");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("settling-beads"), std::string::npos);
}

TEST(Cli, ScenarioKeysListsEachKeyWithItsDefaultAndAcceptedValues) {
  const Result r = run_flail("scenario keys");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::regex row(R"((^|\n)threshing\.drum\.tip_diameter_m +0\.576 +\(0, inf\]\n)");
  EXPECT_TRUE(std::regex_search(r.output, row)) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(\nthreshing\.feed\.orientation +aligned +one of aligned, cone\n)"))) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(\ntime\.rayleigh_fraction +0\.2 +\(0, 10\]\n)"))) << r.output;
}

// docs/scenario-keys.md is the key tables' own listing: regenerate it with the command in its
// first lines when a key changes.
TEST(Cli, TheScenarioKeysDocIsTheKeyTablesListing) {
  const Result r = run_flail("scenario keys --markdown");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(std::string(FLAIL_SOURCE_DIR) + "/docs/scenario-keys.md");
  ASSERT_TRUE(in) << "docs/scenario-keys.md is missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc, r.output) << "docs/scenario-keys.md differs from `flail scenario keys --markdown`; regenerate it";
  EXPECT_NE(doc.find("| `walls[].primitive[shape=drum].segments` | 96 |"), std::string::npos);
  EXPECT_NE(doc.find("| `factories[].attempts` | 200 |"), std::string::npos);
  EXPECT_NE(doc.find("| `contact.member_damping` | contact_point | one of contact_point, body, shared |"), std::string::npos);
}

namespace {

// A settling run of a few seconds with checkpoints at every second output.
std::string restart_scenario(double duration) {
  std::string s = small_scenario;
  s.replace(s.find("duration_s: 0.02"), 16, fmt_number(duration));
  s.replace(s.find("count: 200"), 10, "count: 1500");
  s.replace(s.find("max_m: [0.02, 0.02, 0.02]}"), 26, "max_m: [0.02, 0.02, 0.05]}");
  s.replace(s.find("interval_s: 0.005"), 17, "interval_s: 0.002\n  checkpoint_every: 2");
  return s;
}

}  // namespace

TEST(Restart, StopAndResumeMatchesUninterruptedBitwise) {
  const fs::path dir = temp_dir("restart");
  write(dir / "s.yaml", restart_scenario(0.02));
  const std::string run = "run " + (dir / "s.yaml").string() + " -q --threads 2 --out ";
  ASSERT_EQ(run_flail(run + (dir / "full").string()).code, 0);
  const Result stopped = run_flail(run + (dir / "split").string() + " --stop-after-steps 1500");
  ASSERT_EQ(stopped.code, 0) << stopped.output;
  EXPECT_EQ(nlohmann::json::parse(read(dir / "split" / "summary.json"))["status"], "stopped");
  const Result resumed = run_flail("run -q --threads 1 --resume " + (dir / "split").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  for (const char* f : {"probes.csv", "timeseries.csv", "particles.pvd"}) {
    EXPECT_EQ(read(dir / "split" / f), read(dir / "full" / f)) << f;
  }
  const std::string last = nlohmann::json::parse(read(dir / "full" / "summary.json"))["last_snapshot"];
  EXPECT_EQ(read(dir / "split" / last), read(dir / "full" / last));  // final VTK identical
  const auto a = nlohmann::json::parse(read(dir / "full" / "summary.json"));
  const auto b = nlohmann::json::parse(read(dir / "split" / "summary.json"));
  EXPECT_EQ(a["final_kinetic_energy_j"], b["final_kinetic_energy_j"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(b["resumed_at_step"], 1500);
}

namespace {

// `flail RUN OUT` started in the background, its pid in dir/pid and, once it has exited, its
// exit code in dir/code ( flail ... & echo pid; wait; echo code ) &. Returns once OUT holds a
// checkpoint and the run has gone on a tenth of a second past it (mid-way between two), or
// false when no checkpoint came within 30 s.
bool start_until_checkpointed(const fs::path& dir, const std::string& run, const fs::path& out) {
  const std::string cmd = "( " + std::string(FLAIL_BINARY) + " " + run + out.string() + " > /dev/null 2>&1 & echo $! > " + (dir / "pid").string() +
      "; wait $!; echo $? > " + (dir / "code.tmp").string() + "; mv " + (dir / "code.tmp").string() + " " + (dir / "code").string() +
      " ) 2>/dev/null &";
  if (std::system(cmd.c_str()) != 0) return false;
  bool checkpointed = false;
  for (int i = 0; i < 6000 && !checkpointed; ++i) {
    checkpointed = fs::exists(out / "checkpoint.bin") && fs::exists(dir / "pid");
    if (!checkpointed) usleep(5000);
  }
  if (checkpointed) usleep(100000);
  return checkpointed;
}

// Sends the signal to the run start_until_checkpointed() began and waits up to 30 s for it to
// exit; returns its exit code (-1: it did not exit).
int signal_and_wait(const fs::path& dir, const char* signal) {
  std::system(("kill -" + std::string(signal) + " " + read(dir / "pid") + " 2>/dev/null").c_str());
  for (int i = 0; i < 6000 && !fs::exists(dir / "code"); ++i) usleep(5000);
  return fs::exists(dir / "code") ? std::stoi(read(dir / "code")) : -1;
}

}  // namespace

// Ctrl-C (SIGINT) during `flail run`: the run finishes its step, writes a checkpoint and its
// summary (status stopped, a message naming the signal and the step), exits 130, and the
// resumed run ends as the uninterrupted one did, bit for bit.
TEST(Restart, SigintStopsWithACheckpointAndTheResumedRunMatchesUninterrupted) {
  const fs::path dir = temp_dir("sigint");
  write(dir / "s.yaml", restart_scenario(0.06));
  const std::string run = "run " + (dir / "s.yaml").string() + " -q --threads 1 --out ";
  ASSERT_EQ(run_flail(run + (dir / "full").string()).code, 0);
  ASSERT_TRUE(start_until_checkpointed(dir, run, dir / "stopped"));
  if (fs::exists(dir / "stopped" / "summary.json")) GTEST_SKIP() << "the run finished before the signal could be sent";
  EXPECT_EQ(signal_and_wait(dir, "INT"), 130);
  const auto summary = nlohmann::json::parse(read(dir / "stopped" / "summary.json"));
  EXPECT_EQ(summary["status"], "stopped");
  const std::string message = summary["message"];
  EXPECT_NE(message.find("stopped by SIGINT at step " + std::to_string(summary["steps"].get<long>())), std::string::npos) << message;
  const Result resumed = run_flail("run -q --resume " + (dir / "stopped").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(nlohmann::json::parse(read(dir / "stopped" / "summary.json"))["resumed_at_step"], summary["steps"]);
  EXPECT_EQ(read(dir / "stopped" / "probes.csv"), read(dir / "full" / "probes.csv"));
  EXPECT_EQ(read(dir / "stopped" / "timeseries.csv"), read(dir / "full" / "timeseries.csv"));
}

// Killed hard (SIGKILL) past a checkpoint: the resumed run ends as the uninterrupted one did.
TEST(Restart, SurvivesSigkillDuringTheRun) {
  const fs::path dir = temp_dir("sigkill");
  write(dir / "s.yaml", restart_scenario(0.06));
  const std::string run = "run " + (dir / "s.yaml").string() + " -q --threads 1 --out ";
  ASSERT_EQ(run_flail(run + (dir / "full").string()).code, 0);
  ASSERT_TRUE(start_until_checkpointed(dir, run, dir / "killed"));
  const int code = signal_and_wait(dir, "9");
  if (fs::exists(dir / "killed" / "summary.json")) GTEST_SKIP() << "the run finished before it could be killed";
  EXPECT_EQ(code, 137);
  const Result resumed = run_flail("run -q --resume " + (dir / "killed").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(read(dir / "killed" / "probes.csv"), read(dir / "full" / "probes.csv"));
  EXPECT_EQ(read(dir / "killed" / "timeseries.csv"), read(dir / "full" / "timeseries.csv"));
}

TEST(Restart, ResumeRefusesAFolderWithoutCheckpoint) {
  const fs::path dir = temp_dir("nockpt");
  const Result r = run_flail("run --resume " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no scenario.resolved.yaml"), std::string::npos) << r.output;
  write(dir / "scenario.resolved.yaml", small_scenario);
  write(dir / "checkpoint.bin", "garbage");
  const Result g = run_flail("run --resume " + dir.string());
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.output.find("cannot use"), std::string::npos) << g.output;
}

namespace {

// A block of bonded beads (contact radius 1.2 R, bonds formed at t = 0) thrown on the floor of
// the bin: some bonds break. Checkpoints at every second output.
std::string bonded_scenario() {
  std::string s = small_scenario;
  s.replace(s.find("count: 200"), 10, "count: 200\n    velocity_m_s: [0, 0, -0.5]\n    contact_radius_scale: 1.2");
  s.replace(s.find("interval_s: 0.005"), 17, "interval_s: 0.002\n  checkpoint_every: 2");
  s += R"(bond_types:
  - {name: stem, normal_stiffness_per_area_n_m3: 1e10, shear_stiffness_per_area_n_m3: 5e9, critical_normal_stress_pa: 6e4,
     critical_shear_stress_pa: 6e4, bonded_disk_scale: 0.5, break_criterion: edem_compatible}
bonds: {type: stem}
)";
  return s;
}

}  // namespace

TEST(Restart, BondedRunWritesBondOutputsAndResumesBitwise) {
  const fs::path dir = temp_dir("bonded");
  write(dir / "s.yaml", bonded_scenario());
  const std::string run = "run " + (dir / "s.yaml").string() + " -q --threads 2 --out ";
  const Result full = run_flail(run + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.output;
  const std::string breaks = read(dir / "full" / "bond_breaks.csv");
  EXPECT_EQ(breaks.rfind("time_s,id_a,id_b,type,criterion,normal_stress_pa,shear_stress_pa\n", 0), 0u) << breaks;
  EXPECT_NE(breaks.find(",stem,"), std::string::npos) << breaks;  // some bonds broke
  const std::string series = read(dir / "full" / "bonds.csv");
  EXPECT_EQ(series.rfind("time_s,step,intact_bonds,intact_stem\n", 0), 0u) << series;
  // timeseries.csv ends each row with the bonds' elastic energy; the loaded block stores some.
  {
    std::istringstream energy(read(dir / "full" / "timeseries.csv"));
    std::string line;
    std::getline(energy, line);
    EXPECT_EQ(line.substr(line.rfind(',') + 1), "bond_elastic_energy_j") << line;
    double largest = 0.0;
    while (std::getline(energy, line)) largest = std::max(largest, std::stod(line.substr(line.rfind(',') + 1)));
    EXPECT_GT(largest, 0.0);
  }
  const std::string pvd = read(dir / "full" / "particles.pvd");
  EXPECT_NE(pvd.find("file=\"vtk/bonds_000000.vtp\""), std::string::npos) << pvd;
  const std::string vtp = read(dir / "full" / "vtk" / "bonds_000000.vtp");
  for (const char* name :
       {"NumberOfLines=", "Name=\"type\"", "Name=\"axial_force_n\"", "Name=\"normal_stress_ratio\"", "Name=\"shear_stress_ratio\""}) {
    EXPECT_NE(vtp.find(name), std::string::npos) << name;
  }
  const auto summary = nlohmann::json::parse(read(dir / "full" / "summary.json"));
  EXPECT_GT(summary["intact_bonds"].get<int>(), 0);
  EXPECT_GT(summary["bond_breaks"].get<int>(), 0);

  const Result stopped = run_flail(run + (dir / "split").string() + " --stop-after-steps 1500");
  ASSERT_EQ(stopped.code, 0) << stopped.output;
  const Result resumed = run_flail("run -q --threads 1 --resume " + (dir / "split").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  for (const char* f : {"probes.csv", "timeseries.csv", "particles.pvd", "bonds.csv", "bond_breaks.csv"}) {
    EXPECT_EQ(read(dir / "split" / f), read(dir / "full" / f)) << f;
  }
  const std::string last = nlohmann::json::parse(read(dir / "full" / "summary.json"))["last_snapshot"];
  EXPECT_EQ(read(dir / "split" / last), read(dir / "full" / last));
  const std::string last_bonds = "vtk/bonds_" + last.substr(last.size() - 10);  // NNNNNN.vtp
  EXPECT_EQ(read(dir / "split" / last_bonds), read(dir / "full" / last_bonds)) << last_bonds;
  const auto b = nlohmann::json::parse(read(dir / "split" / "summary.json"));
  EXPECT_EQ(summary["intact_bonds"], b["intact_bonds"]);
  EXPECT_EQ(summary["final_kinetic_energy_j"], b["final_kinetic_energy_j"]);
}

TEST(Restart, RotatingDrumAndRigidBodiesResumeBitwise) {
  // A turning drum mesh (contact history per triangle, poses from time) with rigid dumbbells
  // inside: stop half way, resume, compare with the uninterrupted run.
  const fs::path dir = temp_dir("drum");
  std::string s = read(fs::path(FLAIL_SOURCE_DIR) / "scenarios" / "examples" / "rotating-drum.yaml");
  s.replace(s.find("duration_s: 0.5"), 15, "duration_s: 0.03");
  s.replace(s.find("interval_s: 0.02"), 16, "interval_s: 0.005\n  checkpoint_every: 1");
  s.replace(s.find("count: 600"), 10, "count: 300");
  s += R"(  - name: dumbbells
    material: glass
    fill: list
    spheres:
      - {position_m: [0.0, -0.005, 0.02], radius_m: 0.002, body: 0}
      - {position_m: [0.003, -0.005, 0.02], radius_m: 0.002, body: 0}
      - {position_m: [0.0, 0.005, 0.02], radius_m: 0.002, body: 1}
      - {position_m: [0.0, 0.005, 0.023], radius_m: 0.002, body: 1}
)";
  // The dumbbells' group must come under `particles:`, which ends the file before `output:`.
  const auto output_at = s.find("output:");
  std::string particles_tail = s.substr(s.find("  - name: dumbbells"));
  s = s.substr(0, s.find("  - name: dumbbells"));
  s.insert(output_at, particles_tail);
  write(dir / "s.yaml", s);
  const std::string run = "run " + (dir / "s.yaml").string() + " -q --threads 2 --out ";
  const Result full = run_flail(run + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.output;
  ASSERT_EQ(run_flail(run + (dir / "split").string() + " --stop-after-steps 900").code, 0);
  const Result resumed = run_flail("run -q --threads 1 --resume " + (dir / "split").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  for (const char* f : {"probes.csv", "timeseries.csv", "mesh_forces.csv", "particles.pvd"}) {
    EXPECT_EQ(read(dir / "split" / f), read(dir / "full" / f)) << f;
  }
  const std::string last = nlohmann::json::parse(read(dir / "full" / "summary.json"))["last_snapshot"];
  EXPECT_EQ(read(dir / "split" / last), read(dir / "full" / last));
}
