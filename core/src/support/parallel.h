#pragma once
// ParallelRunner: the library's one way to run a loop on several threads (the sampler's
// geometry queries and coverage estimate, the visibility table's block rows). Internal to
// vtp_core.
//
// Backends: TBB (a task arena of the given size, parallel_for) by default; std::thread with
// VTP_PARALLEL_STD (CMake option VTP_PARALLEL_STD, set by the tsan preset). Debian's TBB is
// not built with ThreadSanitizer, which then reports its task handoff as races; with plain
// threads (whose creation and joining TSan understands) the project's own concurrency is
// what gets checked. Both backends give every index to exactly one call of the body, in
// chunks of at most `grain`, and return when all are done (an exception of a body stops the
// chunks not started and is rethrown to the caller); results that do not depend on
// the order of the chunks are the same for both.

#include <algorithm>
#include <cstddef>
#include <thread>

#if defined(VTP_PARALLEL_STD)
#include <atomic>
#include <exception>
#include <mutex>
#include <vector>
#else
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace vtp::detail {

// The threads "all cores" means (threads <= 0).
inline int hardwareThreads() {
#if defined(VTP_PARALLEL_STD)
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
#else
  return tbb::this_task_arena::max_concurrency();
#endif
}

class ParallelRunner {
 public:
  // threads <= 0: all cores.
  explicit ParallelRunner(int threads)
      : threads_(threads > 0 ? threads : hardwareThreads())
#if !defined(VTP_PARALLEL_STD)
        ,
        arena_(threads_)
#endif
  {
  }

  int threads() const {
    return threads_;
  }

  // body(begin, end) for chunks [begin, end) of [0, n), each at most `grain` long, on up to
  // threads() threads (the caller's among them). Not reentrant from inside a body.
  template <class F>
  void forChunks(std::size_t n, std::size_t grain, F&& body) const {
    if (n == 0) return;
    grain = std::max<std::size_t>(grain, 1);
#if defined(VTP_PARALLEL_STD)
    const std::size_t chunks = (n + grain - 1) / grain;
    std::atomic<std::size_t> next{0};
    std::mutex failedMutex;
    std::exception_ptr failed;  // the first exception of a body: rethrown, the rest skipped
    auto work = [&] {
      try {
        for (std::size_t c = next.fetch_add(1); c < chunks; c = next.fetch_add(1))
          body(c * grain, std::min(n, (c + 1) * grain));
      } catch (...) {
        next = chunks;
        const std::lock_guard<std::mutex> lock(failedMutex);
        if (!failed) failed = std::current_exception();
      }
    };
    const std::size_t helpers =
        std::min<std::size_t>(chunks, static_cast<std::size_t>(threads_)) - 1;
    std::vector<std::thread> pool;
    pool.reserve(helpers);
    for (std::size_t t = 0; t < helpers; ++t)
      pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
      t.join();
    if (failed) std::rethrow_exception(failed);
#else
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, n, grain),
          [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
#endif
  }

 private:
  int threads_;
#if !defined(VTP_PARALLEL_STD)
  mutable tbb::task_arena arena_;
#endif
};

}  // namespace vtp::detail
