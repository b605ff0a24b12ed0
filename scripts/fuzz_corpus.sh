#!/usr/bin/env bash
# Seed corpora of the fuzzers, one folder per target under OUTDIR:
#   evaluate/        pairs of shipped CSV files (demos, a NUL byte, imitator)
#   weights/         feature names, a NUL byte, a weight file
#   demonstrations/  a small <stem>.csv, a NUL byte, its <stem>_steps.csv
#   model/, checkpoint/  written by psd_fuzz_seeds (tiny trainings at HEAD)
# Usage: scripts/fuzz_corpus.sh OUTDIR PSD_FUZZ_SEEDS
set -euo pipefail
out="$1"
seeds="$2"
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"/{evaluate,weights,demonstrations}
pair() {  # pair FILE FIRST SECOND
  { cat "$2"; printf '\0'; cat "$3"; } >"$1"
}
ex="$root/examples/two_modes"
pair "$out/evaluate/two_modes" "$ex/demos.csv" "$ex/imitator.csv"
pair "$out/evaluate/two_modes_average" "$ex/demos.csv" "$ex/imitator_average.csv"
pair "$out/evaluate/two_modes_weights" "$ex/weights.csv" "$ex/imitator.csv"
# small shipped data sets against each other and themselves (first 40 lines)
n=0
for f in $(find "$root/data" -name '*.csv' -size -64k | sort); do
  head -n 40 "$f" >"$out/.tmp_a"
  pair "$out/evaluate/data_$n" "$out/.tmp_a" "$out/.tmp_a"
  n=$((n + 1))
done
# weights: the example's, and Point Bot's three features with a few rows
printf 'time,risk' >"$out/.names"
pair "$out/weights/two_modes" "$out/.names" "$ex/weights.csv"
printf 'gray_steps,white_steps,goal_distance' >"$out/.names"
printf 'goal_distance,gray_steps,white_steps\n1,0,0\n0.2,0.5,0.3\n0,0,1e-3\n' >"$out/.tmp_a"
pair "$out/weights/pointbot" "$out/.names" "$out/.tmp_a"
# demonstrations: the first demonstration of each shipped Point Bot set, both files
for d in "$root"/data/pointbot "$root"/data/pointbot/*/; do
  for stem in demos demos_withheld; do
    [ -f "$d/${stem}_steps.csv" ] || continue
    head -n 2 "$d/$stem.csv" >"$out/.tmp_a"
    awk -F, 'NR == 1 || $1 == "0"' "$d/${stem}_steps.csv" >"$out/.tmp_b"
    pair "$out/demonstrations/$(basename "$d")_$stem" "$out/.tmp_a" "$out/.tmp_b"
  done
done
rm -f "$out/.tmp_a" "$out/.tmp_b" "$out/.names"
"$seeds" "$out" >/dev/null
for t in evaluate weights demonstrations model checkpoint; do
  echo "fuzz corpus: $(ls "$out/$t" | wc -l) seeds in $out/$t"
done
