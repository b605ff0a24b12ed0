"""psd.torch: exact transport as differentiable PyTorch functions, checked by finite differences."""
import numpy as np
import pytest

torch = pytest.importorskip("torch")
import ot  # noqa: E402

import psd  # noqa: E402
import psd.torch as pt  # noqa: E402


def test_emd2_value_and_plan_gradient_pass_gradcheck():
    rng = np.random.default_rng(3)
    a = torch.tensor(rng.dirichlet(np.ones(5)), dtype=torch.float64)
    b = torch.tensor(rng.dirichlet(np.ones(4)), dtype=torch.float64)
    M = torch.tensor(rng.random((5, 4)), dtype=torch.float64, requires_grad=True)
    value = pt.emd2(a, b, M)
    assert value.dtype == torch.float64 and value.shape == ()
    assert value.item() == pytest.approx(ot.emd2(a.numpy(), b.numpy(), M.detach().numpy()), abs=1e-12)
    assert torch.autograd.gradcheck(lambda m: pt.emd2(a, b, m), (M,), eps=1e-6, atol=1e-8)
    value.backward()
    np.testing.assert_allclose(M.grad.numpy(), ot.emd(a.numpy(), b.numpy(), M.detach().numpy()), atol=1e-12)


def test_emd2_marginal_gradients_are_the_duals_along_feasible_directions():
    rng = np.random.default_rng(4)
    a = torch.tensor(rng.dirichlet(np.ones(6)), dtype=torch.float64, requires_grad=True)
    b = torch.tensor(rng.dirichlet(np.ones(6)), dtype=torch.float64, requires_grad=True)
    M = torch.tensor(rng.random((6, 6)), dtype=torch.float64)
    pt.emd2(a, b, M).backward()
    # a and b keep equal sums: move mass between two entries and compare the change
    for grad, which in ((a.grad, 0), (b.grad, 1)):
        d = np.zeros(6)
        d[1], d[4] = 1e-7, -1e-7
        args = [a.detach().numpy().copy(), b.detach().numpy().copy()]
        base = ot.emd2(args[0], args[1], M.numpy())
        args[which] = args[which] + d
        moved = ot.emd2(args[0], args[1], M.numpy())
        assert (moved - base) == pytest.approx(float(grad.numpy() @ d), rel=1e-4, abs=1e-13)


def test_emd2_keeps_float32_and_the_device():
    M = torch.rand(3, 3, dtype=torch.float32, requires_grad=True)
    a = torch.full((3,), 1 / 3, dtype=torch.float32)
    value = pt.emd2(a, a, M)
    assert value.dtype == torch.float32 and value.device == M.device
    value.backward()
    assert M.grad.dtype == torch.float32


def test_matched_subdominance_passes_gradcheck_in_features_and_alpha():
    rng = np.random.default_rng(5)
    x = torch.tensor(rng.random((4, 3)), dtype=torch.float64, requires_grad=True)
    y = torch.tensor(rng.random((4, 3)), dtype=torch.float64, requires_grad=True)
    alpha = torch.tensor([1.0, 2.0, 0.5], dtype=torch.float64, requires_grad=True)
    value = pt.matched_subdominance(x, y, alpha, margin=0.05)
    assert value.item() == pytest.approx(psd.match(x.detach().numpy(), y.detach().numpy(), alpha=alpha.detach().numpy(),
                                                   margin=0.05).value, abs=1e-15)
    # away from the hinges' kinks and with a unique optimal plan, eq. (8) is smooth
    assert torch.autograd.gradcheck(lambda x_, y_, a_: pt.matched_subdominance(x_, y_, a_, 0.05), (x, y, alpha),
                                    eps=1e-7, atol=1e-6)


def test_matched_subdominance_trains_an_imitator_towards_the_demonstrations():
    torch.manual_seed(0)
    demos = torch.rand(20, 2, dtype=torch.float64)
    imitator = (demos + 0.5).clone().requires_grad_(True)  # worse in both features
    opt = torch.optim.SGD([imitator], lr=1.0)
    start = pt.matched_subdominance(imitator, demos).item()
    for _ in range(30):
        opt.zero_grad()
        loss = pt.matched_subdominance(imitator, demos)
        loss.backward()
        opt.step()
    assert start > 0.9 and pt.matched_subdominance(imitator, demos).item() < 1e-9  # certified: eq. (8) is zero
