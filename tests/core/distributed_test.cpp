// The work queue and the collectives in one process (tests/mpi runs them
// under mpirun with several ranks).
#include "psd/core/distributed.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "psd/core/error.hpp"

namespace psd::distributed {

TEST(Communicator, SingleIsRankZeroOfOneAndItsCollectivesLeaveDataAlone) {
  const Communicator c = Communicator::single();
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  EXPECT_TRUE(c.is_root());
  std::vector<double> d{1.5, -2.0};
  c.allreduce_sum(d.data(), d.size());
  c.broadcast(d);
  EXPECT_EQ(d, (std::vector<double>{1.5, -2.0}));
  std::string s = "bytes";
  c.broadcast(s);
  EXPECT_EQ(s, "bytes");
  EXPECT_TRUE(c.any(true));
  EXPECT_FALSE(c.any(false));
  // not started by mpirun: world is this process alone too
  EXPECT_EQ(Communicator::world().size(), 1);
}

TEST(ShareBegin, ContiguousSharesThatCoverEveryItemOnce) {
  for (std::size_t n : {0u, 1u, 7u, 30u})
    for (int size : {1, 2, 3, 8}) {
      EXPECT_EQ(share_begin(n, 0, size), 0u);
      EXPECT_EQ(share_begin(n, size, size), n);
      for (int r = 0; r < size; ++r) {
        const std::size_t len = share_begin(n, r + 1, size) - share_begin(n, r, size);
        EXPECT_TRUE(len == n / size || len == n / size + 1) << n << " " << size << " " << r;
      }
    }
}

TEST(RunWorkQueue, CollectsEveryResultOnceInTheCallingThread) {
  for (int jobs : {1, 3}) {
    std::vector<std::string> got(50);
    std::set<std::size_t> seen;
    const auto caller = std::this_thread::get_id();
    run_work_queue(
        Communicator::single(), got.size(), jobs, [](std::size_t i) { return std::to_string(i * i); },
        [&](std::size_t i, std::string&& bytes) {
          EXPECT_EQ(std::this_thread::get_id(), caller);
          EXPECT_TRUE(seen.insert(i).second) << "collected twice: " << i;
          got[i] = std::move(bytes);
        });
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], std::to_string(i * i));
  }
}

TEST(RunWorkQueue, EveryUnitRunsThenTheLowestFailureIsRethrownWithItsType) {
  std::atomic<int> ran{0};
  int collected = 0;
  try {
    run_work_queue(
        Communicator::single(), 20, 2,
        [&](std::size_t i) -> std::string {
          ++ran;
          if (i == 13) throw std::runtime_error("unit 13");
          if (i == 4) throw InvalidArgument("unit 4");
          return "ok";
        },
        [&](std::size_t, std::string&&) { ++collected; });
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "unit 4");
  }
  EXPECT_EQ(ran.load(), 20);
  EXPECT_EQ(collected, 18);
}

TEST(RunWorkQueue, NoUnitsIsNoWork) {
  int calls = 0;
  run_work_queue(
      Communicator::single(), 0, 0, [&](std::size_t) { return std::string(++calls, 'x'); },
      [&](std::size_t, std::string&&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(run_work_queue(
                   Communicator::single(), 1, -1, [](std::size_t) { return std::string(); }, [](std::size_t, std::string&&) {}),
               InvalidArgument);
}

}  // namespace psd::distributed
