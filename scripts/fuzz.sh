#!/usr/bin/env bash
# Runs every fuzzer of a fuzz build for SECONDS in total, two at a time (the
# machines have two cores): each gets SECONDS / ceil(targets / 2). Prints
# libFuzzer's final statistics per target, and exits non-zero on a finding
# (its reproducer is left in the build folder as crash-* / leak-* / oom-*).
# Usage: scripts/fuzz.sh BUILD SECONDS
set -euo pipefail
build="$(cd "$1" && pwd)"
seconds="$2"
root="$(cd "$(dirname "$0")/.." && pwd)"
corpus="$build/corpus"
rm -rf "$corpus"
bash "$root/scripts/fuzz_corpus.sh" "$corpus" "$build/tests/fuzz/psd_fuzz_seeds"
# name and longest input per target
targets=(evaluate:4096 weights:4096 demonstrations:32768 model:16384 checkpoint:32768)
lanes=2

rounds=$(((${#targets[@]} + lanes - 1) / lanes))
each=$((seconds / rounds))
[ "$each" -ge 1 ] || each=1
run() {  # run NAME:MAXLEN
  local name="${1%%:*}" max_len="${1##*:}"
  local log="$build/fuzz_$name.log"
  (cd "$build" && "./tests/fuzz/psd_${name}_fuzzer" -max_total_time="$each" -max_len="$max_len" -print_final_stats=1 \
    -artifact_prefix="$build/$name-" "$corpus/$name" >"$log" 2>&1)
  local status=$?
  local runs cov
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  echo "fuzz $name: ${each} s, $runs runs, coverage $cov edges, exit $status"
  if [ "$status" != 0 ]; then tail -n 40 "$log"; return 1; fi
}
export -f run
export build each corpus
printf '%s\n' "${targets[@]}" | xargs -P "$lanes" -I{} bash -c 'run "$1"' _ {}
