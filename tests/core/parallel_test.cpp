#include "psd/core/parallel.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "psd/core/interrupt.hpp"

namespace psd {

TEST(RunInParallel, WorkersCarryTheLowestFailingTasksExceptionBack) {
  // the dominance rate and every experiment queue run on this: an exception
  // in a worker thread must reach the caller, not terminate the process
  for (int jobs : {1, 2, 4}) {
    std::atomic<int> ran{0};
    try {
      run_in_parallel(40, jobs, [&](std::size_t i) {
        ++ran;
        if (i == 7 || i == 31) throw std::runtime_error("task " + std::to_string(i));
      });
      FAIL() << "no exception with " << jobs << " jobs";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 7");
    }
    EXPECT_EQ(ran.load(), 40);  // every task still ran
  }
}

TEST(RunInParallel, EachTaskRunsOnceWhateverTheThreadCount) {
  std::vector<int> seen(100, 0);
  run_in_parallel(seen.size(), 2, [&](std::size_t i) { seen[i] += 1; });
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(RunInParallel, TheCallingThreadSeesItsInterruptCheckAndNoTaskStartsAfterIt) {
  // the check is the caller's (thread-local): the caller must be one of the
  // workers for Ctrl-C to reach a pooled call, and the queue must stop
  for (int jobs : {1, 2}) {
    std::atomic<int> started{0};
    std::atomic<bool> asked_on_caller{false};
    const auto caller = std::this_thread::get_id();
    ScopedInterruptCheck stop([&] {
      asked_on_caller = std::this_thread::get_id() == caller;
      return true;
    });
    EXPECT_THROW(run_in_parallel(1000, jobs,
                                 [&](std::size_t) {
                                   ++started;
                                   std::this_thread::sleep_for(std::chrono::milliseconds(1));
                                   check_interrupt();
                                 }),
                 Interrupted);
    EXPECT_TRUE(asked_on_caller.load());
    EXPECT_LT(started.load(), 100) << jobs << " jobs";  // the queue stopped, it did not run all 1000
  }
}

}  // namespace psd
