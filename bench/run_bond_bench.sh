#!/usr/bin/env bash
# Side-by-side bonded benchmark: the same bonded fibres falling into a box in flail and in
# LAMMPS 20220106 (Debian's `lammps`), on 1 thread / 1 rank and 2 threads / 2 MPI ranks.
# Prints particle-steps and bond-steps per second (time loop only, set-up excluded in both),
# the flail / LAMMPS ratio, peak memory per particle, and the state of both runs at the start
# and end of the timed loop (intact bonds, heights, bond lengths, energies) so that one can
# see both codes ran the same bonded problem. Model mapping: bench/README.md.
#
#   bash bench/run_bond_bench.sh                     # 1000 fibres x 20 spheres, 1000 steps, 4 repeats
#   FIBRES=250 STEPS=2000 REPEATS=5 bash bench/run_bond_bench.sh
#   THREADS="1" bash bench/run_bond_bench.sh          # 1 thread / 1 rank only
set -Eeuo pipefail
cd "$(dirname "$0")/.."
FIBRES=${FIBRES:-1000}
PER_FIBRE=${PER_FIBRE:-20}
STEPS=${STEPS:-1000}
REPEATS=${REPEATS:-4}   # runs of each code; best and median reported (the machine may be shared)
THREADS=${THREADS:-"1 2"}
BUILD_JOBS=${BUILD_JOBS:-2}
FLAIL_WITH_LAMMPS=1 bash scripts/install-deps.sh >/dev/null
cmake --preset release >/dev/null
cmake --build --preset release --target flail_bond_bench -j "$BUILD_JOBS" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source bench/common.sh
use_copy_of ./build/release/flail_bond_bench

args=(--fibres "$FIBRES" --spheres-per-fibre "$PER_FIBRE")
echo "problem: $($bench "${args[@]}" --print-problem)"
$bench "${args[@]}" --write-lammps "$work"
natoms=$(awk '/ atoms$/ {print $1; exit}' "$work/data.fibres")
nbonds=$(awk '/ bonds$/ {print $1; exit}' "$work/data.fibres")

# LAMMPS thermo columns: Step Atoms Bonds KinEng E_bond v_zmean v_zmin c_bmin c_bmax.
lammps_state() {  # radius, log line -> the fields of flail's state line
  awk '{printf "intact_bonds %s z_mean_m %.6e z_lowest_m %.6e bond_min_m %.6e bond_max_m %.6e kinetic_j %.6e bond_energy_j %.6e",
        $3, $6, $7 - r, $8, $9, $4, $5}' r="$1" <<<"$2"
}
radius=$(awk '/^1 1 / {print $6 / 2; exit}' "$work/data.fibres")

run_flail() {  # threads
  local t=$1 key=flail$1 out p
  out=$("$(fresh_copy)" "${args[@]}" --steps "$STEPS" --threads "$t") || {
    echo "flail_bond_bench failed (exit $?) on $t thread(s):"; echo "$out" | tail -20; exit 1; }
  p=$(sed -nE 's/.*particle_steps_per_s ([^ ]+).*/\1/p' <<<"$out")
  runs[$key]+="$p "
  last[$key]=$p
  mem[$key]=$(sed -nE 's/.*peak_rss_bytes_per_particle ([^ ]+).*/\1/p' <<<"$out")
  state_start[$key]=$(grep '^state start' <<<"$out" | cut -d' ' -f3-)
  state_end[$key]=$(grep '^state end' <<<"$out" | cut -d' ' -f3-)
}

run_lammps() {  # ranks
  local np=$1 key=lammps$1 p rows
  run_peer LAMMPS "$np" lmp -in in.fibres -var steps "$STEPS" -log "log.$np" -echo none -screen none
  p=$(awk "BEGIN{printf \"%.4g\", $natoms*$STEPS/$peer_loop}")
  runs[$key]+="$p "
  last[$key]=$p
  mem[$key]=$(awk "BEGIN{printf \"%.0f\", $peer_rss_kb*1024/$natoms}")
  # Thermo rows of the timed run (the second): the first is its start, the last its end.
  rows=$(awk '/^ *Step +Atoms/ {n++; on = 1; next} /^Loop time/ {on = 0} on && n == 2 && NF == 9 && $1 ~ /^[0-9]+$/' "$work/log.$np")
  state_start[$key]=$(lammps_state "$radius" "$(head -1 <<<"$rows")")
  state_end[$key]=$(lammps_state "$radius" "$(tail -1 <<<"$rows")")
}

declare -A runs last mem state_start state_end paired
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
# Interleaved, and in alternating order (flail first in odd repeats, LAMMPS first in even ones:
# on this VM the second of two back-to-back runs is a few per cent slower on average), so that
# both codes see the same machine load. Each repeat also gives a paired ratio of two runs made
# a few seconds apart, the estimate least moved by the VM's slow spells.
for rep in $(seq "$REPEATS"); do
  for t in $THREADS; do
    if (( rep % 2 )); then run_flail "$t"; run_lammps "$t"; else run_lammps "$t"; run_flail "$t"; fi
    paired[$t]+="$(awk "BEGIN{printf \"%.3f\", ${last[flail$t]}/${last[lammps$t]}}") "
  done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "$natoms spheres, $nbonds bonds, $STEPS steps, $REPEATS repeats (bond-steps/s = particle-steps/s x bonds per particle)"
printf "%-20s %13s %13s %14s %11s %11s %14s %16s\n" "code" "best p-s/s" "median p-s/s" "best bond-s/s" "ratio best" "ratio med." "paired ratios" "peak B/particle"
for t in $THREADS; do
  for code in flail lammps; do
    key=$code$t
    b=$(best_of "${runs[$key]}"); m=$(median_of "${runs[$key]}")
    bb=$(awk "BEGIN{printf \"%.4g\", $b*$nbonds/$natoms}")
    if [[ $code == flail ]]; then
      lb=$(best_of "${runs[lammps$t]}"); lm=$(median_of "${runs[lammps$t]}")
      rb=$(awk "BEGIN{printf \"%.2fx\", $b/$lb}"); rm=$(awk "BEGIN{printf \"%.2fx\", $m/$lm}")
      pr=$(range_of "${paired[$t]}")
      name="flail $t thread(s)"
    else
      rb=1.00x; rm=1.00x; pr=""; name="LAMMPS $t rank(s)"
    fi
    printf "%-20s %13s %13s %14s %11s %11s %14s %16s\n" "$name" "$b" "$m" "$bb" "$rb" "$rm" "$pr" "${mem[$key]}"
  done
done
for t in $THREADS; do echo "paired ratios, $t core(s): ${paired[$t]}"; done
echo
echo "state at the start and end of the timed loop (last repeat):"
for t in $THREADS; do
  for code in flail lammps; do
    echo "$code $t start: ${state_start[$code$t]}"
    echo "$code $t end:   ${state_end[$code$t]}"
  done
done
