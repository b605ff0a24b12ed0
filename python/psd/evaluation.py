"""evaluate and certify with the argument order of the other evaluation
functions: (imitator, demos), as match, pareto_dominance, dominance_rate, pss,
signal and subdominance_matrix take them. Until psd 0.x they took (demos,
imitator); a positional call therefore warns (FutureWarning) that the order
changed, and keywords (imitator=..., demos=...) are the unambiguous form."""

from __future__ import annotations

import warnings
from typing import Any, Dict, Tuple

from ._psd import certify as _certify
from ._psd import evaluate as _evaluate

__all__ = ["evaluate", "certify"]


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
