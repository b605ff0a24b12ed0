// Optimal transport: psd.match (eq. 8) and POT-compatible psd.emd, psd.emd2,
// psd.sinkhorn on a user's own cost matrix.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/match.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/ot/exact.hpp"
#include "psd/ot/quadratic.hpp"
#include "psd/ot/sinkhorn.hpp"

namespace psd::python {

namespace {

// POT's convention: an empty histogram means uniform over the cost's rows (columns).
Vector histogram_or_uniform(const py::object& h, Eigen::Index size, const char* argument) {
  Vector v = to_vector(h, argument);
  if (v.size() == 0) return Vector::Constant(size, 1.0 / static_cast<double>(size));
  return v;
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0) throw py::error_already_set();
}

// POT's result codes: 1 optimal, 3 iteration limit.
int result_code(const ot::TransportResult& r) { return r.status == ot::Status::kOptimal ? 1 : 3; }

const char* kIterationWarning = "numItermax reached before optimality. Try to increase numItermax.";

// POT's rule for ot.emd's histograms: sums equal to numpy's assert_almost_equal
// (|sum a - sum b| < 1.5e-7), then b rescaled to a's sum, so that float32
// histograms (a softmax's output) match as they do in POT
Vector pot_rescaled(const Vector& a, const Vector& b) {
  const double sa = a.sum(), sb = b.sum();
  if (!(std::abs(sa - sb) < 1.5e-7))
    throw InvalidArgument(fmt::format("emd: a and b must have the same sum (within POT's 1.5e-7): a sums to {:.10g}, b to {:.10g}",
                                      sa, sb));
  return sa == sb || !(sb > 0) ? b : Vector(b * (sa / sb));
}

// shift the duals so that a.u = b.v (they are defined up to u + c, v - c), as POT's center_dual
void center(ot::TransportResult& r, const Vector& a, const Vector& b) {
  const double c = (b.dot(r.col_dual) - a.dot(r.row_dual)) / (a.sum() + b.sum());
  r.row_dual.array() += c;
  r.col_dual.array() -= c;
}

ot::ExactOptions emd_options(long max_iterations) {
  ot::ExactOptions options;
  options.max_iterations = max_iterations;
  return options;
}

ot::TransportResult solve_emd(const Vector& a, const Vector& b_given, const MatrixRef& cost, long max_iterations, bool center_dual) {
  const Vector b = pot_rescaled(a, b_given);
  ot::TransportResult r;
  {
    ReleasedGil release;
    r = ot::solve_exact(a, b, cost, emd_options(max_iterations));
  }
  if (center_dual) center(r, a, b);
  return r;
}

py::dict emd_log(ot::TransportResult& r, bool with_plan) {
  py::dict log;
  log["cost"] = r.value;
  log["u"] = to_numpy(std::move(r.row_dual));
  log["v"] = to_numpy(std::move(r.col_dual));
  log["warning"] = r.status == ot::Status::kOptimal ? py::object(py::none()) : py::object(py::str(kIterationWarning));
  log["result_code"] = result_code(r);
  if (with_plan) log["G"] = to_numpy(std::move(r.plan));
  return log;
}

// The cost argument M of emd / emd2: an N x M matrix (read in place when
// C-contiguous float64) or a B x N x M batch.
struct CostArgument {
  explicit CostArgument(const py::object& object) : array(to_double_array(object, "M")) {
    if (array.ndim() != 2 && array.ndim() != 3)
      throw InvalidArgument(fmt::format("M: expected an N x M cost or a B x N x M batch of costs, got {} dimension(s)", array.ndim()));
  }
  bool batch() const { return array.ndim() == 3; }
  Eigen::Index problems() const { return batch() ? array.shape(0) : 1; }
  Eigen::Index rows() const { return array.shape(array.ndim() - 2); }
  Eigen::Index cols() const { return array.shape(array.ndim() - 1); }
  // the N x M cost, or the (B N) x M stack of a batch
  Eigen::Map<const Matrix> stacked() const { return {array.data(), problems() * rows(), cols()}; }
  DoubleArray array;
};

// a batch's histograms, B x size: empty (uniform), one (N,) for every problem, or (B, N)
Matrix batch_histograms(const py::object& h, Eigen::Index problems, Eigen::Index size, const CostArgument& cost,
                        const char* argument) {
  const DoubleArray array = to_double_array(h, argument);
  if (array.size() == 0) return Matrix::Constant(problems, size, 1.0 / static_cast<double>(size));
  if (array.ndim() == 1 && array.shape(0) == size)
    return Eigen::Map<const Vector>(array.data(), size).transpose().replicate(problems, 1);
  if (array.ndim() == 2 && array.shape(0) == problems && array.shape(1) == size)
    return Eigen::Map<const Matrix>(array.data(), problems, size);
  throw InvalidArgument(fmt::format("{}: for a batch of {} problems of {} x {} expected ({},) or ({}, {}), got shape {}", argument,
                                    problems, cost.rows(), cost.cols(), size, problems, size,
                                    py::str(py::handle(array).attr("shape")).cast<std::string>()));
}

// B problems: a and b (B x N, B x M) after POT's rescaling, solved on the thread pool
struct EmdBatch {
  Matrix a, b;
  std::vector<ot::TransportResult> results;
};

int batch_jobs(const py::object& num_threads) {
  if (num_threads.is_none() || (py::isinstance<py::str>(num_threads) && num_threads.cast<std::string>() == "max")) return 0;
  if (!py::isinstance<py::int_>(num_threads) || num_threads.cast<long>() < 1)
    throw InvalidArgument("numThreads must be an integer >= 1, 'max' or None, got " + py::repr(num_threads).cast<std::string>());
  return static_cast<int>(std::min<long>(num_threads.cast<long>(), 1024));
}

EmdBatch solve_emd_batch(const py::object& a_arg, const py::object& b_arg, const CostArgument& cost, long max_iterations,
                         bool center_dual, const py::object& num_threads) {
  const Eigen::Index count = cost.problems(), n = cost.rows(), m = cost.cols();
  EmdBatch batch{batch_histograms(a_arg, count, n, cost, "a"), batch_histograms(b_arg, count, m, cost, "b"), {}};
  for (Eigen::Index p = 0; p < count; ++p) {
    try {
      batch.b.row(p) = pot_rescaled(batch.a.row(p).transpose(), batch.b.row(p).transpose()).transpose();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(fmt::format("problem {}: {}", p, e.what()));
    }
  }
  const int jobs = batch_jobs(num_threads);
  {
    ReleasedGil release;
    batch.results = ot::solve_exact_batch(batch.a, batch.b, cost.stacked(), emd_options(max_iterations), jobs);
  }
  if (center_dual)
    for (Eigen::Index p = 0; p < count; ++p)
      center(batch.results[static_cast<std::size_t>(p)], batch.a.row(p).transpose(), batch.b.row(p).transpose());
  return batch;
}

bool all_optimal(const EmdBatch& batch) {
  return std::all_of(batch.results.begin(), batch.results.end(), [](const auto& r) { return r.status == ot::Status::kOptimal; });
}

// B x N x M plans
py::array_t<double> batch_plans(const EmdBatch& batch, Eigen::Index n, Eigen::Index m) {
  py::array_t<double> plans({static_cast<py::ssize_t>(batch.results.size()), static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(m)});
  double* out = plans.mutable_data();
  for (const auto& r : batch.results) {
    Eigen::Map<Matrix>(out, n, m) = r.plan;
    out += n * m;
  }
  return plans;
}

py::dict batch_log(const EmdBatch& batch, Eigen::Index n, Eigen::Index m, bool with_plan) {
  const auto count = static_cast<Eigen::Index>(batch.results.size());
  Vector cost(count);
  Matrix u(count, n), v(count, m);
  py::array_t<int> codes(static_cast<py::ssize_t>(count));
  for (Eigen::Index p = 0; p < count; ++p) {
    const auto& r = batch.results[static_cast<std::size_t>(p)];
    cost[p] = r.value;
    u.row(p) = r.row_dual.transpose();
    v.row(p) = r.col_dual.transpose();
    codes.mutable_at(p) = result_code(r);
  }
  py::dict log;
  log["cost"] = to_numpy(std::move(cost));
  log["u"] = to_numpy(std::move(u));
  log["v"] = to_numpy(std::move(v));
  log["warning"] = all_optimal(batch) ? py::object(py::none()) : py::object(py::str(kIterationWarning));
  log["result_code"] = codes;
  if (with_plan) log["G"] = batch_plans(batch, n, m);
  return log;
}

}  // namespace

