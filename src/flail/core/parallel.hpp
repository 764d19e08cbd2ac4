#pragma once
// Threaded loops over particles. Small systems run serially: starting an OpenMP team costs
// more than their work. Results never depend on the choice (each iteration writes only its
// own particle), so this only changes speed.
#include <cstddef>
#include <vector>

#include "flail/core/types.hpp"

namespace flail {

// A thread's own slot in a vector of per-thread values (a tally, a vector of results), alone
// on its cache lines: slots of two threads side by side would share a line, and every write
// by one (a contact counted, a push_back moving a vector's end) would take the line from the
// other core (measured: the contact pass's tallies, 48 bytes each, made it 20 % slower on 2
// threads).
inline constexpr std::size_t cache_line = 64;
template <class T>
struct alignas(cache_line) PerThread {
  T value{};
};
// The slots' values side by side, once the parallel work is done.
template <class T>
std::vector<T> values_of(const std::vector<PerThread<T>>& slots) {
  std::vector<T> out;
  out.reserve(slots.size());
  for (const auto& s : slots) out.push_back(s.value);
  return out;
}

template <class Body>
inline void parallel_for(std::size_t n, Body&& body) {
  if (n < parallel_threshold) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

}  // namespace flail
