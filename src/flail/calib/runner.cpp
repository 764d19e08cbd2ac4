#include "flail/calib/runner.hpp"
#include "flail/calib/text_util.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "flail/calib/report.hpp"
#include "flail/core/error.hpp"
#include "flail/doe/csv.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/output/progress.hpp"
#include "flail/output/vtk.hpp"
#include "flail/sim/simulation.hpp"

namespace fs = std::filesystem;

namespace flail::calib {

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// One run to do: a design point x repeat, or a verification repeat.
struct RunItem {
  RunRecord record;  // filled in except values, wall time, status
};

std::string folder_name(const Campaign& c, const std::string& phase, std::size_t point, int repeat, double condition) {
  if (phase == "design") return fmt::format("runs/p{:03}_r{}", point + 1, repeat + 1);
  if (!c.sweep.any()) return fmt::format("runs/verify_r{}", repeat + 1);
  return fmt::format("runs/verify_{}_{}_r{}", c.sweep.name, condition, repeat + 1);
}

bool same_condition(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

bool same_run(const RunRecord& a, const RunRecord& b) {
  return a.phase == b.phase && a.point == b.point && a.repeat == b.repeat && a.seed == b.seed && a.actual == b.actual &&
      same_condition(a.condition, b.condition);
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "nan"; }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out(1, '"');
  for (char ch : s) {
    if (ch == '"') out.push_back('"');
    out.push_back(ch);
  }
  out.push_back('"');
  return out;
}

}  // namespace

double RunRecord::value(const std::string& name) const {
  for (const auto& [k, v] : values)
    if (k == name) return v;
  return std::nan("");
}

std::string record_to_json(const RunRecord& r) {
  nlohmann::json j;
  j["phase"] = r.phase;
  j["point"] = r.point;
  j["label"] = r.label;
  j["actual"] = r.actual;
  if (!std::isnan(r.condition)) j["condition"] = r.condition;
  j["repeat"] = r.repeat;
  j["seed"] = r.seed;
  nlohmann::json values = nlohmann::json::array();
  for (const auto& [k, v] : r.values) values.push_back({{"name", k}, {"value", number_or_null(v)}});
  j["values"] = values;
  j["wall_time_s"] = r.wall_time;
  j["status"] = r.status;
  j["note"] = r.note;
  j["folder"] = r.folder;
  return j.dump(1) + "\n";
}

RunRecord record_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  RunRecord r;
  r.phase = j.at("phase").get<std::string>();
  r.point = j.at("point").get<std::size_t>();
  r.label = j.at("label").get<std::string>();
  r.actual = j.at("actual").get<std::vector<double>>();
  if (j.contains("condition") && !j["condition"].is_null()) r.condition = j["condition"].get<double>();
  r.repeat = j.at("repeat").get<int>();
  r.seed = j.at("seed").get<std::uint64_t>();
  for (const auto& v : j.at("values"))
    r.values.emplace_back(v.at("name").get<std::string>(), v.at("value").is_null() ? std::nan("") : v.at("value").get<double>());
  r.wall_time = j.at("wall_time_s").get<double>();
  r.status = j.at("status").get<std::string>();
  r.note = j.at("note").get<std::string>();
  r.folder = j.at("folder").get<std::string>();
  return r;
}

std::string results_csv(const Campaign& c, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification) {
  std::string out = "phase,point,label";
  for (const auto& f : c.factors) out += "," + csv_text(f.name);
  if (c.sweep.any()) out += "," + c.sweep.name;
  out += ",repeat,seed";
  const auto outputs = rig_outputs(c.rig.rig);
  for (const auto& o : outputs) out += "," + o;
  out += ",wall_time_s,status,note\n";
  for (const auto* list : {&design, &verification}) {
    for (const RunRecord& r : *list) {
      out += fmt::format("{},{},{}", r.phase, r.phase == "design" ? std::to_string(r.point + 1) : std::string(), csv_text(r.label));
      for (double a : r.actual) out += fmt::format(",{}", csv_number(a));
      if (c.sweep.any()) out += fmt::format(",{}", csv_number(r.condition));
      out += fmt::format(",{},{}", r.repeat + 1, r.seed);
      for (const auto& o : outputs) out += fmt::format(",{}", csv_number(r.value(o)));
      out += fmt::format(",{:.3f},{},{}\n", r.wall_time, r.status, csv_text(r.note));
    }
  }
  return out;
}

