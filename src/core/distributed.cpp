#include "psd/core/distributed.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "psd/core/error.hpp"
#include "psd/core/parallel.hpp"

#ifdef PSD_HAVE_MPI
#include <mpi.h>
#endif

namespace psd::distributed {

bool built_with_mpi() {
#ifdef PSD_HAVE_MPI
  return true;
#else
  return false;
#endif
}

namespace {

bool mpi_active() {
#ifdef PSD_HAVE_MPI
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
#else
  return false;
#endif
}

#ifdef PSD_HAVE_MPI
// Started by a process manager (mpirun, srun with PMIx)? A plain `psd` does
// not initialise MPI at all.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}
#endif

}  // namespace

Session::Session(int* argc, char*** argv) {
#ifdef PSD_HAVE_MPI
  if (!mpi_active() && launched_by_mpi()) {
    int provided = 0;
    MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
    finalize_ = true;
  }
  if (mpi_active()) {
    // the ranks on this node share its cores
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    int local = 1;
    MPI_Comm_size(node, &local);
    MPI_Comm_free(&node);
    set_processes_per_node(local);
  }
#else
  (void)argc;
  (void)argv;
#endif
}

Session::~Session() {
#ifdef PSD_HAVE_MPI
  if (finalize_ && mpi_active()) MPI_Finalize();
#endif
}

Communicator Communicator::world() { return Communicator(mpi_active()); }
Communicator Communicator::single() { return Communicator(false); }

#ifdef PSD_HAVE_MPI
namespace {
MPI_Comm handle(bool world) { return world ? MPI_COMM_WORLD : MPI_COMM_SELF; }
int as_int(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InvalidArgument(std::string("distributed: ") + what + " exceeds an MPI message (2^31 - 1 elements)");
  return static_cast<int>(n);
}
}  // namespace
#endif

int Communicator::rank() const {
#ifdef PSD_HAVE_MPI
  if (world_) {
    int r = 0;
    MPI_Comm_rank(handle(world_), &r);
    return r;
  }
#endif
  return 0;
}

int Communicator::size() const {
#ifdef PSD_HAVE_MPI
  if (world_) {
    int s = 1;
    MPI_Comm_size(handle(world_), &s);
    return s;
  }
#endif
  return 1;
}

void Communicator::broadcast(std::string& bytes, int root) const {
#ifdef PSD_HAVE_MPI
  if (!world_) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, handle(world_));
  bytes.resize(static_cast<std::size_t>(n));
  if (n) MPI_Bcast(bytes.data(), as_int(bytes.size(), "a broadcast"), MPI_BYTE, root, handle(world_));
#else
  (void)bytes;
  (void)root;
#endif
}

void Communicator::broadcast(std::vector<double>& data, int root) const {
#ifdef PSD_HAVE_MPI
  if (world_ && !data.empty()) MPI_Bcast(data.data(), as_int(data.size(), "a broadcast"), MPI_DOUBLE, root, handle(world_));
#else
  (void)data;
  (void)root;
#endif
}

namespace {
// the sum of float or double arrays, in place, on every rank
template <class T>
void allreduce_in_place(bool world, T* data, std::size_t count) {
#ifdef PSD_HAVE_MPI
  if (world && count)
    MPI_Allreduce(MPI_IN_PLACE, data, as_int(count, "an allreduce"), std::is_same_v<T, float> ? MPI_FLOAT : MPI_DOUBLE, MPI_SUM,
                  handle(world));
#else
  (void)world;
  (void)data;
  (void)count;
#endif
}
}  // namespace

void Communicator::allreduce_sum(float* data, std::size_t count) const { allreduce_in_place(world_, data, count); }
void Communicator::allreduce_sum(double* data, std::size_t count) const { allreduce_in_place(world_, data, count); }

bool Communicator::any(bool flag) const {
#ifdef PSD_HAVE_MPI
  if (world_) {
    int in = flag ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, handle(world_));
    return out != 0;
  }
#endif
  return flag;
}

void abort_job(const Communicator& comm, int code) {
#ifdef PSD_HAVE_MPI
  if (comm.size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)comm;
  (void)code;
#endif
}

std::size_t share_begin(std::size_t count, int rank, int size) {
  const auto r = static_cast<std::size_t>(rank), s = static_cast<std::size_t>(size);
  return count / s * r + std::min(r, count % s);
}

// ---------------------------------------------------------------------------
// The work queue.

