#include "checkpoint.hpp"

#include "model_json.hpp"

#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "psd/core/error.hpp"

namespace psd::algo::checkpoint {

void read_adam(const nlohmann::json& j, Adam& a) {
  VectorF m = vector_f(j.at("m")), v = vector_f(j.at("v"));
  if (m.size() != a.m.size() || v.size() != a.v.size()) throw InvalidArgument("optimiser state has another size");
  a.m = std::move(m);
  a.v = std::move(v);
  a.t = static_cast<long>(checked_integer(j.at("t"), "the optimiser's step count", 0, std::numeric_limits<long>::max()));
}

void check_iteration(int iteration, std::size_t log_entries, int total) {
  if (iteration < 0 || iteration > total)
    throw InvalidArgument("the checkpoint is at iteration " + std::to_string(iteration) + ", outside 0.." + std::to_string(total) +
                          " of this run");
  if (log_entries != static_cast<std::size_t>(iteration))
    throw InvalidArgument("the checkpoint's log has " + std::to_string(log_entries) + " iterations, not " + std::to_string(iteration));
}

void check_same_shape(const GaussianMlp& read, const GaussianMlp& current, const char* what) {
  if (read.layer_sizes() != current.layer_sizes() || read.num_parameters() != current.num_parameters())
    throw InvalidArgument(std::string("the checkpoint's ") + what + " has another shape");
}

void check_same_shape(const Mlp& read, const Mlp& current, const char* what) {
  if (read.input_size() != current.input_size() || read.output_size() != current.output_size() ||
      read.num_parameters() != current.num_parameters())
    throw InvalidArgument(std::string("the checkpoint's ") + what + " has another shape");
}

nlohmann::json read_file(const std::string& path, const std::string& format) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open checkpoint");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, std::string("checkpoint is not JSON: ") + e.what());
  }
  if (!has_format(j, format)) throw InputError(path, 0, 0, "not a " + format + " checkpoint");
  return j;
}

}  // namespace psd::algo::checkpoint
