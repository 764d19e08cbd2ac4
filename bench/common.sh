# Shared by the bench scripts (run_bench.sh and run_bond_bench.sh source it after `work` is
# set, the study-workload scripts before bench_setup sets it; the caller sets
# `set -Eeuo pipefail`).
#
# Say where and why a script stops, should any command fail (a silent stop was seen twice).
trap 'echo "$0: stopped at line $LINENO: \"$BASH_COMMAND\" failed (exit $?)" >&2' ERR

# Run copies, as an installed binary is, and a new copy for every timed run: on this VM a
# binary fresh from the linker ran 20-25 % slower on 2 threads than a byte-identical copy,
# and two copies of one binary differed by up to 20 % on 2 threads, steadily over minutes
# (where the file's pages land; bench/README.md, eighth round). A copy per run samples that
# instead of fixing one draw for the whole pass. The peers run from their Debian packages.
use_copy_of() {  # built binary -> sets bench (the copy for set-up calls)
  bench="$work/$(basename "$1")"
  cp "$1" "$bench"
}
fresh_copy() { rm -f "$bench.run"; cp "$bench" "$bench.run"; echo "$bench.run"; }

# Statistics of a list of numbers: best (largest), median, range (lowest-highest).
best_of() { tr ' ' '\n' <<<"$1" | grep . | sort -g | tail -1; }
median_of() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{v[NR] = $1} END{printf "%.4g\n", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
range_of() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END{printf "%.2f-%.2f", lo, hi}'; }

# The peer code on `ranks` MPI ranks in $work: run_peer NAME RANKS COMMAND..., the command
# writing its log to log.RANKS. Sets peer_loop (its "Loop time", s) and peer_rss_kb (the sum
# of the ranks' peak resident sets, one /usr/bin/time file per rank: the ranks' lines used to
# interleave in one stderr).
run_peer() {
  local name=$1 np=$2
  shift 2
  rm -f "$work"/rss.*
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$np" \
     sh -c 'exec /usr/bin/time -f "rss_kb %M" -o "rss.$OMPI_COMM_WORLD_RANK" "$@"' sh "$@" > "out.$np" 2> "err.$np") || {
    echo "$name failed on $np ranks:"; tail -20 "$work/log.$np" "$work/out.$np" "$work/err.$np"; exit 1; }
  peer_loop=$(grep -E "^Loop time of" "$work/log.$np" | tail -1 | awk '{print $4}') || true
  if [[ -z "$peer_loop" ]]; then
    echo "no loop time in the $name log on $np rank(s):"; tail -20 "$work/log.$np" "$work/out.$np" "$work/err.$np"; exit 1
  fi
  peer_rss_kb=$(cat "$work"/rss.* 2>/dev/null | awk '/^rss_kb/ {s += $2; k++} END{if (k) print s}') || true
  if [[ -z "$peer_rss_kb" || "$peer_rss_kb" == 0 ]]; then
    echo "no peak memory from /usr/bin/time on $np rank(s):"; tail -5 "$work"/rss.* "$work/err.$np"; exit 1
  fi
}

# --- The study workloads (run_pile_bench.sh, run_drum_bench.sh, run_threshing_bench.sh,
# run_bounce_bench.sh) ------------------------------------------------------------------------

# A script's set-up: bench_setup "PEERS" TARGET... installs the Debian packages (PEERS: ""
# or FLAIL_WITH_LIGGGHTS=1 and/or FLAIL_WITH_LAMMPS=1, which also bring /usr/bin/time),
# configures the release build, builds the targets (BUILD_JOBS at once, default 2) and makes
# the work folder $work, removed on exit. A peer that cannot be installed (no network, no
# root) is not an error here: the script asks peer_available before it runs one.
bench_setup() {
  local peers=$1
  shift
  if [[ -n "$peers" ]] && ! env $peers bash scripts/install-deps.sh >/dev/null 2>&1; then
    echo "bench_setup: could not install the peer packages ($peers); the scripts skip a peer that is missing"
    peers=""
  fi
  [[ -n "$peers" ]] || bash scripts/install-deps.sh >/dev/null
  cmake --preset release >/dev/null
  cmake --build --preset release --target "$@" -j "${BUILD_JOBS:-2}" >/dev/null
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
}

