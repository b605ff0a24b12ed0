#include "psd/core/parallel.hpp"

#include "psd/core/interrupt.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace psd {

namespace {
std::atomic<int> processes_per_node{1};
}  // namespace

void set_processes_per_node(int processes) { processes_per_node = std::max(1, processes); }

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / processes_per_node.load());
}

void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  const auto width = std::min(count, static_cast<std::size_t>(resolve_jobs(jobs)));
  std::mutex mutex;
  std::exception_ptr failure;
  std::size_t failed_index = count;
  bool interrupted = false;
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> next{1};  // task 0 is the caller's (below)
  auto run = [&](std::size_t i) {
    try {
      task(i);
    } catch (const Interrupted&) {
      // Ctrl-C seen by the calling thread's check: no new tasks start
      stop = true;
      std::lock_guard<std::mutex> lock(mutex);
      interrupted = true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (i < failed_index) {
        failed_index = i;
        failure = std::current_exception();
      }
    }
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < count && !stop; i = next++) run(i);
  };
  // the calling thread is one of the workers, the one whose check_interrupt()
  // sees an installed check (psd/core/interrupt.hpp); it always runs task 0,
  // so that a call with such a check is asked at least once whatever the
  // other workers take
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < width; ++w) pool.emplace_back(worker);
  if (count > 0) run(0);
  worker();
  for (auto& t : pool) t.join();
  if (interrupted) throw Interrupted();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace psd
