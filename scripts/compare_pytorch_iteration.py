#!/usr/bin/python3
"""Times a straightforward vectorised PyTorch version of one Algorithm 1
iteration on Point Bot, the reference point of the per-iteration speed in docs/performance.md.

Checking only (never a runtime dependency). Needs Debian's python3-torch and
python3-pot (scripts/deps.sh installs them).
Usage: /usr/bin/python3 scripts/compare_pytorch_iteration.py [iterations]

Same workload as bench/psd_iteration_bench.cpp: 30 rollouts of 100 steps
batched through a 4 x 64 tanh Gaussian MLP (point mass, air resistance 0.2,
noise 0.05, two gray boxes), exact matching of the 3 features against 10
fixed demonstrations with the subdominance cost, one REINFORCE update.
"""
import sys
import time

import numpy as np
import ot
import torch

torch.manual_seed(0)
iters = int(sys.argv[1]) if len(sys.argv) > 1 else 20
n, horizon = 30, 100
layers = []
sizes = [4, 64, 64, 64, 64, 2]
for i in range(len(sizes) - 1):
    layers.append(torch.nn.Linear(sizes[i], sizes[i + 1]))
    if i < len(sizes) - 2:
        layers.append(torch.nn.Tanh())
mean_net = torch.nn.Sequential(*layers)
log_std = torch.nn.Parameter(torch.full((2,), np.log(0.5), dtype=torch.float32))
opt = torch.optim.Adam(list(mean_net.parameters()) + [log_std], lr=3e-4)
boxes = torch.tensor([[-130, -90, -115, -60], [-60, -20, -55, -10]], dtype=torch.float32)
demos = np.random.default_rng(0).uniform([0, 30, 5000], [30, 70, 9000], size=(10, 3))
scale = 3 / demos.std(axis=0)


def iteration():
    t0 = time.perf_counter()
    s = torch.zeros(n, 4)
    s[:, 0], s[:, 2] = -170, -130
    obs_l, act_l = [], []
    feats = torch.zeros(n, 3)
    with torch.no_grad():
        for _ in range(horizon):
            obs = s / 100
            mu = mean_net(obs)
            a = mu + torch.exp(log_std) * torch.randn(n, 2)
            obs_l.append(obs)
            act_l.append(a)
            f = a.clamp(-1, 1)
            x, y = s[:, 0] + s[:, 1], s[:, 2] + s[:, 3]
            vx = 0.8 * s[:, 1] + f[:, 0] + 0.05 * torch.randn(n)
            vy = 0.8 * s[:, 3] + f[:, 1] + 0.05 * torch.randn(n)
            s = torch.stack([x, vx, y, vy], 1)
            gray = ((x[:, None] >= boxes[:, 0]) & (x[:, None] <= boxes[:, 1]) &
                    (y[:, None] >= boxes[:, 2]) & (y[:, None] <= boxes[:, 3])).any(1).float()
            feats += torch.stack([gray, 1 - gray, torch.hypot(x, y)], 1)
    t1 = time.perf_counter()
    fx = feats.numpy().astype(np.float64)
    cost = np.maximum(scale * (fx[:, None, :] - demos[None, :, :]) + 1e-3, 0).sum(2)
    gamma = ot.emd(np.full(n, 1 / n), np.full(10, 0.1), cost)
    mass = gamma.sum(0)
    signal = (gamma * (cost - (gamma * cost).sum(0) / mass)).sum(1)
    t2 = time.perf_counter()
    obs = torch.stack(obs_l, 1).reshape(-1, 4)
    act = torch.stack(act_l, 1).reshape(-1, 2)
    w = torch.tensor(signal, dtype=torch.float32).repeat_interleave(horizon)
    dist = torch.distributions.Normal(mean_net(obs), torch.exp(log_std))
    loss = (w * dist.log_prob(act).sum(1)).sum()
    opt.zero_grad()
    loss.backward()
    opt.step()
    t3 = time.perf_counter()
    return t1 - t0, t2 - t1, t3 - t2


for _ in range(3):
    iteration()
times = np.array([iteration() for _ in range(iters)])
r, m, u = times.mean(0) * 1000
print(f"PyTorch {torch.__version__}, {torch.get_num_threads()} threads: rollout {r:.1f} ms, "
      f"matching {m:.2f} ms, update {u:.1f} ms, total {r + m + u:.1f} ms per iteration ({iters} iterations)")
