"""evaluate and certify with the argument order of the other evaluation
functions: (imitator, demos), as match, pareto_dominance, dominance_rate, pss,
signal and subdominance_matrix take them. Until psd 0.x they took (demos,
imitator); a positional call therefore warns (FutureWarning) that the order
changed, and keywords (imitator=..., demos=...) are the unambiguous form."""

from __future__ import annotations

import os
import warnings
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

from ._psd import certify as _certify
from ._psd import evaluate as _evaluate

__all__ = ["evaluate", "certify", "evaluate_policy", "PolicyEvaluation"]


def _pair(name: str, args: Tuple[Any, ...], imitator: Any, demos: Any) -> Tuple[Any, Any]:
    if len(args) > 2:
        raise TypeError(f"{name}() takes the imitator and the demonstrations positionally, got {len(args)} positional "
                        "arguments")
    if args:
        warnings.warn(f"psd.{name}: positional arguments are (imitator, demos), as for match and pareto_dominance; "
                      f"psd.{name} took (demos, imitator) before. Pass imitator= and demos= by keyword.",
                      FutureWarning, stacklevel=3)
        given = dict(zip(("imitator", "demos"), args))
        if "imitator" in given and imitator is not None:
            raise TypeError(f"{name}() got the imitator both positionally and as imitator=")
        if "demos" in given and demos is not None:
            raise TypeError(f"{name}() got the demonstrations both positionally and as demos=")
        imitator = given.get("imitator", imitator)
        demos = given.get("demos", demos)
    if imitator is None or demos is None:
        raise TypeError(f"{name}() needs imitator= and demos=")
    return imitator, demos


def evaluate(*args: Any, imitator: Any = None, demos: Any = None, **options: Any) -> Dict[str, Any]:
    """The `psd evaluate --json` report of an imitator against demonstrations
    (Sec. 4.1, Def. 2.4, eq. (8), Def. 3.2, Thm. 2.5): evaluate(imitator=...,
    demos=..., weights=None, n_weights=1000, seed=0, sense="cost", alpha=None,
    margin=0.0, levels=(0.1, 0.25, 0.5, 0.75, 0.9), pss_budget=200000, jobs=0).
    Each sample set is a psd.SampleSet, a CSV path or an N x K array."""
    imitator, demos = _pair("evaluate", args, imitator, demos)
    return _evaluate(demos, imitator, **options)


def certify(*args: Any, imitator: Any = None, demos: Any = None, **options: Any) -> Dict[str, Any]:
    """Theorem 3.8 as a certificate (`psd certify --json`'s keys):
    certify(imitator=..., demos=..., epsilon=None, confidence=None, sense="cost")."""
    imitator, demos = _pair("certify", args, imitator, demos)
    return _certify(demos, imitator, **options)


class PolicyEvaluation:
    """What evaluate_policy returns: for each metric its estimate on the
    episodes and a percentile-bootstrap interval over them (.metrics[name] =
    {"estimate", "ci_low", "ci_high"}), the episodes' features (.features, N x K,
    under .feature_names), and n_episodes, seed, confidence. to_dict() gives
    all but the features, for logging (TensorBoard, W&B, JSON)."""

    def __init__(self, metrics: Dict[str, Dict[str, float]], features: Any, feature_names: List[str],
                 n_episodes: int, seed: int, confidence: float) -> None:
        self.metrics = metrics
        self.features = features
        self.feature_names = feature_names
        self.n_episodes = n_episodes
        self.seed = seed
        self.confidence = confidence

    def to_dict(self) -> Dict[str, Any]:
        return {"n_episodes": self.n_episodes, "seed": self.seed, "confidence": self.confidence,
                "metrics": {k: dict(v) for k, v in self.metrics.items()}}

    def __getitem__(self, name: str) -> float:
        return self.metrics[name]["estimate"]

    def __repr__(self) -> str:
        shown = ", ".join(f"{k}={v['estimate']:.3f} [{v['ci_low']:.3f}, {v['ci_high']:.3f}]" for k, v in self.metrics.items())
        return f"PolicyEvaluation({self.n_episodes} episodes: {shown})"


