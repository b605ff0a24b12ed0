// Maximum entropy IRL, Ziebart et al. (2008) / Ziebart (2010), with the
// partition function summed exactly over feature classes.
#include "psd/algo/maxent_irl.hpp"

#include <cmath>

#include "psd/core/error.hpp"

namespace psd::algo {

void MaxEntIrlOptions::validate() const {
  if (!(learning_rate > 0)) throw InvalidArgument("MaxEntIrlOptions.learning_rate must be > 0");
  if (max_iterations < 1) throw InvalidArgument("MaxEntIrlOptions.max_iterations must be >= 1");
  if (!(tolerance > 0)) throw InvalidArgument("MaxEntIrlOptions.tolerance must be > 0");
}

namespace {
Vector class_probabilities(const Matrix& f, const Vector& log_count, const Vector& theta) {
  Vector logits = log_count - f * theta;
  logits.array() -= logits.maxCoeff();
  Vector p = logits.array().exp();
  return p / p.sum();
}
}  // namespace

MaxEntIrlResult fit_maxent_irl(const std::vector<env::FeatureClass>& classes, const SampleSet& demos,
                               const MaxEntIrlOptions& options) {
  options.validate();
  if (classes.empty()) throw InvalidArgument("fit_maxent_irl: no goal-reaching trajectories");
  const auto n = static_cast<Eigen::Index>(classes.size());
  const Eigen::Index k = classes[0].features.size();
  Matrix f(n, k);
  Vector log_count(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    f.row(i) = classes[i].features.transpose();
    log_count[i] = std::log(classes[i].path_count);
  }
  const Vector target = demos.features().transpose() * demos.weights();
  Vector theta = Vector::Zero(k);
  double gap = 0;
  long it = 0;
  bool converged = false;
  for (; it < options.max_iterations; ++it) {
    const Vector p = class_probabilities(f, log_count, theta);
    const Vector gradient = target - f.transpose() * p;  // of the negative log-likelihood
    gap = gradient.cwiseAbs().maxCoeff();
    if (gap <= options.tolerance) {
      converged = true;
      break;
    }
    theta -= options.learning_rate * gradient;
  }
  SampleSet imitator(f, class_probabilities(f, log_count, theta), demos.names());
  return {theta, std::move(imitator), gap, it, converged};
}

}  // namespace psd::algo
