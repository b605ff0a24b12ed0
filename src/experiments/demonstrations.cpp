#include "psd/experiments/demonstrations.hpp"

#include <filesystem>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/io/csv.hpp"

namespace psd::experiments {

namespace {

bool has_positions(const env::Environment& env) {
  auto state = env.new_state();
  std::vector<float> obs(static_cast<std::size_t>(env.observation_size()));
  env.reset(*state, 0, obs.data());
  double xy[2];
  return env.position(*state, xy);
}

std::vector<std::string> step_columns(const env::Environment& env, bool positions) {
  std::vector<std::string> cols{"demo", "t"};
  for (int k = 0; k < env.observation_size(); ++k) cols.push_back("o" + std::to_string(k));
  for (int k = 0; k < env.action_size(); ++k) cols.push_back("a" + std::to_string(k));
  if (positions) {
    cols.push_back("x");
    cols.push_back("y");
  }
  return cols;
}

}  // namespace

void write_demonstrations(const Demonstrations& demos, const env::Environment& env, const std::string& dir,
                          const std::string& stem) {
  std::filesystem::create_directories(dir);
  const SampleSet f = env::feature_set(env, demos.trajectories, demos.labels);
  io::write_sample_set_csv(path_in(dir, stem + ".csv"), SampleSet(f.features(), {}, f.names(), demos.labels, demos.ids));
  const bool positions = has_positions(env);
  const int no = env.observation_size(), na = env.action_size();
  std::ostringstream s;
  const auto cols = step_columns(env, positions);
  for (std::size_t c = 0; c < cols.size(); ++c) s << (c ? "," : "") << cols[c];
  s << "\n";
  for (std::size_t d = 0; d < demos.trajectories.size(); ++d) {
    const auto& t = demos.trajectories[d];
    for (int k = 0; k < t.steps; ++k) {
      s << d << "," << k;
      for (int j = 0; j < no; ++j) s << "," << io::format_double(t.observations[static_cast<std::size_t>(k * no + j)]);
      for (int j = 0; j < na; ++j) s << "," << io::format_double(t.actions[static_cast<std::size_t>(k * na + j)]);
      if (positions)
        s << "," << io::format_double(t.positions[2 * static_cast<std::size_t>(k)]) << ","
          << io::format_double(t.positions[2 * static_cast<std::size_t>(k) + 1]);
      s << "\n";
    }
  }
  write_file_atomic(path_in(dir, stem + "_steps.csv"), s.str());
}

Demonstrations read_demonstrations(const env::Environment& env, const std::string& dir, const std::string& stem) {
  const std::string fpath = path_in(dir, stem + ".csv"), spath = path_in(dir, stem + "_steps.csv");
  const bool positions = has_positions(env);
  // each file's columns as the environment has them, or an InputError naming the file and the columns it needs
  const auto read = [&](const std::string& path, const std::vector<std::string>& columns) {
    const SampleSet s = io::read_sample_set_csv(path);
    try {
      return s.reordered(columns);
    } catch (const InvalidArgument& e) {
      std::string want, have;
      for (const auto& c : columns) want += (want.empty() ? "" : ",") + c;
      for (const auto& c : s.names()) have += (have.empty() ? "" : ",") + c;
      throw InputError(path, 1, 0, std::string(e.what()) + ": " + env.name() + " needs the columns " + want + ", the file has " + have);
    }
  };
  const SampleSet f = read(fpath, env.feature_names());
  const SampleSet steps = read(spath, step_columns(env, positions));
  Demonstrations out;
  out.files = {fpath, spath};
  out.ids = f.ids();
  out.labels = f.labels();
  out.trajectories.resize(static_cast<std::size_t>(f.size()));
  const int no = env.observation_size(), na = env.action_size();
  for (int r = 0; r < steps.size(); ++r) {
    const auto row = steps.features().row(r);
    const int d = static_cast<int>(row[0]);
    if (d < 0 || d >= f.size() || row[0] != d) throw InputError(spath, r + 2, 1, "demo index is not a row of " + fpath);
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (row[1] != t.steps) throw InputError(spath, r + 2, 2, "steps of a demonstration must be consecutive from 0");
    if (t.steps >= env.max_steps()) throw InputError(spath, r + 2, 2, "more steps than the environment's limit");
    for (int k = 0; k < no; ++k) t.observations.push_back(static_cast<float>(row[2 + k]));
    for (int k = 0; k < na; ++k) t.actions.push_back(static_cast<float>(row[2 + no + k]));
    if (positions) {
      t.positions.push_back(row[2 + no + na]);
      t.positions.push_back(row[3 + no + na]);
    }
    ++t.steps;
  }
  for (int d = 0; d < f.size(); ++d) {
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (t.steps == 0) throw InputError(spath, 0, 0, "demonstration " + std::to_string(d) + " has no steps");
    t.features = f.features().row(d).transpose();
    t.terminated = t.steps < env.max_steps();
  }
  return out;
}

}  // namespace psd::experiments
