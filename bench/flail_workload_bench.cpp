// flail_workload_bench: the study's workloads as benchmarks (bench/README.md "Study
// workloads"). A scenario file (or the drum problem shared with LIGGGHTS) is set up, warmed
// up (until its factories have fed, and/or for a given time) or read back from a state saved
// after such a warm-up, and then timed over a fixed window of steps: set-up, warm-up and the
// window's first step (which builds the lists) excluded, as LIGGGHTS' and LAMMPS' "Loop
// time". Prints particle-steps per second (the particles of every step summed), the peak
// resident memory of the whole process and of the window alone, and the state at the start
// and end of the window.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "flail/core/allocator.hpp"
#include "flail/core/error.hpp"
#include <fmt/format.h>
#include <omp.h>

#include "drum_problem.hpp"
#include "flail/app/run_command.hpp"
#include "flail/output/checkpoint_file.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"
#include "pile_lammps.hpp"
#include "workload_window.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What the peer's thermo output can be held against: kinetic energies (the bodies', or the
// spheres' for free spheres), the mean and lowest sphere centre height, the contacts.
std::string state_line(const flail::Simulation& sim) {
  const auto& p = sim.particles();
  double mass = 0.0, mz = 0.0, z_min = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass(i);
    mz += p.mass(i) * p.position[i].z();
    z_min = std::min(z_min, p.position[i].z());
  }
  const flail::EnergyReport e = sim.energy();
  return fmt::format(
      "step {} time_s {:.6g} particles {} kinetic_translational_j {:.6e} kinetic_rotational_j {:.6e} z_mean_m {:.6e} "
      "z_lowest_centre_m {:.6e} contacts {} wall_contacts {} mesh_contacts {} intact_bonds {}",
      sim.step_count(), sim.time(), p.size(), e.kinetic_translational, e.kinetic_rotational, mass > 0 ? mz / mass : 0.0, p.size() ? z_min : 0.0,
      sim.statistics().contacts, sim.statistics().wall_contacts, sim.mesh_contact_count(), sim.bonds().size());
}

bool fed(const flail::Simulation& sim) {
  for (const auto& f : sim.factory_status()) {
    if (f.placed + f.failed < f.planned) return false;
  }
  return true;
}

// Warm-up: steps until the factories have fed (if asked), then on to the simulated time
// `start_s`, then `more_steps` steps; a progress line on stderr every half minute of wall time.
void warm_up(flail::Simulation& sim, bool until_fed, double start_s, std::uint64_t more_steps) {
  const auto start = Clock::now();
  auto last = start;
  auto progress = [&](const char* phase) {
    if (seconds_since(last) < 30.0) return;
    last = Clock::now();
    std::fprintf(stderr, "flail_workload_bench: warm-up (%s): step %llu, t = %.4g s, %zu particles, %.0f s\n", phase,
                 static_cast<unsigned long long>(sim.step_count()), sim.time(), sim.particles().size(), seconds_since(start));
  };
  while (until_fed && !fed(sim)) {
    sim.step();
    progress("feeding");
  }
  while (sim.time() < start_s - 0.5 * sim.time_step()) {
    sim.step();
    progress("time");
  }
  for (std::uint64_t s = 0; s < more_steps; ++s) {
    sim.step();
    progress("steps");
  }
}

