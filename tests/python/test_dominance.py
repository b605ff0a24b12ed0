"""psd.evaluate against `psd evaluate --json`, and the parts against hand cases."""
import numpy as np
import pytest

import psd


@pytest.mark.parametrize("imitator, extra", [
    ("imitator.csv", {"weights": "weights.csv"}),
    ("imitator_average.csv", {"n_weights": 200, "seed": 3}),
    ("imitator_average.csv", {"margin": 0.5, "alpha": [2.0, 0.5], "levels": [0.2, 0.6, 1.0]}),
])
def test_evaluate_is_bit_identical_to_the_cli(cli, two_modes, imitator, extra):
    args = ["evaluate", "--demos", two_modes / "demos.csv", "--imitator", two_modes / imitator, "--json", "-"]
    kwargs = dict(extra)
    if "weights" in kwargs:
        kwargs["weights"] = two_modes / kwargs["weights"]
        args += ["--weights", kwargs["weights"]]
    if "n_weights" in kwargs:
        args += ["--random-weights", kwargs["n_weights"], "--seed", kwargs["seed"]]
    if "margin" in kwargs:
        args += ["--margin", kwargs["margin"], "--alpha", ",".join(map(str, kwargs["alpha"])),
                 "--levels", ",".join(map(str, kwargs["levels"]))]
    expected = cli.json(*args)
    got = psd.evaluate(imitator=two_modes / imitator, demos=two_modes / "demos.csv", **kwargs)
    assert got == expected  # same keys, same doubles


def test_evaluate_from_arrays_equals_from_files(two_modes):
    demos = psd.read_csv(two_modes / "demos.csv")
    imitator = psd.read_csv(two_modes / "imitator_average.csv")
    from_files = psd.evaluate(imitator=two_modes / "imitator_average.csv", demos=two_modes / "demos.csv")
    from_arrays = psd.evaluate(imitator=imitator.reordered(demos.names).features, demos=demos.features)
    for key in ("pareto", "stochastic_dominance", "matched_subdominance", "pluralistic_subdominance"):
        assert from_arrays[key] == from_files[key]
    assert "per_weight" not in from_files


def test_subdominance_matrix_by_hand():
    imitator = [[2.0, 1.0]]
    demos = [[1.0, 1.0], [3.0, 0.0]]
    # cost sense: [alpha (f_imit - f_demo) + beta]_+ summed over features
    np.testing.assert_allclose(psd.subdominance_matrix(imitator, demos, margin=0.5), [[1.5 + 0.5, 0.0 + 1.5]])
    np.testing.assert_allclose(psd.subdominance_matrix(imitator, demos, alpha=[2.0, 1.0]), [[2.0, 1.0]])
    np.testing.assert_allclose(psd.subdominance_matrix(imitator, demos, sense="reward"), [[0.0, 1.0]])


def test_pareto_dominance_by_hand():
    imitator = [[1.0, 1.0], [3.0, 3.0]]
    demos = psd.SampleSet([[2.0, 2.0], [0.0, 5.0]], weights=[3, 1])
    r = psd.pareto_dominance(imitator, demos)
    np.testing.assert_array_equal(r["per_demo"], [0.5, 0.0])
    assert (r["min"], r["avg"], r["max"]) == (0.0, 0.375, 0.5)


def test_dominance_rate_by_hand():
    imitator = [[1.0, 3.0]]
    demos = [[2.0, 2.0]]
    # theta = (1, 0): 1 <= 2 dominates strictly; (0, 1): 3 > 2 does not; (1, 1): tie: weak, not strict
    assert psd.dominance_rate(imitator, demos, [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]) == (2 / 3, 1 / 3)


def test_risk_profile_by_hand():
    r = psd.risk_profile([4.0, 1.0, 3.0, 2.0], levels=[0.25, 0.5, 1.0])
    assert r["mean"] == 2.5
    np.testing.assert_allclose(r["var"], [1.0, 2.0, 4.0])
    np.testing.assert_allclose(r["cvar"], [1.0, 1.5, 2.5])
    np.testing.assert_allclose(r["rvar"], [2.0, 3.5])
    w = psd.risk_profile([1.0, 2.0], weights=[3.0, 1.0], levels=[0.5, 1.0])
    np.testing.assert_allclose(w["var"], [1.0, 2.0])
    np.testing.assert_allclose(w["cvar"], [1.0, 1.25])


