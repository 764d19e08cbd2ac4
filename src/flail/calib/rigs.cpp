#include "flail/calib/rigs.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <limits>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/core/rng.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/output/vtk.hpp"
#include "flail/rigid/rigid_body.hpp"
#include "flail/sim/simulation.hpp"

namespace flail::calib {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double deg = pi / 180.0;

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
    if ((k & 255) == 0 && progress) progress->at(t, t < in.settle_time ? "settle" : "tilt");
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
    if (check && progress) progress->at(t, stages[phase]);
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
