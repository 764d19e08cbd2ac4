#!/usr/bin/env bash
# Runs the fuzz harnesses of build/sanitize (cmake --preset sanitize && cmake --build --preset
# sanitize) for SECONDS each, two side by side, and fails on any crash, hang (an input over
# 60 s), leak, allocation over 2 GiB or sanitizer report. Corpora: the seeds fuzz_seeds makes
# from the project's files, fuzz/corpus/HARNESS (the inputs behind fixed bugs, kept in git) and
# build/sanitize/fuzz-work/corpus/HARNESS (what earlier runs found; kept between runs).
#   scripts/fuzz.sh [SECONDS [HARNESS...]]      e.g. scripts/fuzz.sh 3600 checkpoint
# Prints a line per harness: executions, corpus size, new coverage, result. A finding's input
# is in build/sanitize/fuzz-work/artifacts/HARNESS/, its log in .../logs/HARNESS.log.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then harnesses=(scenario campaign stl checkpoint template csv repose); fi
jobs=${FUZZ_JOBS:-2}
build=build/sanitize
work=$(pwd)/$build/fuzz-work
rm -rf "$work/seeds" "$work/logs" "$work/artifacts" "$work/cwd"
mkdir -p "$work/logs"
"$build/fuzz/fuzz_seeds" . "$work/seeds"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export OMP_NUM_THREADS=1

run_one() {
  local h=$1
  mkdir -p "$work/corpus/$h" "$work/artifacts/$h" "$work/cwd/$h" "$work/seeds/$h" "fuzz/corpus/$h"
  # From an empty folder: files a fuzzed scenario names are looked up there, not in the tree.
  (cd "$work/cwd/$h" && "$OLDPWD/$build/fuzz/fuzz_$h" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/$h/" \
      "$work/corpus/$h" "$OLDPWD/fuzz/corpus/$h" "$work/seeds/$h") > "$work/logs/$h.log" 2>&1
}

status=0
pids=()
names=()
for h in "${harnesses[@]}"; do
  run_one "$h" &
  pids+=($!)
  names+=("$h")
  if [[ ${#pids[@]} -ge $jobs ]]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done

printf '%-11s %12s %8s %8s  %s\n' harness executions corpus coverage result
for h in "${names[@]}"; do
  log=$work/logs/$h.log
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo "?")
  result=ok
  # slow-unit-* files are inputs over 10 s (libFuzzer keeps them); only timeouts (60 s) fail.
  found=$(ls "$work/artifacts/$h" | grep -v '^slow-unit-' | head -3 | tr '\n' ' ' || true)
  if [[ -n "$found" ]]; then
    result="FOUND: $found(see $log)"
    status=1
  elif ! grep -q 'Done [0-9]* runs' "$log"; then
    result="did not finish (see $log)"
    status=1
  fi
  printf '%-11s %12s %8s %8s  %s\n' "$h" "$execs" "$corpus" "$cov" "$result"
done
exit $status