bool write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  flail::keep_freed_memory_for_reuse();
  CLI::App app{"flail study-workload benchmark: a fixed window of steps of a scenario, set-up and warm-up excluded"};
  std::string scenario_file, save_state, load_state, lammps_dir, liggghts_dir, checkpoint_dir;
  long drum_particles = 0;
  std::uint64_t steps = 200, warmup_steps = 0;
  double start_s = 0.0, skin = 0.0;
  int threads = 1;
  bool until_fed = false, print_scenario = false;
  app.add_option("scenario", scenario_file, "Scenario YAML file (as `flail run` takes)")->check(CLI::ExistingFile);
  app.add_option("--drum-particles", drum_particles, "Instead of a scenario: the drum problem shared with LIGGGHTS with N spheres");
  app.add_option("--steps,-s", steps, "Steps in the timed window")->check(CLI::Range(1ull, 1ull << 40));
  app.add_option("--threads,-t", threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  app.add_flag("--until-fed", until_fed, "Warm up until every factory has placed its copies (the threshing feed)");
  app.add_option("--start-s", start_s, "Warm up (also) until this simulated time (s)")->check(CLI::NonNegativeNumber);
  app.add_option("--warmup-steps", warmup_steps, "Then warm up for this many steps");
  app.add_option("--save-state", save_state, "Write the state after the warm-up to this file and stop (no window)");
  app.add_option("--load-state", load_state, "Start from a state written by --save-state for the same scenario (no warm-up)")
      ->check(CLI::ExistingFile);
  app.add_option("--checkpoint", checkpoint_dir,
                 "Instead of a scenario: a `flail run` folder, timed from its checkpoint.bin with its scenario.resolved.yaml (no warm-up)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--skin-m", skin, "Time the window at this neighbour skin (m): the lists are rebuilt with it at the window's first step")
      ->check(CLI::PositiveNumber);
  app.add_option("--write-lammps-pile", lammps_dir, "Write the pile at the window start as a LAMMPS problem into this folder and stop");
  app.add_option("--write-liggghts-drum", liggghts_dir, "Write the drum problem at the window start as a LIGGGHTS problem into this folder and stop");
  app.add_flag("--print-scenario", print_scenario, "Print the scenario as flail resolves it and stop");
  CLI11_PARSE(app, argc, argv);
  if (!checkpoint_dir.empty()) {
    if (!scenario_file.empty() || drum_particles > 0 || !load_state.empty()) {
      std::fprintf(
          stderr,
          "flail_workload_bench: --checkpoint DIR takes the scenario and the state from DIR (no scenario, --drum-particles or --load-state)\n");
      return flail::exit_bad_input;
    }
    scenario_file = (std::filesystem::path(checkpoint_dir) / "scenario.resolved.yaml").string();
  }
  if (scenario_file.empty() == (drum_particles <= 0)) {
    std::fprintf(stderr, "flail_workload_bench: give a scenario file, --checkpoint DIR or --drum-particles N (one of them)\n");
    return flail::exit_bad_input;
  }
  omp_set_num_threads(threads);
  try {
    const auto setup_start = Clock::now();
    flail::bench::DrumProblem drum;
    drum.count = drum_particles;
    const flail::Scenario scenario = drum_particles > 0 ? drum.scenario() : flail::io::read_scenario_file(scenario_file);
    const std::string scenario_text = flail::io::write_scenario(scenario);
    if (print_scenario) {
      std::cout << scenario_text;
      return 0;
    }
    flail::Simulation sim(scenario);
    const bool loaded = !load_state.empty() || !checkpoint_dir.empty();
    if (!checkpoint_dir.empty()) {
      const std::filesystem::path file = std::filesystem::path(checkpoint_dir) / flail::io::latest_checkpoint_name;
      try {
        flail::app::restore_checkpoint(flail::io::read_checkpoint_file(file), scenario, sim);
      } catch (const std::runtime_error& e) {
        throw flail::InputError(fmt::format("{}: {}", file.string(), e.what()));
      }
    } else if (!load_state.empty()) {
      flail::bench::load_state(sim, scenario_text, load_state);
    } else {
      sim.initialise();
    }
    const double setup_s = seconds_since(setup_start);
    if (!loaded) warm_up(sim, until_fed, start_s, warmup_steps);
    const double warmup_wall_s = seconds_since(setup_start) - setup_s;
    if (!save_state.empty()) {
      flail::bench::save_state(sim, scenario_text, save_state);
      fmt::print("saved step {} time_s {:.6g} particles {} setup_s {:.3f} warmup_s {:.3f} state_file {}\n", sim.step_count(), sim.time(),
                 sim.particles().size(), setup_s, warmup_wall_s, save_state);
      return 0;
    }
    if (!liggghts_dir.empty()) {
      if (drum_particles <= 0) throw flail::InputError("--write-liggghts-drum needs --drum-particles");
      const std::filesystem::path dir = liggghts_dir;
      std::filesystem::create_directories(dir);
      // The parts as they stand now (LIGGGHTS turns the drum on from there).
      for (const auto& m : sim.meshes()) {
        std::vector<flail::Vec3> vertices(m.body.vertices());
        for (auto& v : vertices) v = m.pose * v;
        const flail::geometry::TriangleMesh posed(m.name, vertices, m.body.triangles(), m.body.material());
        flail::geometry::write_stl(posed, dir / (m.name + ".stl"), flail::geometry::StlFormat::ascii);
      }
      if (!write_text(dir / "data.drum", drum.liggghts_data(sim)) || !write_text(dir / "in.drum", drum.liggghts_input())) {
        throw flail::InputError(fmt::format("cannot write into {}", liggghts_dir));
      }
      fmt::print("particles {} time_step_s {:.17g} step {} time_s {:.6g}\n", sim.particles().size(), sim.time_step(), sim.step_count(), sim.time());
      return 0;
    }
    if (!lammps_dir.empty()) {
      const flail::bench::PileLammps pile{sim};
      const std::filesystem::path dir = lammps_dir;
      std::filesystem::create_directories(dir);
      if (!write_text(dir / "data.pile", pile.data()) || !write_text(dir / "bodies.rigid", pile.bodies()) ||
          !write_text(dir / "in.pile", pile.input())) {
        throw flail::InputError(fmt::format("cannot write into {}", lammps_dir));
      }
      fmt::print("particles {} bodies {} time_step_s {:.17g} step {}\n", sim.particles().size(), sim.rigid_bodies().size(), sim.time_step(),
                 sim.step_count());
      return 0;
    }

    if (skin > 0.0) sim.change_skin(skin);
    sim.step();  // builds the lists (LIGGGHTS' and LAMMPS' `run 1` does the same outside their loop time)
    const std::size_t rebuilds_before = sim.neighbours().rebuild_count();
    const std::string start_state = state_line(sim);
    const flail::bench::ResidentMemory before = flail::bench::resident_memory();
    const bool window_peak = flail::bench::reset_peak_resident_memory();
    double particle_steps = 0.0;
    const auto start = Clock::now();
    for (std::uint64_t s = 0; s < steps; ++s) {
      sim.step();
      particle_steps += static_cast<double>(sim.particles().size());
    }
    const double wall = seconds_since(start);
    const flail::bench::ResidentMemory after = flail::bench::resident_memory();
    const double n = static_cast<double>(sim.particles().size());
    fmt::print(
        "particles {} steps {} threads {} wall_s {:.4f} particle_steps_per_s {:.4g} setup_s {:.3f} warmup_s {:.3f} "
        "peak_rss_bytes {} window_peak_rss_bytes {} peak_rss_bytes_per_particle {:.0f} solver_bytes_per_particle {:.0f} "
        "bodies {} bonds {} rebuilds {} window_rebuilds {} skin_m {:.6g} time_step_s {:.6g}\n",
        sim.particles().size(), steps, threads, wall, particle_steps / wall, setup_s, warmup_wall_s, std::max(before.peak, after.peak),
        window_peak ? std::to_string(after.peak) : std::string("n/a"), static_cast<double>(std::max(before.peak, after.peak)) / n,
        static_cast<double>(sim.memory_bytes()) / n, sim.rigid_bodies().size(), sim.bonds().size(), sim.neighbours().rebuild_count(),
        sim.neighbours().rebuild_count() - rebuilds_before, sim.neighbours().settings().skin, sim.time_step());
    fmt::print("state start {}\nstate end {}\n", start_state, state_line(sim));
  } catch (const std::exception& e) {
    const bool diverged = dynamic_cast<const flail::DivergenceError*>(&e) != nullptr;
    std::fprintf(stderr, "flail_workload_bench: %s: %s\n", diverged ? "the run diverged" : "error", e.what());
    return diverged ? flail::exit_diverged : flail::exit_bad_input;
  }
  return 0;
}
