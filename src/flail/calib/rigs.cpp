#include "flail/calib/rigs.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <fmt/format.h>

#include "flail/calib/rig_scenarios.hpp"
#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/output/vtk.hpp"
#include "flail/rigid/rigid_body.hpp"
#include "flail/sim/simulation.hpp"

namespace flail::calib {

using detail::accumulation_scenario;
using detail::bounce_scenario;
using detail::incline_scenario;

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

// Positions of one specimen's spheres and its centre of mass in a running simulation.
struct Tracker {
  const Simulation& sim;
  std::size_t per = 1;  // spheres per specimen (ids k*per .. k*per + per - 1)
  std::size_t base = 0;  // id of the first specimen sphere
  bool rigid = false;
  Vec3 centre(std::size_t k) const {
    if (rigid) return sim.rigid_bodies()[k].state.position;
    return sim.particles().position[static_cast<std::size_t>(sim.index_of(base + k * per))];
  }
  Vec3 velocity(std::size_t k) const {
    if (rigid) return sim.rigid_bodies()[k].state.velocity;
    return sim.velocity(static_cast<std::size_t>(sim.index_of(base + k * per)));
  }
  // Velocity of the material point of specimen k at its lowest point along -normal (the
  // point that touches a plate with that unit normal), minus `plate_velocity` there, in the
  // plate's tangent plane: how fast the specimen slides over the plate.
  Vec3 slip_velocity(std::size_t k, const Vec3& normal, const std::function<Vec3(const Vec3&)>& plate_velocity) const {
    const auto& p = sim.particles();
    double low = 1e300;
    std::size_t at = 0;
    for (std::size_t j = 0; j < per; ++j) {
      const auto i = static_cast<std::size_t>(sim.index_of(base + k * per + j));
      const double h = p.position[i].dot(normal) - p.radius[i];
      if (h < low) low = h, at = i;
    }
    const Vec3 point = p.position[at] - p.radius[at] * normal;
    Vec3 v;
    if (rigid) {
      const RigidBody& b = sim.rigid_bodies()[k];
      const Vec3 w = rigid::angular_velocity(b.state.orientation, b.state.angular_momentum, b.principal_moments);
      v = b.state.velocity + w.cross(point - b.state.position);
    } else {
      v = sim.velocity(at) + sim.angular_velocity(at).cross(point - p.position[at]);
    }
    v -= plate_velocity(point);
    return v - v.dot(normal) * normal;
  }
  double lowest(std::size_t k) const {
    double z = 1e300;
    const auto& p = sim.particles();
    for (std::size_t j = 0; j < per; ++j) {
      const auto i = static_cast<std::size_t>(sim.index_of(base + k * per + j));
      z = std::min(z, p.position[i].z() - p.radius[i]);
    }
    return z;
  }
};

Tracker tracker_for(const Simulation& sim, const Specimen& sp) { return Tracker{sim, sp.spheres.size(), 0, sp.spheres.size() > 1}; }

void write_final_state(const Simulation& sim, const std::filesystem::path& folder) {
  if (folder.empty()) return;
  const auto& p = sim.particles();
  std::vector<Vec3> v(p.size()), w(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[i] = sim.velocity(i), w[i] = sim.angular_velocity(i);
  io::write_particles_vtp((folder / "final.vtp").string(), p, v, w);
}

std::uint64_t steps_for(const Simulation& sim, double duration) { return static_cast<std::uint64_t>(std::ceil(duration / sim.time_step())); }

}  // namespace

Material q235_steel() { return Material{"steel", 7850.0, 0.3, 7.9e10}; }

std::vector<std::string> rig_outputs(const std::string& rig) {
  if (rig == "bounce") return {"bounce_height_mm", "com_rebound_mm", "com_height_mm"};
  if (rig == "incline") return {"critical_angle_deg"};
  if (rig == "accumulation") return {"repose_angle_deg", "left_angle_deg", "right_angle_deg", "surface_fit_angle_deg", "pile_height_mm"};
  if (rig == "threshing")
    return {"non_threshing_rate_pct",
            "attached_to_rachis_pct",
            "free_grains_pct",
            "through_concave_pct",
            "straw_outlet_pct",
            "in_drum_pct",
            "seam_breaks",
            "grains_fed",
            "mean_drum_power_w",
            "simulated_time_s",
            "crop_passed_drum",
            "non_threshing_ci95_low_pct",
            "non_threshing_ci95_high_pct"};
  throw InputError(fmt::format("unknown rig '{}'; expected bounce, incline, accumulation or threshing", rig));
}

BounceResult run_bounce(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv, std::string* scenario_yaml,
                        const std::filesystem::path& folder, io::RunProgress* progress) {
  const Specimen sp = make_specimen(spec.specimen);
  Scenario s = bounce_scenario(spec, seed, sp);
  if (scenario_yaml) *scenario_yaml = io::write_scenario(s);
  Simulation sim(s);
  const Tracker tr = tracker_for(sim, sp);
  BounceResult out;
  bool touched = false, rising = false, apex = false;
  double com_at_contact = 0.0, max_gap = 0.0, max_com = -1e300, resting = 0.0;
  const std::uint64_t steps = steps_for(sim, s.duration);
  const auto trace_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1e-3 / sim.time_step()));
  if (trace_csv) *trace_csv = "time_s,lowest_point_gap_mm,centre_of_mass_z_mm\n";
  if (progress) progress->started(s.duration, "drop");
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step();
    if ((n & 255) == 0) io::report(progress, sim.time());
    const double gap = tr.lowest(0);
    const Vec3 com = tr.centre(0);
    const Vec3 v = tr.velocity(0);
    if (trace_csv && (n % trace_every == 0)) *trace_csv += fmt::format("{:.6g},{:.6g},{:.6g}\n", sim.time(), gap * 1e3, com.z() * 1e3);
    if (!touched) {
      if (gap <= 0.0) {
        touched = true;
        out.first_contact_time = sim.time();
        com_at_contact = com.z();
      }
      continue;
    }
    // Largest gap over everything after the first contact: a clump may pivot and rattle
    // on several of its spheres before it leaves the plate, and the highest flight is what
    // the camera records.
    max_gap = std::max(max_gap, gap);
    max_com = std::max(max_com, com.z());
    out.centre_of_mass_height = std::max(out.centre_of_mass_height, com.z());
    if (v.z() > 0.0) rising = true;
    if (rising && v.z() < 0.0) apex = true;
    if (apex && gap <= 0.0) out.returned = true;
    // At rest on the plate for 10 ms: nothing more will happen.
    resting = (gap <= 1e-6 && v.norm() < 1e-3) ? resting + sim.time_step() : 0.0;
    if (resting > 0.01) break;
  }
  write_final_state(sim, folder);
  if (!touched) throw InputError(fmt::format("bounce: the specimen did not reach the plate within {:.3g} s", s.duration));
  out.lowest_point_rebound = max_gap;
  out.centre_of_mass_rebound = std::max(0.0, max_com - com_at_contact);
  return out;
}