namespace {

class Executor {
 public:
  Executor(const Campaign& c, const CampaignOptions& o, Communicator& comm) : c_(c), o_(o), comm_(comm), dir_(o.out_dir) {}

  // Runs what is not done yet of `items` (this rank's share); returns all records in item
  // order (done ones read back, new ones from every rank). `stopped`: a rank stopped early.
  std::vector<RunRecord> execute(const std::vector<RunRecord>& items, bool& stopped) {
    std::vector<RunRecord> done(items.size());
    std::vector<bool> have(items.size(), false);
    const std::vector<std::size_t> pending = read_back(items, done, have);
    std::vector<std::size_t> mine;
    for (std::size_t k = 0; k < pending.size(); ++k)
      if (static_cast<int>(k % static_cast<std::size_t>(comm_.size())) == comm_.rank()) mine.push_back(pending[k]);
    if (!o_.quiet && comm_.rank() == 0 && !items.empty())
      fmt::print("flail calibrate: {} {} runs: {} done before, {} to run on {} process{}\n", items.size(), items.front().phase,
                 items.size() - pending.size(), pending.size(), comm_.size(), comm_.size() > 1 ? "es" : "");
    std::fflush(stdout);

    std::vector<RunRecord> fresh(mine.size());
    std::vector<char> ran(mine.size(), 0);  // not vector<bool>: threads write neighbouring elements
    const bool stop = run_share(items, mine, fresh, ran);
    exchange(items, mine, fresh, ran, done, have);
    stopped = comm_.any(stop);
    std::vector<RunRecord> out;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (have[i]) out.push_back(done[i]);
    return out;
  }

 private:
  // The runs of `items` finished before (result.json of the same run): into `done`, marked in
  // `have`; returns the indices of the others, to run.
  std::vector<std::size_t> read_back(const std::vector<RunRecord>& items, std::vector<RunRecord>& done, std::vector<bool>& have) const {
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const fs::path result = dir_ / items[i].folder / "result.json";
      if (fs::exists(result)) {
        try {
          RunRecord r = record_from_json(read_text(result));
          if (same_run(r, items[i])) {
            done[i] = std::move(r);
            have[i] = true;
            continue;
          }
        } catch (const std::exception&) {
          // damaged or foreign: run it again
        }
      }
      pending.push_back(i);
    }
    return pending;
  }

