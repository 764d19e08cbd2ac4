#include "flail/app/run_command.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "flail/core/binary_stream.hpp"
#include "flail/core/error.hpp"
#include "flail/core/version.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/output/checkpoint_file.hpp"
#include "flail/output/output_folder.hpp"
#include "flail/output/progress.hpp"
#include "flail/output/vtk.hpp"
#include "flail/sim/simulation.hpp"
#include "flail/thresh/monitor.hpp"

namespace fs = std::filesystem;

namespace flail::app {

namespace {

// The checkpoint's scenario hash: of the resolved scenario, as scenario.resolved.yaml holds it.
std::uint64_t scenario_hash(const Scenario& s) { return io::content_hash(io::write_scenario(s)); }

// The run folder's series: time series, probes, VTK snapshots and the .pvd collection.
class RunWriter {
 public:
  // The CSV series cut back on resume (a threshing run adds threshing.csv and tracked.csv).
  static std::vector<std::string> series_files(const Scenario& s) {
    std::vector<std::string> f{"timeseries.csv", "probes.csv", "mesh_forces.csv", "bonds.csv", "bond_breaks.csv"};
    if (s.threshing.enabled) {
      f.push_back("threshing.csv");
      f.push_back("tracked.csv");
    }
    return f;
  }

  // Fresh run: writes the resolved scenario and the CSV headers.
  // `scenario`: the run's, as read (the solver's resolved part is taken from `sim`).
  RunWriter(const std::string& dir, const Scenario& scenario, const Simulation& sim) : dir_(dir), scenario_(with_resolved(scenario, sim.scenario())) {
    if (scenario_.threshing.enabled) {
      monitor_ = std::make_unique<thresh::ThreshingMonitor>(sim.scenario(), scenario_.threshing);
      threshing_.open(path("threshing.csv"));
      threshing_ << monitor_->series_header();
      traces_.open(path("tracked.csv"));
      traces_ << monitor_->traces_header();
      threshing_.flush();
      traces_.flush();
    }
    io::write_file_atomic(path("scenario.resolved.yaml"), io::write_scenario(scenario_));
    series_.open(path("timeseries.csv"));
    series_ << "time_s,step,kinetic_energy_j,kinetic_translational_j,kinetic_rotational_j,"
               "contacts,wall_contacts,max_overlap_fraction,neighbour_rebuilds,bond_elastic_energy_j\n";
    probes_.open(path("probes.csv"));
    probes_ << "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
    loads_.open(path("mesh_forces.csv"));
    loads_ << "time_s,mesh,fx_n,fy_n,fz_n,torque_x_nm,torque_y_nm,torque_z_nm,axial_torque_nm,power_w\n";
    bonds_.open(path("bonds.csv"));
    bonds_ << "time_s,step,intact_bonds";
    for (std::size_t t = 0; t < sim.bond_types().size(); ++t) bonds_ << ",intact_" << sim.bond_types()[t].name;
    bonds_ << "\n";
    breaks_.open(path("bond_breaks.csv"));
    breaks_ << "time_s,id_a,id_b,type,criterion,normal_stress_pa,shear_stress_pa\n";
    series_.flush();
    probes_.flush();
    loads_.flush();
    bonds_.flush();
    breaks_.flush();
    set_parts(sim);
  }

  // Resumed run: the series are cut back to where the checkpoint was taken (a run killed
  // after it may have written more) and continue from there. `latest_usable`: the run
  // resumed from checkpoint.bin (false: from the previous one, which the next checkpoint
  // then keeps).
  RunWriter(const std::string& dir, const Scenario& scenario, const Simulation& sim, RunPosition position, bool latest_usable)
      : dir_(dir), scenario_(with_resolved(scenario, sim.scenario())), frames_(std::move(position.frames)), latest_usable_(latest_usable) {
    const auto files = series_files(scenario_);
    for (std::size_t k = 0; k < files.size(); ++k) fs::resize_file(path(files[k]), position.sizes[k]);
    if (scenario_.threshing.enabled) {
      monitor_ = std::make_unique<thresh::ThreshingMonitor>(sim.scenario(), scenario_.threshing);
      threshing_.open(path("threshing.csv"), std::ios::app);
      traces_.open(path("tracked.csv"), std::ios::app);
    }
    series_.open(path("timeseries.csv"), std::ios::app);
    probes_.open(path("probes.csv"), std::ios::app);
    loads_.open(path("mesh_forces.csv"), std::ios::app);
    bonds_.open(path("bonds.csv"), std::ios::app);
    breaks_.open(path("bond_breaks.csv"), std::ios::app);
    breaks_written_ = sim.bond_breaks().size();  // every break up to the checkpoint is in the file
    set_parts(sim);
    if (!frames_.empty()) io::write_pvd(path("particles.pvd"), frames_, parts_);
  }

