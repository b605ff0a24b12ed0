#include "psd/algo/common/psd_signal.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/core/simplex.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::algo {

std::string to_string(PsdSignal s) {
  switch (s) {
    case PsdSignal::kDemoNormalization: return "demo-normalization";
    case PsdSignal::kWeightedBestMatch: return "weighted-best-match";
    case PsdSignal::kAverageSubdominance: return "average-subdominance";
    case PsdSignal::kDemoNormalizationSum: return "demo-normalization-sum";
  }
  return "unknown";
}

PsdSignal parse_psd_signal(std::string_view text) {
  if (text == "demo-normalization") return PsdSignal::kDemoNormalization;
  if (text == "weighted-best-match") return PsdSignal::kWeightedBestMatch;
  if (text == "average-subdominance") return PsdSignal::kAverageSubdominance;
  if (text == "demo-normalization-sum") return PsdSignal::kDemoNormalizationSum;
  throw InvalidArgument("signal must be 'demo-normalization', 'weighted-best-match', 'average-subdominance' or "
                        "'demo-normalization-sum', got '" +
                        std::string(text) + "'");
}

Vector psd_signal(const Matrix& gamma, const Matrix& cost, PsdSignal signal) {
  if (gamma.rows() != cost.rows() || gamma.cols() != cost.cols()) throw InvalidArgument("psd_signal: gamma and cost differ in shape");
  const Eigen::Index n = gamma.rows(), m = gamma.cols();
  Vector a = Vector::Zero(n);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double mass = gamma.col(j).sum();
    const double matched = gamma.col(j).dot(cost.col(j));  // sum_i gamma_ij C_ij
    if (signal == PsdSignal::kDemoNormalizationSum) {  // eq. (10) as printed
      for (Eigen::Index i = 0; i < n; ++i) a[i] += gamma(i, j) * (cost(i, j) - matched);
    } else if (signal != PsdSignal::kWeightedBestMatch) {  // eq. (10), also for the independent coupling
      const double mean = mass > 0 ? matched / mass : 0.0;
      for (Eigen::Index i = 0; i < n; ++i) a[i] += gamma(i, j) * (cost(i, j) - mean);
    } else {
      Eigen::Index best = 0;
      cost.col(j).minCoeff(&best);
      for (Eigen::Index i = 0; i < n; ++i) a[i] += gamma(i, j) * cost(i, j);
      a[best] -= matched;
    }
  }
  return a;
}

void PsdStepOptions::validate(int num_features) const {
  dominance::validate_alpha_beta(alpha.size() ? alpha : Vector::Ones(num_features), margin, num_features);
  if (!(lambda > 0) || !std::isfinite(lambda)) throw InvalidArgument(fmt::format("lambda must be > 0 and finite, got {}", lambda));
}

PsdStep psd_step(const SampleSet& rollouts, const SampleSet& demos, const PsdStepOptions& options) {
  require_same_features(rollouts, demos);
  options.validate(demos.num_features());
  const Vector alpha = options.alpha.size() ? options.alpha : Vector::Ones(demos.num_features());
  PsdStep step;
  if (options.signal == PsdSignal::kAverageSubdominance) {
    step.cost = dominance::subdominance_matrix(rollouts, demos, alpha, options.margin, Sense::kCost);
    // subdominance minimisation: every rollout against every demonstration
    Matrix independent = rollouts.weights() * demos.weights().transpose();
    step.match.value = step.match.objective = (independent.array() * step.cost.array()).sum();
    step.match.plan = dominance::Plan(std::move(independent));
  } else {
    dominance::MatchOptions m;
    m.solver = dominance::MatchSolver::kQuadratic;
    m.reg = options.lambda;
    m.alpha = alpha;
    m.margin = options.margin;
    m.sense = Sense::kCost;
    step.match = dominance::match(rollouts, demos, m);
    step.cost = std::move(step.match.cost);  // the cost the matching solved on, computed once
  }
  step.signal = psd_signal(step.match.plan.dense_storage(), step.cost, options.signal);
  return step;
}

Vector project_alpha(const Vector& alpha, double floor) {
  const auto k = alpha.size();
  const double mass = 1.0 - floor * static_cast<double>(k);
  if (mass < 0) throw InvalidArgument("project_alpha: floor * K exceeds 1");
  // project alpha - floor onto the simplex of total `mass`
  const Vector shifted = alpha.array() - floor;
  Vector out(k);
  std::vector<double> scratch;
  project_to_simplex(shifted.data(), static_cast<int>(k), mass, out.data(), scratch);
  out.array() += floor;
  return out;
}

}  // namespace psd::algo
