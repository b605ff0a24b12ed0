// libFuzzer target: the checkpoints that --resume reads (psd train and the
// PSD runs of the experiments, GAIL / RAIL / InfoGAIL*, the SAC experts of
// psd generate reacher). The input is written to a scratch file and each
// trainer resumes from it with the tiny options of trainers.hpp: a
// checkpoint is refused with InputError naming the file, or the training
// goes on from it without a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.hpp"
#include "trainers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psd;
  const std::string path = fuzz::write_scratch("checkpoint.json", std::string(reinterpret_cast<const char*>(data), size));
  const fuzz::PointBotFixture& f = fuzz::pointbot_fixture();
  fuzz::refusal_allowed([&] {
    algo::PsdTrainerOptions o = fuzz::psd_options(true);
    o.resume_from = path;
    (void)algo::train_psd(f.bot, f.demo_set, f.policy, o);
  });
  fuzz::refusal_allowed([&] {
    algo::GailOptions o = fuzz::gail_options();
    o.resume_from = path;
    (void)algo::train_gail(f.bot, f.demos, f.policy, o);
  });
  fuzz::refusal_allowed([&] {
    static const test::ReachHalf task;
    algo::SacOptions o = fuzz::sac_options();
    o.resume_from = path;
    (void)algo::train_sac(task, fuzz::sac_reward, o);
  });
  return 0;
}
