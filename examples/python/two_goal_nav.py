"""A two-mode 2-D navigation task in plain Python with the Gymnasium API.

A point starts near the origin and moves 0.1 * clip(action, -1, 1) per step
for 20 steps. There are two goals, A = (1, 0.6) and B = (1, -0.6); a
trajectory's reward features are costs: its mean distance to A and its mean
distance to B. A demonstrator who prefers A ends with a small first feature
and a large second one, one who prefers B the opposite, and a policy that
averages the two heads between the goals and Pareto-dominates neither.

TwoGoalNav follows gymnasium.Env's reset/step signature (without importing
gymnasium): reset(seed=None) -> (obs, info), step(action) -> (obs, reward,
terminated, truncated, info); info["features"] is the step's feature vector and
trajectory_features() averages them.
"""

from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[Any]
GOALS = np.array([[1.0, 0.6], [1.0, -0.6]])
FEATURE_NAMES = ["distance_to_a", "distance_to_b"]


class TwoGoalNav:
    horizon = 20
    step_size = 0.1
    observation_size = 3  # x, y, t / horizon
    action_size = 2

    def __init__(self) -> None:
        self._rng = np.random.default_rng()
        self._position = np.zeros(2)
        self._t = 0

    def _observation(self) -> Array:
        return np.array([self._position[0], self._position[1], self._t / self.horizon], dtype=np.float32)

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Tuple[Array, Dict[str, Any]]:
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self._position = self._rng.normal(0.0, 0.02, size=2)
        self._t = 0
        return self._observation(), {}

    def step(self, action: Any) -> Tuple[Array, float, bool, bool, Dict[str, Any]]:
        self._position = self._position + self.step_size * np.clip(np.asarray(action, dtype=float), -1.0, 1.0)
        self._t += 1
        distances = np.linalg.norm(GOALS - self._position, axis=1)
        truncated = bool(self._t >= self.horizon)
        return self._observation(), -float(distances.min()), False, truncated, {"features": distances}


def rollout(env: TwoGoalNav, act: Callable[[Array], Any], seed: int) -> Tuple[Array, Array, Array]:
    """One episode: act(obs) -> action. Returns (observations, actions, features)."""
    obs, _ = env.reset(seed=seed)
    observations: List[Array] = []
    actions: List[Array] = []
    step_features: List[Array] = []
    done = False
    while not done:
        action = act(obs)
        observations.append(obs)
        actions.append(np.asarray(action, dtype=np.float32))
        obs, _, terminated, truncated, info = env.step(action)
        step_features.append(info["features"])
        done = terminated or truncated
    return np.array(observations), np.array(actions), np.mean(step_features, axis=0)


def demonstrator(goal: int, rng: np.random.Generator, noise: float = 0.5) -> Callable[[Array], Array]:
    """A noisy scripted demonstrator heading for GOALS[goal] at full speed."""

    def act(obs: Array) -> Array:
        direction = GOALS[goal] - obs[:2]
        length = max(float(np.linalg.norm(direction)), 1e-9)
        action: Array = np.clip(direction / length + rng.normal(0.0, noise, 2), -1.0, 1.0)
        return action

    return act


def demonstrations(per_goal: int, seed: int) -> Tuple[Array, List[str], Array, Array]:
    """per_goal demonstrations for each goal: (features N x 2, labels, observations, actions)."""
    rng = np.random.default_rng(seed)
    env = TwoGoalNav()
    features: List[Array] = []
    labels: List[str] = []
    observations: List[Array] = []
    actions: List[Array] = []
    for goal, name in enumerate("AB"):
        for _ in range(per_goal):
            o, a, f = rollout(env, demonstrator(goal, rng), int(rng.integers(2**31)))
            features.append(f)
            labels.append(name)
            observations.append(o)
            actions.append(a)
    return np.array(features), labels, np.concatenate(observations), np.concatenate(actions)


def nearer_goal(features: Array) -> Array:
    """0 where a trajectory's mean distance to A is the smaller, else 1."""
    return (features[:, 0] > features[:, 1]).astype(int)
