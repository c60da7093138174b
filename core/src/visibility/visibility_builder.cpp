#include "vtp/visibility/visibility_builder.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <span>
#include <thread>
#if defined(__SSE__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "vtp/scene/ray_scene.h"
#include "vtp/visibility/segment_sampler.h"

namespace vtp {
namespace {

// Pairs traced together in one batch call (their first k0 rays, then the rest of the
// undecided ones).
constexpr int kPairsPerBlock = 32;

struct PairState {
  std::uint32_t j = 0;
  std::uint64_t rng = 0;  // generator state after the first k0 rays
  int freeCount = 0;
  bool done = false;
};

int firstPhaseRays(const VisibilityParams& p) {
  return (p.earlyStopRays > 0 && p.earlyStopRays < p.rays) ? p.earlyStopRays : p.rays;
}

// Scratch buffers of one worker; thread_local so that blocks reuse them.
struct Scratch {
  std::vector<Vec3> a, b;
  std::vector<std::uint8_t> blocked;
  void resize(std::size_t n) {
    if (a.size() < n) {
      a.resize(n);
      b.resize(n);
      blocked.resize(n);
    }
  }
};

// Traces pairs (i, js) and writes their values to the table. Returns the rays cast and
// adds the pairs stopped early.
std::uint64_t tracePairs(const RayScene& scene, const std::vector<Ball>& spheres,
                         const VisibilityParams& params, std::uint32_t i,
                         std::span<PairState> pairs, VisibilityTable& table,
                         std::uint64_t& stoppedEarly, Scratch& s) {
  const int k0 = firstPhaseRays(params);
  const int kRest = params.rays - k0;
  const Ball& bi = spheres[i];
  std::uint64_t rays = 0;

  // Phase 1: the first k0 rays of every pair.
  s.resize(pairs.size() * static_cast<std::size_t>(std::max(k0, kRest)));
  std::size_t n = 0;
  for (PairState& p : pairs) {
    SegmentSampler rng(pairSeed(params.seed, i, p.j));
    const Ball& bj = spheres[p.j];
    for (int r = 0; r < k0; ++r, ++n)
      rng.segment(bi, bj, s.a[n], s.b[n]);
    p.rng = rng.state();
  }
  scene.occluded(std::span<const Vec3>(s.a.data(), n), std::span<const Vec3>(s.b.data(), n),
                 std::span<std::uint8_t>(s.blocked.data(), n));
  rays += n;
  n = 0;
  for (PairState& p : pairs) {
    int freeCount = 0;
    for (int r = 0; r < k0; ++r, ++n)
      freeCount += s.blocked[n] ? 0 : 1;
    p.freeCount = freeCount;
    p.done = kRest == 0 || freeCount == 0 || freeCount == k0;
    if (p.done && kRest > 0) ++stoppedEarly;
  }

  // Phase 2: the remaining K - k0 rays of the undecided pairs.
  if (kRest > 0) {
    n = 0;
    for (PairState& p : pairs) {
      if (p.done) continue;
      SegmentSampler rng(p.rng);
      const Ball& bj = spheres[p.j];
      for (int r = 0; r < kRest; ++r, ++n)
        rng.segment(bi, bj, s.a[n], s.b[n]);
    }
    if (n > 0) {
      scene.occluded(std::span<const Vec3>(s.a.data(), n), std::span<const Vec3>(s.b.data(), n),
                     std::span<std::uint8_t>(s.blocked.data(), n));
      rays += n;
    }
    n = 0;
    for (PairState& p : pairs) {
      if (p.done) continue;
      for (int r = 0; r < kRest; ++r, ++n)
        p.freeCount += s.blocked[n] ? 0 : 1;
    }
  }

  // Values: an early stop is 0 or 1; otherwise free / K.
  for (const PairState& p : pairs) {
    const bool early = kRest > 0 && p.done;  // phase-2 pairs have done == false
    const double v =
        early ? (p.freeCount == 0 ? 0.0 : 1.0) : static_cast<double>(p.freeCount) / params.rays;
    table.set(i, p.j, v);
  }
  return rays;
}

}  // namespace

double pairVisibility(const RayScene& scene, const Ball& a, const Ball& b, std::uint64_t seed,
                      const VisibilityParams& params, int* raysCast) {
  const int k0 = firstPhaseRays(params);
  const int kRest = params.rays - k0;
  SegmentSampler rng(seed);
  std::vector<Vec3> pa(static_cast<std::size_t>(params.rays)), pb(pa.size());
  std::vector<std::uint8_t> blocked(pa.size());
  for (int r = 0; r < params.rays; ++r)
    rng.segment(a, b, pa[r], pb[r]);
  scene.occluded(std::span<const Vec3>(pa.data(), k0), std::span<const Vec3>(pb.data(), k0),
                 std::span<std::uint8_t>(blocked.data(), k0));
  int freeCount = 0;
  for (int r = 0; r < k0; ++r)
    freeCount += blocked[r] ? 0 : 1;
  if (raysCast) *raysCast = k0;
  if (kRest == 0) return static_cast<double>(freeCount) / params.rays;
  if (freeCount == 0) return 0.0;
  if (freeCount == k0) return 1.0;
  scene.occluded(std::span<const Vec3>(pa.data() + k0, kRest),
                 std::span<const Vec3>(pb.data() + k0, kRest),
                 std::span<std::uint8_t>(blocked.data() + k0, kRest));
  for (int r = k0; r < params.rays; ++r)
    freeCount += blocked[r] ? 0 : 1;
  if (raysCast) *raysCast = params.rays;
  return static_cast<double>(freeCount) / params.rays;
}

VisibilityTable computeVisibility(const RayScene& scene, const std::vector<Ball>& spheres,
                                  const VisibilityParams& params, int threads, Progress* progress,
                                  VisibilityStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  if (spheres.size() > VisibilityTable::kMaxSpheres) {
    VisibilityTable probe(static_cast<std::uint32_t>(
        std::min<std::size_t>(spheres.size(), 0xffffffffu)));  // throws CapacityError
  }
  const auto n = static_cast<std::uint32_t>(spheres.size());
  VisibilityTable table(n);
  if (params.rays <= 0) throw std::invalid_argument("visibility rays must be positive");

  const std::uint64_t totalPairs = VisibilityTable::bytesFor(n);
  std::atomic<std::uint64_t> pairsDone{0}, raysCast{0}, early{0};
  std::atomic<bool> cancelled{false};
  std::mutex reportMutex;
  const std::uint64_t reportEvery = std::max<std::uint64_t>(1, totalPairs / 200);
  std::atomic<std::uint64_t> nextReport{reportEvery};

  auto row = [&](std::uint32_t i, Scratch& scratch) {
    std::array<PairState, kPairsPerBlock> block;
    std::uint64_t rowRays = 0, rowEarly = 0;
    for (std::uint32_t j0 = i + 1; j0 < n; j0 += kPairsPerBlock) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      const std::uint32_t count = std::min<std::uint32_t>(kPairsPerBlock, n - j0);
      for (std::uint32_t k = 0; k < count; ++k)
        block[k] = PairState{j0 + k, 0, 0, false};
      rowRays += tracePairs(scene, spheres, params, i, std::span<PairState>(block.data(), count),
                            table, rowEarly, scratch);
    }
    raysCast += rowRays;
    early += rowEarly;
    const std::uint64_t done = (pairsDone += n - 1 - i);
    if (progress != nullptr) {
      if (progress->cancelled()) cancelled = true;
      std::uint64_t expected = nextReport.load();
      if (progress->report && done >= expected &&
          nextReport.compare_exchange_strong(expected, done + reportEvery)) {
        std::lock_guard<std::mutex> lock(reportMutex);
        progress->report(static_cast<double>(done) / static_cast<double>(totalPairs), "visibility");
      }
    }
  };

  const int threadCount = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threadCount);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::uint32_t>& r) {
                        thread_local Scratch scratch;
#if defined(__SSE__)
                        // Embree: flush-to-zero and denormals-are-zero in every tracing thread.
                        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
                        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
                        for (std::uint32_t i = r.begin(); i != r.end(); ++i)
                          row(i, scratch);
                      });
  });
  if (cancelled) throw BuildCancelled();
  if (progress != nullptr && progress->report) progress->report(1.0, "visibility");

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats != nullptr) {
    stats->pairs = totalPairs;
    stats->rays = raysCast;
    stats->stoppedEarly = early;
    stats->seconds = seconds;
    stats->raysPerS = seconds > 0.0 ? static_cast<double>(raysCast) / seconds : 0.0;
  }
  return table;
}

}  // namespace vtp
