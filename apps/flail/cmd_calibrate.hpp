#pragma once
// `flail calibrate CAMPAIGN.yaml --out DIR`: virtual calibration campaigns (docs/calibration.md).
#include <CLI/CLI.hpp>

namespace flail::cli {
void add_calibrate_command(CLI::App& app);
}
