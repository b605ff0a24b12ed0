#include "psd/dominance/pareto.hpp"

#include <cmath>
#include <string>

#include "psd/core/error.hpp"

namespace psd::dominance {

namespace {
// true when x is no worse than y in every feature
bool no_worse(const Eigen::Ref<const Vector>& x, const Eigen::Ref<const Vector>& y, Sense sense) {
  for (Eigen::Index k = 0; k < x.size(); ++k)
    if (sense == Sense::kCost ? x[k] > y[k] : x[k] < y[k]) return false;
  return true;
}

// the same within a tolerance per feature (x may be worse by up to tol_k)
bool no_worse_within(const Eigen::Ref<const Vector>& x, const Eigen::Ref<const Vector>& y, Sense sense, const Vector& tol) {
  for (Eigen::Index k = 0; k < x.size(); ++k)
    if (sense == Sense::kCost ? x[k] > y[k] + tol[k] : x[k] < y[k] - tol[k]) return false;
  return true;
}

void validate_tolerance(const Vector& tolerance, int num_features) {
  if (tolerance.size() == 0) return;
  if (tolerance.size() != num_features)
    throw InvalidArgument("pareto tolerance: " + std::to_string(tolerance.size()) + " entries for " + std::to_string(num_features) +
                          " features");
  for (Eigen::Index k = 0; k < tolerance.size(); ++k)
    if (!std::isfinite(tolerance[k]) || tolerance[k] < 0)
      throw InvalidArgument("pareto tolerance[" + std::to_string(k) + "] must be finite and >= 0");
}
}  // namespace

ParetoDominance pareto_dominance(const SampleSet& imitator, const SampleSet& demos, Sense sense, const Vector& tolerance) {
  require_same_features(imitator, demos);
  validate_tolerance(tolerance, demos.num_features());
  const Matrix& x = imitator.features();
  const Matrix& y = demos.features();
  const auto dominates = [&](Eigen::Index i, Eigen::Index j) {
    return tolerance.size() == 0 ? no_worse(x.row(i).transpose(), y.row(j).transpose(), sense)
                                 : no_worse_within(x.row(i).transpose(), y.row(j).transpose(), sense, tolerance);
  };
  ParetoDominance out;
  out.per_demo = Vector::Zero(y.rows());
  for (Eigen::Index j = 0; j < y.rows(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      if (dominates(i, j)) out.per_demo[j] += imitator.weights()[i];
  out.min = out.per_demo.minCoeff();
  out.max = out.per_demo.maxCoeff();
  out.avg = out.per_demo.dot(demos.weights());
  return out;
}

ParetoDominance leave_one_out_pareto_dominance(const SampleSet& set, Sense sense, const Vector& tolerance) {
  const Matrix& f = set.features();
  const Vector& w = set.weights();
  if (f.rows() < 2) throw InvalidArgument("leave_one_out_pareto_dominance: needs at least two rows");
  validate_tolerance(tolerance, set.num_features());
  ParetoDominance out;
  out.per_demo = Vector::Zero(f.rows());
  for (Eigen::Index j = 0; j < f.rows(); ++j) {
    double others = 0;
    for (Eigen::Index i = 0; i < f.rows(); ++i) {
      if (i == j) continue;
      others += w[i];
      const bool dominates = tolerance.size() == 0 ? no_worse(f.row(i).transpose(), f.row(j).transpose(), sense)
                                                   : no_worse_within(f.row(i).transpose(), f.row(j).transpose(), sense, tolerance);
      if (dominates) out.per_demo[j] += w[i];
    }
    out.per_demo[j] = others > 0 ? out.per_demo[j] / others : 0.0;
  }
  out.min = out.per_demo.minCoeff();
  out.max = out.per_demo.maxCoeff();
  out.avg = out.per_demo.dot(w);
  return out;
}

std::vector<int> pareto_front(const SampleSet& set, Sense sense) {
  const Matrix& f = set.features();
  std::vector<int> front;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    bool dominated = false;
    for (Eigen::Index q = 0; q < f.rows() && !dominated; ++q) {
      if (q == i || !no_worse(f.row(q).transpose(), f.row(i).transpose(), sense)) continue;
      const bool identical = f.row(q) == f.row(i);
      dominated = !identical || q < i;  // strictly better somewhere, or an earlier duplicate
    }
    if (!dominated) front.push_back(static_cast<int>(i));
  }
  return front;
}

}  // namespace psd::dominance
