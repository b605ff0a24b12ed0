#include "psd/experiments/table2_claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "psd/core/error.hpp"
#include "psd/stats/stats.hpp"

namespace psd::experiments {

const char* to_string(Learner learner) {
  switch (learner) {
    case Learner::kDemonstrations: return "Demonstrations";
    case Learner::kBehaviorCloning: return "Behavior Cloning";
    case Learner::kGail: return "GAIL";
    case Learner::kRail: return "RAIL";
    case Learner::kInfoGail: return "InfoGAIL*";
    case Learner::kPsd: return "PSD";
    case Learner::kPsdAlpha: return "PSD-alpha*";
    case Learner::kSubdominance: return "Subdominance minimisation";
    case Learner::kPsdAlphaDescent: return "PSD-alpha* (ablation: alpha descent)";
    case Learner::kPsdNoisy: return "PSD (noisy demos)";
    case Learner::kBehaviorCloningNoisy: return "Behavior Cloning (noisy demos)";
  }
  return "?";
}

const PolicyRow& find_row(const std::vector<PolicyRow>& table, const std::string& method) {
  for (const auto& r : table)
    if (r.method == method) return r;
  throw InvalidArgument("Table 2 has no row '" + method + "'");
}

double strict_rate(const PolicyStats& row, FeatureScale theta_features) {
  return theta_features == FeatureScale::kRaw ? row.strict_rate : row.strict_rate_standardized;
}

const std::vector<std::string>& table2_claim_names() {
  static const std::vector<std::string> names{"psd-min-above-baselines", "psd-avg-above-baselines", "psd-strict-above-baselines",
                                              "alpha-at-least-psd",      "psd-modes-in-proportion", "subdominance-one-mode"};
  return names;
}

std::vector<Claim> table2_claims(const std::vector<PolicyRow>& table, FeatureScale theta_features, const std::string& share_name) {
  const PolicyRow &demo = find_row(table, Learner::kDemonstrations), &psd = find_row(table, Learner::kPsd),
                  &alpha = find_row(table, Learner::kPsdAlpha), &sub = find_row(table, Learner::kSubdominance);
  const std::vector<const PolicyRow*> baselines{&find_row(table, Learner::kBehaviorCloning), &find_row(table, Learner::kGail),
                                                &find_row(table, Learner::kRail), &find_row(table, Learner::kInfoGail)};
  const auto strict = [&](const PolicyRow& r) { return strict_rate(r, theta_features); };
  // the best baseline on a column, with its name
  const auto best = [&](auto column) {
    const PolicyRow* b = *std::max_element(baselines.begin(), baselines.end(),
                                           [&](const PolicyRow* x, const PolicyRow* y) { return column(*x) < column(*y); });
    return std::pair<double, std::string>{column(*b), b->method};
  };
  const auto [min_b, min_name] = best([](const PolicyRow& r) { return r.pareto_min; });
  const auto [avg_b, avg_name] = best([](const PolicyRow& r) { return r.pareto_avg; });
  const auto [strict_b, strict_name] = best(strict);
  const auto& n = table2_claim_names();
  const std::string strict_kind = theta_features == FeatureScale::kRaw ? "strict rate" : "strict rate (standardised theta)";
  std::vector<Claim> c;
  c.push_back({fmt::format("PSD's minimum Pareto dominance is above zero and above every baseline's ({:.3f}; best baseline {} "
                           "{:.3f})", psd.pareto_min, min_name, min_b),
               psd.pareto_min > 0 && psd.pareto_min > min_b, n[0]});
  c.push_back({fmt::format("PSD's average Pareto dominance is at least every baseline's ({:.3f}; best baseline {} {:.3f})",
                           psd.pareto_avg, avg_name, avg_b),
               psd.pareto_avg >= avg_b, n[1]});
  c.push_back({fmt::format("PSD's {} is at least every baseline's ({:.3f}; best baseline {} {:.3f})", strict_kind, strict(psd),
                           strict_name, strict_b),
               strict(psd) >= strict_b, n[2]});
  c.push_back({fmt::format("PSD-alpha* is at least PSD on minimum and average Pareto dominance and the {} ({:.3f} / {:.3f} / "
                           "{:.3f} vs {:.3f} / {:.3f} / {:.3f})", strict_kind, alpha.pareto_min, alpha.pareto_avg, strict(alpha),
                           psd.pareto_min, psd.pareto_avg, strict(psd)),
               alpha.pareto_min >= psd.pareto_min && alpha.pareto_avg >= psd.pareto_avg && strict(alpha) >= strict(psd), n[3]});
  c.push_back({fmt::format("PSD keeps the demonstrated modes in proportion ({} {:.2f}; the demonstrations {:.2f}; within 0.1)",
                           share_name, psd.mode_share, demo.mode_share),
               std::abs(psd.mode_share - demo.mode_share) <= 0.1, n[4]});
  c.push_back({fmt::format("Subdominance minimisation keeps one mode ({} {:.2f}) and is below PSD on minimum Pareto dominance "
                           "({:.3f} vs {:.3f})", share_name, sub.mode_share, sub.pareto_min, psd.pareto_min),
               (sub.mode_share < 0.1 || sub.mode_share > 0.9) && sub.pareto_min < psd.pareto_min, n[5]});
  return c;
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kFails: return "fails";
    case Verdict::kUndecided: return "undecided";
  }
  return "?";
}

