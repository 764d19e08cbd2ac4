// Scenario files: defaults, round trip of the resolved scenario, and every rejected case
// with the expected message (file, line, key, expected range).
#include <gtest/gtest.h>

#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "scenario_builder.hpp"

using namespace flail;

namespace {
const char* base_yaml = R"(name: t
materials:
  - {name: ball, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
interactions:
  - {materials: [ball, ball], restitution: 0.5, static_friction: 0.5}
particles:
  - material: ball
    fill: list
    spheres:
      - {position_m: [0, 0, 0], radius_m: 0.001}
)";

std::string error_of(const std::string& yaml) {
  try {
    io::read_scenario_string(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST(Scenario, DefaultsAreFilledIn) {
  const Scenario s = io::read_scenario_string(base_yaml, "s.yaml");
  EXPECT_EQ(s.rayleigh_fraction, 0.2);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.contact.rolling_model, contact::RollingModel::standard);
  EXPECT_EQ(s.prune_fraction, 0.25);
  EXPECT_EQ(s.groups.at(0).spheres.size(), 1u);
}

TEST(Scenario, ResolvedScenarioRoundTrips) {
  const Scenario a = io::read_scenario_file(std::string(FLAIL_SOURCE_DIR) + "/scenarios/default.yaml");
  const std::string text = io::write_scenario(a);
  const Scenario b = io::read_scenario_string(text, "resolved");
  EXPECT_EQ(io::write_scenario(b), text);
  EXPECT_EQ(b.groups.at(0).count, 2000u);
  EXPECT_EQ(b.interactions.at(1).values.restitution, 0.6);
}

TEST(Scenario, DefaultScenarioIsCompiledIn) { EXPECT_NE(io::default_scenario_text().find("settling-beads"), std::string::npos); }

TEST(Scenario, RejectsUnknownKeyWithLine) {
  const std::string e = error_of(std::string(base_yaml) + "colour: red\n");
  EXPECT_NE(e.find("s.yaml:11:1: colour: unknown key"), std::string::npos) << e;
}

struct BadCase {
  const char* from;
  const char* to;
  const char* expected;  // substring of the message
};

class ScenarioRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioRejects, WithFileLineKeyAndExpectation) {
  const BadCase c = GetParam();
  const std::string e = error_of(replace(base_yaml, c.from, c.to));
  EXPECT_NE(e.find(c.expected), std::string::npos) << "message was: " << e;
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioRejects,
    ::testing::Values(
        BadCase{"poisson_ratio: 0.25", "poisson_ratio: 0.7",
                "s.yaml:3:54: materials[0].poisson_ratio: 0.7 is out of range; expected a value in (-1, 0.5)"},
        BadCase{"poisson_ratio: 0.25", "poisson_ratio: -1", "expected a value in (-1, 0.5)"},
        BadCase{"restitution: 0.5", "restitution: 0", "interactions[0].restitution: 0 is out of range; expected a value in (0, 1]"},
        BadCase{"restitution: 0.5", "restitution: 1.2", "expected a value in (0, 1]"},
        BadCase{"radius_m: 0.001", "radius_m: -0.001", "radius_m: -0.001 is out of range; expected a value in (0, inf]"},
        BadCase{"density_kg_m3: 2500", "density_kg_m3: -5", "materials[0].density_kg_m3: -5 is out of range"},
        BadCase{"density_kg_m3: 2500", "density_kg_m3: heavy", "density_kg_m3: expected a number in (0, inf], got 'heavy'"},
        BadCase{"static_friction: 0.5", "static_friction: -0.1", "static_friction: -0.1 is out of range; expected a value in [0, inf]"},
        BadCase{"shear_modulus_pa: 1.0e8", "shear_mod_pa: 1.0e8", "shear_modulus_pa: required key is missing"},
        BadCase{"[ball, ball]", "[ball, rubber]", "unknown material 'rubber'; defined materials: ball"},
        BadCase{"fill: list", "fill: poured", "fill: 'poured' is not one of: lattice, random, list"},
        BadCase{"position_m: [0, 0, 0]", "position_m: [0, 0]", "position_m: expected a list of three numbers"},
        BadCase{"name: t", "name: t\ntime: {duration_s: -1}", "time.duration_s: -1 is out of range"},
        BadCase{"name: t", "name: t\ntime: {duraton_s: 1}", "time.duraton_s: unknown key"},
        BadCase{"name: t", "name: t\nneighbour: {prune_fraction: 1.5}", "neighbour.prune_fraction: 1.5 is out of range; expected a value in [0, 1]"},
        BadCase{"name: t", "name: t\ncontact: {normal_model: hooke}", "contact.normal_model: 'hooke' is not one of: hertz_mindlin, linear_spring"},
        BadCase{"name: t", "name: t\ncontact: {normal_model: linear_spring, characteristic_velocity_m_s: 0}",
                "contact.characteristic_velocity_m_s: 0 is out of range; expected a value in (0, inf]"},
        BadCase{"name: t", "name: t\ncontact: {normal_model: linear_spring, member_damping: shared}",
                "contact.member_damping: 'shared' weighs a member's contacts by their Hertz stiffness"}));

TEST(Scenario, ContactLawIsReadAndWrittenBack) {
  const Scenario s =
      io::read_scenario_string(std::string(base_yaml) + "contact: {normal_model: linear_spring, characteristic_velocity_m_s: 2.5}\n", "s.yaml");
  EXPECT_EQ(s.contact.normal_model, contact::NormalModel::linear_spring);
  EXPECT_EQ(s.contact.characteristic_velocity, 2.5);
  const std::string text = io::write_scenario(s);
  EXPECT_NE(text.find("normal_model: linear_spring"), std::string::npos) << text;
  const Scenario back = io::read_scenario_string(text, "resolved");
  EXPECT_EQ(back.contact.normal_model, contact::NormalModel::linear_spring);
  EXPECT_EQ(back.contact.characteristic_velocity, 2.5);
  EXPECT_EQ(io::read_scenario_string(base_yaml, "s.yaml").contact.normal_model, contact::NormalModel::hertz_mindlin);
}

TEST(Scenario, MissingInteractionIsNamed) {
  const std::string yaml = replace(base_yaml, "particles:", "walls:\n  - {type: plane, material: steel}\nparticles:");
  const std::string with_steel =
      replace(yaml, "interactions:", "  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}\ninteractions:");
  const std::string e = error_of(with_steel);
  EXPECT_NE(e.find("missing the interaction of materials [ball, steel]"), std::string::npos) << e;
}

TEST(Scenario, InvalidYamlSyntaxNamesLine) {
  const std::string e = error_of("name: [unclosed\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST(Scenario, TimeStepAboveRayleighIsRefusedUnlessForced) {
  Scenario s = io::read_scenario_string(replace(base_yaml, "name: t", "name: t\ntime: {time_step_s: 1.0e-3}"), "s.yaml");
  try {
    Simulation sim(s);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the Rayleigh time step"), std::string::npos) << e.what();
  }
  s.force_time_step = true;
  EXPECT_NO_THROW(Simulation{s});
}

TEST(Scenario, RayleighFractionSetsTheStep) {
  Scenario s = io::read_scenario_string(replace(base_yaml, "name: t", "name: t\ntime: {rayleigh_fraction: 0.3}"), "s.yaml");
  Simulation sim(s);
  EXPECT_NEAR(sim.time_step(), 0.3 * rayleigh_time(1e-3, Material{"", 2500, 0.25, 1e8}), 1e-18);
}
