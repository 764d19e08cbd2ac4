#!/usr/bin/env bash
# The threshing workloads as benchmarks: a window of STEPS steps of the workstation threshing
# bench (scenarios/threshing/workstation.yaml: coarse plants with rigid grains and half glumes,
# toothed drum, concave) or of the paper-scale run (scenarios/threshing/paper.yaml: full
# plants, the study model: rigid grains and half glumes) with PLANTS plants, or of the earlier
# paper-scale run with bonded glumes (WORKLOAD=paper-bonded, paper-bonded.yaml). MODEL=study
# (the workstation's default) sets the study model (time step 2.5 us, member_damping shared,
# glume and grain G = 10 MPa); MODEL=scenario (the paper runs' default) keeps the scenario
# file's own numerics (paper.yaml has the study model already; the full-fidelity bonded
# glumes of paper-bonded.yaml diverge at the study's step, measured: 1 plant, t = 13.8 ms,
# overlap 2.76 R, its header gives the reason). The run is warmed up once until every plant has
# been fed and t = START_S (every plant has reached the drum: fed at 12 kg/s, they reach it
# about 10 ms after they are placed), its state kept (bench/common.sh
# prepare_state), and each timed window starts from that state: set-up and feeding excluded.
# Prints particle-steps per second, the window's wall time and the peak resident memory (whole
# process and the window's own), on 1 and 2 threads. No peer runs this problem: no open DEM
# code builds flail's wheat plants (bonded stem, rachis and glumes, rigid grains and half
# glumes from the plant templates), so flail's numbers are printed alone (bench/README.md
# "Study workloads" compares its parts: the drum of spheres with LIGGGHTS, the rigid clumps
# with LAMMPS).
#
#   bash bench/run_threshing_bench.sh                              # workstation, 20 plants (73 140 spheres), 400 steps from 15 ms
#   WORKLOAD=paper bash bench/run_threshing_bench.sh               # paper scale, 100 plants (1.6 M spheres), 300 steps from 25 ms
#   WORKLOAD=paper-bonded bash bench/run_threshing_bench.sh        # the same with bonded glumes and grains
#   PLANTS=2 STEPS=100 REPEATS=2 bash bench/run_threshing_bench.sh # small, to check the script
set -Eeuo pipefail
cd "$(dirname "$0")/.."
WORKLOAD=${WORKLOAD:-workstation}
case $WORKLOAD in
  workstation) SOURCE=scenarios/threshing/workstation.yaml; PLANTS=${PLANTS:-20}; STEPS=${STEPS:-400}; START_S=${START_S:-0.015}; MODEL=${MODEL:-study} ;;
  paper) SOURCE=scenarios/threshing/paper.yaml; PLANTS=${PLANTS:-100}; STEPS=${STEPS:-300}; START_S=${START_S:-0.025}; MODEL=${MODEL:-scenario} ;;
  paper-bonded) SOURCE=scenarios/threshing/paper-bonded.yaml; PLANTS=${PLANTS:-100}; STEPS=${STEPS:-300}; START_S=${START_S:-0.025}; MODEL=${MODEL:-scenario} ;;
  *) echo "$0: WORKLOAD must be workstation, paper or paper-bonded, not '$WORKLOAD'"; exit 1 ;;
esac
REPEATS=${REPEATS:-3}
THREADS=${THREADS:-"1 2"}
source bench/common.sh
bench_setup "" flail_workload_bench
use_copy_of ./build/release/flail_workload_bench

# The plant count and (MODEL=study) the study model, set in a copy of the scenario; each edit
# is checked.
scenario="$work/$WORKLOAD.yaml"
edits=(-e "s/^    plants: [0-9]*\$/    plants: $PLANTS/")
checks=("^    plants: $PLANTS\$")
case $MODEL in
  study)
    edits+=(-e 's/^time: {duration_s: \([0-9.e-]*\), rayleigh_fraction: [0-9.]*}$/time: {duration_s: \1, time_step_s: 2.5e-6}\ncontact: {member_damping: shared}/'
            -e '/name: glume\|name: grain/s/shear_modulus_pa: [0-9.e]*}/shear_modulus_pa: 1.0e7}/')
    checks+=("time_step_s: 2.5e-6" "member_damping: shared" "name: glume, .*shear_modulus_pa: 1.0e7" "name: grain, .*shear_modulus_pa: 1.0e7") ;;
  scenario) ;;
  *) echo "$0: MODEL must be study or scenario, not '$MODEL'"; exit 1 ;;
esac
sed "${edits[@]}" "$SOURCE" > "$scenario"
for edit in "${checks[@]}"; do
  grep -q "$edit" "$scenario" || { echo "$0: could not set '$edit' in a copy of $SOURCE (has its layout changed?)"; exit 1; }
done

prepare_state "$WORKLOAD-$MODEL-$PLANTS" "$scenario" -- --until-fed --start-s "$START_S"
declare -A runs last wall mem wmem particles state_start state_end
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for rep in $(seq "$REPEATS"); do
  for t in $THREADS; do run_window flail$t "$t" "$scenario" --load-state "$state" --steps "$STEPS"; done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "$WORKLOAD threshing, $PLANTS plants, $MODEL model, window of $STEPS steps from t = $START_S s, $REPEATS repeats"
echo "no peer: no open DEM code builds flail's wheat plants (bonded organs, rigid grains and half glumes), so flail only, no ratio"
echo "(the drum of spheres is compared with LIGGGHTS in run_drum_bench.sh, the rigid clumps with LAMMPS in run_pile_bench.sh)"
echo "(particle-steps/s of the window; peak resident memory per particle of the whole process, and the window's own peak in MB)"
table_header
for t in $THREADS; do table_row "flail, $t thread(s)" flail$t; done
for t in $THREADS; do
  awk -v b="${mem[flail$t]}" -v n="${particles[flail$t]}" -v w="${wmem[flail$t]}" -v t="$t" \
    'BEGIN{printf "peak resident memory, %s thread(s): %.0f MB whole process, %s MB in the window\n", t, b * n / 1048576, w}'
done
echo
echo "state at the start and end of the window (last repeat):"
for t in $THREADS; do
  echo "flail$t start: ${state_start[flail$t]}"
  echo "flail$t end:   ${state_end[flail$t]}"
done
