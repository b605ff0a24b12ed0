// psd aggregate: per-seed tables to estimates with intervals (rliable's protocol; docs/statistics.md).
#include "psd/experiments/aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/rng.hpp"
#include "psd/plot/figure.hpp"
#include "psd/stats/stats.hpp"

namespace psd::experiments {

void AggregateOptions::validate() const {
  if (inputs.empty()) throw InvalidArgument("aggregate: no input tables");
  stats::BootstrapOptions b;
  b.confidence = confidence;
  b.n_resamples = n_resamples;
  b.validate();
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// one CSV line split at commas outside double quotes
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// not a measured metric: identifiers, spreads, counts and the paper's typed-in values
bool is_metric_name(const std::string& c) {
  return c != "seed" && c != "method" && c != "learner" && c != "reading" && c != "seeds" && c.rfind("paper_", 0) != 0 &&
         !(c.size() > 3 && c.compare(c.size() - 3, 3, "_sd") == 0);
}

struct Rows {
  std::vector<std::string> methods, metrics;                             // first-seen order
  std::map<std::string, std::map<std::uint64_t, std::map<std::string, double>>> values;  // method -> seed -> metric -> value
  std::map<std::string, std::string> where;                              // metric -> a file that has it, for messages
};

void read_table(const std::string& path, Rows& rows) {
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, 0, "empty file");
  const std::vector<std::string> header = fields(line);
  const auto column = [&](const std::string& name) {
    return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int method = column("method");
  if (method == static_cast<int>(header.size())) method = column("learner");
  if (method == static_cast<int>(header.size())) throw InputError(path, 1, 0, "no 'method' (or 'learner') column");
  const int seed_column = column("seed");
  std::uint64_t file_seed = 0;
  const bool has_seed_column = seed_column < static_cast<int>(header.size());
  if (!has_seed_column) {
    std::smatch m;
    const std::string name = std::filesystem::path(path).filename().string();
    if (!std::regex_search(name, m, std::regex("_seed_([0-9]+)\\.csv$")))
      throw InputError(path, 1, 0, "no 'seed' column and no _seed_<S> in the file name");
    file_seed = std::stoull(m[1].str());
  }
  long number_of_line = 1;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = fields(line);
    if (f.size() != header.size())
      throw InputError(path, number_of_line, 0, fmt::format("{} fields, the header has {}", f.size(), header.size()));
    std::uint64_t seed = file_seed;
    if (has_seed_column) {
      double s = 0;
      if (!number(f[static_cast<std::size_t>(seed_column)], s) || s < 0 || s != std::floor(s))
        throw InputError(path, number_of_line, seed_column + 1, "seed '" + f[static_cast<std::size_t>(seed_column)] + "' is not a whole number");
      seed = static_cast<std::uint64_t>(s);
    }
    const std::string& m = f[static_cast<std::size_t>(method)];
    if (std::find(rows.methods.begin(), rows.methods.end(), m) == rows.methods.end()) rows.methods.push_back(m);
    auto& cell = rows.values[m][seed];
    if (!cell.empty()) throw InputError(path, number_of_line, method + 1, fmt::format("a second row of {} for seed {}", m, seed));
    for (std::size_t c = 0; c < header.size(); ++c) {
      double v = 0;
      if (!is_metric_name(header[c]) || !number(f[c], v)) continue;
      cell[header[c]] = v;
      if (!rows.where.count(header[c])) {
        rows.where[header[c]] = path;
        rows.metrics.push_back(header[c]);
      }
    }
  }
}

std::uint64_t cell_seed(std::uint64_t seed, const std::string& method, const std::string& metric) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : method + "/" + metric) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return Rng::child(seed, h).next_u64();
}

// a learner's values of a metric over the seeds, in seed order
Vector series(const Rows& rows, const std::string& method, const std::string& metric, const std::vector<std::uint64_t>& seeds) {
  Vector v(static_cast<Eigen::Index>(seeds.size()));
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const auto& by_seed = rows.values.at(method);
    const auto it = by_seed.find(seeds[s]);
    if (it == by_seed.end())
      throw InputError(rows.where.at(metric), 0, 0, fmt::format("{} has no row for seed {}", method, seeds[s]));
    const auto m = it->second.find(metric);
    if (m == it->second.end() || !std::isfinite(m->second))
      throw InputError(rows.where.at(metric), 0, 0, fmt::format("{} at seed {} has no finite {}", method, seeds[s], metric));
    v[static_cast<Eigen::Index>(s)] = m->second;
  }
  return v;
}

