#pragma once
// Internal: log(1 + e^x) without overflow, shared by GAIL's discriminator
// loss and SAC's tanh-squashing correction.
#include <cmath>

namespace psd::algo {

inline float softplus(float x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

}  // namespace psd::algo
