#include "policy_runs.hpp"

#include "live_log.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>

namespace psd::experiments {

algo::PsdTrainerOptions run_trainer_options(const PsdRun& run, const PsdRunSettings& settings) {
  algo::PsdTrainerOptions t = settings.trainer;
  t.iterations = run.iterations;
  t.learn_alpha = run.learn_alpha;
  t.alpha_update = run.alpha_update;
  if (run.signal) t.signal = *run.signal;
  if (settings.standardize_features) t.feature_scale = algo::standardized_feature_scale(*run.demos);
  t.seed = Rng::child(settings.seed, run.stream).next_u64();
  return t;
}

std::vector<algo::PsdTrainResult> train_psd_runs(const env::Environment& env, const std::vector<PsdRun>& runs,
                                                 const PsdRunSettings& settings) {
  std::vector<std::optional<algo::PsdTrainResult>> trained(runs.size());
  std::mutex mutex;  // one progress call at a time
  std::filesystem::create_directories(settings.checkpoint_dir);
  run_in_parallel(runs.size(), settings.jobs, [&](std::size_t r) {
    algo::PsdTrainerOptions t = run_trainer_options(runs[r], settings);
    t.checkpoint_path = settings.checkpoint_dir + "/" + runs[r].file + ".json";
    if (settings.resume && std::filesystem::exists(t.checkpoint_path)) t.resume_from = t.checkpoint_path;
    LiveLog live(settings.live_log_dir.empty() ? "" : settings.live_log_dir + "/progress_" + runs[r].file + ".csv",
                 algo::progress_csv_header(env.feature_names()));
    trained[r] = algo::train_psd(env, *runs[r].demos, *runs[r].init, t, [&](const algo::IterationLog& l, const algo::GaussianMlp&) {
      live.append(algo::progress_csv_row(l));
      std::lock_guard<std::mutex> lock(mutex);
      if (settings.on_progress)
        settings.on_progress(runs[r].name, l.iteration + 1, runs[r].iterations,
                             fmt::format("objective {:.4f}  best {:.4f}  Pareto min {:.2f}", l.objective, l.best_objective, l.pareto_min));
      return algo::IterationControl::kContinue;
    });
  });
  std::vector<algo::PsdTrainResult> out;
  for (auto& t : trained) out.push_back(std::move(*t));
  return out;
}

std::vector<env::Trajectory> evaluation_rollouts(const env::Environment& env, const algo::GaussianMlp& policy, int count,
                                                  std::uint64_t seed) {
  algo::RolloutBatchOptions ro;
  ro.count = count;
  ro.seed = seed;
  return algo::collect_rollouts(env, policy, ro);
}

plot::Panel training_curve_panel(const std::string& name, const std::vector<algo::IterationLog>& log) {
  plot::Panel p;
  p.title = name + ": objective at the uniform alpha";
  p.x_label = "iteration";
  p.y_label = "objective";
  plot::Series obj{{}, {}, {}, "per iteration", plot::Color{127, 127, 127, 0.6}, plot::Style::kLine, 1.0};
  plot::Series best{{}, {}, {}, "best so far", plot::kRed, plot::Style::kLine, 2.5};
  std::vector<double> values;
  for (const auto& l : log) {
    obj.x.push_back(l.iteration);
    obj.y.push_back(l.selection_objective);
    best.x.push_back(l.iteration);
    best.y.push_back(l.best_objective);
    values.push_back(l.selection_objective);
  }
  // the axis shows the bulk: rare spikes (a rollout far off, on raw features) above the 98th percentile are cut
  double y_max = 1e-9;
  if (!values.empty()) {
    const auto q = values.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), q, values.end());
    y_max = std::max(y_max, *q);
  }
  p.x_min = 0;
  p.x_max = std::max(1.0, obj.x.empty() ? 1.0 : obj.x.back());
  p.y_min = 0;
  p.y_max = 1.3 * y_max;
  p.legend_x = 0.55;
  p.series = {obj, best};
  return p;
}

}  // namespace psd::experiments
