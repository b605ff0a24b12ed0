// Table 2's learners, one row each (learners.hpp), and what every row shares.
#include "psd/experiments/learners.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "policy_baselines.hpp"
#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "policy_units.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/core/sha256.hpp"
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

LearnerStreams SeedStreams::streams_of(const std::string& name) const {
  const auto it = of.find(name);
  if (it != of.end()) return it->second;
  // a learner without constants: two streams from the name's digest, above every constant in use
  const std::string digest = sha256_hex("psd seed stream: " + name);
  const std::uint64_t base = std::stoull(digest.substr(0, 15), nullptr, 16) | (std::uint64_t{1} << 62);
  return {base, base + 1};
}

SeedStreams pointbot_seed_streams() {
  SeedStreams s;
  s.of = {{to_string(Learner::kPsd), {10, 1002}},
          {to_string(Learner::kPsdAlpha), {11, 1003}},
          {to_string(Learner::kPsdNoisy), {12, 1005}},
          {to_string(Learner::kSubdominance), {13, 1006}},
          {to_string(Learner::kPsdAlphaDescent), {14, 1010}},
          {to_string(Learner::kGail), {40, 1007}},
          {to_string(Learner::kRail), {41, 1008}},
          {to_string(Learner::kInfoGail), {42, 1009}},
          {to_string(Learner::kBehaviorCloning), {0, 1001}},
          {to_string(Learner::kBehaviorCloningNoisy), {0, 1004}}};
  return s;
}

LearnerStreams LearnerUnit::streams() const {
  return experiment.streams.streams_of(learner.stream.empty() ? learner.name : learner.stream);
}

const Demonstrations& LearnerUnit::demos() const {
  if (learner.data == LearnerData::kTraining) return experiment.demos;
  if (!experiment.noisy) throw InvalidArgument(learner.name + ": the experiment has no noisy set");
  return *experiment.noisy;
}

std::uint64_t LearnerUnit::evaluation_seed() const { return Rng::child(seed, streams().eval).next_u64(); }
std::uint64_t LearnerUnit::training_seed() const { return Rng::child(seed, streams().train).next_u64(); }

std::vector<env::Trajectory> LearnerUnit::evaluate(const algo::GaussianMlp& policy) const {
  return evaluation_rollouts(*experiment.env, policy, options.eval_rollouts, evaluation_seed());
}