  // Appends the bond breaks logged since the last call to bond_breaks.csv.
  void write_breaks(const Simulation& sim) {
    const auto& log = sim.bond_breaks();
    for (; breaks_written_ < log.size(); ++breaks_written_) {
      const BondBreak& b = log[breaks_written_];
      breaks_ << fmt::format("{:.9g},{},{},{},{},{:.9g},{:.9g}\n", b.time, b.id_a, b.id_b, sim.bond_types()[b.type].name,
                             b.criterion == bond::BondFailure::shear ? "shear" : "normal", b.normal_stress, b.shear_stress);
    }
    breaks_.flush();
  }

  void record(const Simulation& sim) {
    const EnergyReport e = sim.energy();
    const StepStatistics& st = sim.statistics();
    series_ << fmt::format("{:.9g},{},{:.9g},{:.9g},{:.9g},{},{},{:.6g},{},{:.9g}\n", sim.time(), sim.step_count(),
                           e.kinetic_translational + e.kinetic_rotational, e.kinetic_translational, e.kinetic_rotational, st.contacts,
                           st.wall_contacts, st.max_overlap_fraction, sim.neighbours().rebuild_count(), e.bond_elastic);
    series_.flush();
    const ParticleStore& p = sim.particles();
    for (ParticleId id : sim.scenario().probes) {
      const long i = sim.index_of(id);
      if (i < 0) continue;
      const auto k = static_cast<std::size_t>(i);
      const Vec3& x = p.position[k];
      const Vec3 v = sim.velocity(k), w = sim.angular_velocity(k);
      probes_ << fmt::format("{:.9g},{},{:.12g},{:.12g},{:.12g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", sim.time(), id, x[0], x[1], x[2], v[0],
                             v[1], v[2], w[0], w[1], w[2]);
    }
    probes_.flush();
    const std::vector<MeshLoad> loads = sim.mesh_loads();
    for (std::size_t m = 0; m < loads.size(); ++m) {
      const MeshLoad& l = loads[m];
      loads_ << fmt::format("{:.9g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", sim.time(), sim.meshes()[m].name, l.force[0],
                            l.force[1], l.force[2], l.torque[0], l.torque[1], l.torque[2], l.axial_torque, l.power);
    }
    loads_.flush();
    const std::vector<std::size_t> intact = sim.intact_bonds_per_type();
    bonds_ << fmt::format("{:.9g},{},{}", sim.time(), sim.step_count(), sim.bonds().size());
    for (std::size_t c : intact) bonds_ << ',' << c;
    bonds_ << '\n';
    bonds_.flush();
    write_breaks(sim);
    if (monitor_) {
      const thresh::ThreshingState state = monitor_->measure(sim);
      threshing_ << monitor_->series_row(state);
      threshing_.flush();
      record_tracks(sim);
      drum_clear_ = state.crop_passed(scenario_.threshing.plants);
    }
    if (sim.scenario().write_vtk && sim.uses_bonds()) write_bond_vtk(sim, frames_.size());
    if (sim.scenario().write_vtk) {
      for (std::size_t m = 0; m < sim.meshes().size(); ++m) {
        const MeshWall& wall = sim.meshes()[m];
        std::vector<Vec3> vertices(wall.body.vertices().size());
        for (std::size_t v = 0; v < vertices.size(); ++v) vertices[v] = wall.pose * wall.body.vertices()[v];
        io::write_mesh_vtp(fmt::format("{}/{}_{:06d}.vtp", dir_, parts_[m], frames_.size()), vertices, wall.body.triangles());
      }
      const std::string name = fmt::format("particles_{:06d}.vtp", frames_.size());
      std::vector<Vec3> v(p.size()), w(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) {
        v[i] = sim.velocity(i);
        w[i] = sim.angular_velocity(i);
      }
      io::write_particles_vtp((fs::path(dir_) / "vtk" / name).string(), p, v, w);
      frames_.emplace_back(sim.time(), "vtk/" + name);
      io::write_pvd(path("particles.pvd"), frames_, parts_);
    }
    ++records_;
  }

