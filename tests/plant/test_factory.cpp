// Factories (docs/factory.md): due times, non-overlapping placement, failures counted,
// velocities at insertion, bitwise determinism on 1 and 2 threads, checkpoint/restart, and
// the scenario keys.
#include <gtest/gtest.h>

#include <omp.h>

#include <sstream>

#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "flail/plant/plant.hpp"
#include "flail/plant/scenario_plant.hpp"
#include "flail/sim/factory.hpp"
#include "flail/sim/simulation.hpp"

using namespace flail;

namespace {

// model: 0 bonded grains and glumes, 1 rigid grains, 2 rigid grains and rigid half glumes.
const plant::PlantTemplate& coarse_plant(int model = 0) {
  static const plant::PlantTemplate bonded = [] {
    plant::PlantParameters p;
    p.fidelity = plant::Fidelity::coarse;
    return plant::build_plant(p);
  }();
  static const plant::PlantTemplate rigid_grains = [] {
    plant::PlantParameters p;
    p.fidelity = plant::Fidelity::coarse;
    p.grain_model = plant::GrainModel::rigid;
    return plant::build_plant(p);
  }();
  static const plant::PlantTemplate rigid_glumes = [] {
    plant::PlantParameters p;
    p.fidelity = plant::Fidelity::coarse;
    p.grain_model = plant::GrainModel::rigid;
    p.glume_model = plant::GlumeModel::rigid;
    return plant::build_plant(p);
  }();
  return model == 2 ? rigid_glumes : model == 1 ? rigid_grains : bonded;
}

// Glumes with grains poured into a box above a floor.
Scenario glume_rain(std::uint64_t count, double end, Vec3 lower, Vec3 upper, int model = 0) {
  Scenario s;
  s.name = "glume-rain";
  s.duration = 1.0;
  s.seed = 3;
  plant::add_plant_definitions(coarse_plant(model), s);
  WallSpec floor;
  floor.name = "floor";
  floor.type = "plane";
  floor.material = "steel";
  floor.point = Vec3(0, 0, -0.02);
  s.walls.push_back(floor);
  FactorySpec f;
  f.name = "rain";
  f.part = "glume_with_grain";
  f.count = count;
  f.start = 0.0;
  f.end = end;
  f.lower = lower;
  f.upper = upper;
  f.velocity = Vec3(0.5, 0, -1.0);
  f.orientation = "random";
  f.resolved = plant::make_insert_template(coarse_plant(model), f.part);
  s.factories.push_back(f);
  return s;
}

std::vector<double> positions_by_id(const Simulation& sim) {
  std::vector<double> out;
  for (ParticleId id = 0; id < sim.particles().size(); ++id) {
    const long i = sim.index_of(id);
    EXPECT_GE(i, 0);
    const Vec3& x = sim.particles().position[static_cast<std::size_t>(i)];
    out.insert(out.end(), x.data(), x.data() + 3);
  }
  return out;
}

}  // namespace

TEST(Factory, DueTimesFromCountAndFromMassRate) {
  FactorySpec f;
  f.count = 4;
  f.start = 0.1;
  f.end = 0.3;
  const auto t = factory_times(f);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[0], 0.1);
  EXPECT_NEAR(t[3], 0.25, 1e-15);
  f.count = 0;
  f.resolved.mass = 2e-3;  // kg per copy
  f.mass_rate = 0.1;  // kg/s: one copy every 20 ms
  const auto m = factory_times(f);
  ASSERT_EQ(m.size(), 10u);  // 0.1, 0.12, ..., 0.28
  EXPECT_NEAR(m[1] - m[0], 0.02, 1e-15);
}

