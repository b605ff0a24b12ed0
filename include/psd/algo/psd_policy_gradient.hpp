#pragma once
// Policy-model PSD, Algorithm 1: each iteration collects rollouts, matches
// them to the demonstrations by quadratically regularised transport with the
// subdominance cost (eq. 8 with the paper's MOSEK lambda), turns the matching
// into per-rollout signals (eq. 10 or 11) and takes a REINFORCE step on
// sum_i a_i sum_t log pi(a_t | s_t). Optionally alpha is learned jointly
// (PSD-alpha*, Section 3.3): by default alpha ascends the matched cost, the
// adversarial weighting of the maximum over theta in eqs. (5)-(6) and Lemma
// B.1 (docs/pointbot.md). The kept policy is the one with the lowest
// regularised matching objective at the reference alpha (uniform) on its own
// iteration's rollouts; for a fixed alpha that is the paper's rule.
//
// Data-parallel (PsdTrainerOptions::communicator with several MPI ranks):
// each rank collects its contiguous share of the iteration's rollouts, the
// features are gathered, the root alone solves the matching, the signals go
// back, and the per-rollout policy gradients are gathered and summed in
// rollout order on every rank, which all take the same Adam step. Rollout i
// uses child streams of (iteration seed, i) whatever rank runs it, so the
// numbers are the single-process run's, bit for bit, for any rank count.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/env/environment.hpp"

