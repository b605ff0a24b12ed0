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

import numpy as np

GOALS = np.array([[1.0, 0.6], [1.0, -0.6]])
FEATURE_NAMES = ["distance_to_a", "distance_to_b"]


class TwoGoalNav:
    horizon = 20
    step_size = 0.1
    observation_size = 3  # x, y, t / horizon
    action_size = 2

    def __init__(self):
        self._rng = np.random.default_rng()
        self._position = np.zeros(2)
        self._t = 0

    def _observation(self):
        return np.array([self._position[0], self._position[1], self._t / self.horizon], dtype=np.float32)

    def reset(self, seed=None, options=None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self._position = self._rng.normal(0.0, 0.02, size=2)
        self._t = 0
        return self._observation(), {}

    def step(self, action):
        self._position = self._position + self.step_size * np.clip(np.asarray(action, dtype=float), -1.0, 1.0)
        self._t += 1
        distances = np.linalg.norm(GOALS - self._position, axis=1)
        truncated = self._t >= self.horizon
        return self._observation(), -float(distances.min()), False, truncated, {"features": distances}


def rollout(env, act, seed):
    """One episode: act(obs) -> action. Returns (observations, actions, features)."""
    obs, _ = env.reset(seed=seed)
    observations, actions, step_features = [], [], []
    done = False
    while not done:
        action = act(obs)
        observations.append(obs)
        actions.append(np.asarray(action, dtype=np.float32))
        obs, _, terminated, truncated, info = env.step(action)
        step_features.append(info["features"])
        done = terminated or truncated
    return np.array(observations), np.array(actions), np.mean(step_features, axis=0)


def demonstrator(goal, rng, noise=0.5):
    """A noisy scripted demonstrator heading for GOALS[goal] at full speed."""

    def act(obs):
        direction = GOALS[goal] - obs[:2]
        return np.clip(direction / max(np.linalg.norm(direction), 1e-9) + rng.normal(0.0, noise, 2), -1.0, 1.0)

    return act


def demonstrations(per_goal, seed):
    """per_goal demonstrations for each goal: (features N x 2, labels, observations, actions)."""
    rng = np.random.default_rng(seed)
    env = TwoGoalNav()
    features, labels, observations, actions = [], [], [], []
    for goal, name in enumerate("AB"):
        for _ in range(per_goal):
            o, a, f = rollout(env, demonstrator(goal, rng), int(rng.integers(2**31)))
            features.append(f)
            labels.append(name)
            observations.append(o)
            actions.append(a)
    return np.array(features), labels, np.concatenate(observations), np.concatenate(actions)


def nearer_goal(features):
    """0 where a trajectory's mean distance to A is the smaller, else 1."""
    return (features[:, 0] > features[:, 1]).astype(int)
