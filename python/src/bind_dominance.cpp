// Dominance: the `psd evaluate` report and its parts (Sections 2-4 of the paper).
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/bound.hpp"
#include "psd/dominance/certificate.hpp"
#include "psd/dominance/evaluation.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/io/csv.hpp"
#include "psd/io/json.hpp"

namespace psd::python {

namespace {
std::optional<double> optional_double(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  return value.cast<double>();
}
}  // namespace

namespace {

// Reward weights theta (T x K): a CSV path (columns named like the demos'
// features, any order) or a 2-D array in the demos' column order.
Matrix thetas_from(const py::object& object, const SampleSet& demos) {
  if (is_path(object)) return io::read_weights_csv(path_string(object), demos.names());
  return to_matrix(object, "weights");
}

}  // namespace

void bind_dominance(py::module_& m) {
  const std::vector<double> default_levels{0.1, 0.25, 0.5, 0.75, 0.9};

  m.def(
      "evaluate",
      [](const py::object& demos_arg, const py::object& imitator_arg, const py::object& weights, int n_weights,
         std::uint64_t seed, const std::string& sense, const py::object& alpha, double margin,
         const std::vector<double>& levels, long pss_budget, const py::object& jobs, const py::object& threads) {
        const SamplePair p(imitator_arg, demos_arg);
        const SampleSet& demos = p.demos;
        dominance::EvaluateOptions o;
        o.sense = parse_sense(sense);
        o.alpha = alpha_or_ones(alpha, demos.num_features());
        o.margin = margin;
        if (!weights.is_none()) o.weights = thetas_from(weights, demos);
        o.random_weights = n_weights;
        o.seed = seed;
        o.levels = levels;
        o.jobs = static_cast<int>(renamed_keyword(jobs, threads, "jobs", "threads", 0));
        o.pss.max_nodes = pss_budget;
        o.pss.seed = seed;
        nlohmann::json report;
        {
          ReleasedGil release;
          report = io::to_json(dominance::evaluate(p.imitator, demos, o));
        }
        return to_python(report);
      },
      py::arg("demos"), py::arg("imitator"), py::kw_only(), py::arg("weights") = py::none(), py::arg("n_weights") = 1000,
      py::arg("seed") = 0, py::arg("sense") = "cost", py::arg("alpha") = py::none(), py::arg("margin") = 0.0,
      py::arg("levels") = default_levels, py::arg("pss_budget") = dominance::PssOptions{}.max_nodes, py::arg("jobs") = py::none(),
      py::arg("threads") = py::none(),
      R"doc(The full `psd evaluate` report as a dict with exactly the keys of `psd evaluate --json`.

demos, imitator: SampleSet, CSV path or 2-D array (N x K; the imitator's
columns are put in the demos' order by name, as the CLI does).
Pareto dominance (Sec. 4.1), the stochastic dominance rate of Def. 2.4 over
`weights` (CSV path or T x K array of theta >= 0; per_weight risk measures of
Theorem 2.5 are then added) or over n_weights Dirichlet(1,...,1) draws with
`seed`, matched subdominance of eq. (8) with alpha (default ones) and margin
beta, and the PSS bracket of Def. 3.2 (pss_budget regions when K >= 3).
Same input, same numbers as the CLI.)doc");

  m.def(
      "subdominance_matrix",
      [](const py::object& imitator_arg, const py::object& demos_arg, const py::object& alpha, double margin,
         const std::string& sense) {
        const SamplePair p(imitator_arg, demos_arg);
        const Vector a = alpha_or_ones(alpha, p.demos.num_features());
        const Sense s = parse_sense(sense);
        Matrix cost;
        {
          ReleasedGil release;
          cost = dominance::subdominance_matrix(p.imitator, p.demos, a, margin, s);
        }
        return to_numpy(std::move(cost));
      },
      py::arg("imitator"), py::arg("demos"), py::arg("alpha") = py::none(), py::arg("margin") = 0.0,
      py::arg("sense") = "cost",
      R"doc(The N x M subdominance matrix of eq. (7):
C_ij = sum_k [alpha_k (f_k(imitator_i) - f_k(demo_j)) + margin]_+ for costs
(the difference reversed for rewards): how far imitator sample i is from
Pareto-dominating demonstration j by the margin. O(N M K).)doc");

  m.def(
      "pareto_dominance",
      [](const py::object& imitator_arg, const py::object& demos_arg, const std::string& sense) {
        const SamplePair p(imitator_arg, demos_arg);
        dominance::ParetoDominance r = dominance::pareto_dominance(p.imitator, p.demos, parse_sense(sense));
        py::dict d;
        d["min"] = r.min;
        d["avg"] = r.avg;
        d["max"] = r.max;
        d["per_demo"] = to_numpy(std::move(r.per_demo));
        return d;
      },
      py::arg("imitator"), py::arg("demos"), py::arg("sense") = "cost",
      R"doc(Pareto dominance of Section 4.1: per_demo[j] = P_{xi ~ imitator}(f(xi) no worse
than f(demo_j) in every feature), and its min, demonstration-weighted avg and max.)doc");

  m.def(
      "dominance_rate",
      [](const py::object& imitator_arg, const py::object& demos_arg, const py::object& thetas, const std::string& sense,
         const py::object& jobs, const py::object& threads) {
        const int workers = static_cast<int>(renamed_keyword(jobs, threads, "jobs", "threads", 0));
        const SamplePair p(imitator_arg, demos_arg);
        const Matrix t = thetas_from(thetas, p.demos);
        const Sense s = parse_sense(sense);
        dominance::DominanceRate r;
        {
          ReleasedGil release;
          r = dominance::dominance_rate(p.imitator, p.demos, t, s, workers);
        }
        return py::make_tuple(r.rate, r.strict_rate);
      },
      py::arg("imitator"), py::arg("demos"), py::arg("thetas"), py::arg("sense") = "cost", py::arg("jobs") = py::none(),
      py::arg("threads") = py::none(),
      R"doc(First-order stochastic dominance of the linear reward theta.f (Def. 2.4) for
every row of thetas (T x K array or CSV path): returns (weak, strict), the
fractions of rows where the imitator dominates (strictly) the demonstrations.)doc");

  m.def(
      "risk_profile",
      [](const py::object& values_arg, const py::object& weights_arg, const std::vector<double>& levels) {
        const Vector values = to_vector(values_arg, "values");
        Vector weights = to_vector(weights_arg, "weights");
        if (weights.size() == 0) weights = Vector::Ones(values.size());
        if (weights.size() != values.size())
          throw InvalidArgument(fmt::format("weights: {} entries for {} values", weights.size(), values.size()));
        dominance::RiskProfile r = dominance::risk_profile(values, weights, levels);
        py::dict d;
        d["mean"] = r.mean;
        d["var"] = to_numpy(Vector(Eigen::Map<const Vector>(r.var.data(), static_cast<Eigen::Index>(r.var.size()))));
        d["cvar"] = to_numpy(Vector(Eigen::Map<const Vector>(r.cvar.data(), static_cast<Eigen::Index>(r.cvar.size()))));
        d["rvar"] = to_numpy(Vector(Eigen::Map<const Vector>(r.rvar.data(), static_cast<Eigen::Index>(r.rvar.size()))));
        return d;
      },
      py::arg("values"), py::arg("weights") = py::none(), py::arg("levels") = default_levels,
      R"doc(Risk measures of Appendix A.1 / Theorem 2.5 for a reward X (higher is better),
exact for weighted samples: mean, VaR_c = inf{x : P(X <= x) >= c} and
CVaR_c = (1/c) int_0^c VaR_g dg per level c, RVaR_{c,d} for consecutive
level pairs. weights: None (uniform) or N values >= 0.)doc");

  m.def(
      "pss",
      [](const py::object& imitator_arg, const py::object& demos_arg, const std::string& sense, const py::object& budget,
         std::uint64_t seed) {
        const SamplePair p(imitator_arg, demos_arg);
        dominance::PssOptions o;
        if (!budget.is_none()) o.max_nodes = budget.cast<long>();
        o.seed = seed;
        const Sense s = parse_sense(sense);
        dominance::PssResult r;
        {
          ReleasedGil release;
          r = dominance::pluralistic_subdominance(p.imitator, p.demos, s, o);
        }
        py::dict d;
        d["lower"] = r.lower;
        d["upper"] = r.upper;
        d["theta"] = to_numpy(std::move(r.theta));
        d["exact"] = r.exact;
        d["nodes"] = r.nodes;
        d["method"] = r.method;
        return d;
      },
      py::arg("imitator"), py::arg("demos"), py::arg("sense") = "cost", py::arg("budget") = py::none(),
      py::arg("seed") = 0,
      R"doc(Pluralistic stochastic subdominance, Def. 3.2 with beta_theta = 0:
max over theta in [0,1]^K of OT_{[Delta r_theta]_+}(imitator, demos), as a
certified bracket lower <= PSS <= upper. Exact for K <= 2; for K >= 3 a
branch and bound over theta of at most `budget` regions (default 200000),
each bounded from the sorted coupling at its centre (Lipschitz, then the
coupling's cost at the box's vertices; Lemma B.1 on wide boxes). Zero with exact=True: the imitator dominates for every
conical reward (Theorem 3.3). Returns lower, upper, theta, exact, nodes, method.)doc");

  m.def(
      "bound",
      [](long n, long k, const py::object& epsilon, const py::object& confidence) {
        const auto b = dominance::epsilon_and_confidence(n, k, optional_double(epsilon), optional_double(confidence));
        py::dict d;
        d["n"] = n;
        d["k"] = k;
        d["epsilon"] = b.epsilon;
        d["confidence"] = b.confidence;
        return d;
      },
      py::arg("n"), py::arg("k"), py::arg("epsilon") = py::none(), py::arg("confidence") = py::none(),
      R"doc(The confidence of Theorem 3.8, as `psd bound`: with n IID demonstrations and
k features, PSD over the epsilon-shifted empirical distribution gives PSD over
the population with probability >= 1 - n k exp(-2 n epsilon^2). Give epsilon
(> 0) for the confidence, or confidence (in (0, 1)) for the smallest epsilon.
Returns a dict with n, k, epsilon, confidence.)doc");

  m.def(
      "certify",
      [](const py::object& demos_arg, const py::object& imitator_arg, const py::object& epsilon,
         const py::object& confidence, const std::string& sense) {
        const SamplePair p(imitator_arg, demos_arg);
        const double e =
            dominance::certificate_epsilon(p.demos.size(), p.demos.num_features(), optional_double(epsilon), optional_double(confidence));
        nlohmann::json report;
        {
          ReleasedGil release;
          report = io::to_json(dominance::certify_generalization(p.imitator, p.demos, e, parse_sense(sense)));
        }
        return to_python(report);
      },
      py::arg("demos"), py::arg("imitator"), py::kw_only(), py::arg("epsilon") = py::none(),
      py::arg("confidence") = py::none(), py::arg("sense") = "cost",
      R"doc(Theorem 3.8 as a certificate, as `psd certify --json`: builds the shifted
distribution P^{N+} of eq. (37) from the demonstrations (for K >= 3 a maximal
CMF below [F^N - epsilon]_+, see docs/math.md), matches its unrealizable mass
to the worst-case demonstration (Appendix B), and reports whether the
imitator's matched subdominance (alpha = 1, beta = 0) against it is zero.
certified=True means PSD over the demonstrator population with probability
>= confidence = 1 - N K exp(-2 N epsilon^2). Give epsilon in (0, 1], or
confidence in (0, 1) for the smallest epsilon (ValueError if that exceeds 1).
Returns a dict with the keys of the CLI's JSON.)doc");
}

}  // namespace psd::python
