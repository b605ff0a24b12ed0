"""Evaluating an imitator given as numpy arrays.

Two demonstrators trade time against risk (both costs): a careful one and a
hasty one. Two imitators are compared with them: one that keeps both styles
and one that averages them into a compromise that beats neither.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/evaluate_numpy.py
"""

import numpy as np

import psd

names = ["time", "risk"]
rng = np.random.default_rng(0)
careful = np.column_stack([rng.normal(10, 0.5, 20), rng.normal(1, 0.2, 20)])
hasty = np.column_stack([rng.normal(5, 0.5, 20), rng.normal(4, 0.2, 20)])
demos = psd.SampleSet(np.vstack([careful, hasty]), names=names, labels=["careful"] * 20 + ["hasty"] * 20)

# an imitator that keeps both modes, each of its samples a little better than one demonstration
# in both features, and one that averages the two modes
plural = np.vstack([careful, hasty]) - [0.5, 0.3] + rng.uniform(-0.1, 0.1, (40, 2))
average = np.column_stack([rng.normal(7.5, 0.5, 40), rng.normal(2.5, 0.2, 40)])

thetas = psd.SampleSet(np.eye(2), names=names).features  # reward weights: time only, risk only
for name, imitator in [("plural", plural), ("average", average)]:
    report = psd.evaluate(imitator=psd.SampleSet(imitator, names=names), demos=demos, weights=thetas, seed=0)
    pareto = report["pareto"]
    print(f"{name:>8}: Pareto dominance min {pareto['min']:.2f} avg {pareto['avg']:.2f}   "
          f"stochastic dominance rate {report['stochastic_dominance']['rate']:.2f}   "
          f"matched subdominance (eq. 8) {report['matched_subdominance']['value']:.4g}   "
          f"PSS (Def. 3.2) [{report['pluralistic_subdominance']['lower']:.4g}, "
          f"{report['pluralistic_subdominance']['upper']:.4g}]")
    if report["matched_subdominance"]["value"] == 0:
        print("          matched subdominance 0: PSD certified (Theorem 3.6)")
    for w in report["per_weight"]:
        print(f"          theta {w['theta']}: CVaR_0.1 of the reward  imitator {w['imitator']['cvar'][0]:.2f}"
              f"  demos {w['demos']['cvar'][0]:.2f}   dominates: {w['dominates']}")

# the matching behind eq. (8); the exact plan is a scipy.sparse matrix of its non-zero entries
m = psd.match(plural, demos.features, margin=0.3)
print(f"matched subdominance with margin 0.3: {m.value:.4g} ({m.status}); plan shape {m.plan.shape}")