  // A row of tracked.csv per tracked object (at every output, and every
  // threshing.track_interval_s between them).
  void record_tracks(const Simulation& sim) {
    if (!monitor_) return;
    traces_ << monitor_->traces_rows(sim);
    traces_.flush();
  }

  // Atomic checkpoint: state and the output positions it corresponds to, sealed with a
  // header and checksums (output/checkpoint_file.hpp); the one it replaces is kept beside it.
  void checkpoint(const Simulation& sim) {
    write_breaks(sim);
    io::CheckpointWriter writer(dir_);  // streamed to the file: no copy of the state in memory
    std::ostream& out = writer.stream();
    const auto files = series_files(scenario_);
    io::write_pod(out, static_cast<std::uint64_t>(files.size()));
    for (const auto& f : files) io::write_pod(out, static_cast<std::uint64_t>(fs::file_size(path(f))));
    io::write_pod(out, static_cast<std::uint64_t>(frames_.size()));
    for (const auto& [t, file] : frames_) {
      io::write_pod(out, t);
      io::write_string(out, file);
    }
    sim.write_state(out);
    if (!scenario_hash_) scenario_hash_ = scenario_hash(scenario_);
    writer.finish(*scenario_hash_, sim.step_count(), sim.time(), latest_usable_);
    latest_usable_ = true;
  }

  std::uint64_t records() const { return records_; }
  const thresh::ThreshingMonitor* monitor() const { return monitor_.get(); }
  std::string last_snapshot() const { return frames_.empty() ? "" : frames_.back().second; }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

 private:
  std::string dir_;

  // Intact bonds as lines: vtk/bonds_NNNNNN.vtp, a further part of the .pvd time step.
  void write_bond_vtk(const Simulation& sim, std::size_t frame) {
    const BondStore& b = sim.bonds();
    const ParticleStore& p = sim.particles();
    const std::size_t m = b.size();
    std::vector<Vec3> ends(2 * m);
    std::vector<std::int32_t> type(m);
    std::vector<double> axial(m), normal(m), shear(m);
    for (std::size_t k = 0; k < m; ++k) {
      ends[2 * k] = p.position[b.index_a[k]];
      ends[2 * k + 1] = p.position[b.index_b[k]];
      type[k] = static_cast<std::int32_t>(b.type[k]);
      const bond::BondStresses st = b.stresses(k, p);
      axial[k] = st.axial_force;
      normal[k] = st.normal_stress / b.parameters[k].critical_normal_stress;
      shear[k] = st.shear_stress / b.parameters[k].critical_shear_stress;
    }
    io::write_bond_lines_vtp(fmt::format("{}/vtk/bonds_{:06d}.vtp", dir_, frame), ends, type, axial, normal, shear);
  }

  void set_parts(const Simulation& sim) {
    for (const auto& m : sim.meshes()) {
      std::string safe = m.name;  // file-name safe
      for (char& c : safe) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
      }
      parts_.push_back("vtk/mesh_" + safe);
    }
    if (sim.uses_bonds()) parts_.push_back("vtk/bonds");
  }

  std::ofstream series_, probes_, loads_, bonds_, breaks_, threshing_, traces_;
  bool drum_clear_ = false;  // threshing: at the last output the crop had passed the drum (ThreshingState::crop_passed)

 public:
  bool drum_clear() const { return drum_clear_; }
  // After a resume: whether the restored state had the crop past the drum (the run that wrote
  // the checkpoint stopped there, or would have at this output).
  bool measure_drum_clear(const Simulation& sim) {
    if (monitor_) drum_clear_ = monitor_->measure(sim).crop_passed(scenario_.threshing.plants);
    return drum_clear_;
  }