namespace {

// How a unit failed, in a form that crosses processes.
enum class Failure : std::uint8_t { kNone = 0, kInvalidArgument = 1, kNumerical = 2, kOther = 3, kOutput = 4 };

struct Outcome {
  std::size_t index = 0;
  Failure failure = Failure::kNone;
  std::string bytes;  // the result, or the failure's message
  std::exception_ptr error;  // local failures: the original exception
};

Outcome run_unit(const std::function<std::string(std::size_t)>& task, std::size_t i) {
  Outcome o;
  o.index = i;
  try {
    o.bytes = task(i);
  } catch (const InvalidArgument& e) {
    o = {i, Failure::kInvalidArgument, e.what(), std::current_exception()};
  } catch (const InputError& e) {  // the CLI's exit status 2 as InvalidArgument's
    o = {i, Failure::kInvalidArgument, e.what(), std::current_exception()};
  } catch (const OutputError& e) {  // the CLI's exit status 3
    o = {i, Failure::kOutput, e.what(), std::current_exception()};
  } catch (const NumericalError& e) {
    o = {i, Failure::kNumerical, e.what(), std::current_exception()};
  } catch (const std::exception& e) {
    o = {i, Failure::kOther, e.what(), std::current_exception()};
  } catch (...) {
    o = {i, Failure::kOther, "unknown exception", std::current_exception()};
  }
  return o;
}

[[noreturn]] void throw_failure(Failure f, const std::string& message) {
  if (f == Failure::kInvalidArgument) throw InvalidArgument(message);
  if (f == Failure::kNumerical) throw NumericalError(message);
  if (f == Failure::kOutput) throw OutputError("", message);  // the message names the file
  throw std::runtime_error(message);
}

// Completed units waiting for the thread that talks to the other ranks.
class Mailbox {
 public:
  void push(Outcome&& o) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(o));
    }
    cv_.notify_one();
  }
  // every outcome so far; waits up to `wait` for the first
  std::deque<Outcome> take(std::chrono::microseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (done_.empty()) cv_.wait_for(lock, wait, [&] { return !done_.empty(); });
    std::deque<Outcome> out;
    out.swap(done_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Outcome> done_;
};

// The lowest failing index seen so far.
struct FirstFailure {
  std::size_t index = std::numeric_limits<std::size_t>::max();
  Failure failure = Failure::kNone;
  std::string message;
  std::exception_ptr error;
  void note(const Outcome& o) {
    if (o.failure == Failure::kNone || o.index >= index) return;
    index = o.index;
    failure = o.failure;
    message = o.bytes;
    error = o.error;
  }
};

#ifdef PSD_HAVE_MPI
constexpr int kTagRequest = 1, kTagAssign = 2, kTagResult = 3, kTagDone = 4;
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

// [index: 8 bytes][failure: 1 byte][bytes]
std::string pack(const Outcome& o) {
  std::string m(9 + o.bytes.size(), '\0');
  const std::uint64_t i = o.index;
  std::memcpy(m.data(), &i, 8);
  m[8] = static_cast<char>(o.failure);
  std::memcpy(m.data() + 9, o.bytes.data(), o.bytes.size());
  return m;
}

Outcome unpack(const std::string& m) {
  PSD_ASSERT(m.size() >= 9, "work queue: short result message");
  Outcome o;
  std::uint64_t i = 0;
  std::memcpy(&i, m.data(), 8);
  o.index = static_cast<std::size_t>(i);
  o.failure = static_cast<Failure>(m[8]);
  o.bytes = m.substr(9);
  return o;
}

// A rank other than the root: asks for a unit whenever one of its workers is
// idle, runs it there, and sends the result back.
void serve(MPI_Comm comm, int jobs, const std::function<std::string(std::size_t)>& task) {
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::size_t> todo;
  bool closed = false;
  Mailbox mailbox;
  std::vector<std::thread> workers;
  for (int w = 0; w < jobs; ++w)
    workers.emplace_back([&] {
      for (;;) {
        std::size_t i = 0;
        {
          std::unique_lock<std::mutex> lock(mutex);
          cv.wait(lock, [&] { return closed || !todo.empty(); });
          if (todo.empty()) return;
          i = todo.front();
          todo.pop_front();
        }
        mailbox.push(run_unit(task, i));
      }
    });
  int idle = jobs, running = 0;
  bool stopped = false;
  for (;;) {
    while (!stopped && idle > 0) {
      char request = 0;
      MPI_Send(&request, 1, MPI_CHAR, 0, kTagRequest, comm);
      std::uint64_t i = 0;
      MPI_Recv(&i, 1, MPI_UINT64_T, 0, kTagAssign, comm, MPI_STATUS_IGNORE);
      if (i == kStop) {
        stopped = true;
        break;
      }
      {
        std::lock_guard<std::mutex> lock(mutex);
        todo.push_back(static_cast<std::size_t>(i));
      }
      cv.notify_one();
      --idle;
      ++running;
    }
    if (running == 0) break;
    for (Outcome& o : mailbox.take(std::chrono::milliseconds(50))) {
      std::string m = pack(o);
      if (m.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        // too large for one message: the unit fails (on every rank), rather than this rank alone
        const Outcome too_large{o.index, Failure::kOther, "work queue: unit " + std::to_string(o.index) +
                                                              "'s result exceeds one MPI message (2 GiB)", {}};
        m = pack(too_large);
      }
      MPI_Send(m.data(), static_cast<int>(m.size()), MPI_BYTE, 0, kTagResult, comm);
      ++idle;
      --running;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    closed = true;
  }
  cv.notify_all();
  for (auto& t : workers) t.join();
  char done = 0;
  MPI_Send(&done, 1, MPI_CHAR, 0, kTagDone, comm);
}
#endif

}  // namespace

void run_work_queue(const Communicator& comm, std::size_t count, int jobs, const std::function<std::string(std::size_t)>& task,
                    const std::function<void(std::size_t, std::string&&)>& collect) {
  if (jobs < 0) throw InvalidArgument("run_work_queue: jobs must be >= 0");
  const int ranks = comm.size();
  const int width = resolve_jobs(jobs);
  FirstFailure first;
#ifdef PSD_HAVE_MPI
  MPI_Comm mpi = ranks > 1 ? MPI_COMM_WORLD : MPI_COMM_SELF;
  if (ranks > 1 && !comm.is_root()) serve(mpi, width, task);
#endif
  if (comm.is_root()) {
    std::mutex mutex;
    std::size_t next = 0;
    const auto take = [&]() -> std::size_t {
      std::lock_guard<std::mutex> lock(mutex);
      return next < count ? next++ : count;
    };
    Mailbox mailbox;
    std::vector<std::thread> workers;
    const std::size_t local = std::min(count, static_cast<std::size_t>(width));
    for (std::size_t w = 0; w < local; ++w)
      workers.emplace_back([&] {
        for (std::size_t i = take(); i < count; i = take()) mailbox.push(run_unit(task, i));
      });
    std::size_t collected = 0;
    int serving = ranks - 1;  // ranks still asking for units
    const auto settle = [&](Outcome&& o) {
      ++collected;
      if (o.failure == Failure::kNone)
        collect(o.index, std::move(o.bytes));
      else
        first.note(o);
    };
    while (collected < count || serving > 0) {
      bool busy = false;
#ifdef PSD_HAVE_MPI
      for (int flag = 1; ranks > 1 && flag;) {
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, mpi, &flag, &status);
        if (!flag) break;
        busy = true;
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        std::string m(static_cast<std::size_t>(bytes), '\0');
        MPI_Recv(m.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, mpi, MPI_STATUS_IGNORE);
        if (status.MPI_TAG == kTagRequest) {
          const std::size_t i = take();
          const std::uint64_t reply = i < count ? static_cast<std::uint64_t>(i) : kStop;
          MPI_Send(&reply, 1, MPI_UINT64_T, status.MPI_SOURCE, kTagAssign, mpi);
        } else if (status.MPI_TAG == kTagResult) {
          settle(unpack(m));
        } else if (status.MPI_TAG == kTagDone) {
          --serving;
        }
      }
#endif
      // without other ranks the mailbox wait is the only wait; with them it is short, so requests are answered quickly
      for (Outcome& o : mailbox.take(ranks > 1 && !busy ? std::chrono::microseconds(200) : std::chrono::microseconds(busy ? 0 : 50000)))
        settle(std::move(o));
    }
    for (auto& t : workers) t.join();
  }
  // every rank learns the outcome: [failure: 1 byte][message], empty when every unit succeeded
  std::string verdict;
  if (comm.is_root() && first.failure != Failure::kNone) verdict = static_cast<char>(first.failure) + first.message;
  comm.broadcast(verdict);
  if (verdict.empty()) return;
  if (comm.is_root() && first.error) std::rethrow_exception(first.error);
  throw_failure(static_cast<Failure>(verdict[0]), verdict.substr(1));
}

}  // namespace psd::distributed
