// Run under mpirun with two or more ranks (tests/mpi/mpi_test.sh): the work
// queue hands units to every rank and collects them on the root; a failure
// on any rank reaches every rank with its type; the collectives gather
// exactly. Exit status 0 when every check holds on this rank.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"

namespace {

int failures = 0;
void check(bool ok, const std::string& what, int rank) {
  if (!ok) {
    std::fprintf(stderr, "rank %d: FAILED: %s\n", rank, what.c_str());
    ++failures;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace psd::distributed;
  const Session session(&argc, &argv);
  const Communicator comm = Communicator::world();
  const int rank = comm.rank(), size = comm.size();
  check(size >= 2, "needs mpirun with at least 2 ranks, got " + std::to_string(size), rank);

  // 1. every unit once, collected on the root; units ran on more than one rank
  const std::size_t count = 37;
  std::vector<std::string> got(count);
  std::atomic<int> mine{0};
  run_work_queue(
      comm, count, 2,
      [&](std::size_t i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        ++mine;
        return std::to_string(i * i);
      },
      [&](std::size_t i, std::string&& bytes) {
        check(got[i].empty(), "unit " + std::to_string(i) + " collected twice", rank);
        got[i] = std::move(bytes);
      });
  if (comm.is_root())
    for (std::size_t i = 0; i < count; ++i) check(got[i] == std::to_string(i * i), "unit " + std::to_string(i) + " result", rank);
  else
    for (const auto& g : got) check(g.empty(), "a rank other than the root collected", rank);
  std::vector<double> worked(static_cast<std::size_t>(size), 0.0);
  worked[static_cast<std::size_t>(rank)] = mine > 0 ? 1.0 : 0.0;
  comm.allreduce_sum(worked.data(), worked.size());
  int ranks_that_worked = 0;
  for (double w : worked) ranks_that_worked += w > 0 ? 1 : 0;
  check(ranks_that_worked >= 2, "units ran on " + std::to_string(ranks_that_worked) + " rank(s)", rank);

  // 2. the lowest failure reaches every rank, with its type
  bool caught = false;
  try {
    run_work_queue(
        comm, 12, 1,
        [&](std::size_t i) -> std::string {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
          if (i == 9) throw std::runtime_error("unit 9 failed");
          if (i == 5) throw psd::NumericalError("unit 5 failed");
          return "ok";
        },
        [](std::size_t, std::string&&) {});
  } catch (const psd::NumericalError& e) {
    caught = std::string(e.what()) == "unit 5 failed";
  } catch (...) {
  }
  check(caught, "NumericalError of unit 5 on every rank", rank);

  // 3. collectives: a sum with one non-zero term per entry is a gather; a broadcast
  std::vector<float> one_hot(static_cast<std::size_t>(size), 0.0f);
  one_hot[static_cast<std::size_t>(rank)] = 0.1f * static_cast<float>(rank + 1);
  comm.allreduce_sum(one_hot.data(), one_hot.size());
  for (int r = 0; r < size; ++r)
    check(one_hot[static_cast<std::size_t>(r)] == 0.1f * static_cast<float>(r + 1), "gathered entry " + std::to_string(r), rank);
  std::string text = comm.is_root() ? std::string("from the root\0with a zero byte", 30) : "";
  comm.broadcast(text);
  check(text == std::string("from the root\0with a zero byte", 30), "broadcast", rank);
  check(comm.any(rank == size - 1), "any() of the last rank's flag", rank);

  if (failures == 0 && comm.is_root()) std::printf("work queue under %d ranks: passed\n", size);
  return failures == 0 ? 0 : 1;
}