namespace {

// the direction the readings give PSD-alpha*, or its opposite (the ablation row)
algo::AlphaUpdate alpha_update(algo::AlphaUpdate read, bool opposite) {
  if (!opposite) return read;
  return read == algo::AlphaUpdate::kAscent ? algo::AlphaUpdate::kDescent : algo::AlphaUpdate::kAscent;
}

// the run of an Algorithm 1 row under the unit (demos: its data's feature set; init may be null)
PsdRun psd_run(const Algorithm1Learner& a, const LearnerUnit& u, const SampleSet* demos) {
  const PolicyExperimentOptions& o = u.options;
  const algo::AlphaUpdate update =
      a.learn_alpha ? alpha_update(o.readings.settings(o, u.experiment.readings_scope).alpha_update, a.opposite_alpha_update) : algo::AlphaUpdate::kAscent;
  return PsdRun{a.name,         a.file,    demos,  u.initial, a.learn_alpha, a.learn_alpha ? o.alpha_iterations : o.iterations,
                u.streams().train, update, a.signal, u.streams().eval};
}

// the baselines' settings for a unit: its seed, checkpoints, progress and budget
BaselineSettings baselines_of(const LearnerUnit& u) {
  return baseline_settings(psd_settings(u), bc_options(u.experiment, u.options, u.seed), u.options.gail_iterations,
                           u.experiment.baseline_rollouts);
}

// the options of an adversarial run that decide its numbers (not its checkpoint)
nlohmann::json gail_inputs(const algo::GailOptions& g) {
  nlohmann::json j = g;
  j.erase("checkpoint_every");
  return j;
}

double gail_work(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  return static_cast<double>(o.gail_iterations) * x.baseline_rollouts;
}

LearnerSpec adversarial_learner(Learner learner, const char* file, int row, bool rail) {
  LearnerSpec s;
  s.name = to_string(learner);
  s.file = file;
  s.row = row;
  s.work = gail_work;
  const auto settings = [rail](const LearnerUnit& u) {
    BaselineSettings b = baselines_of(u);
    (rail ? b.rail_stream : b.gail_stream) = u.streams().train;
    return b;
  };
  s.inputs = [settings, rail](const LearnerUnit& u) {
    return nlohmann::json{{"trainer", gail_inputs(adversarial_options(settings(u), rail))}};
  };
  s.train = [settings, rail](const LearnerUnit& u) {
    const algo::GailResult r = train_adversarial(*u.experiment.env, u.demos().trajectories, *u.initial, settings(u), rail);
    LearnerResult out;
    out.rollouts = u.evaluate(r.policy);
    out.files = adversarial_files(*u.experiment.env, r, rail);
    if (u.figures) out.curves.push_back(gail_curve_panel(rail ? "RAIL" : "GAIL", r.log));
    return out;
  };
  return s;
}

LearnerSpec infogail_learner() {
  LearnerSpec s;
  s.name = to_string(Learner::kInfoGail);
  s.file = "infogail";
  s.row = 4;
  // one GAIL run per mode
  s.work = [](const PolicyExperiment& x, const PolicyExperimentOptions& o) {
    std::set<std::string> modes(x.demos.labels.begin(), x.demos.labels.end());
    return gail_work(x, o) * static_cast<double>(std::max<std::size_t>(1, modes.size()));
  };
  const auto settings = [](const LearnerUnit& u) {
    BaselineSettings b = baselines_of(u);
    b.infogail_stream = u.streams().train;
    return b;
  };
  // infogail-init: every mode from the seed's behaviour cloning (the headline) or per mode
  const auto per_mode = [](const LearnerUnit& u) {
    return u.options.readings.settings(u.options, u.experiment.readings_scope).infogail_per_mode_init;
  };
  s.inputs = [settings, per_mode](const LearnerUnit& u) {
    const algo::OracleInfoGailOptions info = infogail_options(settings(u));
    nlohmann::json trainer{{"gail", gail_inputs(info.gail)}, {"seed", info.seed}};
    if (per_mode(u)) trainer["bc"] = info.bc;
    trainer["start"] = per_mode(u) ? "behaviour cloning per mode" : "the seed's behaviour cloning";
    return nlohmann::json{{"trainer", trainer}};
  };
  s.train = [settings, per_mode](const LearnerUnit& u) {
    BaselineSettings b = settings(u);
    if (!per_mode(u)) b.infogail_initial = *u.initial;
    const InfoGailRun r = train_infogail(*u.experiment.env, u.demos().trajectories, u.demos().labels, b);
    LearnerResult out;
    out.rollouts = mixture_evaluation_rollouts(*u.experiment.env, r.result.mixture, u.options.eval_rollouts, u.evaluation_seed());
    out.files = infogail_files(*u.experiment.env, r);
    if (u.figures)
      for (std::size_t m = 0; m < r.result.runs.size(); ++m) out.curves.push_back(gail_curve_panel(r.names[m], r.result.runs[m].log));
    return out;
  };
  return s;
}

// behaviour cloning: the seed's phase-1 policy, evaluated (on the training set, its bc.json)
LearnerSpec behavior_cloning_learner(Learner learner, LearnerData data, int row) {
  LearnerSpec s;
  s.name = to_string(learner);
  s.file = data == LearnerData::kTraining ? "bc" : "bc_noisy";
  s.row = row;
  s.data = data;
  s.work = [](const PolicyExperiment&, const PolicyExperimentOptions&) { return 0.0; };
  s.inputs = [](const LearnerUnit&) { return nlohmann::json::object(); };
  s.train = [data](const LearnerUnit& u) {
    LearnerResult out;
    out.rollouts = u.evaluate(*u.initial);
    if (data == LearnerData::kTraining) out.files = {{"bc.json", u.initial->to_json()}};
    return out;
  };
  return s;
}

}  // namespace

