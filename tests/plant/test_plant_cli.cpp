// `flail plant build|info` through the stand-alone driver: exit codes and files.
#include <gtest/gtest.h>

#include "plant_cli_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "flail/plant/template_io.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string* output = nullptr) { return flail::test::run_plant_cli(args, output); }

fs::path fresh(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

}  // namespace

TEST(PlantCli, BuildWritesTemplateVtkAndTable) {
  const fs::path dir = fresh("flail_plant_cli_build");
  std::string out;
  ASSERT_EQ(run("plant build --fidelity coarse --thousand-grain-mass-g 50 --out " + dir.string(), &out), 0) << out;
  EXPECT_NE(out.find("glume"), std::string::npos);
  EXPECT_NE(out.find("half_glume_half_glume"), std::string::npos);
  for (const char* f : {"plant.json", "plant.vtp", "organs.csv"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto t = flail::plant::read_template_file((dir / "plant.json").string());
  EXPECT_EQ(t.fidelity, "coarse");
  EXPECT_EQ(t.spheres.size(), 40u + 33u + 28u * (8u + 2u * 60u));
  EXPECT_NEAR(flail::plant::organ_mass(t, flail::plant::Organ::grain, 0), 50e-6, 1e-15);
  // A non-empty folder is refused without --overwrite (exit 2), replaced with it.
  EXPECT_EQ(run("plant build --fidelity coarse --out " + dir.string(), &out), 2);
  EXPECT_NE(out.find("not empty"), std::string::npos);
  EXPECT_EQ(run("plant build --fidelity coarse --quiet --overwrite --out " + dir.string()), 0);
  EXPECT_EQ(run("plant info " + (dir / "plant.json").string(), &out), 0);
  EXPECT_NE(out.find("coarse fidelity"), std::string::npos);
}

TEST(PlantCli, BadInputExitsWithTwoAndWritesNothing) {
  const fs::path dir = fresh("flail_plant_cli_bad");
  std::string out;
  EXPECT_EQ(run("plant build --fidelity ultra --out " + dir.string(), &out), 2);
  EXPECT_NE(out.find("unknown fidelity 'ultra'"), std::string::npos);
  EXPECT_EQ(run("plant build --thousand-grain-mass-g -3 --out " + dir.string(), &out), 2);
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_NE(run("plant build"), 0);  // --out is required (CLI11's own exit code)
  const fs::path broken = fresh("flail_plant_cli_broken.json");
  std::ofstream(broken) << "{\"format\": \"flail-plant-template\", \"format_version\": 9}";
  EXPECT_EQ(run("plant info " + broken.string(), &out), 2);
  EXPECT_NE(out.find("format_version"), std::string::npos);
}
