// Optimal transport: psd.match (eq. 8) and POT-compatible psd.emd, psd.emd2,
// psd.sinkhorn on a user's own cost matrix.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/core/error.hpp"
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

struct EmdSolution {
  ot::TransportResult result;
  Vector u, v;  // duals, centred as POT's center_dual when asked
};

EmdSolution solve_emd(const Vector& a, const Vector& b, const MatrixRef& cost, long max_iterations, bool center_dual) {
  ot::ExactOptions options;
  options.max_iterations = max_iterations;
  EmdSolution s;
  {
    py::gil_scoped_release release;
    s.result = ot::solve_exact(a, b, cost, options);
  }
  s.u = s.result.row_dual;
  s.v = s.result.col_dual;
  if (center_dual) {  // shift so that a.u = b.v (the duals are defined up to u + c, v - c)
    const double c = (b.dot(s.v) - a.dot(s.u)) / (a.sum() + b.sum());
    s.u.array() += c;
    s.v.array() -= c;
  }
  return s;
}

py::dict emd_log(EmdSolution& s, bool with_plan) {
  py::dict log;
  log["cost"] = s.result.value;
  log["u"] = to_numpy(std::move(s.u));
  log["v"] = to_numpy(std::move(s.v));
  log["warning"] = s.result.status == ot::Status::kOptimal ? py::object(py::none()) : py::object(py::str(kIterationWarning));
  log["result_code"] = result_code(s.result);
  if (with_plan) log["G"] = to_numpy(std::move(s.result.plan));
  return log;
}

}  // namespace

