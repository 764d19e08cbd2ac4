// Scenario keys declared once (io/key_table.hpp, io/scenario_keys.cpp): a table reads a block
// with the struct's own defaults and its ranges, writes it back in its order, and the key
// tables of README.md and docs/threshing.md give each key's default as the struct has it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <algorithm>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/io/scenario_keys.hpp"
#include "doc_tables.hpp"

namespace {

using flail::io::Key;
using flail::io::KeyTable;
using flail::io::Range;

struct Toy {
  double length = 0.25;
  int teeth = 6;
  std::uint64_t plants = 100;
  bool stop = false;
  std::string orientation = "aligned";
};

const KeyTable<Toy>& toy_keys() {
  static const KeyTable<Toy> keys = {
      {.name = "length_m", .member = &Toy::length, .range = Range::positive()},
      {.name = "teeth", .member = &Toy::teeth, .integers = {0, 10}},
      {.name = "plants", .member = &Toy::plants, .integers = {1, 1000}},
      {.name = "stop", .member = &Toy::stop},
      {.name = "orientation", .member = &Toy::orientation, .choices = {"aligned", "cone"}},
  };
  return keys;
}

// The table's struct read from `block:` of `text`, every key of it read by the table.
template <class S>
S read_block(const std::string& text, const char* file, const KeyTable<S>& keys) {
  const auto root = flail::io::load_yaml_string(text, file);
  const auto block = root.map("block");
  S s;
  flail::io::read_keys(block, keys, s);
  block.reject_unknown_keys();
  return s;
}

// The reader's message, or "(no error)".
template <class Read>
std::string message_of(Read read) {
  try {
    read();
  } catch (const flail::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Toy read_toy(const std::string& text) { return read_block(text, "toy.yaml", toy_keys()); }

// Two groups of alternatives: a rate in r/min or rad/s (one of them required) and a size given
// absolutely or as a scale (at most one, neither keeps the default).
struct Rates {
  double rate = 0.0;
  double size = 0.001;
  double scale = 1.0;
  std::uint64_t count = 0;
};

const KeyTable<Rates>& rate_keys() {
  using flail::io::Scale;
  static const KeyTable<Rates> keys = {
      {.name = "speed_rpm", .member = &Rates::rate, .range = Range::open(-1e6, 1e6), .scale = Scale::rpm, .required = true, .one_of = 1},
      {.name = "rate_rad_s", .member = &Rates::rate, .range = Range::open(-1e6, 1e6), .required = true, .one_of = 1},
      {.name = "size_m", .member = &Rates::size, .range = Range::positive(), .one_of = 2},
      {.name = "size_scale", .member = &Rates::scale, .range = Range::positive(), .one_of = 2},
      {.name = "count", .member = &Rates::count, .integers = {1, 10}, .required = true},
  };
  return keys;
}

Rates read_rates(const std::string& text) { return read_block(text, "rates.yaml", rate_keys()); }
std::string rates_error(const std::string& text) {
  return message_of([&] { read_rates(text); });
}
std::string error_of(const std::string& text) {
  return message_of([&] { read_toy(text); });
}
}  // namespace

using namespace doc_tables;

TEST(KeyTable, AMissingKeyKeepsTheStructsDefaultAndAGivenOneIsRead) {
  const Toy d = read_toy("block: {}\n");
  EXPECT_EQ(d.length, 0.25);
  EXPECT_EQ(d.teeth, 6);
  EXPECT_EQ(d.plants, 100u);
  EXPECT_FALSE(d.stop);
  EXPECT_EQ(d.orientation, "aligned");
  const Toy t = read_toy("block: {length_m: 0.5, teeth: 3, plants: 7, stop: true, orientation: cone}\n");
  EXPECT_EQ(t.length, 0.5);
  EXPECT_EQ(t.teeth, 3);
  EXPECT_EQ(t.plants, 7u);
  EXPECT_TRUE(t.stop);
  EXPECT_EQ(t.orientation, "cone");
}

TEST(KeyTable, EachRowKeepsItsRangeAndTheErrorNamesFileLineAndKey) {
  std::string m = error_of("block:\n  length_m: -1\n");
  EXPECT_NE(m.find("toy.yaml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("block.length_m"), std::string::npos) << m;
  m = error_of("block: {teeth: 11}\n");
  EXPECT_NE(m.find("block.teeth"), std::string::npos) << m;
  m = error_of("block: {plants: 0}\n");
  EXPECT_NE(m.find("block.plants"), std::string::npos) << m;
  m = error_of("block: {stop: maybe}\n");
  EXPECT_NE(m.find("block.stop"), std::string::npos) << m;
  m = error_of("block: {orientation: sideways}\n");
  EXPECT_NE(m.find("block.orientation"), std::string::npos) << m;
  EXPECT_NE(m.find("cone"), std::string::npos) << m;  // the accepted values
  m = error_of("block: {lenght_m: 1}\n");  // a key no row reads
  EXPECT_NE(m.find("lenght_m"), std::string::npos) << m;
}

// Rows with the same `one_of` are alternatives: the one given is read in its unit, two given
// or none of a required group are refused naming both keys; the other group may be left out
// (its defaults stay); a required integer must be given.
TEST(KeyTable, AlternativesAreReadOneAtATimeAndTwoOrNoneAreRefusedByName) {
  Rates r = read_rates("block: {speed_rpm: 60, count: 2}\n");
  EXPECT_EQ(r.rate, 60.0 * 2.0 * flail::pi / 60.0);
  EXPECT_EQ(r.size, 0.001);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.count, 2u);
  r = read_rates("block: {rate_rad_s: 3.5, size_scale: 1.2, count: 1}\n");
  EXPECT_EQ(r.rate, 3.5);
  EXPECT_EQ(r.scale, 1.2);
  EXPECT_EQ(r.size, 0.001);
  std::string m = rates_error("block:\n  speed_rpm: 60\n  rate_rad_s: 6.28\n  count: 1\n");
  EXPECT_NE(m.find("rates.yaml:3:"), std::string::npos) << m;  // at the second of the two
  EXPECT_NE(m.find("block.rate_rad_s: give exactly one of speed_rpm and rate_rad_s, not both"), std::string::npos) << m;
  m = rates_error("block: {count: 1}\n");
  EXPECT_NE(m.find("block.speed_rpm: required key is missing; give exactly one of speed_rpm and rate_rad_s"), std::string::npos) << m;
  m = rates_error("block: {speed_rpm: 60, size_m: 0.002, size_scale: 2, count: 1}\n");
  EXPECT_NE(m.find("block.size_scale: give one of size_m and size_scale, not both"), std::string::npos) << m;
  m = rates_error("block: {speed_rpm: 60}\n");
  EXPECT_NE(m.find("block.count: required key is missing; expected an integer in [1, 10]"), std::string::npos) << m;
  // Listed with the other key named: required (or the other), and "not with" it.
  std::vector<flail::io::KeyInfo> rows;
  flail::io::describe_keys(rows, "block", rate_keys(), Rates{});
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].default_value, "required (or rate_rad_s)");
  EXPECT_EQ(rows[0].accepts, "(-1e+06, 1e+06); not with rate_rad_s");
  EXPECT_EQ(rows[2].default_value, "0.001");
  EXPECT_EQ(rows[3].accepts, "(0, inf]; not with size_m");
  EXPECT_EQ(rows[4].default_value, "required");
}

TEST(KeyTable, TheWriterEmitsEveryRowInTheTablesOrder) {
  Toy t;
  t.length = 0.5;
  t.orientation = "cone";
  YAML::Emitter e;
  e << YAML::BeginMap;
  flail::io::emit_keys(e, toy_keys(), t);
  e << YAML::EndMap;
  EXPECT_EQ(std::string(e.c_str()), "length_m: 0.5\nteeth: 6\nplants: 100\nstop: false\norientation: cone");
  // What it writes reads back the same.
  const Toy back = read_toy("block:\n  " + std::regex_replace(std::string(e.c_str()), std::regex("\n"), "\n  ") + "\n");
  EXPECT_EQ(back.length, 0.5);
  EXPECT_EQ(back.orientation, "cone");
  EXPECT_EQ(back.plants, 100u);
}

TEST(ScenarioKeys, EveryKeyIsListedOnceWithTheStructsDefault) {
  const auto keys = flail::io::scenario_keys();
  std::map<std::string, std::string> seen;
  for (const auto& k : keys) EXPECT_TRUE(seen.emplace(k.path, k.default_value).second) << k.path << " listed twice";
  EXPECT_EQ(seen.at("time.duration_s"), "0.1");
  EXPECT_EQ(seen.at("threshing.drum.tip_diameter_m"), "0.576");
  EXPECT_EQ(seen.at("threshing.feed.plants"), "100");
  EXPECT_EQ(seen.at("threshing.stop_when_clear"), "false");
  EXPECT_EQ(seen.at("threshing.feed.orientation"), "aligned");
  EXPECT_EQ(seen.at("bonds.time_step_fraction"), "0.2");
  EXPECT_EQ(seen.at("materials[].name"), "required");
  EXPECT_EQ(seen.at("interactions[].rolling_friction"), "0");
  EXPECT_GE(keys.size(), 64u);
}

// A scenario without the blocks takes every table default (the reader has no default of its own).
TEST(ScenarioKeys, AScenarioWithoutTheBlocksTakesTheStructsDefaults) {
  const std::string text = "threshing: {feed: {plant: {fidelity: coarse}}}\n";  // the plant brings its materials
  const flail::Scenario s = flail::io::read_scenario_string(text, "defaults.yaml");
  const flail::SimulationSpec sim;
  const flail::ThreshingSpec dev;
  EXPECT_EQ(s.duration, sim.duration);
  EXPECT_EQ(s.rayleigh_fraction, sim.rayleigh_fraction);
  EXPECT_EQ(s.prune_fraction, sim.prune_fraction);
  EXPECT_EQ(s.checkpoint_every, sim.checkpoint_every);
  EXPECT_EQ(s.max_overlap_fraction, sim.max_overlap_fraction);
  EXPECT_EQ(s.threshing.tooth_columns, dev.tooth_columns);
  EXPECT_EQ(s.threshing.drum_segments, dev.drum_segments);
  EXPECT_EQ(s.threshing.bins, dev.bins);
  EXPECT_EQ(s.threshing.plants, dev.plants);
  EXPECT_EQ(s.threshing.feed_rate, dev.feed_rate);
  EXPECT_EQ(s.threshing.cone_angle_deg, dev.cone_angle_deg);
  EXPECT_EQ(s.threshing.material, dev.material);
}

TEST(ScenarioKeys, TheDocsKeyTablesGiveEveryDefaultAsTheCodeHasIt) {
  auto documented = documented_defaults(read_file(std::string(FLAIL_SOURCE_DIR) + "/README.md"), "");
  for (const auto& [k, v] : documented_defaults(read_file(std::string(FLAIL_SOURCE_DIR) + "/docs/threshing.md"), "threshing.")) documented[k] = v;
  ASSERT_GT(documented.size(), 40u);
  const std::string readme = read_file(std::string(FLAIL_SOURCE_DIR) + "/README.md");
  for (const auto& k : flail::io::scenario_keys()) {
    // A list entry's key (walls[type=box].mode): named in README.md's row of its list; its
    // default is in docs/scenario-keys.md, which a cli test checks is the tables' own listing.
    if (k.path.find('[') != std::string::npos) {
      EXPECT_NE(readme.find("`" + k.path.substr(k.path.rfind('.') + 1) + "`"), std::string::npos) << k.path << " is not named in README.md";
      continue;
    }
    const auto it = documented.find(k.path);
    ASSERT_NE(it, documented.end()) << k.path << " is in no key table of README.md or docs/threshing.md";
    if (k.path == "neighbour.skin_m") {  // 0 stands for the computed default
      EXPECT_EQ(k.default_value, "0");
      EXPECT_NE(it->second.find("largest radius"), std::string::npos) << it->second;
      continue;
    }
    EXPECT_TRUE(same_default(it->second, k.default_value)) << k.path << ": documented '" << it->second << "', the code's " << k.default_value;
  }
}

// Walls of every type and mesh shape, fills of every kind, size distributions and regions: read
// through their tables (the drum's own defaults, the normal distribution's computed bounds, a
// listed sphere taking its group's velocity), written back by the same tables, read again.
TEST(ScenarioKeys, EveryWallShapeAndFillRoundTripsThroughItsTable) {
  const std::string text = R"(name: shapes
materials:
  - {name: ball, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
interactions:
  - {materials: [ball, ball], restitution: 0.5, static_friction: 0.5}
contact: {rolling_model: type_c, rolling_damping_ratio: 0.4, member_damping: body}
walls:
  - {type: plane, material: ball, point_m: [0, 0, -1], normal: [0, 0, 2]}
  - {name: bin, type: box, material: ball, min_m: [-1, -1, -1], max_m: [1, 1, 1], mode: solid}
  - {type: mesh, material: ball, primitive: {shape: plate, length_m: 0.3, width_m: 0.2}, surface_velocity_m_s: [0.5, 0, 0]}
  - {type: mesh, material: ball, primitive: {shape: box, size_m: [0.1, 0.2, 0.3], inward: true}}
  - {type: mesh, material: ball, primitive: {shape: cylinder, radius_m: 0.1, length_m: 0.2, closed: true}}
  - {type: mesh, material: ball, primitive: {shape: cone, base_radius_m: 0.1, top_radius_m: 0.0, height_m: 0.2}}
  - {type: mesh, material: ball, primitive: {shape: drum, radius_m: 0.1, length_m: 0.4, tooth_columns: 2, teeth_per_column: 1}}
particles:
  - {material: ball, fill: lattice, radius: {distribution: normal, mean_m: 0.002, std_m: 0.0001},
     region: {type: cylinder, base_m: [0, 0, 0], radius_m: 0.02, height_m: 0.01}, jitter: 0.5, count: 10}
  - {name: poured, material: ball, fill: random, count: 5, radius: {distribution: uniform, min_m: 0.001, max_m: 0.0015},
     region: {type: box, min_m: [0.1, 0.1, 0.1], max_m: [0.12, 0.12, 0.12]}, contact_radius_scale: 1.2}
  - {material: ball, fill: list, velocity_m_s: [0, 0, -1],
     spheres: [{position_m: [0.5, 0.5, 0.5], radius_m: 0.001, body: 3}, {position_m: [0.5, 0.5, 0.503], radius_m: 0.001, velocity_m_s: [1, 0, 0]}]}
)";
  const flail::Scenario s = flail::io::read_scenario_string(text, "shapes.yaml");
  ASSERT_EQ(s.walls.size(), 7u);
  EXPECT_EQ(s.walls[0].name, "wall0");
  EXPECT_NEAR(s.walls[0].normal[2], 1.0, 1e-15);  // normalised
  EXPECT_EQ(s.walls[1].box_mode, "solid");
  EXPECT_EQ(s.walls[2].mesh.length_direction, flail::Vec3::UnitX());
  EXPECT_EQ(s.walls[2].mesh.surface_velocity[0], 0.5);
  EXPECT_TRUE(s.walls[3].mesh.inward);
  EXPECT_EQ(s.walls[4].mesh.segments, 32);
  EXPECT_EQ(s.walls[4].mesh.axis, flail::Vec3::UnitZ());
  EXPECT_EQ(s.walls[5].mesh.top_radius, 0.0);
  EXPECT_EQ(s.walls[6].mesh.segments, 96);  // a drum's own defaults
  EXPECT_EQ(s.walls[6].mesh.axis, flail::Vec3::UnitX());
  EXPECT_EQ(s.walls[6].mesh.tooth_columns, 2);
  EXPECT_EQ(s.walls[6].mesh.tooth_height, 0.05);
  ASSERT_EQ(s.groups.size(), 3u);
  EXPECT_EQ(s.groups[0].name, "group0");
  EXPECT_NEAR(s.groups[0].radius.min, 0.0017, 1e-15);  // mean - 3 std
  EXPECT_NEAR(s.groups[0].radius.max, 0.0023, 1e-15);
  EXPECT_EQ(s.groups[0].region.axis, "z");
  EXPECT_EQ(s.groups[0].jitter, 0.5);
  EXPECT_EQ(s.groups[1].count, 5u);
  EXPECT_EQ(s.groups[1].contact_radius_scale, 1.2);
  EXPECT_EQ(s.groups[2].spheres[0].velocity, flail::Vec3(0, 0, -1));  // the group's
  EXPECT_EQ(s.groups[2].spheres[1].velocity, flail::Vec3(1, 0, 0));
  EXPECT_EQ(s.groups[2].spheres[0].body, 3);
  EXPECT_EQ(s.contact.rolling_model, flail::contact::RollingModel::type_c);
  EXPECT_EQ(s.contact.member_damping, flail::MemberDamping::body);
  const std::string written = flail::io::write_scenario(s);
  for (const char* expected : {"member_damping: body", "mode: solid", "segments: 96", "teeth_per_column: 1", "std_m", "contact_radius_scale: 1.2",
                               "inward: true", "surface_velocity_m_s: [0.5, 0, 0]"})
    EXPECT_NE(written.find(expected), std::string::npos) << expected << " not in\n" << written;
  const flail::Scenario back = flail::io::read_scenario_string(written, "<resolved>");
  EXPECT_EQ(flail::io::write_scenario(back), written);
  EXPECT_EQ(back.walls[6].mesh.segments, 96);
  EXPECT_EQ(back.groups[0].radius.max, s.groups[0].radius.max);
}

// One material, its interaction and one listed sphere: the rest of a scenario for the tests below.
constexpr const char* one_sphere = R"(materials:
  - {name: ball, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
interactions:
  - {materials: [ball, ball], restitution: 0.5, static_friction: 0.5}
particles:
  - {material: ball, fill: list, spheres: [{position_m: [0, 0, 0], radius_m: 0.001}]}
)";

// A required key of a new table is refused with its file, line and path; a choice lists its values.
TEST(ScenarioKeys, TheNewTablesRefuseMissingAndWrongKeysByName) {
  const std::string head = one_sphere;
  auto error = [&](const std::string& tail) {
    try {
      flail::io::read_scenario_string(head + tail, "bad.yaml");
    } catch (const flail::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("walls:\n  - {type: box, material: ball, min_m: [0, 0, 0]}\n").find("bad.yaml:8:5: walls[0].max_m: required key is missing"),
            std::string::npos)
      << error("walls:\n  - {type: box, material: ball, min_m: [0, 0, 0]}\n");
  EXPECT_NE(error("walls:\n  - {type: box, material: ball, min_m: [0, 0, 0], max_m: [1, 1, 1], mode: open}\n")
                .find("walls[0].mode: 'open' is not one of: container, solid"),
            std::string::npos);
  EXPECT_NE(error("walls:\n  - {type: mesh, material: ball, primitive: {shape: drum, radius_m: 0.1, length_m: 0.2, segments: 2}}\n")
                .find("walls[0].primitive.segments: 2 is out of range"),
            std::string::npos)
      << error("walls:\n  - {type: mesh, material: ball, primitive: {shape: drum, radius_m: 0.1, length_m: 0.2, segments: 2}}\n");
  EXPECT_NE(error("contact: {member_damping: mass}\n").find("contact.member_damping: 'mass' is not one of: contact_point, body, shared"),
            std::string::npos);
}

// A wall's motions through their tables: r/min and deg/s converted to rad/s as the reader always
// did (x 2 pi / 60, x pi / 180, in that order), a lift's direction and speed made its velocity,
// the axis normalised; written as rotations and translations that read back the same; both
// rates of one rotation refused.
TEST(ScenarioKeys, MotionsReadTheirRatesInTheirUnitsAndWriteThemInRadiansPerSecond) {
  const std::string head = std::string(one_sphere) + R"(walls:
  - type: mesh
    material: ball
    primitive: {shape: plate, length_m: 0.3, width_m: 0.2}
)";
  const std::string motions = R"(    motion:
      - {type: rotation, axis_point_m: [0, 0, 1], axis: [0, 0, 2], speed_rpm: 600, stop_s: 0.5}
      - {type: tilt, edge_point_m: [0.1, 0, 0], edge_direction: [0, 1, 0], rate_deg_s: 3, start_s: 0.5}
      - {type: lift, speed_m_s: 0.01, direction: [0, 0, 2]}
      - {type: translation, velocity_m_s: [1, 2, 3]}
)";
  const flail::Scenario s = flail::io::read_scenario_string(head + motions, "motion.yaml");
  const auto& m = s.walls.at(0).mesh.motion;
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].angular_velocity, 600.0 * 2.0 * flail::pi / 60.0);
  EXPECT_EQ(m[0].axis, flail::Vec3::UnitZ());
  EXPECT_EQ(m[0].point, flail::Vec3(0, 0, 1));
  EXPECT_EQ(m[0].stop, 0.5);
  EXPECT_EQ(m[1].angular_velocity, 3.0 * flail::pi / 180.0);
  EXPECT_EQ(m[1].point, flail::Vec3(0.1, 0, 0));
  EXPECT_EQ(m[1].start, 0.5);
  EXPECT_TRUE(std::isinf(m[1].stop));
  EXPECT_EQ(m[2].kind, flail::MotionSpec::Kind::translation);
  EXPECT_EQ(m[2].velocity, flail::Vec3(0, 0, 0.01));
  EXPECT_EQ(m[3].velocity, flail::Vec3(1, 2, 3));
  const std::string written = flail::io::write_scenario(s);
  EXPECT_EQ(written.find("speed_rpm"), std::string::npos) << written;
  EXPECT_EQ(written.find("tilt"), std::string::npos) << written;
  const flail::Scenario back = flail::io::read_scenario_string(written, "<resolved>");
  EXPECT_EQ(back.walls.at(0).mesh.motion.at(1).angular_velocity, m[1].angular_velocity);
  EXPECT_EQ(flail::io::write_scenario(back), written);
  try {
    flail::io::read_scenario_string(head + "    motion: [{type: rotation, speed_rpm: 60, angular_velocity_rad_s: 6.28}]\n", "both.yaml");
    ADD_FAILURE() << "both rates were accepted";
  } catch (const flail::InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("walls[0].motion[0].angular_velocity_rad_s: give exactly one of speed_rpm and angular_velocity_rad_s, not both"),
        std::string::npos)
        << e.what();
  }
  try {
    flail::io::read_scenario_string(head + "    motion: [{type: rotation, axis: [0, 0, 1]}]\n", "none.yaml");
    ADD_FAILURE() << "a rotation without a rate was accepted";
  } catch (const flail::InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("walls[0].motion[0].speed_rpm: required key is missing; give exactly one of speed_rpm and angular_velocity_rad_s"),
        std::string::npos)
        << e.what();
  }
}

