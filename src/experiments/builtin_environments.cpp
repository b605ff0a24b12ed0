// The one place that lists psd's own environments.
#include "psd/experiments/builtin_environments.hpp"

#include <mutex>

#include "psd/experiments/pointbot.hpp"
#ifdef PSD_WITH_REACHER
#include "psd/experiments/reacher.hpp"
#endif

namespace psd::experiments {

void register_builtin_environments() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_environment(pointbot_entry());
#ifdef PSD_WITH_REACHER
    register_environment(reacher_entry());
#endif
  });
}

}  // namespace psd::experiments
