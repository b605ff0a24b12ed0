#pragma once
// Statistics over seeds, as rliable recommends for RL results (Agarwal et
// al. 2021, "Deep RL at the Edge of the Statistical Precipice"): point
// estimates (mean, median, interquartile mean), percentile-bootstrap
// intervals (stratified over tasks), paired intervals of per-seed
// differences, the probability of improvement (the Mann-Whitney statistic),
// exact small-sample tests (sign test, Wilcoxon signed-rank) and Holm's
// correction. Table 2's claims are judged with them (docs/statistics.md);
// psd aggregate and psd.stats give them to users. Every random choice comes
// from BootstrapOptions::seed (resample b from Rng::child(seed, b)), so an
// interval is the same whatever the thread count.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "psd/core/types.hpp"

namespace psd::stats {

// Sample mean; InvalidArgument for an empty sample (as for every function here).
double mean(const Vector& x);
// Median (the mean of the two middle values for even n).
double median(const Vector& x);
// Interquartile mean: the mean of x after floor(n / 4) values are cut from
// each end of the sorted sample (scipy.stats.trim_mean(x, 0.25), rliable's IQM).
double iqm(const Vector& x);

// A statistic by name: mean, median, iqm.
enum class Statistic { kMean, kMedian, kIqm };
std::string to_string(Statistic s);
// "mean" | "median" | "iqm"; InvalidArgument naming the three otherwise.
Statistic parse_statistic(std::string_view text);
double compute(Statistic s, const Vector& x);
// Any statistic of a sample (a user's own, from Python).
using StatisticFunction = std::function<double(const Vector&)>;
StatisticFunction function_of(Statistic s);

struct BootstrapOptions {
  double confidence = 0.95;  // two-sided level in (0, 1): the interval cuts (1 - confidence) / 2 from each tail
  int n_resamples = 10000;   // bootstrap resamples, >= 100
  std::uint64_t seed = 0;    // resample b draws from Rng::child(seed, b)
  int jobs = 0;              // threads (0: the cores); the interval does not depend on it
  void validate() const;     // InvalidArgument naming the field
};

// An estimate with its interval.
struct Interval {
  double estimate = 0;  // the statistic of the data themselves
  double low = 0, high = 0;  // the percentile-bootstrap interval (linear interpolation between order statistics, as numpy)
  double confidence = 0;
  int n = 0;  // observations (over all tasks)
};

// The q-quantile (q in [0, 1]) of an ascending sorted, non-empty sample, by
// linear interpolation between order statistics (numpy's default).
double quantile_sorted(const std::vector<double>& sorted, double q);

// The bootstrap distribution itself: statistic(resample b) for b = 0 ..
// n_resamples - 1, resample b drawn from Rng::child(seed, b), in that order
// (what bootstrap_ci takes its quantiles of).
std::vector<double> bootstrap_distribution(const Vector& x, const StatisticFunction& statistic, const BootstrapOptions& options = {});

// Percentile bootstrap of statistic(x): x resampled with replacement
// n_resamples times. O(n_resamples * cost of the statistic).
Interval bootstrap_ci(const Vector& x, const StatisticFunction& statistic, const BootstrapOptions& options = {});
// Stratified over tasks: each task's sample is resampled within itself and
// the statistic is taken of all tasks' resamples pooled (rliable's
// stratified bootstrap of an aggregate across tasks).
Interval bootstrap_ci(const std::vector<Vector>& tasks, const StatisticFunction& statistic, const BootstrapOptions& options = {});

// The statistic of the per-seed differences x - y (paired: the same seeds,
// x.size() == y.size()), with the bootstrap interval of that statistic.
Interval paired_ci(const Vector& x, const Vector& y, const StatisticFunction& statistic, const BootstrapOptions& options = {});

// P(X > Y) + P(X = Y) / 2 for X drawn from x and Y from y: the Mann-Whitney U
// statistic of x over y divided by n m. O(n m).
double probability_of_improvement(const Vector& x, const Vector& y);
// with its interval: x and y resampled independently
Interval probability_of_improvement_ci(const Vector& x, const Vector& y, const BootstrapOptions& options = {});

struct TestResult {
  double statistic = 0;  // sign test: the positive differences; Wilcoxon: min(W+, W-)
  double p_value = 1;    // two-sided, exact
  int n = 0;             // the non-zero differences used
};
// Exact two-sided sign test of the median difference being zero: zero
// differences dropped, K ~ Binomial(n, 1/2), p = min(1, 2 min(P(K <= k), P(K >= k))).
TestResult sign_test(const Vector& differences);
// Exact two-sided Wilcoxon signed-rank test: zeros dropped, ties given their
// average rank, the null distribution of W+ counted over all 2^n sign
// assignments (n <= 30; InvalidArgument above: use an interval there).
TestResult wilcoxon(const Vector& differences);

// Holm's step-down adjustment of m p-values, in their given order:
// adjusted_(i) = max over j <= i of min(1, (m - j + 1) p_(j)) in increasing order of p.
std::vector<double> holm(const std::vector<double>& p_values);

}  // namespace psd::stats