 private:
  Scenario scenario_;  // the run's, with what the solver resolved (scenario.resolved.yaml)
  std::unique_ptr<thresh::ThreshingMonitor> monitor_;
  std::size_t breaks_written_ = 0;
  std::vector<std::string> parts_;  // file prefixes of the machine parts' VTK series
  std::vector<std::pair<double, std::string>> frames_;
  std::uint64_t records_ = 0;
  bool latest_usable_ = true;  // checkpoint.bin, if there, is good: keep it as the previous one
  std::optional<std::uint64_t> scenario_hash_;
};

struct RunSetup {
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<RunWriter> writer;
  bool resumed = false;
};

RunResult run_loop(const Scenario& scenario, const RunOptions& options, RunSetup setup);

}  // namespace

RunResult run_scenario(Scenario scenario, const RunOptions& options) {
  if (options.force_dt) scenario.force_time_step = true;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  // Everything that can be wrong with the input is checked before the folder is touched.
  RunSetup setup;
  setup.sim = std::make_unique<Simulation>(scenario);
  setup.sim->initialise();
  io::prepare_output_folder(options.out_dir, options.overwrite, "vtk");
  setup.writer = std::make_unique<RunWriter>(options.out_dir, scenario, *setup.sim);
  return run_loop(scenario, options, std::move(setup));
}

RunPosition restore_checkpoint(std::string_view bytes, const Scenario& scenario, Simulation& sim) {
  const Scenario resolved = with_resolved(scenario, sim.scenario());
  const io::CheckpointHeader header = io::open_checkpoint(bytes, scenario_hash(resolved));
  std::istringstream in(std::string(bytes.substr(io::checkpoint_header_bytes)), std::ios::binary);
  RunPosition position;
  const auto files = RunWriter::series_files(resolved);
  if (io::read_count(in, sizeof(std::uint64_t), "output series") != files.size()) {
    throw std::runtime_error("it lists another set of output series");
  }
  position.sizes.resize(files.size());
  for (auto& size : position.sizes) io::read_pod(in, size);
  // A frame takes at least its time and its name's length.
  position.frames.resize(io::read_count(in, sizeof(double) + sizeof(std::uint64_t), "VTK frame"));
  for (auto& [t, file] : position.frames) {
    io::read_pod(in, t);
    io::read_string(in, file);
  }
  sim.read_state(in);
  if (io::remaining_bytes(in) != 0) throw std::runtime_error("checkpoint is damaged (bytes after the state)");
  if (sim.step_count() != header.step) throw std::runtime_error("checkpoint is damaged (its header and its state disagree on the step)");
  return position;
}

RunResult resume_run(const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const fs::path dir = options.out_dir;
  const fs::path latest = dir / io::latest_checkpoint_name, previous = dir / io::previous_checkpoint_name;
  if (!fs::exists(dir / "scenario.resolved.yaml")) {
    throw InputError(fmt::format("--resume {}: no scenario.resolved.yaml there; is this a flail run folder?", dir.string()));
  }
  if (!fs::exists(latest) && !fs::exists(previous)) {
    throw InputError(fmt::format("--resume {}: no checkpoint.bin there (set output.checkpoint_every > 0 to write checkpoints)", dir.string()));
  }
  Scenario scenario = io::read_scenario_file((dir / "scenario.resolved.yaml").string());
  // The latest checkpoint, else the one before it. Nothing in the folder changes until one
  // has been read and checked in full.
  RunSetup setup;
  RunPosition position;
  std::string refusals[2];  // why the latest, then the previous one, could not be used
  int used = -1;
  for (int k = 0; k < 2 && used < 0; ++k) {
    const fs::path& file = k == 0 ? latest : previous;
    if (!fs::exists(file)) {
      refusals[k] =
          k == 0 ? fmt::format("{} is missing", file.string()) : "there is no previous checkpoint (checkpoint.previous.bin) to fall back to";
      continue;
    }
    setup.sim = std::make_unique<Simulation>(scenario);
    try {
      position = restore_checkpoint(io::read_checkpoint_file(file), scenario, *setup.sim);
      const auto files = RunWriter::series_files(scenario);
      for (std::size_t f = 0; f < files.size(); ++f) {
        if (!fs::exists(dir / files[f]) || fs::file_size(dir / files[f]) < position.sizes[f]) {
          throw std::runtime_error(fmt::format("{} is shorter than when the checkpoint was written", files[f]));
        }
      }
      used = k;
    } catch (const std::exception& e) {
      refusals[k] = fmt::format("cannot use {}{}: {}", k == 0 ? "" : "the previous checkpoint ", file.string(), e.what());
    }
  }
  if (used < 0) {
    throw InputError(fmt::format("--resume {}: {}; {}. The run folder is left as it was", dir.string(), refusals[0], refusals[1]));
  }
  if (used == 1) {
    fmt::print(stderr, "flail: warning: --resume {}: {}; resuming from the previous checkpoint {} (step {}, t = {:.6g} s)\n", dir.string(),
               refusals[0], previous.string(), setup.sim->step_count(), setup.sim->time());
  }
  setup.writer = std::make_unique<RunWriter>(dir.string(), scenario, *setup.sim, std::move(position), used == 0);
  setup.resumed = true;
  return run_loop(scenario, options, std::move(setup));
}

