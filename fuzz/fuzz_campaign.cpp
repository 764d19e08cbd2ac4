// Campaign YAML (flail calibrate FILE): calib::read_campaign_string; inputs that would build
// a wheat plant (plant-part specimens) are skipped (fuzz_input.hpp).
#include "flail/calib/campaign.hpp"
#include "flail/core/error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return flail::fuzz::refuse_only<flail::InputError>(data, size, [](const std::string& text) {
    if (flail::fuzz::names_any(text, {"glume", "grain", "fidelity", "plant"})) return;
    (void)flail::calib::read_campaign_string(text, "<fuzz>");
  });
}
