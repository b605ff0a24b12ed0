// Learning: the fully realizable imitator of eq. (9) and the per-rollout
// signal of Algorithm 1 for a user's own policy-gradient loop.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/fully_realizable_psd.hpp"
#include "psd/core/error.hpp"

namespace psd::python {

namespace {

// Features (N x K) and optional weights as a SampleSet; a SampleSet passes through.
SampleSet features_with_weights(const py::object& features, const py::object& weights, const char* argument) {
  if (py::isinstance<SampleSet>(features)) {
    const SampleSet& s = features.cast<const SampleSet&>();
    return weights.is_none() ? s : s.with_weights(to_vector(weights, argument));
  }
  return SampleSet(to_matrix(features, argument), to_vector(weights, argument));
}

}  // namespace

void bind_learning(py::module_& m) {
  m.def(
      "fit",
      [](const py::object& candidates_arg, const py::object& demos_arg, double margin, const py::object& reg, const std::string& sense,
         const py::object& alpha, const std::string& regularizer, bool prune, bool full_output, const py::object& lam) -> py::object {
        const SamplePair p(candidates_arg, demos_arg, "candidates");
        const SampleSet& candidates = p.imitator;
        const SampleSet& demos = p.demos;
        algo::FullyRealizableOptions o;
        o.alpha = alpha_or_ones(alpha, demos.num_features());
        o.margin = margin;
        o.lambda = renamed_keyword(reg, lam, "reg", "lam", 1e-3);
        o.regularizer = ot::parse_one_sided_regularizer(regularizer);
        o.prune = prune;
        const Sense s = parse_sense(sense);
        algo::FullyRealizableResult r = [&] {
          ReleasedGil release;
          return algo::fit_fully_realizable(candidates, demos, s, o);
        }();
        Vector weights = Vector::Zero(candidates.size());
        for (std::size_t i = 0; i < r.kept.size(); ++i) weights[r.kept[i]] = r.imitator.weights()[static_cast<Eigen::Index>(i)];
        if (!full_output) return to_numpy(std::move(weights));
        py::dict d;
        d["weights"] = to_numpy(std::move(weights));
        d["kept"] = r.kept;
        d["plan"] = to_numpy(std::move(r.plan));
        d["objective"] = r.objective;
        d["optimality_gap"] = r.optimality_gap;
        d["converged"] = r.converged;
        return d;
      },
      py::arg("candidates"), py::arg("demos"), py::arg("margin") = 0.5, py::arg("reg") = py::none(), py::kw_only(),
      py::arg("sense") = "cost", py::arg("alpha") = py::none(), py::arg("regularizer") = "marginal",
      py::arg("prune") = true, py::arg("full_output") = false, py::arg("lam") = py::none(),
      R"doc(The fully realizable PSD imitator of Def. 3.7 / eq. (9), as `psd fit`: a
distribution over the candidate trajectories minimising the matched
subdominance against the demonstrations plus reg ||P_pi||^2 (default 0.001;
regularizer='marginal', Sec. 4.2) or reg ||gamma||^2 ('plan'), with margin
beta (Sec. 4.2: 0.5) and alpha (default ones). Candidates Pareto-dominated by
another candidate are pruned first unless prune=False.

Returns the imitator's probabilities over the candidates (zero where pruned);
with full_output=True a dict with weights, kept, plan (kept x demos),
objective, optimality_gap (certified) and converged.)doc");

  m.def(
      "signal",
      [](const py::object& rollout_features, const py::object& demo_features, const py::object& rollout_weights,
         const py::object& demo_weights, const py::object& alpha, double margin, const py::object& reg, const std::string& signal,
         const std::string& sense, const py::object& lam) {
        SampleSet rollouts = features_with_weights(rollout_features, rollout_weights, "rollout_features");
        SampleSet demos = features_with_weights(demo_features, demo_weights, "demo_features");
        if (rollouts.num_features() != demos.num_features())
          throw InvalidArgument(fmt::format("rollout_features have {} columns but demo_features have {}", rollouts.num_features(),
                                            demos.num_features()));
        // Algorithm 1 works on costs: rewards are negated (eq. 7 is the same either way)
        if (parse_sense(sense) == Sense::kReward) {
          rollouts = SampleSet(-rollouts.features(), rollouts.weights());
          demos = SampleSet(-demos.features(), demos.weights());
        } else {
          rollouts = SampleSet(rollouts.features(), rollouts.weights());  // default names, as the demos'
          demos = SampleSet(demos.features(), demos.weights());
        }
        algo::PsdStepOptions o;
        o.alpha = alpha_or_ones(alpha, demos.num_features());
        o.margin = margin;
        o.lambda = renamed_keyword(reg, lam, "reg", "lam", 1e-3);
        o.signal = algo::parse_psd_signal(signal);
        algo::PsdStep step;
        Vector gradient;
        {
          ReleasedGil release;
          step = algo::psd_step(rollouts, demos, o);
          gradient = dominance::subdominance_gradient(rollouts, demos, step.match.plan, o.alpha, o.margin, Sense::kCost).alpha;
        }
        py::dict d;
        d["advantages"] = to_numpy(std::move(step.signal));
        d["objective"] = step.match.objective;
        d["value"] = step.match.value;
        d["marginal_error"] = step.match.marginal_error;
        d["plan"] = to_numpy(step.match.plan.dense());
        d["cost"] = to_numpy(std::move(step.cost));
        d["alpha_gradient"] = to_numpy(std::move(gradient));
        return d;
      },
      py::arg("rollout_features"), py::arg("demo_features"), py::kw_only(), py::arg("rollout_weights") = py::none(),
      py::arg("demo_weights") = py::none(), py::arg("alpha") = py::none(), py::arg("margin") = 1e-3,
      py::arg("reg") = py::none(), py::arg("signal") = "demo-normalization", py::arg("sense") = "cost",
      py::arg("lam") = py::none(),
      R"doc(One matching step of Algorithm 1 for a policy-gradient loop of your own.

rollout_features (N x K) and demo_features (M x K), cost sense by default
(sense='reward' negates both), with optional probabilities. Builds the
subdominance cost of eq. (7) (alpha, margin beta: C.2 uses 0.001), matches
by quadratically regularised OT (eq. 8 with reg ||gamma||^2, the paper's
MOSEK lambda = 0.001, the default) and returns a dict:
  advantages      (N,) the per-rollout signal of eq. (10) ('demo-normalization')
                  or eq. (11) ('weighted-best-match'); 'average-subdominance'
                  is subdominance minimisation (independent coupling);
                  'demo-normalization-sum' is eq. (10) as printed, the
                  matched sum subtracted (docs/readings.md). All but the
                  last sum to zero; a_i > 0 means rollout i is worse than the
                  demonstrations it is matched to. The REINFORCE step of
                  Algorithm 1 minimises  sum_i a_i log pi(xi_i)  (so
                  loss = (advantages * log_prob_per_rollout).sum()).
  plan            (N, M) the matching gamma
  cost            (N, M) the subdominance matrix
  objective       <gamma, C> + reg ||gamma||^2; value: <gamma, C>
  alpha_gradient  (K,) d<gamma, C>/d alpha with gamma fixed (PSD-alpha*:
                  ascend it, then project alpha back onto {sum = 1, alpha >= floor})
Same numbers as the C++ trainer's step for the same batch.)doc");
}

}  // namespace psd::python
