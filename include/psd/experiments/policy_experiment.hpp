#pragma once
// The policy-model experiments of Section 4.3 (Point Bot, Reacher) as one
// runner: an experiment is a description (environment, demonstrations,
// budgets, signal, seed streams, the paper's rows, its figures and claims)
// given to run_policy_experiment, which trains its learners (a table,
// learners.hpp; Table 2's by default: behaviour cloning, PSD and PSD-alpha*
// (Algorithm 1; alpha ascended, and descended as an ablation), subdominance
// minimisation, GAIL, RAIL and InfoGAIL*) for each of several seeds, evaluates each on fresh rollouts against the withheld
// demonstrations (Section 4.1's protocol) and writes Table 2's rows (means
// and standard deviations over seeds), the learners' files, training logs
// and figures (seed 0's).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "psd/algo/common/psd_signal.hpp"
#include "psd/core/error.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/experiments/demonstrations.hpp"
#include "psd/experiments/learners.hpp"
#include "psd/experiments/policy_row.hpp"
#include "psd/experiments/readings.hpp"
#include "psd/experiments/table2_claims.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

// learner, iterations done, total, and a short description of the last one
using RunProgress = std::function<void(const std::string& learner, int done, int total, const std::string& detail)>;

// What a user sets on the command line; the defaults of each experiment come
// from pointbot_options() / reacher_options().
struct PolicyExperimentOptions {
  std::string out_dir;
  std::string data_dir;          // folder with the demonstration files; empty: the experiment's own (or regenerated)
  std::uint64_t seed = 0;        // every random choice derives from it through the experiment's seed streams
  int seeds = 10;                // runs with seeds seed, seed + 1, ...; the table holds their mean and spread (docs/statistics.md)
  bool quick = false;            // the experiment's reduced budgets: seconds
  int jobs = 0;                  // learners trained at once (0: this process's share of the cores, resolve_jobs); results do not depend on it
  int iterations = 1;            // PSD and subdominance minimisation (Algorithm 1 iterations)
  int alpha_iterations = 1;      // PSD-alpha*
  int gail_iterations = 1;       // GAIL, RAIL and each InfoGAIL* mode
  double learning_rate = 3e-4;   // Adam on the policy (PSD runs)
  double alpha_learning_rate = 5e-4;  // Adam on alpha (PSD-alpha*)
  double lambda = 1e-3;          // the paper's lambda of the matching (Readings::lambda says what it weighs)
  Readings readings;             // the readings of the paper (docs/readings.md); default: the headline
  // the descent-alpha ablation row and (Point Bot) the noisy-demonstration
  // runs of Figure 12; psd study runs them under the headline reading only
  bool extras = true;
  // folder of finished learner units, keyed by a hash of each unit's inputs
  // (unit_key) and checked against the build's fingerprint; a unit found
  // there that this code computed is read instead of trained. Empty: none.
  std::string cache_dir;
  // also read units that another build (other code) computed: an explicit
  // choice, counted in PolicyExperimentReport::units and in config.json
  bool reuse_units_across_builds = false;
  // the fingerprint units are stored and looked up with; empty: the build's
  // (psd::build_fingerprint()). A test sets another to stand for edited code.
  std::string code_fingerprint;
  int rollouts = 30;             // per PSD iteration
  int eval_rollouts = 1000;      // per learner, for Table 2
  int num_weights = 1000;        // random simplex reward weights for the dominance rates
  bool resume = false;           // continue from the checkpoints in out_dir/checkpoints
  RunProgress on_progress;       // after each iteration of each learner
  void validate() const;         // InvalidArgument naming the field and the constraint
};

// One seed's outputs.
struct SeedOutputs {
  std::uint64_t seed = 0;
  std::string dir;               // its folder: out_dir for the first seed, out_dir/seed_<seed> for the others
  std::vector<TextFile> files;   // every learner's policy and training log
  std::vector<PolicyRow> table;  // its Table 2 rows (the order of PolicyExperimentReport::table)
};

// The evaluation rollouts of each learner, by its name (LearnerSpec::name), for the figures.
struct PolicyExperimentRollouts {
  std::map<std::string, std::vector<env::Trajectory>> of;
  // the rollouts of the learner named `name`; empty when it did not run
  const std::vector<env::Trajectory>& at(const std::string& name) const;
  const std::vector<env::Trajectory>& at(Learner learner) const { return at(to_string(learner)); }
};

