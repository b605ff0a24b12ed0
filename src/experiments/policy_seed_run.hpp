#pragma once
// Internal: one seed of a policy-model experiment (every learner trained and
// evaluated), the work unit that psd's work queue hands to a thread or an MPI
// rank, and its encoding for the trip back to the root.
#include <cstdint>
#include <string>
#include <vector>

#include "policy_baselines.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

struct SeedRun {
  std::vector<PolicyRow> table, noisy;  // noisy: BC and PSD trained on the noisy set
  PolicyExperimentRollouts rollouts;    // the evaluation rollouts (kept for the figures only)
  std::vector<TextFile> files;          // the learners' files, for the seed's folder
  std::vector<plot::Panel> curves;      // training curves (kept for the figures only)
};

// Trains and evaluates every learner of seed `seed`; checkpoints go to
// dir/checkpoints (a folder every rank sees), nothing else is written.
// label prefixes the progress reports; keep_figure_data keeps the rollouts
// and the curves (the figures show the first seed).
SeedRun run_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed, const std::string& dir,
                 const std::string& label, bool keep_figure_data);

// CBOR bytes, every double kept bit for bit.
std::string encode(const SeedRun& run);
SeedRun decode_seed_run(const std::string& bytes);

}  // namespace psd::experiments
