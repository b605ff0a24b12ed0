// psd.SampleSet and its CSV files.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/io/csv.hpp"

namespace psd::python {

namespace {
std::vector<std::string> strings_or_empty(const py::object& object, const char* argument) {
  if (object.is_none()) return {};
  const auto refuse = [&] {
    return py::type_error(fmt::format("{}: expected None or a sequence of strings, got {}", argument,
                                      py::str(py::type::of(object).attr("__name__")).cast<std::string>()));
  };
  if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object)) throw refuse();
  try {
    return object.cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw refuse();
  }
}
}  // namespace

void bind_sample_set(py::module_& m) {
  py::class_<SampleSet>(m, "SampleSet", R"doc(
A weighted set of N trajectories described by K reward features f(xi).

SampleSet(features, weights=None, names=None, labels=None, ids=None)

features: N x K array-like (row = trajectory), N >= 1, K >= 1, finite.
weights:  N probabilities >= 0, not all zero, normalised to sum 1; None: uniform.
names:    K distinct feature names; None: f0, f1, ...
labels, ids: None or N strings carried through (e.g. the demonstrator's mode).

The set is validated once and immutable: the features are copied in (N x K,
small next to the N x M matrices of the transport problems), and .features
and .weights are read-only views of that copy, without a copy out.)doc")
      .def(py::init([](const py::object& features, const py::object& weights, const py::object& names,
                       const py::object& labels, const py::object& ids) {
             return SampleSet(to_matrix(features, "features"), to_vector(weights, "weights"), strings_or_empty(names, "names"),
                              strings_or_empty(labels, "labels"), strings_or_empty(ids, "ids"));
           }),
           py::arg("features"), py::arg("weights") = py::none(), py::arg("names") = py::none(),
           py::arg("labels") = py::none(), py::arg("ids") = py::none())
      .def_property_readonly(
          "features", [](const SampleSet& s) -> const Matrix& { return s.features(); },
          py::return_value_policy::reference_internal, "N x K features (read-only view)")
      .def_property_readonly(
          "weights", [](const SampleSet& s) -> const Vector& { return s.weights(); },
          py::return_value_policy::reference_internal, "N probabilities summing to 1 (read-only view)")
      .def_property_readonly("names", &SampleSet::names, "K feature names")
      .def_property_readonly("labels", &SampleSet::labels, "N labels, or [] when the set has none")
      .def_property_readonly("ids", &SampleSet::ids, "N ids, or [] when the set has none")
      .def_property_readonly("num_features", &SampleSet::num_features, "K")
      .def("__len__", &SampleSet::size)
      .def("with_weights", [](const SampleSet& s, const py::object& w) { return s.with_weights(to_vector(w, "weights")); },
           py::arg("weights"), "The same trajectories with new weights (validated and normalised).")
      .def("subset", &SampleSet::subset, py::arg("rows"), "The given rows, in that order, with their weights renormalised.")
      .def("reordered", &SampleSet::reordered, py::arg("names"), "A copy whose feature columns follow `names`.")
      .def("__repr__", [](const SampleSet& s) {
        return fmt::format("psd.SampleSet(N={}, K={}, names=[{}]{})", s.size(), s.num_features(), fmt::join(s.names(), ", "),
                           s.has_labels() ? ", labelled" : "");
      });

  m.def(
      "read_csv", [](const py::object& path) { return io::read_sample_set_csv(path_string(path)); }, py::arg("path"),
      R"doc(Reads a sample set from CSV, as the CLI does.

A header row; a `weight` column holds probabilities (uniform when absent);
`id` and `label` columns are carried through; every other column is a
numeric feature. Malformed files raise psd.InputError "FILE:LINE:COLUMN: message".)doc");
  m.def(
      "write_csv", [](const py::object& path, const SampleSet& set) { io::write_sample_set_csv(path_string(path), set); },
      py::arg("path"), py::arg("set"),
      "Writes a sample set (ids/labels, features, weight) so that read_csv and the CLI read it back exactly.");
}

}  // namespace psd::python