namespace {

constexpr double kAlpha = 0.05;
constexpr int kResamples = 10000;
constexpr double kParetoMargin = 0.01, kStrictMargin = 0.02, kShareMargin = 0.1;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// One comparison: the per-seed differences d of a claim's learner against a
// competitor on a metric, and the bootstrap of their mean.
struct Comparison {
  std::string competitor;  // "GAIL", "zero", "PSD (strict rate)"
  Vector d;
  std::vector<double> means;  // the resampled means, sorted
  double mean = 0;
};

Comparison compare(const std::string& claim, const std::string& competitor, const Vector& d) {
  Comparison c{competitor, d, {}, d.mean()};
  // the resampled means (psd::stats' bootstrap, as paired_ci takes it), seeded by the claim and competitor
  stats::BootstrapOptions o;
  o.n_resamples = kResamples;
  o.seed = fnv1a(claim + "/" + competitor);
  c.means = stats::bootstrap_distribution(d, stats::function_of(stats::Statistic::kMean), o);
  std::sort(c.means.begin(), c.means.end());
  return c;
}

// the q-quantile of the sorted means
double quantile(const std::vector<double>& v, double q) { return stats::quantile_sorted(v, q); }

// (1 + #{means on the wrong side}) / (B + 1): above `bound` (support) or below it (contradiction)
double p_above(const Comparison& c, double bound) {
  const auto wrong = std::upper_bound(c.means.begin(), c.means.end(), bound) - c.means.begin();
  return (1.0 + static_cast<double>(wrong)) / (kResamples + 1.0);
}
double p_below(const Comparison& c, double bound) {
  const auto wrong = c.means.end() - std::lower_bound(c.means.begin(), c.means.end(), bound);
  return (1.0 + static_cast<double>(wrong)) / (kResamples + 1.0);
}

ClaimVerdict named(const std::string& name, const std::string& text) {
  ClaimVerdict v;
  v.name = name;
  v.text = text;
  return v;
}

ClaimVerdict with_binding(ClaimVerdict v, const Comparison& c) {
  v.competitor = c.competitor;
  v.estimate = c.mean;
  v.ci_low = quantile(c.means, kAlpha);
  v.ci_high = quantile(c.means, 1 - kAlpha);
  v.seeds = static_cast<int>(c.d.size());
  return v;
}

// Holm over one-sided hypotheses "mean(d) > support" for every comparison:
// holds when all are supported, fails when some "mean(d) < contradict" is,
// undecided otherwise; the binding comparison is the least supported one
// (for a failure, the most contradicted)
ClaimVerdict judge(ClaimVerdict v, const std::vector<Comparison>& cs, double support, double contradict) {
  std::vector<double> ps, pc;
  for (const Comparison& c : cs) {
    ps.push_back(p_above(c, support));
    pc.push_back(p_below(c, contradict));
  }
  const std::vector<double> as = stats::holm(ps), ac = stats::holm(pc);
  // the least supported comparison (ties: the lowest lower bound) and the most contradicted (ties: the lowest upper bound)
  std::size_t weakest = 0, worst = 0;
  for (std::size_t i = 1; i < cs.size(); ++i) {
    if (as[i] > as[weakest] || (as[i] == as[weakest] && quantile(cs[i].means, kAlpha) < quantile(cs[weakest].means, kAlpha)))
      weakest = i;
    if (ac[i] < ac[worst] || (ac[i] == ac[worst] && quantile(cs[i].means, 1 - kAlpha) < quantile(cs[worst].means, 1 - kAlpha)))
      worst = i;
  }
  if (as[weakest] <= kAlpha) v.verdict = Verdict::kHolds;
  else if (ac[worst] <= kAlpha) v.verdict = Verdict::kFails;
  else v.verdict = Verdict::kUndecided;
  return with_binding(v, cs[v.verdict == Verdict::kFails ? worst : weakest]);
}

Vector column(const std::vector<std::vector<PolicyRow>>& per_seed, const std::string& method,
              const std::function<double(const PolicyRow&)>& metric) {
  Vector out(static_cast<Eigen::Index>(per_seed.size()));
  for (std::size_t s = 0; s < per_seed.size(); ++s) out[static_cast<Eigen::Index>(s)] = metric(find_row(per_seed[s], method));
  return out;
}

}  // namespace

