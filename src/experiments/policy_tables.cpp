#include "policy_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/stats/stats.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/experiments/demonstration_statistics.hpp"

namespace psd::experiments {

namespace {

SampleSet scaled(const SampleSet& s, const Vector& inverse_sigma) {
  return SampleSet(s.features() * inverse_sigma.asDiagonal(), s.weights(), s.names());
}

}  // namespace

Vector range_tolerance(const SampleSet& set, double relative) {
  if (relative == 0) return Vector();
  const Matrix& f = set.features();
  return relative * (f.colwise().maxCoeff() - f.colwise().minCoeff()).transpose();
}

PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double share, const std::vector<PaperRow>& paper, double relative_tolerance) {
  PolicyRow row;
  row.method = method;
  const auto p = dominance::pareto_dominance(samples, demos, Sense::kCost, range_tolerance(demos, relative_tolerance));
  const auto d = dominance::dominance_rate(samples, demos, thetas, Sense::kCost);
  row.pareto_min = p.min;
  row.pareto_avg = p.avg;
  row.pareto_max = p.max;
  row.weak_rate = d.rate;
  row.strict_rate = d.strict_rate;
  // the same weights on features in units of the withheld demonstrations' spread
  const Vector inverse_sigma = feature_standard_deviation(demos).cwiseMax(1e-12).cwiseInverse();
  row.strict_rate_standardized =
      dominance::dominance_rate(scaled(samples, inverse_sigma), scaled(demos, inverse_sigma), thetas, Sense::kCost).strict_rate;
  for (int k = 0; k < demos.num_features(); ++k)
    row.first_order.push_back(
        dominance::stochastic_dominance(samples, demos, Vector::Unit(demos.num_features(), k), Sense::kCost).strict ? 1.0 : 0.0);
  row.sd.first_order.assign(row.first_order.size(), 0.0);
  row.mode_share = share;
  for (const auto& pr : paper)
    if (method == to_string(pr.method)) {
      row.paper_min = pr.min;
      row.paper_avg = pr.avg;
      row.paper_max = pr.max;
      row.paper_stochastic = pr.stochastic;
    }
  return row;
}

