#include "psd/env/grid_world.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "psd/core/error.hpp"

namespace psd::env {

GridWorld::GridWorld(std::vector<std::string> layout, int horizon) : layout_(std::move(layout)), horizon_(horizon) {
  if (layout_.empty() || layout_[0].empty()) throw InvalidArgument("GridWorld: empty layout");
  if (horizon < 1) throw InvalidArgument("GridWorld: horizon must be >= 1, got " + std::to_string(horizon));
  rows_ = static_cast<int>(layout_.size());
  cols_ = static_cast<int>(layout_[0].size());
  for (int r = 0; r < rows_; ++r) {
    if (static_cast<int>(layout_[r].size()) != cols_) throw InvalidArgument("GridWorld: rows differ in length");
    for (int c = 0; c < cols_; ++c) {
      const char ch = layout_[r][c];
      const int cell = r * cols_ + c;
      if (ch == 'S') {
        if (start_ >= 0) throw InvalidArgument("GridWorld: more than one start 'S'");
        start_ = cell;
      } else if (ch == 'G') {
        if (goal_ >= 0) throw InvalidArgument("GridWorld: more than one goal 'G'");
        goal_ = cell;
      } else if (ch != '.' && ch != 'L') {
        throw InvalidArgument(std::string("GridWorld: unknown cell '") + ch + "' (use . L S G)");
      }
      lava_.push_back(ch == 'L');
    }
  }
  if (start_ < 0 || goal_ < 0) throw InvalidArgument("GridWorld: layout needs one 'S' and one 'G'");
}

int GridWorld::step(int cell, int action) const {
  static constexpr int kDr[kNumGridActions] = {0, 1, 0, -1};
  static constexpr int kDc[kNumGridActions] = {1, 0, -1, 0};
  const int r = cell / cols_ + kDr[action], c = cell % cols_ + kDc[action];
  if (r < 0 || r >= rows_ || c < 0 || c >= cols_) return cell;
  return r * cols_ + c;
}

Vector GridWorld::step_features(int cell) const {
  Vector f(2);
  f << (lava_[cell] ? 0.0 : 1.0), (lava_[cell] ? 1.0 : 0.0);
  return f;
}

Vector GridWorld::features_of(const std::string& actions) const {
  if (actions.empty() || static_cast<int>(actions.size()) > horizon_)
    throw InvalidArgument("actions '" + actions + "' must have 1 to " + std::to_string(horizon_) + " steps");
  Vector f = Vector::Zero(2);
  int cell = start_;
  for (std::size_t t = 0; t < actions.size(); ++t) {
    const char* at = std::find(kGridActionLetters, kGridActionLetters + kNumGridActions, actions[t]);
    if (at == kGridActionLetters + kNumGridActions)
      throw InvalidArgument(std::string("unknown action '") + actions[t] + "' (use R D L U)");
    if (cell == goal_) throw InvalidArgument("actions '" + actions + "' continue after reaching the goal");
    cell = step(cell, static_cast<int>(at - kGridActionLetters));
    f += step_features(cell);
  }
  if (cell != goal_) throw InvalidArgument("actions '" + actions + "' do not end on the goal");
  return f;
}

std::map<std::pair<int, int>, double> goal_arrivals(const GridWorld& world,
                                                    const std::function<double(int t, int cell, int action)>& weight) {
  using Key = std::tuple<int, int, int>;  // cell, white, red
  std::map<Key, double> mass{{{world.start(), 0, 0}, 1.0}};
  std::map<std::pair<int, int>, double> arrivals;  // (white, red) -> mass
  for (int t = 0; t < world.horizon(); ++t) {
    std::map<Key, double> next;
    for (const auto& [key, p] : mass) {
      const auto [cell, white, red] = key;
      for (int a = 0; a < kNumGridActions; ++a) {
        const double q = p * weight(t, cell, a);
        if (q <= 0) continue;
        const int to = world.step(cell, a);
        const int w = white + (world.is_lava(to) ? 0 : 1), r = red + (world.is_lava(to) ? 1 : 0);
        if (to == world.goal()) arrivals[{w, r}] += q;
        else next[{to, w, r}] += q;
      }
    }
    mass = std::move(next);
  }
  return arrivals;
}

GridWorld lava_world() {
  return GridWorld({".....", "SLLL.", "...L.", "...LG"}, 10);
}

std::vector<FeatureClass> enumerate_goal_features(const GridWorld& world) {
  // path counts, keyed (red, white) for the (red, white) order of the classes
  std::map<std::pair<int, int>, double> counts;
  for (const auto& [wr, count] : goal_arrivals(world, [](int, int, int) { return 1.0; })) counts[{wr.second, wr.first}] = count;
  // representatives: the first goal-reaching sequence of each class in action order
  std::map<std::pair<int, int>, std::string> first;
  std::string path;
  auto dfs = [&](auto&& self, int cell, int white, int red) -> void {
    for (int a = 0; a < kNumGridActions; ++a) {
      const int to = world.step(cell, a);
      const int w = white + (world.is_lava(to) ? 0 : 1), r = red + (world.is_lava(to) ? 1 : 0);
      path.push_back(kGridActionLetters[a]);
      if (to == world.goal()) first.try_emplace({r, w}, path);
      else if (static_cast<int>(path.size()) < world.horizon()) self(self, to, w, r);
      path.pop_back();
    }
  };
  dfs(dfs, world.start(), 0, 0);
  std::vector<FeatureClass> out;
  for (const auto& [rw, count] : counts) {
    Vector f(2);
    f << rw.second, rw.first;
    out.push_back({f, count, first.at(rw)});
  }
  return out;
}

}  // namespace psd::env
