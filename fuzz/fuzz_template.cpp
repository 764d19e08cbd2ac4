// Plant template JSON (a scenario's `template: FILE`, flail plant): plant::read_template_json.
#include "flail/core/error.hpp"
#include "flail/plant/template_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return flail::fuzz::refuse_only<flail::InputError>(data, size,
                                                     [](const std::string& text) { (void)flail::plant::read_template_json(text, "<fuzz>"); });
}
