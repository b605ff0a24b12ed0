#include "psd/core/parallel.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace psd {

void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& task) {
  const auto width = static_cast<std::size_t>(jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  std::mutex mutex;
  std::exception_ptr failure;
  auto guarded = [&](std::size_t i) {
    try {
      task(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  if (width == 1) {
    for (std::size_t i = 0; i < count; ++i) guarded(i);
  } else {
    for (std::size_t first = 0; first < count; first += width) {
      std::vector<std::thread> pool;
      for (std::size_t i = first; i < std::min(count, first + width); ++i) pool.emplace_back(guarded, i);
      for (auto& t : pool) t.join();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace psd
