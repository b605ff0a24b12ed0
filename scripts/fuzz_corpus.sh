#!/usr/bin/env bash
# Seed corpus for the evaluate fuzzer: pairs of shipped CSV files (demos, a NUL
# byte, imitator), from examples/ and from the small files of data/.
# Usage: scripts/fuzz_corpus.sh OUTDIR
set -euo pipefail
out="$1"
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
pair() {  # pair NAME DEMOS IMITATOR
  { cat "$2"; printf '\0'; cat "$3"; } >"$out/$1"
}
ex="$root/examples/two_modes"
pair two_modes "$ex/demos.csv" "$ex/imitator.csv"
pair two_modes_average "$ex/demos.csv" "$ex/imitator_average.csv"
pair two_modes_weights "$ex/weights.csv" "$ex/imitator.csv"
# small shipped data sets against each other and themselves (first 40 lines)
n=0
for f in $(find "$root/data" -name '*.csv' -size -64k | sort); do
  head -n 40 "$f" >"$out/.tmp_a"
  pair "data_$n" "$out/.tmp_a" "$out/.tmp_a"
  n=$((n + 1))
done
rm -f "$out/.tmp_a"
echo "fuzz corpus: $(ls "$out" | wc -l) seeds in $out"
