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
# Say where and why the script stops, should any command fail (a silent stop was seen twice).
trap 'echo "$0: stopped at line $LINENO: \"$BASH_COMMAND\" failed (exit $?)" >&2' ERR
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
# Run copies, as an installed binary is, and a new copy for every timed run: on this VM a
# binary fresh from the linker ran 20-25 % slower on 2 threads than a byte-identical copy,
# and two copies of one binary differed by up to 20 % on 2 threads, steadily over minutes
# (where the file's pages land; bench/README.md, eighth round). A copy per run samples that
# instead of fixing one draw for the whole pass. The peer runs from its Debian package.
cp ./build/release/flail_bond_bench "$work/flail_bond_bench"
bench="$work/flail_bond_bench"
fresh_copy() { rm -f "$work/flail_bond_bench.run"; cp "$bench" "$work/flail_bond_bench.run"; echo "$work/flail_bond_bench.run"; }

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
  local np=$1 key=lammps$1 loop p rss rows
  rm -f "$work"/rss.*
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$np" \
     sh -c 'exec /usr/bin/time -f "rss_kb %M" -o "rss.$OMPI_COMM_WORLD_RANK" lmp -in in.fibres -var steps "$1" -log "log.$0" -echo none -screen none' "$np" "$STEPS" \
     > "out.$np" 2> "err.$np") || {
    echo "LAMMPS failed on $np ranks:"; tail -20 "$work/log.$np" "$work/out.$np" "$work/err.$np"; exit 1; }
  loop=$(grep -E "^Loop time of" "$work/log.$np" | tail -1 | awk '{print $4}') || true
  if [[ -z "$loop" ]]; then
    echo "no loop time in the peer's log on $np rank(s):"; tail -20 "$work/log.$np" "$work/out.$np" "$work/err.$np"; exit 1
  fi
  p=$(awk "BEGIN{printf \"%.4g\", $natoms*$STEPS/$loop}")
  runs[$key]+="$p "
  last[$key]=$p
  # One file per rank (the ranks' /usr/bin/time lines used to interleave in one stderr).
  rss=$(cat "$work"/rss.* 2>/dev/null | awk '/^rss_kb/ {s += $2; k++} END{if (k) print s}') || true
  if [[ -z "$rss" || "$rss" == 0 ]]; then
    echo "no peak memory from /usr/bin/time on $np rank(s):"; tail -5 "$work"/rss.* "$work/err.$np"; exit 1
  fi
  mem[$key]=$(awk "BEGIN{printf \"%.0f\", $rss*1024/$natoms}")
  # Thermo rows of the timed run (the second): the first is its start, the last its end.
  rows=$(awk '/^ *Step +Atoms/ {n++; on = 1; next} /^Loop time/ {on = 0} on && n == 2 && NF == 9 && $1 ~ /^[0-9]+$/' "$work/log.$np")
  state_start[$key]=$(lammps_state "$radius" "$(head -1 <<<"$rows")")
  state_end[$key]=$(lammps_state "$radius" "$(tail -1 <<<"$rows")")
}

# Statistics of a list of numbers: best (largest), median.
best_of() { tr ' ' '\n' <<<"$1" | grep . | sort -g | tail -1; }
median_of() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{v[NR] = $1} END{printf "%.4g\n", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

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
      pr=$(tr ' ' '\n' <<<"${paired[$t]}" | grep . | sort -g | awk 'NR == 1 {lo = $1} {hi = $1} END{printf "%.2f-%.2f", lo, hi}')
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
