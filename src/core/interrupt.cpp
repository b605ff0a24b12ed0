#include "psd/core/interrupt.hpp"

#include <chrono>
#include <utility>

namespace psd {

namespace {
struct State {
  std::function<bool()> check;
  std::chrono::steady_clock::time_point last{};
};
// thread-local: a check belongs to the thread that installed it (the Python
// main thread); worker threads of the pool never see it
thread_local State* current = nullptr;
}  // namespace

struct ScopedInterruptCheck::Saved {
  State state;
  State* previous;
};

ScopedInterruptCheck::ScopedInterruptCheck(std::function<bool()> check)
    : saved_(new Saved{State{std::move(check), {}}, current}) {
  current = &saved_->state;
}

ScopedInterruptCheck::~ScopedInterruptCheck() {
  current = saved_->previous;
  delete saved_;
}

void check_interrupt() {
  State* s = current;
  if (!s || !s->check) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - s->last < std::chrono::milliseconds(20)) return;
  s->last = now;
  if (s->check()) throw Interrupted();
}

}  // namespace psd
