"""psd.emd / emd2 / sinkhorn against POT and hand cases; psd.match against `psd match`."""
import csv
import warnings

import numpy as np
import ot
import pytest

import psd


def subdominance_cost(n, m, k=3, seed=0):
    rng = np.random.default_rng(seed)
    return psd.subdominance_matrix(rng.random((n, k)), rng.random((m, k)))


def test_emd_hand_case():
    # two points each side: the cheap diagonal is optimal, value 0.5 * 1 + 0.5 * 2
    M = np.array([[1.0, 5.0], [4.0, 2.0]])
    G = psd.emd([0.5, 0.5], [0.5, 0.5], M)
    np.testing.assert_array_equal(G, [[0.5, 0.0], [0.0, 0.5]])
    assert psd.emd2([0.5, 0.5], [0.5, 0.5], M) == 1.5
    assert psd.emd2([], [], M) == 1.5  # empty histograms: uniform, as POT


@pytest.mark.parametrize("n, m", [(30, 30), (50, 20), (200, 200)])
def test_emd_matches_pot(n, m):
    rng = np.random.default_rng(n + m)
    M = subdominance_cost(n, m, seed=n)
    a, b = rng.random(n) + 0.1, rng.random(m) + 0.1
    a, b = a / a.sum(), b / b.sum()
    G, log = psd.emd(a, b, M, log=True)
    G_pot, log_pot = ot.emd(a, b, M, log=True)
    assert log["cost"] == pytest.approx(log_pot["cost"], rel=1e-12, abs=1e-15)
    assert psd.emd2(a, b, M) == pytest.approx(ot.emd2(a, b, M), rel=1e-12, abs=1e-15)
    np.testing.assert_allclose(G.sum(axis=1), a, atol=1e-14)
    np.testing.assert_allclose(G.sum(axis=0), b, atol=1e-14)
    assert np.count_nonzero(G) <= n + m - 1
    # duals: feasible, certify the value, and centred like POT's (a.u = b.v)
    u, v = log["u"], log["v"]
    assert np.all(u[:, None] + v[None, :] <= M + 1e-12)
    assert a @ u + b @ v == pytest.approx(log["cost"], rel=1e-10, abs=1e-14)
    assert a @ u == pytest.approx(b @ v, rel=1e-10, abs=1e-14)
    assert log["result_code"] == 1 and log["warning"] is None


def test_emd_accepts_float32_strided_and_lists_with_the_same_answer():
    M = subdominance_cost(40, 40, seed=3)
    reference = psd.emd2([], [], M)
    wide = np.zeros((40, 80))
    wide[:, ::2] = M
    assert psd.emd2([], [], wide[:, ::2]) == reference            # strided view: copied once
    assert psd.emd2([], [], np.asfortranarray(M)) == reference    # column-major: copied once
    assert psd.emd2([], [], M.tolist()) == reference
    M32 = M.astype(np.float32)
    assert psd.emd2([], [], M32) == pytest.approx(ot.emd2([], [], M32.astype(np.float64)), rel=1e-12)


def test_emd_iteration_limit_warns_like_pot():
    M = subdominance_cost(60, 60, seed=5)
    with pytest.warns(UserWarning, match="numItermax"):
        _, log = psd.emd([], [], M, numItermax=3, log=True)
    assert log["result_code"] == 3


def test_emd2_with_several_target_histograms():
    rng = np.random.default_rng(1)
    M = subdominance_cost(20, 15, seed=1)
    B = rng.random((15, 3))
    B /= B.sum(axis=0)
    costs = psd.emd2([], B, M)
    assert len(costs) == 3
    for c, column in zip(costs, B.T):
        assert c == pytest.approx(ot.emd2([], column.copy(), M), rel=1e-12)
    value, log = psd.emd2([], B[:, 0].copy(), M, return_matrix=True)
    assert (log["G"] * M).sum() == pytest.approx(value, rel=1e-12)


def test_zero_weight_rows_get_zero_plan_rows():
    M = subdominance_cost(6, 5, seed=2)
    a = np.array([0.2, 0.0, 0.3, 0.1, 0.4, 0.0])
    G = psd.emd(a, [], M)
    assert np.all(G[[1, 5]] == 0)
    assert psd.emd2(a, [], M) == pytest.approx(ot.emd2(a, np.full(5, 0.2), M), rel=1e-12)