namespace {

// When a run writes: S steps per output over its total steps, and velocity traces sampled
// finer than the outputs (threshing.track_interval_s) as a whole number k of samples per
// output interval, at steps floor(j S / k) into each interval, so the outputs are samples too.
struct RunSchedule {
  double dt = 0.0;
  std::uint64_t total_steps = 0, steps_per_output = 1, samples_per_output = 1;
  RunSchedule(const Scenario& scenario, double time_step) : dt(time_step) {
    total_steps = static_cast<std::uint64_t>(std::ceil(scenario.duration / dt - 1e-9));
    steps_per_output = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(scenario.output_interval / dt)));
    const double track_interval = scenario.threshing.enabled ? scenario.threshing.track_interval : 0.0;
    if (track_interval > 0.0 && track_interval < scenario.output_interval)
      samples_per_output = std::min<std::uint64_t>(
          steps_per_output, std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(scenario.output_interval / track_interval))));
  }
  // The first sample after `step`.
  std::uint64_t next_sample(std::uint64_t step) const {
    const std::uint64_t base = step - step % steps_per_output, r = step % steps_per_output;
    for (std::uint64_t j = r * samples_per_output / steps_per_output + 1;; ++j) {
      const std::uint64_t offset = j * steps_per_output / samples_per_output;
      if (offset > r) return base + offset;
    }
  }
};