def test_pss_k1_and_k2_exact():
    # K = 1: OT of [theta (f_imit - f_demo)]_+ at theta = 1; one imitator 1 unit worse than the one demo
    r = psd.pss([[3.0]], [[2.0]])
    assert r["exact"] and r["lower"] == r["upper"] == pytest.approx(1.0)
    r2 = psd.pss([[2.0, 4.0], [4.0, 2.0]], [[1.0, 3.0], [3.0, 1.0]])
    assert r2["exact"] and r2["method"] == "k2-breakpoints"
    assert r2["lower"] == pytest.approx(2.0)  # theta = (1, 1)
    dominating = psd.pss([[0.0, 2.0], [2.0, 0.0]], [[1.0, 3.0], [3.0, 1.0]])
    assert dominating["exact"] and dominating["upper"] == 0.0


def test_pss_budget_keeps_a_valid_bracket():
    rng = np.random.default_rng(0)
    imitator, demos = rng.random((30, 3)), rng.random((30, 3))
    small = psd.pss(imitator, demos, budget=5)
    large = psd.pss(imitator, demos, budget=400)
    assert small["lower"] <= large["upper"] + 1e-12 and large["lower"] <= small["upper"] + 1e-12
    assert not small["exact"] or small["upper"] - small["lower"] <= 1e-9 * (1 + small["upper"])


def test_bound_formula():
    r = psd.bound(100, 3, epsilon=0.2)
    assert r["confidence"] == pytest.approx(1 - 100 * 3 * np.exp(-2 * 100 * 0.04))
    e = psd.bound(100, 3, confidence=0.9)
    assert e["epsilon"] == pytest.approx(np.sqrt(np.log(100 * 3 / 0.1) / 200))
    assert psd.bound(100, 3, epsilon=e["epsilon"])["confidence"] == pytest.approx(0.9)


def test_certify_one_dimensional_example():
    # docs/math.md's worked example: rewards 1, 2, 3, epsilon 0.2; the target
    # is {1: 0.133, 2: 0.333, 3: 0.533}
    demos = np.array([[1.0], [2.0], [3.0]])
    strong = psd.SampleSet(np.array([[3.0], [2.0]]), np.array([0.6, 0.4]))
    weak = psd.SampleSet(np.array([[3.0], [2.0]]), np.array([0.5, 0.5]))
    r = psd.certify(imitator=strong, demos=demos, epsilon=0.2, sense="reward")
    assert r["certified"] is True and r["matched_value"] == 0
    assert r["confidence"] == pytest.approx(max(0.0, 1 - 3 * np.exp(-2 * 3 * 0.04)))
    w = psd.certify(imitator=weak, demos=demos, epsilon=0.2, sense="reward")
    assert w["certified"] is False
    assert w["matched_value"] == pytest.approx(1 / 3 + 0.2 - 0.5)


def test_certify_three_features_and_arguments():
    rng = np.random.default_rng(3)
    demos = rng.random((30, 3))
    best = demos.max(axis=0, keepdims=True)
    r = psd.certify(imitator=best, demos=demos, confidence=0.5, sense="reward")
    assert r["certified"] is True and r["k"] == 3 and r["n_demos"] == 30
    assert r["confidence"] == pytest.approx(0.5)
    assert psd.certify(imitator=demos, demos=demos, epsilon=0.1, sense="reward")["certified"] is False
    with pytest.raises(ValueError):
        psd.certify(imitator=best, demos=demos, sense="reward")
    with pytest.raises(ValueError):
        psd.certify(imitator=best, demos=demos, epsilon=0.0)
    with pytest.raises(ValueError):
        psd.certify(imitator=best, demos=demos, confidence=1.0)


def test_evaluate_and_certify_take_the_imitator_first_and_warn_on_positional_calls(two_modes):
    import warnings
    demos, imitator = two_modes / "demos.csv", two_modes / "imitator_average.csv"
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # keywords: no warning
        by_keyword = psd.evaluate(imitator=imitator, demos=demos)
        certified = psd.certify(imitator=imitator, demos=demos, epsilon=0.3)
    with pytest.warns(FutureWarning, match=r"\(imitator, demos\)"):
        by_position = psd.evaluate(imitator, demos)
    assert by_position == by_keyword
    with pytest.warns(FutureWarning):
        assert psd.certify(imitator, demos, epsilon=0.3) == certified
    with pytest.raises(TypeError, match="both"):
        psd.evaluate(imitator, imitator=imitator, demos=demos)
    with pytest.raises(TypeError, match="needs imitator= and demos="):
        psd.evaluate(imitator=imitator)
