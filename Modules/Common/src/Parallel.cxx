#include "dsc/Parallel.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <system_error>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dsc/Error.h"

namespace dsc {

namespace {

// The cores this process may run on (its affinity mask, which a batch scheduler sets),
// at least 1.
int availableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Workers that sleep on a condition variable between loops. (A pool whose idle workers
// spin, as oneTBB's do, took cycles from the serial mesh work on a machine whose two
// cores are hyper-threads of one.) One loop at a time; a loop started while another
// runs, from inside one, or in a child process after fork() (which has no workers)
// runs on its calling thread alone. The pool is never destroyed: a host thread may
// still be inside a loop when the process exits.
class WorkerPool {
 public:
  static WorkerPool& instance() {
    static WorkerPool* pool = new WorkerPool(availableCores() - 1);
    return *pool;
  }

  // Runs body(c) for c in [0, chunks) on the caller and up to helpers workers.
  void run(std::size_t chunks, int helpers, const std::function<void(std::size_t)>& body) {
    helpers = std::min(helpers, static_cast<int>(threads_.size()));
    std::unique_lock<std::mutex> busy(busy_, std::defer_lock);
    if (insideLoop() || helpers <= 0 || ::getpid() != owner_ || !busy.try_lock()) {
      for (std::size_t c = 0; c < chunks; ++c) body(c);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(m_);
      body_ = &body;
      chunks_ = chunks;
      next_.store(0);
      wanted_ = helpers;
      joined_ = 0;
      open_ = true;
      error_ = nullptr;
      errorChunk_ = chunks;
      ++generation_;
    }
    wake_.notify_all();
    work();
    // Every chunk is taken: workers that have not joined yet (a wake-up takes a while)
    // stay out, and only those that did are waited for.
    std::unique_lock<std::mutex> lock(m_);
    open_ = false;
    done_.wait(lock, [&] { return joined_ == 0; });
    body_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

 private:
  explicit WorkerPool(int workers) {
    try {
      for (int id = 0; id < workers; ++id) threads_.emplace_back([this, id] { loop(id); });
    } catch (const std::system_error&) {
      // fewer threads than cores could be started: work with those
    }
  }

  static bool& insideLoopFlag() {
    static thread_local bool inside = false;
    return inside;
  }
  static bool insideLoop() { return insideLoopFlag(); }

  // Takes chunks until none is left. After a failure no new chunk starts, and the
  // caller gets the exception of the lowest failed chunk, as a serial loop would.
  void work() {
    insideLoopFlag() = true;
    for (std::size_t c; (c = next_.fetch_add(1)) < chunks_;) {
      try {
        (*body_)(c);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m_);
        if (c < errorChunk_) {
          errorChunk_ = c;
          error_ = std::current_exception();
        }
        next_.store(chunks_);
      }
    }
    insideLoopFlag() = false;
  }

  void loop(int id) {
    std::uint64_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m_);
        wake_.wait(lock, [&] { return generation_ != seen && id < wanted_; });
        seen = generation_;
        if (!open_) continue;  // woke after the loop's chunks were all taken
        ++joined_;
      }
      work();
      std::lock_guard<std::mutex> lock(m_);
      if (--joined_ == 0) done_.notify_one();
    }
  }

  std::mutex busy_;  // held by the caller of the running loop
  std::mutex m_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t chunks_ = 0;
  std::atomic<std::size_t> next_{0};
  int wanted_ = 0, joined_ = 0;
  bool open_ = false;  // chunks may still be untaken: workers may join
  std::uint64_t generation_ = 0;
  std::size_t errorChunk_ = 0;
  std::exception_ptr error_;
  const pid_t owner_ = ::getpid();
};

// The thread limit of the calling thread's current withThreads scope (0: none).
int& threadLimit() {
  static thread_local int limit = 0;
  return limit;
}

}  // namespace

int resolveThreads(int requested) {
  if (requested < 0 || requested > kMaxThreads)
    throw ParameterError("threads must be in 0.." + std::to_string(kMaxThreads) + " (0 = all cores)");
  return requested > 0 ? requested : availableCores();
}

int usableThreads(int requested) { return std::min(resolveThreads(requested), availableCores()); }

int currentThreads() { return threadLimit() > 0 ? std::min(threadLimit(), availableCores()) : availableCores(); }

void withThreads(int threads, const std::function<void()>& f) {
  struct Scope {  // the outer limit comes back however f ends
    int outer = threadLimit();
    ~Scope() { threadLimit() = outer; }
  } scope;
  threadLimit() = threads == 0 && scope.outer > 0 ? scope.outer : resolveThreads(threads);
  f();
}

void parallelChunks(std::size_t n, std::size_t grain,
                    const std::function<void(std::size_t, std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t chunks = chunkCount(n, grain);
  const std::function<void(std::size_t)> chunk = [&](std::size_t c) {
    body(c, c * grain, std::min(n, (c + 1) * grain));
  };
  // Outside a withThreads scope, every worker the pool has (it caps the count).
  const std::size_t limit = threadLimit() > 0 ? static_cast<std::size_t>(threadLimit()) : chunks;
  WorkerPool::instance().run(chunks, static_cast<int>(std::min(chunks, limit)) - 1, chunk);
}

}  // namespace dsc