TEST(Factory, PartTemplatesKeepSpheresBondsAndMass) {
  const auto& plant = coarse_plant();
  const InsertTemplate whole = plant::make_insert_template(plant, "plant");
  EXPECT_EQ(whole.spheres.size(), plant.spheres.size());
  EXPECT_EQ(whole.bonds.size(), plant.bonds.size());
  double mass = 0.0;
  for (int o = 0; o < plant::organ_count; ++o) mass += plant::organ_mass(plant, static_cast<plant::Organ>(o));
  EXPECT_NEAR(whole.mass, mass, 1e-12 * mass);
  const InsertTemplate glume = plant::make_insert_template(plant, "glume_with_grain");
  EXPECT_EQ(glume.spheres.size(), static_cast<std::size_t>(8 + 2 * plant::half_glume_spheres(plant::Fidelity::coarse)));
  EXPECT_NEAR(glume.mass, plant::organ_mass(plant, plant::Organ::grain, 0) + plant::organ_mass(plant, plant::Organ::glume, 0), 1e-9 * glume.mass);
  // The part's longest axis is +z: the glume is 10 mm long, 4 mm wide.
  double zmax = 0.0, xmax = 0.0;
  for (const auto& s : glume.spheres) {
    zmax = std::max(zmax, std::abs(s.position.z()) + s.radius);
    xmax = std::max(xmax, std::abs(s.position.x()) + s.radius);
  }
  EXPECT_NEAR(zmax, 5e-3, 0.6e-3);
  EXPECT_LT(xmax, 2.6e-3);
  for (const auto& b : glume.bonds) EXPECT_NE(b.type, "glume_rachis");  // no rachis in the part
}

TEST(Factory, PlacesWithoutOverlapAndCountsWhatDidNotFit) {
  // 12 copies due at once in a box that holds them easily: all placed, none overlapping.
  omp_set_num_threads(1);
  {
    Simulation sim(glume_rain(12, 1e-9, Vec3(-0.03, -0.03, 0), Vec3(0.03, 0.03, 0.03)));
    sim.initialise();
    EXPECT_EQ(sim.factory_status()[0].placed, 1u);  // the copy due at t = 0
    sim.step();  // the others, due before t = dt
    ASSERT_EQ(sim.factory_status()[0].placed, 12u);
    EXPECT_EQ(sim.factory_status()[0].failed, 0u);
    const std::size_t per = sim.scenario().factories[0].resolved.spheres.size();
    ASSERT_EQ(sim.particles().size(), 12 * per);
    ASSERT_EQ(sim.inserted().size(), 12u);
    for (std::size_t c = 0; c < 12; ++c) EXPECT_EQ(sim.inserted()[c].first_id, c * per);
    const auto& p = sim.particles();
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (p.id[i] / per == p.id[j] / per) continue;  // same copy: bonded neighbours touch
        worst = std::max(worst, p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm());
      }
    EXPECT_LE(worst, 0.0) << "copies overlap by " << worst << " m";
    // The template's bonds came with every copy.
    EXPECT_EQ(sim.bonds().size(), 12 * sim.scenario().factories[0].resolved.bonds.size());
  }
  // A region that is a single point: the first copy fits, the next two cannot.
  {
    Scenario s = glume_rain(3, 1e-9, Vec3(0, 0, 0.01), Vec3(0, 0, 0.01));
    s.factories[0].attempts = 20;
    Simulation sim(s);
    sim.step();
    EXPECT_EQ(sim.factory_status()[0].placed, 1u);
    EXPECT_EQ(sim.factory_status()[0].failed, 2u);
  }
}

TEST(Factory, CopiesStartAtTheFactoryVelocityDuringTheRun) {
  omp_set_num_threads(1);
  Simulation sim(glume_rain(2, 2e-3, Vec3(-0.02, -0.02, 0), Vec3(0.02, 0.02, 0.02)));
  sim.initialise();
  ASSERT_EQ(sim.particles().size(), sim.scenario().factories[0].resolved.spheres.size());
  while (sim.inserted().size() < 2) sim.step();
  EXPECT_NEAR(sim.inserted()[1].time, 1e-3, 2 * sim.time_step());
  const ParticleId first = sim.inserted()[1].first_id;
  const auto i = static_cast<std::size_t>(sim.index_of(first));
  const Vec3 v = sim.velocity(i);
  EXPECT_NEAR(v.x(), 0.5, 1e-9);
  EXPECT_NEAR(v.z(), -1.0, 1e-9);
}

TEST(Factory, BitwiseIdenticalOnOneAndTwoThreads) {
  // 12 copies of 128 spheres: above the parallel threshold once the copies are in.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(glume_rain(12, 2e-4, Vec3(-0.03, -0.03, 0), Vec3(0.03, 0.03, 0.02)));
    sim.run_steps(600);
    return positions_by_id(sim);
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_GT(one.size(), 3u * 1024u);
  EXPECT_TRUE(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)) == 0);
}

