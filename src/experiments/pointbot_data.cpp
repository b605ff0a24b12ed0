#include "psd/experiments/pointbot_data.hpp"

#include <filesystem>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/io/csv.hpp"

namespace psd::experiments {

PointBotDemos make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy) {
  PointBotDemos out;
  int index = 0;
  for (auto& d : env::pointbot_demonstrations(bot, seed, noisy)) {
    out.ids.push_back(d.route + "-" + std::to_string(index++));
    out.labels.push_back(d.label);
    out.trajectories.push_back(std::move(d.trajectory));
  }
  return out;
}

void write_pointbot_demos(const PointBotDemos& demos, const env::PointBot& bot, const std::string& dir,
                          const std::string& stem) {
  std::filesystem::create_directories(dir);
  const SampleSet features = algo::feature_set(bot, demos.trajectories, demos.labels);
  io::write_sample_set_csv(dir + "/" + stem + ".csv",
                           SampleSet(features.features(), {}, features.names(), demos.labels, demos.ids));
  std::ostringstream steps;
  steps << "demo,t,x,vx,y,vy,fx,fy\n";
  const double scale = bot.spec().observation_scale;
  for (std::size_t d = 0; d < demos.trajectories.size(); ++d) {
    const auto& t = demos.trajectories[d];
    for (int s = 0; s < t.steps; ++s) {
      steps << d << "," << s;
      for (int k = 0; k < 4; ++k) steps << "," << io::format_double(t.observations[4 * s + k] * scale);
      for (int k = 0; k < 2; ++k) steps << "," << io::format_double(t.actions[2 * s + k]);
      steps << "\n";
    }
  }
  io::write_file_atomic(dir + "/" + stem + "_steps.csv", steps.str());
}

PointBotDemos read_pointbot_demos(const env::PointBot& bot, const std::string& dir, const std::string& stem) {
  const std::string fpath = dir + "/" + stem + ".csv", spath = dir + "/" + stem + "_steps.csv";
  const SampleSet f = io::read_sample_set_csv(fpath).reordered(bot.feature_names());
  const SampleSet steps = io::read_sample_set_csv(spath).reordered({"demo", "t", "x", "vx", "y", "vy", "fx", "fy"});
  PointBotDemos out;
  out.ids = f.ids();
  out.labels = f.labels();
  out.trajectories.resize(static_cast<std::size_t>(f.size()));
  const double scale = bot.spec().observation_scale;
  for (int r = 0; r < steps.size(); ++r) {
    const auto row = steps.features().row(r);
    const int d = static_cast<int>(row[0]);
    if (d < 0 || d >= f.size() || row[0] != d)
      throw InputError(spath, r + 2, 1, "demo index " + std::to_string(row[0]) + " is not a row of " + fpath);
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (row[1] != t.steps) throw InputError(spath, r + 2, 2, "steps of a demonstration must be consecutive from 0");
    for (int k = 0; k < 4; ++k) t.observations.push_back(static_cast<float>(row[2 + k] / scale));
    for (int k = 0; k < 2; ++k) t.actions.push_back(static_cast<float>(row[6 + k]));
    t.positions.push_back(row[2]);
    t.positions.push_back(row[4]);
    ++t.steps;
  }
  for (int d = 0; d < f.size(); ++d) {
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (t.steps == 0) throw InputError(spath, 0, 0, "demonstration " + std::to_string(d) + " has no steps");
    t.features = f.features().row(d).transpose();
    t.terminated = true;
  }
  return out;
}

}  // namespace psd::experiments
