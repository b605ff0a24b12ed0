"""Exact transport as differentiable PyTorch functions.

    value = psd.torch.emd2(a, b, M)                 # <G*, M>, exact
    value = psd.torch.matched_subdominance(x, y, alpha, margin)   # eq. (8)

Both solve on the CPU with psd's network simplex and return a 0-d tensor
of the input's dtype on the input's device. Gradients (the optimal value's
envelope): with respect to M the optimal plan G*; to a and b the dual
potentials, centred so that a.u = b.v (only their differences matter, since
a and b keep equal sums); to the features through eq. (7)'s subgradient
sum_j G*_ij alpha_k [alpha_k (x_ik - y_jk) + beta > 0] (and its negative for
y), to alpha sum_ij G*_ij (x_ik - y_jk) [...], computed by the library's
dominance::subdominance_gradient, as Algorithm 1's alpha step uses it.
Where the optimal plan is not unique these are one subgradient.
"""

from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np
import torch

from . import _psd
from ._psd import emd2 as _emd2
from ._psd import match as _match

__all__ = ["emd2", "matched_subdominance"]


def _numpy(t: torch.Tensor) -> np.ndarray:
    return t.detach().to("cpu", torch.float64).contiguous().numpy()


class _Emd2(torch.autograd.Function):
    @staticmethod
    def forward(ctx: Any, a: torch.Tensor, b: torch.Tensor, M: torch.Tensor) -> torch.Tensor:  # type: ignore[override]
        value, log = _emd2(_numpy(a), _numpy(b), _numpy(M), numItermax=2**62, return_matrix=True)
        if log.get("result_code", 1) != 1:
            raise RuntimeError(f"psd.torch.emd2: the network simplex did not reach optimality ({log.get('warning')})")
        like = dict(dtype=M.dtype, device=M.device)
        ctx.save_for_backward(torch.as_tensor(log["G"], **like), torch.as_tensor(log["u"], **like),
                              torch.as_tensor(log["v"], **like))
        return torch.tensor(value, **like)

    @staticmethod
    def backward(ctx: Any, grad: torch.Tensor) -> Tuple[Optional[torch.Tensor], ...]:  # type: ignore[override]
        plan, u, v = ctx.saved_tensors
        return grad * u, grad * v, grad * plan


def emd2(a: torch.Tensor, b: torch.Tensor, M: torch.Tensor) -> torch.Tensor:
    """The exact optimal transport value <G*, M> (POT's ot.emd2), differentiable in a, b and M.
    a (N,), b (M,): histograms with equal sums; M: N x M costs."""
    return _Emd2.apply(a, b, M)


class _MatchedSubdominance(torch.autograd.Function):
    @staticmethod
    def forward(ctx: Any, x: torch.Tensor, y: torch.Tensor, alpha: torch.Tensor, margin: float) -> torch.Tensor:  # type: ignore[override]
        xn, yn, an = _numpy(x), _numpy(y), _numpy(alpha)
        r = _match(xn, yn, alpha=an, margin=margin)
        plan = r.plan  # scipy.sparse COO of the optimal plan's non-zero entries
        # eq. (7)'s subgradient over the plan, by the library (dominance::subdominance_gradient)
        gx, gy, galpha = _psd._subdominance_gradient(xn, yn, plan.row.astype(np.int32), plan.col.astype(np.int32),
                                                     plan.data.astype(np.float64), an, margin)
        like = dict(dtype=x.dtype, device=x.device)
        ctx.save_for_backward(torch.as_tensor(gx, **like), torch.as_tensor(gy, **like),
                              torch.as_tensor(galpha, dtype=alpha.dtype, device=alpha.device))
        return torch.tensor(r.value, **like)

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
    return _MatchedSubdominance.apply(imitator_features, demo_features, alpha, float(margin))
