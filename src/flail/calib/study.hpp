#pragma once
// The study as one chain (docs/study.md): a study file lists calibration campaigns in order;
// each campaign's calibrated values are fed into the fixed interactions of the campaigns
// after it, every campaign runs (resumably) in its own folder, and one report puts each
// table of the seed paper beside flail's numbers. `flail study STUDY.yaml --out DIR`.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "flail/calib/runner.hpp"

namespace flail::calib {

// A calibrated factor written into the interactions of the later steps.
struct StudyFeed {
  std::string factor;  // the campaign's factor name
  std::string parameter;  // restitution | static_friction | rolling_friction
  std::vector<std::pair<std::string, std::string>> pairs;
};

struct StudyStep {
  std::string name;  // folder under the study's output folder
  std::string campaign;  // campaign file (absolute once read), the reduced scale
  std::string full;  // campaign file for --scale full ("" = the same)
  std::vector<StudyFeed> feeds;
  std::string note;  // what the step reproduces, for the report
};

struct Study {
  std::string name;
  std::string file;
  std::string reduced_note, full_note;  // what each scale runs (report)
  std::vector<StudyStep> steps;
};

// Strict YAML (file:line:column: key: what was expected); every campaign file is read and
// checked, and every feed's factor and pairs are checked against it, before anything runs.
Study read_study_file(const std::string& path);

struct StudyOptions {
  std::string out_dir;
  std::string scale = "reduced";  // reduced | full
  int jobs = 0;
  bool quiet = false;
  std::uint64_t stop_after_runs = 0;  // per campaign (tests)
  double progress_interval = 60.0;  // s between the lines on the runs under way (CampaignOptions)
  std::vector<std::string> only;  // step names to run (empty: all, in order)
};

struct StudyOutcome {
  int exit_code = 0;
  bool complete = false;
  std::string message;
};

// Runs the steps in order into out_dir/<step>/ (a campaign folder each; resumed when it is
// there), feeding each calibrated value forward, and writes out_dir/report.md and
// report.json. A step that calibrates nothing feeds nothing (the later steps keep their
// files' values; the report says so). Stops at the first incomplete campaign.
StudyOutcome run_study(const Study& study, const StudyOptions& options, Communicator& comm);

// The campaign text with the feeds applied to its `interactions` (YAML re-emitted; the
// values fed are listed in a comment at its top). Throws InputError when a fed pair is not
// among the campaign's interactions.
std::string apply_feeds(const std::string& campaign_text, const std::vector<std::pair<StudyFeed, double>>& fed);

}  // namespace flail::calib
