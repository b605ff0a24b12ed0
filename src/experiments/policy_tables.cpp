#include "policy_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "psd/dominance/pareto.hpp"
#include "psd/dominance/stochastic.hpp"

namespace psd::experiments {

PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double extra, const std::vector<PaperRow>& paper) {
  PolicyRow row{method};
  const auto p = dominance::pareto_dominance(samples, demos, Sense::kCost);
  const auto d = dominance::dominance_rate(samples, demos, thetas, Sense::kCost);
  row.pareto_min = p.min;
  row.pareto_avg = p.avg;
  row.pareto_max = p.max;
  row.dominance_rate = d.rate;
  row.strict_rate = d.strict_rate;
  row.mode_share = extra;
  for (const auto& pr : paper)
    if (method == pr.method) {
      row.paper_min = pr.min;
      row.paper_avg = pr.avg;
      row.paper_max = pr.max;
      row.paper_stochastic = pr.stochastic;
    }
  return row;
}

dominance::ParetoDominance leave_one_out_pareto(const SampleSet& demos) {
  dominance::ParetoDominance out;
  const auto n = demos.size();
  out.per_demo = Vector::Zero(n);
  const Matrix& f = demos.features();
  for (int j = 0; j < n; ++j) {
    double hit = 0, mass = 0;
    for (int i = 0; i < n; ++i) {
      if (i == j) continue;
      mass += demos.weights()[i];
      if ((f.row(i).array() <= f.row(j).array()).all()) hit += demos.weights()[i];
    }
    out.per_demo[j] = mass > 0 ? hit / mass : 0.0;
  }
  out.min = out.per_demo.minCoeff();
  out.max = out.per_demo.maxCoeff();
  out.avg = out.per_demo.dot(demos.weights());
  return out;
}

std::string progress_csv(const std::vector<algo::IterationLog>& log, const std::vector<std::string>& names) {
  std::ostringstream s;
  s << "iteration,train/objective,train/matched,train/best_objective,train/pareto_min,train/pareto_avg,ot/marginal_error";
  for (const auto& n : names) s << ",train/mean_" << n;
  for (const auto& n : names) s << ",train/alpha_" << n;
  s << ",time/rollout,time/matching,time/update\n";
  for (const auto& l : log) {
    s << fmt::format("{},{:.8g},{:.8g},{:.8g},{:.4f},{:.4f},{:.3g}", l.iteration, l.objective, l.matched,
                     l.best_objective, l.pareto_min, l.pareto_avg, l.marginal_error);
    for (Eigen::Index k = 0; k < l.mean_features.size(); ++k) s << fmt::format(",{:.6g}", l.mean_features[k]);
    for (Eigen::Index k = 0; k < l.alpha.size(); ++k) s << fmt::format(",{:.4f}", l.alpha[k]);
    s << fmt::format(",{:.6f},{:.6f},{:.6f}\n", l.rollout_seconds, l.matching_seconds, l.update_seconds);
  }
  return s.str();
}

namespace {
// a paper value, or a dash (Markdown) / empty field (CSV) where the paper has none
std::string paper(double v, bool csv) { return std::isnan(v) ? (csv ? "" : "—") : fmt::format("{:.3f}", v); }
}  // namespace

std::vector<PolicyRow> table2_rows(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                   const PolicyExperimentRollouts& r, const Matrix& thetas,
                                   const std::function<double(const std::vector<env::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper) {
  const SampleSet demo_set = env::feature_set(env, demos);
  std::vector<PolicyRow> rows{evaluate_samples("Demonstrations", demo_set, demo_set, thetas, share(demos), paper)};
  const auto loo = leave_one_out_pareto(demo_set);
  rows.back().pareto_min = loo.min;
  rows.back().pareto_avg = loo.avg;
  rows.back().pareto_max = loo.max;
  const std::pair<const char*, const std::vector<env::Trajectory>*> learners[] = {
      {"Behavior Cloning", &r.bc}, {"GAIL", &r.gail}, {"RAIL", &r.rail}, {"InfoGAIL*", &r.infogail},
      {"PSD", &r.psd}, {"PSD-alpha*", &r.psd_alpha}, {"Subdominance minimisation", &r.subdominance}};
  for (const auto& [name, trajectories] : learners)
    rows.push_back(evaluate_samples(name, env::feature_set(env, *trajectories), demo_set, thetas, share(*trajectories), paper));
  return rows;
}

std::string table_markdown(const std::vector<PolicyRow>& rows, const std::string& extra_column) {
  std::string md = "| Policy | Pareto min | avg | max | stochastic (weak) | strict | " + extra_column +
                   " | paper min | paper avg | paper max | paper stochastic |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {} | {} | {} | {} |\n", r.method,
                      r.pareto_min, r.pareto_avg, r.pareto_max, r.dominance_rate, r.strict_rate, r.mode_share,
                      paper(r.paper_min, false), paper(r.paper_avg, false), paper(r.paper_max, false),
                      paper(r.paper_stochastic, false));
  return md;
}

std::string table_csv(const std::vector<PolicyRow>& rows, const std::string& extra_column) {
  std::ostringstream t;
  t << "method,pareto_min,pareto_avg,pareto_max,stochastic_rate,strict_rate," << extra_column
    << ",paper_pareto_min,paper_pareto_avg,paper_pareto_max,paper_stochastic\n";
  for (const auto& r : rows)
    t << fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{},{},{},{}\n", r.method, r.pareto_min, r.pareto_avg,
                     r.pareto_max, r.dominance_rate, r.strict_rate, r.mode_share, paper(r.paper_min, true),
                     paper(r.paper_avg, true), paper(r.paper_max, true), paper(r.paper_stochastic, true));
  return t.str();
}

}  // namespace psd::experiments
