#include "psd/core/sample_set.hpp"

#include <cmath>
#include <set>

#include "psd/core/error.hpp"

namespace psd {

namespace {

Vector normalised_weights(const Vector& weights, Eigen::Index n) {
  if (weights.size() == 0) return Vector::Constant(n, 1.0 / static_cast<double>(n));
  if (weights.size() != n)
    throw InvalidArgument("SampleSet: " + std::to_string(weights.size()) + " weights for " + std::to_string(n) +
                          " trajectories");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0)
      throw InvalidArgument("SampleSet: weight " + std::to_string(i) + " is " + std::to_string(weights[i]) +
                            ", must be finite and >= 0");
  }
  const double total = weights.sum();
  if (!(total > 0)) throw InvalidArgument("SampleSet: all weights are zero");
  return weights / total;
}

}  // namespace

SampleSet::SampleSet(Matrix features, Vector weights, std::vector<std::string> names,
                     std::vector<std::string> labels, std::vector<std::string> ids)
    : features_(std::move(features)), labels_(std::move(labels)), ids_(std::move(ids)) {
  const auto n = features_.rows();
  const auto k = features_.cols();
  if (n < 1) throw InvalidArgument("SampleSet: needs at least one trajectory, got 0");
  if (k < 1) throw InvalidArgument("SampleSet: needs at least one feature (K >= 1), got 0");
  if (!features_.allFinite()) throw InvalidArgument("SampleSet: features must be finite (found NaN or inf)");
  weights_ = normalised_weights(weights, n);
  if (names.empty()) {
    for (Eigen::Index c = 0; c < k; ++c) names.push_back("f" + std::to_string(c));
  }
  if (static_cast<Eigen::Index>(names.size()) != k)
    throw InvalidArgument("SampleSet: " + std::to_string(names.size()) + " feature names for " + std::to_string(k) +
                          " features");
  std::set<std::string> seen;
  for (const auto& name : names) {
    if (name.empty()) throw InvalidArgument("SampleSet: empty feature name");
    if (!seen.insert(name).second) throw InvalidArgument("SampleSet: duplicate feature name '" + name + "'");
  }
  names_ = std::move(names);
  if (!labels_.empty() && static_cast<Eigen::Index>(labels_.size()) != n)
    throw InvalidArgument("SampleSet: " + std::to_string(labels_.size()) + " labels for " + std::to_string(n) +
                          " trajectories");
  if (!ids_.empty() && static_cast<Eigen::Index>(ids_.size()) != n)
    throw InvalidArgument("SampleSet: " + std::to_string(ids_.size()) + " ids for " + std::to_string(n) +
                          " trajectories");
}

SampleSet SampleSet::with_weights(Vector weights) const {
  return SampleSet(features_, std::move(weights), names_, labels_, ids_);
}

SampleSet SampleSet::subset(const std::vector<int>& rows) const {
  Matrix f(static_cast<Eigen::Index>(rows.size()), features_.cols());
  Vector w(static_cast<Eigen::Index>(rows.size()));
  std::vector<std::string> labels, ids;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int i = rows[r];
    if (i < 0 || i >= size())
      throw InvalidArgument("SampleSet::subset: row " + std::to_string(i) + " out of range [0, " +
                            std::to_string(size()) + ")");
    f.row(static_cast<Eigen::Index>(r)) = features_.row(i);
    w[static_cast<Eigen::Index>(r)] = weights_[i];
    if (!labels_.empty()) labels.push_back(labels_[i]);
    if (!ids_.empty()) ids.push_back(ids_[i]);
  }
  return SampleSet(std::move(f), std::move(w), names_, std::move(labels), std::move(ids));
}

SampleSet SampleSet::reordered(const std::vector<std::string>& names) const {
  if (names.size() != names_.size())
    throw InvalidArgument("feature names differ: " + std::to_string(names_.size()) + " vs " +
                          std::to_string(names.size()) + " features");
  Matrix f(features_.rows(), features_.cols());
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::size_t src = names_.size();
    for (std::size_t s = 0; s < names_.size(); ++s)
      if (names_[s] == names[c]) src = s;
    if (src == names_.size()) throw InvalidArgument("feature names differ: '" + names[c] + "' is missing");
    f.col(static_cast<Eigen::Index>(c)) = features_.col(static_cast<Eigen::Index>(src));
  }
  SampleSet out(std::move(f), weights_, names, labels_, ids_);
  out.weights_ = weights_;  // bit for bit: normalising normalised weights again moves them by rounding
  return out;
}

void require_same_features(const SampleSet& a, const SampleSet& b) {
  if (a.names() != b.names()) {
    std::string an, bn;
    for (const auto& s : a.names()) an += (an.empty() ? "" : ",") + s;
    for (const auto& s : b.names()) bn += (bn.empty() ? "" : ",") + s;
    throw InvalidArgument("feature names differ: [" + an + "] vs [" + bn + "]");
  }
}

}  // namespace psd
