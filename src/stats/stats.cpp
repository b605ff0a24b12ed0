// Point estimates, percentile bootstrap, the probability of improvement,
// exact small-sample tests and Holm's correction (rliable's protocol for
// results over seeds; scipy.stats as the reference in tests).
#include "psd/stats/stats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"
#include "psd/core/parallel.hpp"
#include "psd/core/rng.hpp"

namespace psd::stats {

namespace {

void require_sample(const Vector& x, const char* what) {
  if (x.size() == 0) throw InvalidArgument(std::string(what) + ": the sample is empty");
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) throw InvalidArgument(fmt::format("{}: value {} is {} (finite values only)", what, i, x[i]));
}

std::vector<double> sorted(const Vector& x) {
  std::vector<double> v(x.data(), x.data() + x.size());
  std::sort(v.begin(), v.end());
  return v;
}

// the percentile interval of the resampled statistics
Interval percentile_interval(std::vector<double> resampled, double estimate, const BootstrapOptions& o, int n) {
  for (double v : resampled)
    if (!std::isfinite(v)) throw InvalidArgument("bootstrap: the statistic of a resample is not finite");
  std::sort(resampled.begin(), resampled.end());
  const double tail = (1 - o.confidence) / 2;
  return {estimate, quantile_sorted(resampled, tail), quantile_sorted(resampled, 1 - tail), o.confidence, n};
}

// the statistic of n_resamples resamples, resample b from Rng::child(seed, b)
std::vector<double> resample(const BootstrapOptions& o, const std::function<double(Rng&)>& one) {
  std::vector<double> out(static_cast<std::size_t>(o.n_resamples));
  constexpr std::size_t kBlock = 64;  // resamples per task
  const std::size_t blocks = (out.size() + kBlock - 1) / kBlock;
  run_in_parallel(blocks, o.jobs, [&](std::size_t k) {
    check_interrupt();  // Ctrl-C from Python: asked on the calling thread, one of the workers
    for (std::size_t b = k * kBlock; b < std::min(out.size(), (k + 1) * kBlock); ++b) {
      Rng rng = Rng::child(o.seed, b);
      out[b] = one(rng);
    }
  });
  return out;
}

Vector draw(const Vector& x, Rng& rng) {
  Vector r(x.size());
  const auto n = static_cast<std::uint64_t>(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) r[i] = x[static_cast<Eigen::Index>(rng.uniform_int(n))];
  return r;
}

}  // namespace

double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) throw InvalidArgument("quantile_sorted: the sample is empty");
  const double h = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

double mean(const Vector& x) {
  require_sample(x, "mean");
  return x.mean();
}