double incline_displacement_at(const RigSpec& spec, std::uint64_t seed, double angle, io::RunProgress* progress) {
  const Specimen sp = make_specimen(spec.specimen);
  const Scenario s = incline_scenario(spec, seed, sp, angle, false);
  Simulation sim(s);
  const Tracker tr = tracker_for(sim, sp);
  const auto n = static_cast<std::size_t>(spec.incline.specimens);
  const Eigen::Isometry3d to_plate = Eigen::Isometry3d::Identity();  // incline_scenario tilts gravity: the plate frame is the lab's
  std::vector<Vec3> reference;
  std::vector<double> slip(n, 0.0);
  const bool by_slip = spec.incline.criterion == "slip";
  const auto still_plate = [](const Vec3&) { return Vec3::Zero(); };
  double largest = 0.0;
  const std::uint64_t steps = steps_for(sim, s.duration);
  if (progress) progress->started(s.duration, "fixed angle");
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    if ((k & 255) == 0) io::report(progress, sim.time());
    if (sim.time() < spec.incline.settle_time) continue;
    if (reference.empty())
      for (std::size_t j = 0; j < n; ++j) reference.push_back(to_plate * tr.centre(j));
    for (std::size_t j = 0; j < n; ++j) {
      if (by_slip) {
        const double speed = tr.slip_velocity(j, Vec3::UnitZ(), still_plate).norm();
        slip[j] = speed > spec.incline.slip_speed ? slip[j] + speed * sim.time_step() : 0.0;
        largest = std::max(largest, slip[j]);
      } else {
        largest = std::max(largest, (to_plate * tr.centre(j) - reference[j]).norm());
      }
    }
    if (largest > spec.incline.threshold) break;  // moving: no need to watch longer
  }
  return largest;
}

