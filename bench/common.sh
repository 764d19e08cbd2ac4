# Shared by run_bench.sh and run_bond_bench.sh (sourced after `work` is set; the caller sets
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
