// flail_bond_bench: the bonded-fibre benchmark (bench/fibre_problem.hpp). Prints particle-
// steps and bond-steps per second of the time loop (set-up and the first step excluded, as
// LAMMPS' "Loop time" of the second run), peak memory per particle, and the state checks
// that make the comparison honest (intact bonds at start and end, centre-of-mass height,
// lowest sphere, shortest and longest bond, kinetic and bond elastic energy).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include "fibre_problem.hpp"
#include "flail/core/allocator.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

namespace {

struct State {
  std::size_t bonds = 0;
  double z_mean = 0.0, z_min = 0.0, bond_min = 0.0, bond_max = 0.0, kinetic = 0.0, bond_energy = 0.0;
};

State state_of(const flail::Simulation& sim) {
  const auto& p = sim.particles();
  State s;
  s.bonds = sim.bonds().size();
  double mass = 0.0, mz = 0.0;
  s.z_min = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass(i);
    mz += p.mass(i) * p.position[i].z();
    s.z_min = std::min(s.z_min, p.position[i].z() - p.radius[i]);
  }
  s.z_mean = mz / mass;
  s.bond_min = 1e300;
  s.bond_max = 0.0;
  const auto& b = sim.bonds();
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double d = (p.position[static_cast<std::size_t>(b.index_a[k])] - p.position[static_cast<std::size_t>(b.index_b[k])]).norm();
    s.bond_min = std::min(s.bond_min, d);
    s.bond_max = std::max(s.bond_max, d);
  }
  const flail::EnergyReport e = sim.energy();
  s.kinetic = e.kinetic_translational + e.kinetic_rotational;
  s.bond_energy = e.bond_elastic;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  flail::keep_freed_memory_for_reuse();
  CLI::App app{"flail bonded-fibre benchmark"};
  long fibres = 1000, per_fibre = 20, steps = 1000, trace_every = 0;
  int threads = 1;
  bool print_problem = false;
  std::string write_scenario, write_lammps;
  app.add_option("--fibres,-f", fibres, "Number of fibres");
  app.add_option("--spheres-per-fibre,-n", per_fibre, "Spheres per fibre (bonds per fibre: one fewer)");
  app.add_option("--steps,-s", steps, "Time steps timed (after one untimed step)");
  app.add_option("--threads,-t", threads, "OpenMP threads");
  app.add_option("--trace-every", trace_every, "Print the state every N steps instead of timing (for comparing trajectories)");
  app.add_flag("--print-problem", print_problem, "Print the problem's numbers and exit");
  app.add_option("--write-scenario", write_scenario, "Write the problem as a flail scenario file and exit");
  app.add_option("--write-lammps", write_lammps, "Write data.fibres and in.fibres for LAMMPS into this folder and exit");
  CLI11_PARSE(app, argc, argv);

  const auto problem = flail::bench::FibreProblem::make(fibres, per_fibre, steps);
  if (print_problem) {
    fmt::print(
        "spheres {} bonds {} fibres {} per_fibre {} per_row {} rows {} layers {} box_m {:.6g} x {:.6g} x {:.6g} dt_s {:g} "
        "axial_stiffness_n_m {:.6g} lammps_bond_k {:.6g} lammps_tsuji_e {:.9g} lammps_xt {:.9g}\n",
        problem.count(), problem.bond_count(), problem.fibres, problem.spheres_per_fibre, problem.per_row, problem.rows, problem.layers(),
        problem.width(), problem.width(), problem.height(), problem.time_step, problem.axial_stiffness(), 0.5 * problem.axial_stiffness(),
        problem.lammps_tsuji_restitution(), problem.lammps_tangential_damping_ratio());
    return 0;
  }
  auto write_file = [](const std::string& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return false;
    std::fputs(text.c_str(), f);
    return std::fclose(f) == 0;
  };
  if (!write_scenario.empty()) return write_file(write_scenario, flail::io::write_scenario(problem.scenario())) ? 0 : 2;
  if (!write_lammps.empty()) {
    const std::filesystem::path dir(write_lammps);
    const bool ok =
        write_file((dir / "data.fibres").string(), problem.lammps_data()) && write_file((dir / "in.fibres").string(), problem.lammps_input());
    return ok ? 0 : 2;
  }
  omp_set_num_threads(threads);
  flail::Simulation sim(problem.scenario());
  sim.step();  // the first step builds the lists and forms the bonds; excluded like LAMMPS' set-up run
  const State before = state_of(sim);
  if (trace_every > 0) {
    for (long k = 0; k < steps; k += trace_every) {
      const State st = state_of(sim);
      fmt::print(
          "trace step {} intact_bonds {} z_mean_m {:.6e} z_lowest_m {:.6e} bond_min_m {:.6e} bond_max_m {:.6e} kinetic_j {:.6e} "
          "bond_energy_j {:.6e}\n",
          sim.step_count(), st.bonds, st.z_mean, st.z_min, st.bond_min, st.bond_max, st.kinetic, st.bond_energy);
      sim.run_steps(static_cast<std::uint64_t>(std::min(trace_every, steps - k)));
    }
  }
  const auto start = std::chrono::steady_clock::now();
  sim.run_steps(static_cast<std::uint64_t>(steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const State after = state_of(sim);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double n = static_cast<double>(sim.particles().size());
  const double peak_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  const double s = static_cast<double>(steps);
  fmt::print(
      "particles {} bonds {} steps {} threads {} wall_s {:.3f} particle_steps_per_s {:.4g} bond_steps_per_s {:.4g} "
      "peak_rss_bytes_per_particle {:.0f} solver_bytes_per_particle {:.0f} contacts {} rebuilds {}\n",
      sim.particles().size(), sim.bonds().size(), steps, threads, wall, n * s / wall, static_cast<double>(before.bonds) * s / wall, peak_bytes / n,
      static_cast<double>(sim.memory_bytes()) / n, sim.statistics().contacts, sim.neighbours().rebuild_count());
  for (const auto& [label, st] : {std::pair{"start", before}, std::pair{"end", after}}) {
    fmt::print(
        "state {} intact_bonds {} z_mean_m {:.6e} z_lowest_m {:.6e} bond_min_m {:.6e} bond_max_m {:.6e} kinetic_j {:.6e} "
        "bond_energy_j {:.6e}\n",
        label, st.bonds, st.z_mean, st.z_min, st.bond_min, st.bond_max, st.kinetic, st.bond_energy);
  }
  return 0;
}
