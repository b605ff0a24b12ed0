#pragma once
// The readings of the paper behind Table 2 (docs/readings.md): each choice
// the paper leaves open, as a named switch with the headline value as its
// default. `psd reproduce pointbot|reacher --reading key=value` and
// `psd study table2` set them; every output records them (Readings::label).
#include <string>
#include <string_view>
#include <vector>

namespace psd::experiments {

enum class Episode { kGoal, kFixedHorizon };           // episode=goal|fixed-horizon (Point Bot)
enum class PointBotDemos { kScripted, kCalibrated };   // demos=scripted|calibrated (Point Bot)
enum class ExpertProbability { kSchedule, kShared };   // expert-p=schedule|shared (Reacher)
enum class Scoring { kWithheld, kTrainingLeaveOneOut };  // scoring=withheld|training-loo
enum class FeatureScale { kRaw, kStandardized };       // theta-features / train-features=raw|standardized
enum class LambdaMeaning { kWeight, kReciprocal, kPerRollout };  // lambda=weight|reciprocal|per-rollout
enum class Eq10Baseline { kMean, kSum };               // eq10-baseline=mean|sum (Point Bot)
enum class AlphaDirection { kAscent, kDescent };       // alpha-update=ascent|descent
enum class AlphaSelection { kUniform, kCurrent };      // alpha-selection=uniform|current
enum class DemoRow { kAsScored, kLeaveOneOut };        // demo-row=as-scored|loo (the Demonstrations row alone)
enum class ThetaDistribution { kSimplex, kCube };      // theta=simplex|cube (the random reward weights)
enum class EvaluationRollouts { kAll, kFirst200 };     // eval-rollouts=all|200

// Which experiment a reading applies to.
enum class ReadingScope { kBoth, kPointBot, kReacher };

struct Readings {
  Episode episode = Episode::kGoal;
  PointBotDemos pointbot_demos = PointBotDemos::kScripted;
  ExpertProbability expert_p = ExpertProbability::kSchedule;
  Scoring scoring = Scoring::kWithheld;
  FeatureScale theta_features = FeatureScale::kRaw;
  FeatureScale train_features = FeatureScale::kRaw;
  LambdaMeaning lambda = LambdaMeaning::kWeight;
  Eq10Baseline eq10_baseline = Eq10Baseline::kMean;
  AlphaDirection alpha_update = AlphaDirection::kAscent;
  AlphaSelection alpha_selection = AlphaSelection::kUniform;
  DemoRow demo_row = DemoRow::kAsScored;
  ThetaDistribution theta = ThetaDistribution::kSimplex;
  EvaluationRollouts eval_rollouts = EvaluationRollouts::kAll;

  // "key=value" with a key and value of the catalogue; InvalidArgument naming
  // the key and the values it takes otherwise.
  void set(std::string_view key_value);
  // The value of `key` as text ("goal", ...).
  std::string get(std::string_view key) const;
  // "headline", or the changed switches as "key=value;key=value" in catalogue order.
  std::string label() const;
  bool is_headline() const { return label() == "headline"; }
  // InvalidArgument when a switch is changed that `scope` does not have, or
  // for demos=calibrated with episode=fixed-horizon (no such data).
  void validate(ReadingScope scope) const;

  // The matching's lambda as our solver takes it (weight on ||gamma||^2,
  // gamma of total mass 1) for the paper's lambda and `rollouts` per iteration.
  double effective_lambda(double paper_lambda, int rollouts) const;

  friend bool operator==(const Readings&, const Readings&) = default;
};

// One switch: its key, its values (the headline first), the experiments
// that have it, what it acts on, and its literal value (the paper's words
// taken literally; empty when the headline already is).
struct ReadingSwitch {
  std::string key;
  std::vector<std::string> values;
  ReadingScope scope;
  std::string acts_on;
  std::string literal;
};
const std::vector<ReadingSwitch>& reading_catalogue();

// The switches an experiment has (scope kBoth or its own).
std::vector<const ReadingSwitch*> reading_switches(ReadingScope scope);

// Every literal value of the experiment's switches at once (docs/readings.md).
Readings all_literal_readings(ReadingScope scope);

// The lines of `--help` that list the switches of `scope`.
std::string readings_help(ReadingScope scope);

}  // namespace psd::experiments
