#!/usr/bin/env bash
# Under mpirun -np 2 against one process: the work queue program,
# psd reproduce lava-world and pointbot --quick (the same tables, the same
# policies), and data-parallel psd train (the same policy and log, bit for
# bit, resumed across a checkpoint).
#   mpi_test.sh PSD MPIEXEC WORK_QUEUE_TEST
set -euo pipefail
psd="$1"
mpiexec="$2"
queue_test="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# root in containers, two ranks on whatever cores there are
mpi=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)
fail() { echo "FAILED: $*"; exit 1; }

"${mpi[@]}" "$queue_test"

# the same files, byte for byte
same() {
  local a="$1" b="$2"; shift 2
  for f in "$@"; do
    cmp -s "$a/$f" "$b/$f" || fail "$f differs between one process and two ranks"
  done
}
# a progress CSV without its time/ columns
untimed() {
  awk -F, '{ out = ""; for (i = 1; i <= NF; i++) { if (NR == 1) keep[i] = ($i !~ /^time\//); if (keep[i]) out = out (out == "" ? "" : ",") $i }; print out }' "$1"
}

# Lava World: splits on the queue
"$psd" reproduce lava-world --quick --out "$tmp/lw1" >/dev/null 2>&1
"${mpi[@]}" "$psd" reproduce lava-world --quick --out "$tmp/lw2" >"$tmp/lw2.log" 2>&1 || { cat "$tmp/lw2.log"; fail "lava-world under mpirun"; }
same "$tmp/lw1" "$tmp/lw2" table1.csv table1.md figure6.csv splits.csv
grep -q "2 MPI ranks" "$tmp/lw2/summary.md" || fail "lava-world summary does not name the ranks"
[ "$(grep -c '^wrote:' "$tmp/lw2.log")" = 1 ] || fail "lava-world: more than one rank reported"
echo "lava-world --quick: the same tables with 1 and 2 ranks"

# Point Bot: seeds on the queue (2 seeds, so each rank runs one)
"$psd" reproduce pointbot --quick --seeds 2 --out "$tmp/pb1" >/dev/null 2>&1
"${mpi[@]}" "$psd" reproduce pointbot --quick --seeds 2 --out "$tmp/pb2" >"$tmp/pb2.log" 2>&1 || { cat "$tmp/pb2.log"; fail "pointbot under mpirun"; }
same "$tmp/pb1" "$tmp/pb2" table2_pointbot.csv table2_pointbot.md table2_pointbot_seed_0.csv table2_pointbot_seed_1.csv \
  psd.json psd_alpha.json gail.json infogail.json seed_1/psd.json seed_1/rail.json seed_1/bc.json
for f in progress_psd.csv seed_1/progress_psd_alpha.csv; do
  cmp -s <(untimed "$tmp/pb1/$f") <(untimed "$tmp/pb2/$f") || fail "$f differs (time columns aside)"
done
echo "pointbot --quick --seeds 2: the same tables and policies with 1 and 2 ranks"

# the readings study: every rank runs every reading (a collective run each), the root alone writes
study=(study table2 --env pointbot --quick --seeds 2 --readings headline,lambda=reciprocal)
"$psd" "${study[@]}" --out "$tmp/st1" >/dev/null 2>&1
timeout 600 "${mpi[@]}" "$psd" "${study[@]}" --out "$tmp/st2" >"$tmp/st2.log" 2>&1 || { cat "$tmp/st2.log"; fail "study under mpirun"; }
same "$tmp/st1" "$tmp/st2" study.csv study_claims.csv headline/table2_pointbot.csv lambda_reciprocal/table2_pointbot.csv
echo "study table2 --quick --seeds 2: the same study with 1 and 2 ranks"

# data-parallel Algorithm 1: each rank collects half of each iteration's rollouts
train=(train --iterations 12 --rollouts 9 --bc-iterations 100 --learn-alpha --seed 3)
"$psd" "${train[@]}" --out "$tmp/t1.json" --log "$tmp/t1.csv" >/dev/null 2>&1
"${mpi[@]}" "$psd" "${train[@]}" --out "$tmp/t2.json" --log "$tmp/t2.csv" >"$tmp/t2.log" 2>&1 || { cat "$tmp/t2.log"; fail "train under mpirun"; }
cmp -s "$tmp/t1.json" "$tmp/t2.json" || fail "train: the policy differs between one process and two ranks"
cmp -s <(untimed "$tmp/t1.csv") <(untimed "$tmp/t2.csv") || fail "train: the log differs (time columns aside)"
# stopped after 6 iterations and resumed from the checkpoint, on two ranks: the same run
short=(train --iterations 6 --rollouts 9 --bc-iterations 100 --learn-alpha --seed 3)
"${mpi[@]}" "$psd" "${short[@]}" --checkpoint "$tmp/ck.json" --checkpoint-every 6 --out "$tmp/t3a.json" >/dev/null 2>&1
[ -f "$tmp/ck.json" ] || fail "train: no checkpoint written"
"${mpi[@]}" "$psd" "${train[@]}" --checkpoint "$tmp/ck.json" --checkpoint-every 6 --resume --out "$tmp/t3.json" \
  --log "$tmp/t3.csv" >/dev/null 2>&1
cmp -s "$tmp/t1.json" "$tmp/t3.json" || fail "train: the resumed policy differs from the uninterrupted one"
cmp -s <(untimed "$tmp/t1.csv") <(untimed "$tmp/t3.csv") || fail "train: the resumed log differs"
echo "train: the same policy and log with 1 and 2 ranks, and resumed from a checkpoint on 2 ranks"
# an error under mpirun ends the whole job with the CLI's status (2: usage), never a hang
set +e
timeout 60 "${mpi[@]}" "$psd" train --resume --iterations 2 --out "$tmp/none.json" >"$tmp/err.log" 2>&1
status=$?
set -e
[ "$status" = 2 ] || { cat "$tmp/err.log"; fail "a usage error under mpirun exited $status, not 2"; }
grep -q "error: --resume needs --checkpoint" "$tmp/err.log" || fail "the usage error's message is missing"
[ ! -e "$tmp/none.json" ] || fail "a failed run wrote its output"
echo "a usage error under mpirun: exit 2, no output"
echo "mpi test: passed"
