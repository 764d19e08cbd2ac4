#pragma once
// The virtual bench experiments of the study's §3 (docs/calibration.md §3): bounce,
// inclined plate (tilting and bisection modes) and accumulation; and the threshing bench of
// its §4 (docs/calibration.md §8), which runs a threshing scenario as `flail run` does. Each rig builds its
// scenario in code from a specimen, the campaign's materials and interactions, and its
// settings (plain data with documented defaults), steps the Simulation and measures the
// response as the bench does. SI units inside (angles in rad); outputs are named with
// their units (mm, deg) for the results table.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flail/calib/repose.hpp"
#include "flail/calib/specimen.hpp"
#include "flail/output/progress.hpp"
#include "flail/particles/particle_store.hpp"
#include "flail/scenario/scenario.hpp"

namespace flail::calib {

// What every rig takes from the campaign besides its own settings.
struct RigPhysics {
  std::vector<Material> materials;  // win over the specimen's and the defaults
  std::vector<InteractionSpec> interactions;  // win over the specimen's
  double rayleigh_fraction = 0.1;  // dt = fraction x Rayleigh time
  double time_step = 0.0;  // s; > 0 overrides rayleigh_fraction
  ContactSpec contact;  // the campaign's contact block
  Vec3 gravity = Vec3(0, 0, -9.81);
  double max_overlap_fraction = 0.3;  // divergence: a run stops beyond this overlap / radius
  // Threshing: bond type name -> its critical normal and shear stress (Pa), set together.
  std::vector<std::pair<std::string, double>> bond_strengths;
};

// Q235 steel (physics.md §4): the plates, floor and cylinder unless the campaign says otherwise.
Material q235_steel();

struct BounceSettings {
  double drop_height = 0.100;  // m, height of `drop_reference` above the plate at release (study: 100 mm)
  std::string drop_reference = "lowest_point";  // lowest_point | centre_of_mass
  std::string plate_material = "steel";
  // Orientation at release: random (uniformly random per repeat, seeded), aligned (the
  // specimen frame: long axis x, as cut), flat (long axis horizontal, its thinnest extent
  // vertical: how it rests on the plate), upright (long axis vertical).
  std::string orientation = "random";
  // aligned, flat, upright: tilted by a uniformly random angle in [0, release_tilt] about a
  // random horizontal axis, then turned by a random angle about the vertical (seeded per
  // repeat): a hand release is never exact, and the repeats then scatter as the bench's do.
  double release_tilt = 0.0;  // rad
  double max_time = 0.0;  // s; 0 = 4 x the free-fall time
};

struct InclineSettings {
  std::string mode = "tilting";  // tilting | bisection
  std::string placement = "longitudinal";  // longitudinal (long axis down the slope: sliding) | transverse (rolling)
  double yaw = 0.0;  // rad: each specimen turned about the plate normal by a uniformly random
      // angle in [-yaw, yaw] (seeded per repeat and specimen): repeats then differ
  int specimens = 5;  // side by side across the plate
  double spacing = 0.0;  // m, centre to centre across the plate; 0 = 1.5 x the specimen width
  double plate_length = 0.2, plate_width = 0.2;  // m
  std::string plate_material = "steel";
  double start_angle = 0.0;  // rad, plate angle while the specimens settle
  double tilt_rate = 1.0 * pi / 180.0;  // rad/s about the lower edge
  double max_angle = 60.0 * pi / 180.0;  // rad, tilting: give up beyond it
  double settle_time = 0.05;  // s, before the tilt starts
  double hold_time = 0.5;  // s, bisection: observation at the fixed angle
  double threshold = 0.5e-3;  // m, displacement (or slip) relative to the plate that counts as moving
  // What counts as moving: displacement (the centre of mass relative to the plate: rolling
  // moves it) or slip: the distance the specimen's lowest point has slid over the plate in
  // one run of sliding faster than slip_speed (a run ends when it slows below; a curved
  // specimen that rocks into a new rest moves its centre and its lowest point back and forth
  // without sliding away, which `displacement` would take for the onset of sliding). With
  // slip, tilting mode takes the plate angle at the start of the run that passes the
  // threshold as the onset.
  std::string criterion = "displacement";
  double slip_speed = 1e-3;  // m/s
  double onset_fraction = 0.1;  // tilting: the movement began when the displacement last
      // was below this fraction of the threshold
  double drop_gap = 0.05e-3;  // m, lowest point above the plate at release
  double bisection_low = 0.0;  // rad, bisection bracket
  double bisection_high = 45.0 * pi / 180.0;
  double bisection_tolerance = 0.05 * pi / 180.0;  // rad, bracket width at the end
};

struct AccumulationSettings {
  std::string method = "cylinder";  // cylinder (lifted) | funnel (discharged onto the floor)
  int specimens = 300;
  double cylinder_radius = 0.025, cylinder_height = 0.10;  // m
  int cylinder_segments = 48;
  std::string floor_material = "steel", cylinder_material = "steel";
  double fill_spacing = 0.0;  // m, least centre distance of the random initial fill; 0 = 2.1 x bounding radius
  // Initial fill: bounding (random sequential insertion of the specimens' bounding spheres,
  // fill_spacing apart) or members (each randomly turned specimen is kept where none of its
  // spheres comes within fill_gap of a sphere already placed or of the container: thin
  // shells then fill a column a few times shorter, so the fill falls less far and settles sooner).
  std::string fill = "bounding";
  double fill_gap = 0.05e-3;  // m
  double settle_time = 0.3;  // s, before the lift (phases adaptive: at most)
  double lift_speed = 0.05;  // m/s
  double rest_time = 0.5;  // s, after the cylinder has risen by its height / after the discharge (adaptive: at most)
  // Phases. fixed: the times above. adaptive (cylinder): the lift starts once the fill is at
  // rest (rms speed of the specimens' mass below rest_speed for rest_hold, not before the
  // fill could have fallen to the floor), ends once the cylinder's lower edge is
  // lift_clearance above the pile's highest point (the cylinder is lifted only as far as the
  // pile needs), and the pile is measured once it is at rest again (or after rest_time). The
  // funnel's rest phase ends at rest too.
  std::string phases = "adaptive";
  double rest_speed = 5e-3;  // m/s, rms over the specimens' mass (kinetic energy incl. rotation)
  double rest_hold = 0.05;  // s
  double lift_clearance = 2e-3;  // m
  // Cylinder: when more than this fraction of the spheres is carried off in the lifted
  // cylinder (carried_by_cylinder), the fill jammed as a plug and what is left on the floor
  // is not a pile of the material: no angle is read (NaN, with a note). Fewer carried
  // spheres (a glume wedged at the wall) are left out of the pile and the angle is read.
  double max_carried_fraction = 0.05;
  // Funnel: an open cone, outlet down at outlet_height above the floor, shut by a gate
  // plate that slides away at settle_time; the pile is measured discharge_time + rest_time later.
  double funnel_outlet_radius = 0.008, funnel_top_radius = 0.04, funnel_height = 0.06;  // m
  double outlet_height = 0.04;  // m
  double discharge_time = 1.0;  // s
  ReposeOptions image;
};

// The threshing bench (study §4): a threshing scenario (docs/threshing.md) run as `flail run`
// runs it, with these overrides; the campaign's materials, interactions and bond strengths
// win over the scenario's.
struct ThreshingSettings {
  std::string scenario;  // path of the threshing scenario (absolute once the campaign is read)
  std::string scenario_text;  // its text as read with the campaign: every run uses this, so an edit of
      // the file during a campaign changes none of its runs
  double duration = 0.0;  // s; > 0 overrides time.duration_s
  std::uint64_t plants = 0;  // > 0 overrides threshing.feed.plants
  double drum_speed_rpm = std::numeric_limits<double>::quiet_NaN();  // finite: overrides threshing.drum.speed_rpm
  double time_step = 0.0;  // s; > 0 overrides time.time_step_s (a time-step study of the bench)
  double output_interval = 0.0;  // s; > 0 overrides output.interval_s
  bool vtk = false;  // VTK snapshots in each run folder (large; off by default)
  int threads = 0;  // OpenMP threads per run; 0 = the campaign's (one per run)
};

struct RigSpec {
  std::string rig = "bounce";  // bounce | incline | accumulation | threshing
  SpecimenSpec specimen;
  RigPhysics physics;
  BounceSettings bounce;
  InclineSettings incline;
  AccumulationSettings accumulation;
  ThreshingSettings threshing;
};

// Names of the values a rig reports, in order (columns of results.csv); the first is the
// default response.
std::vector<std::string> rig_outputs(const std::string& rig);

struct RigOutcome {
  std::vector<std::pair<std::string, double>> values;  // rig_outputs(rig) order
  std::string trace_csv;  // time series of the tracked quantity
  std::string scenario_yaml;  // the scenario run (the last one, for bisection)
  std::string note;  // e.g. "no movement up to 60 deg" (value NaN)
};

// Runs the rig with `seed` (orientation, fill); writes extra files (pile.png) into
// `folder` when it is not empty. Throws InputError on bad settings, DivergenceError when
// the simulation blows up.
// With `progress`, the run keeps its simulated time there (flail calibrate's progress lines).
RigOutcome run_rig(const RigSpec& spec, std::uint64_t seed, const std::filesystem::path& folder, io::RunProgress* progress = nullptr);

// The pieces, for tests.
struct BounceResult {
  double lowest_point_rebound = 0.0;  // m: largest gap of the lowest point above the plate after the first contact
  double centre_of_mass_rebound = 0.0;  // m: rise of the centre of mass above its height at the first contact
  double centre_of_mass_height = 0.0;  // m: largest height of the centre of mass above the plate after the first contact
  double first_contact_time = 0.0;  // s
  bool returned = false;  // came back to the plate after the apex of a rebound
};
// With `folder`, the final state is written there as final.vtp (ParaView: Glyph by radius).
BounceResult run_bounce(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv = nullptr, std::string* scenario_yaml = nullptr,
                        const std::filesystem::path& folder = {}, io::RunProgress* progress = nullptr);

struct InclineResult {
  double critical_angle = 0.0;  // rad (NaN if nothing moved)
  int first_specimen = -1;
  int runs = 1;  // simulations (bisection: all tries)
};
InclineResult run_incline(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv = nullptr, std::string* scenario_yaml = nullptr,
                          const std::filesystem::path& folder = {}, io::RunProgress* progress = nullptr);
// One fixed-angle run (gravity tilted from start_angle to `angle`, then held; the plate stays
// level, which is the same problem in the plate's frame): the largest
// displacement of any specimen relative to the plate after the settling time (m).
double incline_displacement_at(const RigSpec& spec, std::uint64_t seed, double angle, io::RunProgress* progress = nullptr);

// The lifted cylinder's rule for spheres it carries (a glume wedged against its wall): a sphere
// wholly above the cylinder's lower edge `edge` and rising faster than half the lift speed is
// carried, not part of the pile, so it neither holds the lift up nor enters the measurement.
// A sphere at rest above the edge is still inside the cylinder and keeps the lift going.
bool carried_by_cylinder(double z, double radius, double vz, double edge, double lift_speed);
// True when `carried` of `spheres` exceed max_fraction: the fill jammed as a plug.
bool fill_jammed(std::size_t carried, std::size_t spheres, double max_fraction);
// The pile's highest point (z + radius) over the spheres that are not carried.
double pile_top(const ParticleStore& p, double edge, double lift_speed);

// Funnel: spheres still above the outlet at the end are left out of the pile (`jammed`);
// cylinder: so are spheres wholly above its lower edge at the end (carried off in it).
ReposeMeasurement run_accumulation(const RigSpec& spec, std::uint64_t seed, std::string* trace_csv = nullptr, std::string* scenario_yaml = nullptr,
                                   const std::filesystem::path& folder = {}, std::size_t* jammed = nullptr, std::size_t* spheres = nullptr,
                                   io::RunProgress* progress = nullptr);

// The scenario a rig runs (tilting mode for the incline), for `flail calibrate rig`.
Scenario rig_scenario(const RigSpec& spec, std::uint64_t seed);

// Threshing: the scenario file read with the project's reader, the overrides, the campaign's
// materials, interactions and bond strengths applied, VTK as set, no checkpoints.
Scenario threshing_scenario(const RigSpec& spec, std::uint64_t seed);
// Runs it with app::run_scenario into `folder` (the threshing run's summary.json,
// threshing.csv, report.md, ... stay there; a temporary folder when empty) and reads the
// outputs from its summary.json and threshing.csv. DivergenceError when the run diverged.
RigOutcome run_threshing(const RigSpec& spec, std::uint64_t seed, const std::filesystem::path& folder, io::RunProgress* progress = nullptr);

}  // namespace flail::calib