  // Runs this rank's share (`mine`, indices into `items`) on --jobs workers, their results into
  // `fresh` (marked in `ran`), printing a line per finished run and, every progress interval,
  // where each run under way stands. Returns whether it stopped early (--stop-after-runs).
  bool run_share(const std::vector<RunRecord>& items, const std::vector<std::size_t>& mine, std::vector<RunRecord>& fresh, std::vector<char>& ran) {
    // Default: the hardware threads, shared by the ranks on this machine.
    int local_ranks = 1;
    for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
      if (const char* n = std::getenv(v)) local_ranks = std::max(1, std::atoi(n));
    const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local_ranks);
    const int jobs = std::max(1, std::min<int>(o_.jobs > 0 ? o_.jobs : hw, static_cast<int>(std::max<std::size_t>(1, mine.size()))));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::string failure;
    std::mutex print;
    // What each worker is running, for the progress lines (slot w: worker w).
    std::vector<Slot> slots(static_cast<std::size_t>(jobs));
    std::atomic<std::size_t> finished_runs{0};
    std::condition_variable all_done;
    int workers_left = jobs;  // guarded by `print`
    auto worker = [&](std::size_t w) {
      omp_set_num_threads(1);  // one core per run; the runs are the parallelism
      Slot& slot = slots[w];
      while (true) {
        if (stop) break;
        const std::size_t k = next.fetch_add(1);
        if (k >= mine.size()) break;
        if (o_.stop_after_runs > 0 && k >= o_.stop_after_runs) {
          stop = true;  // an interruption, for tests: the rest stays to do
          break;
        }
        {
          std::lock_guard<std::mutex> lock(print);
          slot.folder = items[mine[k]].folder;
          slot.start = std::chrono::steady_clock::now();
          slot.progress.reset();
          slot.busy = true;
        }
        try {
          fresh[k] = run_one(items[mine[k]], &slot.progress);
        } catch (const std::exception& e) {  // the folder itself (disk full, permissions)
          std::lock_guard<std::mutex> lock(print);
          if (failure.empty()) failure = fmt::format("{}: {}", items[mine[k]].folder, e.what());
          stop = true;
          slot.busy = false;
          break;
        }
        ran[k] = 1;
        ++finished_runs;
        std::lock_guard<std::mutex> lock(print);
        slot.busy = false;
        if (!o_.quiet) {
          fmt::print("flail calibrate: {} {}: {} = {} ({:.1f} s){}\n", fresh[k].folder, fresh[k].status, c_.response,
                     csv_number(fresh[k].value(c_.response)), fresh[k].wall_time, fresh[k].note.empty() ? "" : " — " + fresh[k].note);
          std::fflush(stdout);
        }
      }
      std::lock_guard<std::mutex> lock(print);
      --workers_left;
      all_done.notify_all();
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < jobs; ++t) pool.emplace_back(worker, static_cast<std::size_t>(t));
    // This thread prints, every progress_interval, where each run under way stands.
    const bool lines = !o_.quiet && o_.progress_interval > 0.0;
    {
      std::unique_lock<std::mutex> lock(print);
      const auto interval = std::chrono::duration<double>(lines ? o_.progress_interval : 3600.0);
      while (workers_left > 0) {
        if (all_done.wait_for(lock, interval, [&] { return workers_left == 0; })) break;
        if (!lines) continue;
        for (const Slot& s : slots)
          if (s.busy) fmt::print("{}\n", progress_line(s, finished_runs.load(), mine.size()));
        std::fflush(stdout);
      }
    }
    for (auto& t : pool) t.join();
    if (!failure.empty()) throw std::runtime_error(fmt::format("cannot write the run folder {}", failure));
    return stop.load();
  }

  // Exchanges the new records between the ranks (everyone gets everyone's) into `done`/`have`;
  // rank 0 keeps every result in its own folder.
  void exchange(const std::vector<RunRecord>& items, const std::vector<std::size_t>& mine, const std::vector<RunRecord>& fresh,
                const std::vector<char>& ran, std::vector<RunRecord>& done, std::vector<bool>& have) const {
    nlohmann::json mine_json = nlohmann::json::array();
    for (std::size_t k = 0; k < mine.size(); ++k)
      if (ran[k]) mine_json.push_back(nlohmann::json::parse(record_to_json(fresh[k])));
    for (const std::string& part : comm_.all_gather(mine_json.dump())) {
      for (const auto& j : nlohmann::json::parse(part)) {
        RunRecord r = record_from_json(j.dump());
        for (std::size_t i = 0; i < items.size(); ++i) {
          if (!have[i] && same_run(r, items[i])) {
            // Rank 0 keeps every result in its own folder (the ranks may not share a disk).
            if (comm_.rank() == 0) {
              const fs::path result = dir_ / r.folder / "result.json";
              if (!fs::exists(result)) {
                fs::create_directories(result.parent_path());
                io::write_file_atomic(result.string(), record_to_json(r));
              }
            }
            done[i] = r;
            have[i] = true;
          }
        }
      }
    }
  }

  struct Slot {
    bool busy = false;  // guarded by the print mutex, as folder and start
    std::string folder;
    std::chrono::steady_clock::time_point start;
    io::RunProgress progress;
  };

  // "flail calibrate: runs/p003_r2 under way (2 of 5 done here): t = 0.213 of at most 0.5 s, lift,
  // 12m03s so far, about 16m left at the rate so far": the rate so far (set-up included) carried
  // to the run's simulated length. It is an estimate, not a bound: a rig that ends at rest ends
  // sooner, and a threshing drum runs slower as the crop fills it.
  static std::string progress_line(const Slot& s, std::size_t done, std::size_t runs) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.start).count();
    const double t = s.progress.time.load(std::memory_order_relaxed), end = s.progress.end.load(std::memory_order_relaxed);
    const std::string stage = s.progress.stage.load(std::memory_order_relaxed);
    const int sims = s.progress.simulations.load(std::memory_order_relaxed);
    std::string where = fmt::format("flail calibrate: {} under way ({} of {} done here): ", s.folder, done, runs);
    if (end <= 0.0) return where + fmt::format("setting up, {} so far", io::format_duration(elapsed));
    where += fmt::format("t = {:.4g} of at most {:.4g} s", t, end);
    if (!stage.empty()) where += ", " + stage;
    if (sims > 1) where += fmt::format(" (simulation {})", sims);
    where += fmt::format(", {} so far", io::format_duration(elapsed));
    if (t > 0.0 && sims <= 1) where += fmt::format(", about {} left at the rate so far", io::format_duration(io::time_left(elapsed, t / end)));
    return where;
  }

  RunRecord run_one(const RunRecord& item, io::RunProgress* progress) const {
    RunRecord r = item;
    const fs::path folder = dir_ / item.folder;
    fs::remove_all(folder);  // an unfinished earlier attempt
    fs::create_directories(folder);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const RigOutcome out = run_rig(rig_at(c_, item.actual, item.condition), item.seed, folder, progress);
      r.values = out.values;
      r.note = out.note;
      io::write_file_atomic((folder / "scenario.resolved.yaml").string(), out.scenario_yaml);
      io::write_file_atomic((folder / "trace.csv").string(), out.trace_csv);
    } catch (const DivergenceError& e) {
      r.status = "diverged";
      r.note = e.what();
    } catch (const std::exception& e) {
      r.status = "failed";
      r.note = e.what();
    }
    if (r.values.empty())
      for (const auto& name : rig_outputs(c_.rig.rig)) r.values.emplace_back(name, std::nan(""));
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    io::write_file_atomic((folder / "result.json").string(), record_to_json(r));  // last: marks the run done
    return r;
  }

  const Campaign& c_;
  const CampaignOptions& o_;
  Communicator& comm_;
  fs::path dir_;
};

