"""psd.GaussianMlpPolicy to and from PyTorch, and psd.train.

to_torch(policy) gives a torch.nn.Module whose forward(obs) returns (mean,
log_std), the same function as policy.mean to float rounding;
from_torch(module, log_std) turns an MLP of nn.Linear layers with tanh
between them back into a psd policy. PyTorch is imported only when these
are called.
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from ._psd import GaussianMlpPolicy

__all__ = ["to_torch", "from_torch", "train", "TrainResult"]


def to_torch(policy: GaussianMlpPolicy) -> Any:
    """A torch.nn.Module (float32) computing policy's mean; forward(obs) -> (mean, log_std)."""
    import torch

    spec = json.loads(policy.to_json())
    sizes: List[int] = spec["layer_sizes"]

    class GaussianMlpModule(torch.nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.layers = torch.nn.ModuleList(
                [torch.nn.Linear(sizes[i], sizes[i + 1]) for i in range(len(sizes) - 1)])
            self.log_std = torch.nn.Parameter(torch.tensor(spec["log_std"], dtype=torch.float32))

        def forward(self, obs: "torch.Tensor") -> Any:
            x = obs
            for i, layer in enumerate(self.layers):
                x = layer(x)
                if i + 1 < len(self.layers):
                    x = torch.tanh(x)
            return x, self.log_std

    module = GaussianMlpModule()
    with torch.no_grad():
        for layer, w, b in zip(module.layers, spec["weights"], spec["biases"]):
            layer.weight.copy_(torch.tensor(w, dtype=torch.float32).reshape(layer.out_features, layer.in_features))
            layer.bias.copy_(torch.tensor(b, dtype=torch.float32))
    return module


def from_torch(module: Any, log_std: Optional[Any] = None) -> GaussianMlpPolicy:
    """A psd policy from a module's nn.Linear layers (in order; tanh between them,
    as psd's policies have) and a log std (default: the module's log_std)."""
    import torch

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
    spec = {
        "format": "psd-gaussian-mlp-1",
        "layer_sizes": sizes,
        "weights": [m.weight.detach().cpu().float().reshape(-1).tolist() for m in linears],
        "biases": [m.bias.detach().cpu().float().reshape(-1).tolist() for m in linears],
        "log_std": log_std_values,
    }
    return GaussianMlpPolicy.from_json(json.dumps(spec))


class TrainResult:
    """What psd.train returns: .policy (the kept policy, lowest selection objective),
    .final_policy, .best_iteration, .best_objective, .best_alpha and .log (one dict
    per iteration with the columns of psd train --log, unrounded)."""

    def __init__(self, raw: Dict[str, Any]) -> None:
        self.policy: GaussianMlpPolicy = raw["policy"]
        self.final_policy: GaussianMlpPolicy = raw["final_policy"]
        self.best_iteration: int = raw["best_iteration"]
        self.best_objective: float = raw["best_objective"]
        self.best_alpha: npt.NDArray[Any] = raw["best_alpha"]
        self.log: List[Dict[str, float]] = raw["log"]

    def __repr__(self) -> str:
        return (f"TrainResult(best_iteration={self.best_iteration}, best_objective={self.best_objective:.6g}, "
                f"iterations={len(self.log)})")


def train(env: Any, demos: Union[str, "os.PathLike[str]", Sequence[Any]], *,
          policy: Optional[GaussianMlpPolicy] = None, bc_iterations: int = 3000, iterations: int = 2000,
          rollouts: int = 30, signal: str = "demo-normalization", alpha: str = "fixed", alpha_update: str = "ascent",
          learning_rate: float = 3e-5, alpha_learning_rate: float = 5e-4, reg: float = 1e-3, margin: float = 1e-3,
          seed: int = 0, checkpoint: Optional[Union[str, "os.PathLike[str]"]] = None, checkpoint_every: int = 100,
          resume: bool = False,
          callback: Optional[Callable[[int, Dict[str, float]], Optional[bool]]] = None) -> TrainResult:
    """Policy-model PSD, Algorithm 1, on a built-in environment: `psd train` from Python.

    env: psd.envs.PointBot() or psd.envs.Reacher(). demos: a <stem>.csv path
    beside its <stem>_steps.csv (as psd train --demos takes) or trajectories
    (env.read_steps_csv, env.rollout). policy=None starts from behaviour
    cloning (bc_iterations Adam steps, seeded by seed), as the CLI does.
    signal: demo-normalization (eq. 10), weighted-best-match (eq. 11) or
    average-subdominance; alpha: "fixed" or "learned" (PSD-alpha*). The
    defaults are the CLI's (Appendix C.2's), and the same arguments give the
    policy `psd train` writes, bit for bit. callback(iteration, log_row) may
    return False to stop after that iteration (with a checkpoint path, the
    run is checkpointed there and resume=True continues it).
    """
    core = getattr(env, "_core", None)
    if core is None:
        raise NotImplementedError(
            "psd.train runs on psd.envs.PointBot and psd.envs.Reacher; for your own environment, collect rollouts "
            "yourself and use psd.signal for Algorithm 1's per-rollout weights (examples/python/train_psd_torch.py)")
    if alpha not in ("fixed", "learned"):
        raise ValueError(f"alpha: expected 'fixed' or 'learned', got {alpha!r}")
    demos_arg: Any = os.fspath(demos) if isinstance(demos, (str, os.PathLike)) else list(demos)
    raw = core.train(demos_arg, policy, bc_iterations, iterations, rollouts, signal, alpha == "learned", alpha_update,
                     learning_rate, alpha_learning_rate, reg, margin, seed,
                     None if checkpoint is None else os.fspath(checkpoint), checkpoint_every, resume, callback)
    return TrainResult(raw)