struct PolicyExperimentReport {
  // Demonstrations, BC, GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha*, subdominance
  // minimisation, then (with extras) PSD-alpha* with the other alpha
  // direction: means over seeds, PolicyRow::sd the spread
  std::vector<PolicyRow> table;
  std::vector<std::vector<PolicyRow>> per_seed;
  std::vector<SeedOutputs> seed_outputs;  // per seed, in seed order
  // table2_claims() on the mean table and on each seed's table (comparisons
  // of numbers, for the text), and the claims judged over the seeds by
  // docs/statistics.md (table2_verdicts): what decides them
  std::vector<Claim> claims;
  std::vector<std::vector<Claim>> claims_per_seed;
  std::vector<ClaimVerdict> verdicts;
  PolicyExperimentRollouts figure_rollouts;  // the first seed's evaluation rollouts (the figures')
  std::vector<plot::Panel> training_curves;  // the first seed's training-curve panels
  std::vector<std::string> files;  // the paths written (run_policy_experiment's)
  std::string summary;
  double seconds = 0;  // compute_policy_experiment's wall clock
  // the work units (behaviour cloning per seed, every seed x learner): how
  // many were trained, read from the cache as this build's, and read as
  // another build's (reuse_units_across_builds); summed over MPI ranks
  struct Units {
    int computed = 0, reused = 0, reused_other_build = 0;
  } units;
  // config.json (run_config.hpp): what reruns this report
  nlohmann::json config;
};

// The reduced budgets of --quick.
struct QuickBudget {
  int iterations = 20, gail_iterations = 5, bc_iterations = 200, eval_rollouts = 100, num_weights = 200;
};

struct PolicyExperiment {
  std::string title;                  // "Point Bot": the summary's title
  // the environment and data variant under the readings ("goal", "fixed-horizon", "schedule", "shared"):
  // part of every unit's cache key with the training demonstrations themselves
  std::string variant;
  ReadingScope readings_scope = ReadingScope::kBoth;  // the readings this experiment has
  const env::Environment* env = nullptr;
  Demonstrations demos;               // training demonstrations
  Demonstrations withheld;            // evaluation demonstrations: the same generator, other seeds
  std::optional<Demonstrations> noisy;  // a second, noisier training set for BC and PSD (Point Bot's Figure 12)
  algo::PsdSignal signal = algo::PsdSignal::kDemoNormalization;
  int checkpoint_every = 100;         // iterations between checkpoints of the PSD runs
  int baseline_rollouts = 30;         // rollouts per GAIL iteration
  // the learners, one row each (learners.hpp): Table 2's by default
  std::vector<LearnerSpec> learners = table2_learners();
  // the child streams of a seed each learner draws from, by name; the
  // defaults are Point Bot's, the Reacher's are its own
  SeedStreams streams = pointbot_seed_streams();
  QuickBudget quick;
  std::vector<PaperRow> paper;        // Table 2 of the paper, typed in for comparison
  std::string table_stem;             // table2_<stem>.csv / .md
  std::string share_column, share_label, share_name;  // PolicyRow::mode_share in CSV, Markdown and prose
  std::function<double(const std::vector<env::Trajectory>&)> share;
  // the environment's figures; returns the files written
  std::function<std::vector<std::string>(const std::string& dir, const PolicyExperimentRollouts& rollouts)> figures;
  std::string closing_note;           // the summary's last paragraph
};

// Called on the root as each seed's last learner finishes.
using SeedDone = std::function<void(const SeedOutputs& seed)>;

// The experiment's numbers, policies and logs; writes no output but what a
// long run needs while it trains, in each seed's folder: the learners'
// checkpoints (checkpoints/) and their progress_*.csv, a row appended per
// iteration (write_seed_outputs replaces them with the finished logs). Under MPI every rank
// trains its share of the units and only the root's report is filled (the
// others' are empty).
PolicyExperimentReport compute_policy_experiment(const PolicyExperiment& experiment, const PolicyExperimentOptions& options,
                                                 const SeedDone& on_seed = {});

// Writes a seed's files into its folder and, with several seeds,
// table2_<stem>_seed_<seed>.csv into options.out_dir; returns the paths.
std::vector<std::string> write_seed_outputs(const PolicyExperiment& experiment, const PolicyExperimentOptions& options,
                                            const SeedOutputs& seed);

// Writes the mean table (table2_<stem>.csv and .md), the experiment's
// figures, training_curves.png/.svg, claims.csv (the verdicts), summary.md and config.json into options.out_dir;
// returns the paths. An empty report (another rank's) writes nothing.
std::vector<std::string> write_policy_experiment(const PolicyExperiment& experiment, const PolicyExperimentOptions& options,
                                                 const PolicyExperimentReport& report);

// compute_policy_experiment, writing each seed's outputs as soon as it is
// done, then write_policy_experiment; report.files lists every path.
PolicyExperimentReport run_policy_experiment(const PolicyExperiment& experiment, const PolicyExperimentOptions& options);

}  // namespace psd::experiments
