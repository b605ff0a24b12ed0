#!/usr/bin/env bash
# A Point Bot sweep under mpirun -np 2, stopped part way by SIGTERM to the
# job, then resumed from its checkpoints twice: under mpirun -np 2 and in one
# process. Both give the tables and policies of a sweep never stopped, byte
# for byte (the progress logs too, their time columns aside).
#   mpi_resume_test.sh PSD MPIEXEC
set -euo pipefail
psd="$1"
mpiexec="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mpi=("$mpiexec" --allow-run-as-root --oversubscribe -np 2)
fail() { echo "FAILED: $*"; exit 1; }
# a progress CSV without its time columns (time/... in PSD logs, seconds in GAIL's)
untimed() {
  awk -F, '{ out = ""; for (i = 1; i <= NF; i++) { if (NR == 1) keep[i] = ($i !~ /^time\// && $i != "seconds"); if (keep[i]) out = out (out == "" ? "" : ",") $i }; print out }' "$1"
}
# budgets past the checkpoint cadence (PSD runs every 100 iterations, GAIL every 50)
sweep=(reproduce pointbot --seeds 2 --iterations 150 --alpha-iterations 150 --gail-iterations 60 --eval-rollouts 60 --weights 100)
"${mpi[@]}" "$psd" "${sweep[@]}" --out "$tmp/straight" >"$tmp/straight.log" 2>&1 || { cat "$tmp/straight.log"; fail "the uninterrupted sweep"; }

"${mpi[@]}" "$psd" "${sweep[@]}" --out "$tmp/cut" >"$tmp/cut.log" 2>&1 &
job=$!
# stop the job once a checkpoint is on disk in the shared output folder
for _ in $(seq 1200); do
  compgen -G "$tmp/cut/checkpoints/psd*.json" >/dev/null && break
  compgen -G "$tmp/cut/seed_1/checkpoints/psd*.json" >/dev/null && break
  sleep 0.05
done
kill -TERM "$job" 2>/dev/null || fail "the sweep ended before it could be stopped"
wait "$job" && fail "the stopped sweep exited 0" || true
[ ! -e "$tmp/cut/table2_pointbot.csv" ] || fail "the sweep was stopped too late to test anything"
ls "$tmp"/cut/checkpoints/*.json "$tmp"/cut/seed_1/checkpoints/*.json 2>/dev/null | sed "s|$tmp/cut/|  checkpoint at the stop: |"
cp -r "$tmp/cut" "$tmp/cut1"
cp -r "$tmp/cut" "$tmp/bad"

# the resume reads those checkpoints: one cut in half fails the whole job
# with exit 2 and a message naming it, wherever its unit runs, and no table
for f in "$tmp"/bad/checkpoints/*.json "$tmp"/bad/seed_1/checkpoints/*.json; do
  [ -e "$f" ] || continue  # a seed may have none yet when the stop came early (a loaded machine)
  head -c "$(($(stat -c %s "$f") / 2))" "$f" >"$f.half" && mv "$f.half" "$f"
done
set +e
timeout 600 "${mpi[@]}" "$psd" "${sweep[@]}" --out "$tmp/bad" --resume >"$tmp/bad.log" 2>&1
status=$?
set -e
[ "$status" = 2 ] || { cat "$tmp/bad.log"; fail "resuming from truncated checkpoints exited $status, not 2"; }
grep -q "error: .*checkpoints/.*\.json" "$tmp/bad.log" || { cat "$tmp/bad.log"; fail "the error does not name the checkpoint"; }
[ ! -e "$tmp/bad/table2_pointbot.csv" ] || fail "a failed resume wrote the table"

"${mpi[@]}" "$psd" "${sweep[@]}" --out "$tmp/cut" --resume >"$tmp/resume2.log" 2>&1 || { cat "$tmp/resume2.log"; fail "resumed under mpirun"; }
"$psd" "${sweep[@]}" --out "$tmp/cut1" --resume >"$tmp/resume1.log" 2>&1 || { cat "$tmp/resume1.log"; fail "resumed in one process"; }
for run in cut cut1; do
  for f in table2_pointbot.csv table2_pointbot.md table2_pointbot_seed_0.csv table2_pointbot_seed_1.csv psd.json psd_alpha.json \
    subdominance.json gail.json rail.json infogail.json bc.json seed_1/psd.json seed_1/psd_alpha_descent.json seed_1/gail.json; do
    cmp -s "$tmp/straight/$f" "$tmp/$run/$f" || fail "$run: $f differs from the uninterrupted sweep's"
  done
  for f in progress_psd.csv progress_gail.csv seed_1/progress_psd_alpha.csv seed_1/progress_infogail_avoid.csv; do
    untimed "$tmp/straight/$f" >"$tmp/a.csv"
    untimed "$tmp/$run/$f" >"$tmp/b.csv"
    [ "$(wc -l <"$tmp/a.csv")" -gt 50 ] || fail "$f: too short to compare"
    cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "$run: $f differs (time columns aside)"
  done
done
echo "mpi resume test: passed (stopped by SIGTERM, resumed under mpirun -np 2 and in one process)"
