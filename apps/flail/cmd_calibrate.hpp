#pragma once
// `flail calibrate CAMPAIGN.yaml --out DIR`: virtual calibration campaigns (docs/calibration.md).
#include <CLI/CLI.hpp>

namespace flail::cli {
void add_calibrate_command(CLI::App& app);
// `flail study STUDY.yaml --out DIR`: the chain of campaigns (docs/study.md).
void add_study_command(CLI::App& app);
}  // namespace flail::cli