InclineResult run_incline(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv, std::string* scenario_yaml,
                          const std::filesystem::path& folder, io::RunProgress* progress) {
  const InclineSettings& in = spec.incline;
  const Specimen sp = make_specimen(spec.specimen);
  InclineResult out;
  if (in.mode == "bisection") {
    if (!(in.bisection_low < in.bisection_high) || !(in.bisection_tolerance > 0.0))
      throw InputError("incline: the bisection bracket needs low < high and a tolerance > 0");
    if (scenario_yaml) *scenario_yaml = io::write_scenario(incline_scenario(spec, seed, sp, in.bisection_high, false));
    if (trace_csv) *trace_csv = "run,angle_deg,displacement_mm,moved\n";
    int runs = 0;
    auto moved = [&](double angle) {
      const double d = incline_displacement_at(spec, seed, angle, progress);
      ++runs;
      if (trace_csv) *trace_csv += fmt::format("{},{:.6g},{:.6g},{}\n", runs, angle / deg, d * 1e3, d > in.threshold ? 1 : 0);
      return d > in.threshold;
    };
    double lo = in.bisection_low, hi = in.bisection_high;
    if (!moved(hi)) {
      out.critical_angle = nan_value;
    } else if (moved(lo)) {
      out.critical_angle = lo;
    } else {
      while (hi - lo > in.bisection_tolerance) {
        const double mid = 0.5 * (lo + hi);
        (moved(mid) ? hi : lo) = mid;
      }
      out.critical_angle = 0.5 * (lo + hi);
    }
    out.runs = runs;
    return out;
  }
  if (in.mode != "tilting") throw InputError(fmt::format("incline: mode '{}' is not tilting or bisection", in.mode));
  const Scenario s = incline_scenario(spec, seed, sp, in.start_angle, true);
  if (scenario_yaml) *scenario_yaml = io::write_scenario(s);
  Simulation sim(s);
  const Tracker tr = tracker_for(sim, sp);
  const Motion motion(s.walls.back().mesh.motion);
  const auto n = static_cast<std::size_t>(in.specimens);
  std::vector<Vec3> reference;
  std::vector<double> still(n, in.start_angle);  // last angle with the displacement below the onset level
  const std::uint64_t steps = steps_for(sim, s.duration);
  const auto trace_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(0.01 / sim.time_step()));
  if (trace_csv) *trace_csv = "time_s,plate_angle_deg,largest_displacement_mm\n";
  out.critical_angle = nan_value;
  const bool by_slip = in.criterion == "slip";
  std::vector<double> slip(n, 0.0);
  if (progress) progress->started(s.duration, "settle");
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    const double t = sim.time();
    if ((k & 255) == 0) io::report(progress, t, t < in.settle_time ? "settle" : "tilt");
    if (t < in.settle_time) continue;
    const Eigen::Isometry3d pose = motion.pose(t);
    const Eigen::Isometry3d to_plate = pose.inverse();
    if (reference.empty())
      for (std::size_t j = 0; j < n; ++j) reference.push_back(to_plate * tr.centre(j));
    const double angle = std::min(in.max_angle, in.start_angle + in.tilt_rate * std::max(0.0, t - in.settle_time));
    double largest = 0.0;
    int who = -1;
    const Vec3 normal = pose.linear() * Vec3::UnitZ();
    const auto plate_velocity = [&](const Vec3& x) { return motion.velocity_at(x, t); };
    for (std::size_t j = 0; j < n; ++j) {
      if (by_slip) {
        const double speed = tr.slip_velocity(j, normal, plate_velocity).norm();
        slip[j] = speed > in.slip_speed ? slip[j] + speed * sim.time_step() : 0.0;
        if (slip[j] == 0.0) still[j] = angle;  // the run that passes the threshold starts after this angle
      }
      const double d = by_slip ? slip[j] : (to_plate * tr.centre(j) - reference[j]).norm();
      if (!by_slip && d <= in.onset_fraction * in.threshold) still[j] = angle;
      if (d > largest) largest = d, who = static_cast<int>(j);
    }
    if (trace_csv && k % trace_every == 0) *trace_csv += fmt::format("{:.6g},{:.6g},{:.6g}\n", t, angle / deg, largest * 1e3);
    if (largest > in.threshold) {
      // The first specimen past the threshold; its movement began when it last was still.
      out.critical_angle = still[static_cast<std::size_t>(who)];
      out.first_specimen = who;
      break;
    }
  }
  write_final_state(sim, folder);
  return out;
}