// What the run is about to do: particles, factories, time steps, meshes, threads, output.
void print_run_header(const Scenario& scenario, const RunOptions& options, const RunSetup& setup, const RunSchedule& plan, int threads) {
  const Simulation& sim = *setup.sim;
  const double dt = plan.dt;
  const std::uint64_t first_step = sim.step_count(), total_steps = plan.total_steps, steps_per_output = plan.steps_per_output,
                      samples_per_output = plan.samples_per_output;
  fmt::print("flail run: scenario '{}' ({}){}\n", scenario.name, scenario.source,
             setup.resumed ? fmt::format(", resumed at step {} (t = {:.4g} s)", first_step, sim.time()) : "");
  fmt::print("  particles            {}\n", sim.particles().size());
  for (std::size_t f = 0; f < scenario.factories.size(); ++f) {
    const FactorySpec& spec = scenario.factories[f];
    const FactoryStatus& st = sim.factory_status()[f];
    fmt::print("  factory '{}'{} {} copies of {} ({} spheres, {} bonds, {:.4g} g each) from t = {:.4g} s to {:.4g} s, {} placed so far\n", spec.name,
               std::string(spec.name.size() < 11 ? 11 - spec.name.size() : 0, ' '), st.planned, spec.part, spec.resolved.spheres.size(),
               spec.resolved.bonds.size(), 1e3 * spec.resolved.mass, spec.start, spec.end, st.placed);
  }
  fmt::print("  Rayleigh time step   {:.4g} s", sim.rayleigh_time_step());
  if (sim.rayleigh_limit() != sim.rayleigh_time_step())
    fmt::print(" (rigid members with their bodies' mass: {:.4g} s, the largest step accepted)", sim.rayleigh_limit());
  fmt::print("\n");
  fmt::print("  time step            {:.4g} s ({:.1f} % of Rayleigh)\n", dt, 100.0 * dt / sim.rayleigh_time_step());
  if (sim.uses_bonds()) {
    fmt::print("  bond time step       {:.4g} s ({}; time step {:.1f} % of it)\n", sim.bond_time_step(),
               sim.bonds_formed() ? fmt::format("{} intact bonds of {} types", sim.bonds().size(), sim.bond_types().size())
                                  : fmt::format("bonds form at t = {:.4g} s", scenario.bonds.formation_time),
               100.0 * dt / sim.bond_time_step());
  }
  fmt::print("  steps                {} to t = {:.4g} s, output every {} steps{}\n", total_steps, scenario.duration, steps_per_output,
             samples_per_output > 1 ? fmt::format(", velocity traces {} times per output", samples_per_output) : "");
  for (const auto& m : sim.meshes()) {
    const auto& r = m.report;
    fmt::print("  mesh '{}'{} {} triangles, {}, area {:.4g} m^2{}\n", m.name, std::string(m.name.size() < 12 ? 12 - m.name.size() : 0, ' '),
               r.triangle_count,
               r.watertight ? "closed"
                            : fmt::format("open ({} boundary edges{})", r.boundary_edge_count,
                                          r.non_manifold_edge_count ? fmt::format(", {} non-manifold", r.non_manifold_edge_count) : ""),
               r.surface_area, m.motion.moves() ? ", moving" : "");
  }
  fmt::print("  threads              {}\n", threads);
  // Threads that wait at a barrier spin (OpenMP's default policy). On a machine already
  // busy with other jobs they then take the cores from the threads doing the work: measured
  // here, a 2-thread run next to two other jobs on 2 cores spent 85 % of its time spinning in
  // libgomp, ten times slower than with --threads 1. "Busy": at least one whole core of
  // other work beyond the free cores (the 1-minute average also remembers the last minute's
  // own builds and runs, so a fraction of a core is not enough to warn).
  double load[1] = {0.0};
  const int cores = omp_get_num_procs();
  if (threads > 1 && getloadavg(load, 1) == 1 && load[0] >= cores - threads + 1.0 && std::getenv("OMP_WAIT_POLICY") == nullptr) {
    fmt::print(
        "  note                 the machine is busy (load average {:.1f} on {} cores): with {} threads flail may run far slower "
        "than with --threads 1 (waiting threads spin); or set OMP_WAIT_POLICY=passive\n",
        load[0], cores, threads);
  }
  fmt::print("  output               {}\n", options.out_dir);
  std::fflush(stdout);
}

// The first steps' rate, scaled to the particles the run will hold once every factory has
// fed (the progress lines then refine the estimate).
void print_estimate(const Scenario& scenario, const Simulation& sim, std::uint64_t first_step, std::uint64_t total_steps,
                    std::chrono::steady_clock::time_point start) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double done = static_cast<double>(sim.step_count() - first_step);
  const double rate = elapsed > 0 ? static_cast<double>(sim.particles().size()) * done / elapsed : 0.0;
  double full = static_cast<double>(sim.initial_particle_count());
  for (std::size_t f = 0; f < scenario.factories.size(); ++f)
    full += static_cast<double>(sim.factory_status()[f].planned * scenario.factories[f].resolved.spheres.size());
  const double left = static_cast<double>(total_steps - sim.step_count());
  const double seconds = rate > 0 ? left * std::max(full, static_cast<double>(sim.particles().size())) / rate : 0.0;
  fmt::print(
      "  estimate             {:.3g} particle-steps/s on the first steps; at full feed {:.0f} spheres; "
      "estimated wall time {} for the {} steps left\n",
      rate, full, io::format_duration(seconds), total_steps - sim.step_count());
  std::fflush(stdout);
}

