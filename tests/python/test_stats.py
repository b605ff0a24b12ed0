"""psd.stats against closed forms and against scipy.stats (bootstrap, mannwhitneyu, wilcoxon, binomtest, trim_mean)."""
import numpy as np
import pytest
import scipy.stats

import psd


def test_point_estimates_are_scipys():
    rng = np.random.default_rng(0)
    for n in (1, 3, 4, 5, 8, 10, 17):
        x = rng.normal(size=n)
        assert psd.stats.mean(x) == pytest.approx(np.mean(x), abs=1e-15)
        assert psd.stats.median(x) == pytest.approx(np.median(x), abs=1e-15)
        assert psd.stats.iqm(x) == pytest.approx(scipy.stats.trim_mean(x, 0.25), abs=1e-15)


def test_bootstrap_intervals_agree_with_scipys_percentile_bootstrap():
    rng = np.random.default_rng(1)
    x = rng.exponential(size=30)
    for statistic, fn in (("mean", np.mean), ("median", np.median), ("iqm", lambda a: scipy.stats.trim_mean(a, 0.25))):
        mine = psd.stats.bootstrap_ci(x, statistic, n_resamples=20000, seed=3)
        ref = scipy.stats.bootstrap((x,), fn, vectorized=False, n_resamples=20000, method="percentile",
                                    random_state=np.random.default_rng(5)).confidence_interval
        width = ref.high - ref.low
        # two independent Monte Carlo draws of the same interval: equal within a few percent of its width
        assert mine.low == pytest.approx(ref.low, abs=0.08 * width), statistic
        assert mine.high == pytest.approx(ref.high, abs=0.08 * width), statistic
        assert mine.estimate == pytest.approx(fn(x))
    # seeded: the same seed, the same interval; a callable statistic gives the built-in's numbers
    a = psd.stats.bootstrap_ci(x, "mean", seed=7)
    assert a == psd.stats.bootstrap_ci(x, "mean", seed=7)
    assert psd.stats.bootstrap_ci(x, lambda s: float(np.mean(s)), seed=7).low == pytest.approx(a.low, abs=1e-12)


def test_paired_and_stratified_intervals():
    x = np.array([0.5, 0.7, 0.6, 0.9, 0.8])
    y = x - 0.25
    d = psd.stats.paired_ci(x, y)
    assert d.estimate == pytest.approx(0.25) and d.low == pytest.approx(0.25) and d.high == pytest.approx(0.25)
    tasks = [np.array([0.0, 0.1, 0.2]), np.array([10.0, 10.1, 10.2])]
    s = psd.stats.bootstrap_ci(tasks, "mean", n_resamples=2000)
    assert 5.0 < s.low <= s.estimate <= s.high < 5.2 and s.n == 6


def test_probability_of_improvement_is_mann_whitney_u_over_nm():
    rng = np.random.default_rng(2)
    for _ in range(5):
        x, y = rng.integers(0, 4, size=7).astype(float), rng.integers(0, 4, size=9).astype(float)  # with ties
        u = scipy.stats.mannwhitneyu(x, y).statistic
        assert psd.stats.probability_of_improvement(x, y) == pytest.approx(u / (len(x) * len(y)), abs=1e-15)
    ci = psd.stats.probability_of_improvement_ci(np.array([3.0, 4, 5]), np.array([0.0, 1, 2]))
    assert ci.low == ci.high == 1.0


def test_exact_tests_are_scipys():
    rng = np.random.default_rng(3)
    for n in (3, 5, 8, 10, 15):
        d = rng.normal(loc=0.4, size=n)  # continuous: no ties, no zeros
        mine = psd.stats.wilcoxon(d)
        ref = scipy.stats.wilcoxon(d, method="exact")
        assert mine.statistic == pytest.approx(ref.statistic)
        assert mine.p_value == pytest.approx(ref.pvalue, rel=1e-12)
        k = int(np.sum(d > 0))
        assert psd.stats.sign_test(d).p_value == pytest.approx(scipy.stats.binomtest(k, n, 0.5).pvalue, rel=1e-12)
    assert psd.stats.sign_test([0, 0]).p_value == 1.0


def test_holm_by_hand_and_refusals():
    assert psd.stats.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    with pytest.raises(ValueError, match="statistic: expected mean, median or iqm"):
        psd.stats.bootstrap_ci([1.0, 2.0], "mode")
    with pytest.raises(ValueError, match="confidence must be in"):
        psd.stats.bootstrap_ci([1.0, 2.0], confidence=1.5)
    with pytest.raises(ValueError, match="the sample is empty"):
        psd.stats.mean([])
    with pytest.raises(ValueError, match="paired_ci: x has 2 values and y 1"):
        psd.stats.paired_ci([1.0, 2.0], [1.0])
    with pytest.raises(ValueError, match="finite"):
        psd.stats.median([1.0, float("nan")])
