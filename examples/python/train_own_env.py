#!/usr/bin/python3
"""psd.train on your own environment: PSD (Algorithm 1) on TwoGoalNav, a plain-Python Gymnasium-style task.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_own_env.py [--iterations 300] [--seed 0]

psd.train steps TwoGoalNav (two_goal_nav.py) in Python and runs behaviour
cloning, the matching, the signal of eq. (10), Adam and model selection in
C++; compare train_psd_torch.py, which writes that loop in PyTorch around
psd.signal. The kept policy is scored against withheld demonstrations:
Pareto dominance and the share of rollouts nearer goal A (both goals kept).
"""
import argparse
import json
import pathlib
from typing import Any, Dict, List

import numpy as np

import psd
from two_goal_nav import FEATURE_NAMES, TwoGoalNav, demonstrator, nearer_goal, rollout


class Nav(TwoGoalNav):
    """TwoGoalNav with Gymnasium's space attributes (what psd.train reads the sizes from)."""

    observation_space = psd.envs.Box(np.full(TwoGoalNav.observation_size, -np.inf),
                                     np.full(TwoGoalNav.observation_size, np.inf))
    action_space = psd.envs.Box(np.full(TwoGoalNav.action_size, -1.0), np.full(TwoGoalNav.action_size, 1.0))


def features(trajectory: Dict[str, Any]) -> List[float]:
    """The mean distances to goal A and goal B over the episode's steps (costs)."""
    return [float(v) for v in np.mean([info["features"] for info in trajectory["infos"]], axis=0)]


def demonstrations(per_goal: int, seed: int) -> List[Dict[str, Any]]:
    """Scripted demonstrations as episodes: obs (T + 1 rows), acts, infos, label."""
    rng = np.random.default_rng(seed)
    env = TwoGoalNav()
    out = []
    for goal, name in enumerate("AB"):
        for _ in range(per_goal):
            act = demonstrator(goal, rng)
            obs, _ = env.reset(seed=int(rng.integers(2**31)))
            episode: Dict[str, Any] = {"obs": [obs], "acts": [], "infos": [], "label": name}
            for _ in range(TwoGoalNav.horizon):
                a = act(obs)
                obs, _, _, _, info = env.step(a)
                episode["obs"].append(obs)
                episode["acts"].append(np.asarray(a, dtype=np.float32))
                episode["infos"].append(info)
            out.append(episode)
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--iterations", type=int, default=300)
    p.add_argument("--eval-rollouts", type=int, default=300)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", help="also write the numbers as JSON here")
    args = p.parse_args()

    env = Nav()
    demos = demonstrations(10, seed=args.seed)
    withheld = psd.SampleSet([features(d) for d in demonstrations(10, seed=args.seed + 1)], names=FEATURE_NAMES)
    options: Dict[str, Any] = dict(features=features, feature_names=FEATURE_NAMES, bc_iterations=1000, learning_rate=1e-3,
                                   seed=args.seed, max_episode_steps=TwoGoalNav.horizon)
    result = psd.train(env, demos, iterations=args.iterations, **options)
    bc = psd.train(env, demos, iterations=0, **options).final_policy  # behaviour cloning alone: the baseline

    def score(policy: psd.GaussianMlpPolicy) -> Dict[str, float]:
        scored = np.array([rollout(env, policy.act, seed=10_000 + i)[2]  # the policy's own noise stream
                           for i in range(args.eval_rollouts)])
        pareto = psd.pareto_dominance(scored, withheld)
        return {"pareto_min": pareto["min"], "pareto_avg": pareto["avg"], "pareto_max": pareto["max"],
                "share_goal_a": float(np.mean(nearer_goal(scored) == 0))}

    out: Dict[str, Any] = {"best_iteration": result.best_iteration, "psd": score(result.policy), "bc": score(bc)}
    print(f"PSD kept iteration {result.best_iteration} of {args.iterations}")
    for name in ("bc", "psd"):
        r = out[name]
        print(f"{name:>4}: Pareto dominance of the withheld demos min {r['pareto_min']:.3f} avg {r['pareto_avg']:.3f} "
              f"max {r['pareto_max']:.3f}; share nearer goal A {r['share_goal_a']:.2f}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
