// A campaign's settings, time and divergence keys declared once (calib/settings_keys.cpp): the
// struct's defaults, the ranges, and docs/calibration.md naming every key with its default.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>

#include "flail/calib/campaign.hpp"
#include "flail/calib/settings_keys.hpp"
#include "flail/core/error.hpp"
#include "doc_tables.hpp"

using namespace doc_tables;

namespace {

std::string key_name(const std::string& path) { return path.substr(path.rfind('.') + 1); }

// A bounce campaign of a glass sphere without its settings block (line 12 is the next).
const std::string bounce_campaign = R"(name: keys
rig: bounce
specimen: {kind: sphere, radius_mm: 2, material: glass}
materials:
  - {name: glass, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
interactions:
  - {materials: [glass, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}
factors:
  - {name: e, parameter: restitution, pairs: [[glass, steel]]}
design: {type: levels, levels: [0.4, 0.6]}
target: {value: 3}
)";

}  // namespace

TEST(CampaignKeys, TheDocsNameEveryKeyAndTheirTablesGiveTheCodesDefault) {
  const std::string doc = read_file(std::string(FLAIL_SOURCE_DIR) + "/docs/calibration.md");
  ASSERT_FALSE(doc.empty());
  const auto rows = documented_rows(doc, "");
  std::size_t tabled = 0;
  for (const auto& k : flail::calib::campaign_keys()) {
    const std::string name = key_name(k.path);
    // Named as `key`, `key: value`, {key, ...} or within a longer `block.key`.
    const std::regex named("(`|\\{|, |\\.)" + name + "(`|:|,|\\})");
    EXPECT_TRUE(std::regex_search(doc, named)) << k.path << " is not named in docs/calibration.md";
    std::vector<std::string> documented;
    for (const auto& [n, d] : rows)
      if (n == name) documented.push_back(d);
    if (documented.empty()) continue;
    ++tabled;
    // A threshing override that is off by default is documented as "the scenario's".
    const bool matches = std::any_of(documented.begin(), documented.end(), [&](const std::string& d) {
      return same_default(d, k.default_value) || (d == "the scenario's" && k.default_value == "0");
    });
    EXPECT_TRUE(matches) << k.path << ": the code's default " << k.default_value << ", documented " << documented.front();
  }
  EXPECT_GE(tabled, 15u);
}

TEST(CampaignKeys, ARowKeepsItsUnitAndRange) {
  const std::string base = bounce_campaign + "settings: {drop_height_mm: 50, release_tilt_deg: 30}\n";
  const flail::calib::Campaign c = flail::calib::read_campaign_string(base, "keys.yaml");
  EXPECT_DOUBLE_EQ(c.rig.bounce.drop_height, 0.05);  // mm in the file, m in the struct
  EXPECT_NEAR(c.rig.bounce.release_tilt, 30.0 * flail::pi / 180.0, 1e-15);  // degrees in the file, radians in the struct
  EXPECT_EQ(c.rig.specimen.radius, 2.0 * 1e-3);  // the specimen block's row: mm in the file, x 1e-3 as it always was
  EXPECT_EQ(c.rig.specimen.material, "glass");
  EXPECT_EQ(c.rig.specimen.count_x, 3);  // the struct's default
  std::string wrong_kind = base;
  wrong_kind.replace(wrong_kind.find("kind: sphere"), 12, "kind: cube");
  try {
    flail::calib::read_campaign_string(wrong_kind, "keys.yaml");
    FAIL() << "an unknown specimen kind was accepted";
  } catch (const flail::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("keys.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("specimen.kind: 'cube' is not one of: glume_with_grain"), std::string::npos) << e.what();
  }
  std::string bad = base;
  bad.replace(bad.find("release_tilt_deg: 30"), 20, "release_tilt_deg: 95");
  try {
    flail::calib::read_campaign_string(bad, "keys.yaml");
    FAIL() << "a tilt above 90 degrees was accepted";
  } catch (const flail::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("keys.yaml:12:"), std::string::npos) << m;
    EXPECT_NE(m.find("settings.release_tilt_deg"), std::string::npos) << m;
    EXPECT_NE(m.find("[0, 90]"), std::string::npos) << m;
  }
}

TEST(CampaignKeys, TheOlderRandomOrientationKeyIsARowThatStandsForOrientation) {
  const std::string& base = bounce_campaign;
  auto read = [&](const std::string& settings) { return flail::calib::read_campaign_string(base + settings, "keys.yaml").rig.bounce.orientation; };
  EXPECT_EQ(read(""), "random");  // the struct's default
  EXPECT_EQ(read("settings: {random_orientation: false}\n"), "aligned");
  EXPECT_EQ(read("settings: {random_orientation: true}\n"), "random");
  EXPECT_EQ(read("settings: {orientation: flat}\n"), "flat");
  try {
    read("settings: {orientation: flat, random_orientation: true}\n");
    FAIL() << "both orientation keys were accepted";
  } catch (const flail::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("keys.yaml:12:"), std::string::npos) << m;
    EXPECT_NE(m.find("settings.random_orientation: give one of orientation and random_orientation, not both"), std::string::npos) << m;
  }
  try {
    read("settings: {random_orientation: maybe}\n");
    FAIL() << "a random_orientation that is not true or false was accepted";
  } catch (const flail::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected true or false"), std::string::npos) << e.what();
  }
  // Listed with the default it stands for and the key it excludes; the threshing rig's drum
  // speed with its default in words.
  bool listed_orientation = false, listed_speed = false;
  for (const auto& k : flail::calib::campaign_keys()) {
    if (k.path == "campaign (bounce): settings.random_orientation") {
      listed_orientation = true;
      EXPECT_EQ(k.default_value, "true");
      EXPECT_EQ(k.accepts, "true or false; not with orientation");
    }
    if (k.path == "campaign (threshing): settings.drum_speed_rpm") {
      listed_speed = true;
      EXPECT_EQ(k.default_value, "the scenario's");
    }
  }
  EXPECT_TRUE(listed_orientation);
  EXPECT_TRUE(listed_speed);
}
