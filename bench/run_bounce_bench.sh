#!/usr/bin/env bash
# The bounce drop (scenarios/study/bounce.yaml: one full-fidelity glume with its grain, 568
# spheres in one rigid body, dropped 100 mm onto a steel plate) as a benchmark: the whole
# campaign (25 design runs and 5 verification drops) or its first RUNS runs, timed as one
# `flail calibrate` process with JOBS runs at once, REPEATS times. This workload is small and
# dominated by set-up (each process builds the glume and integrates its mass properties once;
# each run builds its rig), so the figures are the process's: wall time, runs per minute,
# particle-steps per second over the whole wall time and over the runs' own wall times (each
# run's rig set-up and output included, the process's one-off set-up not), and the process's
# peak resident memory. No peer runs this problem: what is timed is a calibration campaign
# (the glume built from its template, the rigs, the runs, the fit and the report), which no
# other code does; a rigid clump's contacts against LAMMPS rigid/small are compared by
# run_pile_bench.sh.
#
#   bash bench/run_bounce_bench.sh               # the whole campaign, 1 and 2 jobs, 2 repeats
#   RUNS=2 JOBS=1 REPEATS=1 bash bench/run_bounce_bench.sh   # small, to check the script
set -Eeuo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-all}      # all: the whole campaign (with its verification and report); N: the first N design runs
JOBS=${JOBS:-"1 2"}
REPEATS=${REPEATS:-2}
CAMPAIGN=scenarios/study/bounce.yaml
source bench/common.sh
bench_setup "" flail
[[ -x /usr/bin/time ]] || { echo "$0: needs /usr/bin/time for the peak memory (Debian's 'time': apt-get install time)"; exit 1; }
use_copy_of ./build/release/flail
stop=()
[[ $RUNS == all ]] || stop=(--stop-after-runs "$RUNS")

# One campaign process: run_campaign JOBS -> appends to walls[J], rates[J] (particle-steps/s
# over the wall time), loops[J] (over the runs' own wall times), done_runs, rss_mb[J]. A run
# that did not finish "ok" (diverged, failed) stops the script.
run_campaign() {
  local j=$1 out="$work/campaign" wall_s rss ps loop_s n
  rm -rf "$out"
  /usr/bin/time -f "wall_s %e rss_kb %M" -o "$work/time" "$(fresh_copy)" calibrate "$CAMPAIGN" --out "$out" --jobs "$j" --quiet "${stop[@]}" \
    > "$work/log" 2>&1 || { echo "flail calibrate failed on $j job(s):"; tail -20 "$work/log"; exit 1; }
  wall_s=$(field_of wall_s "$(cat "$work/time")"); rss=$(field_of rss_kb "$(cat "$work/time")")
  # Particle-steps of each run: its spheres (the rig's scenario) times its steps (its last
  # trace row's time over the time step: trace rows are 1 ms apart, so within 0.2 %).
  local r spheres dt t_end loop rows=""
  for r in "$out"/runs/*/; do
    [[ -f $r/result.json ]] || continue
    grep -q '"status": "ok"' "$r/result.json" || {
      echo "flail calibrate: run $r did not finish ok:"; grep -E '"(status|note)"' "$r/result.json"; exit 1; }
    spheres=$(grep -c 'position_m' "$r/scenario.resolved.yaml")
    dt=$(awk '/^  time_step_s:/ {print $2; exit}' "$r/scenario.resolved.yaml")
    t_end=$(tail -1 "$r/trace.csv" | cut -d, -f1)
    loop=$(awk -F': ' '/"wall_time_s"/ {gsub(/[ ,]/, "", $2); print $2}' "$r/result.json")
    [[ $spheres -gt 0 && -n $dt && -n $t_end && -n $loop ]] || { echo "cannot read the size, steps or time of run $r"; exit 1; }
    rows+="$spheres $dt $t_end $loop"$'\n'
  done
  read -r n ps loop_s < <(awk 'NF == 4 {n++; ps += $1 * $3 / $2; loop += $4} END{printf "%d %.6g %.6g\n", n, ps, loop}' <<<"$rows")
  (( n > 0 )) || { echo "flail calibrate left no finished run in $out:"; tail -20 "$work/log"; exit 1; }
  done_runs=$n
  walls[$j]+="$wall_s "
  rates[$j]+="$(awk "BEGIN{printf \"%.4g\", $ps/$wall_s}") "
  loops[$j]+="$(awk "BEGIN{printf \"%.4g\", $ps/$loop_s*$j}") "
  rss_mb[$j]=$(awk "BEGIN{printf \"%.0f\", $rss/1024}")
}

declare -A walls rates loops rss_mb
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for rep in $(seq "$REPEATS"); do for j in $JOBS; do run_campaign "$j"; done; done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "bounce drop: $CAMPAIGN, $done_runs runs per process ($RUNS), $REPEATS repeats"
echo "no peer: a calibration campaign (glume built from its template, rigs, runs, fit, report) is flail's own; flail only, no ratio"
echo "(p-s/s: particle-steps per second over the process's wall time; loop p-s/s: over the runs' own"
echo " wall times, rig set-up included, times the jobs; runs/min from the best wall time)"
printf "%-10s %12s %12s %10s %13s %13s %13s %10s\n" "jobs" "best wall s" "median wall" "runs/min" "best p-s/s" "median p-s/s" "loop p-s/s" "peak MB"
for j in $JOBS; do
  bw=$(tr ' ' '\n' <<<"${walls[$j]}" | grep . | sort -g | head -1)
  printf "%-10s %12s %12s %10.3g %13s %13s %13s %10s\n" "$j" "$bw" "$(median_of "${walls[$j]}")" "$(awk "BEGIN{print 60*$done_runs/$bw}")" \
    "$(best_of "${rates[$j]}")" "$(median_of "${rates[$j]}")" "$(median_of "${loops[$j]}")" "${rss_mb[$j]}"
done