def test_sinkhorn_agrees_with_pot_at_moderate_regularisation():
    M = subdominance_cost(40, 30, seed=4)
    a, b = np.full(40, 1 / 40), np.full(30, 1 / 30)
    G, log = psd.sinkhorn(a, b, M, 0.1, log=True)
    G_pot = ot.sinkhorn(a, b, M, 0.1, stopThr=1e-12, numItermax=100000)
    np.testing.assert_allclose(G, G_pot, atol=1e-9)
    assert log["status"] == "optimal" and log["marginal_error"] <= 1e-9
    assert log["value"] == pytest.approx((G * M).sum(), rel=1e-12)


def test_sinkhorn_not_converged_warns():
    M = subdominance_cost(30, 30, seed=6)
    with pytest.warns(UserWarning, match="did not converge"):
        psd.sinkhorn([], [], M, 1e-3, numItermax=2)


def test_sinkhorn_takes_pots_keywords_and_the_old_ones_with_a_warning():
    M = subdominance_cost(20, 15, seed=7)
    G, log = psd.sinkhorn([], [], M, 0.1, numItermax=50, stopThr=1e-6, log=True)
    assert log["iterations"] <= 50
    with pytest.warns(DeprecationWarning, match="max_iterations is deprecated; use numItermax"):
        G_old, log_old = psd.sinkhorn([], [], M, 0.1, max_iterations=50, stop_threshold=1e-6, log=True)
    np.testing.assert_array_equal(G, G_old)
    assert log_old["iterations"] == log["iterations"]
    with pytest.raises(ValueError, match="numItermax and max_iterations are the same keyword"):
        psd.sinkhorn([], [], M, 0.1, numItermax=5, max_iterations=5)
    with pytest.raises(ValueError, match="numItermax must be an integer >= 1"):
        psd.sinkhorn([], [], M, 0.1, numItermax=2.5)


def read_plan(path, n, m):
    plan = np.zeros((n, m))
    with open(path) as f:
        for row in csv.DictReader(f):
            plan[int(row["i"]), int(row["j"])] = float(row["mass"])
    return plan


@pytest.mark.parametrize("solver", ["exact", "sinkhorn", "quadratic"])
def test_match_is_bit_identical_to_the_cli(tmp_path, cli, two_modes, solver):
    out = tmp_path / "plan.csv"
    run = cli("match", "--demos", two_modes / "demos.csv", "--imitator", two_modes / "imitator_average.csv",
              "--margin", "0.5", "--solver", solver, "--out", out)
    r = psd.match(two_modes / "imitator_average.csv", two_modes / "demos.csv", margin=0.5, solver=solver)
    assert f"{r.value:.10g}" in run.stdout
    plan = r.plan.toarray() if solver == "exact" else r.plan  # the exact plan is scipy.sparse
    np.testing.assert_array_equal(read_plan(out, *r.plan.shape), plan)
    assert r.status == "optimal" and r.iterations >= 0 and r.marginal_error < 1e-8


def test_exact_match_of_arrays_is_the_clis_plan_of_their_files(tmp_path, cli):
    # 300 uniform samples: 1/300 does not sum to 1, so masses that the CLI's
    # column alignment renormalised differed from Python's by rounding, and
    # the two network simplex runs pivoted differently (same value, other plan)
    rng = np.random.default_rng(0)
    imitator, demos = rng.random((300, 3)), rng.random((300, 3))
    for name, x in (("i", imitator), ("d", demos)):
        np.savetxt(tmp_path / f"{name}.csv", x, delimiter=",", header="f1,f2,f3", comments="", fmt="%.17g")
    run = cli("match", "--demos", tmp_path / "d.csv", "--imitator", tmp_path / "i.csv", "--out", tmp_path / "plan.csv")
    r = psd.match(imitator, demos)
    assert f"iterations: {r.iterations}" in run.stdout
    np.testing.assert_array_equal(read_plan(tmp_path / "plan.csv", 300, 300), r.plan.toarray())
    assert r.plan.nnz == 300  # uniform masses on both sides: a permutation


