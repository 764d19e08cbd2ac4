#pragma once
// Error type shared by the DOE library.

#include <stdexcept>

namespace flail::doe {

/// Bad user input: an unreadable or malformed CSV, a missing column, a non-numeric cell,
/// too few points for the requested model, or a design whose model matrix is singular.
/// Messages name the file, row and column where they can. The CLI maps it to exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flail::doe
