#include "dsc/Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "dsc/Error.h"

namespace dsc {

int resolveThreads(int requested) {
  if (requested < 0 || requested > 4096) throw ParameterError("threads must be in 0..4096 (0 = all cores)");
  if (requested > 0) return requested;
  return tbb::info::default_concurrency();
}

void withThreads(int threads, const std::function<void()>& f) {
  if (threads == 0 && tbb::this_task_arena::current_thread_index() != tbb::task_arena::not_initialized) {
    f();  // inside an arena already: keep its limit
    return;
  }
  tbb::task_arena arena(resolveThreads(threads));
  arena.execute(f);
}

void parallelChunks(std::size_t n, std::size_t grain,
                    const std::function<void(std::size_t, std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t chunks = chunkCount(n, grain);
  auto run = [&](std::size_t c) { body(c, c * grain, std::min(n, (c + 1) * grain)); };
  if (chunks == 1 || tbb::this_task_arena::max_concurrency() == 1) {
    for (std::size_t c = 0; c < chunks; ++c) run(c);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t c = r.begin(); c != r.end(); ++c) run(c);
                    },
                    tbb::simple_partitioner());
}

}  // namespace dsc
