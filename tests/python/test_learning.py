"""psd.fit against `psd fit`, and psd.signal against eqs. (10) / (11) computed by hand from its plan."""
import numpy as np
import pytest

import psd


def test_fit_equals_the_cli(tmp_path, cli, two_modes):
    rng = np.random.default_rng(0)
    demos = psd.read_csv(two_modes / "demos.csv")
    candidates = psd.SampleSet(rng.uniform([4, 0], [12, 5], (25, 2)), names=demos.names)
    path = tmp_path / "candidates.csv"
    psd.write_csv(path, candidates)
    out = tmp_path / "imitator.csv"
    cli("fit", "--candidates", path, "--demos", two_modes / "demos.csv", "--out", out)
    from_cli = psd.read_csv(out)
    full = psd.fit(path, two_modes / "demos.csv", full_output=True)
    weights = full["weights"]
    assert weights.shape == (25,) and weights.sum() == pytest.approx(1.0)
    kept = full["kept"]
    assert np.all(weights[np.setdiff1d(np.arange(25), kept)] == 0)  # pruned candidates get nothing
    np.testing.assert_array_equal(from_cli.features, candidates.features[kept])
    np.testing.assert_array_equal(from_cli.weights, weights[kept] / weights[kept].sum())
    assert full["converged"] and full["optimality_gap"] <= 1e-8 * (1 + abs(full["objective"]))
    np.testing.assert_array_equal(psd.fit(candidates, demos), weights)


def test_fit_puts_mass_on_both_modes():
    demos = psd.SampleSet([[10.0, 1.0], [5.0, 4.0]])
    candidates = [[9.0, 0.5], [4.5, 3.5], [7.0, 2.5]]  # one better than each mode, and a compromise
    w = psd.fit(candidates, demos)
    assert w[0] == pytest.approx(0.5, abs=0.05) and w[1] == pytest.approx(0.5, abs=0.05)


def expected_signal(plan, cost, kind):
    n, m = plan.shape
    a = np.zeros(n)
    for j in range(m):
        matched = plan[:, j] @ cost[:, j]
        if kind == "demo-normalization":  # eq. (10)
            mass = plan[:, j].sum()
            a += plan[:, j] * (cost[:, j] - (matched / mass if mass > 0 else 0.0))
        else:  # eq. (11)
            a += plan[:, j] * cost[:, j]
            a[np.argmin(cost[:, j])] -= matched
    return a


@pytest.mark.parametrize("kind", ["demo-normalization", "weighted-best-match"])
def test_signal_follows_eq10_and_eq11(kind):
    rng = np.random.default_rng(1)
    rollouts, demos = rng.random((30, 2)), rng.random((12, 2))
    out = psd.signal(rollouts, demos, signal=kind)
    np.testing.assert_allclose(out["cost"], psd.subdominance_matrix(rollouts, demos, margin=1e-3), rtol=0, atol=0)
    plan = out["plan"]
    np.testing.assert_allclose(plan.sum(axis=1), np.full(30, 1 / 30), atol=1e-9)
    np.testing.assert_allclose(plan.sum(axis=0), np.full(12, 1 / 12), atol=1e-9)
    np.testing.assert_allclose(out["advantages"], expected_signal(plan, out["cost"], kind), atol=1e-15)
    assert abs(out["advantages"].sum()) < 1e-12
    assert out["value"] == pytest.approx((plan * out["cost"]).sum(), rel=1e-12)
    assert out["objective"] == pytest.approx(out["value"] + 1e-3 * (plan ** 2).sum(), rel=1e-12)
    # the matching is the quadratic OT of eq. (8) that psd.match solves
    m = psd.match(rollouts, demos, margin=1e-3, solver="quadratic", reg=1e-3)
    np.testing.assert_array_equal(m.plan, plan)


def test_signal_ranks_a_dominated_rollout_worst():
    demos = [[1.0, 1.0], [2.0, 0.5]]
    rollouts = [[0.5, 0.5], [1.5, 0.4], [5.0, 5.0]]  # two good ones and one far worse
    a = psd.signal(rollouts, demos)["advantages"]
    assert np.argmax(a) == 2 and a[2] > 0


def test_signal_alpha_gradient_by_finite_differences():
    rng = np.random.default_rng(2)
    rollouts, demos = rng.random((10, 3)), rng.random((8, 3))
    alpha = np.array([0.2, 0.5, 0.3])
    out = psd.signal(rollouts, demos, alpha=alpha)
    plan = out["plan"]
    for k in range(3):
        step = np.zeros(3)
        step[k] = 1e-6
        up = (plan * psd.subdominance_matrix(rollouts, demos, alpha=alpha + step, margin=1e-3)).sum()
        down = (plan * psd.subdominance_matrix(rollouts, demos, alpha=alpha - step, margin=1e-3)).sum()
        assert out["alpha_gradient"][k] == pytest.approx((up - down) / 2e-6, rel=1e-5, abs=1e-9)


def test_signal_reward_sense_is_the_cost_sense_negated():
    rng = np.random.default_rng(3)
    rollouts, demos = rng.random((8, 2)), rng.random((6, 2))
    reward = psd.signal(rollouts, demos, sense="reward")
    cost = psd.signal(-rollouts, -demos)
    np.testing.assert_array_equal(reward["advantages"], cost["advantages"])


def test_signal_accepts_torch_tensors():
    import torch  # Debian's python3-torch, installed by scripts/deps.sh

    rng = np.random.default_rng(4)
    rollouts, demos = rng.random((6, 2)), rng.random((4, 2))
    from_numpy = psd.signal(rollouts, demos)["advantages"]
    from_torch = psd.signal(torch.tensor(rollouts, dtype=torch.float32), torch.tensor(demos, dtype=torch.float32))["advantages"]
    np.testing.assert_allclose(from_torch, psd.signal(rollouts.astype(np.float32), demos.astype(np.float32))["advantages"])
    assert from_numpy.shape == from_torch.shape == (6,)
