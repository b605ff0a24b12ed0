"""The paper's environments with Gymnasium's interface (duck-typed: Gymnasium is not needed).

    env = psd.envs.PointBot()
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The dynamics are the C++ environments' (the same numbers as `psd train`,
`psd rollout` and `psd reproduce`). The paper's reward features are costs:
each step adds to the episode's feature vector f(xi) (feature_names), the
reward of a step is minus the sum of what it added, and info["features"] /
info["episode_features"] hold the step's part and the total so far.
rollout(policy, n, seed) runs n episodes of a psd.GaussianMlpPolicy in C++
with the GIL released, the episodes of `psd train` and `psd rollout`.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from ._psd import GaussianMlpPolicy, Trajectory, _EnvCore, _VecEnvCore, _environment_ids

__all__ = ["Box", "PointBot", "Reacher", "Environment", "EnvSpec", "VectorEnv", "make", "make_vec", "names", "register",
           "registry", "spec",
           "read_steps_csv", "write_steps_csv"]


class Box:
    """A box of float32 vectors, as gymnasium.spaces.Box: shape, low, high, dtype, sample(), contains()."""

    def __init__(self, low: npt.NDArray[Any], high: npt.NDArray[Any], seed: Optional[int] = None) -> None:
        self.low = np.asarray(low, dtype=np.float32)
        self.high = np.asarray(high, dtype=np.float32)
        self.shape: Tuple[int, ...] = self.low.shape
        self.dtype = np.dtype(np.float32)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed: Optional[int] = None) -> None:
        self._rng = np.random.default_rng(seed)

    def sample(self) -> npt.NDArray[Any]:
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(np.float32)

    def contains(self, x: Any) -> bool:
        a = np.asarray(x, dtype=np.float32)
        return a.shape == self.shape and bool(np.all(a >= self.low) and np.all(a <= self.high))

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, float32)"


class Environment:
    """A registered psd environment with Gymnasium's reset/step interface."""

    id: str = ""  # the registry's id of the class's environment

    def __init__(self, name: str, action_bound: float, **spec: Any) -> None:
        self._core = _EnvCore(name, **spec)
        self.name: str = self._core.name
        self.feature_names: List[str] = list(self._core.feature_names)
        n_obs, n_act = self._core.observation_size, self._core.action_size
        self.observation_space = Box(np.full(n_obs, -np.inf), np.full(n_obs, np.inf))
        self.action_space = Box(np.full(n_act, -action_bound), np.full(n_act, action_bound))
        self.max_episode_steps: int = self._core.max_steps
        self._seeds = np.random.default_rng(0)

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Tuple[npt.NDArray[Any], Dict[str, Any]]:
        """Starts an episode. seed: the episode's own seed (the C++ reset seed, so that
        reset(seed=t.seed) replays rollout t); None: the next of a stream that the last
        seeded reset started (0 before any)."""
        if seed is not None:
            if seed < 0:
                raise ValueError(f"seed must be >= 0, got {seed}")
            self._seeds = np.random.default_rng(seed)
            episode_seed = int(seed)
        else:
            episode_seed = int(self._seeds.integers(0, 2**63))
        obs = self._core.reset(episode_seed)
        return obs, {"seed": episode_seed, "episode_features": self._core.episode_features}

    def step(self, action: Any) -> Tuple[npt.NDArray[Any], float, bool, bool, Dict[str, Any]]:
        obs, terminated, truncated, features = self._core.step(np.asarray(action, dtype=np.float64).ravel())
        info = {"features": features, "episode_features": self._core.episode_features}
        return obs, -float(np.sum(features)), bool(terminated), bool(truncated), info

    def features(self, trajectory: Any) -> npt.NDArray[Any]:
        """The paper's reward features f(xi) of a trajectory of this environment: a
        psd.Trajectory (rollout, read_steps_csv) or anything with a .features array."""
        features = getattr(trajectory, "features", None)
        if features is None and isinstance(trajectory, dict):
            features = trajectory.get("features")
        if features is None:
            raise ValueError("features: a psd.Trajectory (or an object with .features) is needed; "
                             "episodes stepped by hand carry them in the last step's info['episode_features']")
        return np.asarray(features, dtype=np.float64)

    def rollout(self, policy: GaussianMlpPolicy, n: int, seed: int = 0, deterministic: bool = False) -> List[Trajectory]:
        """n episodes of `policy` (psd train's and psd rollout's batched rollouts), in C++."""
        return list(self._core.rollout(policy, n, seed, deterministic))

    def read_steps_csv(self, path: Any) -> List[Trajectory]:
        """Demonstrations from <stem>.csv beside its <stem>_steps.csv (psd generate's files)."""
        return list(self._core.read_steps_csv(path))

    def write_steps_csv(self, trajectories: Sequence[Trajectory], path: Any, labels: Optional[Sequence[str]] = None) -> None:
        """Writes <stem>.csv and <stem>_steps.csv, the files psd train --demos reads."""
        if labels is None:
            labels = [getattr(t, "label", None) or "demo" for t in trajectories]
        self._core.write_steps_csv(list(trajectories), list(labels), path)

    def close(self) -> None:
        pass

    def __repr__(self) -> str:
        return f"psd.envs.{type(self).__name__}()"


