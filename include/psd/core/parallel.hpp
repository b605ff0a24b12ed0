#pragma once
// psd's one work queue: independent tasks 0..count-1 taken from a shared
// counter by up to `jobs` worker threads (0: this process's share of the
// cores, resolve_jobs), so a long task never holds the others back as a wave
// would. The calling thread is one of the workers and always runs task 0,
// so the interrupt check installed on it (psd/core/interrupt.hpp) is seen by
// every call whose tasks ask for it. Every task
// runs even if another fails; then the exception of the lowest failing index
// is rethrown in the caller's thread. Interrupted is the exception: no task
// starts after it, and it is rethrown, whatever else failed. Results are the
// caller's: a task writes its own slot, so the outcome does not depend on the
// thread count.
#include <cstddef>
#include <functional>

namespace psd {

// The number of workers run_in_parallel uses for `jobs` (>= 1): jobs itself,
// or for 0 this process's share of the cores (hardware concurrency divided by
// the processes on this node, at least 1).
int resolve_jobs(int jobs);

// How many processes share this node's cores (distributed::Session sets it
// under mpirun; default 1).
void set_processes_per_node(int processes);

void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace psd