TEST(Factory, RigidGrainsBecomeOneBodyPerCopy) {
  omp_set_num_threads(1);
  Simulation sim(glume_rain(3, 1e-9, Vec3(-0.03, -0.03, 0), Vec3(0.03, 0.03, 0.02), 1));
  sim.step();
  ASSERT_EQ(sim.factory_status()[0].placed, 3u);
  ASSERT_EQ(sim.rigid_bodies().size(), 3u);
  const plant::PlantTemplate& t = coarse_plant(1);
  const double grain_mass = plant::organ_mass(t, plant::Organ::grain, 0);
  for (const auto& b : sim.rigid_bodies()) {
    EXPECT_EQ(b.members.size(), 8u);
    EXPECT_NEAR(b.mass, grain_mass, 2e-4 * grain_mass);
  }
  // The grain moves as one body: after some steps its members keep their distances.
  const auto& body = sim.rigid_bodies()[1];
  auto gap = [&] {
    const auto i = static_cast<std::size_t>(sim.index_of(body.members.front()));
    const auto j = static_cast<std::size_t>(sim.index_of(body.members.back()));
    return (sim.particles().position[i] - sim.particles().position[j]).norm();
  };
  const double before = gap();
  sim.run_steps(300);
  EXPECT_NEAR(gap(), before, 1e-12);
}

class FactoryResume : public ::testing::TestWithParam<int> {};

TEST_P(FactoryResume, ResumedRunMatchesTheUninterruptedOne) {
  omp_set_num_threads(2);
  const Scenario s = glume_rain(8, 4e-4, Vec3(-0.03, -0.03, 0), Vec3(0.03, 0.03, 0.02), GetParam());
  Simulation straight(s);
  straight.run_steps(500);
  Simulation first(s);
  first.run_steps(250);  // some copies in, some still due
  ASSERT_GT(first.inserted().size(), 0u);
  ASSERT_LT(first.inserted().size(), 8u);
  std::stringstream buffer(std::ios::in | std::ios::out | std::ios::binary);
  first.write_state(buffer);
  Simulation second(s);
  second.read_state(buffer);
  second.run_steps(250);
  ASSERT_EQ(second.inserted().size(), straight.inserted().size());
  const auto a = positions_by_id(straight), b = positions_by_id(second);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  EXPECT_EQ(second.bonds().size(), straight.bonds().size());
  EXPECT_EQ(second.rigid_bodies().size(), straight.rigid_bodies().size());
}

// Bonded; rigid grains; rigid grains and half glumes (three bodies per copy, the two halves
// mirror images: the shape cache integrates each shape once and fits the later copies).
INSTANTIATE_TEST_SUITE_P(BondedAndRigidParts, FactoryResume, ::testing::Values(0, 1, 2));

TEST(Factory, ScenarioKeysRoundTripAndBadInputIsNamed) {
  const std::string text = R"(name: f
time: {duration_s: 0.01}
walls:
  - {name: floor, type: plane, material: steel, point_m: [0, 0, -0.05]}
factories:
  - name: feeder
    plant: {fidelity: coarse}
    part: half_glume
    mass_rate_kg_s: 0.001
    start_s: 0.001
    end_s: 0.005
    region: {min_m: [0, 0, 0], max_m: [0.01, 0.01, 0.01]}
    velocity_m_s: [8, 0, 0]
    orientation: cone
    cone_angle_deg: 12.5
)";
  const Scenario s = io::read_scenario_string(text, "<factory>");
  ASSERT_EQ(s.factories.size(), 1u);
  EXPECT_EQ(s.factories[0].part, "half_glume");
  EXPECT_EQ(s.factories[0].resolved.spheres.size(), static_cast<std::size_t>(plant::half_glume_spheres(plant::Fidelity::coarse)));
  EXPECT_DOUBLE_EQ(s.factories[0].cone_angle_deg, 12.5);
  const std::string written = io::write_scenario(s);
  EXPECT_EQ(io::write_scenario(io::read_scenario_string(written, "<again>")), written);

  auto error_of = [](const std::string& yaml) {
    try {
      io::read_scenario_string(yaml, "<bad>");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string both = text;
  both.replace(both.find("mass_rate_kg_s"), 0, "count: 3\n    ");
  EXPECT_NE(error_of(both).find("exactly one of count"), std::string::npos) << error_of(both);
  std::string part = text;
  part.replace(part.find("half_glume"), 10, "leaf");
  EXPECT_NE(error_of(part).find("part"), std::string::npos) << error_of(part);
  std::string times = text;
  times.replace(times.find("end_s: 0.005"), 12, "end_s: 0.0005");
  EXPECT_NE(error_of(times).find("end_s"), std::string::npos) << error_of(times);
}
