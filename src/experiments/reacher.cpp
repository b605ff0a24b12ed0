// `psd reproduce reacher`: the two-target Reacher described for the policy-experiment runner.
#include "psd/experiments/reacher.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "environment_cache.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/data_sets.hpp"
#include "psd/experiments/reacher_data.hpp"
#include "psd/env/reacher.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

PolicyExperimentOptions reacher_options() {
  PolicyExperimentOptions o;
  o.out_dir = std::string("results/") + env::kReacherName;
  o.iterations = 400;           // C.2: 400
  o.alpha_iterations = 1000;    // C.2: 1000
  o.gail_iterations = 300;      // docs/baselines.md
  o.learning_rate = 3e-3;       // C.2: 3e-3
  o.alpha_learning_rate = 1e-2;  // C.2: 1e-2
  o.lambda = 1000;              // C.2: 1000 (MOSEK's lambda on ||gamma||^2, raw features)
  o.rollouts = 60;              // C.2: 60
  return o;
}

namespace {

// Table 2, Reacher columns of the paper, typed in for comparison
const std::vector<PaperRow> kPaper{{Learner::kDemonstrations, 0.000, 0.144, 0.333, 0.000},
                                   {Learner::kBehaviorCloning, 0.001, 0.154, 0.290, 0.000},
                                   {Learner::kGail, 0.000, 0.005, 0.023, 0.425},
                                   {Learner::kRail, 0.000, 0.000, 0.000, 0.000},
                                   {Learner::kInfoGail, 0.409, 0.474, 0.500, 0.071},
                                   {Learner::kPsd, 0.452, 0.498, 0.547, 0.561},
                                   {Learner::kPsdAlpha, 0.466, 0.500, 0.534, 0.662}};

// share of trajectories whose last fingertip position is nearer the red target
double red_share(const env::Reacher& env, const std::vector<env::Trajectory>& trs) {
  double red = 0;
  for (const auto& t : trs) {
    const double x = t.positions[t.positions.size() - 2], y = t.positions.back();
    const double dr = std::hypot(x - env.spec().red[0], y - env.spec().red[1]);
    const double dy = std::hypot(x - env.spec().yellow[0], y - env.spec().yellow[1]);
    red += dr < dy ? 1.0 : 0.0;
  }
  return red / static_cast<double>(trs.size());
}

plot::Panel path_panel(const env::Reacher& env, const std::string& title, const std::vector<env::Trajectory>& trs) {
  plot::Panel p;
  p.title = title;
  p.x_min = p.y_min = -0.23;
  p.x_max = p.y_max = 0.23;
  p.x_label = "x";
  p.y_label = "y";
  p.legend = false;
  plot::Series reach{{}, {}, {}, "", plot::Color{180, 180, 180}, plot::Style::kLine, 1.0};
  for (int k = 0; k <= 100; ++k) {
    reach.x.push_back(0.21 * std::cos(2 * M_PI * k / 100));
    reach.y.push_back(0.21 * std::sin(2 * M_PI * k / 100));
  }
  p.series.push_back(reach);
  const int shown = std::min<int>(30, static_cast<int>(trs.size()));
  for (int i = 0; i < shown; ++i) {
    // spread the shown samples over the whole set (demonstrations are ordered by target)
    const auto& t = trs[static_cast<std::size_t>(i) * trs.size() / static_cast<std::size_t>(shown)];
    const double x = t.positions[t.positions.size() - 2], y = t.positions.back();
    const bool red = std::hypot(x - env.spec().red[0], y - env.spec().red[1]) < std::hypot(x - env.spec().yellow[0], y - env.spec().yellow[1]);
    plot::Series s{{}, {}, {}, "", red ? plot::Color{214, 39, 40, 0.6} : plot::Color{200, 160, 0, 0.7}, plot::Style::kLine, 1.2};
    for (std::size_t k = 0; k + 1 < t.positions.size(); k += 2) {
      s.x.push_back(t.positions[k]);
      s.y.push_back(t.positions[k + 1]);
    }
    p.series.push_back(std::move(s));
  }
  p.series.push_back({{env.spec().red[0]}, {env.spec().red[1]}, {}, "", plot::kRed, plot::Style::kPoints, 2.0, 2.2});
  p.series.push_back({{env.spec().yellow[0]}, {env.spec().yellow[1]}, {}, "", plot::Color{230, 190, 0}, plot::Style::kPoints, 2.0, 2.2});
  return p;
}


std::unique_ptr<env::Reacher> make_reacher(const nlohmann::json& options) {
  if (!options.is_object()) throw InvalidArgument("Reacher: options must be a JSON object, got " + options.dump());
  env::ReacherSpec spec;
  for (const auto& [key, value] : options.items()) {
    if (key != "layout") throw InvalidArgument("Reacher: unknown option '" + key + "' (options: layout)");
    if (!value.is_number() || !(value.get<double>() > 0 && value.get<double>() < 180))
      throw InvalidArgument("Reacher: layout must be an angle in degrees in (0, 180), got " + value.dump());
    spec = env::symmetric_reacher_layout(value.get<double>());
  }
  return std::make_unique<env::Reacher>(spec);
}

}  // namespace

