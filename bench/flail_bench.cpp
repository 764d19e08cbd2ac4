// flail_bench: the settling benchmark. Prints particle-steps per second of the time loop
// (set-up excluded, as LIGGGHTS' "Loop time") and peak memory per particle.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "flail/core/allocator.hpp"
#include <fmt/format.h>
#include <omp.h>

#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"
#include "settling_problem.hpp"

int main(int argc, char** argv) {
  flail::keep_freed_memory_for_reuse();
  CLI::App app{"flail settling benchmark"};
  long count = 10000, steps = 1000;
  int threads = 1;
  bool print_problem = false;
  double prune_fraction = flail::Scenario{}.prune_fraction;
  std::string write_scenario, write_liggghts;
  app.add_option("--particles,-n", count, "Number of spheres (rounded up to whole lattice layers)");
  app.add_option("--steps,-s", steps, "Time steps");
  app.add_option("--threads,-t", threads, "OpenMP threads");
  app.add_option("--prune-fraction", prune_fraction, "neighbour.prune_fraction (0: every candidate pair tested at every step)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--print-problem", print_problem, "Print nx ny nz spacing radius dt box_x box_y box_z floor_z and exit");
  app.add_option("--write-scenario", write_scenario, "Write the problem as a flail scenario file and exit");
  app.add_option("--write-liggghts-data", write_liggghts, "Write the initial state as a LIGGGHTS data file and exit");
  CLI11_PARSE(app, argc, argv);

  const auto problem = flail::bench::SettlingProblem::for_count(count, steps);
  if (print_problem) {
    fmt::print("{} {} {} {} {} {} {} {} {} {}\n", problem.nx, problem.ny, problem.nz, problem.spacing, problem.radius, problem.time_step,
               problem.box_x(), problem.box_y(), problem.box_z(), problem.floor_z());
    return 0;
  }
  auto write_file = [](const std::string& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return 2;
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return 0;
  };
  if (!write_scenario.empty()) return write_file(write_scenario, flail::io::write_scenario(problem.scenario()));
  if (!write_liggghts.empty()) return write_file(write_liggghts, problem.liggghts_data(flail::Simulation(problem.scenario())));
  omp_set_num_threads(threads);
  flail::Scenario scenario = problem.scenario();
  scenario.prune_fraction = prune_fraction;
  flail::Simulation sim(std::move(scenario));
  sim.step();  // first step builds the lists; excluded like LIGGGHTS' setup
  const auto start = std::chrono::steady_clock::now();
  sim.run_steps(static_cast<std::uint64_t>(steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double n = static_cast<double>(sim.particles().size());
  const double peak_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  fmt::print(
      "particles {} steps {} threads {} wall_s {:.3f} particle_steps_per_s {:.4g} peak_rss_bytes_per_particle {:.0f} "
      "solver_bytes_per_particle {:.0f} contacts {} rebuilds {} candidate_pairs {} full_passes {} pruned_passes {} "
      "pruned_tests_per_particle_pass {:.3g}\n",
      sim.particles().size(), steps, threads, wall, n * static_cast<double>(steps) / wall, peak_bytes / n,
      static_cast<double>(sim.memory_bytes()) / n, sim.statistics().contacts, sim.neighbours().rebuild_count(),
      sim.neighbours().list().partner.size(), sim.pair_pass_counts().full, sim.pair_pass_counts().pruned,
      static_cast<double>(sim.pair_pass_counts().pruned_tests) / std::max(1.0, n * static_cast<double>(sim.pair_pass_counts().pruned)));
  return 0;
}
