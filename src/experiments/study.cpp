#include "psd/experiments/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>

#include "psd/core/distributed.hpp"
#include "policy_tables.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/experiments/table2_claims.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

std::vector<StudyReading> study_readings(ReadingScope scope) {
  std::vector<StudyReading> out{{"headline", Readings{}}};
  for (const ReadingSwitch* s : reading_switches(scope)) {
    for (std::size_t v = 1; v < s->values.size(); ++v) {
      StudyReading r{s->key + "=" + s->values[v].name, Readings{}};
      r.readings.set(r.name);
      out.push_back(std::move(r));
    }
  }
  out.push_back({"all-literal", all_literal_readings(scope)});
  return out;
}

void StudyOptions::validate() const {
  experiment.validate();
  const std::vector<StudyReading> all = study_readings(scope);
  for (const std::string& name : only)
    if (std::none_of(all.begin(), all.end(), [&](const StudyReading& r) { return r.name == name; })) {
      std::vector<std::string> names;
      for (const auto& r : all) names.push_back(r.name);
      throw InvalidArgument(fmt::format("--readings: unknown study reading '{}' (one of: {})", name, fmt::join(names, ", ")));
    }
}

namespace {

// the rows of the study's tables, in this order
const char* const kMethods[] = {to_string(Learner::kDemonstrations), to_string(Learner::kBehaviorCloning), to_string(Learner::kGail),    to_string(Learner::kRail),
                                to_string(Learner::kInfoGail),       to_string(Learner::kPsd),             to_string(Learner::kPsdAlpha), to_string(Learner::kSubdominance)};


std::string study_csv(const std::vector<StudyRow>& rows) {
  std::ostringstream t;
  t << "reading,method,pareto_min,pareto_min_sd,pareto_avg,pareto_avg_sd,pareto_max,pareto_max_sd,strict_rate,strict_rate_sd,"
       "strict_rate_standardized,strict_rate_standardized_sd,mode_share,mode_share_sd,seeds\n";
  for (const StudyRow& r : rows)
    for (const char* m : kMethods) {
      const PolicyRow& p = find_row(r.report.table, m);
      t << fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", r.reading.name,
                       p.method, p.pareto_min, p.sd.pareto_min, p.pareto_avg, p.sd.pareto_avg, p.pareto_max, p.sd.pareto_max,
                       p.strict_rate, p.sd.strict_rate, p.strict_rate_standardized, p.sd.strict_rate_standardized, p.mode_share,
                       p.sd.mode_share, p.seeds);
    }
  return t.str();
}

int seeds_held(const StudyRow& r, std::size_t claim) {
  int held = 0;
  for (const auto& seed : r.report.claims_per_seed) held += seed[claim].holds ? 1 : 0;
  return held;
}

// the verdicts of docs/statistics.md, and (for reference) on how many seeds' own tables the comparison goes the claim's way
std::string claims_csv(const std::vector<StudyRow>& rows) {
  std::string t = "reading,claim,verdict,estimate,ci_low,ci_high,competitor,seeds,seeds_held\n";
  for (const StudyRow& r : rows)
    for (std::size_t c = 0; c < r.report.verdicts.size(); ++c) {
      const ClaimVerdict& v = r.report.verdicts[c];
      t += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{},{},{}\n", r.reading.name, v.name, to_string(v.verdict), v.estimate, v.ci_low,
                       v.ci_high, v.competitor, v.seeds, seeds_held(r, c));
    }
  return t;
}

std::string study_markdown(const StudyOptions& o, const std::vector<StudyRow>& rows, double seconds) {
  const auto& names = table2_claim_names();
  std::string md = fmt::format("# Table 2 readings study: {}\n\n", o.title);
  md += fmt::format(
      "{} study readings, {} seeds each (seeds {}..{}); every reading's full outputs are in its folder. Cells are means ± "
      "standard deviations over the seeds. Claims (docs/readings.md), judged by docs/statistics.md: a cell reads the verdict "
      "(holds, fails, undecided: the 90% interval of the binding comparison against its margin) and on how many seeds' own "
      "tables the comparison goes the claim's way. Run time {:.0f} s.\n\n",
      rows.size(), o.experiment.seeds, o.experiment.seed, o.experiment.seed + static_cast<std::uint64_t>(o.experiment.seeds) - 1,
      seconds);
  md += "## Claims × readings\n\n| reading |";
  for (const auto& n : names) md += " " + n + " |";
  md += "\n|---|";
  for (std::size_t c = 0; c < names.size(); ++c) md += "---|";
  md += "\n";
  for (const StudyRow& r : rows) {
    md += "| " + r.reading.name + " |";
    for (std::size_t c = 0; c < r.report.verdicts.size(); ++c)
      md += fmt::format(" {} [{:+.3f}, {:+.3f}] {}/{} |", to_string(r.report.verdicts[c].verdict), r.report.verdicts[c].ci_low,
                        r.report.verdicts[c].ci_high, seeds_held(r, c), r.report.claims_per_seed.size());
    md += "\n";
  }
  md += "\n## Table 2 cells per reading\n\n";
  for (const StudyRow& r : rows) {
    md += fmt::format("### {} ({:.0f} s)\n\nReadings: {}.\n\n", r.reading.name, r.report.seconds, r.reading.readings.label());
    md += "| Policy | Pareto min | avg | max | strict | strict, standardised θ | mode share |\n|---|---|---|---|---|---|---|\n";
    for (const char* m : kMethods) {
      const PolicyRow& p = find_row(r.report.table, m);
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.method, seeds_cell(p, &PolicyStats::pareto_min),
                        seeds_cell(p, &PolicyStats::pareto_avg), seeds_cell(p, &PolicyStats::pareto_max),
                        seeds_cell(p, &PolicyStats::strict_rate), seeds_cell(p, &PolicyStats::strict_rate_standardized),
                        seeds_cell(p, &PolicyStats::mode_share));
    }
    md += "\n";
    for (std::size_t c = 0; c < r.report.verdicts.size(); ++c) {
      const ClaimVerdict& v = r.report.verdicts[c];
      md += fmt::format("- {}: {} (against {}: {:+.3f}, 90% interval [{:+.3f}, {:+.3f}], {} seeds). Means: {}.\n", v.text,
                        to_string(v.verdict), v.competitor, v.estimate, v.ci_low, v.ci_high, v.seeds, r.report.claims[c].text);
    }
    md += "\n";
  }
  return md;
}