def names() -> List[str]:
    """The ids of the registered environments ("pointbot", and "reacher" when psd is built with MuJoCo)."""
    return list(_environment_ids())


class EnvSpec:
    """An id's entry, as gymnasium.envs.registration.EnvSpec: id, entry_point
    (a callable, or "module:attribute"), kwargs (the defaults make() passes)
    and max_episode_steps (psd.train's episode limit for the environment)."""

    def __init__(self, id: str, entry_point: Any, kwargs: Optional[Dict[str, Any]] = None,
                 max_episode_steps: Optional[int] = None) -> None:
        self.id = id
        self.entry_point = entry_point
        self.kwargs: Dict[str, Any] = dict(kwargs or {})
        self.max_episode_steps = max_episode_steps

    def make(self, **kwargs: Any) -> Any:
        entry = self.entry_point
        if isinstance(entry, str):
            module_name, _, attribute = entry.partition(":")
            if not attribute:
                raise ValueError(f"make({self.id!r}): entry_point {entry!r} is not 'module:attribute'")
            import importlib
            entry = getattr(importlib.import_module(module_name), attribute)
        if not callable(entry):
            raise ValueError(f"make({self.id!r}): entry_point {entry!r} is not callable")
        env = entry(**{**self.kwargs, **kwargs})
        try:
            env.spec = self
        except AttributeError:
            pass
        return env

    def __repr__(self) -> str:
        return f"EnvSpec(id={self.id!r}, entry_point={self.entry_point!r}, kwargs={self.kwargs!r})"


# Gymnasium-style ids ("namespace/Name-vN") -> their entries; psd's own under "psd/"
registry: Dict[str, EnvSpec] = {}


def register(id: str, entry_point: Any, max_episode_steps: Optional[int] = None, **kwargs: Any) -> None:
    """Registers `id` (gymnasium.register's arguments: entry_point is a callable
    or "module:attribute", kwargs the defaults make() passes). ValueError for an
    id that is already registered."""
    if not isinstance(id, str) or not id:
        raise ValueError(f"register: id must be a non-empty string, got {id!r}")
    if id in registry:
        raise ValueError(f"register: {id!r} is already registered")
    if not (callable(entry_point) or (isinstance(entry_point, str) and entry_point.count(":") == 1)):
        raise TypeError(f"register: entry_point must be a callable or 'module:attribute', got {entry_point!r}")
    if max_episode_steps is not None and (isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int)
                                          or max_episode_steps < 1):
        raise ValueError(f"register: max_episode_steps must be None or an integer >= 1, got {max_episode_steps!r}")
    registry[id] = EnvSpec(id, entry_point, kwargs, max_episode_steps)


def spec(id: str) -> EnvSpec:
    """The EnvSpec of a registered id (ValueError naming the ids otherwise)."""
    if id not in registry:
        raise ValueError(f"no environment {id!r} (registered: {', '.join(sorted(registry))})")
    return registry[id]


def make(name: str, **options: Any) -> Any:
    """An environment by its Gymnasium-style id ("psd/PointBot-v0",
    "psd/Reacher-v0", or one of yours: register) or by the library's name
    ("pointbot", "reacher", as the CLI's --env looks it up), with keyword
    options over the entry's (Point Bot: end_at_goal, goal_on_state,
    gaussian_start, noise_on_positions, pre_step_features, horizon, noise;
    Reacher: layout). ValueError naming the registered ids for an unknown one."""
    if name in registry:
        return registry[name].make(**options)
    if name == PointBot.id:
        return PointBot(**options)
    if name == Reacher.id:
        return Reacher(**options)
    if "/" in name:
        raise ValueError(f"no environment {name!r} (registered: {', '.join(sorted(registry))})")
    return Environment(name, 1.0, **options)


class PointBot(Environment):
    """Point Bot (Section 4.3): a 2-D point mass from the start to the goal around two
    gray obstacles; features gray_steps, white_steps, goal_distance (costs); actions:
    forces in [-1, 1]^2. Options: end_at_goal (True), horizon (100), noise (0.05), and the
    readings of PG-BROIL's code (docs/readings.md): goal_on_state (True), gaussian_start
    (True), noise_on_positions (False), pre_step_features (True)."""

    id = "pointbot"

    def __init__(self, **spec: Any) -> None:
        super().__init__(self.id, 1.0, **spec)


class Reacher(Environment):
    """The two-target MuJoCo Reacher (Section 4.3): torques in [-1, 1]^2; features the
    distances to the red and the yellow target summed over the episode (costs).
    Options: layout (targets at +-layout degrees, the headline data's 60; default:
    the same-side targets). Needs a psd built with MuJoCo."""

    id = "reacher"

    def __init__(self, **spec: Any) -> None:
        super().__init__(self.id, 1.0, **spec)  # layout (degrees, docs/data.md); the library refuses others, naming them


