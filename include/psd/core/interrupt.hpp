#pragma once
// Stopping a long call from outside (Ctrl-C in Python, where a signal only
// sets a flag that the interpreter reads between bytecodes). A front end
// installs a check for the duration of a call (ScopedInterruptCheck); the
// library's long loops call check_interrupt() between their steps (an
// iteration of Algorithm 1, an Adam step of behaviour cloning, a block of
// rollouts, a batch of pivots of the exact solver), which throws Interrupted
// when the check says so. Work already written (checkpoints) stays as it
// was, so an interrupted run resumes. Like MuJoCo's mjcb_* callbacks this is
// process-wide; it is called on the thread that installed it only, and at
// most once per 20 ms.
#include <functional>
#include <stdexcept>

namespace psd {

// The call was stopped by the installed check (the Python module raises
// KeyboardInterrupt for it).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Installs `check` (true: stop) until destroyed, then restores the previous
// one. Checks nest: the innermost one is asked.
class ScopedInterruptCheck {
 public:
  explicit ScopedInterruptCheck(std::function<bool()> check);
  ~ScopedInterruptCheck();
  ScopedInterruptCheck(const ScopedInterruptCheck&) = delete;
  ScopedInterruptCheck& operator=(const ScopedInterruptCheck&) = delete;

 private:
  struct Saved;
  Saved* saved_;
};

// Throws Interrupted when a check is installed on this thread and, asked at
// most once per 20 ms, returns true. Cost when none is installed: one
// thread-local load.
void check_interrupt();

}  // namespace psd
