"""Sample sets from trajectories of any source (imitation, Minari, dicts, psd itself)."""

from __future__ import annotations

from typing import Any, Callable, Optional, Sequence, Union

import numpy as np

from ._psd import SampleSet

__all__ = ["from_trajectories"]


def _steps(trajectory: Any) -> Any:
    """The trajectory itself, after checking that it has observations and actions
    under one of the conventions we accept."""
    pairs = (("obs", "acts"), ("observations", "actions"))
    for o, a in pairs:
        if isinstance(trajectory, dict):
            if o in trajectory and a in trajectory:
                return trajectory
        elif hasattr(trajectory, o) and hasattr(trajectory, a):
            return trajectory
    raise ValueError("from_trajectories: a trajectory needs .obs/.acts (imitation), .observations/.actions "
                     "(Minari, psd) or a dict with those keys; got " + type(trajectory).__name__)


def from_trajectories(trajectories: Sequence[Any], features: Union[str, Callable[[Any], Any]],
                      weights: Optional[Sequence[float]] = None, labels: Optional[Sequence[str]] = None,
                      names: Optional[Sequence[str]] = None) -> SampleSet:
    """A psd.SampleSet of the trajectories' reward features f(xi), one row each.

    trajectories: imitation's Trajectory (.obs with one more row than .acts),
    Minari's EpisodeData (.observations / .actions), psd.Trajectory, or dicts
    with either pair of keys. features: a callable on one trajectory returning
    its K features, or the name of a built-in environment ("pointbot",
    "reacher"), whose features the trajectories must carry (.features, as
    psd's rollouts and demonstration files do: recomputing them from float32
    observations would not give psd's numbers). weights: probabilities
    (default uniform); labels: the demonstrated mode of each; names: feature
    names (default: the built-in environment's, else f0, f1, ...).
    """
    items = [_steps(t) for t in trajectories]
    if not items:
        raise ValueError("from_trajectories: no trajectories")
    if isinstance(features, str):
        from . import envs

        if features not in envs.names():
            raise ValueError(f"from_trajectories: features={features!r} is not a registered environment {tuple(envs.names())}")
        env = envs.make(features)
        rows = [env.features(t) for t in items]
        if names is None:
            names = env.feature_names
    elif callable(features):
        rows = [np.asarray(features(t), dtype=np.float64).reshape(-1) for t in items]
    else:
        raise ValueError("from_trajectories: features must be a callable or a built-in environment's name")
    k = {len(r) for r in rows}
    if len(k) != 1:
        raise ValueError(f"from_trajectories: the trajectories have different numbers of features {sorted(k)}")
    return SampleSet(np.vstack(rows), weights=None if weights is None else np.asarray(weights, dtype=np.float64),
                     names=None if names is None else list(names), labels=None if labels is None else list(labels))