std::vector<RunRecord> design_items(const Campaign& c) {
  std::vector<RunRecord> items;
  for (std::size_t p = 0; p < c.design.points.size(); ++p) {
    // A point that repeats an earlier point's values (a CCD's centre points) is a replicate:
    // its k-th recurrence runs with the seeds moved by 10 000 k, so that the replicates
    // differ as repeated bench runs do (identical runs would give the ANOVA no pure error).
    std::uint64_t recurrence = 0;
    for (std::size_t q = 0; q < p; ++q) recurrence += c.design.points[q].actual == c.design.points[p].actual ? 1 : 0;
    for (int r = 0; r < c.repeats; ++r) {
      RunRecord x;
      x.phase = "design";
      x.point = p;
      x.label = c.design.points[p].label;
      x.actual = c.design.points[p].actual;
      x.repeat = r;
      x.seed = c.seeds[static_cast<std::size_t>(r)] + 10000 * recurrence;
      if (c.sweep.any()) x.condition = c.sweep.base;
      x.folder = folder_name(c, x.phase, p, r, x.condition);
      items.push_back(x);
    }
  }
  return items;
}

// At the calibrated values: the repeats at the design's conditions, then (a sweep) at each
// further condition value, the same seeds at every value.
std::vector<RunRecord> verification_items(const Campaign& c, const std::vector<double>& actual) {
  std::vector<RunRecord> items;
  for (double condition : verification_conditions(c)) {
    for (int r = 0; r < c.verification_repeats; ++r) {
      RunRecord x;
      x.phase = "verification";
      x.label = "calibrated";
      x.actual = actual;
      x.condition = condition;
      x.repeat = r;
      // Seeds of the verification repeats follow the design's (fresh orientations).
      x.seed = c.seeds.back() + 1000 + static_cast<std::uint64_t>(r);
      x.folder = folder_name(c, x.phase, 0, r, condition);
      items.push_back(x);
    }
  }
  return items;
}

