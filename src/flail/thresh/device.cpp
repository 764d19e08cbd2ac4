#include "flail/thresh/device.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "flail/core/error.hpp"
#include "flail/geometry/primitives.hpp"

namespace flail::thresh {

namespace {

void need(bool ok, const std::string& source, const std::string& key, const std::string& what) {
  if (!ok) throw InputError(fmt::format("{}: threshing.{}: {}", source, key, what));
}

}  // namespace

const char* place_name(Place p) {
  switch (p) {
    case Place::drum:
      return "in_drum";
    case Place::concave:
      return "through_concave";
    case Place::outlet:
      return "straw_outlet";
    case Place::inlet:
      return "inlet";
  }
  return "?";
}

DeviceGeometry device_geometry(const ThreshingSpec& s) {
  const std::string src = "threshing";
  DeviceGeometry g;
  g.tip_radius = 0.5 * s.tip_diameter;
  g.drum_radius = g.tip_radius - s.tooth_height;
  if (!(g.drum_radius > 0.0))
    throw InputError(
        fmt::format("threshing.drum.tooth_height_m ({:g} m) must be smaller than the tip radius ({:g} m)", s.tooth_height, g.tip_radius));
  g.concave_radius = g.tip_radius + s.concave_clearance;
  g.concave_outer = g.concave_radius + s.bar_depth;
  g.cover_radius = g.tip_radius + s.cover_clearance;
  g.concave_from = s.concave_start_deg * deg;
  g.concave_to = (s.concave_start_deg + s.concave_wrap_deg) * deg;
  g.length = s.length;
  g.bins = s.bins;
  g.omega = s.speed_rpm * 2.0 * pi / 60.0;
  g.frame.col(0) = Vec3::UnitX();
  g.frame.col(1) = Vec3::UnitZ();
  g.frame.col(2) = -Vec3::UnitY();
  g.base = Vec3(0.0, s.length, 0.0);
  // The chute is level with the grate's front end, which must lie in the front lower quadrant.
  if (!(s.concave_start_deg > 180.0 && s.concave_start_deg < 270.0))
    throw InputError(fmt::format("threshing.concave.start_deg: {:g} must lie in (180, 270) (front lower quadrant; the crop enters above it)",
                                 s.concave_start_deg));
  if (!(s.concave_start_deg + s.concave_wrap_deg < 360.0 + s.cover_start_deg))
    throw InputError("threshing.concave.wrap_deg: the grate would run into the cover (start_deg + wrap_deg must stay below 360 + cover.start_deg)");
  if (!(s.cover_end_deg <= s.concave_start_deg && s.cover_end_deg > s.cover_start_deg))
    throw InputError("threshing.cover: end_deg must exceed start_deg and not pass the grate's start (concave.start_deg)");
  g.chute_z = g.concave_radius * std::sin(g.concave_from);
  g.chute_front_x = g.concave_radius * std::cos(g.concave_from) - 0.005;
  g.floor_z = -g.concave_outer - s.receiver_depth;
  g.housing_min_x = g.chute_front_x - s.chute_length - 0.05;
  g.housing_max_x = g.cover_radius + 0.8;
  g.housing_max_z = g.cover_radius + 0.4;
  geometry::ConcaveGrateSpec c;
  c.inner_radius = g.concave_radius;
  c.length = s.length;
  c.angle_from = g.concave_from;
  c.angle_to = g.concave_to;
  c.bar_width = s.bar_width;
  c.bar_depth = s.bar_depth;
  c.bar_gap = s.bar_gap;
  c.wire_thickness = s.wire_thickness;
  c.wire_pitch = s.wire_pitch;
  g.grate = geometry::concave_grate_layout(c);
  return g;
}

Location classify(const DeviceGeometry& g, const Vec3& x) {
  Location loc;
  const double r = std::hypot(x.x(), x.z());
  if (r <= g.concave_outer) return loc;
  // Below the grate: between the x of its two ends (outer surface) and under its lower end.
  const double x0 = g.concave_outer * std::cos(g.concave_from), x1 = g.concave_outer * std::cos(g.concave_to);
  const double z_top = std::max(g.concave_outer * std::sin(g.concave_from), g.concave_outer * std::sin(g.concave_to));
  if (x.x() >= std::min(x0, x1) && x.x() <= std::max(x0, x1) && x.z() < z_top) {
    loc.place = Place::concave;
    loc.bin = std::clamp(static_cast<int>(std::floor(x.y() / g.length * g.bins)), 0, g.bins - 1);
    return loc;
  }
  loc.place = x.x() > 0.0 ? Place::outlet : Place::inlet;
  return loc;
}

namespace {

// Drum: tube with plate teeth, turning about -y so that its bottom moves to +x.
void add_drum(SimulationSpec& s, const ThreshingSpec& t, const DeviceGeometry& g) {
  {
    WallSpec w;
    w.name = "drum";
    w.type = "mesh";
    w.material = t.material;
    w.generated = true;
    if (!t.drum_stl.empty()) {
      w.mesh.stl = t.drum_stl;
      w.mesh.stl_scale = t.stl_scale;
    } else {
      w.mesh.primitive = "drum";
      w.mesh.base = g.base;
      w.mesh.axis = -Vec3::UnitY();
      w.mesh.radius = g.drum_radius;
      w.mesh.length = t.length;
      w.mesh.segments = t.drum_segments;
      w.mesh.tooth_columns = t.tooth_columns;
      w.mesh.teeth_per_column = t.teeth_per_column;
      w.mesh.tooth_axial_spacing = t.tooth_axial_spacing;
      w.mesh.tooth_height = t.tooth_height;
      w.mesh.tooth_width = t.tooth_width;
      w.mesh.tooth_thickness = t.tooth_thickness;
      w.mesh.tooth_column_stagger = t.tooth_column_stagger;
    }
    MotionSpec m;
    m.kind = MotionSpec::Kind::rotation;
    m.point = Vec3::Zero();
    m.axis = -Vec3::UnitY();
    m.angular_velocity = g.omega;
    w.mesh.motion.push_back(m);
    s.walls.push_back(w);
  }
}

// The fixed parts: concave grate, upper cover, feed chute, bin dividers, housing.
void add_fixed_parts(SimulationSpec& s, const ThreshingSpec& t, const DeviceGeometry& g) {
  auto add_mesh = [&](const std::string& name, std::shared_ptr<const geometry::TriangleMesh> mesh, const std::string& stl) {
    WallSpec w;
    w.name = name;
    w.type = "mesh";
    w.material = t.material;
    w.generated = true;
    if (!stl.empty()) {
      w.mesh.stl = stl;
      w.mesh.stl_scale = t.stl_scale;
    } else {
      w.mesh.generated_mesh = std::move(mesh);
    }
    s.walls.push_back(w);
  };
  {
    geometry::ConcaveGrateSpec c;
    c.base = g.base;
    c.frame = g.frame;
    c.inner_radius = g.concave_radius;
    c.length = t.length;
    c.angle_from = g.concave_from;
    c.angle_to = g.concave_to;
    c.bar_width = t.bar_width;
    c.bar_depth = t.bar_depth;
    c.bar_gap = t.bar_gap;
    c.wire_thickness = t.wire_thickness;
    c.wire_pitch = t.wire_pitch;
    add_mesh("concave", t.concave_stl.empty() ? std::make_shared<geometry::TriangleMesh>(geometry::make_concave_grate(c)) : nullptr, t.concave_stl);
  }
  {
    geometry::ArcShellSpec c;
    c.base = g.base;
    c.frame = g.frame;
    c.radius = g.cover_radius;
    c.length = t.length;
    c.angle_from = t.cover_start_deg * deg;
    c.angle_to = t.cover_end_deg * deg;
    c.segments = 48;
    add_mesh("cover", t.cover_stl.empty() ? std::make_shared<geometry::TriangleMesh>(geometry::make_arc_shell(c)) : nullptr, t.cover_stl);
  }
  {
    geometry::PlateSpec p;
    p.centre = Vec3(g.chute_front_x - 0.5 * t.chute_length, 0.5 * t.length, g.chute_z);
    p.normal = Vec3::UnitZ();
    p.length_direction = Vec3::UnitX();
    p.length = t.chute_length;
    p.width = t.length;
    p.name = "chute";
    add_mesh("chute", std::make_shared<geometry::TriangleMesh>(geometry::make_plate(p)), "");
  }
  // Bin dividers of the receiving box (vertical plates across the axis).
  {
    const double half = g.concave_outer * std::max(std::abs(std::cos(g.concave_from)), std::abs(std::cos(g.concave_to)));
    const double top = -g.concave_outer - 0.02;
    for (int k = 1; k < t.bins; ++k) {
      geometry::PlateSpec p;
      p.centre = Vec3(0.0, t.length * k / t.bins, 0.5 * (top + g.floor_z));
      p.normal = Vec3::UnitY();
      p.length_direction = Vec3::UnitX();
      p.length = 2.0 * half;
      p.width = top - g.floor_z;
      p.name = fmt::format("bin_divider_{}", k);
      add_mesh(p.name, std::make_shared<geometry::TriangleMesh>(geometry::make_plate(p)), "");
    }
  }
  // Housing: side plates at the drum's ends, floor, front, rear and top.
  {
    WallSpec w;
    w.name = "housing";
    w.type = "box";
    w.material = t.material;
    w.generated = true;
    w.lower = Vec3(g.housing_min_x, 0.0, g.floor_z);
    w.upper = Vec3(g.housing_max_x, t.length, g.housing_max_z);
    w.box_mode = "container";
    s.walls.push_back(w);
  }
}

// Feed: plants on the chute, ear first towards the drum at feed_speed, spaced in time by
// plant mass / feed rate.
void add_feed(SimulationSpec& s, const ThreshingSpec& t, const DeviceGeometry& g, const InsertTemplate& feed, const std::string& source) {
  double half_length = 0.0, across = 0.0;
  for (const auto& sp : feed.spheres) {
    half_length = std::max(half_length, std::abs(sp.position.z()) + sp.radius);
    across = std::max(across, std::hypot(sp.position.x(), sp.position.y()) + sp.radius);
  }
  FactorySpec f;
  f.name = "feed";
  f.generated = true;
  f.part = "plant";
  f.resolved = feed;
  f.count = t.plants;
  f.start = t.feed_start;
  f.end = t.feed_start + static_cast<double>(t.plants) * feed.mass / t.feed_rate;
  const double x_hi = g.chute_front_x - 0.01 - half_length;
  f.lower = Vec3(x_hi - 0.06, across + 0.01, g.chute_z + across + 0.003);
  f.upper = Vec3(x_hi, t.length - across - 0.01, std::min(g.chute_z + across + 0.04, -across - 0.005));
  need(f.upper.z() >= f.lower.z(), source, "concave.start_deg", fmt::format("the inlet is too narrow for the plants ({:.3g} m across)", 2 * across));
  need(f.upper.y() >= f.lower.y(), source, "drum.length_m", "the drum is shorter than a plant is wide");
  f.velocity = Vec3(t.feed_speed, 0.0, 0.0);
  f.orientation = t.orientation;
  f.direction = Vec3::UnitX();
  f.cone_angle_deg = t.cone_angle_deg;
  f.spin = true;
  f.seed = 0;
  f.attempts = 500;
  s.factories.push_back(std::move(f));
}

}  // namespace

void expand_threshing(SimulationSpec& s, const ThreshingSpec& t, const InsertTemplate& feed, const std::string& source) {
  const DeviceGeometry g = device_geometry(t);
  add_drum(s, t, g);
  add_fixed_parts(s, t, g);
  add_feed(s, t, g, feed, source);
}

void regenerate_threshing(SimulationSpec& s, const ThreshingSpec& t, const std::string& source) {
  const auto feed = std::find_if(s.factories.begin(), s.factories.end(), [](const FactorySpec& f) { return f.generated && f.name == "feed"; });
  if (!t.enabled || feed == s.factories.end()) throw InputError(fmt::format("{}: the scenario has no threshing block", source));
  const InsertTemplate plant = feed->resolved;
  std::erase_if(s.walls, [](const WallSpec& w) { return w.generated; });
  std::erase_if(s.factories, [](const FactorySpec& f) { return f.generated; });
  expand_threshing(s, t, plant, source);
}

}  // namespace flail::thresh
