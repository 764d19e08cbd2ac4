// The scenarios of the calibration rigs (rig_scenarios.hpp): bounce, inclined plate and
// accumulation, each a Scenario the solver runs as it runs any other.
#include "flail/calib/rig_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <limits>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include "flail/rigid/rigid_body.hpp"

namespace flail::calib::detail {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

bool has_material(const Scenario& s, const std::string& name) {
  return std::any_of(s.materials.begin(), s.materials.end(), [&](const Material& m) { return m.name == name; });
}

// Scenario skeleton: time step, gravity, materials and interactions of the campaign.
Scenario base_scenario(const RigSpec& spec, std::uint64_t seed, const std::string& name) {
  Scenario s;
  s.name = name;
  s.source = "<calibration rig " + spec.rig + ">";
  s.seed = seed;
  s.time_step = spec.physics.time_step;
  s.rayleigh_fraction = spec.physics.rayleigh_fraction;
  s.contact = spec.physics.contact;
  s.max_overlap_fraction = spec.physics.max_overlap_fraction;
  s.gravity = spec.physics.gravity;
  s.materials = spec.physics.materials;
  s.interactions = spec.physics.interactions;
  s.write_vtk = false;
  s.checkpoint_every = 0;
  return s;
}

void ensure_steel(Scenario& s, const std::string& name) {
  if (has_material(s, name)) return;
  if (name != "steel") throw InputError(fmt::format("rig: material '{}' is not defined (add it to the campaign's materials)", name));
  s.materials.push_back(q235_steel());
}

// Place specimens; a single-sphere specimen is a plain sphere (no rigid body).
void place(const Specimen& sp, const std::vector<Eigen::Isometry3d>& poses, Scenario& s) {
  add_specimens(sp, poses, s);
  for (const Material& m : s.materials)
    if (!(m.density > 0.0))
      throw InputError(
          fmt::format("campaign: materials '{}': density_kg_m3 is missing; only a material of the specimen (a plant part) may leave it out", m.name));
  if (sp.spheres.size() == 1)
    for (auto& x : s.groups.back().spheres) x.body = -1;
  // One specimen never touches itself (members of a rigid body do not interact), but the
  // scenario reader asks for the group's self-interaction: give it the specimen-plate
  // values so that the run folder's scenario.resolved.yaml runs with `flail run`. Two or
  // more specimens need the real one from the campaign (or the plant template).
  const std::string& m = s.groups.back().material;
  const auto self =
      std::find_if(s.interactions.begin(), s.interactions.end(), [&](const InteractionSpec& i) { return i.material_a == m && i.material_b == m; });
  if (poses.size() == 1 && self == s.interactions.end()) {
    const auto any =
        std::find_if(s.interactions.begin(), s.interactions.end(), [&](const InteractionSpec& i) { return i.material_a == m || i.material_b == m; });
    if (any != s.interactions.end()) s.interactions.push_back(InteractionSpec{m, m, any->values});
  }
}

Eigen::Isometry3d pose_of(const Eigen::Matrix3d& rotation, const Vec3& translation) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = rotation;
  p.translation() = translation;
  return p;
}

// --- bounce -------------------------------------------------------------------------

Eigen::Matrix3d bounce_orientation(const BounceSettings& b, const Specimen& sp, std::uint64_t seed) {
  if (b.orientation == "random") return random_rotation(seed);
  Eigen::Matrix3d base;
  if (b.orientation == "aligned") {
    base = Eigen::Matrix3d::Identity();
  } else if (b.orientation == "upright") {
    base = Eigen::AngleAxisd(0.5 * pi, Vec3::UnitY()).toRotationMatrix();  // x -> -z
  } else if (b.orientation == "flat") {
    // Long axis x stays horizontal; the thinner of the y and z extents goes vertical.
    const Vec3 e = sp.half_extent(Eigen::Matrix3d::Identity());
    base = e.y() < e.z() ? Eigen::AngleAxisd(0.5 * pi, Vec3::UnitX()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  } else {
    throw InputError(fmt::format("bounce: orientation '{}' is not random, aligned, flat or upright", b.orientation));
  }
  if (!(b.release_tilt > 0.0)) return base;
  Rng rng(seed * 7919ULL + 17ULL);
  const double axis_angle = 2.0 * pi * rng.uniform(), tilt = b.release_tilt * rng.uniform(), turn = 2.0 * pi * rng.uniform();
  const Vec3 axis(std::cos(axis_angle), std::sin(axis_angle), 0.0);
  return (Eigen::AngleAxisd(turn, Vec3::UnitZ()) * Eigen::AngleAxisd(tilt, axis)).toRotationMatrix() * base;
}

}  // namespace

