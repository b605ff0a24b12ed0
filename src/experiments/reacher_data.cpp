#include "psd/experiments/reacher_data.hpp"

#include <filesystem>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/io/csv.hpp"

namespace psd::experiments {

learn::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const learn::SacProgress&)>& on_progress) {
  learn::SacOptions o;
  o.total_steps = steps;
  o.hidden = kReacherExpertHidden;
  o.seed = seed;
  const auto reward = [target](const float*, const float* a, const double* f) {
    return -f[target] - (static_cast<double>(a[0]) * a[0] + static_cast<double>(a[1]) * a[1]);
  };
  return learn::train_sac(env, reward, o, on_progress);
}

std::vector<double> expert_final_distances(const env::Reacher& env, const learn::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed) {
  std::vector<double> out;
  const auto& t = target == 0 ? env.spec().red : env.spec().yellow;
  for (int e = 0; e < episodes; ++e) {
    const auto tr = algo::rollout(env, Rng::child(seed, static_cast<std::uint64_t>(e)).next_u64(),
                                  [&](const float* obs, float* a) { actor.act(obs, a); });
    const double x = tr.positions[tr.positions.size() - 2], y = tr.positions.back();
    out.push_back(std::hypot(x - t[0], y - t[1]));
  }
  return out;
}

ReacherDemos make_reacher_demos(const env::Reacher& env, const learn::SacActor& red, const learn::SacActor& yellow,
                                std::uint64_t seed) {
  ReacherDemos out;
  for (int target = 0; target < 2; ++target) {
    const learn::SacActor& expert = target == 0 ? red : yellow;
    for (int i = 0; i < 15; ++i) {
      const double p = kReacherExpertProbabilityMax -
                       (kReacherExpertProbabilityMax - kReacherExpertProbabilityMin) * i / 14.0;
      Rng rng = Rng::child(seed, 100ULL * target + i);
      const auto act = [&](const float* obs, float* a) {
        if (rng.uniform() < p) {
          expert.act(obs, a);
        } else {
          a[0] = static_cast<float>(2 * rng.uniform() - 1);
          a[1] = static_cast<float>(2 * rng.uniform() - 1);
        }
      };
      out.trajectories.push_back(algo::rollout(env, Rng::child(seed, 1000ULL + 100ULL * target + i).next_u64(), act));
      out.labels.push_back(target == 0 ? "red" : "yellow");
      out.ids.push_back(out.labels.back() + "-" + std::to_string(i));
      out.expert_probability.push_back(p);
    }
  }
  return out;
}

void write_reacher_demos(const ReacherDemos& demos, const env::Reacher& env, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const SampleSet f = algo::feature_set(env, demos.trajectories, demos.labels);
  io::write_sample_set_csv(dir + "/demos.csv", SampleSet(f.features(), {}, f.names(), demos.labels, demos.ids));
  std::ostringstream s;
  s << "demo,t";
  for (int k = 0; k < env.observation_size(); ++k) s << ",o" << k;
  s << ",a0,a1,x,y\n";
  for (std::size_t d = 0; d < demos.trajectories.size(); ++d) {
    const auto& t = demos.trajectories[d];
    for (int k = 0; k < t.steps; ++k) {
      s << d << "," << k;
      for (int j = 0; j < env.observation_size(); ++j) s << "," << io::format_double(t.observations[k * env.observation_size() + j]);
      s << "," << io::format_double(t.actions[2 * k]) << "," << io::format_double(t.actions[2 * k + 1]);
      s << "," << io::format_double(t.positions[2 * k]) << "," << io::format_double(t.positions[2 * k + 1]) << "\n";
    }
  }
  io::write_file_atomic(dir + "/demos_steps.csv", s.str());
}

ReacherDemos read_reacher_demos(const env::Reacher& env, const std::string& dir) {
  const std::string fpath = dir + "/demos.csv", spath = dir + "/demos_steps.csv";
  const SampleSet f = io::read_sample_set_csv(fpath).reordered(env.feature_names());
  std::vector<std::string> cols{"demo", "t"};
  for (int k = 0; k < env.observation_size(); ++k) cols.push_back("o" + std::to_string(k));
  for (const char* c : {"a0", "a1", "x", "y"}) cols.push_back(c);
  const SampleSet steps = io::read_sample_set_csv(spath).reordered(cols);
  ReacherDemos out;
  out.ids = f.ids();
  out.labels = f.labels();
  out.trajectories.resize(static_cast<std::size_t>(f.size()));
  const int no = env.observation_size();
  for (int r = 0; r < steps.size(); ++r) {
    const auto row = steps.features().row(r);
    const int d = static_cast<int>(row[0]);
    if (d < 0 || d >= f.size() || row[0] != d) throw InputError(spath, r + 2, 1, "demo index is not a row of " + fpath);
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (row[1] != t.steps) throw InputError(spath, r + 2, 2, "steps of a demonstration must be consecutive from 0");
    for (int k = 0; k < no; ++k) t.observations.push_back(static_cast<float>(row[2 + k]));
    t.actions.push_back(static_cast<float>(row[2 + no]));
    t.actions.push_back(static_cast<float>(row[3 + no]));
    t.positions.push_back(row[4 + no]);
    t.positions.push_back(row[5 + no]);
    ++t.steps;
  }
  for (int d = 0; d < f.size(); ++d) {
    auto& t = out.trajectories[static_cast<std::size_t>(d)];
    if (t.steps == 0) throw InputError(spath, 0, 0, "demonstration " + std::to_string(d) + " has no steps");
    t.features = f.features().row(d).transpose();
  }
  return out;
}

}  // namespace psd::experiments
