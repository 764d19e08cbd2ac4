#!/usr/bin/env bash
# Spheres in the rotating toothed drum, side by side in flail and in LIGGGHTS 3.8 (Debian's
# `liggghts`): PARTICLES spheres in the gap between the study's toothed drum (the workstation's
# cross-section, 600 r/min) and a closed casing (bench/drum_problem.hpp), flail's meshes
# handed to LIGGGHTS as STL files and the spheres as a data file, both at the state of flail's
# run at t = START_S; then a window of STEPS steps in both codes on 1 thread / 1 rank and 2
# threads / 2 ranks, interleaved. Prints particle-steps per second, the window's wall time,
# peak memory, the flail / LIGGGHTS ratios and the state of both runs at the start and end of
# the window. LIGGGHTS' speed here depends on its bin size (the moving mesh's neighbour
# lists): LIGGGHTS_BINSIZE="auto" (default) times a short run with each of BINSIZES first and
# keeps the fastest for LIGGGHTS. Without LIGGGHTS (`liggghts`) it says so and times flail
# only. Mapping and caveats: bench/README.md "Study workloads".
#
#   bash bench/run_drum_bench.sh                                   # 20 000 spheres, window at 0.05 s, 1000 steps
#   PARTICLES=2000 START_S=0.02 STEPS=300 REPEATS=2 bash bench/run_drum_bench.sh   # small, to check the script
set -Eeuo pipefail
cd "$(dirname "$0")/.."
PARTICLES=${PARTICLES:-20000}
START_S=${START_S:-0.05}    # half a turn: the teeth have passed through the bed three times
STEPS=${STEPS:-1000}
REPEATS=${REPEATS:-3}
THREADS=${THREADS:-"1 2"}
LIGGGHTS_BINSIZE=${LIGGGHTS_BINSIZE:-auto}
BINSIZES=${BINSIZES:-"0 0.008 0.016 0.024 0.032"}   # m; 0 = LIGGGHTS' default (half its neighbour cutoff)
PEER=${PEER:-1}
source bench/common.sh
bench_setup "FLAIL_WITH_LIGGGHTS=1" flail_workload_bench
use_copy_of ./build/release/flail_workload_bench

[[ $PEER == 1 ]] && ! peer_available LIGGGHTS liggghts && PEER=0
problem=(--drum-particles "$PARTICLES")
prepare_state drum "${problem[@]}" -- --start-s "$START_S"
$bench "${problem[@]}" --load-state "$state" --write-liggghts-drum "$work" >/dev/null
natoms=$(awk '/ atoms$/ {print $1; exit}' "$work/data.drum")
(( natoms == PARTICLES )) || { echo "$0: the LIGGGHTS data file holds $natoms spheres, not $PARTICLES"; exit 1; }
declare -A runs last wall mem wmem particles state_start state_end paired

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ $PEER == 1 && $LIGGGHTS_BINSIZE == auto ]]; then
  best_loop=""
  for b in $BINSIZES; do
    run_peer LIGGGHTS 1 liggghts -in in.drum -var steps "$(( (STEPS + 3) / 4 ))" -var binsize "$b" -log log.1 -echo none
    echo "LIGGGHTS bin size $b m: $peer_loop s for $(( (STEPS + 3) / 4 )) steps"
    if [[ -z $best_loop ]] || awk "BEGIN{exit !($peer_loop < $best_loop)}"; then best_loop=$peer_loop; LIGGGHTS_BINSIZE=$b; fi
  done
  echo "LIGGGHTS runs with bin size $LIGGGHTS_BINSIZE m"
fi
run_flail() { run_window flail$1 "$1" "${problem[@]}" --load-state "$state" --steps "$STEPS"; }
run_liggghts() {
  run_peer_window peer$1 LIGGGHTS "$1" "$natoms" "$STEPS" liggghts -in in.drum -var steps "$STEPS" -var binsize "$LIGGGHTS_BINSIZE" -log "log.$1" -echo none
  local rows fmt='{printf "step %s kinetic_translational_j %.6e z_mean_m %.6e", $1, $3, $4}'
  rows=$(peer_thermo_rows "$1")  # Step Atoms KinEng zmean
  state_start[peer$1]=$(head -1 <<<"$rows" | awk "$fmt")
  state_end[peer$1]=$(tail -1 <<<"$rows" | awk "$fmt")
}
if [[ $PEER == 1 ]]; then
  interleave "$REPEATS" "$THREADS" run_flail run_liggghts
else
  for rep in $(seq "$REPEATS"); do for t in $THREADS; do run_flail "$t"; done; done
fi
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "toothed drum: $PARTICLES spheres, window of $STEPS steps from t = $START_S s, $REPEATS repeats$([[ $PEER == 1 ]] && echo ", LIGGGHTS bin size $LIGGGHTS_BINSIZE m")"
echo "(particle-steps/s of the window; peak resident memory per particle of the whole process, and the window's own peak in MB)"
table_header
for t in $THREADS; do
  if [[ $PEER == 1 ]]; then
    table_row "flail, $t thread(s)" flail$t peer$t "${paired[$t]}"
    table_row "LIGGGHTS, $t rank(s)" peer$t
  else
    table_row "flail, $t thread(s)" flail$t
  fi
done
if [[ $PEER == 1 ]]; then
  print_paired_and_states LIGGGHTS "$THREADS"
else
  echo "LIGGGHTS not run (PEER=0 or liggghts missing): flail only, no ratio"
  for t in $THREADS; do echo "flail$t start: ${state_start[flail$t]}"; echo "flail$t end:   ${state_end[flail$t]}"; done
fi