// Creates or reopens the campaign folder. A folder holding the same campaign is resumed;
// anything else needs --overwrite. Rank 0 only.
void prepare_folder(const Campaign& c, const CampaignOptions& o) {
  const fs::path dir(o.out_dir);
  const fs::path copy = dir / "campaign.yaml";
  if (fs::exists(dir) && !fs::is_directory(dir)) throw InputError(fmt::format("--out {}: exists and is not a folder", o.out_dir));
  // A threshing campaign also keeps the scenario it runs: resumed with an edited scenario, the
  // runs done before would belong to another bench.
  const bool threshing = c.rig.rig == "threshing";
  const fs::path scenario_copy = dir / "scenario.yaml";
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    std::string why;
    if (!fs::exists(copy)) {
      why = "no campaign.yaml";
    } else if (read_text(copy) != c.text) {
      why = "its campaign.yaml differs";
    } else if (threshing && fs::exists(scenario_copy) && read_text(scenario_copy) != c.rig.threshing.scenario_text) {
      why = fmt::format("its scenario.yaml differs from {}: the scenario was edited since the campaign started", c.rig.threshing.scenario);
    }
    if (!why.empty()) {
      if (!o.overwrite)
        throw InputError(
            fmt::format("--out {}: the folder is not empty and does not hold this campaign ({}); "
                        "choose another folder or pass --overwrite to replace its contents",
                        o.out_dir, why));
      for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
    }
  }
  fs::create_directories(dir / "runs");
  if (!fs::exists(copy)) io::write_file_atomic(copy.string(), c.text);
  if (threshing && !fs::exists(scenario_copy)) io::write_file_atomic(scenario_copy.string(), c.rig.threshing.scenario_text);
}

}  // namespace

std::vector<RunRecord> design_runs(const Campaign& campaign) { return design_items(campaign); }

