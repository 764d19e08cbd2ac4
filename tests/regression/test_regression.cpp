// Regression tier: stored digests of the state after a fixed number of steps of five
// scenarios (settling beads with Hertz-Mindlin and standard rolling, and with the linear
// spring-dashpot law and type C rolling; a bonded beam that breaks; two rigid-glume plants on
// a plate; the threshing CI scenario), on 1 and 2 threads. A change that keeps the results bitwise
// the same keeps every digest; one that changes them on purpose regenerates the file:
//
//   FLAIL_UPDATE_REFERENCE=1 ./build/release/tests/regression/regression_tests
//
// and says why in its commit. The digest is FNV-1a (64 bit) over, in id order, each
// particle's id, position, synchronised velocity and angular velocity, then the time, the
// step count, the intact bonds and every logged bond break (ids, time): independent of the
// checkpoint format.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include "flail/io/scenario_io.hpp"
#include "flail/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;

struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  template <class T>
  void add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) {
      h ^= b;
      h *= 1099511628211ULL;
    }
  }
  void add3(const flail::Vec3& v) {
    add(v.x());
    add(v.y());
    add(v.z());
  }
};

std::uint64_t digest(const flail::Simulation& sim) {
  const auto& p = sim.particles();
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  Fnv f;
  for (std::size_t i : order) {
    f.add(p.id[i]);
    f.add3(p.position[i]);
    f.add3(sim.velocity(i));
    f.add3(sim.angular_velocity(i));
  }
  f.add(sim.time());
  f.add(sim.step_count());
  f.add(sim.bonds().size());
  for (const auto& b : sim.bond_breaks()) {
    f.add(b.id_a);
    f.add(b.id_b);
    f.add(b.time);
  }
  return f.h;
}

struct Case {
  const char* name;
  const char* file;  // relative to the source tree
  std::uint64_t steps;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

const Case cases[] = {
    // 30 000 steps (0.05 s): past the first impacts (284 pairs and 97 wall contacts at the end;
    // at 600 steps the beads were still falling freely, and the digest checked no contact law).
    {"settling", "tests/regression/scenarios/settling.yaml", 30000},
    {"settling_linear_type_c", "tests/regression/scenarios/settling-linear-type-c.yaml", 30000},
    {"bonded_beam", "tests/regression/scenarios/bonded-beam.yaml", 3000},
    {"rigid_plants", "tests/regression/scenarios/rigid-plants.yaml", 1000},
    {"threshing_ci", "scenarios/threshing/ci.yaml", 400},
};

fs::path reference_path() { return fs::path(FLAIL_SOURCE_DIR) / "tests/regression/reference.txt"; }

std::map<std::string, std::string> read_reference() {
  std::map<std::string, std::string> out;
  std::ifstream in(reference_path());
  std::string name, value;
  while (in >> name >> value) {
    if (!name.empty() && name[0] == '#') {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    out[name] = value;
  }
  return out;
}

std::string run_case(const Case& c, int threads) {
  omp_set_num_threads(threads);
  flail::Simulation sim(flail::io::read_scenario_file((fs::path(FLAIL_SOURCE_DIR) / c.file).string()));
  sim.run_steps(c.steps);
  return fmt::format("{:016x}", digest(sim));
}

void write_reference(const std::map<std::string, std::string>& digests) {
  std::ofstream out(reference_path());
  out << "# State digests of tests/regression/test_regression.cpp (name, FNV-1a 64 of the state).\n"
         "# Regenerate: FLAIL_UPDATE_REFERENCE=1 ./build/release/tests/regression/regression_tests\n";
  for (const auto& [name, value] : digests) out << name << " " << value << "\n";
}

class Regression : public ::testing::TestWithParam<Case> {};

TEST_P(Regression, StateDigestMatchesTheStoredReferenceOnOneAndTwoThreads) {
  const Case& c = GetParam();
  const std::string one = run_case(c, 1);
  const std::string two = run_case(c, 2);
  EXPECT_EQ(one, two) << c.name << ": 1 and 2 threads differ";
  auto reference = read_reference();
  if (std::getenv("FLAIL_UPDATE_REFERENCE") != nullptr) {
    reference[c.name] = one;
    write_reference(reference);
    GTEST_SKIP() << c.name << ": reference written to " << reference_path();
  }
  const auto it = reference.find(c.name);
  ASSERT_NE(it, reference.end()) << c.name << " has no stored digest in " << reference_path() << " (regenerate with FLAIL_UPDATE_REFERENCE=1)";
  EXPECT_EQ(one, it->second) << c.name << ": the state after " << c.steps << " steps differs from the stored reference";
}

// step() initialises a simulation that was not: the factory copies that initialise() inserts
// at t = 0 are swept in the first step either way (before the sweep had its own file,
// sim/integrator.cpp, a first step that initialised by itself swept only the particles there
// before, so a library user who did not call initialise() got other results than `flail run`).
TEST(Regression, AStepThatInitialisesGivesWhatAnExplicitInitialiseGives) {
  const auto scenario = flail::io::read_scenario_file((fs::path(FLAIL_SOURCE_DIR) / "scenarios/threshing/ci.yaml").string());
  omp_set_num_threads(1);
  flail::Simulation implicit(scenario), explicit_first(scenario);
  explicit_first.initialise();
  ASSERT_GT(explicit_first.particles().size(), 0u);
  implicit.run_steps(50);
  explicit_first.run_steps(50);
  EXPECT_EQ(digest(implicit), digest(explicit_first));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Regression, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
