#pragma once
// Several processes on one job, through MPI (OpenMPI) when psd was built
// with it. Without MPI, or in a process not started by mpirun, there is one
// process and every function here is the single-process case: the same
// binary runs either way, and no header of psd includes mpi.h.
//
// Two uses (docs/scaling.md): a work queue that hands independent units (a
// Lava World split, a seed of a policy experiment) to the ranks, and the
// collectives of data-parallel Algorithm 1 (train_psd with a Communicator).
// Every function of a Communicator is collective: all its ranks call it, in
// the same order.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace psd::distributed {

// True when psd was built with MPI.
bool built_with_mpi();

// MPI for the lifetime of main(): initialises MPI (threads: funnelled, MPI
// calls from the main thread only) unless it is already initialised, and
// finalises it if it initialised it. Also shares the node's cores among the
// ranks on it: jobs = 0 (resolve_jobs) then means cores / ranks per node.
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  bool finalize_ = false;
};

// The processes cooperating on one computation: all ranks of mpirun
// (world) or this process alone (single).
class Communicator {
 public:
  static Communicator world();   // MPI_COMM_WORLD when MPI is initialised, otherwise single()
  static Communicator single();  // this process alone: rank 0 of 1
  int rank() const;
  int size() const;
  bool is_root() const { return rank() == 0; }

  // root's bytes to every rank (the others' strings are replaced)
  void broadcast(std::string& bytes, int root = 0) const;
  // root's values to every rank; `data` has the same length on every rank
  void broadcast(std::vector<double>& data, int root = 0) const;
  // element-wise sums over the ranks, in place, on every rank. The order of
  // the additions is MPI's (unspecified); a sum in which every element has
  // one non-zero contribution is exact (x + 0 = x), which data-parallel
  // Algorithm 1 uses to gather without rounding.
  void allreduce_sum(float* data, std::size_t count) const;
  void allreduce_sum(double* data, std::size_t count) const;
  // every rank's flag ORed (an error on any rank)
  bool any(bool flag) const;

 private:
  explicit Communicator(bool world) : world_(world) {}
  bool world_;
};

// With several ranks, ends the whole job with exit status `code`
// (MPI_Abort): for an error on one rank while the others may be waiting for
// it in a collective. With one rank it returns, and the caller exits.
void abort_job(const Communicator& comm, int code);

// The ranks' share of `count` items: rank r takes [begin(r), begin(r + 1)),
// contiguous, sizes differing by at most one.
std::size_t share_begin(std::size_t count, int rank, int size);

// psd's one work queue across ranks. task(i) for i = 0..count-1 runs on some
// rank, on one of that rank's `jobs` worker threads (0: its share of the
// node's cores), and returns its result as bytes; collect(i, bytes) runs on
// the root alone, in the calling thread, once per i, in completion order.
// Rank 0 hands out indices on request, so a long unit never holds the others
// back; it also works on units itself. Every unit runs even if another
// fails; then every rank throws the failure of the lowest failing index (the
// root rethrows the original exception when the unit ran there, otherwise
// InvalidArgument, NumericalError or std::runtime_error with its message).
// With one rank this is run_in_parallel. Results are the caller's to place:
// where a unit ran does not change its bytes.
void run_work_queue(const Communicator& comm, std::size_t count, int jobs,
                    const std::function<std::string(std::size_t)>& task,
                    const std::function<void(std::size_t, std::string&&)>& collect);

}  // namespace psd::distributed