CampaignOutcome run_campaign(const Campaign& c, const CampaignOptions& o, Communicator& comm) {
  CampaignOutcome outcome;
  if (o.out_dir.empty()) throw InputError("--out is required");
  // Check before writing anything: the first run's scenario must build.
  try {
    // One specimen is enough to find a missing material or interaction (thousands of rigid
    // half glumes would take minutes to set up here).
    RigSpec first = rig_at(c, c.design.points.front().actual);
    // The placement (do the specimens fit?) and the scenario reader's checks (every pair of
    // materials that can touch has an interaction), on the full first scenario.
    (void)io::read_scenario_string(io::write_scenario(rig_scenario(first, c.seeds.front())), c.file + " (first rig scenario)");
    first.incline.specimens = 1;
    first.accumulation.specimens = 1;
    Scenario s = rig_scenario(first, c.seeds.front());
    s.source = c.file;
    Simulation check(s);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: the rig of the first design point cannot be built: {}", c.file, e.what()));
  }
  // Rank 0 owns the folder; every rank learns whether it could (a collective, so no rank
  // waits forever for one that failed).
  std::string refused;
  if (comm.rank() == 0) {
    try {
      prepare_folder(c, o);
    } catch (const InputError& e) {
      refused = e.what();
    }
  }
  if (comm.any(!refused.empty())) throw InputError(comm.rank() == 0 ? refused : "the output folder was refused (see rank 0)");
  if (comm.rank() != 0) fs::create_directories(fs::path(o.out_dir) / "runs");

  Executor exec(c, o, comm);
  bool stopped = false;
  outcome.design = exec.execute(design_items(c), stopped);
  const fs::path dir(o.out_dir);
  auto write_results = [&]() {
    if (comm.rank() == 0) io::write_file_atomic((dir / "results.csv").string(), results_csv(c, outcome.design, outcome.verification));
  };
  if (stopped) {
    write_results();
    outcome.message = fmt::format("stopped after {} of {} design runs; run the same command again to continue", outcome.design.size(),
                                  c.design.points.size() * static_cast<std::size_t>(c.repeats));
    return outcome;
  }
  CampaignAnalysis analysis = analyse(c, outcome.design);
  if (c.verify && !analysis.calibrated.empty()) {
    outcome.verification = exec.execute(verification_items(c, analysis.calibrated), stopped);
    if (stopped) {
      write_results();
      outcome.message = "stopped during the verification runs; run the same command again to continue";
      return outcome;
    }
    add_verification(analysis, c, outcome.verification);
  }
  write_results();
  if (comm.rank() == 0) write_report(c, analysis, outcome.design, outcome.verification, dir);
  outcome.complete = true;
  outcome.message = fmt::format("campaign '{}' complete: {}/results.csv, {}/report.md", c.name, o.out_dir, o.out_dir);
  return outcome;
}

