#pragma once
// Running a campaign (docs/calibration.md §5): every design point x repeat is one run with
// its own folder under DIR/runs/; runs execute in parallel threads (each simulation
// single-threaded), are shared between MPI ranks, and are resumable: a run whose
// result.json is there (written last, atomically) is never run again, so an interrupted
// campaign continues where it stopped and its results.csv equals that of a straight run.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "flail/calib/campaign.hpp"
#include "flail/calib/share.hpp"

namespace flail::calib {

struct RunRecord {
  std::string phase = "design";  // design | verification
  std::size_t point = 0;  // design point index (verification: 0)
  std::string label;  // design point label
  std::vector<double> actual;  // factor values
  double condition = std::nan("");  // the campaign's sweep condition (drum speed); NaN: no sweep
  int repeat = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, double>> values;  // rig outputs (NaN: not measured)
  double wall_time = 0.0;  // s
  std::string status = "ok";  // ok | diverged | failed
  std::string note;
  std::string folder;  // relative to the campaign folder
  double value(const std::string& name) const;
};

std::string record_to_json(const RunRecord& r);
RunRecord record_from_json(const std::string& text);  // throws std::runtime_error

struct CampaignOptions {
  std::string out_dir;
  int jobs = 0;  // runs at once per process; 0 = hardware threads
  bool overwrite = false;  // replace a folder holding something else
  bool quiet = false;
  std::uint64_t stop_after_runs = 0;  // > 0: stop (per process) after this many new runs (tests)
  double progress_interval = 60.0;  // s of wall time between the lines on the runs under way; 0: none
};

struct CampaignOutcome {
  int exit_code = 0;
  std::string message;
  bool complete = false;  // all runs done and the report written
  std::vector<RunRecord> design, verification;
};

// Checks the campaign (builds the first run's simulation) before touching the folder.
// Returns exit code 0 (also when stopped early: message says so), 2 bad input.
CampaignOutcome run_campaign(const Campaign& campaign, const CampaignOptions& options, Communicator& comm);

// Rewrites report.md, report.json and figures/ of a finished campaign from its folder's
// results.csv alone (no runs, no runs/ folders needed: a committed result re-analysed with
// this version's statistics). Every row must be a run of this campaign (phase, point, repeat,
// seed, factor values) and the design complete; the verification rows must be at the values
// this analysis calibrates, else the campaign has to run again. results.csv is not written.
// Throws InputError (naming results.csv:line) on anything else.
CampaignOutcome reanalyse_campaign(const Campaign& campaign, const std::string& dir);

// The design's runs in order (point by point, the repeats of each), with their seeds and
// folders: a point that repeats an earlier one's values (a CCD's centre points) runs with
// the seeds moved by 10 000 per recurrence.
std::vector<RunRecord> design_runs(const Campaign& campaign);

// results.csv of the records (design rows, then verification rows).
std::string results_csv(const Campaign& campaign, const std::vector<RunRecord>& design, const std::vector<RunRecord>& verification);

}  // namespace flail::calib
