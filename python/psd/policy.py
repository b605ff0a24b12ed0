"""psd.GaussianMlpPolicy to and from PyTorch, and psd.train (Algorithm 1 on a
built-in environment, or on yours stepped in Python).

to_torch(policy) gives a torch.nn.Module whose forward(obs) returns (mean,
log_std), the same function as policy.mean to float rounding;
from_torch(module, log_std) turns an MLP of nn.Linear layers with tanh
between them back into a psd policy. PyTorch is imported only when these
are called.
"""

from __future__ import annotations

import inspect
import json
import sys
import time
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._psd import GaussianMlpPolicy, Trajectory, _behavior_cloning, _episode_seed, _EpisodeActor, _train_external, _TrainArgs
from .config import TrainConfig

__all__ = ["to_torch", "from_torch", "train", "TrainResult", "behavior_cloning"]


def to_torch(policy: GaussianMlpPolicy) -> Any:
    """A torch.nn.Module (float32) computing policy's mean; forward(obs) -> (mean, log_std).
    With policy_std "state" the log std is the second half of the last layer's
    outputs, clamped to [-20, 2] as psd clamps it."""
    import torch

    if not isinstance(policy, GaussianMlpPolicy):
        raise TypeError(f"to_torch: policy must be a psd.GaussianMlpPolicy, got {type(policy).__name__}")
    spec = json.loads(policy.to_json())
    sizes: List[int] = spec["layer_sizes"]
    state_std = spec.get("std", "global") == "state"

    class GaussianMlpModule(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.layers = torch.nn.ModuleList(
                [torch.nn.Linear(sizes[i], sizes[i + 1]) for i in range(len(sizes) - 1)])
            if not state_std:
                self.log_std = torch.nn.Parameter(torch.tensor(spec["log_std"], dtype=torch.float32))

        def forward(self, obs: "torch.Tensor") -> Any:
            x = obs
            for i, layer in enumerate(self.layers):
                x = layer(x)
                if i + 1 < len(self.layers):
                    x = torch.tanh(x)
            if state_std:
                half = x.shape[-1] // 2
                return x[..., :half], torch.clamp(x[..., half:], -20.0, 2.0)
            return x, self.log_std

    module = GaussianMlpModule()
    with torch.no_grad():
        for layer, w, b in zip(module.layers, spec["weights"], spec["biases"]):
            layer.weight.copy_(torch.tensor(w, dtype=torch.float32).reshape(layer.out_features, layer.in_features))
            layer.bias.copy_(torch.tensor(b, dtype=torch.float32))
    return module


def from_torch(module: Any, log_std: Optional[Any] = None) -> GaussianMlpPolicy:
    """A psd policy from a module's nn.Linear layers (in order; tanh between them,
    as psd's policies have) and a log std (default: the module's log_std), for
    policy_std "global". ValueError for anything a psd policy cannot compute
    exactly: another activation (as a module or inside forward()), a layer
    without bias, non-finite values; the module is called once to check that
    its forward pass is the policy built."""
    import torch

    if not isinstance(module, torch.nn.Module):
        raise TypeError(f"from_torch: module must be a torch.nn.Module, got {type(module).__name__}")
    linears = [m for m in module.modules() if isinstance(m, torch.nn.Linear)]
    if not linears:
        raise ValueError("from_torch: the module has no nn.Linear layers")
    if log_std is None:
        log_std = getattr(module, "log_std", None)
        if log_std is None:
            raise ValueError("from_torch: give log_std (the module has no log_std attribute)")
    log_std_values = torch.as_tensor(log_std).detach().cpu().float().reshape(-1).tolist()
    sizes = [linears[0].in_features] + [m.out_features for m in linears]
    for a, b in zip(linears, linears[1:]):
        if a.out_features != b.in_features:
            raise ValueError(f"from_torch: layer sizes do not chain ({a.out_features} -> {b.in_features})")
    if len(log_std_values) != sizes[-1]:
        raise ValueError(f"from_torch: log_std has {len(log_std_values)} entries for {sizes[-1]} actions")
    # psd's policies are exactly nn.Linear layers with tanh between them: anything else is refused, never approximated
    allowed = (torch.nn.Linear, torch.nn.Tanh, torch.nn.Identity)
    others = sorted({type(m).__name__ for m in module.modules()
                     if m is not module and not list(m.children()) and not isinstance(m, allowed)})
    if others:
        raise ValueError(f"from_torch: psd's policies are nn.Linear layers with tanh between them; the module also has "
                         f"{', '.join(others)}")
    if any(m.bias is None for m in linears):
        raise ValueError("from_torch: every nn.Linear needs a bias (psd's layers have one)")
    spec = {
        "format": "psd-gaussian-mlp-1",
        "layer_sizes": sizes,
        "weights": [m.weight.detach().cpu().float().reshape(-1).tolist() for m in linears],
        "biases": [m.bias.detach().cpu().float().reshape(-1).tolist() for m in linears],
        "log_std": log_std_values,
    }
    values = [v for key in ("weights", "biases") for layer in spec[key] for v in layer] + log_std_values
    if not all(np.isfinite(values)):
        raise ValueError("from_torch: the module's parameters or log_std are not all finite")
    policy = GaussianMlpPolicy.from_json(json.dumps(spec))
    # the module's own forward pass must be the one psd computes (an activation applied in forward(), a
    # reordered or skipped layer would otherwise give another policy without a word)
    probe = torch.linspace(-1.0, 1.0, 16 * sizes[0], dtype=torch.float32).reshape(16, sizes[0])
    try:
        with torch.no_grad():
            out = module(probe.to(next(module.parameters()).device))
    except Exception as e:  # noqa: BLE001 - any failure means the module cannot be checked
        raise ValueError(f"from_torch: calling the module on a batch of {sizes[0]}-wide observations failed ({e}); "
                         "psd checks that its forward pass is the policy it builds") from e
    mean = out[0] if isinstance(out, (tuple, list)) else out
    if not isinstance(mean, torch.Tensor) or tuple(mean.shape) != (16, sizes[-1]):
        raise ValueError(f"from_torch: the module's forward gave {type(mean).__name__} "
                         f"{tuple(mean.shape) if isinstance(mean, torch.Tensor) else ''}, not a batch of {sizes[-1]} means")
    gap = float(np.max(np.abs(mean.detach().cpu().float().numpy() - policy.mean(probe.numpy()))))
    if not gap <= 1e-4 * max(1.0, float(mean.abs().max())):
        raise ValueError(f"from_torch: the module's forward pass differs from nn.Linear layers with tanh between them "
                         f"by {gap:.3g} (another activation in forward(), or layers used in another order)")
    return policy


class TrainResult:
    """What psd.train returns: .policy (the kept policy, lowest selection objective),
    .final_policy, .best_iteration, .best_objective, .best_alpha and .log (one dict
    per iteration with the columns of psd train --log, unrounded)."""

    def __init__(self, raw: Dict[str, Any]) -> None:
        if not isinstance(raw, dict):
            raise TypeError(f"TrainResult is made by psd.train (from its result dict), not from {type(raw).__name__}")
        missing = [k for k in ("policy", "final_policy", "best_iteration", "best_objective", "best_alpha", "log")
                   if k not in raw]
        if missing:
            raise ValueError(f"TrainResult: the result dict lacks {', '.join(missing)}")
        self.policy: GaussianMlpPolicy = raw["policy"]
        self.final_policy: GaussianMlpPolicy = raw["final_policy"]
        self.best_iteration: int = raw["best_iteration"]
        self.best_objective: float = raw["best_objective"]
        self.best_alpha: npt.NDArray[Any] = raw["best_alpha"]
        self.log: List[Dict[str, float]] = raw["log"]

    def __repr__(self) -> str:
        return (f"TrainResult(best_iteration={self.best_iteration}, best_objective={self.best_objective:.6g}, "
                f"iterations={len(self.log)})")


def _steps_of(trajectory: Any) -> Tuple[npt.NDArray[Any], npt.NDArray[Any]]:
    """(observations the actions saw, actions) of a demonstration of any shape."""
    for o, a in (("obs", "acts"), ("observations", "actions")):
        if isinstance(trajectory, dict) and o in trajectory and a in trajectory:
            obs, acts = trajectory[o], trajectory[a]
            break
        if hasattr(trajectory, o) and hasattr(trajectory, a):
            obs, acts = getattr(trajectory, o), getattr(trajectory, a)
            break
    else:
        raise ValueError("train: a demonstration needs .obs/.acts, .observations/.actions or a dict with those keys")
    obs = np.asarray(obs, dtype=np.float64)
    acts = np.asarray(acts, dtype=np.float64)
    obs = obs.reshape(len(obs), -1)
    acts = acts.reshape(len(acts), -1)
    if len(obs) == len(acts) + 1:  # imitation and Minari keep the final observation
        obs = obs[:-1]
    if len(obs) != len(acts):
        raise ValueError(f"train: a demonstration has {len(obs)} observations for {len(acts)} actions")
    return obs, acts


def _train_on_python_env(env: Any, demos: Sequence[Any], features: Callable[[Any], Any],
                         feature_names: Optional[Sequence[str]], max_episode_steps: Optional[int],
                         policy: Optional[GaussianMlpPolicy], args: _TrainArgs,
                         callback: Optional[Callable[..., Optional[bool]]]) -> Dict[str, Any]:
    vector = _is_vector_env(env)
    observation_space = env.single_observation_space if vector else env.observation_space
    action_space = env.single_action_space if vector else env.action_space
    n_obs = int(np.prod(observation_space.shape))
    n_act = int(np.prod(action_space.shape))
    spec = getattr(env, "spec", None)
    max_steps = int(max_episode_steps or getattr(spec, "max_episode_steps", None) or
                    getattr(env, "max_episode_steps", None) or 1000)
    demo_trajectories, labels = [], []
    for d in demos:
        obs, acts = _steps_of(d)
        demo_trajectories.append(Trajectory(obs, acts, np.asarray(features(d), dtype=np.float64).reshape(-1)))
        label = d.get("label") if isinstance(d, dict) else getattr(d, "label", None)
        labels.append(str(label) if label is not None else "demo")
    if not demo_trajectories:
        raise ValueError("train: no demonstrations")
    k = len(demo_trajectories[0].features)
    names = list(feature_names or getattr(env, "feature_names", None) or [f"f{i}" for i in range(k)])

    def collect(current: GaussianMlpPolicy, seed: int, episodes: Sequence[int]) -> List[Trajectory]:
        out: List[Trajectory] = []
        for i in episodes:
            actor = _EpisodeActor(current, seed, i)
            obs, _ = env.reset(seed=_episode_seed(seed, i))
            observations: List[npt.NDArray[Any]] = [np.asarray(obs, dtype=np.float64).ravel()]
            actions: List[npt.NDArray[Any]] = []
            infos: List[Any] = []
            rewards: List[float] = []
            terminated = truncated = False
            for _ in range(max_steps):
                action = actor.act(observations[-1])
                obs, reward, terminated, truncated, info = env.step(action)
                actions.append(np.asarray(action, dtype=np.float64))
                observations.append(np.asarray(obs, dtype=np.float64).ravel())
                infos.append(info)
                rewards.append(reward)
                if terminated or truncated:
                    break
            else:
                raise RuntimeError(f"train: an episode did not end within {max_steps} steps "
                                   "(set max_episode_steps, or let the environment truncate)")
            obs_array, act_array = np.array(observations), np.array(actions)
            episode: Dict[str, Any] = {"obs": obs_array, "acts": act_array, "infos": infos, "rewards": np.array(rewards),
                                       "terminated": bool(terminated), "truncated": bool(truncated)}
            f = np.asarray(features(episode), dtype=np.float64).reshape(-1)
            out.append(Trajectory(obs_array[:-1], act_array, f, bool(terminated)))
        return out

    def episode_of(record: Dict[str, Any], terminated: bool, truncated: bool) -> Trajectory:
        obs_array, act_array = np.array(record["obs"]), np.array(record["acts"])
        episode: Dict[str, Any] = {"obs": obs_array, "acts": act_array, "infos": record["infos"],
                                   "rewards": np.array(record["rewards"]), "terminated": terminated,
                                   "truncated": truncated}
        f = np.asarray(features(episode), dtype=np.float64).reshape(-1)
        return Trajectory(obs_array[:-1], act_array, f, terminated)

    def collect_vector(current: GaussianMlpPolicy, seed: int, episodes: Sequence[int]) -> List[Trajectory]:
        # num_envs episodes at a time, copy c reset with episode c's seed, each copy acting with that
        # episode's noise: the episodes of the one-environment path, whatever num_envs. A copy whose episode
        # has ended (and the spare copies of a last, short group) is stepped on with a neutral action and not
        # read until the whole group is done, so either of Gymnasium's autoreset modes is right.
        n = int(env.num_envs)
        neutral = _neutral_action(action_space)
        out: List[Trajectory] = []
        for start in range(0, len(episodes), n):
            group = list(episodes[start:start + n])
            seeds = [_episode_seed(seed, i) for i in group]
            obs, _ = env.reset(seed=seeds + seeds[-1:] * (n - len(group)))
            obs = np.asarray(obs, dtype=np.float64).reshape(n, -1)
            actors = [_EpisodeActor(current, seed, i) for i in group]
            records: List[Dict[str, Any]] = [{"obs": [obs[c]], "acts": [], "infos": [], "rewards": []}
                                             for c in range(len(group))]
            done: List[Optional[Trajectory]] = [None] * len(group)
            for _ in range(max_steps):
                actions = np.tile(neutral, (n, 1))
                for c, actor in enumerate(actors):
                    if done[c] is None:
                        actions[c] = np.asarray(actor.act(records[c]["obs"][-1]), dtype=np.float64).reshape(-1)
                result = env.step(actions.reshape((n,) + tuple(action_space.shape)))
                if len(result) != 5:
                    raise ValueError("train: a vector env's step must return Gymnasium's (obs, rewards, terminated, "
                                     f"truncated, infos), got {len(result)} values")
                obs, rewards, terminated, truncated, infos = result
                obs = np.asarray(obs, dtype=np.float64).reshape(n, -1)
                for c in range(len(group)):
                    if done[c] is not None:
                        continue
                    ended = bool(terminated[c]) or bool(truncated[c])
                    final = _final_of(infos, c) if ended else None
                    records[c]["acts"].append(actions[c].copy())
                    records[c]["obs"].append(obs[c] if final is None or final[0] is None else
                                             np.asarray(final[0], dtype=np.float64).ravel())
                    records[c]["infos"].append(final[1] if final is not None and final[1] is not None
                                               else _info_of(infos, c))
                    records[c]["rewards"].append(float(rewards[c]))
                    if ended:
                        done[c] = episode_of(records[c], bool(terminated[c]), bool(truncated[c]))
                if all(d is not None for d in done):
                    break
            else:
                raise RuntimeError(f"train: an episode did not end within {max_steps} steps "
                                   "(set max_episode_steps, or let the environment truncate)")
            out.extend(d for d in done if d is not None)
        return out

    raw: Dict[str, Any] = _train_external(n_obs, n_act, names, demo_trajectories, labels, policy, args, callback,
                                          collect_vector if vector else collect)
    return raw


def _is_vector_env(env: Any) -> bool:
    """Gymnasium's vector interface: num_envs and the single spaces."""
    return hasattr(env, "num_envs") and hasattr(env, "single_observation_space") and hasattr(env, "single_action_space")


def _neutral_action(space: Any) -> npt.NDArray[Any]:
    """What a finished copy of a vector env is stepped with: the middle of a box, its finite bound where it
    is bounded on one side only, 0 where it is unbounded."""
    shape = tuple(space.shape)
    low = np.broadcast_to(np.asarray(getattr(space, "low", np.zeros(shape)), dtype=np.float64), shape).reshape(-1)
    high = np.broadcast_to(np.asarray(getattr(space, "high", np.zeros(shape)), dtype=np.float64), shape).reshape(-1)
    middle = np.where(np.isfinite(low) & np.isfinite(high), (low + high) / 2, 0.0)
    return np.where(np.isfinite(low) & ~np.isfinite(high), low, np.where(~np.isfinite(low) & np.isfinite(high), high,
                                                                          middle))


def _final_of(infos: Any, c: int) -> Optional[Tuple[Any, Any]]:
    """(final observation, final info) of copy c from a same-step autoreset (Gymnasium 0.29's
    final_observation / final_info with their _ masks, or psd's _final), None without them."""
    if not isinstance(infos, dict):
        return None
    mask = infos.get("_final_observation", infos.get("_final"))
    if mask is None or not bool(np.asarray(mask)[c]):
        return None
    observation = infos["final_observation"][c] if "final_observation" in infos else None
    info = infos["final_info"][c] if "final_info" in infos else None
    return observation, info


def _info_of(infos: Any, c: int) -> Dict[str, Any]:
    """Copy c's entries of a vector env's infos dict (Gymnasium: arrays with _key masks)."""
    if isinstance(infos, (list, tuple)):
        return dict(infos[c])
    if not isinstance(infos, dict):
        return {}
    out = {}
    for key, value in infos.items():
        if key.startswith("_") or key in ("final_observation", "final_info"):
            continue
        mask = infos.get("_" + key)
        if mask is not None and not bool(np.asarray(mask)[c]):
            continue
        try:
            out[key] = value[c]
        except (TypeError, IndexError, KeyError):
            out[key] = value
    return out


Callback = Callable[..., Optional[bool]]


def _three_arguments(callback: Optional[Callback]) -> Optional[Callback]:
    """The user's callback as (iteration, row, policy): one that takes two is called with two."""
    if callback is None:
        return None
    if not callable(callback):
        raise TypeError(f"train: callback must be callable, got {type(callback).__name__}")
    user: Callback = callback
    try:
        parameters = inspect.signature(user).parameters.values()
    except (TypeError, ValueError):  # a builtin without a signature: the documented two arguments
        return lambda iteration, row, policy: user(iteration, row)
    positional = [p for p in parameters if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if any(p.kind == p.VAR_POSITIONAL for p in parameters) or len(positional) >= 3:
        return user
    return lambda iteration, row, policy: user(iteration, row)


def _with_progress(callback: Optional[Callback], iterations: int) -> Callback:
    """callback, after a progress line on standard error (at most one per second, and the last)."""
    start = time.monotonic()
    last = [-1.0]

    def report(iteration: int, row: Dict[str, float], policy: GaussianMlpPolicy) -> Optional[bool]:
        now = time.monotonic() - start
        done = iteration + 1
        if now - last[0] >= 1.0 or done == iterations:
            last[0] = now
            eta = now / done * (iterations - done)
            print(f"psd.train: iteration {done}/{iterations}  objective {row['train/objective']:.4f}  "
                  f"elapsed {now:.1f}s  ETA {eta:.1f}s", file=sys.stderr, flush=True)
        return None if callback is None else callback(iteration, row, policy)

    return report


def train(env: Any, demos: Union[str, "os.PathLike[str]", Sequence[Any]], *,
          config: Optional[TrainConfig] = None, policy: Optional[GaussianMlpPolicy] = None,
          bc_iterations: Optional[int] = None, iterations: Optional[int] = None, rollouts: Optional[int] = None,
          signal: Optional[str] = None, alpha: Optional[str] = None, alpha_update: Optional[str] = None,
          learning_rate: Optional[float] = None, alpha_learning_rate: Optional[float] = None, reg: Optional[float] = None,
          margin: Optional[float] = None, seed: Optional[int] = None,
          checkpoint: Optional[Union[str, "os.PathLike[str]"]] = None, checkpoint_every: Optional[int] = None,
          resume: bool = False,
          callback: Optional[Callable[..., Optional[bool]]] = None,
          features: Optional[Callable[[Any], Any]] = None, feature_names: Optional[Sequence[str]] = None,
          max_episode_steps: Optional[int] = None, hidden: Optional[Sequence[int]] = None,
          initial_std: Optional[float] = None, policy_std: Optional[str] = None, progress: bool = False) -> TrainResult:
    """Policy-model PSD, Algorithm 1: `psd train` from Python.

    env: psd.envs.PointBot() or psd.envs.Reacher(), or any object with
    Gymnasium's reset(seed=...) / step(action) and observation_space /
    action_space shapes. demos: a <stem>.csv path beside its <stem>_steps.csv
    (as psd train --demos takes; built-in environments) or trajectories
    (psd's, imitation's .obs/.acts, Minari's .observations/.actions, dicts).

    config: a psd.TrainConfig (default: TrainConfig(), Appendix C.2's
    settings), the same description `psd train --config` reads; each keyword
    given (not None) overrides its field: bc_iterations (3000), iterations
    (2000), rollouts (30), signal (demo-normalization: eq. 10;
    weighted-best-match: eq. 11; average-subdominance), alpha ("fixed", or
    "learned": PSD-alpha*), alpha_update (ascent), learning_rate (3e-5),
    alpha_learning_rate (5e-4), reg (lambda, 1e-3), margin (beta, 1e-3),
    seed (0), checkpoint_every (100), and behaviour cloning's policy:
    hidden ((64, 64, 64, 64), Appendix C), initial_std (0.5), policy_std
    ("state": the standard deviation a head of the network, Appendix C; or
    "global": one parameter per action dimension).
    The same settings give the policy `psd train` writes, bit for bit.
    progress=True prints a line per second on standard error: iteration,
    objective, elapsed time and ETA. Ctrl-C stops the run with
    KeyboardInterrupt (with a checkpoint path, resume=True continues it).

    A vector environment (Gymnasium's interface: num_envs,
    single_observation_space, single_action_space, reset(seed=[...]) and a
    step over num_envs actions) steps num_envs episodes per call, each copy
    reset with its episode's seed: the same episodes, and so the same
    result, as one copy of it gives. psd.envs.make_vec's trains as its
    built-in environment does.

    For your own environment the episodes are stepped in Python, everything
    else runs in C++ as for the built-in ones (behaviour cloning, the
    matching, the signal, alpha, Adam, model selection, checkpoints), with
    the same episode seeds and action noise. features(trajectory) gives the
    cost features of a demonstration (as given) and of each episode, passed
    as a dict with "obs" (T + 1 rows), "acts", "infos", "rewards",
    "terminated", "truncated" (default: env.features); feature_names
    default to env.feature_names; episodes longer than max_episode_steps
    (default env.spec.max_episode_steps, else 1000) are an error.

    policy=None starts from behaviour cloning (bc_iterations Adam steps,
    seeded by seed), as the CLI does. callback(iteration, log_row) or
    callback(iteration, log_row, policy) (the policy after that iteration's
    update, a copy) sees each iteration; it may
    return False to stop after that iteration (with a checkpoint path, the
    run is checkpointed there and resume=True continues it).
    """
    if config is not None and not isinstance(config, TrainConfig):
        raise TypeError(f"train: config must be a psd.TrainConfig, got {type(config).__name__}")
    given = {"bc_iterations": bc_iterations, "iterations": iterations, "rollouts": rollouts, "signal": signal,
             "alpha": alpha, "alpha_update": alpha_update, "learning_rate": learning_rate,
             "alpha_learning_rate": alpha_learning_rate, "reg": reg, "margin": margin, "seed": seed,
             "checkpoint_every": checkpoint_every, "hidden": None if hidden is None else tuple(hidden),
             "initial_std": initial_std, "policy_std": policy_std}
    run = (config or TrainConfig()).replace(**{k: v for k, v in given.items() if v is not None})
    callback = _three_arguments(callback)
    if progress:
        callback = _with_progress(callback, run.iterations)
    args = _TrainArgs(json.dumps(run.options()), None if checkpoint is None else os.fspath(checkpoint), resume)
    built_in = getattr(env, "built_in", None)
    if callable(built_in):  # psd.envs.make_vec's: its environment trains in C++ as psd.envs.make's does
        env = built_in()
    core = getattr(env, "_core", None)
    if core is not None:
        demos_arg: Any = os.fspath(demos) if isinstance(demos, (str, os.PathLike)) else list(demos)
        return TrainResult(core.train(demos_arg, policy, args, callback))
    if not (hasattr(env, "reset") and hasattr(env, "step") and
            ((hasattr(env, "observation_space") and hasattr(env, "action_space")) or _is_vector_env(env))):
        raise ValueError("train: env needs Gymnasium's reset, step, observation_space and action_space "
                         "(or a vector env's num_envs, single_observation_space and single_action_space)")
    features_fn = features or getattr(env, "features", None)
    if not callable(features_fn):
        raise ValueError("train: give features=callable(trajectory) (or an env with a features method)")
    if isinstance(demos, (str, os.PathLike)):
        raise ValueError("train: demonstration files need a built-in environment; give your env's demonstrations "
                         "as trajectories")
    return TrainResult(_train_on_python_env(env, list(demos), features_fn, feature_names, max_episode_steps, policy,
                                            args, callback))


def behavior_cloning(env: Any, demos: Union[str, "os.PathLike[str]", Sequence[Any]], *, iterations: int = 3000,
                     batch_size: int = 256, learning_rate: float = 1e-3, hidden: Sequence[int] = (64, 64, 64, 64),
                     initial_std: float = 0.5, policy_std: str = "state", seed: int = 0) -> GaussianMlpPolicy:
    """Behaviour cloning (maximum likelihood of the demonstrated actions under a
    Gaussian MLP policy), the start of psd.train and of Section 4.3's learners.

    env: a built-in environment (psd.envs.PointBot(), ...) or any object with
    Gymnasium's observation_space and action_space. demos: a <stem>.csv path
    (built-in environments) or trajectories, as psd.train takes them. The
    defaults are psd train's: 3000 Adam steps of 256 pairs drawn with
    replacement, learning rate 1e-3, Appendix C's 4 x 64 tanh network, initial
    std 0.5, policy_std "state" (a head of the network, Appendix C; or
    "global": one parameter per action dimension). The same
    arguments give the same policy; Ctrl-C stops it with KeyboardInterrupt."""
    core = getattr(env, "_core", None)
    if core is not None:
        n_obs, n_act = core.observation_size, core.action_size
    elif hasattr(env, "observation_space") and hasattr(env, "action_space"):
        n_obs = int(np.prod(env.observation_space.shape))
        n_act = int(np.prod(env.action_space.shape))
    else:
        raise ValueError("behavior_cloning: env needs Gymnasium's observation_space and action_space")
    if isinstance(demos, (str, os.PathLike)):
        if core is None:
            raise ValueError("behavior_cloning: demonstration files need a built-in environment; give trajectories")
        trajectories = list(env.read_steps_csv(demos))
    else:
        trajectories = []
        for d in demos:
            if isinstance(d, Trajectory):
                trajectories.append(d)
            else:
                obs, acts = _steps_of(d)
                trajectories.append(Trajectory(obs, acts, np.zeros(1)))
    if not trajectories:
        raise ValueError("behavior_cloning: no demonstrations")
    for name, value in (("iterations", iterations), ("batch_size", batch_size), ("seed", seed)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"behavior_cloning: {name} must be an integer, got {value!r}")
    if seed < 0:
        raise ValueError(f"behavior_cloning: seed must be >= 0, got {seed}")
    options = {"iterations": int(iterations), "batch_size": int(batch_size), "learning_rate": float(learning_rate),
               "hidden": [int(h) for h in hidden], "initial_std": float(initial_std), "policy_std": policy_std,
               "seed": int(seed)}
    return _behavior_cloning(trajectories, n_obs, n_act, json.dumps(options))
