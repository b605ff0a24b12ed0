#pragma once
// The tiny trainings behind the checkpoint fuzzer and its seeds: PSD
// (Algorithm 1) and GAIL on Point Bot, SAC on the one-dimensional task of
// the SAC tests (test::ReachHalf, 20-step episodes). The seed generator
// writes checkpoints with exactly these options, and the fuzzer resumes from
// its inputs with them, so a seed that survives mutation runs the trainer on.
#include <vector>

#include "algo/toy_env.hpp"  // test::ReachHalf, the SAC task

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/gail.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/algo/sac.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/env/trajectory.hpp"

namespace psd::fuzz {

struct PointBotFixture {
  env::PointBot bot;
  std::vector<env::Trajectory> demos;
  SampleSet demo_set;
  algo::GaussianMlp policy;
};

inline const PointBotFixture& pointbot_fixture() {
  static const PointBotFixture f = [] {
    env::PointBot bot;
    std::vector<env::Trajectory> demos;
    for (auto& d : env::pointbot_demonstrations(bot, 7, false)) demos.push_back(d.trajectory);
    SampleSet set = env::feature_set(bot, demos);
    Rng rng(3);
    algo::GaussianMlp policy(bot.observation_size(), bot.action_size(), {4}, rng);
    return PointBotFixture{bot, demos, set, policy};
  }();
  return f;
}

// 2 iterations of 2 rollouts; the seeds stop after the first
inline algo::PsdTrainerOptions psd_options(bool learn_alpha) {
  algo::PsdTrainerOptions o;
  o.iterations = 2;
  o.rollouts = 2;
  o.learning_rate = 1e-3;
  o.learn_alpha = learn_alpha;
  o.checkpoint_every = 0;  // the fuzzer writes none
  o.seed = 1;
  return o;
}

inline algo::GailOptions gail_options() {
  algo::GailOptions o;
  o.iterations = 2;
  o.rollouts = 2;
  o.discriminator_hidden = {4};
  o.discriminator_steps = 1;
  o.ppo.value_hidden = {4};
  o.ppo.policy_epochs = 2;
  o.ppo.value_epochs = 2;
  o.ppo.value_warmup_epochs = 2;
  o.checkpoint_every = 0;
  o.seed = 1;
  return o;
}

inline algo::SacOptions sac_options() {
  algo::SacOptions o;
  o.total_steps = 60;
  o.start_steps = 10;
  o.update_after = 10;
  o.batch_size = 4;
  o.hidden = 4;
  o.eval_every = 30;
  o.eval_episodes = 1;
  o.jobs = 1;
  o.seed = 1;
  return o;
}

inline double sac_reward(const float*, const float*, const double* f) { return -f[0]; }

}  // namespace psd::fuzz
