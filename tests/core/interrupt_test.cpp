#include "psd/core/interrupt.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace psd {

TEST(Interrupt, TheInstalledCheckStopsALoopAndIsRemovedAfterItsScope) {
  check_interrupt();  // none installed: nothing happens
  int asked = 0;
  {
    ScopedInterruptCheck stop([&] { return ++asked >= 3; });
    int steps = 0;
    try {
      for (;; ++steps) {
        check_interrupt();
        std::this_thread::sleep_for(std::chrono::milliseconds(25));  // longer than the 20 ms between questions
      }
    } catch (const Interrupted&) {
    }
    EXPECT_EQ(asked, 3);
    EXPECT_EQ(steps, 2);
    {  // the innermost check is the one asked, and the outer one is back after it
      ScopedInterruptCheck never([] { return false; });
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      EXPECT_NO_THROW(check_interrupt());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    EXPECT_THROW(check_interrupt(), Interrupted);
    // another thread never sees this thread's check
    bool thrown = false;
    std::thread other([&] {
      try {
        check_interrupt();
      } catch (const Interrupted&) {
        thrown = true;
      }
    });
    other.join();
    EXPECT_FALSE(thrown);
  }
  EXPECT_NO_THROW(check_interrupt());
}

TEST(Interrupt, QuestionsAreAtMostOnePer20Milliseconds) {
  int asked = 0;
  ScopedInterruptCheck count([&] {
    ++asked;
    return false;
  });
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 100000; ++i) check_interrupt();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(asked, 1);  // the first call asks
  EXPECT_LE(asked, static_cast<int>(ms / 20) + 1);  // then one per 20 ms elapsed, however long the loop took
}

}  // namespace psd
