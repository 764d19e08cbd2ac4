#pragma once
// A campaign's `settings` block per rig, `time` and `divergence`, declared once
// (io/key_table.hpp): each row reads its key with the settings struct's own default (rigs.hpp)
// and its range, and `flail scenario keys` lists it. The key that depends on others (the
// threshing scenario file, read relative to the campaign file and read itself) and the checks
// between keys stay in campaign.cpp.
#include <vector>

#include "flail/calib/rigs.hpp"
#include "flail/calib/specimen.hpp"
#include "flail/io/key_table.hpp"

namespace flail::calib {

const io::KeyTable<BounceSettings>& bounce_keys();
const io::KeyTable<InclineSettings>& incline_keys();
const io::KeyTable<InclineSettings>& incline_bisection_keys();  // settings.bisection
const io::KeyTable<AccumulationSettings>& accumulation_keys();
const io::KeyTable<ReposeOptions>& accumulation_image_keys();  // settings.image
const io::KeyTable<ThreshingSettings>& threshing_settings_keys();  // less scenario
const io::KeyTable<SpecimenSpec>& specimen_keys();  // the `specimen` block
const io::KeyTable<RigPhysics>& campaign_time_keys();
const io::KeyTable<RigPhysics>& campaign_divergence_keys();

// Every row, as "campaign (rig): settings.KEY" and the top-level blocks' "campaign: time.KEY".
std::vector<io::KeyInfo> campaign_keys();

}  // namespace flail::calib
