#pragma once
// Conversions shared by the bindings: Python objects to psd's types (sample
// sets from a SampleSet, a CSV path or a 2-D array; vectors; the sense) and
// psd's JSON documents to Python dicts.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::python {

namespace py = pybind11;

// A sample set argument: a psd.SampleSet, a CSV path, or a 2-D array-like of
// features (N x K, uniform weights). `argument` names the parameter in error
// messages.
SampleSet to_sample_set(py::handle object, const char* argument);

// The imitator (or candidates) and the demonstrations of one call, with the
// imitator's columns in the demonstrations' order by name (the CLI's rule;
// ValueError when the name sets differ). A side given as a bare array takes
// the other side's names.
struct SamplePair {
  SamplePair(py::handle imitator, py::handle demos, const char* imitator_argument = "imitator");
  SampleSet imitator;
  SampleSet demos;
};

// True for str and os.PathLike objects.
bool is_path(py::handle object);
std::string path_string(py::handle object);

// A C-contiguous float64 array of any dimension: a view of `object` when it
// is one already, else a converted copy; ValueError naming `argument` when
// it is not numeric.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
DoubleArray to_double_array(py::handle object, const char* argument);
// A 2-D float64 matrix copied from any array-like (float32, strided, lists);
// ValueError naming `argument` unless it is 2-D.
Matrix to_matrix(py::handle object, const char* argument);
// A 1-D float64 vector; None gives an empty vector.
Vector to_vector(py::handle object, const char* argument);
// A keyword renamed for one vocabulary (docs/glossary.md): the value of
// `value` (the new keyword) or, when only the old one was passed, `old_value`
// with a DeprecationWarning "OLD is deprecated; use NEW"; both: InvalidArgument.
double renamed_keyword(const py::object& value, const py::object& old_value, const char* new_name, const char* old_name,
                       double default_value);

// Alpha of eq. (7): None gives ones(k); otherwise k values.
Vector alpha_or_ones(py::handle object, int k);

// A float64 numpy array that owns `value` (moved, no copy).
py::array_t<double> to_numpy(Matrix&& value);
py::array_t<double> to_numpy(Vector&& value);

// nlohmann::json to Python: objects to dict, arrays to list, numbers to
// int / float, bool, str, null to None.
py::object to_python(const nlohmann::json& value);

}  // namespace psd::python
