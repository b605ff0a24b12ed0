#!/usr/bin/python3
"""Cross-check psd's exact transport against POT's ot.emd and time both end to end.

Checking only (never a runtime dependency). Needs Debian's Python with POT:
  scripts/deps.sh
Usage: /usr/bin/python3 scripts/compare_pot.py build/bin/psd [N] [--m M] [--solver exact|sinkhorn|quadratic]
           [--reg R] [--margin BETA] [--out csv|npy] [--repeats 3]

Writes an N-row and an M-row feature file (K = 3, uniform in [0,1), seed 0 or --seed;
M = N unless --m). Then times,
the same way (a fresh process, wall clock, best of 3), the two commands a user
would run on them, each reading both CSV files, solving the matched
subdominance transport of eq. (8) (cost sense, alpha = 1, margin 0) and
writing the non-zero plan entries as CSV rows i,j,mass:
  - `psd match --demos demo.csv --imitator imit.csv --out plan.csv`;
  - a Python script: numpy.loadtxt both files, the cost matrix, ot.emd
    (numItermax 1e7 so that it finishes), numpy.savetxt of the entries.
It also prints the time of ot.emd alone (inside the script) and compares the
two optimal values.

With --solver sinkhorn the two commands solve the entropic transport with
epsilon = --reg to marginals within 1e-9 (POT: ot.sinkhorn with stopThr 1e-9
and numItermax 1e6) and write the plan: psd to plan.csv (entries above
1e-12 of the mass) or, with --out npy, the dense plan.npy; the POT script
np.save()s its dense plan. Both plans are then compared entry by entry.

With --solver quadratic they solve Algorithm 1's matching, min <gamma, C> +
reg ||gamma||^2 (default reg 0.001; POT's ot.smooth.smooth_ot_dual with
reg_type "l2" weighs reg/2 ||gamma||^2, so it gets 2 reg), usually with
N rollouts x M demonstrations (--m) and the margin beta = 0.001 of the
paper's C.2 (--margin). Besides the plans and the times it prints both
plans' marginal errors.
"""
import argparse
import csv
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

POT_SCRIPT = r"""
import sys, time
import numpy as np
import ot
d, solver, reg, margin = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
x = np.loadtxt(d + "/imit.csv", delimiter=",", skiprows=1)
y = np.loadtxt(d + "/demo.csv", delimiter=",", skiprows=1)
x, y = x.reshape(len(x), -1), y.reshape(len(y), -1)
cost = np.maximum(x[:, None, :] - y[None, :, :] + margin, 0).sum(axis=2)
a = np.full(len(x), 1.0 / len(x))
b = np.full(len(y), 1.0 / len(y))
t0 = time.perf_counter()
if solver == "exact":
    plan = ot.emd(a, b, cost, numItermax=10_000_000)
elif solver == "sinkhorn":
    plan = ot.sinkhorn(a, b, cost, reg, stopThr=1e-9, numItermax=1_000_000)
else:
    plan = ot.smooth.smooth_ot_dual(a, b, cost, 2 * reg, reg_type="l2")
solve = time.perf_counter() - t0
if solver == "exact":
    i, j = np.nonzero(plan)
    np.savetxt(d + "/pot_plan.csv", np.column_stack([i, j, plan[i, j]]), fmt=["%d", "%d", "%.17g"], delimiter=",")
else:
    np.save(d + "/pot_plan.npy", plan)
print(f"{float((plan * cost).sum())!r} {solve!r} {ot.__version__}")
"""


def best_of(command, runs=3):
    best, out = float("inf"), ""
    for _ in range(runs):
        t0 = time.perf_counter()
        out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
        best = min(best, time.perf_counter() - t0)
    return best, out


def read_plan(path, n, m):
    if path.endswith(".npy"):
        return np.load(path)
    plan = np.zeros((n, m))
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    plan[rows[:, 0].astype(int), rows[:, 1].astype(int)] = rows[:, 2]
    return plan