namespace psd::algo {

// How PSD-alpha* moves alpha after each matching, the plan held fixed: one
// Adam step up (ascent, the adversarial reading) or down (descent, kept as an
// ablation) the subgradient of the matched cost, then the projection onto
// {sum alpha = 1, alpha >= floor}.
enum class AlphaUpdate { kAscent, kDescent };
// "ascent" or "descent"; InvalidArgument naming alpha_update otherwise.
AlphaUpdate parse_alpha_update(std::string_view text);

// Which objective picks the kept policy of a run with learned alpha: each
// iteration's regularised objective at that iteration's own alpha (C.2's
// "lowest QP objective value" read literally; the default, as Table 2's
// headline), or at the reference (uniform) alpha, so that iterations compare
// under one weighting (the experiments' alpha-selection=uniform). With a
// fixed alpha the two are the same.
enum class ModelSelection { kReferenceAlpha, kCurrentAlpha };

struct PsdTrainerOptions {
  int iterations = 2000;          // Algorithm 1 iterations (C.2: 2000; PSD-alpha*: 4000)
  int rollouts = 30;              // rollouts per iteration (C.2: 30)
  double learning_rate = 3e-5;    // Adam on the policy (C.2: 3e-5)
  double margin = 1e-3;           // subdominance beta (C.2: 0.001)
  double lambda = 1e-3;           // quadratic regularisation of the matching (C.2: 0.001)
  PsdSignal signal = PsdSignal::kDemoNormalization;
  bool learn_alpha = false;       // PSD-alpha*
  double alpha_learning_rate = 5e-4;  // Adam on alpha (C.2: 5e-4)
  double alpha_floor = 0.1;       // alpha kept on {sum alpha = 1, alpha >= floor}
  AlphaUpdate alpha_update = AlphaUpdate::kAscent;
  ModelSelection selection = ModelSelection::kCurrentAlpha;  // C.2
  // per-feature scale of the subdominance: alpha_eff = alpha * scale. Empty:
  // all ones, the raw features as the paper uses them;
  // standardized_feature_scale() gives the K / sigma_k alternative.
  Vector feature_scale;
  std::uint64_t seed = 0;
  int checkpoint_every = 100;     // iterations between checkpoints (0: never)
  std::string checkpoint_path;    // JSON checkpoint written there (temp + rename)
  std::string resume_from;        // checkpoint to resume from (empty: start fresh; every rank reads it)
  // the ranks sharing each iteration's rollouts (default: this process
  // alone); every rank calls train_psd with the same arguments, the root
  // alone writes checkpoints and reports iterations
  distributed::Communicator communicator = distributed::Communicator::single();
  void validate() const;
};

struct IterationLog {
  int iteration = 0;
  double objective = 0;       // regularised matching objective <gamma, C> + lambda ||gamma||^2 at this iteration's alpha
  double matched = 0;         // <gamma, C>
  double selection_objective = 0;  // what model selection compares: the objective at the reference (uniform) alpha,
                                   // or with ModelSelection::kCurrentAlpha the objective itself
  double best_objective = 0;  // lowest selection_objective so far
  double pareto_min = 0, pareto_avg = 0;  // of this iteration's rollouts against the demos
  double marginal_error = 0;  // of the regularised matching
  Vector mean_features;
  Vector alpha;
  double rollout_seconds = 0, matching_seconds = 0, update_seconds = 0;
  // of those, the time in MPI collectives (gathering features and gradients,
  // broadcasting signals; 0 with one process); not kept in checkpoints
  double communication_seconds = 0;
};

struct PsdTrainResult {
  GaussianMlp best_policy;
  GaussianMlp final_policy;
  Vector best_alpha;
  int best_iteration = 0;
  double best_objective = 0;      // its selection_objective
  std::vector<IterationLog> log;  // every iteration, those before a resume restored from the checkpoint
};

// What an iteration callback asks for: go on, or stop after this iteration
// (the result is then that of the iterations done; with a checkpoint path the
// run is checkpointed there, so that resume_from continues it).
// The callback sees the iteration's log and the policy after its update.
enum class IterationControl { kContinue, kStop };
using IterationCallback = std::function<IterationControl(const IterationLog&, const GaussianMlp& policy)>;

// demos: the demonstration features (cost sense, the env's feature names).
// With several ranks, the result of the root is the run's; the other ranks
// return their copy of the final policy (equal to the root's) and a log of
// their own timings (the matching's fields, computed on the root, stay zero
// there), and on_iteration is called on the root only (its answer is
// broadcast, so that every rank stops at the same iteration).
//
// rollouts_of: where the rollouts come from; empty: collect_rollouts(env, ...)
// (batched, in C++). A caller that steps its own environment (psd.train on a
// Python environment) gives the episodes of `options.episodes`, each from
// Rng::child(options.seed, 2 i) for the environment and 2 i + 1 for the
// action noise by convention; env then only names the features and sizes.
using RolloutFunction = std::function<std::vector<env::Trajectory>(const GaussianMlp& policy, const RolloutBatchOptions& options)>;
PsdTrainResult train_psd(const env::Environment& env, const SampleSet& demos, const GaussianMlp& initial,
                         const PsdTrainerOptions& options, const IterationCallback& on_iteration = {},
                         const RolloutFunction& rollouts_of = {});
// The same for an environment stepped elsewhere, known by its spaces alone:
// rollouts_of is required (InvalidArgument otherwise).
PsdTrainResult train_psd(const env::Spaces& spaces, const SampleSet& demos, const GaussianMlp& initial,
                         const PsdTrainerOptions& options, const IterationCallback& on_iteration,
                         const RolloutFunction& rollouts_of);

// The log as CSV, one row per iteration (the progress_<learner>.csv files):
// objectives, Pareto dominance, marginal error, mean features and alpha
// under the environment's feature names, then the four time/ columns (s):
// rollout, matching, update, communication.
std::string progress_csv(const std::vector<IterationLog>& log, const std::vector<std::string>& feature_names);
// Its columns, and one log's values in that order (the iteration as a
// number): what psd.train's log rows hold, unrounded.
std::vector<std::string> progress_columns(const std::vector<std::string>& feature_names);
std::vector<double> progress_values(const IterationLog& log);
// progress_csv's header line and one row of it (each with its newline), and
// the same row as one JSON object on one line, keyed by progress_columns
// (values unrounded): for logs appended while a run trains.
std::string progress_csv_header(const std::vector<std::string>& feature_names);
std::string progress_csv_row(const IterationLog& log);
std::string progress_jsonl_row(const IterationLog& log, const std::vector<std::string>& feature_names);

// scale_k = K / sigma_k with sigma_k the demonstrations' standard deviation
// of feature k (their mean absolute value, at least 1, if it is zero).
Vector standardized_feature_scale(const SampleSet& demos);

// One PSD-alpha* step: Adam on -gradient (ascent) or +gradient (descent),
// then the Euclidean projection onto {sum alpha = 1, alpha >= floor}.
// gradient: dominance::subdominance_gradient(...).alpha of the matched cost at the current plan.
Vector step_alpha(const Vector& alpha, const Vector& gradient, AlphaUpdate update, double floor, Adam& adam);

}  // namespace psd::algo