def test_match_value_is_eq8_by_hand():
    # imitator (2, 4), (4, 2) against demos (1, 3), (3, 1), alpha 1, margin 0:
    # each imitator sample is one unit worse in both features than one demo
    r = psd.match([[2.0, 4.0], [4.0, 2.0]], [[1.0, 3.0], [3.0, 1.0]])
    assert r.value == pytest.approx(2.0, abs=1e-14)
    np.testing.assert_array_equal(r.plan.toarray(), [[0.5, 0.0], [0.0, 0.5]])
    assert r.plan.format == "coo" and r.plan.nnz == 2  # the non-zero entries only
    dense = psd.match([[2.0, 4.0], [4.0, 2.0]], [[1.0, 3.0], [3.0, 1.0]], dense=True)
    np.testing.assert_array_equal(dense.plan, [[0.5, 0.0], [0.0, 0.5]])
    # certificate: f_i + g_j <= C_ij with equality on the plan's support, a.f + b.g = value
    assert np.dot([0.5, 0.5], r.row_dual) + np.dot([0.5, 0.5], r.col_dual) == pytest.approx(2.0, abs=1e-12)
    assert psd.match([[0.0, 2.0], [2.0, 0.0]], [[1.0, 3.0], [3.0, 1.0]], margin=1.0).value == pytest.approx(0.0, abs=1e-14)


def steps_while(call):
    """Python steps the main thread takes while another thread runs call().
    With a long switch interval the worker keeps the GIL until it releases it:
    a call that holds the GIL throughout leaves the main thread 0 steps."""
    import sys
    import threading
    entered, done = threading.Event(), threading.Event()

    def work():
        entered.set()
        call()
        done.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(0.5)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        entered.wait()
        steps = 0
        while not done.is_set():
            steps += 1
        worker.join()
    finally:
        sys.setswitchinterval(old)
    return steps


def test_the_gil_is_released_during_a_solve():
    M = subdominance_cost(800, 800, seed=7)
    rng = np.random.default_rng(7)
    X, Y = rng.random((2000, 3)), rng.random((2000, 3))
    assert steps_while(lambda: psd.pareto_dominance(X, Y)) == 0  # the control: holds the GIL
    assert steps_while(lambda: psd.emd2([], [], M, numItermax=10**8)) > 0
    assert steps_while(lambda: psd.match(X[:500], Y[:500])) > 0


def test_float32_histograms_are_matched_within_pots_tolerance():
    # a float32 softmax sums to 1 in float32 but not in float64: POT accepts sums within 1.5e-7 and rescales b
    rng = np.random.default_rng(3)
    x, y = rng.normal(size=50).astype(np.float32), rng.normal(size=40).astype(np.float32)
    a, b = np.exp(x) / np.exp(x).sum(), np.exp(y) / np.exp(y).sum()
    assert a.dtype == np.float32 and float(a.astype(np.float64).sum()) != float(b.astype(np.float64).sum())
    cost = rng.random((50, 40))
    plan = psd.emd(a, b, cost)
    np.testing.assert_allclose(plan.sum(1), a.astype(np.float64), atol=1e-12)
    b64 = b.astype(np.float64)
    np.testing.assert_allclose(plan.sum(0), b64 * a.astype(np.float64).sum() / b64.sum(), atol=1e-12)
    assert psd.emd2(a, b, cost) == pytest.approx(float((plan * cost).sum()), rel=1e-12)
    with pytest.raises(ValueError, match="same sum"):
        psd.emd(a, b * 1.01, cost)


def test_sinkhorn_takes_pots_methods_in_pots_argument_order():
    ot = pytest.importorskip("ot")
    rng = np.random.default_rng(5)
    a, b = np.full(20, 1 / 20), np.full(15, 1 / 15)
    M = rng.random((20, 15))
    plans = [psd.sinkhorn(a, b, M, 0.05, method) for method in ("sinkhorn", "sinkhorn_log", "sinkhorn_stabilized")]
    for G in plans:
        np.testing.assert_array_equal(G, plans[0])  # one solver
    np.testing.assert_allclose(plans[0], ot.sinkhorn(a, b, M, 0.05, "sinkhorn_log", stopThr=1e-12, numItermax=100000),
                               atol=1e-8)
    with pytest.raises(ValueError, match="method"):
        psd.sinkhorn(a, b, M, 0.05, "greenkhorn")


# POT's exact-OT behaviours (its test/test_ot.py, 0.8.2), checked here in our own words


def test_emd_refuses_sizes_and_masses_with_the_error_pot_raises():
    M = subdominance_cost(5, 5)
    for a, b in ((np.full(6, 1 / 6), np.full(6, 1 / 6)), (np.array([100.0, 0, 0, 0, 1]), np.full(5, 0.2))):
        for function in (psd.emd, psd.emd2):
            with pytest.raises(AssertionError) as caught:  # POT's exception for the same mistakes
                function(a, b, M)
            assert isinstance(caught.value, ValueError) and isinstance(caught.value, psd.EmdInputError)
    with pytest.raises(ValueError, match="^M: expected an N x M cost or a B x N x M batch"):
        psd.emd([], [], np.zeros((2, 2, 2, 2)))


