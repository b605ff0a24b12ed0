#include "policy_baselines.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>

#include "psd/core/file.hpp"
#include "psd/core/error.hpp"
#include "psd/core/parallel.hpp"
#include "psd/io/csv.hpp"
#include "policy_tables.hpp"

namespace psd::experiments {

namespace {
std::string detail(const algo::GailIterationLog& l) {
  return fmt::format("D loss {:.3f}  cost {:.1f}  Pareto avg {:.2f}", l.discriminator_loss, l.mean_cost, l.pareto_avg);
}
}  // namespace

BaselineSettings baseline_settings(const PsdRunSettings& psd, const algo::BehaviorCloningOptions& bc, int iterations,
                                   int rollouts, std::uint64_t seed_stream) {
  BaselineSettings b;
  b.gail.iterations = iterations;
  b.gail.rollouts = rollouts;
  b.gail.ppo.policy_learning_rate = 1e-4;  // docs/baselines.md
  b.bc = bc;
  b.seed = psd.seed;
  b.seed_stream = seed_stream;
  b.checkpoint_dir = psd.checkpoint_dir;
  b.resume = psd.resume;
  b.jobs = psd.jobs;
  b.on_progress = psd.on_progress;
  return b;
}

BaselineResults train_baselines(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                const std::vector<std::string>& labels, const algo::GaussianMlp& bc_policy,
                                const BaselineSettings& settings) {
  std::filesystem::create_directories(settings.checkpoint_dir);
  std::mutex mutex;  // one progress call at a time
  auto options = [&](const std::string& file, std::uint64_t stream, double cvar_weight) {
    algo::GailOptions g = settings.gail;
    g.seed = Rng::child(settings.seed, settings.seed_stream + stream).next_u64();
    g.cvar_weight = cvar_weight;
    g.checkpoint_path = settings.checkpoint_dir + "/" + file + ".json";
    g.resume_from = settings.resume && std::filesystem::exists(g.checkpoint_path) ? g.checkpoint_path : "";
    return g;
  };
  auto report = [&](const std::string& name) {
    return [&settings, &mutex, name](const algo::GailIterationLog& l) {
      std::lock_guard<std::mutex> lock(mutex);
      if (settings.on_progress) settings.on_progress(name, l.iteration + 1, settings.gail.iterations, detail(l));
    };
  };
  // GAIL and RAIL side by side
  std::optional<algo::GailResult> runs[2];
  run_in_parallel(2, settings.jobs, [&](std::size_t r) {
    const bool rail = r == 1;
    runs[r] = algo::train_gail(env, demos, bc_policy, options(rail ? "rail" : "gail", r, rail ? settings.rail_cvar_weight : 0.0),
                               report(rail ? "RAIL" : "GAIL"));
  });
  BaselineResults out{std::move(*runs[0]), std::move(*runs[1]), {}, {}};
  // InfoGAIL*: its modes side by side
  algo::OracleInfoGailOptions info;
  info.bc = settings.bc;
  info.gail = options("", 2, 0.0);
  info.gail.checkpoint_path.clear();
  info.gail.resume_from.clear();
  info.seed = info.gail.seed;
  info.jobs = settings.jobs > 0 ? settings.jobs : 2;
  info.checkpoint_dir = settings.checkpoint_dir;
  info.resume = settings.resume;
  const algo::ModeSplit split = algo::split_by_mode(demos, labels);
  for (const auto& m : split.modes) out.infogail_names.push_back("InfoGAIL* (" + m + ")");
  out.infogail = algo::train_infogail_oracle(env, demos, labels, info, [&](int mode, const algo::GailIterationLog& l) {
    if (settings.on_progress)
      settings.on_progress(out.infogail_names[static_cast<std::size_t>(mode)], l.iteration + 1, settings.gail.iterations, detail(l));
  });
  return out;
}

std::string gail_progress_csv(const std::vector<algo::GailIterationLog>& log, const std::vector<std::string>& feature_names) {
  std::ostringstream t;
  t << "iteration,discriminator_loss,policy_accuracy,expert_accuracy,mean_cost,cvar_cost,pareto_min,pareto_avg,mean_return,"
       "approx_kl,policy_steps,clip_fraction,value_loss";
  for (const auto& f : feature_names) t << ",mean_" << f;
  t << ",seconds\n";
  for (const auto& l : log) {
    t << fmt::format("{},{:.6f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.4f},{:.6f}", l.iteration,
                     l.discriminator_loss, l.policy_accuracy, l.expert_accuracy, l.mean_cost, l.cvar_cost, l.pareto_min,
                     l.pareto_avg, l.ppo.mean_return, l.ppo.approx_kl, l.ppo.policy_steps, l.ppo.clip_fraction, l.ppo.value_loss);
    for (Eigen::Index k = 0; k < l.mean_features.size(); ++k) t << fmt::format(",{:.6f}", l.mean_features[k]);
    t << fmt::format(",{:.4f}\n", l.seconds);
  }
  return t.str();
}

std::vector<TextFile> baseline_files(const env::Environment& env, const BaselineResults& b) {
  std::vector<TextFile> files{{"progress_gail.csv", gail_progress_csv(b.gail.log, env.feature_names())},
                              {"progress_rail.csv", gail_progress_csv(b.rail.log, env.feature_names())}};
  for (std::size_t m = 0; m < b.infogail.runs.size(); ++m)
    files.push_back({"progress_infogail_" + safe_file_stem(b.infogail.mixture.modes[m]) + ".csv",
                     gail_progress_csv(b.infogail.runs[m].log, env.feature_names())});
  files.push_back({"gail.json", b.gail.policy.to_json()});
  files.push_back({"rail.json", b.rail.policy.to_json()});
  files.push_back({"infogail.json", b.infogail.mixture.to_json()});
  return files;
}

std::vector<TextFile> learner_files(const env::Environment& env, const std::vector<PsdRun>& runs,
                                    const std::vector<algo::PsdTrainResult>& trained, const algo::GaussianMlp& bc,
                                    const BaselineResults& b) {
  std::vector<TextFile> files;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    files.push_back({"progress_" + runs[r].file + ".csv", progress_csv(trained[r].log, env.feature_names())});
    files.push_back({runs[r].file + ".json", trained[r].best_policy.to_json()});
  }
  files.push_back({"bc.json", bc.to_json()});
  for (auto& f : baseline_files(env, b)) files.push_back(std::move(f));
  return files;
}