std::vector<PolicyRow> table2_rows(const env::Environment& env, const Demonstrations& training,
                                   const Demonstrations& withheld,
                                   const std::vector<std::pair<std::string, const std::vector<env::Trajectory>*>>& learners,
                                   const Matrix& thetas,
                                   const std::function<double(const std::vector<env::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper, const EvaluationOptions& evaluation) {
  const SampleSet train = env::feature_set(env, training.trajectories);
  const SampleSet test = evaluation.scoring == Scoring::kWithheld ? env::feature_set(env, withheld.trajectories) : train;
  const double tol = evaluation.pareto_tolerance;
  std::vector<PolicyRow> rows{
      evaluate_samples(to_string(Learner::kDemonstrations), train, test, thetas, share(training.trajectories), paper, tol)};
  if (evaluation.scoring == Scoring::kTrainingLeaveOneOut || evaluation.demo_row == DemoRow::kLeaveOneOut) {
    const auto loo = dominance::leave_one_out_pareto_dominance(train, Sense::kCost, range_tolerance(train, tol));
    rows[0].pareto_min = loo.min;
    rows[0].pareto_avg = loo.avg;
    rows[0].pareto_max = loo.max;
  }
  for (const auto& [name, trajectories] : learners)
    rows.push_back(evaluate_samples(name, env::feature_set(env, *trajectories), test, thetas, share(*trajectories), paper, tol));
  return rows;
}

namespace {

// the numbers of a PolicyStats in a fixed order, and back
std::vector<double> flatten(const PolicyStats& s) {
  std::vector<double> v{s.pareto_min, s.pareto_avg, s.pareto_max, s.weak_rate, s.strict_rate, s.strict_rate_standardized,
                        s.mode_share};
  v.insert(v.end(), s.first_order.begin(), s.first_order.end());
  return v;
}

PolicyStats unflatten(const std::vector<double>& v) {
  PolicyStats s;
  s.pareto_min = v[0], s.pareto_avg = v[1], s.pareto_max = v[2], s.weak_rate = v[3], s.strict_rate = v[4];
  s.strict_rate_standardized = v[5], s.mode_share = v[6];
  s.first_order.assign(v.begin() + 7, v.end());
  return s;
}

}  // namespace

std::vector<PolicyRow> mean_over_seeds(const std::vector<std::vector<PolicyRow>>& per_seed) {
  if (per_seed.empty()) throw InvalidArgument("mean_over_seeds: no seeds");
  std::vector<PolicyRow> out = per_seed.front();
  const double n = static_cast<double>(per_seed.size());
  for (std::size_t r = 0; r < out.size(); ++r) {
    std::vector<double> mean = flatten(out[r]);
    std::fill(mean.begin(), mean.end(), 0.0);
    std::vector<double> square = mean;
    for (const auto& table : per_seed) {
      if (table.size() != out.size() || table[r].method != out[r].method)
        throw InvalidArgument("mean_over_seeds: the seeds' tables list different methods");
      const std::vector<double> v = flatten(table[r]);
      for (std::size_t c = 0; c < v.size(); ++c) mean[c] += v[c] / n;
    }
    for (const auto& table : per_seed) {
      const std::vector<double> v = flatten(table[r]);
      for (std::size_t c = 0; c < v.size(); ++c) square[c] += (v[c] - mean[c]) * (v[c] - mean[c]) / n;
    }
    for (double& s : square) s = std::sqrt(s);
    std::vector<double> median(mean.size()), iqm(mean.size()), low(mean.size()), high(mean.size());
    for (std::size_t c = 0; c < mean.size(); ++c) {
      Vector column(static_cast<Eigen::Index>(per_seed.size()));
      for (std::size_t t = 0; t < per_seed.size(); ++t) column[static_cast<Eigen::Index>(t)] = flatten(per_seed[t][r])[c];
      median[c] = stats::median(column);
      iqm[c] = stats::iqm(column);
      low[c] = column.minCoeff();
      high[c] = column.maxCoeff();
    }
    static_cast<PolicyStats&>(out[r]) = unflatten(mean);
    out[r].sd = unflatten(square);
    out[r].median = unflatten(median);
    out[r].iqm = unflatten(iqm);
    out[r].low = unflatten(low);
    out[r].high = unflatten(high);
    out[r].seeds = static_cast<int>(per_seed.size());
  }
  return out;
}

namespace {

// a paper value, or a dash (Markdown) / empty field (CSV) where the paper has none
std::string paper(double v, bool csv) { return std::isnan(v) ? (csv ? "" : "—") : fmt::format("{:.3f}", v); }

}  // namespace

std::string mean_sd_cell(double mean, double sd, int seeds, int digits) {
  return seeds > 1 ? fmt::format("{:.{}f} ± {:.{}f}", mean, digits, sd, digits) : fmt::format("{:.{}f}", mean, digits);
}

bool bimodal(const PolicyRow& row, double PolicyStats::*field) {
  return row.seeds > 1 && row.low.*field <= kBimodalLow && row.high.*field >= kBimodalHigh;
}

std::string seeds_cell(const PolicyRow& row, double PolicyStats::*field, int digits) {
  std::string cell = mean_sd_cell(row.*field, row.sd.*field, row.seeds, digits);
  if (bimodal(row, field))
    cell += fmt::format(" (median {:.{}f}, IQM {:.{}f})", row.median.*field, digits, row.iqm.*field, digits);
  return cell;
}

std::string table_markdown(const std::vector<PolicyRow>& rows, const std::vector<std::string>& features,
                           const std::string& share_label) {
  std::string md = "| Policy | Pareto min | avg | max | stochastic (weak) | strict | strict, standardised θ | first-order per feature (" +
                   fmt::format("{}", fmt::join(features, ", ")) + ") | " + share_label +
                   " | paper min | paper avg | paper max | paper stochastic |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    std::vector<std::string> fo;
    for (std::size_t k = 0; k < r.first_order.size(); ++k) fo.push_back(fmt::format("{:.2f}", r.first_order[k]));
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.method,
                      seeds_cell(r, &PolicyStats::pareto_min), seeds_cell(r, &PolicyStats::pareto_avg),
                      seeds_cell(r, &PolicyStats::pareto_max), seeds_cell(r, &PolicyStats::weak_rate),
                      seeds_cell(r, &PolicyStats::strict_rate), seeds_cell(r, &PolicyStats::strict_rate_standardized),
                      fmt::join(fo, " / "), seeds_cell(r, &PolicyStats::mode_share, 2), paper(r.paper_min, false),
                      paper(r.paper_avg, false), paper(r.paper_max, false), paper(r.paper_stochastic, false));
  }
  return md;
}

std::string table_csv(const std::vector<PolicyRow>& rows, const std::vector<std::string>& features,
                      const std::string& share_column, const std::string& reading) {
  std::vector<std::string> columns{"pareto_min", "pareto_avg", "pareto_max", "stochastic_rate", "strict_rate",
                                   "strict_rate_standardized", share_column};
  for (const auto& f : features) columns.push_back("first_order_" + f);
  std::ostringstream t;
  t << "method";
  for (const auto& c : columns) t << "," << c;
  for (const auto& c : columns) t << "," << c << "_sd";
  t << ",seeds,paper_pareto_min,paper_pareto_avg,paper_pareto_max,paper_stochastic,reading\n";
  for (const auto& r : rows) {
    t << r.method;
    for (double v : flatten(r)) t << fmt::format(",{:.6f}", v);
    for (double v : flatten(r.sd)) t << fmt::format(",{:.6f}", v);
    t << fmt::format(",{},{},{},{},{},{}\n", r.seeds, paper(r.paper_min, true), paper(r.paper_avg, true), paper(r.paper_max, true),
                     paper(r.paper_stochastic, true), reading);
  }
  return t.str();
}

}  // namespace psd::experiments
