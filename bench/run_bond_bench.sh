#!/usr/bin/env bash
# Side-by-side bonded benchmark: the same bonded fibres falling into a box in flail and in
# LAMMPS 20220106 (Debian's `lammps`), on 1 thread / 1 rank and 2 threads / 2 MPI ranks.
# Prints particle-steps and bond-steps per second (time loop only, set-up excluded in both),
# the flail / LAMMPS ratio, peak memory per particle, and the state of both runs at the start
# and end of the timed loop (intact bonds, heights, bond lengths, energies) so that one can
# see both codes ran the same bonded problem. Model mapping: bench/README.md.
#
#   bash bench/run_bond_bench.sh                     # 1000 fibres x 20 spheres, 1000 steps, best of 3
#   FIBRES=250 STEPS=2000 REPEATS=5 bash bench/run_bond_bench.sh
#   THREADS="1" bash bench/run_bond_bench.sh          # 1 thread / 1 rank only
set -euo pipefail
cd "$(dirname "$0")/.."
FIBRES=${FIBRES:-1000}
PER_FIBRE=${PER_FIBRE:-20}
STEPS=${STEPS:-1000}
REPEATS=${REPEATS:-3}   # best of REPEATS runs for each code (the machine may be shared)
THREADS=${THREADS:-"1 2"}
BUILD_JOBS=${BUILD_JOBS:-2}
FLAIL_WITH_LAMMPS=1 bash scripts/install-deps.sh >/dev/null
cmake --preset release >/dev/null
cmake --build --preset release --target flail_bond_bench -j "$BUILD_JOBS" >/dev/null
bench=./build/release/flail_bond_bench
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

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
  out=$($bench "${args[@]}" --steps "$STEPS" --threads "$t")
  p=$(sed -nE 's/.*particle_steps_per_s ([^ ]+).*/\1/p' <<<"$out")
  if awk "BEGIN{exit !($p > ${pps[$key]})}"; then
    pps[$key]=$p
    bps[$key]=$(sed -nE 's/.*bond_steps_per_s ([^ ]+).*/\1/p' <<<"$out")
  fi
  mem[$key]=$(sed -nE 's/.*peak_rss_bytes_per_particle ([^ ]+).*/\1/p' <<<"$out")
  state_start[$key]=$(grep '^state start' <<<"$out" | cut -d' ' -f3-)
  state_end[$key]=$(grep '^state end' <<<"$out" | cut -d' ' -f3-)
}

run_lammps() {  # ranks
  local np=$1 key=lammps$1 loop p rss rows
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$np" \
     /usr/bin/time -f "rss_kb %M" lmp -in in.fibres -var steps "$STEPS" -log "log.$np" -echo none -screen none \
     > "out.$np" 2> "err.$np") || {
    echo "LAMMPS failed on $np ranks:"; tail -20 "$work/log.$np" "$work/out.$np" "$work/err.$np"; exit 1; }
  loop=$(grep -E "^Loop time of" "$work/log.$np" | tail -1 | awk '{print $4}')
  p=$(awk "BEGIN{printf \"%.4g\", $natoms*$STEPS/$loop}")
  if awk "BEGIN{exit !($p > ${pps[$key]})}"; then
    pps[$key]=$p
    bps[$key]=$(awk "BEGIN{printf \"%.4g\", $nbonds*$STEPS/$loop}")
  fi
  rss=$(grep -E "^rss_kb" "$work/err.$np" | awk '{s+=$2} END{print s}')
  mem[$key]=$(awk "BEGIN{printf \"%.0f\", $rss*1024/$natoms}")
  # Thermo rows of the timed run (the second): the first is its start, the last its end.
  rows=$(awk '/^ *Step +Atoms/ {n++; on = 1; next} /^Loop time/ {on = 0} on && n == 2 && NF == 9 && $1 ~ /^[0-9]+$/' "$work/log.$np")
  state_start[$key]=$(lammps_state "$radius" "$(head -1 <<<"$rows")")
  state_end[$key]=$(lammps_state "$radius" "$(tail -1 <<<"$rows")")
}

declare -A pps bps mem state_start state_end
for t in $THREADS; do pps[flail$t]=0; pps[lammps$t]=0; done
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
# Interleaved (flail, LAMMPS, flail, ...) so that both codes see the same machine load.
for rep in $(seq "$REPEATS"); do
  for t in $THREADS; do
    run_flail "$t"
    run_lammps "$t"
  done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "$natoms spheres, $nbonds bonds, $STEPS steps, best of $REPEATS"
printf "%-22s %16s %16s %10s %16s\n" "code" "particle-steps/s" "bond-steps/s" "ratio" "peak B/particle"
for t in $THREADS; do
  ratio=$(awk "BEGIN{printf \"%.2f\", ${pps[flail$t]}/${pps[lammps$t]}}")
  printf "%-22s %16s %16s %10s %16s\n" "flail $t thread(s)" "${pps[flail$t]}" "${bps[flail$t]}" "${ratio}x" "${mem[flail$t]}"
  printf "%-22s %16s %16s %10s %16s\n" "LAMMPS $t rank(s)" "${pps[lammps$t]}" "${bps[lammps$t]}" "1.00x" "${mem[lammps$t]}"
done
echo
echo "state at the start and end of the timed loop (last repeat):"
for t in $THREADS; do
  for code in flail lammps; do
    echo "$code $t start: ${state_start[$code$t]}"
    echo "$code $t end:   ${state_end[$code$t]}"
  done
done
