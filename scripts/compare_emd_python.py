#!/usr/bin/python3
"""psd.emd against POT's ot.emd in one Python process, on subdominance costs.

For each size N: imitator and demonstration features uniform in [0,1)^3
(seed 0), the N x N subdominance cost of eq. (7) (cost sense, alpha = 1,
margin 0) from psd.subdominance_matrix, uniform marginals. Both solvers get
the same C-contiguous float64 matrix and numItermax = 10^8 (POT's default
100000 stops 1000 x 1000 short of optimal). The calls alternate, `repeats`
times each; the table shows the best and the median wall-clock time, the
optimal values and their difference.

    PYTHONPATH=build/python /usr/bin/python3 scripts/compare_emd_python.py [N ...] [--repeats R]

With --sinkhorn REG it compares psd.sinkhorn(a, b, M, REG) with POT's default
ot.sinkhorn(a, b, M, REG) instead (both stopping at a marginal error of 1e-9,
POT after at most its default 1000 iterations), and shows each one's final
marginal error.

With --batch it compares psd.emd on a B x N x M batch (one call, psd's
thread pool) with a Python loop over ot.emd, for the shapes of Algorithm 1's
matchings (1000 problems of 30 x 10, 100 of 240 x 30), on two kinds of
costs: eq. (7)'s subdominance of uniform K = 3 features with margin 0.001
(the matchings' costs), and uniform random costs (no ties). Every problem
has uniform marginals; seed 0. A loop over psd.emd is timed too.
"""
import argparse
import statistics
import time
import warnings

import numpy as np
import ot

import psd


def subdominance_instance(n):
    """The N x N subdominance cost (K = 3, seed 0) and uniform marginals."""
    rng = np.random.default_rng(0)
    cost = psd.subdominance_matrix(rng.random((n, 3)), rng.random((n, 3)))
    assert cost.flags.c_contiguous and cost.dtype == np.float64
    return cost, np.full(n, 1.0 / n)


def alternate(solvers, repeats):
    """Runs each (name, solve) in turn, `repeats` times. Returns the best and
    median wall-clock seconds and the last result of each."""
    times = {name: [] for name, _ in solvers}
    last = {}
    for _ in range(repeats):
        for name, solve in solvers:
            t0 = time.perf_counter()
            last[name] = solve()
            times[name].append(time.perf_counter() - t0)
    best = {k: min(v) for k, v in times.items()}
    median = {k: statistics.median(v) for k, v in times.items()}
    return best, median, last


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("sizes", nargs="*", type=int, default=[1000, 3000])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--sinkhorn", type=float, metavar="REG", help="compare entropic OT at this regularisation")
    parser.add_argument("--batch", action="store_true", help="compare batched psd.emd with a loop over ot.emd")
    args = parser.parse_args()
    if args.sinkhorn:
        return compare_sinkhorn(args)
    if args.batch:
        return compare_batch(args)
    print(f"numpy {np.__version__}, POT {ot.__version__}, psd {psd.__version__}")
    print("| N x N | psd.emd best / median (s) | ot.emd best / median (s) | ratio (best) | psd value | POT value | |diff| |")
    print("|---|---|---|---|---|---|---|")
    for n in args.sizes:
        cost, a = subdominance_instance(n)
        best, median, plans = alternate([("psd", lambda: psd.emd(a, a, cost, numItermax=100_000_000)),
                                         ("pot", lambda: ot.emd(a, a, cost, numItermax=100_000_000))], args.repeats)
        values = {k: float((plan * cost).sum()) for k, plan in plans.items()}
        print(f"| {n} | {best['psd']:.3f} / {median['psd']:.3f} | {best['pot']:.3f} / {median['pot']:.3f} | "
              f"{best['psd'] / best['pot']:.2f} | {values['psd']:.12g} | {values['pot']:.12g} | "
              f"{abs(values['psd'] - values['pot']):.1e} |")


def batch_instance(count, n, m, kind):
    rng = np.random.default_rng(0)
    if kind == "uniform":
        return rng.random((count, n, m))
    return np.stack([psd.subdominance_matrix(rng.random((n, 3)), rng.random((m, 3)), margin=1e-3) for _ in range(count)])


def compare_batch(args):
    print(f"numpy {np.__version__}, POT {ot.__version__}, psd {psd.__version__}; {args.repeats} repeats")
    print("| problems | costs | loop over ot.emd best / median (ms) | psd.emd batch best / median (ms) | "
          "speed-up (best) | loop over psd.emd best (ms) | max |value diff| |")
    print("|---|---|---|---|---|---|---|")
    for count, n, m in ((1000, 30, 10), (100, 240, 30)):
        for kind in ("subdominance", "uniform"):
            costs = batch_instance(count, n, m, kind)
            a, b = np.full(n, 1.0 / n), np.full(m, 1.0 / m)
            best, median, plans = alternate([
                ("pot", lambda: [ot.emd(a, b, costs[p]) for p in range(count)]),
                ("batch", lambda: psd.emd(a, b, costs)),
                ("psd loop", lambda: [psd.emd(a, b, costs[p]) for p in range(count)])], args.repeats)
            pot = np.array([(g * c).sum() for g, c in zip(plans["pot"], costs)])
            ours = (plans["batch"] * costs).sum(axis=(1, 2))
            print(f"| {count} of {n} x {m} | {kind} | {1e3 * best['pot']:.1f} / {1e3 * median['pot']:.1f} | "
                  f"{1e3 * best['batch']:.1f} / {1e3 * median['batch']:.1f} | {best['pot'] / best['batch']:.1f}x | "
                  f"{1e3 * best['psd loop']:.1f} | {np.abs(pot - ours).max():.1e} |")


def marginal_error(plan, a):
    return max(abs(plan.sum(axis=1) - a).max(), abs(plan.sum(axis=0) - a).max())


def compare_sinkhorn(args):
    reg = args.sinkhorn
    print(f"numpy {np.__version__}, POT {ot.__version__}, psd {psd.__version__}; sinkhorn reg {reg}")
    print("| N x N | psd.sinkhorn best / median (s) | marginal error | ot.sinkhorn best / median (s) | marginal error | ratio (best) |")
    print("|---|---|---|---|---|---|")
    for n in args.sizes:
        cost, a = subdominance_instance(n)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            best, median, plans = alternate([("psd", lambda: psd.sinkhorn(a, a, cost, reg, stopThr=1e-9)),
                                             ("pot", lambda: ot.sinkhorn(a, a, cost, reg, stopThr=1e-9))], args.repeats)
        errors = {k: marginal_error(plan, a) for k, plan in plans.items()}
        print(f"| {n} | {best['psd']:.3f} / {median['psd']:.3f} | {errors['psd']:.1e} | "
              f"{best['pot']:.3f} / {median['pot']:.3f} | {errors['pot']:.1e} | {best['psd'] / best['pot']:.2f} |")


if __name__ == "__main__":
    main()
