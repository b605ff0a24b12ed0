#include "psd/experiments/demonstration_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"

namespace psd::experiments {

Vector feature_standard_deviation(const SampleSet& set) {
  const Matrix& f = set.features();
  const Vector& w = set.weights();
  const Vector mean = f.transpose() * w;
  Vector sd(f.cols());
  for (Eigen::Index k = 0; k < f.cols(); ++k) sd[k] = std::sqrt(w.dot((f.col(k).array() - mean[k]).square().matrix()));
  return sd;
}

namespace {

double pearson(const Vector& x, const Vector& y) {
  const Vector dx = x.array() - x.mean(), dy = y.array() - y.mean();
  const double d = std::sqrt(dx.squaredNorm() * dy.squaredNorm());
  return d > 0 ? dx.dot(dy) / d : 0.0;
}

}  // namespace

DemonstrationStatistics demonstration_statistics(const SampleSet& training, const std::vector<std::string>& labels,
                                                 const SampleSet& withheld) {
  if (static_cast<int>(labels.size()) != training.size())
    throw InvalidArgument("demonstration_statistics: one label per training demonstration needed");
  DemonstrationStatistics out;
  const auto p = dominance::pareto_dominance(training, withheld, Sense::kCost);
  out.pareto_min = p.min;
  out.pareto_avg = p.avg;
  out.pareto_max = p.max;
  const Matrix& f = training.features();
  const auto k = f.cols();
  for (const auto& l : labels)
    if (std::find(out.modes.begin(), out.modes.end(), l) == out.modes.end()) out.modes.push_back(l);
  for (const auto& mode : out.modes) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < f.rows(); ++i)
      if (labels[static_cast<std::size_t>(i)] == mode) rows.push_back(i);
    const Matrix m = f(rows, Eigen::all);
    double sum = 0;
    int pairs = 0;
    for (Eigen::Index a = 0; a < k; ++a)
      for (Eigen::Index b = a + 1; b < k; ++b, ++pairs) sum += pearson(m.col(a), m.col(b));
    out.correlation.push_back(pairs ? sum / pairs : 0.0);
    int free = 0;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      bool dominated = false;
      for (Eigen::Index j = 0; j < m.rows() && !dominated; ++j)
        dominated = j != i && (m.row(j).array() <= m.row(i).array()).all() && (m.row(j).array() < m.row(i).array()).any();
      free += dominated ? 0 : 1;
    }
    out.undominated.push_back(static_cast<double>(free) / static_cast<double>(m.rows()));
  }
  return out;
}

}  // namespace psd::experiments