// claims (columns) x readings (rows): the verdict's colour (green holds, red
// fails, grey undecided) and the share of seeds on which the comparison goes the claim's way
plot::Panel claims_panel(const StudyOptions& o, const std::vector<StudyRow>& rows) {
  const auto& names = table2_claim_names();
  plot::Panel p;
  p.title = o.title + ": claims x readings";
  p.axes = false;
  p.legend = false;
  // the readings' names left of the grid: about 0.15 cell widths a character at their size
  std::size_t longest = 0;
  for (const StudyRow& r : rows) longest = std::max(longest, r.reading.name.size());
  const double label_width = std::max(3.4, 0.15 * static_cast<double>(longest) + 0.3);
  const auto n_claims = static_cast<double>(names.size()), n_rows = static_cast<double>(rows.size());
  p.x_min = -label_width;
  p.x_max = n_claims + 0.9;
  p.y_min = -1.2;  // the legend's two lines below the grid
  p.y_max = n_rows + 1.5;
  p.texts.push_back({-label_width + 0.05, -0.4, "green holds, red fails, grey undecided (docs/statistics.md)", plot::kBlack, 0.0, 0.55});
  p.texts.push_back({-label_width + 0.05, -0.85, "k/n: the seeds whose own table goes the claim's way", plot::kBlack, 0.0, 0.55});
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y0 = n_rows - 1 - static_cast<double>(r);
    p.texts.push_back({-label_width + 0.05, y0 + 0.4, rows[r].reading.name, plot::kBlack, 0.0, 0.7});
    const double seeds = static_cast<double>(std::max<std::size_t>(1, rows[r].report.claims_per_seed.size()));
    for (std::size_t c = 0; c < rows[r].report.verdicts.size(); ++c) {
      const Verdict v = rows[r].report.verdicts[c].verdict;
      const double x0 = static_cast<double>(c);
      const plot::Color fill = v == Verdict::kHolds  ? plot::Color{45, 170, 60, 0.85}
                               : v == Verdict::kFails ? plot::Color{215, 60, 60, 0.85}
                                                      : plot::Color{190, 190, 190, 0.85};
      p.cells.push_back({x0 + 0.04, y0 + 0.06, x0 + 0.96, y0 + 0.94, fill});
      // the verdict is the colour; one line of text, so that rows of 60 px keep it inside its cell
      p.texts.push_back({x0 + 0.5, y0 + 0.42, fmt::format("{}/{}", seeds_held(rows[r], c), static_cast<int>(seeds)), plot::kBlack,
                         0.5, 0.7});
    }
  }
  // the claims' names in three staggered rows above their columns
  for (std::size_t c = 0; c < names.size(); ++c)
    p.texts.push_back({static_cast<double>(c) + 0.5, n_rows + 0.2 + 0.4 * static_cast<double>(c % 3), names[c], plot::kBlack, 0.5, 0.5});
  return p;
}

}  // namespace

StudyReport run_study(const StudyOptions& options, const ExperimentRunner& run) {
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  std::vector<StudyReading> readings = study_readings(options.scope);
  if (!options.only.empty())
    std::erase_if(readings, [&](const StudyReading& r) {
      return std::find(options.only.begin(), options.only.end(), r.name) == options.only.end();
    });
  const std::string& out = options.experiment.out_dir;
  StudyReport rep;
  for (const StudyReading& r : readings) {
    PolicyExperimentOptions o = options.experiment;
    o.readings = r.readings;
    o.extras = r.readings.is_headline();
    o.out_dir = out + "/" + safe_file_stem(r.name);
    o.cache_dir = out + "/cache";
    if (o.on_progress)
      o.on_progress = [&options, name = r.name](const std::string& learner, int done, int total, const std::string& detail) {
        options.experiment.on_progress(name + ": " + learner, done, total, detail);
      };
    rep.rows.push_back({r, run(o)});  // collective under MPI: every rank runs every reading
  }
  if (!distributed::Communicator::world().is_root()) return rep;  // the root alone writes
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(out + "/" + name, text);
    rep.files.push_back(out + "/" + name);
  };
  write("study.csv", study_csv(rep.rows));
  write("study_claims.csv", claims_csv(rep.rows));
  rep.markdown = study_markdown(options, rep.rows, rep.seconds);
  write("study.md", rep.markdown);
  const int height = 160 + 60 * static_cast<int>(rep.rows.size());
  plot::save_figure(out + "/study_claims", {claims_panel(options, rep.rows)}, 1, 1500, height);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(out + "/study_claims" + ext);
  return rep;
}

}  // namespace psd::experiments
