#!/usr/bin/env bash
# The sanitizer part of CI (docs/robustness.md): the tests under AddressSanitizer and
# UndefinedBehaviorSanitizer (build/sanitize, a reduced set: the longest runs are left to the
# Release suite), every fuzz harness for FLAIL_FUZZ_SECONDS (default 60) each, and the
# threaded tests under ThreadSanitizer (build/tsan, LLVM's OpenMP with its Archer tool).
# Prints each part's wall time. Needs what scripts/install-deps.sh installs.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
part_start=$SECONDS
part() {
  echo "sanitize: $1 took $((SECONDS - part_start)) s"
  part_start=$SECONDS
}
cmake --preset sanitize
cmake --build --preset sanitize -j "$jobs"
part "ASan/UBSan build"
ctest --preset sanitize
part "ASan/UBSan tests"
bash scripts/fuzz.sh "${FLAIL_FUZZ_SECONDS:-60}"
part "fuzzing"
cmake --preset tsan
cmake --build --preset tsan -j "$jobs"
part "TSan build"
ctest --preset tsan
part "TSan tests"
