#pragma once
// The readings of the paper behind Table 2 (docs/readings.md): each choice
// the paper leaves open is a switch of one table (reading_catalogue), and
// each of its values is a named change of the run's settings, written in the
// types of the code that reads them (ReadingSettings: the environment's
// keyword options, the demonstration set, the Algorithm 1 runs' options, the
// evaluation's). `psd reproduce pointbot|reacher --reading key=value` and
// `psd study table2` choose values; every output records them
// (Readings::label).
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/psd_policy_gradient.hpp"

namespace psd::experiments {

struct PolicyExperimentOptions;

// How the evaluation scores the learners (Table 2's protocol, Section 4.1).
enum class Scoring { kWithheld, kTrainingLeaveOneOut };  // against the withheld set, or the training set leave-one-out
enum class DemoRow { kAsScored, kLeaveOneOut };          // the Demonstrations row's Pareto dominance
enum class ThetaDistribution { kSimplex, kCube };        // the random reward weights
enum class FeatureScale { kRaw, kStandardized };         // the features the claims' strict rate weighs

struct EvaluationOptions {
  Scoring scoring = Scoring::kWithheld;
  DemoRow demo_row = DemoRow::kAsScored;
  ThetaDistribution theta = ThetaDistribution::kSimplex;
  FeatureScale theta_features = FeatureScale::kRaw;
  int scored_rollouts = 0;  // each learner scored on its first n evaluation rollouts; 0: all
  // Pareto dominance within this fraction of each feature's range over the
  // demonstrations compared with (0: exact comparisons)
  double pareto_tolerance = 0;
};

// What the readings set, for one run.
struct ReadingSettings {
  // the data: the environment's keyword options (EnvironmentEntry::make)
  // and the demonstration set, a subfolder of the data folder ("": the folder itself; Point Bot's headline
  // is paper_like/, docs/data.md)
  nlohmann::json environment = nlohmann::json::object();
  std::string data_set;
  // the demonstrations drawn again, in memory, in this environment by the
  // experiment's own demonstrator with its seeds (the shipped files were
  // drawn in the headline environment); excludes a data_set
  bool regenerate_demonstrations = false;
  // every Algorithm 1 run (algo::PsdTrainerOptions)
  double matching_lambda = 1e-3;             // the weight on ||gamma||^2 as our solver takes it (gamma of mass 1)
  std::optional<algo::PsdSignal> signal;     // the signal where it is not the experiment's own
  bool standardize_features = false;         // train on f_k * K / sigma_k (algo::standardized_feature_scale)
  algo::AlphaUpdate alpha_update = algo::AlphaUpdate::kAscent;  // PSD-alpha*'s; its ablation row takes the other
  algo::ModelSelection alpha_selection = algo::ModelSelection::kCurrentAlpha;  // PSD-alpha*'s kept policy (C.2)
  // the baselines: InfoGAIL*'s modes start from the seed's behaviour cloning of all demonstrations
  // (Section 4.3), or from behaviour cloning on each mode's demonstrations
  bool infogail_per_mode_init = false;
  // every policy learner's network (behaviour cloning, and all that start from it): a standard deviation
  // that depends on the observation (Appendix C), or one parameter per action dimension
  algo::PolicyStd policy_std = algo::PolicyStd::kState;
  EvaluationOptions evaluation;
};

// Which experiment a reading applies to.
enum class ReadingScope { kBoth, kPointBot, kReacher };

// One value of a switch: its name and the change it makes to the settings
// (given the run's options: the paper's lambda, the rollouts per iteration).
struct ReadingValue {
  std::string name;
  std::function<void(ReadingSettings&, const PolicyExperimentOptions&)> apply;
};

// One switch: its key, its values (the headline first), the experiments that
// have it, what it acts on, its section of docs/readings.md, and its literal
// value (the paper's words taken literally; empty when the headline already is).
struct ReadingSwitch {
  std::string key;
  std::vector<ReadingValue> values;
  ReadingScope scope;
  std::string acts_on;
  std::string anchor;  // "docs/readings.md#episode"
  std::string literal;
  // the value names, the headline's first
  std::vector<std::string> value_names() const;
};
const std::vector<ReadingSwitch>& reading_catalogue();

// The values chosen for a run: every switch at its headline value unless set.
class Readings {
 public:
  // "key=value" with a key and value of the catalogue; InvalidArgument naming
  // the key and the values it takes otherwise.
  void set(std::string_view key_value);
  // The value of `key` as text ("goal", ...).
  std::string get(std::string_view key) const;
  // "headline", or the changed switches as "key=value;key=value" in catalogue order.
  std::string label() const;
  bool is_headline() const { return chosen_.empty(); }
  // InvalidArgument when a switch is changed that `scope` does not have, or
  // when two changed switches set the demonstration set, or one picks a
  // shipped set and another draws the demonstrations again (no such data).
  void validate(ReadingScope scope) const;
  // The settings of a run of an experiment of `scope` with these readings:
  // the value of each of its switches applied in catalogue order.
  ReadingSettings settings(const PolicyExperimentOptions& options, ReadingScope scope = ReadingScope::kBoth) const;

  friend bool operator==(const Readings&, const Readings&) = default;

 private:
  std::map<std::string, std::string> chosen_;  // key -> value, the changed switches only
};

// The switches an experiment has (scope kBoth or its own).
std::vector<const ReadingSwitch*> reading_switches(ReadingScope scope);

// Every literal value of the experiment's switches at once (docs/readings.md).
Readings all_literal_readings(ReadingScope scope);

// The lines of `--help` that list the switches of `scope`.
std::string readings_help(ReadingScope scope);

}  // namespace psd::experiments
