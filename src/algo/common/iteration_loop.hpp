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

// step(it) runs iteration `it` and returns its log; save(done, log) writes a
// checkpoint after `done` iterations with every log so far.
template <class Log, class Step, class Save>
void run_iterations(int first, int total, std::vector<Log>& log, const CheckpointCadence& cadence, const Step& step,
                    const std::function<void(const Log&)>& on_iteration, const Save& save) {
  for (int it = first; it < total; ++it) {
    Log l = step(it);
    if (on_iteration) on_iteration(l);
    log.push_back(std::move(l));
    if (cadence.due(it + 1)) save(it + 1, log);
  }
}

}  // namespace psd::algo
