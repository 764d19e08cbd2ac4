// flail command line: `flail run`, `flail scenario`, `flail doe`, `flail plant`, `flail calibrate`.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "flail/core/allocator.hpp"
#include <fmt/format.h>

#include "flail/app/run_command.hpp"
#include "flail/calib/settings_keys.hpp"
#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/io/scenario_keys.hpp"

#include "cmd_calibrate.hpp"
#include "cmd_doe.hpp"
#include "cmd_plant.hpp"

int main(int argc, char** argv) {
  flail::keep_freed_memory_for_reuse();
  CLI::App app{"flail: discrete element simulation of crop threshing (wheat plants, calibration, threshing drums)", "flail"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flail 0.1.0");

  std::string scenario_file;
  flail::app::RunOptions options;
  options.stop_on_signal = true;  // Ctrl-C or kill: checkpoint, summary, exit 130 or 143
  auto* run = app.add_subcommand("run", "Run a scenario into a run folder (without a file: the built-in default scenario)");
  run->add_option("scenario", scenario_file, "Scenario YAML file; omit to run the built-in default (see `flail scenario default`)")
      ->check(CLI::ExistingFile);
  run->add_option("--out,-o", options.out_dir, "Run folder to create (default: runs/<scenario name>)");
  run->add_option("--threads,-t", options.threads, "OpenMP threads (default: all cores); results are bitwise identical for any count")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--overwrite", options.overwrite, "Replace the contents of a non-empty run folder");
  run->add_flag("--force-dt", options.force_dt, "Run even when the time step exceeds the Rayleigh time step");
  run->add_flag("--quiet,-q", options.quiet, "No progress output");
  std::string resume_dir;
  run->add_option("--resume", resume_dir, "Continue the run in this folder from its latest checkpoint (no scenario argument)");
  run->add_option("--stop-after-steps", options.stop_after_steps, "Write a checkpoint and stop after this many steps (continue with --resume)");
  run->footer("Exit codes: 0 success, 2 bad input (scenario, options, output folder), 3 the run diverged.");

  auto* scenario_cmd = app.add_subcommand("scenario", "Print built-in scenarios");
  auto* show_default = scenario_cmd->add_subcommand("default", "Print the default scenario YAML");
  auto* show_keys = scenario_cmd->add_subcommand(
      "keys",
      "List the plain-value keys of a scenario (time, neighbour, output, divergence, bonds, threshing; the entries of materials, "
      "interactions, bond_types, plants) and of a campaign (each rig's settings, time, divergence): default and accepted values");
  scenario_cmd->require_subcommand(1);

  flail::cli::add_doe_command(app);
  flail::cli::add_plant_command(app);
  flail::cli::add_calibrate_command(app);
  flail::cli::add_study_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "flail: {}\nRun with --help for usage.\n", e.what());
    return flail::exit_bad_input;
  } catch (const flail::InputError& e) {
    fmt::print(stderr, "flail: error: {}\n", e.what());
    return flail::exit_bad_input;
  }

  try {
    if (show_default->parsed()) {
      std::cout << flail::io::default_scenario_text();
      return 0;
    }
    if (show_keys->parsed()) {
      auto keys = flail::io::scenario_keys();
      for (auto& k : flail::calib::campaign_keys()) keys.push_back(std::move(k));
      std::size_t w = 3, d = 7;
      for (const auto& k : keys) w = std::max(w, k.path.size()), d = std::max(d, k.default_value.size());
      fmt::print("{:<{}}  {:<{}}  {}\n", "key", w, "default", d, "accepts");
      for (const auto& k : keys) fmt::print("{:<{}}  {:<{}}  {}\n", k.path, w, k.default_value, d, k.accepts);
      return 0;
    }
    if (run->parsed() && !resume_dir.empty()) {
      if (!scenario_file.empty()) throw flail::InputError("--resume takes the run folder only; the scenario is read from it");
      options.out_dir = resume_dir;
      options.resume = true;
      const auto result = flail::app::resume_run(options);
      if (result.exit_code != 0) fmt::print(stderr, "flail: {}\n", result.message);
      return result.exit_code;
    }
    if (run->parsed()) {
      flail::Scenario scenario = scenario_file.empty()
          ? flail::io::read_scenario_string(flail::io::default_scenario_text(), "<built-in default scenario>")
          : flail::io::read_scenario_file(scenario_file);
      if (options.out_dir.empty()) options.out_dir = "runs/" + scenario.name;
      const auto result = flail::app::run_scenario(scenario, options);
      if (result.exit_code != 0) fmt::print(stderr, "flail: {}\n", result.message);
      return result.exit_code;
    }
  } catch (const flail::InputError& e) {
    fmt::print(stderr, "flail: error: {}\n", e.what());
    return flail::exit_bad_input;
  } catch (const std::exception& e) {
    fmt::print(stderr, "flail: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
