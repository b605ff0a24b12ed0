"""psd.emd and psd.emd2: POT's ot.emd / ot.emd2 for numpy arrays and torch tensors.

numpy in, numpy out: the C++ functions (psd._psd.emd, psd._psd.emd2) directly.
torch tensors in (any of a, b, M), torch out as POT gives them: the plan and
the log's arrays in the dtype and device of a (of b when a is empty, else of
M); emd2's value differentiable in a, b and M through psd.torch. A B x N x M
M is a batch of B problems, solved on psd's thread pool.
"""

from __future__ import annotations

import functools
from typing import Any, Callable, TypeVar

import numpy as np

from . import _psd

_F = TypeVar("_F", bound=Callable[..., Any])


class EmdInputError(ValueError, AssertionError):
    """Bad arguments to psd.emd / psd.emd2 (sizes that do not fit, unequal
    masses, non-finite entries): a ValueError as everywhere in psd, and an
    AssertionError too, which is what POT's ot.emd raises for the same mistakes."""


def _pot_errors(function: _F) -> _F:
    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return function(*args, **kwargs)
        except EmdInputError:
            raise
        except ValueError as error:
            raise EmdInputError(str(error)) from None
    return wrapper  # type: ignore[return-value]


def _torch_in(*values: Any) -> bool:
    return any(type(v).__module__.split(".")[0] == "torch" for v in values)


def _like(a: Any, b: Any, M: Any) -> Any:
    """POT's type_as: a if non-empty, else b if non-empty, else M."""
    for h in (a, b):
        if _torch_in(h) and h.numel():
            return h
    return M


def _to_numpy(value: Any) -> Any:
    if _torch_in(value):
        return value.detach().to("cpu").numpy()
    return value


@_pot_errors
def emd(a: Any, b: Any, M: Any, numItermax: int = 100000, log: bool = False, center_dual: bool = True,
        numThreads: Any = None) -> Any:
    if not _torch_in(a, b, M):
        return _psd.emd(a, b, M, numItermax=numItermax, log=log, center_dual=center_dual, numThreads=numThreads)
    import torch

    like = _like(a, b, M)
    out = _psd.emd(_to_numpy(a), _to_numpy(b), _to_numpy(M), numItermax=numItermax, log=log, center_dual=center_dual,
                   numThreads=numThreads)

    def tensor(x: Any) -> Any:
        return torch.as_tensor(np.asarray(x), dtype=like.dtype, device=like.device)

    if not log:
        return tensor(out)
    plan, info = out
    info = dict(info)
    info["u"], info["v"] = tensor(info["u"]), tensor(info["v"])
    return tensor(plan), info


@_pot_errors
def emd2(a: Any, b: Any, M: Any, processes: int = 1, numItermax: int = 100000, log: bool = False,
         return_matrix: bool = False, center_dual: bool = True, numThreads: Any = None) -> Any:
    if not _torch_in(a, b, M):
        return _psd.emd2(a, b, M, processes=processes, numItermax=numItermax, log=log, return_matrix=return_matrix,
                         center_dual=center_dual, numThreads=numThreads)
    import torch

    from . import torch as psd_torch

    if not isinstance(M, torch.Tensor):
        M = torch.as_tensor(np.asarray(M, dtype=np.float64))
    value, info = psd_torch.emd2_with_log(a, b, M, numItermax=numItermax, center_dual=center_dual, numThreads=numThreads)
    if not (log or return_matrix):
        return value
    if not return_matrix:
        info.pop("G")
    return value, info


def _without_signature(doc: Any) -> str:
    """pybind11's docstring less its first line, the C++ signature (help() shows the Python one)."""
    text = str(doc or "")
    first, _, rest = text.partition("\n")
    return rest.lstrip("\n") if "(" in first and ")" in first else text


emd.__doc__ = _without_signature(_psd.emd.__doc__)
emd2.__doc__ = _without_signature(_psd.emd2.__doc__)
