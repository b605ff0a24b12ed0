#pragma once
// Independent tasks 0..count-1 on up to `jobs` threads at once (0: the
// hardware concurrency). Every task runs even if another fails; the first
// exception is then rethrown.
#include <cstddef>
#include <functional>

namespace psd {

void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace psd
