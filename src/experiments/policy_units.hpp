#pragma once
// Internal: the work units of a policy-model experiment, which psd's work
// queue hands to threads and MPI ranks, and their encoding for the trip back
// to the root.
//   Phase 1, per seed: behaviour cloning on the training demonstrations (and
//     on the noisy set): the initial policy of every other learner.
//   Phase 2, per seed x learner (a row of PolicyExperiment::learners): one
//     learner trained (an Algorithm 1 run, GAIL, RAIL or InfoGAIL*) or BC
//     itself, then evaluated on its own fresh rollouts.
//   On the root: the seed's Table 2 rows, files and curves from its units.
// A unit's bytes depend on its seed, its learner and the options only, never on the
// thread or rank that ran it.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "policy_runs.hpp"
#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/experiments/learners.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

// One seed's place in the run: the same on every rank.
struct SeedPlan {
  std::uint64_t seed = 0;
  std::string dir;    // its folder (checkpoints in dir/checkpoints: a folder every rank sees)
  std::string label;  // prefix of its progress reports ("seed 3: "), empty with one seed
  bool figures = false;  // the first seed: its rollouts and curves feed the figures
};

// Phase 1: the behaviour-cloning policy of a seed, on the training
// demonstrations or (noisy) on the noisy set, as its JSON.
std::string behavior_cloning_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                                  bool noisy);
// Its options: the defaults with the seed, and the quick budget's iterations.
algo::BehaviorCloningOptions bc_options(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed);

// The initial policies of a seed, decoded from phase 1.
struct SeedStart {
  algo::GaussianMlp bc;
  std::optional<algo::GaussianMlp> bc_noisy;
};

// Whether the noisy training set is used: behaviour cloning and PSD on it (Point Bot with extras).
bool runs_noisy_set(const PolicyExperiment& x, const PolicyExperimentOptions& o);

// The unit of `learner` for a seed (initial: null while only its inputs are asked).
LearnerUnit learner_unit_of(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                            const LearnerSpec& learner, const SeedStart* start);
// The Algorithm 1 runs' shared settings for a unit (its seed, checkpoints, progress, the readings' trainer options).
PsdRunSettings psd_settings(const LearnerUnit& u);

// What a learner's unit reads, as JSON: its row's inputs with its initial
// policy's behaviour cloning and its evaluation rollouts' count and seed.
// config.json lists it per learner.
nlohmann::json learner_inputs(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                              const LearnerSpec& learner);
// The key of a unit in PolicyExperimentOptions::cache_dir: learner_inputs
// with the experiment, its data variant, a SHA-256 of the training
// demonstrations and the seed, so that readings a learner does not read
// share its unit; bc_unit_key: a phase-1 unit (noisy or not). The build's
// fingerprint is checked beside the key (unit_cache.hpp).
std::string unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, const LearnerSpec& learner);
std::string bc_unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, bool noisy);
// The learners of the run, the most work first (LearnerSpec::work; ties in
// table order), so that the queue does not start a long unit last.
std::vector<const LearnerSpec*> learners_longest_first(const PolicyExperiment& x, const PolicyExperimentOptions& o);

// Trains and evaluates one learner of a seed (its row's train).
LearnerResult learner_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                           const SeedStart& start, const LearnerSpec& learner);

struct SeedRun {
  std::vector<PolicyRow> table, noisy;  // noisy: the rows of the learners on the noisy set
  PolicyExperimentRollouts rollouts;    // the evaluation rollouts (figure seed only)
  std::vector<TextFile> files;          // the learners' files, for the seed's folder
  std::vector<plot::Panel> curves;      // training curves (figure seed only)
};

// On the root: a seed's rows, files and curves from its learners' results
// (one per learner of the run, by name).
SeedRun assemble_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                      std::map<std::string, LearnerResult>&& learners);

// CBOR bytes, every double kept bit for bit.
std::string encode(const LearnerResult& result);
LearnerResult decode_learner_result(const std::string& bytes);

}  // namespace psd::experiments
