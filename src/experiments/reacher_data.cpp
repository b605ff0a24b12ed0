#include "psd/experiments/reacher_data.hpp"

#include <cmath>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"

namespace psd::experiments {

algo::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const algo::SacProgress&)>& on_progress) {
  algo::SacOptions o;
  o.total_steps = steps;
  o.hidden = kReacherExpertHidden;
  o.seed = seed;
  const auto reward = [target](const float*, const float* a, const double* f) {
    return -f[target] - (static_cast<double>(a[0]) * a[0] + static_cast<double>(a[1]) * a[1]);
  };
  return algo::train_sac(env, reward, o, on_progress);
}

std::vector<double> expert_final_distances(const env::Reacher& env, const algo::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed) {
  std::vector<double> out;
  const auto& t = target == 0 ? env.spec().red : env.spec().yellow;
  algo::MlpWorkspace ws;
  for (int e = 0; e < episodes; ++e) {
    const auto tr = env::rollout(env, Rng::child(seed, static_cast<std::uint64_t>(e)).next_u64(),
                                  [&](const float* obs, float* a) { actor.act(obs, a, ws); });
    const double x = tr.positions[tr.positions.size() - 2], y = tr.positions.back();
    out.push_back(std::hypot(x - t[0], y - t[1]));
  }
  return out;
}

Demonstrations make_reacher_demos(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                std::uint64_t seed) {
  Demonstrations out;
  for (int target = 0; target < 2; ++target) {
    const algo::SacActor& expert = target == 0 ? red : yellow;
    algo::MlpWorkspace ws;
    for (int i = 0; i < 15; ++i) {
      const double p = kReacherExpertProbabilityMax -
                       (kReacherExpertProbabilityMax - kReacherExpertProbabilityMin) * i / 14.0;
      Rng rng = Rng::child(seed, 100ULL * target + i);
      const auto act = [&](const float* obs, float* a) {
        if (rng.uniform() < p) {
          expert.act(obs, a, ws);
        } else {
          a[0] = static_cast<float>(2 * rng.uniform() - 1);
          a[1] = static_cast<float>(2 * rng.uniform() - 1);
        }
      };
      out.trajectories.push_back(env::rollout(env, Rng::child(seed, 1000ULL + 100ULL * target + i).next_u64(), act));
      out.labels.push_back(target == 0 ? "red" : "yellow");
      out.ids.push_back(out.labels.back() + "-" + std::to_string(i));
    }
  }
  return out;
}

}  // namespace psd::experiments