double median(const Vector& x) {
  require_sample(x, "median");
  const std::vector<double> v = sorted(x);
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double iqm(const Vector& x) {
  require_sample(x, "iqm");
  const std::vector<double> v = sorted(x);
  const std::size_t cut = v.size() / 4;
  double s = 0;
  for (std::size_t i = cut; i < v.size() - cut; ++i) s += v[i];
  return s / static_cast<double>(v.size() - 2 * cut);
}

std::string to_string(Statistic s) {
  switch (s) {
    case Statistic::kMean: return "mean";
    case Statistic::kMedian: return "median";
    case Statistic::kIqm: return "iqm";
  }
  return "?";
}

Statistic parse_statistic(std::string_view text) {
  if (text == "mean") return Statistic::kMean;
  if (text == "median") return Statistic::kMedian;
  if (text == "iqm") return Statistic::kIqm;
  throw InvalidArgument(fmt::format("statistic: expected mean, median or iqm, got '{}'", text));
}

double compute(Statistic s, const Vector& x) {
  switch (s) {
    case Statistic::kMean: return mean(x);
    case Statistic::kMedian: return median(x);
    case Statistic::kIqm: return iqm(x);
  }
  return mean(x);
}

StatisticFunction function_of(Statistic s) {
  return [s](const Vector& x) { return compute(s, x); };
}

void BootstrapOptions::validate() const {
  if (!(confidence > 0 && confidence < 1))
    throw InvalidArgument(fmt::format("confidence must be in (0, 1), got {}", confidence));
  if (n_resamples < 100) throw InvalidArgument(fmt::format("n_resamples must be >= 100, got {}", n_resamples));
  if (jobs < 0) throw InvalidArgument(fmt::format("jobs must be >= 0, got {}", jobs));
}

std::vector<double> bootstrap_distribution(const Vector& x, const StatisticFunction& statistic, const BootstrapOptions& o) {
  o.validate();
  require_sample(x, "bootstrap_distribution");
  if (!statistic) throw InvalidArgument("bootstrap_distribution: no statistic");
  return resample(o, [&](Rng& rng) { return statistic(draw(x, rng)); });
}

Interval bootstrap_ci(const Vector& x, const StatisticFunction& statistic, const BootstrapOptions& o) {
  return bootstrap_ci(std::vector<Vector>{x}, statistic, o);
}

Interval bootstrap_ci(const std::vector<Vector>& tasks, const StatisticFunction& statistic, const BootstrapOptions& o) {
  o.validate();
  if (tasks.empty()) throw InvalidArgument("bootstrap_ci: no tasks");
  if (!statistic) throw InvalidArgument("bootstrap_ci: no statistic");
  Eigen::Index total = 0;
  for (const Vector& t : tasks) {
    require_sample(t, "bootstrap_ci");
    total += t.size();
  }
  // the pooled sample, and a pooled resample: each task resampled within itself
  const auto pooled = [&](const std::function<Vector(const Vector&)>& of) {
    Vector all(total);
    Eigen::Index at = 0;
    for (const Vector& t : tasks) {
      all.segment(at, t.size()) = of(t);
      at += t.size();
    }
    return all;
  };
  const double estimate = statistic(pooled([](const Vector& t) { return t; }));
  const std::vector<double> r = resample(o, [&](Rng& rng) { return statistic(pooled([&](const Vector& t) { return draw(t, rng); })); });
  return percentile_interval(r, estimate, o, static_cast<int>(total));
}

Interval paired_ci(const Vector& x, const Vector& y, const StatisticFunction& statistic, const BootstrapOptions& o) {
  if (x.size() != y.size())
    throw InvalidArgument(fmt::format("paired_ci: x has {} values and y {}: a pair per seed is needed", x.size(), y.size()));
  return bootstrap_ci(Vector(x - y), statistic, o);
}

double probability_of_improvement(const Vector& x, const Vector& y) {
  require_sample(x, "probability_of_improvement (x)");
  require_sample(y, "probability_of_improvement (y)");
  double u = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    for (Eigen::Index j = 0; j < y.size(); ++j) u += x[i] > y[j] ? 1.0 : x[i] == y[j] ? 0.5 : 0.0;
  return u / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

Interval probability_of_improvement_ci(const Vector& x, const Vector& y, const BootstrapOptions& o) {
  o.validate();
  const double estimate = probability_of_improvement(x, y);
  const std::vector<double> r = resample(o, [&](Rng& rng) {
    const Vector xs = draw(x, rng);
    return probability_of_improvement(xs, draw(y, rng));
  });
  return percentile_interval(r, estimate, o, static_cast<int>(x.size() + y.size()));
}

TestResult sign_test(const Vector& differences) {
  require_sample(differences, "sign_test");
  int n = 0, k = 0;
  for (Eigen::Index i = 0; i < differences.size(); ++i)
    if (differences[i] != 0) {
      ++n;
      k += differences[i] > 0 ? 1 : 0;
    }
  if (n == 0) return {0, 1, 0};
  // Binomial(n, 1/2) tails from the pmf, C(n, i) / 2^n
  std::vector<double> pmf(static_cast<std::size_t>(n) + 1);
  double c = std::ldexp(1.0, -n);
  for (int i = 0; i <= n; ++i) {
    pmf[static_cast<std::size_t>(i)] = c;
    c = c * (n - i) / (i + 1);
  }
  double below = 0, above = 0;
  for (int i = 0; i <= n; ++i) {
    if (i <= k) below += pmf[static_cast<std::size_t>(i)];
    if (i >= k) above += pmf[static_cast<std::size_t>(i)];
  }
  return {static_cast<double>(k), std::min(1.0, 2 * std::min(below, above)), n};
}

TestResult wilcoxon(const Vector& differences) {
  require_sample(differences, "wilcoxon");
  std::vector<double> d;
  for (Eigen::Index i = 0; i < differences.size(); ++i)
    if (differences[i] != 0) d.push_back(differences[i]);
  const int n = static_cast<int>(d.size());
  if (n == 0) return {0, 1, 0};
  if (n > 30) throw InvalidArgument(fmt::format("wilcoxon: the exact test counts 2^n sign patterns; n = {} > 30", n));
  // ranks of |d|, ties averaged; doubled so that they are whole numbers
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<int> rank2(static_cast<std::size_t>(n));
  for (int i = 0; i < n;) {
    int j = i;
    while (j + 1 < n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    for (int k = i; k <= j; ++k) rank2[order[k]] = i + j + 2;  // 2 * (mean of ranks i+1..j+1)
    i = j + 1;
  }
  int total = 0, w_plus = 0;
  for (int i = 0; i < n; ++i) {
    total += rank2[i];
    if (d[i] > 0) w_plus += rank2[i];
  }
  // the null distribution of W+ (doubled): every sign pattern equally likely
  std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
  count[0] = 1;
  int reach = 0;
  for (int r : rank2) {
    for (int s = reach; s >= 0; --s) count[static_cast<std::size_t>(s + r)] += count[static_cast<std::size_t>(s)];
    reach += r;
  }
  const double all = std::ldexp(1.0, n);
  double below = 0, above = 0;
  for (int s = 0; s <= total; ++s) {
    if (s <= w_plus) below += count[static_cast<std::size_t>(s)];
    if (s >= w_plus) above += count[static_cast<std::size_t>(s)];
  }
  const double w_minus = total - w_plus;
  return {std::min(w_plus, static_cast<int>(w_minus)) / 2.0, std::min(1.0, 2 * std::min(below, above) / all), n};
}

std::vector<double> holm(const std::vector<double>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0 && p[i] <= 1)) throw InvalidArgument(fmt::format("holm: p_values[{}] = {} is not in [0, 1]", i, p[i]));
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0;
  const auto m = static_cast<double>(p.size());
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(j)) * p[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

}  // namespace psd::stats