Scenario bounce_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp) {
  const BounceSettings& b = spec.bounce;
  if (!(b.drop_height > 0.0)) throw InputError("bounce: drop height must be > 0");
  Scenario s = base_scenario(spec, seed, "bounce");
  const Eigen::Matrix3d r = bounce_orientation(b, sp, seed);
  // The specimen origin is its centre of mass (plant parts are recentred on their volume
  // centroid; spheres, blocks and cylinders are symmetric).
  if (b.drop_reference != "lowest_point" && b.drop_reference != "centre_of_mass")
    throw InputError(fmt::format("bounce: drop_reference '{}' is not lowest_point or centre_of_mass", b.drop_reference));
  const double z = b.drop_reference == "lowest_point" ? b.drop_height - sp.lowest_point(r) : b.drop_height;
  if (z + sp.lowest_point(r) <= 0.0) throw InputError("bounce: the specimen would start in the plate (raise drop_height_mm)");
  place(sp, {pose_of(r, Vec3(0, 0, z))}, s);
  ensure_steel(s, b.plate_material);
  WallSpec plate;
  plate.name = "plate";
  plate.type = "plane";
  plate.material = b.plate_material;
  s.walls.push_back(plate);
  const double fall = std::sqrt(2.0 * b.drop_height / spec.physics.gravity.norm());
  s.duration = b.max_time > 0.0 ? b.max_time : 4.0 * fall;
  s.output_interval = s.duration;
  return s;
}

namespace {

// --- incline ------------------------------------------------------------------------

// Plate frame: downhill +x, across y, the plate's upper surface z = 0, centred at the
// origin; the lower edge (the hinge) at x = L/2. Lab = rotation about +y through the hinge.
Eigen::Isometry3d plate_tilt(const InclineSettings& in, double angle) {
  const Vec3 hinge(0.5 * in.plate_length, 0, 0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(hinge);
  t.rotate(Eigen::AngleAxisd(angle, Vec3::UnitY()));
  t.translate(-hinge);
  return t;
}

Eigen::Matrix3d placement_rotation(const InclineSettings& in) {
  if (in.placement == "longitudinal") return Eigen::Matrix3d::Identity();
  if (in.placement == "transverse") return Eigen::AngleAxisd(0.5 * pi, Vec3::UnitZ()).toRotationMatrix();
  throw InputError(fmt::format("incline: placement '{}' is not longitudinal or transverse", in.placement));
}

}  // namespace

// Plate at `angle` while the specimens settle; with `tilting`, it then turns at the tilt
// rate up to the maximum angle.
Scenario incline_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp, double angle, bool tilting) {
  const InclineSettings& in = spec.incline;
  if (in.specimens < 1) throw InputError("incline: specimens must be >= 1");
  if (!(in.tilt_rate > 0.0)) throw InputError("incline: tilt rate must be > 0");
  Scenario s = base_scenario(spec, seed, tilting ? "incline_tilting" : fmt::format("incline_fixed_{:.4f}deg", angle / deg));
  const Eigen::Matrix3d r = placement_rotation(in);
  const Vec3 extent = sp.half_extent(r);
  const double spacing = in.spacing > 0.0 ? in.spacing : 3.0 * extent.y();
  if ((in.specimens - 1) * spacing + 2 * extent.y() > in.plate_width || 2 * extent.x() > 0.5 * in.plate_length)
    throw InputError(fmt::format("incline: {} specimens {:.3g} mm apart do not fit on the {:.3g} x {:.3g} mm plate", in.specimens, spacing * 1e3,
                                 in.plate_length * 1e3, in.plate_width * 1e3));
  // A fixed angle (bisection) tilts gravity, not the plate: the plate frame is the lab frame,
  // so every try starts its specimens from the same positions (their rigid bodies' mass
  // properties are then integrated once per campaign process) and the plate is the same mesh.
  const Eigen::Isometry3d tilt = plate_tilt(in, tilting ? angle : 0.0);
  if (!tilting) s.gravity = plate_tilt(in, angle).linear().transpose() * s.gravity;
  std::vector<Eigen::Isometry3d> poses;
  Rng yaw_rng(seed * 6151ULL + 3ULL);
  for (int k = 0; k < in.specimens; ++k) {
    const Eigen::Matrix3d turned =
        in.yaw > 0.0 ? Eigen::AngleAxisd(in.yaw * (2.0 * yaw_rng.uniform() - 1.0), Vec3::UnitZ()).toRotationMatrix() * r : r;
    const Vec3 at(0.0, (k - 0.5 * (in.specimens - 1)) * spacing, in.drop_gap - sp.lowest_point(turned));
    poses.push_back(tilt * pose_of(turned, at));
  }
  place(sp, poses, s);
  ensure_steel(s, in.plate_material);
  WallSpec plate;
  plate.name = "plate";
  plate.type = "mesh";
  plate.material = in.plate_material;
  plate.mesh.primitive = "plate";
  plate.mesh.centre = tilt * Vec3::Zero();
  plate.mesh.normal = tilt.linear() * Vec3::UnitZ();
  plate.mesh.length_direction = tilt.linear() * Vec3::UnitX();
  plate.mesh.length = in.plate_length;
  plate.mesh.width = in.plate_width;
  if (tilting) {
    MotionSpec m;
    m.kind = MotionSpec::Kind::rotation;
    m.point = Vec3(0.5 * in.plate_length, 0, 0);
    m.axis = Vec3::UnitY();
    m.angular_velocity = in.tilt_rate;
    m.start = in.settle_time;
    m.stop = in.settle_time + std::max(0.0, in.max_angle - angle) / in.tilt_rate;
    plate.mesh.motion.push_back(m);
    s.duration = m.stop;
  } else {
    s.duration = in.settle_time + in.hold_time;
  }
  s.walls.push_back(plate);
  s.output_interval = s.duration;
  return s;
}

