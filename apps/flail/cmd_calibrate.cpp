#include "cmd_calibrate.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "flail/calib/campaign.hpp"
#include "flail/calib/runner.hpp"
#include "flail/calib/share.hpp"
#include "flail/calib/study.hpp"
#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"

namespace flail::cli {
namespace {

struct CalibrateOptions {
  std::string campaign;
  calib::CampaignOptions run;
  bool print_scenario = false;
  bool reanalyse = false;
};

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", "Run a calibration campaign (docs/calibration.md): rig runs, statistics, verification, report");
  cmd->add_option("campaign", options->campaign, "Campaign YAML file (scenarios/calibration/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", options->run.out_dir,
                  "Campaign folder: results.csv, report.md, runs/ (an existing one of the same campaign is resumed)");
  cmd->add_option("--jobs,-j", options->run.jobs, "Runs at once in this process (default: all hardware threads; each run single-threaded)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--overwrite", options->run.overwrite, "Replace the contents of a folder that holds something else");
  cmd->add_flag("--quiet,-q", options->run.quiet, "No progress lines");
  cmd->add_option("--progress-s", options->run.progress_interval,
                  "Seconds of wall time between the lines on the runs under way (simulated time, stage, time left); 0: only a line per finished run")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--stop-after-runs", options->run.stop_after_runs, "Stop after this many new runs per process (continue by running again)");
  cmd->add_flag("--print-scenario", options->print_scenario, "Print the scenario of the first run (the rig with its settings) and exit");
  cmd->add_flag("--reanalyse", options->reanalyse,
                "Run nothing: rewrite report.md, report.json and figures/ of the finished campaign in --out from its results.csv "
                "(a committed result, its runs/ folders gone)");
  cmd->footer(
      "Under MPI: mpirun -np K flail calibrate CAMPAIGN.yaml --out DIR (rank r takes every K-th pending run).\n"
      "Exit codes: 0 success (also when stopped early), 2 bad input (campaign, options, output folder).");
  cmd->callback([options] {
    try {
      const calib::Campaign campaign = calib::read_campaign_file(options->campaign);
      if (options->print_scenario) {
        Scenario s = calib::rig_scenario(calib::rig_at(campaign, campaign.design.points.front().actual), campaign.seeds.front());
        std::cout << io::write_scenario(s);
        return;
      }
      if (options->run.out_dir.empty()) options->run.out_dir = "runs/calibration/" + campaign.name;
      if (options->reanalyse) {
        const calib::CampaignOutcome out = calib::reanalyse_campaign(campaign, options->run.out_dir);
        if (!options->run.quiet) fmt::print("flail calibrate: {}\n", out.message);
        return;
      }
      auto comm = calib::open_communicator();
      const calib::CampaignOutcome out = calib::run_campaign(campaign, options->run, *comm);
      if (comm->rank() == 0 && !options->run.quiet) fmt::print("flail calibrate: {}\n", out.message);
      if (comm->rank() == 0 && options->run.quiet && !out.complete) fmt::print("flail calibrate: {}\n", out.message);
    } catch (const InputError& e) {
      std::cerr << "flail calibrate: error: " << e.what() << "\n";
      throw CLI::RuntimeError(exit_bad_input);
    } catch (const std::filesystem::filesystem_error& e) {
      std::cerr << "flail calibrate: error: " << e.what() << "\n";
      throw CLI::RuntimeError(exit_bad_input);
    }
  });
}

void add_study_command(CLI::App& app) {
  struct StudyCli {
    std::string file;
    calib::StudyOptions run;
  };
  auto options = std::make_shared<StudyCli>();
  auto* cmd = app.add_subcommand("study",
                                 "Run the study's chain of calibration campaigns in order, each feeding its calibrated values "
                                 "to the next, and write one report beside the seed paper's tables (docs/study.md)");
  cmd->add_option("study", options->file, "Study YAML file (scenarios/study/study.yaml)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", options->run.out_dir, "Study folder: one campaign folder per step, report.md, report.json (resumed when there)");
  cmd->add_option("--scale", options->run.scale, "reduced (the documented reduced sizes, default) or full (the study's sizes, for a bigger machine)")
      ->check(CLI::IsMember({"reduced", "full"}));
  cmd->add_option("--jobs,-j", options->run.jobs, "Runs at once in this process (default: all hardware threads)")->check(CLI::Range(1, 1024));
  cmd->add_option("--step", options->run.only,
                  "Run only this step (repeat the option for several: --step a --step b; the others' earlier results are read and fed forward; a "
                  "step fed by one not complete is refused)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--quiet,-q", options->run.quiet, "No progress lines");
  cmd->add_option("--progress-s", options->run.progress_interval,
                  "Seconds of wall time between the lines on the runs under way (simulated time, stage, time left); 0: only a line per finished run")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--stop-after-runs", options->run.stop_after_runs, "Stop each campaign after this many new runs (continue by running again)");
  cmd->footer("Exit codes: 0 success (also when stopped: the message says so), 2 bad input (study or campaign files, options, folders).");
  cmd->callback([options] {
    try {
      const calib::Study study = calib::read_study_file(options->file);
      if (options->run.out_dir.empty()) options->run.out_dir = "runs/study/" + study.name + (options->run.scale == "full" ? "-full" : "");
      auto comm = calib::open_communicator();
      const calib::StudyOutcome out = calib::run_study(study, options->run, *comm);
      if (out.exit_code != 0) {
        if (comm->rank() == 0) std::cerr << "flail study: error: " << out.message << "\n";
        throw CLI::RuntimeError(out.exit_code);
      }
      if (comm->rank() == 0) fmt::print("flail study: {}\n", out.message);
    } catch (const InputError& e) {
      std::cerr << "flail study: error: " << e.what() << "\n";
      throw CLI::RuntimeError(exit_bad_input);
    } catch (const std::filesystem::filesystem_error& e) {
      std::cerr << "flail study: error: " << e.what() << "\n";
      throw CLI::RuntimeError(exit_bad_input);
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      std::cerr << "flail study: error: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace flail::cli