// One metric: a row per learner, the mean (blue dot) with its interval (blue
// bar) and the IQM (orange dot, just below), the learners' names on the
// left and a scale of its own below (the panel's axes are off).
plot::Panel interval_panel(const AggregateReport& r, const std::string& metric, double confidence) {
  plot::Panel p;
  p.title = metric;
  p.axes = false;
  p.legend = false;
  const auto n = static_cast<double>(r.methods.size());
  double lo = 0, hi = 0;
  for (const AggregateCell& c : r.cells)
    if (c.metric == metric) {
      lo = std::min({lo, c.mean_low, c.iqm_low});
      hi = std::max({hi, c.mean_high, c.iqm_high});
    }
  if (hi - lo < 1e-12) hi = lo + 1;  // every value equal: a unit scale
  const double span = hi - lo;
  p.x_min = lo - 2.3 * span;  // the learners' names on the left
  p.x_max = hi + 0.08 * span;
  p.y_min = -2.3;
  p.y_max = n - 0.4;
  // the scale: a line, five ticks with their values, and a dotted zero when it is inside
  p.segments.push_back({lo, -0.7, hi, -0.7, plot::kBlack, 1.0});
  p.texts.push_back({lo - 2.28 * span, -2.0, fmt::format("mean (blue, {:.0f}%), IQM (orange)", 100 * confidence), plot::kGray, 0.0, 0.6});
  for (int k = 0; k <= 2; ++k) {
    const double x = lo + span * k / 2.0;
    p.segments.push_back({x, -0.7, x, -0.55, plot::kBlack, 1.0});
    p.texts.push_back({x, -1.3, fmt::format("{:.3g}", x), plot::kBlack, 0.5, 0.7});
  }
  if (lo < 0 && hi > 0) p.segments.push_back({0, -0.5, 0, n - 0.5, plot::kGray, 0.5});
  plot::Series means{{}, {}, {}, "", plot::kBlue, plot::Style::kPoints, 1.0, 1.2};
  plot::Series iqms{{}, {}, {}, "", plot::kOrange, plot::Style::kPoints, 1.0, 0.9};
  for (std::size_t m = 0; m < r.methods.size(); ++m) {
    const double y = n - 1 - static_cast<double>(m);
    for (const AggregateCell& c : r.cells) {
      if (c.metric != metric || c.method != r.methods[m]) continue;
      p.segments.push_back({c.mean_low, y, c.mean_high, y, plot::kBlue, 2.5});
      means.x.push_back(c.mean);
      means.y.push_back(y);
      iqms.x.push_back(c.iqm);
      iqms.y.push_back(y - 0.18);
    }
    const std::string& name = r.methods[m];  // long names cut, so that they end before the values start
    p.texts.push_back({lo - 2.28 * span, y - 0.1, name.size() > 26 ? name.substr(0, 24) + "..." : name, plot::kBlack, 0.0, 0.7});
  }
  p.series = {means, iqms};
  return p;
}

}  // namespace