namespace {

// --- accumulation -------------------------------------------------------------------

// Exact random sequential insertion of the specimens (cylinder, fill: members): member
// spheres in a hash grid of cells of the largest contact reach; a candidate pose is kept when
// every member lies inside the cylinder, above the floor and fill_gap clear of every placed
// member.
std::vector<Eigen::Isometry3d> fill_by_members(const AccumulationSettings& a, const Specimen& sp, std::uint64_t seed, Rng& rng) {
  const double rb = sp.bounding_radius();
  const double floor_z = a.image.floor;
  std::vector<Eigen::Isometry3d> poses;
  std::uint64_t attempts = 0;
  const std::uint64_t max_attempts = 2000ULL * static_cast<std::uint64_t>(a.specimens);
  double largest = 0.0;
  for (const auto& m : sp.spheres) largest = std::max(largest, m.radius);
  const double cell = 2.0 * largest + a.fill_gap;
  std::unordered_map<std::uint64_t, std::vector<std::pair<Vec3, double>>> grid;
  auto key = [&](const Vec3& x) {
    const auto c = (x / cell).array().floor().cast<std::int64_t>();
    return (static_cast<std::uint64_t>(c.x() + (1 << 20)) << 42) ^ (static_cast<std::uint64_t>(c.y() + (1 << 20)) << 21) ^
        static_cast<std::uint64_t>(c.z() + (1 << 20));
  };
  const double z_top = floor_z + a.cylinder_height;
  while (static_cast<int>(poses.size()) < a.specimens && attempts++ < max_attempts) {
    const double fill = std::min(1.0, 0.02 + static_cast<double>(attempts) / static_cast<double>(max_attempts) * 8.0);
    const double z = floor_z + rb + (z_top - floor_z - 2.0 * rb) * fill * rng.uniform();
    const double rho = std::sqrt(rng.uniform()), phi = 2.0 * pi * rng.uniform();
    const double reach_xy = a.cylinder_radius - 0.3 * rb;
    const Eigen::Matrix3d r = random_rotation(seed * 1000003ULL + attempts);
    const Eigen::Isometry3d pose = pose_of(r, Vec3(reach_xy * rho * std::cos(phi), reach_xy * rho * std::sin(phi), z));
    bool clear = true;
    std::vector<Vec3> at;
    for (const auto& m : sp.spheres) {
      const Vec3 x = pose * m.offset;
      at.push_back(x);
      if (x.head<2>().norm() + m.radius + a.fill_gap > a.cylinder_radius || x.z() - m.radius - a.fill_gap < floor_z || x.z() + m.radius > z_top) {
        clear = false;
        break;
      }
    }
    for (std::size_t k = 0; clear && k < at.size(); ++k) {
      const Vec3& x = at[k];
      for (int dx = -1; dx <= 1 && clear; ++dx)
        for (int dy = -1; dy <= 1 && clear; ++dy)
          for (int dz = -1; dz <= 1 && clear; ++dz) {
            const auto found = grid.find(key(x + cell * Vec3(dx, dy, dz)));
            if (found == grid.end()) continue;
            for (const auto& [y, ry] : found->second)
              if ((x - y).norm() < sp.spheres[k].radius + ry + a.fill_gap) {
                clear = false;
                break;
              }
          }
    }
    if (!clear) continue;
    for (std::size_t k = 0; k < at.size(); ++k) grid[key(at[k])].push_back({at[k], sp.spheres[k].radius});
    poses.push_back(pose);
  }
  return poses;
}

// Random sequential insertion of the specimens' bounding spheres (fill: bounding), centres
// between z_lo and z_hi and within reach(z) of the axis, each specimen turned at random.
std::vector<Eigen::Isometry3d> fill_by_bounding_spheres(const AccumulationSettings& a, const Specimen& sp, std::uint64_t seed, Rng& rng, double gap,
                                                        double z_lo, double z_hi, const std::function<double(double)>& reach) {
  const double rb = sp.bounding_radius();
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Vec3> centres;
  std::uint64_t attempts = 0;
  const std::uint64_t max_attempts = 2000ULL * static_cast<std::uint64_t>(a.specimens);
  while (static_cast<int>(centres.size()) < a.specimens && attempts++ < max_attempts) {
    // Fill from the bottom: the height window grows with the attempts.
    const double fill = std::min(1.0, 0.05 + static_cast<double>(attempts) / static_cast<double>(max_attempts) * 4.0);
    const double z = z_lo + (z_hi - z_lo) * fill * rng.uniform();
    const double rho = std::sqrt(rng.uniform()), phi = 2.0 * pi * rng.uniform();
    const double limit = reach(z);
    if (limit <= 0.0) continue;
    const Vec3 c(limit * rho * std::cos(phi), limit * rho * std::sin(phi), z);
    bool clear = true;
    for (const Vec3& o : centres)
      if ((o - c).squaredNorm() < (2.0 * rb + gap) * (2.0 * rb + gap)) {
        clear = false;
        break;
      }
    if (!clear) continue;
    centres.push_back(c);
    const Eigen::Matrix3d r = sp.spheres.size() > 1 ? random_rotation(seed * 1000003ULL + centres.size()) : Eigen::Matrix3d::Identity();
    poses.push_back(pose_of(r, c));
  }
  return poses;
}

// An open mesh of the container's material about the vertical axis through the origin, its
// base at height z, facing inward (the cylinder and the funnel's cone).
WallSpec open_vertical_mesh(const char* name, const char* primitive, const AccumulationSettings& a, double z, double radius) {
  WallSpec w;
  w.name = name;
  w.type = "mesh";
  w.material = a.cylinder_material;
  w.mesh.primitive = primitive;
  w.mesh.base = Vec3(0, 0, z);
  w.mesh.axis = Vec3::UnitZ();
  w.mesh.radius = radius;
  w.mesh.segments = a.cylinder_segments;
  w.mesh.closed = false;
  w.mesh.inward = true;
  return w;
}

// The cylinder (open, inward), lifted at lift_speed from the settle time; the run lasts
// until the lift has cleared the cylinder's height plus the rest time.
void add_lifted_cylinder(Scenario& s, const AccumulationSettings& a, double floor_z) {
  WallSpec cyl = open_vertical_mesh("cylinder", "cylinder", a, floor_z, a.cylinder_radius);
  cyl.mesh.length = a.cylinder_height;
  MotionSpec lift;
  lift.kind = MotionSpec::Kind::translation;
  lift.velocity = Vec3(0, 0, a.lift_speed);
  lift.start = a.settle_time;
  lift.stop = a.settle_time + 1.5 * a.cylinder_height / a.lift_speed;
  cyl.mesh.motion.push_back(lift);
  s.walls.push_back(cyl);
  s.duration = a.settle_time + a.cylinder_height / a.lift_speed + a.rest_time;
}

// Open cone, outlet down, held shut by a gate plate that slides away at the settle time.
void add_funnel_and_gate(Scenario& s, const AccumulationSettings& a, double floor_z) {
  WallSpec cone = open_vertical_mesh("funnel", "cone", a, floor_z + a.outlet_height, a.funnel_outlet_radius);
  cone.mesh.top_radius = a.funnel_top_radius;
  cone.mesh.height = a.funnel_height;
  s.walls.push_back(cone);
  WallSpec gate;
  gate.name = "gate";
  gate.type = "mesh";
  gate.material = a.cylinder_material;
  gate.mesh.primitive = "plate";
  gate.mesh.centre = Vec3(0, 0, floor_z + a.outlet_height);
  gate.mesh.length = gate.mesh.width = 3.0 * a.funnel_outlet_radius;
  MotionSpec open;
  open.kind = MotionSpec::Kind::translation;
  open.velocity = Vec3(1.0, 0, 0);  // m/s: clear of the outlet in a few ms
  open.start = a.settle_time;
  open.stop = a.settle_time + 4.0 * a.funnel_outlet_radius;
  gate.mesh.motion.push_back(open);
  s.walls.push_back(gate);
  s.duration = a.settle_time + a.discharge_time + a.rest_time;
}

}  // namespace

