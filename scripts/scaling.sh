#!/usr/bin/env bash
# The measurements of docs/scaling.md: one process against mpirun -np 2 on
# this machine, for the two kinds of work that MPI spreads (sweeps on the
# work queue, data-parallel Algorithm 1), and the time shares of psd train
# that the speedup model uses. Writes results/scaling/scaling.csv and
# results/scaling/train_*.csv (the per-iteration logs).
#   scripts/scaling.sh [build folder]
set -euo pipefail
build="${1:-build}"
psd="$build/bin/psd"
out=results/scaling
mkdir -p "$out"
mpi=(mpirun --allow-run-as-root --oversubscribe)
csv="$out/scaling.csv"
echo "job,processes,threads_per_process,seconds" >"$csv"

timed() {  # timed JOB PROCESSES THREADS CMD...
  local job=$1 procs=$2 threads=$3
  shift 3
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  local s
  s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  echo "$job,$procs,$threads,$s" | tee -a "$csv"
}

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# sweeps: Lava World's 100 splits, Point Bot's seeds (--quick budgets)
timed lava-world-100-splits 1 1 "$psd" reproduce lava-world --jobs 1 --out "$tmp/a"
timed lava-world-100-splits 1 2 "$psd" reproduce lava-world --jobs 2 --out "$tmp/b"
timed lava-world-100-splits 2 1 "${mpi[@]}" -np 2 "$psd" reproduce lava-world --out "$tmp/c"
timed pointbot-quick-1-seed 1 1 "$psd" reproduce pointbot --quick --seeds 1 --jobs 1 --out "$tmp/d1a"
for seeds in 1 2 4; do
  timed "pointbot-quick-${seeds}-seeds" 1 2 "$psd" reproduce pointbot --quick --seeds $seeds --jobs 2 --out "$tmp/d$seeds"
  timed "pointbot-quick-${seeds}-seeds" 2 1 "${mpi[@]}" -np 2 "$psd" reproduce pointbot --quick --seeds $seeds --out "$tmp/e$seeds"
done

# data-parallel Algorithm 1: the same run on 1 and 2 ranks, with its time shares
"$psd" reproduce pointbot --quick --seeds 1 --out "$tmp/pb" >/dev/null 2>&1  # bc.json to start from
for rollouts in 30 240; do
  for np in 1 2; do
    log="$out/train_pointbot_r${rollouts}_np${np}.csv"
    if [ $np = 1 ]; then
      timed "train-pointbot-100-iterations-${rollouts}-rollouts" 1 1 "$psd" train --init "$tmp/pb/bc.json" --iterations 100 \
        --rollouts $rollouts --out "$tmp/t.json" --log "$log"
    else
      timed "train-pointbot-100-iterations-${rollouts}-rollouts" 2 1 "${mpi[@]}" -np 2 "$psd" train --init "$tmp/pb/bc.json" \
        --iterations 100 --rollouts $rollouts --out "$tmp/t.json" --log "$log"
    fi
  done
done
if [ -s data/reacher/demos.csv ]; then  # psd built with MuJoCo
  for np in 1 2; do
    log="$out/train_reacher_r30_np${np}.csv"
    if [ $np = 1 ]; then
      timed train-reacher-30-iterations-30-rollouts 1 1 "$psd" train --env reacher --bc-iterations 300 --iterations 30 --out "$tmp/r.json" --log "$log"
    else
      timed train-reacher-30-iterations-30-rollouts 2 1 "${mpi[@]}" -np 2 "$psd" train --env reacher --bc-iterations 300 \
        --iterations 30 --out "$tmp/r.json" --log "$log"
    fi
  done
fi

# time shares per iteration (mean seconds) from the logs
echo "log,iterations,rollout_s,matching_s,update_s,communication_s"
for f in "$out"/train_*.csv; do
  awk -F, -v name="$(basename "$f")" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { n++; r += $col["time/rollout"]; m += $col["time/matching"]; u += $col["time/update"]; c += $col["time/communication"] }
    END { printf "%s,%d,%.5f,%.5f,%.5f,%.5f\n", name, n, r / n, m / n, u / n, c / n }' "$f"
done | tee "$out/time_shares.csv"
