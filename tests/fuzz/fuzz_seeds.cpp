// Writes the seed corpora of the fuzzers that need files only psd itself
// makes: checkpoints of the tiny trainings of trainers.hpp (PSD with fixed
// and learned alpha and GAIL after one of two iterations, SAC part way and
// finished) into OUT/checkpoint/, and their policies, the SAC actor, a
// discriminator and a mode mixture into OUT/model/.
//   psd_fuzz_seeds OUT
#include <filesystem>
#include <iostream>
#include <string>

#include "psd/algo/infogail_oracle.hpp"
#include "psd/core/file.hpp"
#include "trainers.hpp"

int main(int argc, char** argv) {
  using namespace psd;
  if (argc != 2) {
    std::cerr << "usage: psd_fuzz_seeds OUT\n";
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out + "/checkpoint");
  std::filesystem::create_directories(out + "/model");
  const fuzz::PointBotFixture& f = fuzz::pointbot_fixture();
  for (const bool learn : {false, true}) {
    algo::PsdTrainerOptions o = fuzz::psd_options(learn);
    o.iterations = 1;
    o.checkpoint_every = 1;
    o.checkpoint_path = out + (learn ? "/checkpoint/psd_alpha.json" : "/checkpoint/psd.json");
    const auto r = algo::train_psd(f.bot, f.demo_set, f.policy, o);
    write_file_atomic(out + (learn ? "/model/psd_alpha_policy.json" : "/model/psd_policy.json"), r.best_policy.to_json());
  }
  algo::GailOptions g = fuzz::gail_options();
  g.iterations = 1;
  g.checkpoint_every = 1;
  g.checkpoint_path = out + "/checkpoint/gail.json";
  const auto gail = algo::train_gail(f.bot, f.demos, f.policy, g);
  write_file_atomic(out + "/model/discriminator.json", gail.discriminator.to_json());
  algo::ModeMixture mix{{"avoid", "oblivious"}, {gail.policy, f.policy}, {0.4, 0.6}};
  write_file_atomic(out + "/model/mixture.json", mix.to_json());

  const test::ReachHalf task;
  algo::SacOptions s = fuzz::sac_options();
  s.checkpoint_every = 20;
  s.checkpoint_path = out + "/checkpoint/sac_finished.json";
  const auto sac = algo::train_sac(task, fuzz::sac_reward, s);
  sac.actor.save(out + "/model/sac_actor.json");
  // part way: the progress report at the last step throws before the final checkpoint
  s.checkpoint_path = out + "/checkpoint/sac_part_way.json";
  try {
    algo::train_sac(task, fuzz::sac_reward, s, [](const algo::SacProgress& p) {
      if (p.step == p.total_steps) throw std::runtime_error("stop");
    });
  } catch (const std::runtime_error&) {
  }
  std::cout << "fuzz seeds: " << out << "/checkpoint, " << out << "/model\n";
  return 0;
}
