#pragma once
// Runs the stand-alone `flail plant` driver (FLAIL_PLANT_CLI) for the plant CLI tests.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace flail::test {

// Exit code of `flail_plant_cli ARGS`; its stdout and stderr in *output when given. The log
// file is per process: ctest runs the tests of these files in parallel processes.
inline int run_plant_cli(const std::string& args, std::string* output = nullptr) {
  const std::filesystem::path log = std::filesystem::temp_directory_path() / ("flail_plant_cli_" + std::to_string(::getpid()) + ".log");
  const std::string command = std::string(FLAIL_PLANT_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  if (output) {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    *output = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace flail::test
