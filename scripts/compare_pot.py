#!/usr/bin/python3
"""Cross-check psd's exact transport against POT's ot.emd and time ot.emd.

Checking only (never a runtime dependency). Needs Debian's Python with POT:
  apt-get install python3-pot
Usage: /usr/bin/python3 scripts/compare_pot.py build/bin/psd [N]
Writes two N-row feature files (K = 3, uniform in [0,1), seed 0), runs
`psd match` on them (cost sense, alpha = 1, margin 0: the subdominance cost of
eq. 7) and compares its value with ot.emd2 on the same cost matrix; then times
ot.emd on that matrix (best of 3, numItermax 1e7 so that it finishes).
"""
import csv
import subprocess
import sys
import tempfile
import time

import numpy as np
import ot

psd = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
rng = np.random.default_rng(0)
x, y = rng.random((n, 3)), rng.random((n, 3))
cost = np.maximum(x[:, None, :] - y[None, :, :], 0).sum(axis=2)
a = np.full(n, 1.0 / n)

with tempfile.TemporaryDirectory() as d:
    for name, f in (("imit", x), ("demo", y)):
        with open(f"{d}/{name}.csv", "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["f0", "f1", "f2"])
            w.writerows([[repr(v) for v in row] for row in f])
    out = subprocess.run([psd, "match", "--demos", f"{d}/demo.csv", "--imitator", f"{d}/imit.csv",
                          "--out", f"{d}/plan.csv"], check=True, capture_output=True, text=True).stdout
    psd_value = float(out.split(":")[1].split()[0])

best = float("inf")
for _ in range(3):
    t0 = time.perf_counter()
    plan = ot.emd(a, a, cost, numItermax=10_000_000)
    best = min(best, time.perf_counter() - t0)
pot_value = float((plan * cost).sum())
print(f"N = {n}: psd value {psd_value:.12g}, POT value {pot_value:.12g}, "
      f"difference {abs(psd_value - pot_value):.2e}")
print(f"POT {ot.__version__} ot.emd: {best * 1000:.1f} ms (best of 3)")
