#pragma once
// A weighted set of trajectories described by their reward features f(xi).
#include <optional>
#include <string>
#include <vector>

#include "psd/core/types.hpp"

namespace psd {

// N trajectories, each a K-vector of features, with probabilities summing to 1.
// Validated on construction and immutable afterwards.
class SampleSet {
 public:
  // features: N x K (row = trajectory), N >= 1, K >= 1, all finite.
  // weights: N non-negative finite values, not all zero; normalised to sum 1.
  //          Empty means uniform.
  // names: K distinct non-empty feature names (empty: f0, f1, ...).
  // labels/ids: empty or N strings carried through unchanged.
  SampleSet(Matrix features, Vector weights = {}, std::vector<std::string> names = {},
            std::vector<std::string> labels = {}, std::vector<std::string> ids = {});

  int size() const { return static_cast<int>(features_.rows()); }
  int num_features() const { return static_cast<int>(features_.cols()); }
  const Matrix& features() const { return features_; }
  const Vector& weights() const { return weights_; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& labels() const { return labels_; }
  const std::vector<std::string>& ids() const { return ids_; }
  bool has_labels() const { return !labels_.empty(); }

  // The same trajectories with new weights (validated and normalised).
  SampleSet with_weights(Vector weights) const;
  // The rows of `rows`, in that order, with their weights renormalised.
  SampleSet subset(const std::vector<int>& rows) const;
  // A copy whose feature columns follow `names` (a permutation of names()),
  // with the same weights bit for bit. Throws InvalidArgument if the name
  // sets differ.
  SampleSet reordered(const std::vector<std::string>& names) const;

 private:
  Matrix features_;
  Vector weights_;
  std::vector<std::string> names_;
  std::vector<std::string> labels_;
  std::vector<std::string> ids_;
};

// Throws InvalidArgument unless a and b have the same feature names in the
// same order (use reordered() first to align files with other column orders).
void require_same_features(const SampleSet& a, const SampleSet& b);

}  // namespace psd
