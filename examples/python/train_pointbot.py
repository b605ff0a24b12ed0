#!/usr/bin/python3
"""PSD (Algorithm 1) on the paper's Point Bot from Python, then scored as Table 2 scores it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_pointbot.py [--iterations 2000] [--seed 0]

Trains from behaviour cloning on the shipped demonstrations (the same run as
`psd train --seed S --iterations N`), rolls the kept policy out, and prints
the share of each demonstrated mode (rollouts that avoid the gray obstacles
and rollouts that cross them) and the Pareto dominance of the withheld
demonstrations, beside the training demonstrations' own.
"""
import argparse
import json
import pathlib
from typing import Any, Dict, Sequence

import psd

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "pointbot"


def mode_shares(trajectories: Sequence[psd.Trajectory]) -> Dict[str, float]:
    avoid = sum(1 for t in trajectories if t.features[0] == 0) / len(trajectories)  # gray_steps == 0
    return {"avoid": avoid, "cross": 1 - avoid}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--iterations", type=int, default=2000, help="Algorithm 1 iterations (Appendix C.2: 2000)")
    p.add_argument("--bc-iterations", type=int, default=3000)
    p.add_argument("--eval-rollouts", type=int, default=1000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", help="also write the numbers as JSON here")
    args = p.parse_args()

    env = psd.envs.PointBot()
    result = psd.train(env, DATA / "demos.csv", iterations=args.iterations, bc_iterations=args.bc_iterations,
                       seed=args.seed)
    rollouts = env.rollout(result.policy, args.eval_rollouts, seed=args.seed + 1)

    demos = psd.read_steps_csv(DATA / "demos.csv", env)
    withheld = psd.SampleSet.from_trajectories(psd.read_steps_csv(DATA / "demos_withheld.csv", env), "pointbot")
    imitator = psd.SampleSet.from_trajectories(rollouts, "pointbot")
    training = psd.SampleSet.from_trajectories(demos, "pointbot")
    pareto: Dict[str, Any] = psd.pareto_dominance(imitator, withheld)
    out: Dict[str, Any] = {
        "best_iteration": result.best_iteration,
        "psd": {**mode_shares(rollouts), **{k: pareto[k] for k in ("min", "avg", "max")}},
        "demonstrations": {**mode_shares(demos), "avg": psd.pareto_dominance(training, withheld)["avg"]},
    }
    print(f"kept iteration {result.best_iteration} of {args.iterations}")
    rows: Sequence[Any] = (("PSD", out["psd"]), ("training demonstrations", out["demonstrations"]))
    for name, row in rows:
        text = " ".join(f"{k} {row[k]:.3f}" for k in ("min", "avg", "max") if k in row)
        print(f"{name}: avoid {row['avoid']:.2f}, cross {row['cross']:.2f}; Pareto dominance of the withheld demos: {text}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