// The threshing block's tracked particles through their tables: a grain or a glume's half, the
// default label, the plant below the feed's plants; written and read back the same.
TEST(ScenarioKeys, TrackedParticlesAreReadAndWrittenByTheirTables) {
  const std::string head = "threshing:\n  feed: {plants: 4, plant: {fidelity: coarse}}\n";
  const std::string text = head + "  track: [{plant: 0, grain: 3}, {plant: 3, glume: 2, half: 1, label: mine}, {plant: 1, glume: 5}]\n";
  const flail::Scenario s = flail::io::read_scenario_string(text, "track.yaml");
  const auto& t = s.threshing.track;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].organ, "grain");
  EXPECT_EQ(t[0].spikelet, 3);
  EXPECT_EQ(t[0].half, -1);
  EXPECT_EQ(t[0].label, "grain 3 of plant 0");
  EXPECT_EQ(t[1].organ, "glume");
  EXPECT_EQ(t[1].plant, 3u);
  EXPECT_EQ(t[1].half, 1);
  EXPECT_EQ(t[1].label, "mine");
  EXPECT_EQ(t[2].half, 0);
  EXPECT_EQ(t[2].label, "glume 5 half 0 of plant 1");
  const std::string written = flail::io::write_scenario(s);
  const flail::Scenario back = flail::io::read_scenario_string(written, "<resolved>");
  EXPECT_EQ(flail::io::write_scenario(back), written);
  ASSERT_EQ(back.threshing.track.size(), 3u);
  EXPECT_EQ(back.threshing.track[2].label, t[2].label);
  EXPECT_EQ(back.threshing.track[0].half, -1);
  auto error = [&](const std::string& track) {
    try {
      flail::io::read_scenario_string(head + "  track: [" + track + "]\n", "track.yaml");
    } catch (const flail::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("{plant: 4, grain: 0}").find("threshing.track[0].plant: 4 is out of range; expected a whole number in [0, 3]"), std::string::npos)
      << error("{plant: 4, grain: 0}");
  EXPECT_NE(error("{plant: 0, grain: 0, glume: 1}").find("give exactly one of grain: N"), std::string::npos);
  EXPECT_NE(error("{plant: 0, glume: 1, half: 2}").find("threshing.track[0].half: 2 is out of range"), std::string::npos);
}
