#pragma once
// Shared helpers for the DOE tests: the reference document and tolerant comparison.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace flail::doe::test {

inline std::string reference_dir() { return FLAIL_DOE_REFERENCE_DIR; }
inline std::string paper_dir() { return reference_dir() + "/paper"; }

/// reference/paper_reference.json, produced by reference/compute_reference.py.
inline const nlohmann::json& reference() {
  static const nlohmann::json doc = [] {
    std::ifstream in(reference_dir() + "/paper_reference.json");
    if (!in) throw std::runtime_error("cannot open paper_reference.json");
    return nlohmann::json::parse(in);
  }();
  return doc;
}

/// Agreement with the reference: relative 1e-6 (far tighter than the 4 significant digits
/// asked for, 1e-4), with an absolute floor of 1e-9 for values at or near zero, where a
/// relative test is meaningless (e.g. coefficients that vanish by symmetry).
inline ::testing::AssertionResult close(double actual, double expected, double rel = 1e-6, double abs_floor = 1e-9) {
  const double tol = std::max(abs_floor, rel * std::abs(expected));
  if (std::abs(actual - expected) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs reference " << expected << " (|diff| " << std::abs(actual - expected)
                                       << " > tol " << tol << ")";
}

}  // namespace flail::doe::test