# Whether a peer can run: peer_available NAME BINARY. Says so when it cannot (the binary is
# not on PATH, or /usr/bin/time, which measures the peer's memory, is missing); the caller
# then skips the peer and prints flail's numbers only.
peer_available() {
  if ! command -v "$2" >/dev/null; then
    echo "peer missing: $1 ('$2') is not installed, so $1 is skipped: flail's numbers only (bash scripts/install-deps.sh with the peer's FLAIL_WITH_... installs it)"
    return 1
  fi
  if [[ ! -x /usr/bin/time ]]; then
    echo "peer missing: /usr/bin/time (Debian's 'time', which measures the peer's memory) is not installed, so $1 is skipped: flail's numbers only"
    return 1
  fi
}

# The value after KEY in a `key value key value ...` line: field_of KEY LINE.
field_of() { awk -v k="$1" '{for (i = 1; i < NF; i++) if ($i == k) {print $(i + 1); exit}}' <<<"$2"; }

# A warm-up of flail_workload_bench, run once and kept: prepare_state NAME SCENARIO_ARGS... --
# WARMUP_ARGS... sets `state` to the state file of that scenario and warm-up. The file lives
# in $STATE_CACHE (default ~/.cache/flail-bench), named by the hash of the scenario's resolved
# text and the warm-up arguments; FRESH=1 prepares it again (after a change to the solver's
# state layout, say: the timed runs then stop with "holds the state of another scenario" or a
# read error).
prepare_state() {
  local name=$1 out resolved key
  shift
  local -a scen=() warm=()
  while (( $# )) && [[ $1 != -- ]]; do scen+=("$1"); shift; done
  (( $# )) && shift
  warm=("$@")
  mkdir -p "${STATE_CACHE:=$HOME/.cache/flail-bench}"
  resolved=$("$bench" "${scen[@]}" --print-scenario) || { echo "flail_workload_bench cannot read the $name scenario: ${scen[*]}"; exit 1; }
  key=$( (echo "$resolved"; echo "${warm[*]}") | sha256sum | cut -c1-16)
  state="$STATE_CACHE/$name-$key.state"
  if [[ "${FRESH:-0}" == 1 || ! -s "$state" ]]; then
    echo "preparing the $name state (${warm[*]}) into $state ..."
    out=$("$bench" "${scen[@]}" "${warm[@]}" --threads "${PREPARE_THREADS:-2}" --save-state "$state.tmp") || {
      echo "the $name warm-up failed (exit $?):"; echo "$out" | tail -20; rm -f "$state.tmp"; exit 1; }
    mv "$state.tmp" "$state"
    echo "  $out"
  else
    echo "using the prepared $name state $state"
  fi
}

# One timed window of flail_workload_bench (a new copy of the binary): run_window KEY THREADS
# ARGS... appends the particle-steps per second to runs[KEY] and sets last, wall, mem (peak
# resident bytes per particle, whole process), wmem (the window's peak, MB), particles and
# state_start, state_end of KEY.
run_window() {
  local key=$1 t=$2 out
  shift 2
  out=$("$(fresh_copy)" "$@" --threads "$t") || {
    echo "flail_workload_bench failed (exit $?) on $t thread(s): $*"; echo "$out" | tail -20; exit 1; }
  last[$key]=$(field_of particle_steps_per_s "$out")
  [[ "${last[$key]}" =~ ^[0-9.e+-]+$ ]] || {
    echo "flail_workload_bench printed no particle_steps_per_s on $t thread(s): $*"; echo "$out" | tail -20; exit 1; }
  runs[$key]+="${last[$key]} "
  wall[$key]=$(field_of wall_s "$out")
  mem[$key]=$(field_of peak_rss_bytes_per_particle "$out")
  # The window's own peak needs /proc/self/clear_refs; without it the bench prints n/a.
  wmem[$key]=$(awk -v b="$(field_of window_peak_rss_bytes "$out")" 'BEGIN{if (b ~ /^[0-9]+$/) printf "%.0f", b / 1048576; else printf "n/a"}')
  particles[$key]=$(field_of particles "$out")
  state_start[$key]=$(grep '^state start' <<<"$out" | cut -d' ' -f3-)
  state_end[$key]=$(grep '^state end' <<<"$out" | cut -d' ' -f3-)
}

# A peer's run as run_window's: run_peer_window KEY NAME RANKS NATOMS STEPS COMMAND... (the
# command writes log.RANKS in $work).
run_peer_window() {
  local key=$1 name=$2 np=$3 natoms=$4 steps=$5
  shift 5
  run_peer "$name" "$np" "$@"
  last[$key]=$(awk "BEGIN{printf \"%.4g\", $natoms*$steps/$peer_loop}")
  runs[$key]+="${last[$key]} "
  wall[$key]=$peer_loop
  mem[$key]=$(awk "BEGIN{printf \"%.0f\", $peer_rss_kb*1024/$natoms}")
  wmem[$key]="-"
  particles[$key]=$natoms
}

# The thermo rows of a peer's timed run (its second `run`) in $work/log.RANKS: first the
# start, last the end.
peer_thermo_rows() { awk '/^ *Step +Atoms/ {n++; on = 1; next} /^Loop time/ {on = 0} on && n == 2 && $1 ~ /^[0-9]+$/' "$work/log.$1"; }

# Interleaved repeats in alternating order, as run_bench.sh runs them (flail first in odd
# repeats, the peer first in even ones), each giving a paired ratio flail / peer:
# interleave REPEATS "THREADS" FLAIL_FN PEER_FN, the functions called with the thread count and
# filling last[flailT] and last[peerT]; appends to paired[T].
interleave() {
  local repeats=$1 threads=$2 a=$3 b=$4 rep t
  for rep in $(seq "$repeats"); do
    for t in $threads; do
      if (( rep % 2 )); then "$a" "$t"; "$b" "$t"; else "$b" "$t"; "$a" "$t"; fi
      paired[$t]+="$(awk "BEGIN{printf \"%.3f\", ${last[flail$t]}/${last[peer$t]}}") "
    done
  done
}

# Table of the runs: table_header, then table_row NAME KEY [REFERENCE_KEY [PAIRED]] (ratios of
# bests and of medians to REFERENCE_KEY's runs, the range of the paired ratios).
table_header() {
  printf "%-30s %9s %12s %12s %9s %9s %12s %10s %12s\n" "code" "particles" "best p-s/s" "median p-s/s" "ratio best" "ratio med." "paired" "window s" "peak B/p (MB)"
}
table_row() {
  local name=$1 key=$2 ref=${3:-} pr=${4:-} b m rb="" rm=""
  b=$(best_of "${runs[$key]}"); m=$(median_of "${runs[$key]}")
  if [[ -n "$ref" ]]; then
    rb=$(awk "BEGIN{printf \"%.2fx\", $b/$(best_of "${runs[$ref]}")}"); rm=$(awk "BEGIN{printf \"%.2fx\", $m/$(median_of "${runs[$ref]}")}")
  fi
  [[ -n "$pr" ]] && pr=$(range_of "$pr")
  printf "%-30s %9s %12s %12s %9s %9s %12s %10.4g %12s\n" "$name" "${particles[$key]}" "$b" "$m" "$rb" "$rm" "$pr" "${wall[$key]}" "${mem[$key]} (${wmem[$key]})"
}

# After a side-by-side table: the paired ratios and the state of both runs at the start and
# end of the window (last repeat): print_paired_and_states PEER_NAME "THREADS".
print_paired_and_states() {
  local peer=$1 threads=$2 t key
  for t in $threads; do echo "paired ratios flail / $peer, $t core(s): ${paired[$t]}"; done
  echo
  echo "state at the start and end of the window (last repeat; $peer: its thermo rows):"
  for t in $threads; do
    for key in flail$t peer$t; do
      echo "$key start: ${state_start[$key]}"
      echo "$key end:   ${state_end[$key]}"
    done
  done
}
