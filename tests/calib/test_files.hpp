#pragma once
// Files for the calibration tests: text in, text out (read with calib::read_text).
#include <filesystem>
#include <fstream>
#include <string>

#include "flail/calib/text_util.hpp"

namespace flail::calib::test {

inline void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

}  // namespace flail::calib::test