void bind_transport(py::module_& m) {
  py::class_<ot::TransportResult>(m, "TransportResult", "An optimal-transport solution (rows: imitator / source, columns: demos / target).")
      .def_readonly("value", &ot::TransportResult::value, "<gamma, C>: the transport cost of the plan")
      .def_readonly("objective", &ot::TransportResult::objective, "value plus the regularisation term (== value for exact OT)")
      .def_property_readonly(
          "plan", [](ot::TransportResult& r) -> Matrix& { return r.plan; }, py::return_value_policy::reference_internal,
          "N x M coupling gamma")
      .def_property_readonly(
          "row_dual", [](ot::TransportResult& r) -> Vector& { return r.row_dual; }, py::return_value_policy::reference_internal,
          "dual potential f (exact: f_i + g_j <= C_ij, a.f + b.g = value)")
      .def_property_readonly(
          "col_dual", [](ot::TransportResult& r) -> Vector& { return r.col_dual; }, py::return_value_policy::reference_internal,
          "dual potential g")
      .def_readonly("marginal_error", &ot::TransportResult::marginal_error, "max |plan marginal - given marginal|")
      .def_property_readonly("status", [](const ot::TransportResult& r) { return ot::to_string(r.status); },
                             "'optimal', 'iteration_limit' or 'not_converged'")
      .def_readonly("message", &ot::TransportResult::message)
      .def_readonly("iterations", &ot::TransportResult::iterations, "pivots (exact), sweeps (sinkhorn), Newton steps (quadratic)")
      .def_readonly("seconds", &ot::TransportResult::seconds)
      .def("__repr__", [](const ot::TransportResult& r) { return "psd.TransportResult(" + r.brief() + ")"; });

  m.def(
      "match",
      [](const py::object& imitator_arg, const py::object& demos_arg, const py::object& alpha, double margin,
         const std::string& sense, const std::string& solver, const py::object& reg) {
        const SamplePair p(imitator_arg, demos_arg);
        const SampleSet& imitator = p.imitator;
        const SampleSet& demos = p.demos;
        const Sense s = parse_sense(sense);
        const Vector a = alpha_or_ones(alpha, demos.num_features());
        if (solver != "exact" && solver != "sinkhorn" && solver != "quadratic")
          throw InvalidArgument("solver must be 'exact', 'sinkhorn' or 'quadratic', got '" + solver + "'");
        if (solver == "exact" && !reg.is_none()) throw InvalidArgument("reg applies to the sinkhorn and quadratic solvers only");
        ot::SinkhornOptions sinkhorn;
        ot::QuadraticOptions quadratic;
        if (!reg.is_none()) sinkhorn.epsilon = quadratic.lambda = reg.cast<double>();
        py::gil_scoped_release release;
        const Matrix cost = dominance::subdominance_matrix(imitator, demos, a, margin, s);
        const Vector& wa = imitator.weights();
        const Vector& wb = demos.weights();
        if (solver == "exact") return ot::solve_exact(wa, wb, cost);
        if (solver == "sinkhorn") return ot::solve_sinkhorn(wa, wb, cost, sinkhorn);
        return ot::solve_quadratic(wa, wb, cost, quadratic);
      },
      py::arg("imitator"), py::arg("demos"), py::arg("alpha") = py::none(), py::arg("margin") = 0.0,
      py::arg("sense") = "cost", py::arg("solver") = "exact", py::arg("reg") = py::none(),
      R"doc(Matched subdominance, eq. (8): OT between the imitator and the demonstrations
with the subdominance cost of eq. (7), as `psd match`.

solver: 'exact' (network simplex; value 0 certifies PSD, Theorem 3.6),
'sinkhorn' (entropic, reg = epsilon, default 0.01) or 'quadratic'
(reg = lambda ||gamma||^2, default 0.001: the paper's MOSEK regularisation).
Returns a TransportResult: .value, .plan (N x M), .status, .marginal_error, .iterations.)doc");

  m.def(
      "emd",
      [](const py::object& a_arg, const py::object& b_arg, const MatrixRef& cost, long num_iter_max, bool log,
         bool center_dual, const py::object& /*num_threads*/) -> py::object {
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const Vector b = histogram_or_uniform(b_arg, cost.cols(), "b");
        EmdSolution s = solve_emd(a, b, cost, num_iter_max, center_dual);
        if (s.result.status != ot::Status::kOptimal) warn(kIterationWarning);
        if (!log) return to_numpy(std::move(s.result.plan));
        py::dict d = emd_log(s, false);
        return py::make_tuple(to_numpy(std::move(s.result.plan)), d);
      },
      py::arg("a"), py::arg("b"), py::arg("M"), py::arg("numItermax") = 100000, py::arg("log") = false,
      py::arg("center_dual") = true, py::arg("numThreads") = 1,
      R"doc(Exact optimal transport, eq. (3), with POT's interface: ot.emd(a, b, M).

a (N,), b (M,): histograms with equal sums (an empty list means uniform);
M: N x M cost. Returns the optimal plan G (N x M); with log=True, (G, log)
with log['cost'], log['u'], log['v'] (duals, centred so that a.u = b.v when
center_dual), log['warning'] and log['result_code'] (1 optimal, 3 iteration
limit). numItermax bounds the network-simplex pivots (a warning when reached).
numThreads is accepted for compatibility; psd's solver is sequential.
A C-contiguous float64 M is read in place; anything else is converted once.
The GIL is released during the solve.)doc");

  m.def(
      "emd2",
      [](const py::object& a_arg, const py::object& b_arg, const MatrixRef& cost, const py::object& /*processes*/,
         long num_iter_max, bool log, bool return_matrix, bool center_dual, const py::object& /*num_threads*/) -> py::object {
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const auto one = [&](const Vector& b) -> py::object {
          EmdSolution s = solve_emd(a, b, cost, num_iter_max, center_dual);
          if (s.result.status != ot::Status::kOptimal) warn(kIterationWarning);
          if (!log && !return_matrix) return py::float_(s.result.value);
          const double value = s.result.value;
          return py::make_tuple(value, emd_log(s, return_matrix));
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
      py::arg("log") = false, py::arg("return_matrix") = false, py::arg("center_dual") = true, py::arg("numThreads") = 1,
      R"doc(Exact optimal transport cost, eq. (3), with POT's interface: ot.emd2(a, b, M).

Returns the optimal value <G, M> as a float; with log=True or
return_matrix=True, (value, log) as in psd.emd (log['G'] holds the plan when
return_matrix). A 2-D b (M x nb) gives a list with one result per column.)doc");

  m.def(
      "sinkhorn",
      [](const py::object& a_arg, const py::object& b_arg, const MatrixRef& cost, double reg, double stop_threshold,
         long max_iterations, bool log) -> py::object {
        const Vector a = histogram_or_uniform(a_arg, cost.rows(), "a");
        const Vector b = histogram_or_uniform(b_arg, cost.cols(), "b");
        ot::SinkhornOptions o;
        o.epsilon = reg;
        o.tolerance = stop_threshold;
        o.max_iterations = max_iterations;
        ot::TransportResult r;
        {
          py::gil_scoped_release release;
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
      py::arg("a"), py::arg("b"), py::arg("M"), py::arg("reg"), py::arg("stop_threshold") = 1e-9,
      py::arg("max_iterations") = 100000, py::arg("log") = false,
      R"doc(Entropic optimal transport (Cuturi 2013) in the log domain:
min <G, M> + reg * sum G (log G - 1) with marginals a, b.

Returns the plan G (N x M); with log=True, (G, log) with 'value' (<G, M>),
'objective', duals 'f' and 'g' (G_ij = exp((f_i + g_j - M_ij) / reg)),
'marginal_error', 'iterations' and 'status'. Stops when the row marginal
error is <= stop_threshold; a warning when max_iterations is reached first.)doc");
}

}  // namespace psd::python
