// psd.stats: the library's estimates over seeds, intervals and tests (psd/stats/stats.hpp).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/core/error.hpp"
#include "psd/stats/stats.hpp"

namespace py = pybind11;

namespace psd::python {

namespace {

// "mean" | "median" | "iqm", or a callable on a 1-D numpy array returning a number
struct StatisticArg {
  stats::StatisticFunction function;
  bool python = false;  // a Python callable: called under the GIL, on one thread
};

StatisticArg statistic_of(const py::object& s) {
  if (py::isinstance<py::str>(s)) return {stats::function_of(stats::parse_statistic(s.cast<std::string>())), false};
  if (!PyCallable_Check(s.ptr()))
    throw InvalidArgument("statistic: expected 'mean', 'median', 'iqm' or a callable, got " +
                          std::string(py::str(py::type::of(s).attr("__name__"))));
  return {[s](const Vector& x) {
            py::gil_scoped_acquire acquire;
            return s(py::array_t<double>(x.size(), x.data())).cast<double>();
          },
          true};
}

stats::BootstrapOptions options_of(double confidence, int n_resamples, std::uint64_t seed, bool python) {
  stats::BootstrapOptions o;
  o.confidence = confidence;
  o.n_resamples = n_resamples;
  o.seed = seed;
  o.jobs = python ? 1 : 0;
  o.validate();
  return o;
}

py::dict interval_dict(const stats::Interval& i) {
  py::dict d;
  d["estimate"] = i.estimate;
  d["low"] = i.low;
  d["high"] = i.high;
  d["confidence"] = i.confidence;
  d["n"] = i.n;
  return d;
}

py::dict test_dict(const stats::TestResult& t) {
  py::dict d;
  d["statistic"] = t.statistic;
  d["p_value"] = t.p_value;
  d["n"] = t.n;
  return d;
}

// the GIL released unless the statistic is Python's
template <class F>
auto run(bool python, const F& f) {
  if (python) return f();
  ReleasedGil release;
  return f();
}

}  // namespace

void bind_stats(py::module_& m) {
  m.def("_stats_mean", [](const py::object& x) { return stats::mean(to_vector(x, "x")); }, py::arg("x"));
  m.def("_stats_median", [](const py::object& x) { return stats::median(to_vector(x, "x")); }, py::arg("x"));
  m.def("_stats_iqm", [](const py::object& x) { return stats::iqm(to_vector(x, "x")); }, py::arg("x"));
  m.def(
      "_stats_bootstrap_ci",
      [](const std::vector<py::object>& tasks, const py::object& statistic, double confidence, int n_resamples,
         std::uint64_t seed) {
        std::vector<Vector> t;
        for (std::size_t k = 0; k < tasks.size(); ++k) t.push_back(to_vector(tasks[k], tasks.size() == 1 ? "x" : "x[task]"));
        const StatisticArg s = statistic_of(statistic);
        const stats::BootstrapOptions o = options_of(confidence, n_resamples, seed, s.python);
        return interval_dict(run(s.python, [&] { return stats::bootstrap_ci(t, s.function, o); }));
      },
      py::arg("tasks"), py::arg("statistic"), py::arg("confidence"), py::arg("n_resamples"), py::arg("seed"));
  m.def(
      "_stats_paired_ci",
      [](const py::object& x, const py::object& y, const py::object& statistic, double confidence, int n_resamples,
         std::uint64_t seed) {
        const Vector a = to_vector(x, "x"), b = to_vector(y, "y");
        const StatisticArg s = statistic_of(statistic);
        const stats::BootstrapOptions o = options_of(confidence, n_resamples, seed, s.python);
        return interval_dict(run(s.python, [&] { return stats::paired_ci(a, b, s.function, o); }));
      },
      py::arg("x"), py::arg("y"), py::arg("statistic"), py::arg("confidence"), py::arg("n_resamples"), py::arg("seed"));
  m.def(
      "_stats_probability_of_improvement",
      [](const py::object& x, const py::object& y) {
        return stats::probability_of_improvement(to_vector(x, "x"), to_vector(y, "y"));
      },
      py::arg("x"), py::arg("y"));
  m.def(
      "_stats_probability_of_improvement_ci",
      [](const py::object& x, const py::object& y, double confidence, int n_resamples, std::uint64_t seed) {
        const Vector a = to_vector(x, "x"), b = to_vector(y, "y");
        const stats::BootstrapOptions o = options_of(confidence, n_resamples, seed, false);
        return interval_dict(run(false, [&] { return stats::probability_of_improvement_ci(a, b, o); }));
      },
      py::arg("x"), py::arg("y"), py::arg("confidence"), py::arg("n_resamples"), py::arg("seed"));
  m.def("_stats_sign_test", [](const py::object& d) { return test_dict(stats::sign_test(to_vector(d, "differences"))); },
        py::arg("differences"));
  m.def("_stats_wilcoxon", [](const py::object& d) { return test_dict(stats::wilcoxon(to_vector(d, "differences"))); },
        py::arg("differences"));
  m.def("_stats_holm", [](const std::vector<double>& p) { return stats::holm(p); }, py::arg("p_values"));
}

}  // namespace psd::python
