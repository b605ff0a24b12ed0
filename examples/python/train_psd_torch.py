"""Policy-model PSD (Algorithm 1) in a PyTorch loop of your own.

The environment is TwoGoalNav (two_goal_nav.py): two demonstrators prefer
different goals. The loop is the paper's: behaviour cloning gives the
initial policy; then each iteration collects rollouts, computes their
features, asks psd.signal for the matching of eq. (8) and the per-rollout
signal of eq. (10), and takes a REINFORCE step on sum_i a_i log pi(xi_i).
The kept policy is the one with the lowest matching objective (the paper's
model selection). Both are then scored against withheld demonstrations.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_psd_torch.py
    ... --iterations 60 --json result.json     (the test's small budget)
"""

import argparse
import copy
import json
import math
import sys
import time
from typing import Any, Dict, List, Tuple

import numpy as np
import numpy.typing as npt
import torch

import psd
from two_goal_nav import FEATURE_NAMES, TwoGoalNav, demonstrations, nearer_goal

Array = npt.NDArray[Any]


class GaussianPolicy(torch.nn.Module):
    """pi(a | s) = N(mean(s), diag(std^2)) with a state-independent std."""

    def __init__(self, hidden: int = 32, std: float = 0.5) -> None:
        super().__init__()
        self.mean = torch.nn.Sequential(
            torch.nn.Linear(TwoGoalNav.observation_size, hidden), torch.nn.Tanh(),
            torch.nn.Linear(hidden, hidden), torch.nn.Tanh(),
            torch.nn.Linear(hidden, TwoGoalNav.action_size))
        self.log_std = torch.nn.Parameter(torch.full((TwoGoalNav.action_size,), math.log(std)))

    def distribution(self, obs: torch.Tensor) -> torch.distributions.Normal:
        return torch.distributions.Normal(self.mean(obs), self.log_std.exp())  # type: ignore[no-untyped-call]


def collect(policy: GaussianPolicy, count: int, seed: int) -> Tuple[Array, Array, Array]:
    """count rollouts stepped in lockstep (one batched forward pass per step).
    Returns observations (count, T, 3), actions (count, T, 2) and features (count, 2)."""
    generator = torch.Generator().manual_seed(seed)
    envs = [TwoGoalNav() for _ in range(count)]
    obs = np.stack([env.reset(seed=seed * 1000 + i)[0] for i, env in enumerate(envs)])
    observations: List[Array] = []
    actions: List[Array] = []
    step_features: List[Array] = []
    for _ in range(TwoGoalNav.horizon):
        with torch.no_grad():
            d = policy.distribution(torch.as_tensor(obs))
            action = (d.mean + d.stddev * torch.randn(d.mean.shape, generator=generator)).numpy()
        observations.append(obs)
        actions.append(action)
        steps = [env.step(a) for env, a in zip(envs, action)]
        obs = np.stack([s[0] for s in steps])
        step_features.append(np.stack([s[4]["features"] for s in steps]))
    return (np.stack(observations, axis=1), np.stack(actions, axis=1), np.mean(step_features, axis=0))


def log_prob_per_rollout(policy: GaussianPolicy, observations: Array, actions: Array) -> torch.Tensor:
    d = policy.distribution(torch.as_tensor(observations))
    log_prob: torch.Tensor = d.log_prob(torch.as_tensor(actions)).sum(dim=(-1, -2))  # type: ignore[no-untyped-call]
    return log_prob


def behaviour_cloning(demo_obs: Array, demo_actions: Array, steps: int, seed: int) -> GaussianPolicy:
    torch.manual_seed(seed)
    policy = GaussianPolicy()
    optimizer = torch.optim.Adam(policy.parameters(), lr=3e-3)
    obs, act = torch.as_tensor(demo_obs), torch.as_tensor(demo_actions)
    for _ in range(steps):
        loss = -policy.distribution(obs).log_prob(act).sum(-1).mean()  # type: ignore[no-untyped-call]
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    return policy