parser = argparse.ArgumentParser(description="psd match against numpy + POT, end to end")
parser.add_argument("psd")
parser.add_argument("n", type=int, nargs="?", default=1000)
parser.add_argument("--m", type=int, help="demonstrations (default N)")
parser.add_argument("--solver", choices=["exact", "sinkhorn", "quadratic"], default="exact")
parser.add_argument("--reg", type=float, help="sinkhorn's epsilon (default 0.01) or quadratic's lambda (default 0.001)")
parser.add_argument("--margin", type=float, default=0.0, help="beta of eq. (7)")
parser.add_argument("--out", choices=["csv", "npy"], default="csv", help="psd's plan file (sinkhorn and quadratic; exact writes csv)")
parser.add_argument("--repeats", type=int, default=3, help="runs of each command; the best is reported")
parser.add_argument("--seed", type=int, default=0, help="numpy seed of the two feature files (imitator's first)")
args = parser.parse_args()
n = args.n
m = args.m or n
if args.reg is None:
    args.reg = 0.001 if args.solver == "quadratic" else 0.01
rng = np.random.default_rng(args.seed)
x, y = rng.random((n, 3)), rng.random((m, 3))

with tempfile.TemporaryDirectory() as d:
    for name, f in (("imit", x), ("demo", y)):
        with open(f"{d}/{name}.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["f0", "f1", "f2"])
            w.writerows([[repr(v) for v in row] for row in f])
    with open(f"{d}/pot_match.py", "w") as fh:
        fh.write(POT_SCRIPT)
    command = [args.psd, "match", "--demos", f"{d}/demo.csv", "--imitator", f"{d}/imit.csv", "--margin", repr(args.margin)]
    plan_file = f"{d}/plan.{args.out}"
    if args.solver != "exact":
        command += ["--solver", args.solver, "--reg", repr(args.reg)] + (["--dense"] if args.out == "npy" else [])
    psd_time, out = best_of(command + ["--out", plan_file], args.repeats)
    psd_peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # psd's runs only: POT's come after
    psd_value = float(out.split(":")[1].split()[0])
    pot_time, out = best_of([sys.executable, f"{d}/pot_match.py", d, args.solver, repr(args.reg), repr(args.margin)],
                            args.repeats)
    pot_value, pot_solve, version = out.split()
    pot_value, pot_solve = float(pot_value), float(pot_solve)
    plan_difference = None
    marginals = ""
    if args.solver != "exact":
        ours, theirs = read_plan(plan_file, n, m), np.load(f"{d}/pot_plan.npy")
        plan_difference = float(np.abs(ours - theirs).max())

        def marginal_error(p):
            return max(np.abs(p.sum(axis=1) - 1 / n).max(), np.abs(p.sum(axis=0) - 1 / m).max())
        marginals = f"; marginal errors: psd {marginal_error(ours):.1e}, POT {marginal_error(theirs):.1e}"

what = {"exact": "ot.emd", "sinkhorn": f"ot.sinkhorn (reg {args.reg})",
        "quadratic": f"ot.smooth.smooth_ot_dual (l2, reg {2 * args.reg})"}[args.solver]
print(f"{n} x {m}, {args.solver}: psd value {psd_value:.12g}, POT value {pot_value:.12g}, difference {abs(psd_value - pot_value):.2e}"
      + ("" if plan_difference is None else f", largest plan difference {plan_difference:.2e}") + marginals)
print(f"end to end (CSV in, plan out as {args.out if args.solver != 'exact' else 'csv'}, best of {args.repeats}): psd match "
      f"{psd_time * 1000:.0f} ms, numpy + POT {version} {pot_time * 1000:.0f} ms (ratio psd / POT {psd_time / pot_time:.2f}); "
      f"{what} alone {pot_solve * 1000:.1f} ms; psd match peak RSS {psd_peak_mb:.0f} MB (seed {args.seed})")
