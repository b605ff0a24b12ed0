#pragma once
// Internal: a training log that grows on disk while its learner trains, one
// row appended and flushed per iteration, so that `tail -f` follows a long
// run. It has the finished log's name: the seed's outputs replace it whole
// (with the rows before a resume) once the learner is done.
#include <fstream>
#include <string>

#include "psd/core/error.hpp"

namespace psd::experiments {

class LiveLog {
 public:
  // An empty path: a log that writes nothing.
  LiveLog(const std::string& path, const std::string& header) {
    if (path.empty()) return;
    out_.open(path, std::ios::trunc);
    if (!out_) throw OutputError(path, "cannot write the training log");
    out_ << header << std::flush;
  }
  void append(const std::string& row) {
    if (out_.is_open()) out_ << row << std::flush;
  }

 private:
  std::ofstream out_;
};

}  // namespace psd::experiments