AggregateReport aggregate(const AggregateOptions& o) {
  o.validate();
  Rows rows;
  for (const std::string& path : o.inputs) read_table(path, rows);
  if (rows.methods.empty()) throw InputError(o.inputs.front(), 0, 0, "no rows");
  AggregateReport r;
  r.methods = rows.methods;
  r.metrics = o.metrics.empty() ? rows.metrics : o.metrics;
  for (const std::string& m : r.metrics)
    if (!rows.where.count(m)) throw InvalidArgument(fmt::format("--metrics: no input has a numeric column '{}'", m));
  AggregateOptions options = o;
  if (options.reference == "auto") options.reference = rows.values.count("PSD") ? "PSD" : "";
  if (!options.reference.empty() && !rows.values.count(options.reference))
    throw InvalidArgument(fmt::format("--reference: no learner '{}' in the inputs", options.reference));
  // the seeds: every learner must have all of them
  for (const auto& [seed, cells] : rows.values.at(rows.methods.front())) r.seeds.push_back(seed);
  std::string csv = "method,metric,seeds,mean,mean_low,mean_high,median,iqm,iqm_low,iqm_high,reference,difference,difference_low,"
                    "difference_high,probability_of_improvement\n";
  for (const std::string& method : r.methods)
    for (const std::string& metric : r.metrics) {
      const Vector x = series(rows, method, metric, r.seeds);
      stats::BootstrapOptions b;
      b.confidence = o.confidence;
      b.n_resamples = o.n_resamples;
      b.seed = cell_seed(o.seed, method, metric);
      AggregateCell c;
      c.method = method;
      c.metric = metric;
      c.seeds = static_cast<int>(x.size());
      const stats::Interval mean = stats::bootstrap_ci(x, stats::function_of(stats::Statistic::kMean), b);
      const stats::Interval iqm = stats::bootstrap_ci(x, stats::function_of(stats::Statistic::kIqm), b);
      c.mean = mean.estimate;
      c.mean_low = mean.low;
      c.mean_high = mean.high;
      c.median = stats::median(x);
      c.iqm = iqm.estimate;
      c.iqm_low = iqm.low;
      c.iqm_high = iqm.high;
      c.difference = c.difference_low = c.difference_high = c.probability_of_improvement = kNaN;
      if (!options.reference.empty() && method != options.reference) {
        const Vector y = series(rows, options.reference, metric, r.seeds);
        const stats::Interval d = stats::paired_ci(x, y, stats::function_of(stats::Statistic::kMean), b);
        c.difference = d.estimate;
        c.difference_low = d.low;
        c.difference_high = d.high;
        c.probability_of_improvement = stats::probability_of_improvement(x, y);
      }
      csv += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6f},{:.6f},{:.6f},{:.4f}\n", method, metric,
                         c.seeds, c.mean, c.mean_low, c.mean_high, c.median, c.iqm, c.iqm_low, c.iqm_high, options.reference, c.difference,
                         c.difference_low, c.difference_high, c.probability_of_improvement);
      r.cells.push_back(c);
    }
  r.csv = csv;
  // Markdown: a table per metric
  std::string md = fmt::format("# Aggregate over {} seeds ({}..{})\n\nMeans and interquartile means with {:.0f}% percentile-bootstrap "
                               "intervals ({} resamples, seed {}){}.\n",
                               r.seeds.size(), r.seeds.front(), r.seeds.back(), 100 * o.confidence, o.n_resamples, o.seed,
                               options.reference.empty() ? "" : "; differences are paired by seed against " + options.reference);
  for (const std::string& metric : r.metrics) {
    md += fmt::format("\n## {}\n\n| learner | mean [interval] | median | IQM [interval] |{}\n|---|---|---|---|{}\n", metric,
                      options.reference.empty() ? "" : fmt::format(" − {} [interval] | P(> {}) |", options.reference, options.reference),
                      options.reference.empty() ? "" : "---|---|");
    for (const AggregateCell& c : r.cells) {
      if (c.metric != metric) continue;
      md += fmt::format("| {} | {:.3f} [{:.3f}, {:.3f}] | {:.3f} | {:.3f} [{:.3f}, {:.3f}] |", c.method, c.mean, c.mean_low, c.mean_high,
                        c.median, c.iqm, c.iqm_low, c.iqm_high);
      if (!options.reference.empty())
        md += std::isnan(c.difference) ? " — | — |"
                                       : fmt::format(" {:+.3f} [{:+.3f}, {:+.3f}] | {:.2f} |", c.difference, c.difference_low,
                                                     c.difference_high, c.probability_of_improvement);
      md += "\n";
    }
  }
  r.markdown = md;
  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    write_file_atomic(path_in(o.out_dir, "aggregate.csv"), r.csv);
    write_file_atomic(path_in(o.out_dir, "aggregate.md"), r.markdown);
    std::vector<plot::Panel> panels;
    for (const std::string& metric : r.metrics) panels.push_back(interval_panel(r, metric, o.confidence));
    const int columns = std::min<int>(3, static_cast<int>(panels.size()));
    const int height_rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
    plot::save_figure(path_in(o.out_dir, "aggregate"), panels, columns, 640 * columns,
                      std::max(300, 40 * static_cast<int>(r.methods.size()) + 120) * height_rows);
    for (const char* f : {"aggregate.csv", "aggregate.md", "aggregate.png", "aggregate.svg"}) r.files.push_back(path_in(o.out_dir, f));
  }
  return r;
}

}  // namespace psd::experiments
