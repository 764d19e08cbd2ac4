// Plant template file: round trip and reader errors naming the file and the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "flail/core/error.hpp"
#include "flail/plant/template_io.hpp"

using namespace flail;
using namespace flail::plant;

namespace {

const PlantTemplate& coarse() {
  static const PlantTemplate t = [] {
    PlantParameters p;
    p.fidelity = Fidelity::coarse;
    return build_plant(p);
  }();
  return t;
}

std::string error_of(const std::string& text) {
  try {
    read_template_json(text, "plants/p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PlantTemplate, RoundTripIsIdentical) {
  const auto& t = coarse();
  const std::string text = write_template_json(t);
  const PlantTemplate back = read_template_json(text, "mem");
  ASSERT_EQ(back.spheres.size(), t.spheres.size());
  for (std::size_t i = 0; i < t.spheres.size(); ++i) {
    EXPECT_EQ(back.spheres[i].position, t.spheres[i].position);  // bitwise (17 significant digits)
    EXPECT_EQ(back.spheres[i].radius, t.spheres[i].radius);
    EXPECT_EQ(back.spheres[i].organ, t.spheres[i].organ);
    EXPECT_EQ(back.spheres[i].instance, t.spheres[i].instance);
    EXPECT_EQ(back.spheres[i].half, t.spheres[i].half);
    EXPECT_EQ(back.spheres[i].material, t.spheres[i].material);
  }
  ASSERT_EQ(back.bonds.size(), t.bonds.size());
  for (std::size_t i = 0; i < t.bonds.size(); ++i) {
    EXPECT_EQ(back.bonds[i].a, t.bonds[i].a);
    EXPECT_EQ(back.bonds[i].b, t.bonds[i].b);
    EXPECT_EQ(back.bonds[i].type, t.bonds[i].type);
  }
  for (std::size_t i = 0; i < t.organs.size(); ++i) EXPECT_EQ(back.organs[i].mass, t.organs[i].mass);
  EXPECT_EQ(write_template_json(back), text);
}

TEST(PlantTemplate, ReaderErrorsNameFileAndField) {
  const nlohmann::json good = nlohmann::json::parse(write_template_json(coarse()));
  auto with = [&](auto&& change) {
    nlohmann::json j = good;
    change(j);
    return error_of(j.dump());
  };
  EXPECT_EQ(error_of(good.dump()), "");
  EXPECT_NE(error_of("{ not json").find("plants/p.json: not valid JSON"), std::string::npos);
  // Found by fuzz_template (fuzz/corpus/template/number-overflow): a number beyond a double
  // escaped the reader as nlohmann's out_of_range (exit 1, "internal error").
  EXPECT_NE(error_of(R"({"format": 1e99999})").find("plants/p.json: not valid JSON"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["format_version"] = 9; }).find("plants/p.json: format_version:"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j.erase("bonds"); }).find("plants/p.json: bonds: missing"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["spheres"][7]["radius_m"] = -1.0; }).find("plants/p.json: spheres[7].radius_m: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["spheres"][3]["organ"] = "leaf"; }).find("spheres[3].organ: unknown organ 'leaf'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["spheres"][2]["id"] = 5; }).find("spheres[2].id: expected 2"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["spheres"][1]["material"] = "wood"; }).find("spheres[1].material: unknown material 'wood'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["bonds"][4]["type"] = "glue"; }).find("plants/p.json: bonds[4].type: unknown bond type 'glue'"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["bonds"][0]["ids"] = {0, 999999}; }).find("bonds[0].ids: sphere id out of range"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["bonds"][1] = j["bonds"][0]; }).find("bonds[1].ids: duplicate bond"), std::string::npos);
  EXPECT_NE(with([](auto& j) {
              j["bond_types"][2]["normal_stiffness_per_area_n_m3"] = 0.0;
            }).find("bond_types[2].normal_stiffness_per_area_n_m3: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(with([](auto& j) { j["materials"][0].erase("poisson_ratio"); }).find("materials[0].poisson_ratio: missing"), std::string::npos);
  EXPECT_NE(with([](auto& j) { j["spheres"][0]["half"] = 1; }).find("spheres[0].half:"), std::string::npos);
  EXPECT_THROW(read_template_file("/nonexistent/plant.json"), InputError);
}

TEST(PlantTemplate, VtpHasEverySphereAndBond) {
  const auto& t = coarse();
  const std::string vtp = plant_vtp(t);
  EXPECT_NE(vtp.find("NumberOfPoints=\"" + std::to_string(t.spheres.size()) + "\""), std::string::npos);
  EXPECT_NE(vtp.find("NumberOfLines=\"" + std::to_string(t.bonds.size()) + "\""), std::string::npos);
  EXPECT_NE(vtp.find("Name=\"organ\""), std::string::npos);
  EXPECT_NE(vtp.find("Name=\"bond_type\""), std::string::npos);
}
