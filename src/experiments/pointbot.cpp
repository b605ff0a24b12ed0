// `psd reproduce pointbot`: Point Bot described for the policy-experiment runner.
#include "psd/experiments/pointbot.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>

#include "environment_cache.hpp"
#include "pointbot_figures.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/pointbot_data.hpp"

namespace psd::experiments {

PolicyExperimentOptions pointbot_options() {
  PolicyExperimentOptions o;
  o.out_dir = std::string("results/") + env::kPointBotName;
  o.iterations = 2000;          // C.2: 2000
  o.alpha_iterations = 4000;    // C.2: 4000
  o.gail_iterations = 1000;     // docs/baselines.md
  o.learning_rate = 3e-5;       // C.2: 3e-5
  o.alpha_learning_rate = 5e-4;  // C.2: 5e-4
  o.lambda = 1e-3;              // C.2: 0.001
  o.rollouts = 30;              // C.2: 30
  return o;
}

namespace {

// Table 2, Point Bot columns of the paper (Pareto min, avg, max; stochastic), typed in for comparison
const std::vector<PaperRow> kPaper{{Learner::kDemonstrations, 0.000, 0.222, 0.444, 0.000},
                                   {Learner::kBehaviorCloning, 0.001, 0.180, 0.353, 0.000},
                                   {Learner::kGail, 0.000, 0.015, 0.031, 0.002},
                                   {Learner::kRail, 0.000, 0.004, 0.031, 0.000},
                                   {Learner::kInfoGail, 0.000, 0.227, 0.496, 0.000},
                                   {Learner::kPsd, 0.070, 0.326, 0.493, 0.420},
                                   {Learner::kPsdAlpha, 0.080, 0.387, 0.642, 0.657}};

// share of trajectories that never enter gray
double obstacle_free(const std::vector<env::Trajectory>& trajectories) {
  double free = 0;
  for (const auto& t : trajectories) free += t.features[0] == 0 ? 1.0 : 0.0;
  return free / static_cast<double>(trajectories.size());
}

}  // namespace

namespace {
// Point Bot from its keyword options (PointBotSpec's fields of the same names)
std::unique_ptr<env::Environment> make_pointbot(const nlohmann::json& options) {
  env::PointBotSpec s;
  const std::map<std::string, bool*> flags{{"end_at_goal", &s.end_at_goal},
                                           {"goal_on_state", &s.goal_on_state},
                                           {"gaussian_start", &s.gaussian_start},
                                           {"noise_on_positions", &s.noise_on_positions},
                                           {"pre_step_features", &s.pre_step_features}};
  const char* const known = "end_at_goal, goal_on_state, gaussian_start, noise_on_positions, pre_step_features, horizon, noise";
  for (const auto& [key, value] : options.items()) {
    if (const auto flag = flags.find(key); flag != flags.end()) {
      if (!value.is_boolean()) throw InvalidArgument(fmt::format("PointBot: {} = {} is not a bool", key, value.dump()));
      *flag->second = value.get<bool>();
    } else if (key == "horizon") {
      if (!value.is_number_integer()) throw InvalidArgument(fmt::format("PointBot: horizon = {} is not a whole number", value.dump()));
      s.horizon = value.get<int>();
    } else if (key == "noise") {
      if (!value.is_number()) throw InvalidArgument(fmt::format("PointBot: noise = {} is not a number", value.dump()));
      s.noise = value.get<double>();
    } else {
      throw InvalidArgument("PointBot: unknown option " + key + " (" + known + ")");
    }
  }
  if (s.horizon < 1) throw InvalidArgument("PointBot: horizon must be >= 1");
  if (!(s.noise >= 0)) throw InvalidArgument("PointBot: noise must be >= 0");
  return std::make_unique<env::PointBot>(s);
}
}  // namespace

const env::PointBot& pointbot_environment(const nlohmann::json& options) {
  return detail::cached_environment<env::PointBot>(options, [](const nlohmann::json& given) {
    return std::unique_ptr<env::PointBot>(static_cast<env::PointBot*>(make_pointbot(given).release()));
  });
}

PolicyExperiment pointbot_experiment(const PolicyExperimentOptions& options) {
  options.readings.validate(ReadingScope::kPointBot);
  const ReadingSettings settings = options.readings.settings(options, ReadingScope::kPointBot);
  const env::PointBot& bot = pointbot_environment(settings.environment);
  // the demonstrations: generated in memory without a data folder (the headline set only), else read
  if (options.data_dir.empty() && settings.data_set == kPointBotCalibratedDir)
    throw InvalidArgument("reading demos=calibrated: needs the data folder (psd generate pointbot --calibrate)");
  // a reading of the environment draws them again in it (readings.hpp), with the shipped sets' seeds
  const std::string dir = options.data_dir.empty() || settings.regenerate_demonstrations ? std::string()
                          : settings.data_set.empty()                                  ? options.data_dir
                                                                                       : options.data_dir + "/" + settings.data_set;
  // drawn in memory: the headline's click demonstrator (demos=paper-like), else the scripted one
  const bool click = settings.data_set == kPointBotPaperLikeDir;
  const auto draw = [&](std::uint64_t seed, bool noisy) {
    if (!click) return make_pointbot_demos(bot, seed, noisy);
    const env::ClickDemonstratorOptions o = paper_like_click_options();
    return make_click_demos(bot, seed, noisy ? paper_like_noisy_options(o) : o);
  };
  const auto load = [&](const std::string& stem, bool noisy, std::uint64_t seed) {
    return dir.empty() ? draw(seed, noisy) : read_demonstrations(bot, dir, stem);
  };
  PolicyExperiment x;
  x.title = "Point Bot";
  x.variant = settings.environment.dump() + ";" + settings.data_set;
  x.readings_scope = ReadingScope::kPointBot;
  x.env = &bot;
  x.demos = load("demos", false, kPointBotTrainingSeed);
  x.withheld = load("demos_withheld", false, kPointBotWithheldSeed);
  x.noisy = load("demos_noisy", true, kPointBotTrainingSeed);
  x.signal = algo::PsdSignal::kDemoNormalizationSum;  // Section 4.3 for Point Bot: eq. (10) as printed (docs/readings.md)
  x.checkpoint_every = 100;
  x.baseline_rollouts = 30;
  x.quick = QuickBudget{20, 5, 200, 100, 200};
  x.paper = kPaper;
  x.table_stem = bot.name();
  x.share_column = "obstacle_free_fraction";
  x.share_label = "obstacle-free rollouts";
  x.share_name = "obstacle-free share";
  x.share = obstacle_free;
  x.figures = [demos = x.demos, noisy = *x.noisy, &bot](const std::string& out, const PolicyExperimentRollouts& r) {
    return write_pointbot_figures(out, bot, demos, noisy, r);
  };
  x.closing_note = click ? "Our demonstrations are not the paper's human ones: a click demonstrator like the paper's tool, "
                           "calibrated to the paper's Demonstrations row by docs/data.md's rule; the paper's values are typed in "
                           "from its Table 2 for comparison."
                         : "Our demonstrations are scripted (docs/pointbot.md), not the paper's human ones, so the numbers differ; "
                           "the paper's values are typed in from its Table 2 for comparison.";
  return x;
}

PolicyExperimentReport run_pointbot(const PolicyExperimentOptions& options) {
  return run_policy_experiment(pointbot_experiment(options), options);
}


EnvironmentEntry pointbot_entry() {
  EnvironmentEntry e;
  e.id = env::kPointBotName;
  e.title = "Point Bot";
  e.help = "Table 2's Point Bot rows, Figures 8, 11 and 12 (Section 4.3)";
  e.make = make_pointbot;
  e.defaults = pointbot_options;
  e.experiment = pointbot_experiment;
  e.readings = ReadingScope::kPointBot;
  e.generate = generate_pointbot_data;
  return e;
}

}  // namespace psd::experiments
