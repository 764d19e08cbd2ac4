// Scenario YAML (flail run FILE): io::read_scenario_string, everything a scenario file reaches
// at read time (meshes, primitives, materials, bonds); inputs that would build a wheat plant are
// skipped (fuzz_input.hpp).
#include "flail/core/error.hpp"
#include "flail/io/scenario_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return flail::fuzz::refuse_only<flail::InputError>(data, size, [](const std::string& text) {
    if (flail::fuzz::names_any(text, {"plants", "factories", "fidelity"})) return;
    (void)flail::io::read_scenario_string(text, "<fuzz>");
  });
}