// summary.json: the run, its factories and, for a threshing run, the monitor's section.
nlohmann::ordered_json run_summary(const Scenario& scenario, const Simulation& sim, const RunWriter& writer, const std::string& status,
                                   const RunResult& result, bool resumed, std::uint64_t first_step, int threads, double wall) {
  const double dt = sim.time_step();
  const double stepped = static_cast<double>(sim.step_count() - first_step);
  const EnergyReport e = sim.energy();
  nlohmann::ordered_json summary;
  summary["flail_version"] = flail_version;
  summary["scenario"] = scenario.name;
  summary["status"] = status;
  if (!result.message.empty()) summary["message"] = result.message;
  if (resumed) summary["resumed_at_step"] = first_step;
  summary["particles"] = sim.particles().size();
  summary["steps"] = sim.step_count();
  summary["time_step_s"] = dt;
  summary["rayleigh_time_step_s"] = sim.rayleigh_time_step();
  summary["rayleigh_limit_s"] = sim.rayleigh_limit();
  summary["simulated_time_s"] = sim.time();
  summary["wall_time_s"] = wall;
  summary["threads"] = threads;
  summary["particle_steps_per_second"] = wall > 0 ? static_cast<double>(sim.particles().size()) * stepped / wall : 0.0;
  summary["final_kinetic_energy_j"] = e.kinetic_translational + e.kinetic_rotational;
  summary["final_kinetic_translational_j"] = e.kinetic_translational;
  summary["final_kinetic_rotational_j"] = e.kinetic_rotational;
  summary["intact_bonds"] = sim.bonds().size();
  summary["bond_breaks"] = sim.bond_breaks().size();
  if (sim.uses_bonds()) summary["bond_time_step_s"] = sim.bond_time_step();
  if (!scenario.factories.empty()) {
    nlohmann::ordered_json factories = nlohmann::ordered_json::array();
    for (std::size_t f = 0; f < scenario.factories.size(); ++f) {
      const FactoryStatus& st = sim.factory_status()[f];
      factories.push_back({{"name", scenario.factories[f].name},
                           {"part", scenario.factories[f].part},
                           {"template_spheres", scenario.factories[f].resolved.spheres.size()},
                           {"template_mass_kg", scenario.factories[f].resolved.mass},
                           {"planned", st.planned},
                           {"due", st.next},
                           {"placed", st.placed},
                           {"not_placed", st.failed}});
    }
    summary["factories"] = factories;
  }
  summary["contacts"] = sim.statistics().contacts;
  summary["wall_contacts"] = sim.statistics().wall_contacts;
  summary["neighbour_rebuilds"] = sim.neighbours().rebuild_count();
  summary["solver_memory_bytes"] = sim.memory_bytes();
  summary["last_snapshot"] = writer.last_snapshot();
  if (writer.monitor()) {
    summary["threshing"] = writer.monitor()->summary(sim);
    // Every plant fed and no grain left in the drum at the last output: the rates are final.
    summary["threshing"]["crop_passed_drum"] = writer.drum_clear();
  }
  return summary;
}

// The signal that asked a run to stop (0: none); set by the handler (on whichever thread the
// signal lands: a lock-free atomic is safe there), read by the step loop.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
extern "C" void note_stop_signal(int sig) { stop_signal.store(sig, std::memory_order_relaxed); }

