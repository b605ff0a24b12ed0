#pragma once
// The demonstration sets that readings pick (docs/readings.md): folders
// inside an experiment's data folder, beside its headline set.
namespace psd::experiments {

// Point Bot, episode=fixed-horizon: every episode runs the full horizon.
inline constexpr const char* kPointBotFixedHorizonDir = "fixed_horizon";
// Point Bot, demos=paper-like (the headline): the click demonstrator chosen by docs/data.md's rule.
inline constexpr const char* kPointBotPaperLikeDir = "paper_like";
// Point Bot, demos=calibrated: psd generate pointbot --calibrate's set.
inline constexpr const char* kPointBotCalibratedDir = "calibrated";
// Reacher, targets=same-side-shared-p: the same-side targets, one expert
// probability per demonstration set.
inline constexpr const char* kReacherSharedPDir = "shared_p";
// Reacher, targets=symmetric (the headline): docs/data.md's paper-like set,
// drawn for the targets at +-kReacherPaperLikeLayout degrees by its own
// experts (beside it), one shared expert probability.
inline constexpr const char* kReacherPaperLikeDir = "paper_like";
inline constexpr double kReacherPaperLikeLayout = 60;

}  // namespace psd::experiments