const env::Reacher& reacher_environment(const nlohmann::json& options) {
  return detail::cached_environment<env::Reacher>(options, make_reacher);
}

PolicyExperiment reacher_experiment(const PolicyExperimentOptions& options) {
  if (options.data_dir.empty())
    throw InvalidArgument("reacher: the demonstrations folder (data_dir) is required (psd generate reacher)");
  options.readings.validate(ReadingScope::kReacher);
  const ReadingSettings settings = options.readings.settings(options, ReadingScope::kReacher);
  const env::Reacher& env = reacher_environment(settings.environment);
  const std::string data = settings.data_set.empty() ? options.data_dir : options.data_dir + "/" + settings.data_set;
  PolicyExperiment x;
  x.title = "Reacher";
  x.variant = settings.environment.empty() ? settings.data_set : settings.environment.dump() + ";" + settings.data_set;
  x.readings_scope = ReadingScope::kReacher;
  x.env = &env;
  x.demos = read_demonstrations(env, data, "demos");
  x.withheld = read_demonstrations(env, data, "demos_withheld");
  x.signal = algo::PsdSignal::kWeightedBestMatch;  // Section 4.3 for Reacher
  x.checkpoint_every = 50;
  x.baseline_rollouts = options.rollouts;
  // the Reacher's own streams (train, evaluation), apart from Point Bot's
  x.streams.of = {{to_string(Learner::kPsd), {20, 2002}},          {to_string(Learner::kPsdAlpha), {21, 2003}},
                  {to_string(Learner::kSubdominance), {23, 2004}}, {to_string(Learner::kPsdAlphaDescent), {24, 2008}},
                  {to_string(Learner::kGail), {50, 2005}},         {to_string(Learner::kRail), {51, 2006}},
                  {to_string(Learner::kInfoGail), {52, 2007}},     {to_string(Learner::kBehaviorCloning), {0, 2001}}};
  x.quick = QuickBudget{10, 5, 200, 100, 200};
  x.paper = kPaper;
  x.table_stem = env.name();
  x.share_column = "red_target_fraction";
  x.share_label = "red-target rollouts";
  x.share_name = "red-target share";
  x.share = [&env](const std::vector<env::Trajectory>& t) { return red_share(env, t); };
  x.figures = [&env, demos = x.demos.trajectories](const std::string& dir, const PolicyExperimentRollouts& r) {
    plot::save_figure(dir + "/figure_reacher",
                      {path_panel(env, "(a) demonstrations", demos), path_panel(env, "(b) behaviour cloning", r.at(Learner::kBehaviorCloning)),
                       path_panel(env, "(c) GAIL", r.at(Learner::kGail)), path_panel(env, "(d) InfoGAIL*", r.at(Learner::kInfoGail)),
                       path_panel(env, "(e) PSD", r.at(Learner::kPsd)), path_panel(env, "(f) PSD-alpha*", r.at(Learner::kPsdAlpha)),
                       path_panel(env, "(g) RAIL", r.at(Learner::kRail)), path_panel(env, "(h) subdominance min.", r.at(Learner::kSubdominance))},
                      4, 1800, 960);
    return std::vector<std::string>{dir + "/figure_reacher.png", dir + "/figure_reacher.svg"};
  };
  x.closing_note = "Our experts, targets and demonstrations are our own (docs/reacher.md); the paper's values are typed in from "
                   "its Table 2 for comparison.";
  return x;
}

PolicyExperimentReport run_reacher(const PolicyExperimentOptions& options) {
  return run_policy_experiment(reacher_experiment(options), options);
}

EnvironmentEntry reacher_entry() {
  EnvironmentEntry e;
  e.id = env::kReacherName;
  e.title = "Reacher";
  e.help = "Table 2's Reacher rows and Figure 8's Reacher panels (Section 4.3)";
  e.make = [](const nlohmann::json& options) -> std::unique_ptr<env::Environment> { return make_reacher(options); };
  e.defaults = reacher_options;
  e.experiment = reacher_experiment;
  e.readings = ReadingScope::kReacher;
  e.needs_data_files = true;
  e.generate = generate_reacher_data;
  return e;
}

}  // namespace psd::experiments
