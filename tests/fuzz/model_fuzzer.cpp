// libFuzzer target: the model files a user hands to psd (psd rollout
// --policy, psd train --init, psd generate --reuse-experts): a Gaussian MLP
// policy, a SAC actor, a plain MLP (GAIL's discriminator) and a mode
// mixture (InfoGAIL*). Every reader runs on every input; what a reader
// accepts must then act on an observation without a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.hpp"
#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/mlp.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "psd/algo/sac.hpp"

namespace {
constexpr int kMaxSize = 4096;  // inputs and outputs of an accepted model that the target exercises
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psd;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::refusal_allowed([&] {
    const algo::GaussianMlp p = algo::GaussianMlp::from_json(text);
    if (p.observation_size() > kMaxSize || p.action_size() > kMaxSize) return;
    std::vector<float> obs(static_cast<std::size_t>(p.observation_size()), 0.5f), act(static_cast<std::size_t>(p.action_size()));
    p.mean_action(obs.data(), act.data());
    Rng rng(1);
    p.sample(obs.data(), act.data(), rng);
    (void)algo::GaussianMlp::from_json(p.to_json());  // what it writes, it reads
  });
  fuzz::refusal_allowed([&] {
    const algo::SacActor a = algo::SacActor::from_json(text);
    if (a.observation_size() > kMaxSize || a.action_size() > kMaxSize) return;
    std::vector<float> obs(static_cast<std::size_t>(a.observation_size()), 0.5f), act(static_cast<std::size_t>(a.action_size()));
    a.act(obs.data(), act.data());
  });
  fuzz::refusal_allowed([&] {
    const algo::Mlp m = algo::Mlp::from_json(text);
    if (m.input_size() > kMaxSize) return;
    (void)m.predict(algo::MatrixF::Constant(2, m.input_size(), 0.25f));
  });
  fuzz::refusal_allowed([&] {
    const algo::ModeMixture mix = algo::ModeMixture::from_json(text);
    mix.validate();
    for (const auto& p : mix.policies) {
      if (p.observation_size() > kMaxSize || p.action_size() > kMaxSize) continue;
      std::vector<float> obs(static_cast<std::size_t>(p.observation_size()), 0.5f), act(static_cast<std::size_t>(p.action_size()));
      p.mean_action(obs.data(), act.data());
    }
  });
  return 0;
}
