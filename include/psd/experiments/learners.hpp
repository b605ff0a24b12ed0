#pragma once
// The learners of the policy-model experiments as a table: each learner of
// Table 2 is one LearnerSpec row (its name, its place in the table, the data
// it trains on, its seed streams by name, what decides its numbers, and how
// it trains). An experiment runs the rows of PolicyExperiment::learners;
// table2_learners() is the paper's. Adding a learner is its algorithm plus
// one row (docs/learners.md, carried out by tests/experiments/learners_test.cpp).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/demonstrations.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

struct PolicyExperiment;
struct PolicyExperimentOptions;
struct LearnerSpec;

// A file of a learner (a policy, a training log), for its seed's folder.
// Under MPI the root writes every output, whichever rank trained the learner.
struct TextFile {
  std::string name;  // relative to the seed's folder
  std::string text;
};

// The child streams of a seed (Rng::child(seed, stream)) a learner draws
// from: `train` for its training, `eval` for its evaluation rollouts.
struct LearnerStreams {
  std::uint64_t train = 0, eval = 0;
};

// An experiment's seed streams by name (a learner's LearnerSpec::stream).
// The built-in learners' are constants, so that the tables already shipped
// reproduce; a name without an entry gets streams derived from the name
// (SHA-256 of it, so a learner added later draws apart from every other).
struct SeedStreams {
  std::map<std::string, LearnerStreams> of;
  LearnerStreams streams_of(const std::string& name) const;
};
// Point Bot's streams (the defaults of PolicyExperiment::streams).
SeedStreams pointbot_seed_streams();

// Where a learner trains: the training demonstrations, or (Point Bot's
// Figure 12) the noisy set, whose rows go into the noisy table.
enum class LearnerData { kTraining, kNoisy };

// What a learner's unit is given: one seed of one experiment.
struct LearnerUnit {
  const PolicyExperiment& experiment;
  const PolicyExperimentOptions& options;  // with the --quick budgets in force
  const LearnerSpec& learner;
  std::uint64_t seed = 0;                  // the seed of this run of --seeds
  std::string dir;                         // the seed's folder: checkpoints/ and the growing progress_<file>.csv
  std::string label;                       // prefix of its progress reports ("seed 3: "), empty with one seed
  bool figures = false;                    // the figure seed: its curve panels are drawn
  // the seed's behaviour cloning on the learner's data: its initial policy
  // (null while only its inputs are computed)
  const algo::GaussianMlp* initial = nullptr;

  LearnerStreams streams() const;  // experiment.streams.streams_of(its stream)
  const Demonstrations& demos() const;  // the set it trains on
  // options.eval_rollouts sampled rollouts of `policy`, seeded by Rng::child(seed, streams().eval)
  std::vector<env::Trajectory> evaluate(const algo::GaussianMlp& policy) const;
  std::uint64_t evaluation_seed() const;
  std::uint64_t training_seed() const;  // Rng::child(seed, streams().train).next_u64()
};

// What a learner's unit returns (its bytes go through psd's work queue and
// the unit cache).
struct LearnerResult {
  std::vector<TextFile> files;                         // for the seed's folder
  std::vector<plot::Panel> curves;                     // its training-curve panels (figure seed only)
  std::vector<env::Trajectory> rollouts;               // its evaluation rollouts: its Table 2 row
};

// One learner: one row of the table.
struct LearnerSpec {
  std::string name;    // the row's method in Table 2 ("PSD"); unique in the table
  std::string file;    // stem of its files (<file>.json, progress_<file>.csv, checkpoints/<file>.json)
  std::string stream;  // its seed streams' name in PolicyExperiment::streams; empty: `name`
  int row = 0;         // its place among Table 2's rows (Demonstrations are 0; ties keep the table's order)
  LearnerData data = LearnerData::kTraining;  // kNoisy: runs only when the experiment has a noisy set, with extras
  bool extra = false;  // runs only with PolicyExperimentOptions::extras
  // rollouts it simulates while training: the work queue starts the longest first
  std::function<double(const PolicyExperiment&, const PolicyExperimentOptions&)> work;
  // what decides its numbers beyond the seed's behaviour cloning and its
  // evaluation rollouts (which every unit's key has): its resolved options
  // (algo/options_json.hpp). Part of its cache key and of config.json.
  std::function<nlohmann::json(const LearnerUnit&)> inputs;
  // trains and evaluates it; LearnerResult::rollouts are its row's
  std::function<LearnerResult(const LearnerUnit&)> train;
};

// The extra row of subdominance minimisation with a learned alpha.
inline constexpr const char* kSubdominanceAlphaName = "Subdominance minimisation (learned alpha)";

// Table 2's learners in unit order (the order of their files and of the
// training-curve panels): PSD, PSD-alpha*, its descent ablation (extra),
// subdominance minimisation, the same with alpha learned (extra), PSD on
// the noisy set, GAIL, RAIL, InfoGAIL*,
// behaviour cloning (its evaluation: it is every seed's first unit) and
// behaviour cloning on the noisy set.
std::vector<LearnerSpec> table2_learners();

// An Algorithm 1 run as a row: PSD and its variants differ in these fields only.
struct Algorithm1Learner {
  std::string name, file, stream;  // stream empty: name
  int row = 0;
  LearnerData data = LearnerData::kTraining;
  bool extra = false;
  bool learn_alpha = false;  // PSD-alpha*: PolicyExperimentOptions::alpha_iterations, else iterations
  // the direction of alpha's update with learn_alpha: the alpha-update reading's, or (ablation) its opposite
  bool opposite_alpha_update = false;
  std::optional<algo::PsdSignal> signal;  // the run's signal where it is not the experiment's
  bool curve = false;  // its training-curve panel is drawn (figure seed)
};
LearnerSpec algorithm1_learner(const Algorithm1Learner& spec);

// The learners an experiment runs under `options` (extras, the noisy set), in table order.
std::vector<const LearnerSpec*> learners_of_run(const PolicyExperiment& experiment, const PolicyExperimentOptions& options);

// InvalidArgument for an empty or repeated name or file, a missing
// function, or a stream of two learners.
void validate_learners(const std::vector<LearnerSpec>& learners);

}  // namespace psd::experiments
