#!/usr/bin/env bash
# CLI contract tests: runs the built psd on examples/ and on malformed files,
# checking exit codes, one-line errors, JSON keys and that failed runs leave
# no output file. Needs PSD (binary) and EXAMPLES (folder).
set -u
PY=/usr/bin/python3
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ex="$EXAMPLES/two_modes"

check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAILED: $name"; fi
}
expect_exit() {  # expect_exit CODE CMD...
  local want=$1
  shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [ "$got" -eq "$want" ] || { echo "  exit $got, wanted $want: $*"; cat "$tmp/err"; return 1; }
}
one_line_error() {  # stderr is exactly one line mentioning $1
  [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q -- "$1" "$tmp/err" || { echo "  stderr:"; cat "$tmp/err"; return 1; }
}
last_line_error() {  # after a run's progress lines, the last line of stderr is the error mentioning $1
  tail -n 1 "$tmp/err" | grep -q -- "^psd: error: .*$1" || { echo "  stderr:"; cat "$tmp/err"; return 1; }
}

# the shipped example: JSON contract
check "evaluate example" expect_exit 0 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" \
  --weights "$ex/weights.csv" --json "$tmp/report.json"
check "json keys" $PY - "$tmp/report.json" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
for k in ["n_demos", "n_imitator", "features", "sense", "pareto", "stochastic_dominance",
          "matched_subdominance", "pluralistic_subdominance", "per_weight"]:
    assert k in r, k
assert set(["min", "avg", "max", "per_demo"]) <= set(r["pareto"])
assert set(["n_weights", "rate", "strict_rate"]) <= set(r["stochastic_dominance"])
assert set(["alpha", "margin", "value"]) <= set(r["matched_subdominance"])
assert set(["lower", "upper", "theta", "exact"]) <= set(r["pluralistic_subdominance"])
w = r["per_weight"][0]
assert set(["theta", "dominates", "strict", "imitator", "demos"]) <= set(w)
assert len(w["imitator"]["var"]) == 5 and len(w["imitator"]["rvar"]) == 4
# the mixture imitator improves both modes: everything certifies dominance
assert r["matched_subdominance"]["value"] == 0
assert r["pluralistic_subdominance"]["exact"] and r["pluralistic_subdominance"]["upper"] == 0
assert all(x["dominates"] for x in r["per_weight"])
assert r["n_demos"] == 6 and r["features"] == ["time", "risk"]
PYEOF
check "json to stdout" expect_exit 0 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator_average.csv" \
  --random-weights 200 --seed 3 --json -
check "stdout is json" $PY -c "import json,sys; r=json.load(open('$tmp/out')); assert r['stochastic_dominance']['n_weights']==200; assert r['matched_subdominance']['value']>0"

# bad input: exit 2, one line naming file/line/option, no output file
printf 'time,risk\n1,2\n3\n' >"$tmp/ragged.csv"
check "ragged row" expect_exit 2 "$PSD" evaluate --demos "$tmp/ragged.csv" --imitator "$ex/imitator.csv" --json "$tmp/bad.json"
check "ragged message" one_line_error "ragged.csv:3"
check "no partial output" test ! -e "$tmp/bad.json"
printf 'time,speed\n1,2\n' >"$tmp/other.csv"
check "mismatched features" expect_exit 2 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$tmp/other.csv"
check "mismatch message" one_line_error "differ"
check "missing file" expect_exit 2 "$PSD" evaluate --demos "$tmp/nope.csv" --imitator "$ex/imitator.csv"
check "missing message" one_line_error "nope.csv: cannot open file"
check "bad alpha" expect_exit 2 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --alpha 1,0
check "alpha message" one_line_error "alpha\[1\] = 0 must be finite and > 0"
check "bad sense" expect_exit 2 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --sense best
check "bad levels" expect_exit 2 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --levels 0.5,0.2
check "unknown option" expect_exit 2 "$PSD" evaluate --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --frobnicate
check "help exits 0" expect_exit 0 "$PSD" evaluate --help
check "help cites equations" grep -q "eq. (7)/(8)" "$tmp/out"

# match writes the eq. (8) plan
check "match exact" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator_average.csv" --out "$tmp/plan.csv"
check "plan sums to one" $PY -c "
import csv; rows=list(csv.DictReader(open('$tmp/plan.csv')))
assert abs(sum(float(r['mass']) for r in rows)-1)<1e-12 and len(rows)==6"
check "match quadratic" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --solver quadratic --reg 0.01 --out "$tmp/q.csv"
check "match bad solver" expect_exit 2 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --solver magic --out "$tmp/m.csv"
check "no plan on failure" test ! -e "$tmp/m.csv"
# plans as numpy files, and the regularised plan's threshold
check "match npy" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --out "$tmp/plan.npy"
check "match csv of the same" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --out "$tmp/same.csv"
check "npy triplets equal the csv" $PY -c "
import numpy as np
p = np.load('$tmp/plan.npy'); c = np.loadtxt('$tmp/same.csv', delimiter=',', skiprows=1, ndmin=2)
assert p.dtype == np.float64 and p.shape == c.shape and p.shape[1] == 3 and np.array_equal(p, c), (p, c)
"
check "match sinkhorn dense npy" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --solver sinkhorn --reg 0.05 --dense --out "$tmp/dense.npy"
check "match sinkhorn thresholded csv" expect_exit 0 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --solver sinkhorn --reg 0.05 --threshold 0.01 --out "$tmp/thr.csv"
check "threshold drops mass and says so" $PY -c "
import numpy as np, csv, re
dense = np.load('$tmp/dense.npy')
rows = list(csv.DictReader(open('$tmp/thr.csv')))
kept = {(int(r['i']), int(r['j'])): float(r['mass']) for r in rows}
assert all(m >= 0.01 * dense.sum() for m in kept.values()) and all(dense[k] == m for k, m in kept.items())
dropped = float(re.search(r'not written: (\\S+)', open('$tmp/out').read()).group(1))
assert abs(dropped - (dense.sum() - sum(kept.values()))) <= 1e-3 * max(dropped, 1e-300) + 1e-15, dropped
"
check "threshold refused for the exact plan" expect_exit 2 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --threshold 1e-9 --out "$tmp/e.csv"
check "threshold message" one_line_error "threshold"
check "dense needs npy" expect_exit 2 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --solver sinkhorn --dense --out "$tmp/d.csv"
check "plan extension" expect_exit 2 "$PSD" match --demos "$ex/demos.csv" --imitator "$ex/imitator.csv" --out "$tmp/plan.txt"
check "no plan for refused options" test ! -e "$tmp/e.csv" -a ! -e "$tmp/d.csv" -a ! -e "$tmp/plan.txt"

# fit: the eq. (9) imitator over the shipped Lava World candidates, read back by evaluate
lava="$EXAMPLES/../data/lava_world"
check "fit" expect_exit 0 "$PSD" fit --candidates "$lava/candidates.csv" --demos "$lava/demos.csv" --out "$tmp/imit.csv"
check "fit output evaluates" expect_exit 0 "$PSD" evaluate --demos "$lava/demos.csv" --imitator "$tmp/imit.csv" --json "$tmp/fit.json"
check "fit imitator is a distribution" $PY -c "
import csv, json; rows=list(csv.DictReader(open('$tmp/imit.csv')))
assert abs(sum(float(r['weight']) for r in rows)-1)<1e-9 and len(rows)==6, len(rows)
r=json.load(open('$tmp/fit.json')); assert r['pareto']['min']>0, r['pareto']"
check "fit bad lambda" expect_exit 2 "$PSD" fit --candidates "$lava/candidates.csv" --demos "$lava/demos.csv" --lambda 0 --out "$tmp/x.csv"
check "fit writes nothing on error" test ! -e "$tmp/x.csv"

# reproduce from another working directory writes results/<experiment> there
mkdir -p "$tmp/work"
check "reproduce quick" bash -c "cd '$tmp/work' && '$PSD' reproduce lava-world --quick >/dev/null 2>&1"
check "reproduce outputs" test -s "$tmp/work/results/lava_world/table1.csv" -a -s "$tmp/work/results/lava_world/figure4.png"
check "reproduce unknown" expect_exit 2 "$PSD" reproduce moon-landing
check "reproduce bad data dir" expect_exit 2 "$PSD" reproduce lava-world --data "$tmp/nowhere"

# pointbot: a quick run, then psd rollout on its policy, read back by psd evaluate
check "reproduce pointbot quick" bash -c "cd '$tmp/work' && '$PSD' reproduce pointbot --quick --seeds 1 >/dev/null 2>&1"
pb="$tmp/work/results/pointbot"
check "pointbot outputs" test -s "$pb/table2_pointbot.csv" -a -s "$pb/figure8.png" -a -s "$pb/psd.json"
check "rollout" expect_exit 0 "$PSD" rollout --policy "$pb/psd.json" -n 50 --seed 1 --out "$tmp/roll.csv" --states "$tmp/states.csv"
check "rollout features evaluate" expect_exit 0 "$PSD" evaluate --demos "$EXAMPLES/../data/pointbot/demos.csv" --imitator "$tmp/roll.csv"
check "rollout rows" $PY -c "
import csv; rows=list(csv.DictReader(open('$tmp/roll.csv'))); assert len(rows)==50, len(rows)
assert set(['gray_steps','white_steps','goal_distance','weight']) <= set(rows[0])"
check "rollout mixture" expect_exit 0 "$PSD" rollout --policy "$pb/infogail.json" -n 20 --out "$tmp/roll_mix.csv"
check "rollout mixture rows" $PY -c "
import csv; rows=list(csv.DictReader(open('$tmp/roll_mix.csv'))); assert len(rows)==20, len(rows)"
check "pointbot bad gail iterations" expect_exit 2 "$PSD" reproduce pointbot --gail-iterations -3
check "pointbot bad seeds" expect_exit 2 "$PSD" reproduce pointbot --seeds 0
check "pointbot bad alpha update" expect_exit 2 "$PSD" reproduce pointbot --alpha-update sideways
check "pointbot bad alpha update message" one_line_error "--alpha-update"
# readings: an unknown key or value is a usage error naming it; a switch of the other experiment is refused before any work
check "pointbot bad reading value" expect_exit 2 "$PSD" reproduce pointbot --reading episode=sometimes --out "$tmp/r_bad"
check "pointbot bad reading value message" one_line_error "episode"
check "pointbot unknown reading" expect_exit 2 "$PSD" reproduce pointbot --reading horizon=fixed --out "$tmp/r_bad"
check "pointbot unknown reading message" one_line_error "unknown reading 'horizon'"
check "pointbot reacher-only reading" expect_exit 2 "$PSD" reproduce pointbot --reading targets=same-side --out "$tmp/r_bad"
check "pointbot reacher-only reading message" one_line_error "targets: only reacher has it"
check "pointbot calibrated fixed-horizon refused" expect_exit 2 "$PSD" reproduce pointbot --reading demos=calibrated \
  --reading episode=fixed-horizon --out "$tmp/r_bad"
check "no output for refused readings" test ! -e "$tmp/r_bad"
check "study unknown reading" expect_exit 2 "$PSD" study table2 --readings headline,lambda=huge --out "$tmp/s_bad"
check "study unknown reading message" one_line_error "unknown study reading 'lambda=huge'"
check "study no output" test ! -e "$tmp/s_bad"
check "study help lists the readings" bash -c "'$PSD' reproduce reacher --help | grep -q 'targets=symmetric|same-side|same-side-shared-p'"
printf 'not json' >"$tmp/bad_policy.json"
check "rollout bad policy" expect_exit 2 "$PSD" rollout --policy "$tmp/bad_policy.json" --out "$tmp/r2.csv"
check "rollout bad policy message" one_line_error "bad_policy.json"

# --help says whether this psd can run under mpirun
check "help names MPI" bash -c "'$PSD' --help | grep -q '^MPI: \(available\|not available\)'"

# psd train: one Algorithm 1 run from the BC policy of the quick run; bad input exits 2 with no output
check "train" expect_exit 0 "$PSD" train --init "$pb/bc.json" --iterations 3 --rollouts 6 --out "$tmp/trained.json" --log "$tmp/train.csv"
check "train outputs" $PY -c "
import csv, json; rows=list(csv.DictReader(open('$tmp/train.csv'))); assert len(rows)==3, len(rows)
assert 'time/communication' in rows[0] and float(rows[0]['time/communication']) == 0.0
assert json.load(open('$tmp/trained.json'))['format'] == 'psd-gaussian-mlp-1'"
check "train bad policy" expect_exit 2 "$PSD" train --init "$tmp/bad_policy.json" --iterations 2 --out "$tmp/t2.json"
check "train bad policy message" one_line_error "bad_policy.json"
check "train bad policy no output" test ! -e "$tmp/t2.json"
check "train resume without checkpoint" expect_exit 2 "$PSD" train --resume --iterations 2 --out "$tmp/t2.json"
check "train resume message" one_line_error "--checkpoint"
check "train bad demos" expect_exit 2 "$PSD" train --demos "$tmp/nope.csv" --out "$tmp/t2.json"
check "train bad demos name" expect_exit 2 "$PSD" train --demos "$tmp/bad_policy.json" --out "$tmp/t2.json"
check "train bad rollouts" expect_exit 2 "$PSD" train --rollouts 0 --out "$tmp/t2.json"
# a bare file name is in the working folder; a steps file with other columns is refused naming it
mkdir -p "$tmp/bare"
cp "$EXAMPLES/../data/pointbot/demos.csv" "$EXAMPLES/../data/pointbot/demos_steps.csv" "$tmp/bare/"
check "train bare demos name" bash -c "cd '$tmp/bare' && '$PSD' train --demos demos.csv --iterations 1 --bc-iterations 5 --out p.json >/dev/null 2>&1 && test -s p.json"
# the defaults are Table 2's headline (docs/readings.md): a standard-deviation head and C.2's model selection; the flags
# give the other values, recorded in the config and the policy file
check "train default readings" $PY -c "
import json; c=json.load(open('$tmp/bare/p.config.json'))['options']['train']
assert c['policy_std']=='state' and c['trainer']['selection']=='current', c
assert json.load(open('$tmp/bare/p.json'))['std']=='state'"
check "train other readings" bash -c "cd '$tmp/bare' && '$PSD' train --demos demos.csv --iterations 2 --bc-iterations 5 --learn-alpha --policy-std global --alpha-selection uniform --out g.json >/dev/null 2>&1"
check "train other readings recorded" $PY -c "
import json; c=json.load(open('$tmp/bare/g.config.json'))['options']['train']
assert c['policy_std']=='global' and c['trainer']['selection']=='uniform', c
assert 'std' not in json.load(open('$tmp/bare/g.json'))"
check "train unknown env option" expect_exit 2 "$PSD" train --env-option colour=red --iterations 1 --out "$tmp/t2.json"
check "train unknown env option message" one_line_error "--env-option.*colour"
check "train unknown env option no output" test ! -e "$tmp/t2.json"
check "train env option without value" expect_exit 2 "$PSD" train --env-option horizon --out "$tmp/t2.json"
check "train env option without value message" one_line_error "KEY=VALUE"
check "train bad selection" expect_exit 2 "$PSD" train --alpha-selection best --out "$tmp/t2.json"
check "train bad selection message" one_line_error "--alpha-selection"
printf 'demo,t,o0,a0\n0,0,1,1\n' >"$tmp/bare/demos_steps.csv"
check "train wrong step columns" bash -c "cd '$tmp/bare' && '$PSD' train --demos demos.csv --iterations 1 --out q.json 2>'$tmp/err'; test \$? -eq 2"
check "wrong step columns message" one_line_error "demos_steps.csv:1: .*needs the columns demo,t,o0,o1,o2,o3,a0,a1,x,y"
# an output that cannot be written: exit 3 (not 2, bad input), one line naming it, no file
check "train unwritable output" expect_exit 3 "$PSD" train --iterations 1 --bc-iterations 5 --out "$tmp/no/such/folder/p.json"
check "unwritable message" last_line_error "no/such/folder/p.json: cannot write file"
check "full disk" bash -c "trap '' XFSZ; ulimit -f 1; '$PSD' train --iterations 1 --bc-iterations 5 --out '$tmp/big.json' 2>'$tmp/err'; test \$? -eq 3"
check "full disk message" last_line_error "big.json: write failed"
check "full disk no output" test ! -e "$tmp/big.json"
# --quick sets the budgets: an explicit budget beside it is refused
check "quick with iterations" expect_exit 2 "$PSD" reproduce pointbot --quick --iterations 300 --out "$tmp/q_bad"
check "quick with iterations message" one_line_error "--quick excludes --iterations"
check "lava quick with splits" expect_exit 2 "$PSD" reproduce lava-world --quick --splits 5 --out "$tmp/q_bad"
# a tiny study: --reuse-units-across-builds reaches each reading's run, which records it in its config.json
check "study tiny" expect_exit 0 "$PSD" study table2 --readings headline --seeds 1 --iterations 2 --alpha-iterations 2 \
  --gail-iterations 2 --eval-rollouts 10 --weights 10 --reuse-units-across-builds --out "$tmp/s_tiny"
check "study records reuse across builds" $PY -c "
import json; c=json.load(open('$tmp/s_tiny/headline/config.json'))['cache']
assert c['reuse_units_across_builds'] is True and c['dir'].endswith('s_tiny/cache'), c"
check "study quick with weights" expect_exit 2 "$PSD" study table2 --quick --weights 5 --out "$tmp/q_bad"
check "quick refusals no output" test ! -e "$tmp/q_bad"
# psd aggregate: the per-seed tables of the quick Point Bot run, with intervals and a figure
printf 'seed,learner,score\n0,a,1\n1,a,3\n0,b,0\n1,b,1\n' >"$tmp/long.csv"
check "aggregate" expect_exit 0 "$PSD" aggregate "$tmp/long.csv" --reference b --out "$tmp/agg"
check "aggregate outputs" $PY -c "
import csv; rows = {r['method']: r for r in csv.DictReader(open('$tmp/agg/aggregate.csv'))}
assert float(rows['a']['mean']) == 2.0 and float(rows['a']['difference']) == 1.5 and float(rows['a']['probability_of_improvement']) == 0.875
import os; assert os.path.getsize('$tmp/agg/aggregate.png') > 0"
printf 'seed,learner,score\n0,a,1\n1,a,3\n0,b,0\n' >"$tmp/gap.csv"
check "aggregate missing seed" expect_exit 2 "$PSD" aggregate "$tmp/gap.csv" --out "$tmp/agg_bad"
check "aggregate missing seed message" one_line_error "b has no row for seed 1"
check "aggregate no output" test ! -e "$tmp/agg_bad"
# config.json reruns a table byte for byte; flags given beside it override it; a bad config is one line, exit 2
check "lava config run" expect_exit 0 "$PSD" reproduce lava-world --quick --out "$tmp/lw1"
check "lava config written" $PY -c "
import json; c=json.load(open('$tmp/lw1/config.json'))
assert c['format']=='psd-run-config-1' and c['command']=='reproduce lava-world' and c['options']['quick'] is True
assert len(c['psd']['build_fingerprint'])==64 and [len(d['sha256']) for d in c['data']]==[64, 64]"
check "lava rerun from config" expect_exit 0 "$PSD" reproduce --config "$tmp/lw1/config.json" --out "$tmp/lw2"
check "lava rerun byte-identical" bash -c "cd '$tmp' && for f in table1.csv table1.md figure6.csv splits.csv; do cmp lw1/\$f lw2/\$f || exit 1; done"
check "config with an override" expect_exit 0 "$PSD" reproduce lava-world --config "$tmp/lw1/config.json" --seed 4 --out "$tmp/lw3"
check "override applied" $PY -c "import json; c=json.load(open('$tmp/lw3/config.json')); assert c['options']['seed']==4 and c['options']['quick'] is True"
printf '{"format": "psd-run-config-1", "command": "reproduce pointbot", "options": {"quick": true}}' >"$tmp/quick_config.json"
check "config quick with iterations" expect_exit 2 "$PSD" reproduce pointbot --config "$tmp/quick_config.json" --iterations 50 --out "$tmp/c_bad"
check "config quick with iterations message" one_line_error "the config's quick"
check "config of another experiment" expect_exit 2 "$PSD" reproduce pointbot --config "$tmp/lw1/config.json" --out "$tmp/c_bad"
check "another experiment message" one_line_error "the config of 'reproduce lava-world', not of 'reproduce pointbot'"
printf '{"format": "psd-run-config-1", "command": "reproduce lava-world", "options": {"splits": "many"}}' >"$tmp/bad_config.json"
check "config bad value" expect_exit 2 "$PSD" reproduce --config "$tmp/bad_config.json" --out "$tmp/c_bad"
check "config bad value message" one_line_error "options.splits: expected number"
printf '{"format": "psd-run-config-1", "command": "reproduce lava-world", "options": {"splitz": 3}}' >"$tmp/bad_config.json"
check "config unknown key" expect_exit 2 "$PSD" reproduce --config "$tmp/bad_config.json" --out "$tmp/c_bad"
check "config unknown key message" one_line_error "options.splitz: not an option of this run"
check "config bad no output" test ! -e "$tmp/c_bad"

# reacher: CMake sets WITH_REACHER=1 when psd was built with MuJoCo; then the
# shipped demonstrations must be there and the case runs
if [ "${WITH_REACHER:-0}" = 1 ]; then
  check "reacher data shipped" test -s "$EXAMPLES/../data/reacher/demos.csv"
  check "reproduce reacher quick" bash -c "cd '$tmp/work' && '$PSD' reproduce reacher --quick --seeds 1 >/dev/null 2>&1"
  check "reacher outputs" test -s "$tmp/work/results/reacher/table2_reacher.csv" -a -s "$tmp/work/results/reacher/figure_reacher.png"
  check "reacher bad lambda" expect_exit 2 "$PSD" reproduce reacher --lambda -1
  # psd rollout on the Reacher: the quick run's PSD policy, read back by psd evaluate
  check "rollout reacher" expect_exit 0 "$PSD" rollout --env reacher --policy "$tmp/work/results/reacher/psd.json" -n 20 \
    --seed 2 --out "$tmp/roll_reacher.csv"
  check "rollout reacher evaluate" expect_exit 0 "$PSD" evaluate --demos "$EXAMPLES/../data/reacher/demos.csv" \
    --imitator "$tmp/roll_reacher.csv"
  # a Point Bot policy does not fit the Reacher: exit 2 naming the policy file, no output
  check "rollout reacher wrong policy" expect_exit 2 "$PSD" rollout --env reacher --policy "$pb/psd.json" -n 5 --out "$tmp/rr.csv"
  check "rollout reacher wrong policy message" one_line_error "psd.json"
  check "rollout reacher wrong policy no output" test ! -e "$tmp/rr.csv"
  # the headline's data need its targets at +-60 degrees: --env-option layout=60, recorded in config.json and
  # read back by a rerun; the same policy rolled out under another layout reaches other targets
  rpl="$EXAMPLES/../data/reacher/paper_like"
  check "train reacher layout" expect_exit 0 "$PSD" train --env reacher --env-option layout=60 --demos "$rpl/demos.csv" \
    --iterations 2 --rollouts 4 --bc-iterations 5 --out "$tmp/r60.json"
  check "train reacher layout recorded" $PY -c "
import json; o=json.load(open('$tmp/r60.config.json'))['options']; assert o['env_options']=={'layout': 60}, o"
  check "train reacher layout rerun" expect_exit 0 "$PSD" train --config "$tmp/r60.config.json" --out "$tmp/r60b.json"
  check "train reacher layout rerun same policy" cmp "$tmp/r60.json" "$tmp/r60b.json"
  check "rollout reacher layout" expect_exit 0 "$PSD" rollout --env reacher --env-option layout=60 --policy "$tmp/r60.json" \
    -n 20 --seed 2 --out "$tmp/roll_r60.csv"
  check "rollout reacher same-side layout" expect_exit 0 "$PSD" rollout --env reacher --policy "$tmp/r60.json" -n 20 --seed 2 \
    --out "$tmp/roll_r0.csv"
  check "rollout reacher layouts differ" bash -c "! cmp -s '$tmp/roll_r60.csv' '$tmp/roll_r0.csv'"
  check "rollout reacher bad layout" expect_exit 2 "$PSD" rollout --env reacher --env-option layout=500 --policy "$tmp/r60.json" \
    -n 5 --out "$tmp/rr.csv"
  check "rollout reacher bad layout message" one_line_error "--env-option"
  check "rollout reacher bad layout no output" test ! -e "$tmp/rr.csv"
  check "generate reacher bad p" expect_exit 2 "$PSD" generate reacher --reuse-experts --out "$tmp/gr" --p-max 1.5
  check "generate reacher bad mixing" expect_exit 2 "$PSD" generate reacher --reuse-experts --out "$tmp/gr" --mixing sometimes
else
  echo "skip: reacher (psd built without MuJoCo)"
  check "reacher unavailable" expect_exit 2 "$PSD" reproduce reacher --quick
fi

# bound
check "bound epsilon" expect_exit 0 "$PSD" bound --n 100 --k 2 --epsilon 0.2
check "bound value" grep -q "0.9329" "$tmp/out"
check "bound needs one" expect_exit 2 "$PSD" bound --n 100 --k 2

# certify (Theorem 3.8): a dominating imitator is certified, the compromise is not
printf 'time,risk\n0,0\n' >"$tmp/best.csv"
check "certify dominating" expect_exit 0 "$PSD" certify --demos "$ex/demos.csv" --imitator "$tmp/best.csv" --epsilon 0.1 \
  --json "$tmp/cert.json"
check "certify json" $PY - "$tmp/cert.json" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
for key in ["epsilon", "confidence", "n_demos", "k", "certified", "matched_value", "unrealizable_mass"]:
    assert key in r, key
assert r["certified"] is True and r["matched_value"] == 0 and r["n_demos"] == 6 and r["k"] == 2
assert abs(r["unrealizable_mass"] - 0.2) < 1e-12  # epsilon at the best value, epsilon on grid points no demo reaches
PYEOF
check "certify compromise" expect_exit 0 "$PSD" certify --demos "$ex/demos.csv" --imitator "$ex/imitator_average.csv" \
  --confidence 0.5 --json -
check "certify compromise not certified" $PY -c "import json; r=json.load(open('$tmp/out')); assert r['certified'] is False and r['matched_value'] > 0"
# K = 3: [F - eps]_+ is no CMF there; a maximal CMF below it is dominated instead
printf 'a,b,c\n1,0,0\n0,1,0\n0,0,1\n1,1,0\n0,1,1\n' >"$tmp/demos3.csv"
printf 'a,b,c\n1,1,1\n' >"$tmp/best3.csv"
check "certify K=3 dominating" expect_exit 0 "$PSD" certify --demos "$tmp/demos3.csv" --imitator "$tmp/best3.csv" \
  --epsilon 0.1 --sense reward --json -
check "certify K=3 certified" $PY -c "import json; r=json.load(open('$tmp/out')); assert r['certified'] is True and r['k'] == 3 and r['matched_value'] == 0, r"
check "certify K=3 self" expect_exit 0 "$PSD" certify --demos "$tmp/demos3.csv" --imitator "$tmp/demos3.csv" \
  --epsilon 0.1 --sense reward --json -
check "certify K=3 self not certified" $PY -c "import json; r=json.load(open('$tmp/out')); assert r['certified'] is False and r['matched_value'] > 0, r"
check "certify epsilon 0" expect_exit 2 "$PSD" certify --demos "$ex/demos.csv" --imitator "$tmp/best.csv" --epsilon 0
check "certify epsilon message" one_line_error "epsilon"
check "certify confidence 1" expect_exit 2 "$PSD" certify --demos "$ex/demos.csv" --imitator "$tmp/best.csv" --confidence 1
check "certify needs one" expect_exit 2 "$PSD" certify --demos "$ex/demos.csv" --imitator "$tmp/best.csv"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