std::vector<plot::Panel> learner_curves(const std::vector<PsdRun>& runs, const std::vector<algo::PsdTrainResult>& trained,
                                        const BaselineResults& b) {
  std::vector<plot::Panel> panels{training_curve_panel(runs[0].name, trained[0].log), training_curve_panel(runs[1].name, trained[1].log),
                                  gail_curve_panel("GAIL", b.gail.log), gail_curve_panel("RAIL", b.rail.log)};
  for (std::size_t m = 0; m < b.infogail.runs.size(); ++m) panels.push_back(gail_curve_panel(b.infogail_names[m], b.infogail.runs[m].log));
  return panels;
}

std::vector<env::Trajectory> mixture_evaluation_rollouts(const env::Environment& env, const algo::ModeMixture& mixture,
                                                          int count, std::uint64_t seed) {
  algo::RolloutBatchOptions ro;
  ro.count = count;
  ro.seed = seed;
  return algo::collect_mixture_rollouts(env, mixture, ro);
}

namespace {
const PolicyRow& find_row(const std::vector<PolicyRow>& table, const std::string& method) {
  for (const auto& r : table)
    if (r.method == method) return r;
  throw InvalidArgument("baseline_claims: no row " + method);
}
}  // namespace

std::vector<Claim> baseline_claims(const std::vector<PolicyRow>& table, const std::string& share_name) {
  const PolicyRow &demo = find_row(table, "Demonstrations"), &gail = find_row(table, "GAIL"), &rail = find_row(table, "RAIL"),
                  &info = find_row(table, "InfoGAIL*"), &psd = find_row(table, "PSD");
  auto one_mode = [](const PolicyRow& r) { return r.mode_share < 0.1 || r.mode_share > 0.9; };
  std::vector<Claim> c;
  c.push_back({fmt::format("GAIL and RAIL collapse to one mode ({} {:.2f} and {:.2f}; the demonstrations: {:.2f})", share_name,
                           gail.mode_share, rail.mode_share, demo.mode_share),
               one_mode(gail) && one_mode(rail)});
  c.push_back({fmt::format("InfoGAIL* keeps the modes' proportions ({} {:.2f}) but not the best demonstrations (minimum Pareto "
                           "dominance {:.3f} vs PSD's {:.3f})", share_name, info.mode_share, info.pareto_min, psd.pareto_min),
               std::abs(info.mode_share - demo.mode_share) < 0.15 && info.pareto_min < psd.pareto_min});
  std::vector<std::string> behind;
  for (const char* name : {"Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*"}) {
    const PolicyRow& b = find_row(table, name);
    const std::pair<const char*, bool> columns[] = {{"min", psd.pareto_min >= b.pareto_min}, {"avg", psd.pareto_avg >= b.pareto_avg},
                                                    {"max", psd.pareto_max >= b.pareto_max}, {"strict", psd.strict_rate >= b.strict_rate}};
    for (const auto& [column, ok] : columns)
      if (!ok) behind.push_back(fmt::format("{} of {}", column, name));
  }
  c.push_back({"PSD is at least as good as every baseline on Pareto min, avg, max and the strict rate" +
                   (behind.empty() ? std::string() : fmt::format(" (behind on {})", fmt::join(behind, ", "))),
               behind.empty()});
  return c;
}

plot::Panel gail_curve_panel(const std::string& name, const std::vector<algo::GailIterationLog>& log) {
  plot::Panel p;
  p.title = name;
  p.x_label = "iteration";
  p.y_label = "Pareto dominance of the demos";
  plot::Series avg{{}, {}, {}, "average", plot::kRed, plot::Style::kLine, 1.5};
  plot::Series mn{{}, {}, {}, "minimum", plot::Color{31, 119, 180}, plot::Style::kLine, 1.5};
  for (const auto& l : log) {
    avg.x.push_back(l.iteration);
    avg.y.push_back(l.pareto_avg);
    mn.x.push_back(l.iteration);
    mn.y.push_back(l.pareto_min);
  }
  p.x_min = 0;
  p.x_max = std::max(1.0, avg.x.empty() ? 1.0 : avg.x.back());
  p.y_min = 0;
  p.y_max = 1;
  p.series = {avg, mn};
  return p;
}

}  // namespace psd::experiments