def test_emd_of_a_cloud_with_itself_is_the_identity_and_costs_nothing():
    x = np.random.default_rng(0).normal(size=(50, 2))
    M = ot.dist(x, x)
    for a in (np.full(50, 1 / 50), []):
        G = psd.emd(a, a, M)
        np.testing.assert_allclose(G, np.eye(50) / 50)
        assert psd.emd2(a, a, M) == 0.0


def test_one_dimensional_gaussians_far_apart_cost_the_distance_of_their_means():
    # two discretised Gaussians whose supports do not interleave: all mass moves right, W1 = m2 - m1
    x, y = np.arange(300.0), np.arange(360.0)
    a = np.exp(-0.5 * ((x - 100) / 5) ** 2)
    b = np.exp(-0.5 * ((y - 200) / 10) ** 2)
    a, b = a / a.sum(), b / b.sum()
    M = np.abs(x[:, None] - y[None, :])
    G, log = psd.emd(a, b, M, log=True)
    assert log["cost"] == pytest.approx(b @ y - a @ x, abs=1e-9)
    # the transposed problem has the transposed plan's value
    assert psd.emd2(b, a, np.ascontiguousarray(M.T)) == pytest.approx(log["cost"], rel=1e-12)
    assert np.max(log["u"][:, None] + log["v"][None, :] - M) < 1e-8


@pytest.mark.parametrize("dtype", ["float64", "float32"])
def test_torch_tensors_in_give_pots_answer_as_tensors_of_the_histograms_dtype(dtype):
    torch = pytest.importorskip("torch")
    rng = np.random.default_rng(7)
    M = rng.random((12, 9))  # continuous costs: one optimal plan
    a, b = rng.dirichlet(np.ones(12)), rng.dirichlet(np.ones(9))
    t = getattr(torch, dtype)
    at, bt, Mt = (torch.tensor(v, dtype=t) for v in (a, b, M))
    G = psd.emd(at, bt, Mt)
    assert isinstance(G, torch.Tensor) and G.dtype == t and G.device == at.device
    tolerance = 1e-12 if dtype == "float64" else 1e-6
    np.testing.assert_allclose(G.numpy(), ot.emd(at.double().numpy(), bt.double().numpy(), Mt.double().numpy()),
                               atol=tolerance)
    value = psd.emd2(at, bt, Mt)
    assert isinstance(value, torch.Tensor) and value.dtype == t and value.shape == ()
    # (POT's own emd2 gives 0.0 on these float32 histograms, whose sums differ: it does not rescale b as its
    # emd does; its emd's plan gives the value)
    a64, b64, M64 = (v.double().numpy() for v in (at, bt, Mt))
    assert value.item() == pytest.approx(float((ot.emd(a64, b64, M64) * M64).sum()), rel=1e-6)
    G_log, log = psd.emd(at, bt, Mt, log=True)
    assert log["u"].dtype == t and log["v"].dtype == t and torch.equal(G_log, G)


def test_emd2_of_tensors_has_pots_gradients_mean_centred_duals_and_the_plan():
    torch = pytest.importorskip("torch")
    x = np.random.default_rng(1).normal(size=(40, 2))
    y = np.random.default_rng(2).normal(size=(40, 2))
    a, M = np.full(40, 1 / 40), ot.dist(x, y)
    at, bt, Mt = (torch.tensor(v, requires_grad=True) for v in (a, a, M))
    value, log = psd.emd2(at, bt, Mt, log=True)
    value.backward()
    np.testing.assert_allclose(at.grad.numpy(), (log["u"] - log["u"].mean()).numpy(), atol=1e-14)
    np.testing.assert_allclose(bt.grad.numpy(), (log["v"] - log["v"].mean()).numpy(), atol=1e-14)
    np.testing.assert_allclose(Mt.grad.numpy(), ot.emd(a, a, M), atol=1e-14)
    # the gradients scale with the value (POT's bug #309)
    a2, b2, M2 = (torch.tensor(v, requires_grad=True) for v in (a, a, M))
    (10.0 * psd.emd2(a2, b2, M2)).backward()
    for g1, g2 in ((at.grad, a2.grad), (bt.grad, b2.grad), (Mt.grad, M2.grad)):
        np.testing.assert_allclose(10.0 * g1.numpy(), g2.numpy(), atol=1e-13)
    # POT's own gradient in M agrees (one optimal plan; the duals of this degenerate problem are not unique)
    M3 = torch.tensor(M, requires_grad=True)
    ot.emd2(torch.tensor(a), torch.tensor(a), M3).backward()
    np.testing.assert_allclose(Mt.grad.numpy(), M3.grad.numpy(), atol=1e-14)