void bind_transport(py::module_& m) {
  // psd.match's result: dominance::MatchResult with its plan as Python users want it
  struct MatchAnswer {
    dominance::MatchResult result;
    Eigen::Index rows = 0, cols = 0;  // N, M
    bool dense = false;               // the exact plan as an N x M array instead of scipy.sparse COO
  };
  py::class_<MatchAnswer>(m, "MatchResult",
                          "Eq. (8)'s matching (rows: imitator, columns: demos), from the library call behind `psd match`.")
      .def_property_readonly("value", [](const MatchAnswer& a) { return a.result.value; }, "<gamma, C>")
      .def_property_readonly("objective", [](const MatchAnswer& a) { return a.result.objective; },
                             "value plus the regularisation term (== value for the exact solver)")
      .def_property_readonly(
          "plan",
          [](const MatchAnswer& a) -> py::object {
            const dominance::MatchResult& r = a.result;
            if (!r.plan.is_sparse() || a.dense) return to_numpy(r.plan.dense());
            const dominance::SparsePlan p = r.plan.entries();
            py::array_t<double> mass(static_cast<py::ssize_t>(p.mass.size()), p.mass.data());
            py::array_t<int> rows(static_cast<py::ssize_t>(p.rows.size()), p.rows.data());
            py::array_t<int> cols(static_cast<py::ssize_t>(p.cols.size()), p.cols.data());
            return py::module_::import("scipy.sparse")
                .attr("coo_matrix")(py::make_tuple(mass, py::make_tuple(rows, cols)), py::arg("shape") = py::make_tuple(a.rows, a.cols));
          },
          "the coupling: scipy.sparse.coo_matrix of the non-zero entries for solver='exact' (an N x M array with "
          "dense=True), an N x M array for the regularised solvers")
      .def_property_readonly("row_dual", [](const MatchAnswer& a) { return to_numpy(Vector(a.result.row_dual)); },
                             "f (exact: f_i + g_j <= C_ij; for a row of zero weight the largest such value)")
      .def_property_readonly("col_dual", [](const MatchAnswer& a) { return to_numpy(Vector(a.result.col_dual)); }, "g")
      .def_property_readonly("marginal_error", [](const MatchAnswer& a) { return a.result.marginal_error; },
                             "max |plan marginal - given marginal|")
      .def_property_readonly("status", [](const MatchAnswer& a) { return ot::to_string(a.result.status); },
                             "'optimal', 'iteration_limit' or 'not_converged'")
      .def_property_readonly("message", [](const MatchAnswer& a) { return a.result.message; })
      .def_property_readonly("solver", [](const MatchAnswer& a) { return dominance::to_string(a.result.solver); })
      .def_property_readonly("iterations", [](const MatchAnswer& a) { return a.result.iterations; },
                             "pivots (exact), sweeps (sinkhorn), Newton steps (quadratic)")
      .def_property_readonly("seconds", [](const MatchAnswer& a) { return a.result.seconds; })
      .def("__repr__", [](const MatchAnswer& a) {
        return fmt::format("psd.MatchResult(solver={}, value={:.6g}, status={}, iterations={})", dominance::to_string(a.result.solver),
                           a.result.value, ot::to_string(a.result.status), a.result.iterations);
      });

  m.def(
      "match",
      [](const py::object& imitator_arg, const py::object& demos_arg, const py::object& alpha, double margin,
         const std::string& sense, const std::string& solver, const py::object& reg, bool dense) {
        const SamplePair p(imitator_arg, demos_arg);
        dominance::MatchOptions o;
        o.solver = dominance::parse_match_solver(solver);
        if (!reg.is_none()) o.reg = reg.cast<double>();
        o.alpha = alpha_or_ones(alpha, p.demos.num_features());
        o.margin = margin;
        o.sense = parse_sense(sense);
        MatchAnswer answer{{}, p.imitator.size(), p.demos.size(), dense};
        ReleasedGil release;
        answer.result = dominance::match(p.imitator, p.demos, o);
        return answer;
      },
      py::arg("imitator"), py::arg("demos"), py::arg("alpha") = py::none(), py::arg("margin") = 0.0,
      py::arg("sense") = "cost", py::arg("solver") = "exact", py::arg("reg") = py::none(), py::arg("dense") = false,
      R"doc(Matched subdominance, eq. (8): OT between the imitator and the demonstrations
with the subdominance cost of eq. (7); the same library call as `psd match`.

solver: 'exact' (network simplex on costs priced from the features: memory
O((N + M) K), no N x M cost; value 0 certifies PSD, Theorem 3.6),
'sinkhorn' (entropic, reg = epsilon, default 0.01) or 'quadratic'
(reg = lambda ||gamma||^2, default 0.001: the paper's MOSEK regularisation).
Returns a MatchResult: .value, .plan (scipy.sparse COO for 'exact', dense
with dense=True; N x M array otherwise), .status, .marginal_error,
.iterations, .row_dual, .col_dual.)doc");

  m.def(
      "_subdominance_gradient",
      [](const MatrixRef& imitator, const MatrixRef& demos, std::vector<int> rows, std::vector<int> cols, std::vector<double> mass,
         const Vector& alpha, double margin) {
        const SampleSet x{Matrix(imitator)}, y{Matrix(demos)};
        const dominance::Plan plan(x.size(), y.size(), dominance::SparsePlan{std::move(rows), std::move(cols), std::move(mass)});
        dominance::SubdominanceGradient g;
        {
          ReleasedGil release;
          g = dominance::subdominance_gradient(x, y, plan, alpha, margin, Sense::kCost);
        }
        return py::make_tuple(to_numpy(std::move(g.imitator)), to_numpy(std::move(g.demos)), to_numpy(std::move(g.alpha)));
      },
      py::arg("imitator"), py::arg("demos"), py::arg("rows"), py::arg("cols"), py::arg("mass"), py::arg("alpha"),
      py::arg("margin"),
      "Eq. (7)'s subgradient summed over a plan's entries (cost sense): d/d imitator, d/d demos, d/d alpha "
      "(dominance::subdominance_gradient; psd.torch's backward).");

  m.def(
      "emd",
      [](const py::object& a_arg, const py::object& b_arg, const py::object& cost_arg, long num_iter_max, bool log,
         bool center_dual, const py::object& num_threads) -> py::object {
        const CostArgument cost(cost_arg);
        if (cost.batch()) {
          const EmdBatch batch = solve_emd_batch(a_arg, b_arg, cost, num_iter_max, center_dual, num_threads);
          if (!all_optimal(batch)) warn(kIterationWarning);
          py::array_t<double> plans = batch_plans(batch, cost.rows(), cost.cols());
          if (!log) return plans;
          return py::make_tuple(plans, batch_log(batch, cost.rows(), cost.cols(), false));
        }
        batch_jobs(num_threads);  // checked, though one problem is one sequential solve
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const Vector b = histogram_or_uniform(b_arg, cost.cols(), "b");
        ot::TransportResult r = solve_emd(a, b, cost.stacked(), num_iter_max, center_dual);
        if (r.status != ot::Status::kOptimal) warn(kIterationWarning);
        if (!log) return to_numpy(std::move(r.plan));
        py::array_t<double> plan = to_numpy(std::move(r.plan));
        return py::make_tuple(plan, emd_log(r, false));
      },
      py::arg("a"), py::arg("b"), py::arg("M"), py::arg("numItermax") = 100000, py::arg("log") = false,
      py::arg("center_dual") = true, py::arg("numThreads") = py::none(),
      R"doc(Exact optimal transport, eq. (3), with POT's interface: ot.emd(a, b, M).

a (N,), b (M,): histograms with equal sums, as POT takes them: within 1.5e-7,
b then rescaled to a's sum, so float32 histograms match (an empty list means
uniform); M: N x M cost. Returns the optimal plan G (N x M); with log=True,
(G, log) with log['cost'], log['u'], log['v'] (duals, centred so that
a.u = b.v when center_dual), log['warning'] and log['result_code'] (1
optimal, 3 iteration limit). numItermax bounds the network-simplex pivots
(a warning when reached). A C-contiguous float64 M is read in place;
anything else is converted once. The GIL is released during the solve.

Batches: a B x N x M array M is B independent problems, solved on psd's
thread pool (ot::solve_exact_batch) with numThreads workers (None or 'max':
all cores; one problem alone is one sequential solve). a is (N,) for every
problem or (B, N), likewise b; G is B x N x M and the log's entries gain the
leading axis (cost (B,), u (B, N), v (B, M), result_code (B,)).
Torch tensors in give a torch plan out (psd.emd in the psd package).)doc");

  m.def(
      "emd2",
      [](const py::object& a_arg, const py::object& b_arg, const py::object& cost_arg, const py::object& /*processes*/,
         long num_iter_max, bool log, bool return_matrix, bool center_dual, const py::object& num_threads) -> py::object {
        const CostArgument cost(cost_arg);
        if (cost.batch()) {
          const EmdBatch batch = solve_emd_batch(a_arg, b_arg, cost, num_iter_max, center_dual, num_threads);
          if (!all_optimal(batch)) warn(kIterationWarning);
          Vector values(static_cast<Eigen::Index>(batch.results.size()));
          for (std::size_t p = 0; p < batch.results.size(); ++p) values[static_cast<Eigen::Index>(p)] = batch.results[p].value;
          py::array_t<double> out = to_numpy(std::move(values));
          if (!log && !return_matrix) return out;
          return py::make_tuple(out, batch_log(batch, cost.rows(), cost.cols(), return_matrix));
        }
        batch_jobs(num_threads);
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const auto one = [&](const Vector& b) -> py::object {
          ot::TransportResult r = solve_emd(a, b, cost.stacked(), num_iter_max, center_dual);
          if (r.status != ot::Status::kOptimal) warn(kIterationWarning);
          if (!log && !return_matrix) return py::float_(r.value);
          const double value = r.value;
          return py::make_tuple(value, emd_log(r, return_matrix));
        };
        const py::array b_array = py::array::ensure(b_arg);
        if (b_array && b_array.ndim() == 2) {
          // POT: one transport per column of a 2-D b
          const Matrix bs = to_matrix(b_arg, "b");
          py::list out;
          for (Eigen::Index c = 0; c < bs.cols(); ++c) out.append(one(bs.col(c)));
          return out;
        }
        return one(histogram_or_uniform(b_arg, cost.cols(), "b"));
      },
      py::arg("a"), py::arg("b"), py::arg("M"), py::arg("processes") = 1, py::arg("numItermax") = 100000,
      py::arg("log") = false, py::arg("return_matrix") = false, py::arg("center_dual") = true, py::arg("numThreads") = py::none(),
      R"doc(Exact optimal transport cost, eq. (3), with POT's interface: ot.emd2(a, b, M).

Returns the optimal value <G, M> as a float; with log=True or
return_matrix=True, (value, log) as in psd.emd (log['G'] holds the plan when
return_matrix). A 2-D b (M x nb) with a 2-D M gives a list with one result
per column, as POT's. A B x N x M batch M (see psd.emd) gives a (B,) array
of values, solved on the thread pool. Torch tensors in give a differentiable
torch value out (psd.emd2 in the psd package, through psd.torch.emd2).)doc");

  m.def(
      "sinkhorn",
      [](const py::object& a_arg, const py::object& b_arg, const MatrixRef& cost, double reg, const std::string& method,
         const py::object& num_iter_max, const py::object& stop_thr, bool log, const py::object& max_iterations,
         const py::object& stop_threshold) -> py::object {
        // POT's three methods solve the same entropic problem; ours is log-domain with epsilon scaling, which
        // is what sinkhorn_log and sinkhorn_stabilized are for, so every one of them is this solver
        if (method != "sinkhorn" && method != "sinkhorn_log" && method != "sinkhorn_stabilized")
          throw InvalidArgument("sinkhorn: method must be 'sinkhorn', 'sinkhorn_log' or 'sinkhorn_stabilized', got '" + method + "'");
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const Vector b = histogram_or_uniform(b_arg, cost.cols(), "b");
        ot::SinkhornOptions o;  // its defaults are the library's, as for psd match
        o.epsilon = reg;
        o.tolerance = renamed_keyword(stop_thr, stop_threshold, "stopThr", "stop_threshold", o.tolerance);
        const double limit = renamed_keyword(num_iter_max, max_iterations, "numItermax", "max_iterations",
                                             static_cast<double>(o.max_iterations));
        if (!(limit >= 1) || limit != std::floor(limit) || limit > 1e15)
          throw InvalidArgument(fmt::format("numItermax must be an integer >= 1, got {}", limit));
        o.max_iterations = static_cast<long>(limit);
        ot::TransportResult r;
        {
          ReleasedGil release;
          r = ot::solve_sinkhorn(a, b, cost, o);
        }
        if (r.status != ot::Status::kOptimal)
          warn(fmt::format("Sinkhorn did not converge: marginal error {:.3g} after {} iterations", r.marginal_error, r.iterations));
        if (!log) return to_numpy(std::move(r.plan));
        py::dict d;
        d["value"] = r.value;
        d["objective"] = r.objective;
        d["f"] = to_numpy(std::move(r.row_dual));
        d["g"] = to_numpy(std::move(r.col_dual));
        d["marginal_error"] = r.marginal_error;
        d["iterations"] = r.iterations;
        d["status"] = ot::to_string(r.status);
        return py::make_tuple(to_numpy(std::move(r.plan)), d);
      },
      py::arg("a"), py::arg("b"), py::arg("M"), py::arg("reg"), py::arg("method") = "sinkhorn", py::arg("numItermax") = py::none(),
      py::arg("stopThr") = py::none(), py::arg("log") = false, py::kw_only(), py::arg("max_iterations") = py::none(),
      py::arg("stop_threshold") = py::none(),
      R"doc(Entropic optimal transport (Cuturi 2013) with POT's keywords, as ot.sinkhorn(a, b, M, reg):
min <G, M> + reg * sum G (log G - 1) with marginals a, b.

Returns the plan G (N x M); with log=True, (G, log) with 'value' (<G, M>),
'objective', duals 'f' and 'g' (G_ij = exp((f_i + g_j - M_ij) / reg)),
'marginal_error', 'iterations' and 'status'. Stops when the marginal error
is <= stopThr (default 1e-9); numItermax (default 10000, the library's and
psd match's) bounds the sweeps and Newton steps over all epsilon stages, with
a warning when it is reached first. max_iterations and stop_threshold are
deprecated spellings of numItermax and stopThr. method: POT's "sinkhorn",
"sinkhorn_log" or "sinkhorn_stabilized", all the same log-domain solver
with epsilon scaling (the same plan to stopThr).)doc");
}

}  // namespace psd::python