bool carried_by_cylinder(double z, double radius, double vz, double edge, double lift_speed) { return z - radius > edge && vz > 0.5 * lift_speed; }

bool fill_jammed(std::size_t carried, std::size_t spheres, double max_fraction) {
  return static_cast<double>(carried) > max_fraction * static_cast<double>(spheres);
}

double pile_top(const ParticleStore& p, double edge, double lift_speed) {
  double top = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!carried_by_cylinder(p.position[i].z(), p.radius[i], p.velocity[i].z(), edge, lift_speed))
      top = std::max(top, p.position[i].z() + p.radius[i]);
  return top;
}

ReposeMeasurement run_accumulation(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv, std::string* scenario_yaml,
                                   const std::filesystem::path& folder, std::size_t* jammed, std::size_t* spheres, io::RunProgress* progress) {
  const Specimen sp = make_specimen(spec.specimen);
  const Scenario s = accumulation_scenario(spec, seed, sp);
  const AccumulationSettings& set = spec.accumulation;
  const bool adaptive = set.phases == "adaptive";
  if (set.phases != "adaptive" && set.phases != "fixed")
    throw InputError(fmt::format("accumulation: phases '{}' is not adaptive or fixed", set.phases));
  const bool cylinder = set.method == "cylinder";
  Simulation sim(s);
  const std::uint64_t steps = steps_for(sim, s.duration);
  const double dt = sim.time_step();
  const auto trace_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(0.02 / dt));
  const auto check_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(1e-3 / dt));
  double total_mass = 0.0;
  for (const RigidBody& b : sim.rigid_bodies()) total_mass += b.mass;
  if (sim.rigid_bodies().empty())
    for (std::size_t i = 0; i < sim.particles().size(); ++i) total_mass += sim.particles().mass(i);
  // Phases: 0 settle (the fill falls and packs), 1 lift (cylinder) or discharge (funnel), 2 rest.
  int phase = 0;
  double lift_start = set.settle_time, lift_end = set.settle_time + set.cylinder_height / set.lift_speed, still_since = -1.0;
  const double fall_time = std::sqrt(2.0 * (cylinder ? set.cylinder_height : set.outlet_height + set.funnel_height) / s.gravity.norm());
  auto highest_top = [&](double edge = std::numeric_limits<double>::infinity()) { return pile_top(sim.particles(), edge, set.lift_speed); };
  if (trace_csv) *trace_csv = "time_s,phase,cylinder_lift_mm,highest_top_mm,kinetic_energy_j,rms_speed_mm_s\n";
  static constexpr const char* cylinder_stages[] = {"settle", "lift", "rest"};
  static constexpr const char* funnel_stages[] = {"settle", "discharge", "rest"};
  const char* const* stages = cylinder ? cylinder_stages : funnel_stages;
  if (progress) progress->started(s.duration, stages[0]);
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step();
    const double t = sim.time();
    const bool check = k % check_every == 0, trace = trace_csv && k % trace_every == 0;
    if (check) io::report(progress, t, stages[phase]);
    if (!check && !trace) continue;
    const EnergyReport e = sim.energy();
    const double kinetic = e.kinetic_translational + e.kinetic_rotational;
    const double rms = std::sqrt(2.0 * kinetic / total_mass);
    const double lift = std::clamp(t - lift_start, 0.0, 1.5 * set.cylinder_height / set.lift_speed) * set.lift_speed;
    if (trace) *trace_csv += fmt::format("{:.6g},{},{:.6g},{:.6g},{:.6g},{:.6g}\n", t, phase, lift * 1e3, highest_top() * 1e3, kinetic, rms * 1e3);
    if (!check) continue;
    still_since = rms < set.rest_speed ? (still_since < 0.0 ? t : still_since) : -1.0;
    const bool at_rest = still_since >= 0.0 && t - still_since >= set.rest_hold;
    if (phase == 0) {
      if (t >= set.settle_time) {
        phase = 1;  // the prescribed start
      } else if (adaptive && cylinder && at_rest && t > fall_time) {
        lift_start = t;
        lift_end = t + set.cylinder_height / set.lift_speed;
        sim.reschedule_motion("cylinder", 0, t, t + 1.5 * set.cylinder_height / set.lift_speed);
        phase = 1;
      }
    } else if (phase == 1) {
      const double edge = s.walls.back().mesh.base.z() + lift;
      const bool cleared = cylinder && adaptive && edge > highest_top(edge) + set.lift_clearance;
      const double discharged = set.settle_time + set.discharge_time;
      if (cleared || (cylinder && t >= lift_end) || (!cylinder && t >= discharged)) {
        lift_end = t;
        phase = 2;
        still_since = -1.0;
      }
    } else if ((adaptive && at_rest) || t >= lift_end + set.rest_time) {
      break;
    }
  }
  if (scenario_yaml) *scenario_yaml = io::write_scenario(with_resolved(s, sim.scenario()));  // with the lift as it ran
  write_final_state(sim, folder);
  // The pile: every sphere (funnel: those below the outlet; the rest jammed in the funnel;
  // cylinder: those not wholly above its lower edge, the rest carried off in it).
  const auto& p = sim.particles();
  const AccumulationSettings& a = spec.accumulation;
  std::vector<Vec3> positions;
  std::vector<double> radii;
  std::size_t held = 0;
  const double final_lift = std::clamp(sim.time() - lift_start, 0.0, 1.5 * set.cylinder_height / set.lift_speed) * set.lift_speed;
  const double final_edge = cylinder ? s.walls.back().mesh.base.z() + final_lift : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool in_funnel = a.method == "funnel" && p.position[i].z() > a.image.floor + a.outlet_height;
    const bool carried = cylinder && final_lift > 0.0 && p.position[i].z() - p.radius[i] > final_edge;
    if (in_funnel || carried) {
      ++held;
      continue;
    }
    positions.push_back(p.position[i]);
    radii.push_back(p.radius[i]);
  }
  if (jammed) *jammed = held;
  if (spheres) *spheres = p.size();
  if (positions.empty()) throw InputError("accumulation: nothing left the funnel (jammed); widen the outlet");
  return measure_repose(positions, radii, a.image);
}

