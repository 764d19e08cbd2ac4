#pragma once
// Helpers for tests that run the `flail` binary: run it, temporary folders, whole files.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace cli_test {

// Glass beads in a steel box: the materials and interactions of the CLI tests' scenarios.
inline const std::string glass_and_steel = R"(materials:
  - {name: glass, density_kg_m3: 2500, poisson_ratio: 0.25, shear_modulus_pa: 1.0e8}
  - {name: steel, density_kg_m3: 7850, poisson_ratio: 0.3, shear_modulus_pa: 7.9e10}
interactions:
  - {materials: [glass, glass], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}
  - {materials: [glass, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.01}
)";

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

// `flail ARGS` (FLAIL_BINARY), its exit code and everything it printed.
inline Result run_flail(const std::string& args) {
  const std::string cmd = std::string(FLAIL_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// An empty folder flail_cli_NAME_PID in the temporary directory.
inline std::filesystem::path temp_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("flail_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace cli_test
