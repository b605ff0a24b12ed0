#!/usr/bin/env bash
# psd generate reacher stopped by SIGTERM while its SAC experts train, then
# run again with --resume: the experts and the demonstrations are the same
# files, byte for byte, as those of a run never stopped.
#   sac_resume_test.sh PSD
set -euo pipefail
psd="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
gen=(generate reacher --expert-steps 3000 --checkpoint-every 500 --seed 11)
"$psd" "${gen[@]}" --out "$tmp/straight" >/dev/null 2>&1 || fail "the uninterrupted run"

"$psd" "${gen[@]}" --out "$tmp/cut" >"$tmp/cut.log" 2>&1 &
pid=$!
# stop it while the red expert trains, past its checkpoint at step 1500 (the
# checkpoint is written before the progress line that reports the step)
for _ in $(seq 1200); do
  grep -aq 'SAC expert red: 1500/' "$tmp/cut.log" && break
  sleep 0.05
done
kill -TERM "$pid" 2>/dev/null || fail "the run ended before it could be stopped"
wait "$pid" && fail "the stopped run exited 0" || true
[ ! -e "$tmp/cut/expert_yellow.json" ] || fail "the run was stopped too late to test anything"
[ ! -e "$tmp/cut/demos.csv" ] || fail "the stopped run wrote demonstrations"

"$psd" "${gen[@]}" --out "$tmp/cut" --resume >"$tmp/resume.log" 2>&1 || { cat "$tmp/resume.log"; fail "the resumed run"; }
for f in expert_red.json expert_yellow.json expert_final_distances.csv demos.csv demos_steps.csv demos_withheld.csv; do
  cmp -s "$tmp/straight/$f" "$tmp/cut/$f" || fail "$f differs between the stopped-and-resumed run and the straight one"
done
# resumed again: both experts come from their final checkpoints, nothing trains, the same files
"$psd" "${gen[@]}" --out "$tmp/cut" --resume >"$tmp/again.log" 2>&1 || fail "resuming a finished run"
cmp -s "$tmp/straight/expert_red.json" "$tmp/cut/expert_red.json" || fail "resuming a finished run changed the expert"
# --resume with --reuse-experts is a usage error
set +e
"$psd" generate reacher --out "$tmp/cut" --resume --reuse-experts >/dev/null 2>"$tmp/err"
status=$?
set -e
[ "$status" = 2 ] && [ "$(wc -l <"$tmp/err")" = 1 ] || fail "--resume --reuse-experts: exit $status, $(cat "$tmp/err")"
echo "sac resume test: passed"
