#pragma once
// The flail version: `flail --version`, summary.json, checkpoint headers.
namespace flail {

inline constexpr const char* flail_version = "0.1.0";

}  // namespace flail