def read_steps_csv(path: Any, env: Environment) -> List[Trajectory]:
    """Demonstrations of `env` from <stem>.csv beside its <stem>_steps.csv (the
    demo,t,o...,a... files the experiments ship and psd generate writes)."""
    _require_environment(env, "read_steps_csv")
    return env.read_steps_csv(path)


def write_steps_csv(path: Any, trajectories: Sequence[Trajectory], env: Environment,
                    labels: Optional[Sequence[str]] = None) -> None:
    """Writes <stem>.csv (features, labels) and <stem>_steps.csv, what psd train --demos reads."""
    _require_environment(env, "write_steps_csv")
    env.write_steps_csv(trajectories, path, labels)


def _require_environment(env: Any, function: str) -> None:
    if not isinstance(env, Environment):
        raise TypeError(f"{function}: env must be a built-in psd environment (psd.envs.make(...)), "
                        f"got {type(env).__name__}")


class VectorEnv:
    """n copies of a built-in environment stepped together in one C++ call, with
    Gymnasium's vector interface: reset(seed=...) -> (obs (n x obs), infos),
    step(actions (n x act)) -> (obs, rewards, terminated, truncated, infos),
    num_envs, single_observation_space, single_action_space. A copy whose episode
    ends starts the next at once (SB3's VecEnv convention): its row of obs is the
    new episode's first observation, and infos["final_observation"],
    infos["episode_features"] (the finished episodes' total features) and
    infos["_final"] (which rows finished) describe the finished one. Copy i's
    k-th episode is episode k * num_envs + i of a rollout batch seeded `seed`
    (reset with psd._episode_seed(seed, k * num_envs + i)), so that the
    episodes are those of env.rollout(policy, n, seed) in that order."""

    def __init__(self, name: str, n: int, **spec: Any) -> None:
        self._core = _VecEnvCore(name, n, **spec)
        self._name, self._spec = name, dict(spec)
        self.num_envs: int = self._core.num_envs
        self.feature_names: List[str] = list(self._core.feature_names)
        inf = np.full(self._core.observation_size, np.inf, dtype=np.float32)
        one = np.ones(self._core.action_size, dtype=np.float32)
        self.single_observation_space = Box(-inf, inf)
        self.single_action_space = Box(-one, one)
        self.observation_space = Box(np.tile(-inf, (n, 1)), np.tile(inf, (n, 1)))
        self.action_space = Box(np.tile(-one, (n, 1)), np.tile(one, (n, 1)))

    def reset(self, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None) -> Tuple[npt.NDArray[Any], Dict[str, Any]]:
        base = 0 if seed is None else int(seed)
        if base < 0:
            raise ValueError(f"reset: seed must be >= 0, got {seed}")
        return self._core.reset(base), {}

    def step(self, actions: Any) -> Tuple[npt.NDArray[Any], npt.NDArray[Any], npt.NDArray[Any], npt.NDArray[Any], Dict[str, Any]]:
        a = np.asarray(actions, dtype=np.float32)
        if a.ndim != 2:
            raise ValueError(f"actions: expected a {self.num_envs} x {self._core.action_size} array, got shape {a.shape}")
        obs, terminated, truncated, features, final_obs, final_features = self._core.step(a)
        done = np.logical_or(terminated, truncated)
        infos = {"features": features, "final_observation": final_obs, "episode_features": final_features, "_final": done}
        return obs, -features.sum(axis=1), np.asarray(terminated), np.asarray(truncated), infos

    def built_in(self) -> Environment:
        """One copy, as psd.envs.make gives it (what psd.train steps in C++)."""
        env: Environment = make(self._name, **self._spec)
        return env

    def close(self) -> None:
        pass

    def __repr__(self) -> str:
        return f"psd.envs.VectorEnv({self.num_envs} x {self.feature_names})"


def make_vec(name: str, n: int, **options: Any) -> VectorEnv:
    """n copies of a built-in environment (by its Gymnasium-style id or the
    library's name) stepped together in C++: see VectorEnv."""
    library_name = {"psd/PointBot-v0": PointBot.id, "psd/Reacher-v0": Reacher.id}.get(name, name)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"make_vec: n must be an integer, got {n!r}")
    return VectorEnv(library_name, int(n), **options)


def _register_builtin() -> None:
    register("psd/PointBot-v0", PointBot, max_episode_steps=100)
    if Reacher.id in names():
        register("psd/Reacher-v0", Reacher, max_episode_steps=50)
    # Gymnasium's own registry too, when it is installed (gymnasium.make("psd/PointBot-v0"))
    try:
        import gymnasium  # type: ignore[import]  # optional: Debian has none
    except ImportError:
        return
    for entry in registry.values():
        gymnasium.register(id=entry.id, entry_point=f"psd.envs:{entry.entry_point.__name__}",
                           max_episode_steps=entry.max_episode_steps)


_register_builtin()
