// The threshing bench of the study's §4 as a calibration rig (docs/calibration.md §8): a
// threshing scenario read with the project's reader, the campaign's factors applied, run by
// app::run_scenario (the same run folder as `flail run`: summary.json, threshing.csv,
// report.md, ...), its outputs read back from that folder.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "flail/app/run_command.hpp"
#include "flail/calib/rigs.hpp"
#include "flail/calib/text_util.hpp"
#include "flail/core/error.hpp"
#include "flail/doe/csv.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/thresh/device.hpp"

namespace fs = std::filesystem;

namespace flail::calib {

namespace {

double percent(double part, double whole) { return whole > 0 ? 100.0 * part / whole : std::nan(""); }

// A temporary run folder for run_threshing without one (removed afterwards).
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    static std::atomic<int> counter{0};
    path = fs::temp_directory_path() / fmt::format("flail_threshing_rig_{}_{}", ::getpid(), counter++);
    fs::remove_all(path);
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

}  // namespace

Scenario threshing_scenario(const RigSpec& spec, std::uint64_t seed) {
  const ThreshingSettings& t = spec.threshing;
  if (t.scenario.empty()) throw InputError("threshing rig: settings.scenario (a threshing scenario file) is required");
  Scenario s = t.scenario_text.empty() ? io::read_scenario_file(t.scenario) : io::read_scenario_string(t.scenario_text, t.scenario);
  if (!s.threshing.enabled)
    throw InputError(
        fmt::format("{}: the scenario has no `threshing` block; the threshing rig runs a threshing scenario (docs/threshing.md)", t.scenario));
  s.seed = seed;  // the feed's placement and turn about the stem
  if (t.duration > 0.0) s.duration = t.duration;
  if (t.output_interval > 0.0) s.output_interval = t.output_interval;
  if (t.time_step > 0.0) s.time_step = t.time_step;
  bool regenerate = false;
  if (t.plants > 0 && t.plants != s.threshing.plants) {
    s.threshing.plants = t.plants;
    regenerate = true;
  }
  if (std::isfinite(t.drum_speed_rpm) && t.drum_speed_rpm != s.threshing.speed_rpm) {
    s.threshing.speed_rpm = t.drum_speed_rpm;
    regenerate = true;
  }
  if (regenerate) thresh::regenerate_threshing(s, s.threshing, t.scenario);
  for (const Material& m : spec.physics.materials) {
    auto it = std::find_if(s.materials.begin(), s.materials.end(), [&](const Material& x) { return x.name == m.name; });
    if (it == s.materials.end()) {
      if (!(m.density > 0.0))
        throw InputError(
            fmt::format("campaign: materials '{}': density_kg_m3 is missing and the scenario has no such material to take it from", m.name));
      s.materials.push_back(m);
    } else {
      const double density = it->density;
      *it = m;
      if (!(m.density > 0.0)) it->density = density;  // stiffness from the campaign, density (the organ's mass) kept
    }
  }
  for (const InteractionSpec& i : spec.physics.interactions) {
    auto it = std::find_if(s.interactions.begin(), s.interactions.end(),
                           [&](const InteractionSpec& x) { return same_pair(x, i.material_a, i.material_b); });
    if (it == s.interactions.end())
      s.interactions.push_back(i);
    else
      it->values = i.values;
  }
  for (const auto& [name, stress] : spec.physics.bond_strengths) {
    auto it = std::find_if(s.bond_types.begin(), s.bond_types.end(), [&name = name](const auto& b) { return b.name == name; });
    if (it == s.bond_types.end()) throw InputError(fmt::format("{}: the scenario has no bond type '{}'", t.scenario, name));
    it->critical_normal_stress = stress;
    it->critical_shear_stress = stress;
  }
  s.write_vtk = t.vtk;
  s.checkpoint_every = 0;  // a campaign run is redone as a whole when interrupted
  return s;
}

RigOutcome run_threshing(const RigSpec& spec, std::uint64_t seed, const fs::path& folder, io::RunProgress* progress) {
  std::optional<TemporaryFolder> temporary;
  fs::path dir = folder;
  if (dir.empty()) {
    temporary.emplace();
    dir = temporary->path;
  }
  app::RunOptions o;
  o.out_dir = dir.string();
  o.quiet = true;
  o.progress = progress;
  o.threads = spec.threshing.threads;  // 0: the calling thread's OpenMP setting (one per campaign run)
  const app::RunResult r = app::run_scenario(threshing_scenario(spec, seed), o);
  // The run is complete and is never resumed (a campaign redoes an unfinished run): its final
  // checkpoint, and the VTK folder when no snapshots were asked for, would only take space.
  std::error_code ec;
  fs::remove(dir / "checkpoint.bin", ec);
  fs::remove(dir / "checkpoint.previous.bin", ec);
  if (!spec.threshing.vtk && fs::is_directory(dir / "vtk") && fs::is_empty(dir / "vtk")) fs::remove(dir / "vtk", ec);
  if (r.exit_code == exit_diverged) throw DivergenceError(r.message);
  if (r.exit_code != 0) throw std::runtime_error(fmt::format("the threshing run ended with exit code {}: {}", r.exit_code, r.message));

  const nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  const nlohmann::json& t = summary.at("threshing");
  const double fed = t.at("grains_fed").get<double>();
  const auto& grains = t.at("grains");
  auto place = [&](const char* name) { return percent(grains.at(name).at("count").get<double>(), fed); };
  const auto& breaks = t.at("bond_breaks_by_type");
  const doe::CsvTable series = doe::read_csv(dir / "threshing.csv");
  const std::vector<double> time = series.numeric_column("time_s"), power = series.numeric_column("drum_power_w");
  double power_sum = 0.0;
  for (double p : power) power_sum += p;

  RigOutcome out;
  out.values = {{"non_threshing_rate_pct", percent(t.at("unthreshed_grains").get<double>(), fed)},
                {"attached_to_rachis_pct", percent(t.at("attached_to_rachis").get<double>(), fed)},
                {"free_grains_pct", percent(t.at("free_grains").get<double>(), fed)},
                {"through_concave_pct", place("through_concave")},
                {"straw_outlet_pct", place("straw_outlet")},
                {"in_drum_pct", place("in_drum")},
                {"seam_breaks", breaks.contains("half_glume_half_glume") ? breaks["half_glume_half_glume"].get<double>() : 0.0},
                {"grains_fed", fed},
                {"mean_drum_power_w", power.empty() ? std::nan("") : power_sum / static_cast<double>(power.size())},
                {"simulated_time_s", summary.at("simulated_time_s").get<double>()},
                {"crop_passed_drum", t.value("crop_passed_drum", false) ? 1.0 : 0.0}};
  // The rate's 95 % bootstrap interval over this run's plants (summary.json; none for one plant).
  const bool ci = t.contains("non_threshing_rate_ci95") && t["non_threshing_rate_ci95"].is_array();
  out.values.emplace_back("non_threshing_ci95_low_pct", ci ? 100.0 * t["non_threshing_rate_ci95"][0].get<double>() : std::nan(""));
  out.values.emplace_back("non_threshing_ci95_high_pct", ci ? 100.0 * t["non_threshing_rate_ci95"][1].get<double>() : std::nan(""));
  if (fed == 0) out.note = "no plant was fed before the run ended (rates undefined)";
  // The response over time (the rest of the series: threshing.csv in the same folder).
  const std::vector<double> plants = series.numeric_column("plants_fed"), grains_fed = series.numeric_column("grains_fed"),
                            un = series.numeric_column("unthreshed_grains"), ra = series.numeric_column("attached_to_rachis"),
                            fr = series.numeric_column("free_grains"), through = series.numeric_column("grains_through_concave");
  out.trace_csv = "time_s,plants_fed,grains_fed,non_threshing_rate_pct,attached_to_rachis_pct,free_grains_pct,through_concave_pct\n";
  for (std::size_t k = 0; k < time.size(); ++k)
    out.trace_csv += fmt::format("{:.9g},{:g},{:g},{:.6g},{:.6g},{:.6g},{:.6g}\n", time[k], plants[k], grains_fed[k], percent(un[k], grains_fed[k]),
                                 percent(ra[k], grains_fed[k]), percent(fr[k], grains_fed[k]), percent(through[k], grains_fed[k]));
  out.scenario_yaml = read_text(dir / "scenario.resolved.yaml");
  return out;
}

}  // namespace flail::calib
