"""Statistics over seeds with intervals: psd's C++ psd::stats, the numbers
Table 2's claims are judged by (docs/statistics.md).

    import psd
    ci = psd.stats.bootstrap_ci(per_seed_scores, "iqm", seed=0)
    ci.estimate, ci.low, ci.high

Point estimates: mean, median, iqm (interquartile mean, scipy.stats.trim_mean
with 0.25). Intervals are percentile bootstraps (as scipy.stats.bootstrap's
method="percentile"), stratified over tasks when given a list of samples;
paired_ci bootstraps the per-seed differences; probability_of_improvement is
the Mann-Whitney statistic over n m; sign_test and wilcoxon are exact; holm
adjusts p-values. Every resample comes from `seed`, so the same seed gives
the same interval whatever the thread count.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable, List, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import _psd

__all__ = ["Interval", "TestResult", "mean", "median", "iqm", "bootstrap_ci", "paired_ci", "probability_of_improvement",
           "probability_of_improvement_ci", "sign_test", "wilcoxon", "holm"]

Statistic = Union[str, Callable[[Any], float]]


@dataclasses.dataclass(frozen=True)
class Interval:
    """An estimate (the statistic of the data) and its percentile-bootstrap interval."""

    estimate: float
    low: float
    high: float
    confidence: float
    n: int

    def to_dict(self) -> dict:  # type: ignore[type-arg]
        return dataclasses.asdict(self)


@dataclasses.dataclass(frozen=True)
class TestResult:
    """A two-sided exact test: its statistic, p-value and the non-zero differences used."""

    statistic: float
    p_value: float
    n: int

    def to_dict(self) -> dict:  # type: ignore[type-arg]
        return dataclasses.asdict(self)


def mean(x: npt.ArrayLike) -> float:
    """The sample mean of x (1-D, finite, at least one value), as psd::stats::mean."""
    return float(_psd._stats_mean(x))


def median(x: npt.ArrayLike) -> float:
    """The median of x (1-D, finite; the mean of the middle two for an even count), as psd::stats::median."""
    return float(_psd._stats_median(x))


def iqm(x: npt.ArrayLike) -> float:
    """The interquartile mean: floor(n / 4) values cut from each end (scipy.stats.trim_mean(x, 0.25))."""
    return float(_psd._stats_iqm(x))


def _is_tasks(x: Any) -> bool:
    return isinstance(x, (list, tuple)) and len(x) > 0 and all(hasattr(t, "__len__") for t in x)


def bootstrap_ci(x: Union[npt.ArrayLike, Sequence[npt.ArrayLike]], statistic: Statistic = "mean", *,
                 confidence: float = 0.95, n_resamples: int = 10000, seed: int = 0) -> Interval:
    """Percentile-bootstrap interval of statistic(x) ("mean", "median", "iqm" or a
    callable on a 1-D array). x: one sample, or a list of samples (tasks), each
    resampled within itself and the statistic taken of them pooled (stratified)."""
    tasks: List[Any] = list(x) if _is_tasks(x) else [x]  # type: ignore[arg-type]
    return Interval(**_psd._stats_bootstrap_ci(tasks, statistic, confidence, n_resamples, seed))


def paired_ci(x: npt.ArrayLike, y: npt.ArrayLike, statistic: Statistic = "mean", *, confidence: float = 0.95,
              n_resamples: int = 10000, seed: int = 0) -> Interval:
    """statistic(x - y) over paired seeds, with its bootstrap interval (x[i], y[i]: seed i)."""
    return Interval(**_psd._stats_paired_ci(x, y, statistic, confidence, n_resamples, seed))


def probability_of_improvement(x: npt.ArrayLike, y: npt.ArrayLike) -> float:
    """P(X > Y) + P(X = Y) / 2: scipy.stats.mannwhitneyu(x, y).statistic / (len(x) len(y))."""
    return float(_psd._stats_probability_of_improvement(x, y))


def probability_of_improvement_ci(x: npt.ArrayLike, y: npt.ArrayLike, *, confidence: float = 0.95,
                                  n_resamples: int = 10000, seed: int = 0) -> Interval:
    """probability_of_improvement with its interval (x and y resampled independently)."""
    return Interval(**_psd._stats_probability_of_improvement_ci(x, y, confidence, n_resamples, seed))


def sign_test(differences: npt.ArrayLike) -> TestResult:
    """Exact two-sided sign test (zeros dropped): statistic = the positive differences."""
    return TestResult(**_psd._stats_sign_test(differences))


def wilcoxon(differences: npt.ArrayLike) -> TestResult:
    """Exact two-sided Wilcoxon signed-rank test (zeros dropped, ties averaged; n <= 30):
    statistic = min(W+, W-), as scipy.stats.wilcoxon reports it."""
    return TestResult(**_psd._stats_wilcoxon(differences))


def holm(p_values: Sequence[float]) -> List[float]:
    """Holm's step-down adjusted p-values, in the given order."""
    values = np.asarray(p_values, dtype=np.float64)
    if values.ndim != 1:
        raise ValueError(f"holm: p_values must be one-dimensional, got shape {values.shape}")
    return list(_psd._stats_holm(values.tolist()))