def batch_of_problems(count, n, m, seed):
    rng = np.random.default_rng(seed)
    costs = np.stack([subdominance_cost(n, m, seed=seed + p) if p % 2 else rng.random((n, m)) for p in range(count)])
    return costs, rng.dirichlet(np.ones(n), size=count), rng.dirichlet(np.ones(m), size=count)


def test_a_batch_is_each_problem_solved_alone_whatever_the_threads():
    costs, a, b = batch_of_problems(40, 9, 7, seed=3)
    plans = psd.emd(a, b, costs)
    assert plans.shape == (40, 9, 7)
    values, log = psd.emd2(a, b, costs, return_matrix=True)
    assert values.shape == (40,) and log["G"].shape == (40, 9, 7) and log["u"].shape == (40, 9)
    for p in range(40):
        G, one = psd.emd(a[p], b[p], costs[p], log=True)
        np.testing.assert_array_equal(plans[p], G)
        assert values[p] == psd.emd2(a[p], b[p], costs[p])
        np.testing.assert_array_equal(log["u"][p], one["u"])
        np.testing.assert_array_equal(log["v"][p], one["v"])
        assert values[p] == pytest.approx(ot.emd2(a[p], b[p], costs[p]), rel=1e-12, abs=1e-15)
    np.testing.assert_array_equal(psd.emd(a, b, costs, numThreads=1), plans)
    np.testing.assert_array_equal(psd.emd(a, b, costs, numThreads="max"), plans)
    assert np.all(log["result_code"] == 1) and log["warning"] is None
    # one histogram for every problem, or the empty one: uniform
    shared = psd.emd2(a[0], [], costs)
    for p in (0, 17, 39):
        assert shared[p] == psd.emd2(a[0], [], costs[p])


def test_a_batch_names_the_problem_and_the_shape_that_is_wrong():
    costs, a, b = batch_of_problems(5, 4, 3, seed=4)
    b[3] *= 2
    with pytest.raises(ValueError, match="^problem 3: emd: a and b must have the same sum"):
        psd.emd(a, b, costs)
    with pytest.raises(ValueError, match=r"^a: for a batch of 5 problems of 4 x 3 expected \(4,\) or \(5, 4\)"):
        psd.emd(a[:2], [], costs)
    with pytest.raises(ValueError, match="^numThreads must be an integer >= 1"):
        psd.emd2([], [], costs, numThreads=0)


def test_a_batch_of_tensors_is_differentiable_problem_by_problem():
    torch = pytest.importorskip("torch")
    costs, a, b = batch_of_problems(4, 5, 4, seed=5)
    Mt = torch.tensor(costs, requires_grad=True)
    at = torch.tensor(a, requires_grad=True)
    shared_b = torch.tensor(b[0], requires_grad=True)
    values = psd.emd2(at, shared_b, Mt)
    assert values.shape == (4,)
    weights = torch.tensor([1.0, -2.0, 0.5, 3.0], dtype=torch.float64)
    (values * weights).sum().backward()
    assert shared_b.grad.shape == (4,)
    expected_b = np.zeros(4)
    for p in range(4):
        G, log = psd.emd(a[p], b[0], costs[p], log=True)
        np.testing.assert_allclose(Mt.grad[p].numpy(), weights[p].item() * G, atol=1e-13)
        np.testing.assert_allclose(at.grad[p].numpy(), weights[p].item() * (log["u"] - log["u"].mean()), atol=1e-12)
        expected_b += weights[p].item() * (log["v"] - log["v"].mean())
    np.testing.assert_allclose(shared_b.grad.numpy(), expected_b, atol=1e-12)
    # finite differences where the optimal plans are unique (continuous costs)
    smooth = torch.tensor(np.random.default_rng(6).random((3, 5, 4)), requires_grad=True)
    assert torch.autograd.gradcheck(lambda m: psd.emd2(at.detach()[:3], shared_b.detach(), m), (smooth,), eps=1e-7,
                                    atol=1e-6)
