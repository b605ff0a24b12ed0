#include "policy_baselines.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>

#include "psd/core/file.hpp"
#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"
#include "live_log.hpp"
#include "policy_tables.hpp"

namespace psd::experiments {

namespace {
std::string detail(const algo::GailIterationLog& l) {
  return fmt::format("D loss {:.3f}  cost {:.1f}  Pareto avg {:.2f}", l.discriminator_loss, l.mean_cost, l.pareto_avg);
}
}  // namespace

BaselineSettings baseline_settings(const PsdRunSettings& psd, const algo::BehaviorCloningOptions& bc, int iterations,
                                   int rollouts) {
  BaselineSettings b;
  b.gail.iterations = iterations;
  b.gail.rollouts = rollouts;
  b.gail.ppo.policy_learning_rate = 1e-4;  // docs/baselines.md
  b.bc = bc;
  b.seed = psd.seed;
  b.checkpoint_dir = psd.checkpoint_dir;
  b.live_log_dir = psd.live_log_dir;
  b.resume = psd.resume;
  b.jobs = psd.jobs;
  b.on_progress = psd.on_progress;
  return b;
}

namespace {
algo::GailOptions gail_run_options(const BaselineSettings& settings, const std::string& file, std::uint64_t stream,
                                   double cvar_weight) {
  algo::GailOptions g = settings.gail;
  g.seed = Rng::child(settings.seed, stream).next_u64();
  g.cvar_weight = cvar_weight;
  g.checkpoint_path = settings.checkpoint_dir + "/" + file + ".json";
  g.resume_from = settings.resume && std::filesystem::exists(g.checkpoint_path) ? g.checkpoint_path : "";
  return g;
}
}  // namespace

algo::GailOptions adversarial_options(const BaselineSettings& settings, bool rail) {
  return gail_run_options(settings, rail ? "rail" : "gail", rail ? settings.rail_stream : settings.gail_stream,
                          rail ? settings.rail_cvar_weight : 0.0);
}

algo::OracleInfoGailOptions infogail_options(const BaselineSettings& settings) {
  algo::OracleInfoGailOptions info;
  info.bc = settings.bc;
  info.initial = settings.infogail_initial;
  info.gail = gail_run_options(settings, "", settings.infogail_stream, 0.0);
  info.gail.checkpoint_path.clear();
  info.gail.resume_from.clear();
  info.seed = info.gail.seed;
  info.jobs = settings.jobs > 0 ? settings.jobs : 2;
  info.checkpoint_dir = settings.checkpoint_dir;
  info.resume = settings.resume;
  return info;
}

algo::GailResult train_adversarial(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                   const algo::GaussianMlp& bc_policy, const BaselineSettings& settings, bool rail) {
  std::filesystem::create_directories(settings.checkpoint_dir);
  const algo::GailOptions g = adversarial_options(settings, rail);
  const std::string name = rail ? "RAIL" : "GAIL";
  LiveLog live(settings.live_log_dir.empty() ? "" : settings.live_log_dir + "/progress_" + (rail ? "rail" : "gail") + ".csv",
               gail_progress_header(env.feature_names()));
  return algo::train_gail(env, demos, bc_policy, g, [&](const algo::GailIterationLog& l) {
    live.append(gail_progress_row(l));
    if (settings.on_progress) settings.on_progress(name, l.iteration + 1, settings.gail.iterations, detail(l));
  });
}

InfoGailRun train_infogail(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                           const std::vector<std::string>& labels, const BaselineSettings& settings) {
  std::filesystem::create_directories(settings.checkpoint_dir);
  std::mutex mutex;  // one progress call at a time
  const algo::OracleInfoGailOptions info = infogail_options(settings);
  InfoGailRun out;
  std::vector<std::unique_ptr<LiveLog>> live;  // per mode, as infogail_files names them
  for (const auto& m : algo::split_by_mode(demos, labels).modes) {
    out.names.push_back("InfoGAIL* (" + m + ")");
    live.push_back(std::make_unique<LiveLog>(
        settings.live_log_dir.empty() ? "" : settings.live_log_dir + "/progress_infogail_" + safe_file_stem(m) + ".csv",
        gail_progress_header(env.feature_names())));
  }
  out.result = algo::train_infogail_oracle(env, demos, labels, info, [&](int mode, const algo::GailIterationLog& l) {
    std::lock_guard<std::mutex> lock(mutex);
    live[static_cast<std::size_t>(mode)]->append(gail_progress_row(l));
    if (settings.on_progress)
      settings.on_progress(out.names[static_cast<std::size_t>(mode)], l.iteration + 1, settings.gail.iterations, detail(l));
  });
  return out;
}

std::string gail_progress_header(const std::vector<std::string>& feature_names) {
  std::string t = "iteration,discriminator_loss,policy_accuracy,expert_accuracy,mean_cost,cvar_cost,pareto_min,pareto_avg,"
                  "mean_return,approx_kl,policy_steps,clip_fraction,value_loss";
  for (const auto& f : feature_names) t += ",mean_" + f;
  return t + ",seconds\n";
}

std::string gail_progress_row(const algo::GailIterationLog& l) {
  std::string t = fmt::format("{},{:.6f},{:.4f},{:.4f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.4f},{:.6f}", l.iteration,
                              l.discriminator_loss, l.policy_accuracy, l.expert_accuracy, l.mean_cost, l.cvar_cost,
                              l.pareto_min, l.pareto_avg, l.ppo.mean_return, l.ppo.approx_kl, l.ppo.policy_steps,
                              l.ppo.clip_fraction, l.ppo.value_loss);
  for (Eigen::Index k = 0; k < l.mean_features.size(); ++k) t += fmt::format(",{:.6f}", l.mean_features[k]);
  return t + fmt::format(",{:.4f}\n", l.seconds);
}

std::string gail_progress_csv(const std::vector<algo::GailIterationLog>& log, const std::vector<std::string>& feature_names) {
  std::string t = gail_progress_header(feature_names);
  for (const auto& l : log) t += gail_progress_row(l);
  return t;
}

std::vector<TextFile> adversarial_files(const env::Environment& env, const algo::GailResult& run, bool rail) {
  const std::string name = rail ? "rail" : "gail";
  return {{"progress_" + name + ".csv", gail_progress_csv(run.log, env.feature_names())}, {name + ".json", run.policy.to_json()}};
}

std::vector<TextFile> infogail_files(const env::Environment& env, const InfoGailRun& run) {
  std::vector<TextFile> files;
  const algo::OracleInfoGailResult& r = run.result;
  for (std::size_t m = 0; m < r.runs.size(); ++m)
    files.push_back({"progress_infogail_" + safe_file_stem(r.mixture.modes[m]) + ".csv",
                     gail_progress_csv(r.runs[m].log, env.feature_names())});
  files.push_back({"infogail.json", r.mixture.to_json()});
  return files;
}

std::vector<env::Trajectory> mixture_evaluation_rollouts(const env::Environment& env, const algo::ModeMixture& mixture,
                                                          int count, std::uint64_t seed) {
  algo::RolloutBatchOptions ro;
  ro.count = count;
  ro.seed = seed;
  return algo::collect_mixture_rollouts(env, mixture, ro);
}


std::vector<Claim> baseline_claims(const std::vector<PolicyRow>& table, const std::string& share_name) {
  const PolicyRow &demo = find_row(table, Learner::kDemonstrations), &gail = find_row(table, Learner::kGail),
                  &rail = find_row(table, Learner::kRail), &info = find_row(table, Learner::kInfoGail), &psd = find_row(table, Learner::kPsd);
  auto one_mode = [](const PolicyRow& r) { return r.mode_share < 0.1 || r.mode_share > 0.9; };
  std::vector<Claim> c;
  c.push_back({fmt::format("GAIL and RAIL collapse to one mode ({} {:.2f} and {:.2f}; the demonstrations: {:.2f})", share_name,
                           gail.mode_share, rail.mode_share, demo.mode_share),
               one_mode(gail) && one_mode(rail), "gail-rail-one-mode"});
  c.push_back({fmt::format("InfoGAIL* keeps the modes' proportions ({} {:.2f}) but not the best demonstrations (minimum Pareto "
                           "dominance {:.3f} vs PSD's {:.3f})", share_name, info.mode_share, info.pareto_min, psd.pareto_min),
               std::abs(info.mode_share - demo.mode_share) < 0.15 && info.pareto_min < psd.pareto_min, "infogail-proportion"});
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
