// `flail plant fill` through the stand-alone driver: files, the coverage report, exit codes.
#include <gtest/gtest.h>

#include "plant_cli_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "flail/geometry/primitives.hpp"
#include "flail/geometry/stl.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

namespace fs = std::filesystem;
using namespace flail;

namespace {

int run(const std::string& args, std::string* output = nullptr) { return flail::test::run_plant_cli(args, output); }

fs::path workspace() {
  const fs::path dir = fs::temp_directory_path() / ("flail_fill_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A 20 x 10 x 8 mm box and a 30 x 20 mm plate as STL files in mm.
void write_shapes(const fs::path& dir) {
  geometry::BoxSpec box;
  box.size = Vec3(20, 10, 8);
  geometry::write_stl(geometry::make_box(box), dir / "box.stl");
  geometry::PlateSpec plate;
  plate.length = 30;
  plate.width = 20;
  geometry::write_stl(geometry::make_plate(plate), dir / "plate.stl", geometry::StlFormat::ascii);
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(FillCli, SolidWritesSpheresVtkAndAScenarioGroup) {
  const fs::path dir = workspace();
  write_shapes(dir);
  std::string out;
  ASSERT_EQ(run("plant fill --stl " + (dir / "box.stl").string() + " --scale 0.001 --count 40 --rigid --material steel --out " +
                    (dir / "box_fill").string(),
                &out),
            0)
      << out;
  EXPECT_NE(out.find("40 spheres"), std::string::npos) << out;
  EXPECT_NE(out.find("volume coverage"), std::string::npos) << out;
  for (const char* f : {"spheres.csv", "spheres.vtp", "group.yaml"}) EXPECT_TRUE(fs::exists(dir / "box_fill" / f)) << f;
  const std::string csv = text_of(dir / "box_fill" / "spheres.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 41);
  EXPECT_NE(text_of(dir / "box_fill" / "spheres.vtp").find("NumberOfPoints=\"40\""), std::string::npos);
  // The group drops into a scenario as one rigid body of 40 spheres.
  const std::string yaml =
      "name: clump\nwalls:\n  - {type: plane, material: steel, point_m: [0, 0, -0.02]}\nmaterials:\n"
      "  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}\ninteractions:\n"
      "  - {materials: [steel, steel], restitution: 0.5, static_friction: 0.3, rolling_friction: 0.0}\nparticles:\n" +
      text_of(dir / "box_fill" / "group.yaml");
  const Scenario s = io::read_scenario_string(yaml, "clump.yaml");
  ASSERT_EQ(s.groups.size(), 1u);
  ASSERT_EQ(s.groups[0].spheres.size(), 40u);
  EXPECT_EQ(s.groups[0].spheres[7].body, 0);
  Simulation sim(s);
  sim.initialise();
  EXPECT_EQ(sim.rigid_bodies().size(), 1u);
  sim.run_steps(20);
  // Shell mode on an open plate with a wall.
  ASSERT_EQ(
      run("plant fill --stl " + (dir / "plate.stl").string() + " --scale 0.001 --shell --wall 0.002 --out " + (dir / "plate_fill").string(), &out), 0)
      << out;
  EXPECT_NE(out.find("surface coverage"), std::string::npos) << out;
  EXPECT_NE(out.find("closest pair"), std::string::npos) << out;
}

TEST(FillCli, BadInputExitsWithTwoNamingFileOrOption) {
  const fs::path dir = workspace();
  write_shapes(dir);
  const std::string out_dir = " --out " + (dir / "bad").string();
  std::string out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "missing.stl").string() + " --count 5" + out_dir, &out), 2);
  EXPECT_NE(out.find("missing.stl: no such file"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "plate.stl").string() + " --scale 0.001 --count 5" + out_dir, &out), 2);
  EXPECT_NE(out.find("plate.stl: the mesh is not closed"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "box.stl").string() + " --radius -1" + out_dir, &out), 2);
  EXPECT_NE(out.find("--radius: expected a number > 0"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "box.stl").string() + " --scale 0 --count 5" + out_dir, &out), 2);
  EXPECT_NE(out.find("--scale: expected a number > 0"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "plate.stl").string() + " --shell --wall -0.1" + out_dir, &out), 2);
  EXPECT_NE(out.find("--wall: expected a number > 0"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "box.stl").string() + out_dir, &out), 2);
  EXPECT_NE(out.find("give --count"), std::string::npos) << out;
  EXPECT_EQ(run("plant fill --stl " + (dir / "box.stl").string() + " --count 5 --method blob" + out_dir, &out), 2);
  EXPECT_NE(out.find("unknown fill method 'blob'"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "bad"));  // nothing written on bad input
}
