#include "psd/experiments/lava_world_data.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/io/csv.hpp"

namespace psd::experiments {

LavaWorldData make_lava_world_data(const env::GridWorld& world, int near, int num_demos) {
  const auto classes = env::enumerate_goal_features(world);
  const auto n = static_cast<Eigen::Index>(classes.size());
  Matrix f(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) f.row(i) = classes[i].features.transpose();
  const SampleSet all(f, {}, env::GridWorld::feature_names());
  const std::vector<int> front = dominance::pareto_front(all, Sense::kCost);
  std::vector<std::pair<double, int>> distance;  // (d, class)
  for (Eigen::Index i = 0; i < n; ++i) {
    double d = std::numeric_limits<double>::infinity();
    for (int p : front)
      if ((f.row(p).array() <= f.row(i).array()).all()) d = std::min(d, (f.row(i) - f.row(p)).sum());
    distance.push_back({d, static_cast<int>(i)});
  }
  std::vector<int> cand, far;
  for (const auto& [d, i] : distance) (d <= near ? cand : far).push_back(i);
  // classes come sorted by (red, white); stable sort by distance keeps that as the tie-break
  std::stable_sort(far.begin(), far.end(), [&](int a, int b) { return distance[a].first < distance[b].first; });
  if (static_cast<int>(far.size()) < num_demos)
    throw InvalidArgument("make_lava_world_data: only " + std::to_string(far.size()) +
                          " trajectories are farther than " + std::to_string(near) + " from the frontier");
  far.resize(num_demos);
  auto make = [&](const std::vector<int>& rows) {
    Matrix g(static_cast<Eigen::Index>(rows.size()), 2);
    std::vector<std::string> ids;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      g.row(static_cast<Eigen::Index>(r)) = f.row(rows[r]);
      ids.push_back(classes[rows[r]].actions);
    }
    return SampleSet(g, {}, env::GridWorld::feature_names(), {}, ids);
  };
  return {make(cand), make(far)};
}

void write_lava_world_data(const LavaWorldData& data, const std::string& dir) {
  std::filesystem::create_directories(dir);
  io::write_sample_set_csv(dir + "/candidates.csv", data.candidates);
  io::write_sample_set_csv(dir + "/demos.csv", data.demos);
}

}  // namespace psd::experiments