// While alive: SIGINT and SIGTERM set stop_signal instead of ending the process; the handlers
// before it come back when it goes.
class StopSignals {
 public:
  explicit StopSignals(bool on) : on_(on) {
    if (!on_) return;
    stop_signal.store(0);
    int_ = std::signal(SIGINT, note_stop_signal);
    term_ = std::signal(SIGTERM, note_stop_signal);
  }
  ~StopSignals() {
    if (!on_) return;
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int received() const { return on_ ? stop_signal.load(std::memory_order_relaxed) : 0; }

 private:
  bool on_;
  void (*int_)(int) = SIG_DFL;
  void (*term_)(int) = SIG_DFL;
};

RunResult run_loop(const Scenario& scenario, const RunOptions& options, RunSetup setup) {
  Simulation& sim = *setup.sim;
  RunWriter& writer = *setup.writer;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const RunSchedule plan(scenario, sim.time_step());
  const double dt = plan.dt;
  const std::uint64_t total_steps = plan.total_steps, steps_per_output = plan.steps_per_output;
  const std::uint64_t first_step = sim.step_count();
  std::uint64_t stop_at = options.stop_after_steps > 0 ? std::min(total_steps, options.stop_after_steps) : total_steps;
  if (!options.quiet) print_run_header(scenario, options, setup, plan, threads);
  const StopSignals signals(options.stop_on_signal);

  io::Progress progress(static_cast<double>(total_steps) * dt, scenario.progress_interval, static_cast<double>(first_step) * dt);
  if (options.progress) options.progress->started(static_cast<double>(total_steps) * dt);
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  std::string status = "completed";
  bool cleared = false;  // threshing.stop_when_clear ended the run
  bool estimated = false;
  try {
    if (!setup.resumed) writer.record(sim);
    // Resumed from the checkpoint of an output at which the crop had passed the drum (the run
    // was stopped after writing it): it ends there, as the uninterrupted run did.
    if (setup.resumed && scenario.threshing.stop_when_clear && sim.step_count() % steps_per_output == 0 && sim.step_count() > 0 &&
        writer.measure_drum_clear(sim))
      cleared = true;
    while (!cleared && sim.step_count() < stop_at) {
      const std::uint64_t chunk = std::min(plan.next_sample(sim.step_count()), stop_at) - sim.step_count();
      for (std::uint64_t s = 0; s < chunk; ++s) {
        sim.step();
        if (signals.received() != 0) {
          stop_at = sim.step_count();  // checkpointed below, as --stop-after-steps
          break;
        }
        if ((s & 63) == 0) {
          if (!options.quiet) progress.update(sim.time(), sim.statistics().contacts);
          io::report(options.progress, sim.time());
        }
        if (!options.quiet && !estimated && sim.step_count() - first_step >= std::min<std::uint64_t>(32, stop_at - first_step)) {
          estimated = true;
          print_estimate(scenario, sim, first_step, total_steps, start);
        }
      }
      const bool at_output = sim.step_count() % steps_per_output == 0 || sim.step_count() == total_steps;
      if (at_output) {
        writer.record(sim);
      } else if (plan.next_sample(sim.step_count() - 1) == sim.step_count()) {
        writer.record_tracks(sim);
      }
      const bool due = scenario.checkpoint_every > 0 && at_output && writer.records() % scenario.checkpoint_every == 0;
      const bool clear = at_output && scenario.threshing.stop_when_clear && writer.drum_clear();
      if (due || sim.step_count() == stop_at || clear) writer.checkpoint(sim);
      if (clear) {
        cleared = true;
        break;
      }
    }
    if (cleared) result.message = fmt::format("the crop has passed the drum at t = {:.4g} s (threshing.stop_when_clear)", sim.time());
    if (stop_at < total_steps && !cleared) status = "stopped";
    if (const int sig = signals.received(); sig != 0 && status == "stopped") {
      result.exit_code = 128 + sig;
      result.message = fmt::format("stopped by {} at step {} (t = {:.6g} s), checkpoint written; continue with flail run --resume {}",
                                   sig == SIGINT ? "SIGINT" : "SIGTERM", sim.step_count(), sim.time(), options.out_dir);
    }
    if (!options.quiet) progress.finish(sim.time());
  } catch (const DivergenceError& e) {
    status = "diverged";
    result.exit_code = exit_diverged;
    result.message = fmt::format("{}\nthe last good snapshot is {}/{}", e.what(), options.out_dir, writer.last_snapshot());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json summary = run_summary(scenario, sim, writer, status, result, setup.resumed, first_step, threads, wall);
  io::write_file_atomic(writer.path("summary.json"), summary.dump(2) + "\n");
  if (writer.monitor()) {
    writer.monitor()->write_report(options.out_dir, sim, summary);
    if (!options.quiet) {
      const auto& t = summary["threshing"];
      fmt::print("  threshing            {} plants fed, non-threshing rate {:.2f} % ({} of {} grains), {} grains through the concave\n",
                 t["plants_fed"].get<std::size_t>(), 100.0 * t["non_threshing_rate"].get<double>(), t["unthreshed_grains"].get<std::size_t>(),
                 t["grains_fed"].get<std::size_t>(), t["grains"]["through_concave"]["count"].get<std::size_t>());
      fmt::print("  report               {}/report.md\n", options.out_dir);
    }
  }
  if (!options.quiet && status != "diverged") {
    fmt::print("  wall time            {:.3g} s ({:.3g} particle-steps/s)\n", wall, summary["particle_steps_per_second"].get<double>());
    fmt::print("  results              {}/summary.json{}\n", options.out_dir, status == "stopped" ? " (stopped; continue with --resume)" : "");
  }
  return result;
}

}  // namespace

}  // namespace flail::app