LearnerSpec algorithm1_learner(const Algorithm1Learner& a) {
  LearnerSpec s;
  s.name = a.name;
  s.file = a.file;
  s.stream = a.stream;
  s.row = a.row;
  s.data = a.data;
  s.extra = a.extra;
  s.work = [learn_alpha = a.learn_alpha](const PolicyExperiment&, const PolicyExperimentOptions& o) {
    return static_cast<double>(learn_alpha ? o.alpha_iterations : o.iterations) * o.rollouts;
  };
  s.inputs = [a](const LearnerUnit& u) {
    const SampleSet demos = env::feature_set(*u.experiment.env, u.demos().trajectories, u.demos().labels);
    return nlohmann::json{{"trainer", algo::psd_trainer_inputs(run_trainer_options(psd_run(a, u, &demos), psd_settings(u)))},
                          {"curve", a.curve && u.figures}};
  };
  s.train = [a](const LearnerUnit& u) {
    const env::Environment& env = *u.experiment.env;
    const SampleSet demos = env::feature_set(env, u.demos().trajectories, u.demos().labels);
    const PsdRun run = psd_run(a, u, &demos);
    PSD_ASSERT(run.init, "algorithm1_learner: no initial policy");
    const algo::PsdTrainResult trained = std::move(train_psd_runs(env, {run}, psd_settings(u)).front());
    LearnerResult out;
    out.rollouts = u.evaluate(trained.best_policy);
    out.files = {{"progress_" + run.file + ".csv", progress_csv(trained.log, env.feature_names())},
                 {run.file + ".json", trained.best_policy.to_json()}};
    if (a.curve && u.figures) out.curves.push_back(training_curve_panel(run.name, trained.log));
    return out;
  };
  return s;
}

std::vector<LearnerSpec> table2_learners() {
  const auto psd = [](Learner l, const char* file, int row) {
    Algorithm1Learner a;
    a.name = to_string(l);
    a.file = file;
    a.row = row;
    return a;
  };
  Algorithm1Learner plain = psd(Learner::kPsd, "psd", 5);
  plain.curve = true;
  Algorithm1Learner alpha = psd(Learner::kPsdAlpha, "psd_alpha", 6);
  alpha.learn_alpha = true;
  alpha.curve = true;
  Algorithm1Learner descent = psd(Learner::kPsdAlphaDescent, "psd_alpha_descent", 8);
  descent.learn_alpha = true;
  descent.opposite_alpha_update = true;
  descent.extra = true;
  Algorithm1Learner subdominance = psd(Learner::kSubdominance, "subdominance", 7);
  subdominance.signal = algo::PsdSignal::kAverageSubdominance;
  Algorithm1Learner noisy = psd(Learner::kPsdNoisy, "psd_noisy", 5);
  noisy.data = LearnerData::kNoisy;
  // subdominance minimisation with alpha learned as PSD-alpha*'s (an extra row, docs/learners.md)
  Algorithm1Learner subdominance_alpha;
  subdominance_alpha.name = kSubdominanceAlphaName;
  subdominance_alpha.file = "subdominance_alpha";
  subdominance_alpha.row = 9;
  subdominance_alpha.extra = true;
  subdominance_alpha.learn_alpha = true;
  subdominance_alpha.signal = algo::PsdSignal::kAverageSubdominance;
  return {algorithm1_learner(plain),
          algorithm1_learner(alpha),
          algorithm1_learner(descent),
          algorithm1_learner(subdominance),
          algorithm1_learner(subdominance_alpha),
          algorithm1_learner(noisy),
          adversarial_learner(Learner::kGail, "gail", 2, false),
          adversarial_learner(Learner::kRail, "rail", 3, true),
          infogail_learner(),
          behavior_cloning_learner(Learner::kBehaviorCloning, LearnerData::kTraining, 1),
          behavior_cloning_learner(Learner::kBehaviorCloningNoisy, LearnerData::kNoisy, 1)};
}

std::vector<const LearnerSpec*> learners_of_run(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  std::vector<const LearnerSpec*> out;
  for (const LearnerSpec& l : x.learners) {
    if (l.extra && !o.extras) continue;
    if (l.data == LearnerData::kNoisy && !runs_noisy_set(x, o)) continue;
    out.push_back(&l);
  }
  return out;
}

void validate_learners(const std::vector<LearnerSpec>& learners) {
  std::set<std::string> names, files, streams;
  for (const LearnerSpec& l : learners) {
    if (l.name.empty() || l.file.empty()) throw InvalidArgument("a learner of the table has no name or no file stem");
    if (!l.work || !l.inputs || !l.train) throw InvalidArgument("learner " + l.name + ": work, inputs and train are all needed");
    if (!names.insert(l.name).second) throw InvalidArgument("two learners are named " + l.name);
    if (!files.insert(l.file).second) throw InvalidArgument("learner " + l.name + ": file stem " + l.file + " is taken");
    if (!streams.insert(l.stream.empty() ? l.name : l.stream).second)
      throw InvalidArgument("learner " + l.name + ": another learner draws from its seed streams");
  }
}

}  // namespace psd::experiments
