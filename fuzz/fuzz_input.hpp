#pragma once
// Shared by the libFuzzer harnesses (docs/robustness.md): each feeds one reader of a user's
// file with the fuzzer's bytes. The reader's own refusal (InputError, exit 2 in the command
// line) is the expected outcome of bad input; any other exception escapes the harness and
// libFuzzer reports it, as it reports crashes, hangs, leaks, over-large allocations and
// sanitizer findings.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>

namespace flail::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Whether the text names any of the words. The YAML harnesses skip inputs that would make the
// reader build a wheat plant (plants, factories, plant-part specimens): one build takes half
// a minute under the sanitizers, past the time allowed for one input; the reading of those
// keys is tested in tests/plant and tests/calib (docs/robustness.md).
inline bool names_any(const std::string& text, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (text.find(w) != std::string::npos) return true;
  }
  return false;
}

// Calls read(text); swallows the refusal type Refusal.
template <class Refusal, class Read>
int refuse_only(const std::uint8_t* data, std::size_t size, Read read) {
  try {
    read(text_of(data, size));
  } catch (const Refusal&) {}
  return 0;
}

}  // namespace flail::fuzz
