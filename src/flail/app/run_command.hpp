#pragma once
// `flail run`: scenario in, run folder out. The folder holds the resolved scenario,
// summary.json, timeseries.csv, probes.csv and VTK snapshots with a .pvd series.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flail/output/progress.hpp"
#include "flail/scenario/scenario.hpp"

namespace flail {
class Simulation;
}

namespace flail::app {

struct RunOptions {
  std::string out_dir;
  int threads = 0;  // 0 = OpenMP default
  bool overwrite = false;  // allow a non-empty output folder (its contents are replaced)
  bool force_dt = false;  // allow dt above the Rayleigh time
  bool quiet = false;  // no progress output
  bool resume = false;  // continue the run in out_dir from its latest checkpoint
  std::uint64_t stop_after_steps = 0;  // 0 = run to the end; else checkpoint and stop there
  // SIGINT or SIGTERM (Ctrl-C, `kill`) during the run: finish the step, write a checkpoint and
  // the summary (status "stopped", resumable with --resume) and return 128 + the signal's
  // number, instead of dying with everything since the last checkpoint lost. `flail run` sets it.
  bool stop_on_signal = false;
  io::RunProgress* progress = nullptr;  // not null: the simulated time is kept there (a campaign's progress lines)
};

struct RunResult {
  int exit_code = 0;
  std::string message;
};

// Checks everything (scenario, folder) before writing anything, so bad input never touches
// earlier results. Returns exit code 0, 2 (bad input) or 3 (diverged).
RunResult run_scenario(Scenario scenario, const RunOptions& options);

// `flail run --resume DIR`: reads DIR/scenario.resolved.yaml and DIR/checkpoint.bin and
// continues; the output series continue without duplicate or missing frames. A latest
// checkpoint that cannot be used (damaged, truncated, foreign, missing) falls back to
// DIR/checkpoint.previous.bin with a warning; when neither can be used, InputError (exit 2)
// names the files and what is wrong, and the folder is left as it was.
RunResult resume_run(const RunOptions& options);

// What a checkpoint holds besides the simulation: the output series' sizes and the VTK frames
// written up to it.
struct RunPosition {
  std::vector<std::uint64_t> sizes;  // RunWriter::series_files order
  std::vector<std::pair<double, std::string>> frames;  // time, file under the run folder
};

// Reads a checkpoint file's bytes into `sim`, a fresh simulation of the run's `scenario`:
// the header and checksums (io::open_checkpoint), then the state, every count bounded by the
// bytes that remain. Throws std::runtime_error saying what is wrong; writes nothing.
RunPosition restore_checkpoint(std::string_view bytes, const Scenario& scenario, Simulation& sim);

}  // namespace flail::app