CampaignOutcome reanalyse_campaign(const Campaign& c, const std::string& dir) {
  const fs::path file = fs::path(dir) / "results.csv";
  if (!fs::exists(file)) throw InputError(fmt::format("{}: not found (--reanalyse reads a finished campaign's results.csv)", file.string()));
  doe::CsvTable t;
  try {
    t = doe::read_csv(file);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  const auto outputs = rig_outputs(c.rig.rig);
  std::size_t col_phase = 0, col_repeat = 0, col_seed = 0, col_wall = 0, col_status = 0, col_note = 0, col_point = 0, col_label = 0,
              col_condition = 0;
  std::vector<std::size_t> col_factor, col_output;
  try {
    col_phase = t.column_index("phase"), col_point = t.column_index("point"), col_label = t.column_index("label");
    col_repeat = t.column_index("repeat"), col_seed = t.column_index("seed"), col_wall = t.column_index("wall_time_s");
    col_status = t.column_index("status"), col_note = t.column_index("note");
    if (c.sweep.any()) col_condition = t.column_index(c.sweep.name);
    for (const auto& f : c.factors) col_factor.push_back(t.column_index(f.name));
    // An output this version added after the runs were made has no column: not measured (NaN).
    for (const auto& o : outputs)
      col_output.push_back(std::find(t.header.begin(), t.header.end(), o) != t.header.end() ? t.column_index(o) : t.header.size());
  } catch (const std::runtime_error& e) {
    throw InputError(fmt::format("{}: not the results of campaign '{}' ({}): {}", file.string(), c.name, c.file, e.what()));
  }
  auto number = [&](std::size_t row, std::size_t col, const char* what) {
    double v = 0.0;
    const std::string& cell = t.rows[row][col];
    if (cell == "nan") return std::nan("");
    if (!doe::parse_number(cell, v))
      throw InputError(fmt::format("{}:{}: column {} ({}): '{}' is not a number", file.string(), t.line[row], col + 1, what, cell));
    return v;
  };
  std::vector<RunRecord> rows_design, rows_verification;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    RunRecord r;
    r.phase = t.rows[i][col_phase];
    if (r.phase != "design" && r.phase != "verification")
      throw InputError(fmt::format("{}:{}: phase '{}' is not design or verification", file.string(), t.line[i], r.phase));
    if (r.phase == "design") {
      const double point = number(i, col_point, "point");
      if (!(point >= 1.0) || point != std::floor(point))
        throw InputError(fmt::format("{}:{}: point '{}' is not a design point number", file.string(), t.line[i], t.rows[i][col_point]));
      r.point = static_cast<std::size_t>(point) - 1;
    }
    r.label = t.rows[i][col_label];
    for (std::size_t j = 0; j < col_factor.size(); ++j) r.actual.push_back(number(i, col_factor[j], c.factors[j].name.c_str()));
    if (c.sweep.any()) r.condition = number(i, col_condition, c.sweep.name.c_str());
    r.repeat = static_cast<int>(number(i, col_repeat, "repeat")) - 1;
    r.seed = static_cast<std::uint64_t>(number(i, col_seed, "seed"));
    for (std::size_t j = 0; j < outputs.size(); ++j)
      r.values.emplace_back(outputs[j], col_output[j] < t.header.size() ? number(i, col_output[j], outputs[j].c_str()) : std::nan(""));
    r.wall_time = number(i, col_wall, "wall_time_s");
    r.status = t.rows[i][col_status];
    r.note = t.rows[i][col_note];
    r.folder = folder_name(c, r.phase, r.point, r.repeat, r.condition);
    (r.phase == "design" ? rows_design : rows_verification).push_back(r);
  }
  // Design: exactly the campaign's runs, in its order.
  const std::vector<RunRecord> items = design_items(c);
  CampaignOutcome outcome;
  for (const RunRecord& item : items) {
    const auto it = std::find_if(rows_design.begin(), rows_design.end(), [&](const RunRecord& r) { return same_run(r, item); });
    if (it == rows_design.end())
      throw InputError(fmt::format("{}: design point {} repeat {} (seed {}) of campaign '{}' is missing; run the campaign instead", file.string(),
                                   item.point + 1, item.repeat + 1, item.seed, c.name));
    outcome.design.push_back(*it);
  }
  if (rows_design.size() != items.size())
    throw InputError(fmt::format("{}: {} design rows, the campaign '{}' has {} design runs (rows of another campaign?)", file.string(),
                                 rows_design.size(), c.name, items.size()));
  CampaignAnalysis analysis = analyse(c, outcome.design);
  if (c.verify && !analysis.calibrated.empty()) {
    const std::vector<RunRecord> wanted = verification_items(c, analysis.calibrated);
    for (const RunRecord& item : wanted) {
      const auto it = std::find_if(rows_verification.begin(), rows_verification.end(), [&](const RunRecord& r) {
        if (r.repeat != item.repeat || r.seed != item.seed || !same_condition(r.condition, item.condition) || r.actual.size() != item.actual.size())
          return false;
        // results.csv holds the calibrated values as printed (shortest round trip): exact.
        for (std::size_t j = 0; j < r.actual.size(); ++j)
          if (std::abs(r.actual[j] - item.actual[j]) > 1e-12 * std::max(1.0, std::abs(item.actual[j]))) return false;
        return true;
      });
      if (it == rows_verification.end())
        throw InputError(
            fmt::format("{}: no verification run at the values this analysis calibrates ({}) repeat {} (seed {}); "
                        "the analysis moved the calibrated point: run the campaign instead",
                        file.string(), fmt::join(item.actual, ", "), item.repeat + 1, item.seed));
      outcome.verification.push_back(*it);
    }
    add_verification(analysis, c, outcome.verification);
  }
  write_report(c, analysis, outcome.design, outcome.verification, fs::path(dir));
  outcome.complete = true;
  outcome.message = fmt::format("campaign '{}' re-analysed from {}: {}/report.md", c.name, file.string(), dir);
  return outcome;
}

}  // namespace flail::calib
