"""psd: imitation learning with pluralistic stochastic dominance (PSD).

The C++ library of the paper "Imitation Beyond Expectation Using Pluralistic
Stochastic Dominance", for numpy and PyTorch users. The same code as the psd
command-line tool: the same input gives the same numbers.

Conventions
    A sample set is N trajectories x K reward features, with probabilities
    (psd.SampleSet, a CSV file read by psd.read_csv, or a 2-D array with
    uniform weights). Features are costs (lower is better) unless
    sense="reward". In every N x M matrix, rows are imitator samples (or
    rollouts) and columns are demonstrations.

Evaluating an imitator
    evaluate(imitator=, demos=, ...)     the `psd evaluate --json` report
    pareto_dominance(imitator, demos)    Pareto dominance (Sec. 4.1)
    dominance_rate(imitator, demos, th)  stochastic dominance, Def. 2.4
    risk_profile(values, weights)        VaR / CVaR / RVaR, Theorem 2.5
    subdominance_matrix(imitator, demos) eq. (7)
    match(imitator, demos)               matched subdominance, eq. (8)
    pss(imitator, demos)                 pluralistic subdominance, Def. 3.2
    bound(n, k, epsilon=...)             the confidence of Theorem 3.8
    certify(imitator=, demos=, ...)      Theorem 3.8 as a certificate

Learning
    fit(candidates, demos)               the fully realizable imitator, eq. (9)
    train(env, demos, ...)               Algorithm 1 on a built-in env or yours (psd train)
    behavior_cloning(env, demos, ...)    the behaviour cloning psd.train starts from
    evaluate_policy(policy, env, demos)  rollouts scored with bootstrap intervals
    signal(rollout_f, demo_f)            Algorithm 1's per-rollout signal
                                         (eq. 10 / 11) for your own REINFORCE step
    GaussianMlpPolicy                    the CLI's policies: load/save, mean, act,
                                         log_prob; to_torch / from_torch
    envs.PointBot(), envs.Reacher()      the paper's environments, Gymnasium's
                                         reset/step, batched rollout in C++,
                                         read_steps_csv / write_steps_csv
    SampleSet.from_trajectories(...)     features of imitation / Minari / dict
                                         trajectories as a sample set

Optimal transport with POT's interface
    emd(a, b, M), emd2(a, b, M)          exact (network simplex)
    sinkhorn(a, b, M, reg)               entropic

Errors: a malformed file raises psd.InputError (a ValueError) with the CLI's
one-line "FILE:LINE:COLUMN: message"; an invalid argument raises ValueError;
an output that cannot be written (a full disk) raises psd.OutputError (an
OSError) naming the file.
Large arrays (cost matrices) that are C-contiguous float64 are read without a
copy, results are returned as numpy arrays without a copy, and the GIL is
released while psd computes.
"""

from typing import Any

from ._psd import (
    GaussianMlpPolicy,
    InputError,
    MatchResult,
    OutputError,
    SampleSet,
    bound,
    dominance_rate,
    fit,
    match,
    pareto_dominance,
    pss,
    read_csv,
    risk_profile,
    signal,
    sinkhorn,
    subdominance_matrix,
    Trajectory,
    write_csv,
)
from . import envs
from .transport import EmdInputError, emd, emd2
from .evaluation import PolicyEvaluation, certify, evaluate, evaluate_policy
from .envs import read_steps_csv, write_steps_csv
from .demonstrations import from_trajectories
from . import stats
from .config import TrainConfig
from .policy import TrainResult, behavior_cloning, from_torch, to_torch, train

__version__ = "0.1.0"

__all__ = [
    "GaussianMlpPolicy",
    "InputError",
    "MatchResult",
    "OutputError",
    "SampleSet",
    "bound",
    "certify",
    "dominance_rate",
    "emd",
    "emd2",
    "EmdInputError",
    "evaluate",
    "evaluate_policy",
    "PolicyEvaluation",
    "fit",
    "match",
    "pareto_dominance",
    "pss",
    "read_csv",
    "read_steps_csv",
    "risk_profile",
    "signal",
    "sinkhorn",
    "stats",
    "subdominance_matrix",
    "Trajectory",
    "TrainConfig",
    "TrainResult",
    "envs",
    "from_torch",
    "from_trajectories",
    "to_torch",
    "train",
    "behavior_cloning",
    "write_csv",
    "write_steps_csv",
]

# the classes and the exception are documented as members of psd
for _name in ("GaussianMlpPolicy", "InputError", "MatchResult", "OutputError", "SampleSet", "Trajectory"):
    globals()[_name].__module__ = "psd"
del _name

def _predict(self: GaussianMlpPolicy, observation: Any, state: Any = None, episode_start: Any = None,
             deterministic: bool = False) -> Any:
    """Stable-Baselines3's predict: (action, None) for an observation (or a batch
    of them); deterministic=True acts with the mean. state and episode_start are
    SB3's recurrent-policy arguments, unused by this feed-forward policy."""
    return self.act(observation, deterministic=deterministic), None


setattr(GaussianMlpPolicy, "predict", _predict)

# conversions to and from PyTorch as methods too
setattr(GaussianMlpPolicy, "to_torch", to_torch)
setattr(GaussianMlpPolicy, "from_torch", staticmethod(from_torch))
setattr(SampleSet, "from_trajectories", staticmethod(from_trajectories))
