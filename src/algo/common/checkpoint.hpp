#pragma once
// Internal: JSON pieces of the learners' checkpoints (Adam states, vectors)
// and reading a checkpoint file with errors that name it.
#include <nlohmann/json.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/core/types.hpp"
#include "psd/io/eigen_json.hpp"  // Eigen vectors in NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE

namespace psd::algo::checkpoint {

inline std::vector<float> to_std(const VectorF& v) { return {v.data(), v.data() + v.size()}; }
inline std::vector<double> to_std(const Vector& v) { return {v.data(), v.data() + v.size()}; }
inline VectorF vector_f(const nlohmann::json& a) {
  const auto v = a.get<std::vector<float>>();
  return Eigen::Map<const VectorF>(v.data(), static_cast<Eigen::Index>(v.size()));
}
inline Vector vector_d(const nlohmann::json& a) {
  const auto v = a.get<std::vector<double>>();
  return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
}

inline nlohmann::json adam_json(const Adam& a) { return {{"m", to_std(a.m)}, {"v", to_std(a.v)}, {"t", a.t}}; }
// throws InvalidArgument when the sizes differ from the optimiser's
void read_adam(const nlohmann::json& j, Adam& a);

// InvalidArgument unless a checkpoint after `iteration` iterations of a run of
// `total` holds one log entry per iteration: 0 <= iteration <= total
void check_iteration(int iteration, std::size_t log_entries, int total);
// InvalidArgument unless a network read from a checkpoint has the shape of
// the one it replaces (its layer sizes, or inputs, outputs and parameters)
void check_same_shape(const GaussianMlp& read, const GaussianMlp& current, const char* what);
void check_same_shape(const Mlp& read, const Mlp& current, const char* what);

// the parsed file; InputError naming `path` when it cannot be read, is not
// JSON or its "format" is not `format`
nlohmann::json read_file(const std::string& path, const std::string& format);

}  // namespace psd::algo::checkpoint
