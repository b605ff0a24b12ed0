#pragma once
// Exceptions thrown by the psd library. The CLI maps them to exit codes:
// InvalidArgument / InputError -> 2, OutputError -> 3, NumericalError and
// anything else -> 1.
#include <stdexcept>
#include <string>

namespace psd {

// A caller broke a function's contract (shape mismatch, alpha <= 0, ...).
// The message names the argument, its value and the violated constraint.
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A user-supplied file is unreadable or malformed. what() is one line of the
// form "FILE:LINE:COLUMN: message" (line and column 1-based, 0 when unknown).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, long line, long column, const std::string& message);
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  long column() const { return column_; }

 private:
  std::string file_;
  long line_;
  long column_;
};

// An output could not be written (a full disk, a folder that cannot be
// created or written, a file that cannot be replaced): not the user's input
// but the place it goes. what() is "FILE: message" (the message alone for an
// empty file name). The CLI exits with 3.
class OutputError : public std::runtime_error {
 public:
  OutputError(std::string file, const std::string& message);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// A computation left the finite range on valid input: a policy whose
// rollouts have NaN or infinite features (training diverged), an overflow.
// Not the user's input: the CLI reports it with exit status 1.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace psd

// Internal invariant check, active in every build type: the checks are cheap
// and a silently wrong number is worse than an abort-free exception.
#define PSD_ASSERT(cond, msg)                                                        \
  do {                                                                               \
    if (!(cond)) throw std::logic_error(std::string("psd internal error: ") + (msg)); \
  } while (0)