def train_psd(initial: GaussianPolicy, demo_features: Array, iterations: int, rollouts: int, learning_rate: float,
              seed: int, log_every: int) -> Tuple[GaussianPolicy, int, float]:
    policy = copy.deepcopy(initial)
    optimizer = torch.optim.Adam(policy.parameters(), lr=learning_rate)
    best, best_objective, best_iteration = copy.deepcopy(policy), math.inf, -1
    start = time.time()
    for it in range(iterations):
        observations, actions, features = collect(policy, rollouts, seed + it)
        out = psd.signal(features, demo_features, margin=1e-3, reg=1e-3, signal="demo-normalization")
        if out["objective"] < best_objective:  # the policy that produced these rollouts
            best, best_objective, best_iteration = copy.deepcopy(policy), out["objective"], it
        loss = (torch.as_tensor(out["advantages"], dtype=torch.float32) *
                log_prob_per_rollout(policy, observations, actions)).sum()
        optimizer.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        optimizer.step()
        if log_every and (it % log_every == 0 or it == iterations - 1):
            elapsed = time.time() - start
            eta = elapsed / (it + 1) * (iterations - it - 1)
            print(f"iteration {it + 1}/{iterations}  objective {out['objective']:.4f}  best {best_objective:.4f}  "
                  f"elapsed {elapsed:.1f}s  eta {eta:.1f}s", file=sys.stderr)
    return best, best_iteration, best_objective


def score(policy: GaussianPolicy, withheld: psd.SampleSet, count: int, seed: int) -> Dict[str, Any]:
    _, _, features = collect(policy, count, seed)
    pareto = psd.pareto_dominance(features, withheld)
    share_a = float(np.mean(nearer_goal(features) == 0))
    return {"pareto_min": pareto["min"], "pareto_avg": pareto["avg"], "pareto_max": pareto["max"],
            "share_goal_a": share_a, "mean_features": features.mean(axis=0).tolist()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--iterations", type=int, default=300, help="Algorithm 1 iterations")
    parser.add_argument("--rollouts", type=int, default=30, help="rollouts per iteration")
    parser.add_argument("--learning-rate", type=float, default=1e-3, help="Adam step on the policy")
    parser.add_argument("--bc-steps", type=int, default=500, help="behaviour-cloning gradient steps")
    parser.add_argument("--demos-per-goal", type=int, default=10)
    parser.add_argument("--eval-rollouts", type=int, default=300)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", help="write the results to this file")
    args = parser.parse_args()
    torch.set_num_threads(1)  # tiny networks: one thread is fastest, and deterministic

    demo_features, labels, demo_obs, demo_actions = demonstrations(args.demos_per_goal, seed=args.seed)
    withheld_features, _, _, _ = demonstrations(args.demos_per_goal, seed=args.seed + 1)
    withheld = psd.SampleSet(withheld_features, names=FEATURE_NAMES)

    start = time.time()
    bc = behaviour_cloning(demo_obs, demo_actions, args.bc_steps, args.seed)
    best, best_iteration, best_objective = train_psd(bc, demo_features, args.iterations, args.rollouts,
                                                     args.learning_rate, seed=10_000 + args.seed,
                                                     log_every=max(1, args.iterations // 10))
    seconds = time.time() - start

    result: Dict[str, Any] = {
        "demonstrations": {"pareto_avg_vs_withheld": psd.pareto_dominance(demo_features, withheld)["avg"],
                           "share_goal_a": float(np.mean(nearer_goal(demo_features) == 0))},
        "bc": score(bc, withheld, args.eval_rollouts, seed=99),
        "psd": score(best, withheld, args.eval_rollouts, seed=99),
        "best_iteration": best_iteration, "best_objective": best_objective,
        "iterations": args.iterations, "seconds": seconds,
    }
    for name in ("bc", "psd"):
        r = result[name]
        print(f"{name:>4}: Pareto dominance min {r['pareto_min']:.3f} avg {r['pareto_avg']:.3f} "
              f"max {r['pareto_max']:.3f}   share of rollouts nearer goal A {r['share_goal_a']:.2f}")
    print(f"PSD kept iteration {best_iteration} (objective {best_objective:.4f}); {seconds:.1f} s")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