def _episode_features(policy: Any, env: Any, n: int, seed: int, deterministic: bool,
                      features: Optional[Callable[[Any], Any]]) -> Tuple[Any, List[str]]:
    core = getattr(env, "_core", None)
    if core is not None:  # a built-in environment: the episodes of psd rollout, in C++
        trajectories = env.rollout(policy, n, seed=seed, deterministic=deterministic)
        return np.array([t.features for t in trajectories], dtype=np.float64), list(core.feature_names)
    features_fn = features or getattr(env, "features", None)
    if not callable(features_fn):
        raise ValueError("evaluate_policy: give features=callable(trajectory) (or an env with a features method)")
    spec = getattr(env, "spec", None)
    max_steps = int(getattr(spec, "max_episode_steps", None) or 1000)
    rows = []
    for i in range(n):
        obs, _ = env.reset(seed=seed + i)
        observations, actions, infos = [np.asarray(obs, dtype=np.float64).ravel()], [], []
        for t in range(max_steps):
            action = policy.act(observations[-1], deterministic=deterministic, seed=(seed + i) * 1_000_003 + t)
            obs, _reward, terminated, truncated, info = env.step(action)
            actions.append(np.asarray(action, dtype=np.float64))
            observations.append(np.asarray(obs, dtype=np.float64).ravel())
            infos.append(info)
            if terminated or truncated:
                break
        rows.append(np.asarray(features_fn({"obs": np.array(observations), "acts": np.array(actions), "infos": infos}),
                               dtype=np.float64).reshape(-1))
    names = list(getattr(env, "feature_names", None) or [f"f{k}" for k in range(len(rows[0]))])
    return np.array(rows), names


def evaluate_policy(policy: Any, env: Any, demos: Any, n_episodes: int = 100, seed: int = 0, *,
                    features: Optional[Callable[[Any], Any]] = None, deterministic: bool = False, n_weights: int = 1000,
                    confidence: float = 0.95, n_resamples: int = 1000, sense: str = "cost") -> PolicyEvaluation:
    """A policy's dominance over demonstrations with intervals, in the manner of
    SB3's evaluate_policy(model, env, n_eval_episodes): n_episodes rollouts
    (episode i reset with seed + i; a built-in environment rolls them out in
    C++ as psd rollout does), then Pareto dominance (min, avg, max over the
    demonstrations, Sec. 4.1) and the weak and strict stochastic-dominance
    rates over n_weights reward weights uniform on the simplex (Def. 2.4), each
    with a percentile-bootstrap interval over the episodes (psd.stats,
    n_resamples, seeded by seed), and the mean of each feature.

    demos: a psd.SampleSet, a <stem>.csv path (built-in environments),
    or trajectories as psd.train takes them (features by `features`, or their
    .features)."""
    from . import SampleSet, dominance_rate, pareto_dominance, stats
    from .demonstrations import from_trajectories

    if isinstance(n_episodes, bool) or not isinstance(n_episodes, (int, np.integer)) or n_episodes < 1:
        raise ValueError(f"evaluate_policy: n_episodes must be an integer >= 1, got {n_episodes!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"evaluate_policy: seed must be an integer >= 0, got {seed!r}")
    rollouts, names = _episode_features(policy, env, int(n_episodes), int(seed), deterministic, features)
    if isinstance(demos, SampleSet):
        demo_set = demos
    elif isinstance(demos, (str, os.PathLike)):
        if getattr(env, "_core", None) is None:
            raise ValueError("evaluate_policy: demonstration files need a built-in environment; give a SampleSet")
        demo_set = from_trajectories(env.read_steps_csv(demos), env._core.name)
    else:
        demo_set = from_trajectories(list(demos), features or getattr(env, "features", None) or env._core.name, names=names)
    thetas = np.random.default_rng(seed).dirichlet(np.ones(len(names)), size=int(n_weights))

    def on(idx: Any) -> Any:
        return SampleSet(rollouts[np.asarray(idx, dtype=np.int64)], names=names)

    metrics_of: Dict[str, Callable[[Any], float]] = {
        "pareto_min": lambda idx: float(pareto_dominance(on(idx), demo_set, sense=sense)["min"]),
        "pareto_avg": lambda idx: float(pareto_dominance(on(idx), demo_set, sense=sense)["avg"]),
        "pareto_max": lambda idx: float(pareto_dominance(on(idx), demo_set, sense=sense)["max"]),
        "weak_rate": lambda idx: float(dominance_rate(on(idx), demo_set, thetas, sense=sense)[0]),
        "strict_rate": lambda idx: float(dominance_rate(on(idx), demo_set, thetas, sense=sense)[1]),
    }
    def feature_mean(k: int) -> Callable[[Any], float]:
        return lambda idx: float(rollouts[np.asarray(idx, dtype=np.int64), k].mean())

    for k, name in enumerate(names):
        metrics_of[f"mean_{name}"] = feature_mean(k)
    episodes = np.arange(rollouts.shape[0], dtype=np.float64)
    metrics: Dict[str, Dict[str, float]] = {}
    for name, fn in metrics_of.items():
        interval = stats.bootstrap_ci(episodes, fn, confidence=confidence, n_resamples=n_resamples, seed=int(seed))
        metrics[name] = {"estimate": fn(episodes), "ci_low": interval.low, "ci_high": interval.high}
    return PolicyEvaluation(metrics, rollouts, names, int(n_episodes), int(seed), confidence)
