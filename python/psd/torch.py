"""Exact transport as differentiable PyTorch functions.

    value = psd.torch.emd2(a, b, M)                 # <G*, M>, exact
    value = psd.torch.matched_subdominance(x, y, alpha, margin)   # eq. (8)

Both solve on the CPU with psd's network simplex and return a 0-d tensor
of the input's dtype on the input's device (emd2 also a (B,) tensor for a
B x N x M batch of costs). Gradients (the optimal value's envelope): with
respect to M the optimal plan G*; to a and b the dual potentials minus their
mean, POT's choice (only sum-zero directions keep a and b of equal sums, and
this is the duals' projection onto them); to the features through eq. (7)'s subgradient
sum_j G*_ij alpha_k [alpha_k (x_ik - y_jk) + beta > 0] (and its negative for
y), to alpha sum_ij G*_ij (x_ik - y_jk) [...], computed by the library's
dominance::subdominance_gradient, as Algorithm 1's alpha step uses it.
Where the optimal plan is not unique these are one subgradient.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import torch

from . import _psd
from ._psd import emd2 as _emd2
from ._psd import match as _match

__all__ = ["emd2", "emd2_with_log", "matched_subdominance"]


def _numpy(t: torch.Tensor) -> "np.ndarray[Any, Any]":
    array: "np.ndarray[Any, Any]" = t.detach().to("cpu", torch.float64).contiguous().numpy()
    return array


class _Emd2(torch.autograd.Function):
    """<G*, M> of one problem or of a B x N x M batch; the numpy log is left in `out`."""

    @staticmethod
    def forward(ctx: Any, a: torch.Tensor, b: torch.Tensor, M: torch.Tensor,  # type: ignore[override]
                options: Dict[str, Any], out: List[Dict[str, Any]]) -> torch.Tensor:
        value, log = _emd2(_numpy(a), _numpy(b), _numpy(M), return_matrix=True, **options)
        out.append(log)
        # gradients in a and b: the duals projected onto sum-zero directions (u - mean u), POT's choice;
        # a and b keep equal sums, so only such directions exist
        u = log["u"] - log["u"].mean(axis=-1, keepdims=True)
        v = log["v"] - log["v"].mean(axis=-1, keepdims=True)
        ctx.save_for_backward(torch.as_tensor(log["G"], dtype=M.dtype, device=M.device),
                              torch.as_tensor(u, dtype=a.dtype, device=a.device),
                              torch.as_tensor(v, dtype=b.dtype, device=b.device))
        ctx.shapes = (a.shape, b.shape)
        return torch.as_tensor(np.asarray(value), dtype=a.dtype, device=a.device)

    @staticmethod
    def backward(ctx: Any, grad: torch.Tensor) -> Tuple[Optional[torch.Tensor], ...]:  # type: ignore[override]
        plan, u, v = ctx.saved_tensors
        a_shape, b_shape = ctx.shapes
        if plan.dim() == 2:
            return grad * u, grad * v, grad * plan, None, None
        # a batch: one gradient per problem; a histogram shared by every problem gets their sum
        ga, gb = grad[:, None] * u, grad[:, None] * v
        return (ga if len(a_shape) == 2 else ga.sum(0)), (gb if len(b_shape) == 2 else gb.sum(0)), \
            grad[:, None, None] * plan, None, None


def _histogram(h: Any, size: int, like: torch.Tensor) -> torch.Tensor:
    """POT's empty histogram (uniform) and array-likes as tensors like `like`."""
    if isinstance(h, torch.Tensor):
        return h if h.numel() else torch.full((size,), 1.0 / size, dtype=like.dtype, device=like.device)
    array = np.asarray(h, dtype=np.float64)
    if array.size == 0:
        array = np.full(size, 1.0 / size)
    return torch.as_tensor(array, dtype=like.dtype, device=like.device)


