#!/usr/bin/env bash
# Byte-identity of two psd builds on the same commands (what "byte-identical
# to <commit>" in the commit messages and notes is checked with):
#   scripts/compare_builds.sh OLD_PSD OLD_CHECKOUT NEW_PSD NEW_CHECKOUT OUT
# runs, for each binary from its own checkout (so each reads its commit's
# data/): psd reproduce lava-world, pointbot --quick --seeds 2 and reacher
# --quick --seeds 5, psd train on Point Bot (5 iterations) and the Reacher
# (3), psd match on two generated feature files; then lists every file of
# NEW's outputs that is not identical to OLD's: "same but time" for a CSV
# equal once its time columns (time/..., ...seconds...) are dropped, "same
# but run time" for Markdown equal once its run-time lines are, config.json
# by name (its build fingerprint always differs), DIFFERS otherwise.
set -euo pipefail
old_psd=$(realpath "$1") old_dir=$(realpath "$2") new_psd=$(realpath "$3") new_dir=$(realpath "$4") out=$5
mkdir -p "$out"
out=$(realpath "$out")
/usr/bin/python3 - "$out" <<'PY'
import sys
import numpy as np
rng = np.random.default_rng(21)
for name, n in (("imitator", 700), ("demos", 500)):
    with open(f"{sys.argv[1]}/{name}.csv", "w") as f:
        f.write("f0,f1,f2\n")
        np.savetxt(f, rng.random((n, 3)), delimiter=",", fmt="%.17g")
PY
run() {  # run PSD CHECKOUT FOLDER
  local psd=$1 dir=$2 o=$3
  rm -rf "$o" && mkdir -p "$o"
  (cd "$dir"
   "$psd" reproduce lava-world --out "$o/lava" > "$o/lava.log" 2>&1
   "$psd" reproduce pointbot --quick --seeds 2 --out "$o/pointbot" > "$o/pointbot.log" 2>&1
   if "$psd" reproduce reacher --help > /dev/null 2>&1; then
     "$psd" reproduce reacher --quick --seeds 5 --out "$o/reacher" > "$o/reacher.log" 2>&1
     "$psd" train --env reacher --iterations 3 --bc-iterations 100 --seed 3 --out "$o/train_reacher.json" \
       --log "$o/train_reacher.csv" > "$o/train_reacher.log" 2>&1
   fi
   "$psd" train --env pointbot --iterations 5 --bc-iterations 100 --seed 3 --out "$o/train.json" --log "$o/train.csv" \
     > "$o/train.log" 2>&1
   "$psd" match --demos "$out/demos.csv" --imitator "$out/imitator.csv" --out "$o/match.csv" --margin 0.01 \
     > "$o/match.log" 2>&1)
}
run "$old_psd" "$old_dir" "$out/old"
run "$new_psd" "$new_dir" "$out/new"
cd "$out/new"
same=0
while IFS= read -r f; do
  if cmp -s "$out/old/$f" "$f"; then same=$((same + 1)); continue; fi
  case $f in
    *config.json) echo "config.json (build fingerprint): $f" ;;
    *.csv)
      keep=$(head -1 "$f" | tr ',' '\n' | grep -nvE '^time/|seconds' | cut -d: -f1 | paste -sd, || true)
      if [[ -f "$out/old/$f" && -n "$keep" ]] && cmp -s <(cut -d, -f"$keep" "$out/old/$f") <(cut -d, -f"$keep" "$f"); then
        echo "same but time: $f"
      else
        echo "DIFFERS: $f"
      fi ;;
    *.md)
      if [[ -f "$out/old/$f" ]] && cmp -s <(grep -v "Run time" "$out/old/$f") <(grep -v "Run time" "$f"); then
        echo "same but run time: $f"
      else
        echo "DIFFERS: $f"
      fi ;;
    *) echo "DIFFERS: $f" ;;
  esac
done < <(find . -type f ! -name '*.log' | sort)
echo "identical: $same files"
