#pragma once
// The scenarios of the calibration rigs (rig_scenarios.cpp): the specimens placed on the
// plate, on the tilting plate or in the cylinder or funnel, with the rig's walls, materials
// and motions. Shared by rigs.cpp, which runs them; not part of the library's interface.
#include <cstdint>

#include "flail/calib/rigs.hpp"
#include "flail/calib/specimen.hpp"

namespace flail::calib::detail {

Scenario bounce_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp);
// The tilting plate at `angle` (rad); `tilting`: the plate turns from there at the tilt rate.
Scenario incline_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp, double angle, bool tilting);
Scenario accumulation_scenario(const RigSpec& spec, std::uint64_t seed, const Specimen& sp);

}  // namespace flail::calib::detail