std::vector<ClaimVerdict> table2_verdicts(const std::vector<std::vector<PolicyRow>>& per_seed, FeatureScale theta_features,
                                          const std::string& share_name) {
  if (per_seed.empty()) throw InvalidArgument("table2_verdicts: no seeds");
  const std::string psd = to_string(Learner::kPsd), alpha = to_string(Learner::kPsdAlpha), demos = to_string(Learner::kDemonstrations),
                    sub = to_string(Learner::kSubdominance);
  const std::vector<std::string> baselines{to_string(Learner::kBehaviorCloning), to_string(Learner::kGail), to_string(Learner::kRail),
                                           to_string(Learner::kInfoGail)};
  const auto pmin = [](const PolicyRow& r) { return r.pareto_min; };
  const auto pavg = [](const PolicyRow& r) { return r.pareto_avg; };
  const auto strict = [theta_features](const PolicyRow& r) { return strict_rate(r, theta_features); };
  const auto share = [](const PolicyRow& r) { return r.mode_share; };
  const auto& n = table2_claim_names();
  const std::string strict_kind = theta_features == FeatureScale::kRaw ? "strict rate" : "strict rate (standardised theta)";
  // PSD against every baseline (and, for the minimum, zero) on a metric
  const auto against_baselines = [&](const std::string& claim, const std::function<double(const PolicyRow&)>& metric, bool zero) {
    std::vector<Comparison> cs;
    const Vector mine = column(per_seed, psd, metric);
    if (zero) cs.push_back(compare(claim, "zero", mine));
    for (const auto& b : baselines) cs.push_back(compare(claim, b, Vector(mine - column(per_seed, b, metric))));
    return cs;
  };
  std::vector<ClaimVerdict> out;
  out.push_back(judge(named(n[0], "PSD's minimum Pareto dominance is above zero and above every baseline's"),
                      against_baselines(n[0], pmin, true), kParetoMargin, -kParetoMargin));
  out.push_back(judge(named(n[1], "PSD's average Pareto dominance is at least every baseline's"), against_baselines(n[1], pavg, false),
                      -kParetoMargin, -kParetoMargin));
  out.push_back(judge(named(n[2], "PSD's " + strict_kind + " is at least every baseline's"), against_baselines(n[2], strict, false),
                      -kStrictMargin, -kStrictMargin));
  {  // PSD-alpha* at least PSD on three metrics: the margins differ, so each comparison is shifted to a common bound of 0
    std::vector<Comparison> cs;
    for (const auto& [metric, fn, margin] :
         std::vector<std::tuple<std::string, std::function<double(const PolicyRow&)>, double>>{
             {"minimum", pmin, kParetoMargin}, {"average", pavg, kParetoMargin}, {strict_kind, strict, kStrictMargin}})
      cs.push_back(compare(n[3], "PSD (" + metric + ")",
                           Vector(column(per_seed, alpha, fn).array() - column(per_seed, psd, fn).array() + margin)));
    ClaimVerdict v = judge(named(n[3], "PSD-alpha* is at least PSD on minimum and average Pareto dominance and the " + strict_kind), cs, 0, 0);
    // report the binding comparison unshifted
    const double shift = v.competitor == "PSD (" + strict_kind + ")" ? kStrictMargin : kParetoMargin;
    v.estimate -= shift;
    v.ci_low -= shift;
    v.ci_high -= shift;
    out.push_back(v);
  }
  {  // equivalence: the 90 % interval of PSD's share minus the demonstrations' inside [-0.1, 0.1]
    const Comparison c = compare(n[4], demos, Vector(column(per_seed, psd, share) - column(per_seed, demos, share)));
    ClaimVerdict v = with_binding(named(n[4], "PSD keeps the demonstrated modes in proportion (" + share_name + " within 0.1 of the "
                                         "demonstrations')"), c);
    v.verdict = v.ci_low > -kShareMargin && v.ci_high < kShareMargin ? Verdict::kHolds
                : v.ci_low > kShareMargin || v.ci_high < -kShareMargin ? Verdict::kFails
                                                                      : Verdict::kUndecided;
    out.push_back(v);
  }
  {  // one mode (the share's interval near 0 or 1) and a minimum below PSD's
    const Comparison c = compare(n[5], "its share", column(per_seed, sub, share));
    const double lo = quantile(c.means, kAlpha), hi = quantile(c.means, 1 - kAlpha);
    const Verdict one_mode = hi < 0.1 || lo > 0.9 ? Verdict::kHolds : lo >= 0.1 && hi <= 0.9 ? Verdict::kFails : Verdict::kUndecided;
    const ClaimVerdict below = judge(named(n[5], ""), {compare(n[5], sub, Vector(column(per_seed, psd, pmin) - column(per_seed, sub, pmin)))},
                                     kParetoMargin, -kParetoMargin);
    // the binding part: the share unless it holds, then PSD's minimum against subdominance minimisation's
    ClaimVerdict v = one_mode == Verdict::kHolds ? below : with_binding(named(n[5], ""), c);
    v.text = "Subdominance minimisation keeps one mode (" + share_name + " below 0.1 or above 0.9) and is below PSD on minimum "
             "Pareto dominance";
    v.verdict = one_mode == Verdict::kFails || below.verdict == Verdict::kFails ? Verdict::kFails
                : one_mode == Verdict::kHolds && below.verdict == Verdict::kHolds ? Verdict::kHolds
                                                                                   : Verdict::kUndecided;
    out.push_back(v);
  }
  // docs/statistics.md: below 5 paired seeds no test reaches alpha = 0.05
  if (per_seed.size() < static_cast<std::size_t>(kMinVerdictSeeds))
    for (ClaimVerdict& v : out) v.verdict = Verdict::kUndecided;
  return out;
}

std::string verdicts_csv(const std::vector<ClaimVerdict>& verdicts) {
  std::string t = "claim,verdict,estimate,ci_low,ci_high,competitor,seeds\n";
  for (const ClaimVerdict& v : verdicts)
    t += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{},{}\n", v.name, to_string(v.verdict), v.estimate, v.ci_low, v.ci_high,
                     v.competitor, v.seeds);
  return t;
}

}  // namespace psd::experiments
