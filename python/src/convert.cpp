#include "convert.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>

#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"

namespace psd::python {

DoubleArray to_double_array(py::handle object, const char* argument) {
  // a view when already C-contiguous float64, else a converted copy; empty (error cleared) when not numeric
  DoubleArray array = DoubleArray::ensure(object);
  if (!array) throw InvalidArgument(fmt::format("{}: expected an array of numbers", argument));
  return array;
}

bool is_path(py::handle object) {
  return py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__");
}

std::string path_string(py::handle object) {
  return py::str(py::module_::import("os").attr("fspath")(object)).cast<std::string>();
}

SampleSet to_sample_set(py::handle object, const char* argument) {
  if (py::isinstance<SampleSet>(object)) return object.cast<const SampleSet&>();
  if (is_path(object)) return io::read_sample_set_csv(path_string(object));
  if (object.is_none())
    throw InvalidArgument(fmt::format("{}: expected a SampleSet, a CSV path or a 2-D array, got None", argument));
  return SampleSet(to_matrix(object, argument));
}

namespace {
SampleSet renamed(const SampleSet& set, const std::vector<std::string>& names, const char* argument, const char* other) {
  if (static_cast<int>(names.size()) != set.num_features())
    throw InvalidArgument(fmt::format("{} has {} features but {} has {}", argument, set.num_features(), other, names.size()));
  return SampleSet(set.features(), set.weights(), names, set.labels(), set.ids());
}
}  // namespace

SamplePair::SamplePair(py::handle imitator_object, py::handle demos_object, const char* imitator_argument)
    : imitator(to_sample_set(imitator_object, imitator_argument)), demos(to_sample_set(demos_object, "demos")) {
  const bool imitator_bare = !py::isinstance<SampleSet>(imitator_object) && !is_path(imitator_object);
  const bool demos_bare = !py::isinstance<SampleSet>(demos_object) && !is_path(demos_object);
  if (demos_bare && !imitator_bare) demos = renamed(demos, imitator.names(), "demos", imitator_argument);
  else if (imitator_bare && !demos_bare) imitator = renamed(imitator, demos.names(), imitator_argument, "demos");
  if (imitator.names() != demos.names()) {
    // the CLI's check and message: files by their paths (InputError, as psd
    // evaluate reports it), other objects by their argument names
    const std::string mismatch = io::feature_mismatch(imitator, demos, is_path(demos_object) ? path_string(demos_object) : "demos");
    if (!mismatch.empty()) {
      if (is_path(imitator_object)) throw InputError(path_string(imitator_object), 1, 0, mismatch);
      throw InvalidArgument(std::string(imitator_argument) + ": " + mismatch);
    }
    imitator = imitator.reordered(demos.names());
  }
}

Matrix to_matrix(py::handle object, const char* argument) {
  const DoubleArray array = to_double_array(object, argument);
  if (array.ndim() != 2)
    throw InvalidArgument(fmt::format("{}: expected a 2-D array (rows x columns), got {} dimension(s)", argument, array.ndim()));
  return Eigen::Map<const Matrix>(array.data(), array.shape(0), array.shape(1));
}

Vector to_vector(py::handle object, const char* argument) {
  if (object.is_none()) return {};
  const DoubleArray array = to_double_array(object, argument);
  if (array.ndim() != 1) throw InvalidArgument(fmt::format("{}: expected a 1-D array, got {} dimension(s)", argument, array.ndim()));
  return Eigen::Map<const Vector>(array.data(), array.shape(0));
}

double renamed_keyword(const py::object& value, const py::object& old_value, const char* new_name, const char* old_name,
                       double default_value) {
  if (!old_value.is_none()) {
    if (!value.is_none()) throw InvalidArgument(fmt::format("{} and {} are the same keyword: give {} only", new_name, old_name, new_name));
    const std::string message = fmt::format("{} is deprecated; use {}", old_name, new_name);
    if (PyErr_WarnEx(PyExc_DeprecationWarning, message.c_str(), 2) != 0) throw py::error_already_set();
    return old_value.cast<double>();
  }
  return value.is_none() ? default_value : value.cast<double>();
}

Vector alpha_or_ones(py::handle object, int k) {
  if (object.is_none()) return Vector::Ones(k);
  return to_vector(object, "alpha");  // its size and entries are checked by the library, as for the CLI
}

py::array_t<double> to_numpy(Matrix&& value) {
  return py::cast(std::move(value), py::return_value_policy::move);
}
py::array_t<double> to_numpy(Vector&& value) {
  return py::cast(std::move(value), py::return_value_policy::move);
}

py::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [key, item] : value.items()) d[py::str(key)] = to_python(item);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& item : value) l.append(to_python(item));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(value.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(value.get<double>());
    default: return py::none();
  }
}

}  // namespace psd::python
