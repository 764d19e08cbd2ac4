#include "cmd_calibrate.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "flail/calib/campaign.hpp"
#include "flail/calib/runner.hpp"
#include "flail/calib/share.hpp"
#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"

namespace flail::cli {
namespace {

struct CalibrateOptions {
  std::string campaign;
  calib::CampaignOptions run;
  bool print_scenario = false;
};

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", "Run a calibration campaign (docs/calibration.md): rig runs, statistics, verification, report");
  cmd->add_option("campaign", options->campaign, "Campaign YAML file (scenarios/calibration/)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out,-o", options->run.out_dir, "Campaign folder: results.csv, report.md, runs/ (an existing one of the same campaign is resumed)");
  cmd->add_option("--jobs,-j", options->run.jobs, "Runs at once in this process (default: all hardware threads; each run single-threaded)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--overwrite", options->run.overwrite, "Replace the contents of a folder that holds something else");
  cmd->add_flag("--quiet,-q", options->run.quiet, "No progress lines");
  cmd->add_option("--stop-after-runs", options->run.stop_after_runs, "Stop after this many new runs per process (continue by running again)");
  cmd->add_flag("--print-scenario", options->print_scenario, "Print the scenario of the first run (the rig with its settings) and exit");
  cmd->footer("Under MPI: mpirun -np K flail calibrate CAMPAIGN.yaml --out DIR (rank r takes every K-th pending run).\n"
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

}  // namespace flail::cli