Scenario rig_scenario(const RigSpec& spec, std::uint64_t seed) {
  if (spec.rig == "threshing") return threshing_scenario(spec, seed);
  const Specimen sp = make_specimen(spec.specimen);
  if (spec.rig == "bounce") return bounce_scenario(spec, seed, sp);
  if (spec.rig == "incline") return incline_scenario(spec, seed, sp, spec.incline.start_angle, spec.incline.mode == "tilting");
  if (spec.rig == "accumulation") return accumulation_scenario(spec, seed, sp);
  throw InputError(fmt::format("unknown rig '{}'; expected bounce, incline, accumulation or threshing", spec.rig));
}

RigOutcome run_rig(const RigSpec& spec, std::uint64_t seed, const std::filesystem::path& folder, io::RunProgress* progress) {
  if (spec.rig == "threshing") return run_threshing(spec, seed, folder, progress);
  RigOutcome out;
  if (spec.rig == "bounce") {
    const BounceResult b = run_bounce(spec, seed, &out.trace_csv, &out.scenario_yaml, folder, progress);
    out.values = {{"bounce_height_mm", b.lowest_point_rebound * 1e3},
                  {"com_rebound_mm", b.centre_of_mass_rebound * 1e3},
                  {"com_height_mm", b.centre_of_mass_height * 1e3}};
    if (!b.returned) out.note = "the specimen had not come back to the plate after its first rebound when the run ended";
  } else if (spec.rig == "incline") {
    const InclineResult r = run_incline(spec, seed, &out.trace_csv, &out.scenario_yaml, folder, progress);
    out.values = {{"critical_angle_deg", r.critical_angle / deg}};
    if (std::isnan(r.critical_angle)) out.note = "no specimen moved beyond the threshold within the angle range";
  } else if (spec.rig == "accumulation") {
    std::size_t jammed = 0, spheres = 0;
    const ReposeMeasurement m = run_accumulation(spec, seed, &out.trace_csv, &out.scenario_yaml, folder, &jammed, &spheres, progress);
    const bool plug = spec.accumulation.method == "cylinder" && fill_jammed(jammed, spheres, spec.accumulation.max_carried_fraction);
    out.values = {{"repose_angle_deg", m.mean_angle / deg},
                  {"left_angle_deg", m.left.valid() ? m.left.angle / deg : nan_value},
                  {"right_angle_deg", m.right.valid() ? m.right.angle / deg : nan_value},
                  {"surface_fit_angle_deg", m.surface_angle / deg},
                  {"pile_height_mm", m.height * 1e3}};
    if (!folder.empty()) write_repose_png(m, folder / "pile.png");
    if (std::isnan(m.mean_angle)) out.note = "no flank had 3 boundary columns between the height fractions (no pile?)";
    if (jammed > 0)
      out.note += fmt::format("{}{} spheres {} (jammed?) and are not part of the measured pile", out.note.empty() ? "" : "; ", jammed,
                              spec.accumulation.method == "funnel" ? "stayed in the funnel" : "were carried off in the lifted cylinder");
    if (plug) {
      // Most of the fill rose with the cylinder: what lies on the floor is not the material's pile.
      for (auto& [name, value] : out.values)
        if (name != "pile_height_mm") value = nan_value;
      out.note += fmt::format(
          "; {:.3g} % of the spheres, more than max_carried_fraction {:.3g} %: the fill jammed in the cylinder as a plug, "
          "no angle read (a wider cylinder, or fewer specimens)",
          100.0 * static_cast<double>(jammed) / static_cast<double>(spheres), 100.0 * spec.accumulation.max_carried_fraction);
    }
  } else {
    throw InputError(fmt::format("unknown rig '{}'; expected bounce, incline, accumulation or threshing", spec.rig));
  }
  return out;
}

}  // namespace flail::calib
