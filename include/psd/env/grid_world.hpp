#pragma once
// Deterministic grid worlds with per-step cost features (Lava World, Sec. 4.2).
// Cells are indexed r * cols + c. Four cardinal moves; a move into the outer
// wall leaves the agent in place. An episode ends on entering the goal or at
// the horizon. Each step adds the feature vector of the cell it ends on:
// (1, 0) for a white cell, (0, 1) for a red (lava) cell.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "psd/core/sample_set.hpp"

namespace psd::env {

inline constexpr int kNumGridActions = 4;
// Action letters in enumeration order: Right, Down, Left, Up.
inline constexpr char kGridActionLetters[kNumGridActions] = {'R', 'D', 'L', 'U'};

class GridWorld {
 public:
  // layout: equal-length rows of '.' (white), 'L' (lava), 'S' (the start,
  // white) and 'G' (the goal, white); exactly one S and one G. horizon >= 1.
  GridWorld(std::vector<std::string> layout, int horizon);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int num_cells() const { return rows_ * cols_; }
  int start() const { return start_; }
  int goal() const { return goal_; }
  int horizon() const { return horizon_; }
  const std::vector<std::string>& layout() const { return layout_; }
  bool is_lava(int cell) const { return lava_[cell]; }
  // the cell reached from `cell` by `action` (0..3), staying put at walls
  int step(int cell, int action) const;
  // feature vector of a step that ends on `cell`: (white, red)
  Vector step_features(int cell) const;
  static std::vector<std::string> feature_names() { return {"white", "red"}; }
  // Throws InvalidArgument unless `actions` (letters R, D, L, U) ends on
  // the goal exactly at its last step within the horizon; returns the features.
  Vector features_of(const std::string& actions) const;

 private:
  std::vector<std::string> layout_;
  int rows_ = 0, cols_ = 0, start_ = -1, goal_ = -1, horizon_ = 0;
  std::vector<bool> lava_;
};

// The Lava World used by `psd reproduce lava-world` (docs/lava_world.md):
//   . . . . .
//   S L L L .
//   . . . L .
//   . . . L G      horizon 10
GridWorld lava_world();

// One distinct feature vector of the goal-reaching trajectories.
struct FeatureClass {
  Vector features;      // (white, red)
  double path_count;    // number of action sequences with these features
  std::string actions;  // the first such sequence in R < D < L < U order
};

// Every distinct feature vector of trajectories that reach the goal within
// the horizon, sorted by (red, white), with path counts and a representative
// action sequence. Exact: dynamic programming over (cell, features) for the
// counts, depth-first search in action order for the representatives.
std::vector<FeatureClass> enumerate_goal_features(const GridWorld& world);

// The forward pass over (cell, white steps, red steps) both of the above
// rest on: `mass` starts as 1 at the start cell; at each of the horizon's
// steps every state's mass times weight(t, cell, action) (skipped when not
// > 0) moves along each action, and what enters the goal is added to the
// returned map at (white, red). weight = policy probabilities gives
// trajectory probabilities; weight = 1 gives path counts. O(horizon x
// states x actions) with states the reachable (cell, white, red).
std::map<std::pair<int, int>, double> goal_arrivals(const GridWorld& world,
                                                    const std::function<double(int t, int cell, int action)>& weight);

}  // namespace psd::env