Scenario accumulation_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp) {
  const AccumulationSettings& a = spec.accumulation;
  const bool funnel = a.method == "funnel";
  if (a.method != "cylinder" && !funnel) throw InputError(fmt::format("accumulation: method '{}' is not cylinder or funnel", a.method));
  if (a.specimens < 1 || !(a.cylinder_radius > 0) || !(a.cylinder_height > 0) || !(a.lift_speed > 0))
    throw InputError("accumulation: specimens, cylinder radius, height and lift speed must be > 0");
  if (funnel && !(a.funnel_outlet_radius > 0 && a.funnel_top_radius > a.funnel_outlet_radius && a.funnel_height > 0 && a.outlet_height > 0))
    throw InputError("accumulation: the funnel needs 0 < outlet radius < top radius, a height and an outlet height > 0");
  Scenario s = base_scenario(spec, seed, funnel ? "accumulation_funnel" : "accumulation");
  // Random sequential insertion of the specimens' bounding spheres into the container
  // (a lattice fill would stack into columns that stand by friction alone), each turned at
  // random; the pile packs as it settles.
  const double rb = sp.bounding_radius();
  const double gap = a.fill_spacing > 0.0 ? std::max(0.0, a.fill_spacing - 2.0 * rb) : 0.1 * rb;
  const double floor_z = a.image.floor;
  const double z_lo = funnel ? floor_z + a.outlet_height + rb + 0.5 * gap : floor_z + rb + 0.5 * gap;
  const double z_hi = funnel ? floor_z + a.outlet_height + a.funnel_height - rb : floor_z + a.cylinder_height - rb;
  // Largest distance of a centre from the axis at height z (the funnel's wall is slanted).
  auto reach = [&](double z) {
    if (!funnel) return a.cylinder_radius - rb - 0.5 * gap;
    const double t = (z - floor_z - a.outlet_height) / a.funnel_height;
    return a.funnel_outlet_radius + t * (a.funnel_top_radius - a.funnel_outlet_radius) - 1.3 * rb - 0.5 * gap;
  };
  if (reach(z_hi) <= 0.0 || z_hi <= z_lo) throw InputError("accumulation: the container is smaller than one specimen");
  Rng rng(seed);
  std::vector<Eigen::Isometry3d> poses;
  if (a.fill != "bounding" && a.fill != "members") throw InputError(fmt::format("accumulation: fill '{}' is not bounding or members", a.fill));
  if (a.fill == "members" && funnel) throw InputError("accumulation: fill members is for the cylinder method (the funnel fills by bounding spheres)");
  if (a.fill == "members" && !funnel) poses = fill_by_members(a, sp, seed, rng);
  if (a.fill == "bounding") poses = fill_by_bounding_spheres(a, sp, seed, rng, gap, z_lo, z_hi, reach);
  if (static_cast<int>(poses.size()) < a.specimens)
    throw InputError(fmt::format("accumulation: only {} of {} specimens (bounding radius {:.3g} mm) fit into the {} ({} fill); make it larger",
                                 poses.size(), a.specimens, rb * 1e3, funnel ? "funnel" : "cylinder", a.fill));
  place(sp, poses, s);
  ensure_steel(s, a.floor_material);
  ensure_steel(s, a.cylinder_material);
  WallSpec floor;
  floor.name = "floor";
  floor.type = "plane";
  floor.point = Vec3(0, 0, floor_z);
  floor.material = a.floor_material;
  s.walls.push_back(floor);
  if (!funnel) {
    add_lifted_cylinder(s, a, floor_z);
  } else {
    add_funnel_and_gate(s, a, floor_z);
  }
  s.output_interval = s.duration;
  return s;
}

}  // namespace flail::calib::detail
