#!/usr/bin/env bash
# The half-glume pile of the accumulation rig (scenarios/study/accumulation-steepest-ascent.yaml:
# coarse half glumes, each a rigid body of 60 spheres, falling into a cylinder on a plate) as a
# benchmark: a fixed window of STEPS steps from the pile at t = START_S, in flail's study model
# (member_damping shared) and, side by side with LAMMPS 20220106 (`fix rigid/small` with
# `pair_style granular`) from the identical state, in the model LAMMPS has (member_damping
# body: a member's contact damped with its body's mass). Prints particle-steps per second,
# the window's wall time, peak memory, the flail / LAMMPS ratios and the state of both runs at
# the start and end of the window. Without LAMMPS (`lmp`) it says so and times flail only.
# Mapping and caveats: bench/README.md "Study workloads".
#
#   bash bench/run_pile_bench.sh                      # 300 half glumes (18 000 spheres), window at 0.2 s, 1000 steps
#   SPECIMENS=40 START_S=0.08 STEPS=300 REPEATS=2 bash bench/run_pile_bench.sh   # small, to check the script
#   PEER=0 bash bench/run_pile_bench.sh               # flail's study model only
set -Eeuo pipefail
cd "$(dirname "$0")/.."
SPECIMENS=${SPECIMENS:-300}
START_S=${START_S:-0.2}     # the window starts here (the rig lifts its cylinder at settle_time_s, 1.5 s)
STEPS=${STEPS:-1000}
REPEATS=${REPEATS:-3}
THREADS=${THREADS:-"1 2"}
PEER=${PEER:-1}
CAMPAIGN=scenarios/study/accumulation-steepest-ascent.yaml
[[ -f $CAMPAIGN ]] || { echo "$0: $CAMPAIGN is missing"; exit 1; }
source bench/common.sh
bench_setup "FLAIL_WITH_LAMMPS=1" flail flail_workload_bench
use_copy_of ./build/release/flail_workload_bench

# The rig's scenario (its first design point) with SPECIMENS half glumes, and the same with
# the damping LAMMPS has.
sed "s/^  specimens: [0-9]*$/  specimens: $SPECIMENS/" "$CAMPAIGN" > "$work/campaign.yaml"
grep -q "^  specimens: $SPECIMENS$" "$work/campaign.yaml" || { echo "$0: no 'specimens:' line to set in $CAMPAIGN"; exit 1; }
./build/release/flail calibrate "$work/campaign.yaml" --print-scenario > "$work/pile.yaml"
sed 's/member_damping: shared/member_damping: body/' "$work/pile.yaml" > "$work/pile-body.yaml"
grep -q "member_damping: body" "$work/pile-body.yaml" || { echo "$0: the rig's scenario has no member_damping: shared"; exit 1; }

[[ $PEER == 1 ]] && ! peer_available LAMMPS lmp && PEER=0
prepare_state pile "$work/pile.yaml" -- --start-s "$START_S"
study_state=$state
if [[ $PEER == 1 ]]; then
  prepare_state pile-body "$work/pile-body.yaml" -- --start-s "$START_S"
  body_state=$state
  $bench "$work/pile-body.yaml" --load-state "$body_state" --write-lammps-pile "$work" >/dev/null
  natoms=$(awk '/ atoms$/ {print $1; exit}' "$work/data.pile")
fi
declare -A runs last wall mem wmem particles state_start state_end paired
run_study() { run_window study$1 "$1" "$work/pile.yaml" --load-state "$study_state" --steps "$STEPS"; }

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ $PEER == 1 ]]; then
  run_flail() { run_window flail$1 "$1" "$work/pile-body.yaml" --load-state "$body_state" --steps "$STEPS"; }
  run_lammps() {
    run_peer_window peer$1 LAMMPS "$1" "$natoms" "$STEPS" lmp -in in.pile -var steps "$STEPS" -log "log.$1" -echo none -screen none
    local rows fmt='{printf "step %s kinetic_translational_j %.6e kinetic_rotational_j %.6e z_mean_m %.6e z_lowest_centre_m %.6e", $1, $3, $4, $5, $6}'
    rows=$(peer_thermo_rows "$1")  # Step Atoms c_ket c_ker v_zmean v_zmin
    state_start[peer$1]=$(head -1 <<<"$rows" | awk "$fmt")
    state_end[peer$1]=$(tail -1 <<<"$rows" | awk "$fmt")
  }
  interleave "$REPEATS" "$THREADS" run_flail run_lammps
fi
for rep in $(seq "$REPEATS"); do for t in $THREADS; do run_study "$t"; done; done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "half-glume pile: $SPECIMENS rigid half glumes, window of $STEPS steps from t = $START_S s, $REPEATS repeats"
echo "(particle-steps/s of the window; peak resident memory per particle of the whole process, and the window's own peak in MB)"
table_header
for t in $THREADS; do
  table_row "flail study model, $t thr." study$t "$([[ $PEER == 1 ]] && echo peer$t)"
  if [[ $PEER == 1 ]]; then
    table_row "flail body damping, $t thr." flail$t peer$t "${paired[$t]}"
    table_row "LAMMPS rigid/small, $t rank(s)" peer$t
  fi
done
if [[ $PEER == 1 ]]; then
  print_paired_and_states "LAMMPS (flail with body damping)" "$THREADS"
else
  echo "LAMMPS not run (PEER=0 or lmp missing): flail's study model only, no ratio"
fi