def emd2_with_log(a: Any, b: Any, M: torch.Tensor, numItermax: int = 100000, center_dual: bool = True,
                  numThreads: Any = None) -> Tuple[torch.Tensor, Dict[str, Any]]:
    """psd.emd2 on torch tensors: the value (0-d, or (B,) for a B x N x M batch),
    differentiable in a, b and M, and the log of psd.emd2 with its arrays as tensors."""
    if not isinstance(M, torch.Tensor):
        M = torch.as_tensor(np.asarray(M, dtype=np.float64))
    if M.dim() not in (2, 3):
        raise ValueError(f"M: expected an N x M cost or a B x N x M batch of costs, got {M.dim()} dimension(s)")
    given = next((h for h in (a, b) if isinstance(h, torch.Tensor) and h.numel()), M)
    at = _histogram(a, M.shape[-2], given)
    bt = _histogram(b, M.shape[-1], given)
    if M.dim() == 2 and bt.dim() == 2:
        raise ValueError("b: a 2-D b (one histogram per column) is not supported with torch tensors; "
                         "give a B x N x M batch of costs with b of shape (B, M)")
    out: List[Dict[str, Any]] = []
    value: torch.Tensor = _Emd2.apply(at, bt, M, dict(numItermax=numItermax, center_dual=center_dual,
                                                      numThreads=numThreads), out)
    log = dict(out[0])
    for key in ("G", "u", "v", "cost"):
        log[key] = torch.as_tensor(np.asarray(log[key]), dtype=given.dtype, device=given.device)
    return value, log


def emd2(a: torch.Tensor, b: torch.Tensor, M: torch.Tensor) -> torch.Tensor:
    """The exact optimal transport value <G*, M> (POT's ot.emd2), differentiable in a, b and M.
    a (N,), b (M,): histograms with equal sums; M: N x M costs, or a B x N x M batch
    (then a value per problem, a and b (N,) / (M,) shared or (B, N) / (B, M)).
    Raises RuntimeError when the network simplex stops before optimality."""
    value, log = emd2_with_log(a, b, M, numItermax=2**62)
    if bool((torch.as_tensor(np.asarray(log["result_code"])) != 1).any()):
        raise RuntimeError(f"psd.torch.emd2: the network simplex did not reach optimality ({log.get('warning')})")
    return value


class _MatchedSubdominance(torch.autograd.Function):
    @staticmethod
    def forward(ctx: Any, x: torch.Tensor, y: torch.Tensor, alpha: torch.Tensor, margin: float) -> torch.Tensor:  # type: ignore[override]
        xn, yn, an = _numpy(x), _numpy(y), _numpy(alpha)
        r = _match(xn, yn, alpha=an, margin=margin)
        plan = r.plan  # scipy.sparse COO of the optimal plan's non-zero entries
        # eq. (7)'s subgradient over the plan, by the library (dominance::subdominance_gradient)
        gx, gy, galpha = _psd._subdominance_gradient(xn, yn, plan.row.astype(np.int32), plan.col.astype(np.int32),
                                                     plan.data.astype(np.float64), an, margin)
        ctx.save_for_backward(torch.as_tensor(gx, dtype=x.dtype, device=x.device),
                              torch.as_tensor(gy, dtype=x.dtype, device=x.device),
                              torch.as_tensor(galpha, dtype=alpha.dtype, device=alpha.device))
        return torch.tensor(r.value, dtype=x.dtype, device=x.device)

    @staticmethod
    def backward(ctx: Any, grad: torch.Tensor) -> Tuple[Optional[torch.Tensor], ...]:  # type: ignore[override]
        gx, gy, galpha = ctx.saved_tensors
        return grad * gx, grad * gy, grad.to(galpha.dtype) * galpha, None


def matched_subdominance(imitator_features: torch.Tensor, demo_features: torch.Tensor,
                         alpha: Optional[torch.Tensor] = None, margin: float = 0.0) -> torch.Tensor:
    """Matched subdominance, eq. (8), of N imitator samples against M demonstrations
    (uniform weights, cost sense), exact; differentiable in both feature sets and alpha.
    imitator_features (N x K), demo_features (M x K), alpha (K,) > 0 (default ones), margin >= 0."""
    if alpha is None:
        alpha = torch.ones(imitator_features.shape[1], dtype=imitator_features.dtype, device=imitator_features.device)
    if margin < 0:
        raise ValueError(f"margin must be >= 0, got {margin}")
    value: torch.Tensor = _MatchedSubdominance.apply(imitator_features, demo_features, alpha, float(margin))
    return value
