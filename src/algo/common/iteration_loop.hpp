#pragma once
// Internal: the trainer skeleton the iterative learners share (Algorithm 1's
// PSD runs, GAIL / RAIL with their PPO step): run iterations first..total-1,
// report each iteration's log, keep every log, and checkpoint every
// `checkpoint_every` iterations (0 or an empty path: never), so that a run
// stopped anywhere resumes from its last checkpoint with the same numbers.
#include <functional>
#include <string>
#include <vector>

namespace psd::algo {

struct CheckpointCadence {
  int every = 0;     // iterations between checkpoints (0: never)
  std::string path;  // empty: never
  bool due(int done) const { return every > 0 && !path.empty() && done % every == 0; }
};

// step(it) runs iteration `it` and returns its log; proceed(log) reports it
// and returns whether to go on; save(done, log) writes a checkpoint after
// `done` iterations with every log so far. A run stopped by proceed is
// checkpointed where it stopped (when it has a checkpoint path), so that it
// resumes from there. Returns the iterations done.
template <class Log, class Step, class Proceed, class Save>
int run_iterations(int first, int total, std::vector<Log>& log, const CheckpointCadence& cadence, const Step& step,
                   const Proceed& proceed, const Save& save) {
  for (int it = first; it < total; ++it) {
    Log l = step(it);
    const bool go_on = proceed(l);
    log.push_back(std::move(l));
    if (cadence.due(it + 1) || (!go_on && !cadence.path.empty())) save(it + 1, log);
    if (!go_on) return it + 1;
  }
  return total;
}

}  // namespace psd::algo
