#include "bench_rays_command.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>

#include "error_text.h"
#include "exit_codes.h"
#include "scene_source.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/sphere_sampler.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/visibility/segment_sampler.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Rays per batch call in the raw measurement: the table's phase-1 batch (32 pairs x 16).
constexpr std::size_t kBatch = 512;

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int runBenchRays(const BenchRaysOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.rays < 1000) throw InputError("--rays must be at least 1000");
    SceneSource source = resolveScene(o.scene);
    const RayScene scene(source.mesh);
    const int threads = o.threads > 0 ? o.threads : tbb::this_task_arena::max_concurrency();

    // Spheres: from the map, or a quick coarse roadmap.
    std::vector<Ball> spheres;
    if (!o.mapPath.empty()) {
      spheres = readRoadmap(o.mapPath, source.mesh.hash()).spheres;
    } else {
      SamplerParams p;
      p.rMin = 0.2;
      p.coverage = 0.6;
      p.rejectionBudget = 2000;
      p.seed = o.seed;
      p.domain = source.domain;
      spheres = sampleSpheres(scene, source.domain ? *source.domain : source.mesh.bounds(), p,
                              threads, nullptr, 20000)
                    .spheres;
    }
    if (spheres.size() < 2) throw InputError("fewer than 2 spheres: nothing to measure");

    // A seeded subset of m spheres whose table casts about `rays` rays (K = 32).
    constexpr int kRaysPerPair = 32;
    const auto wantPairs = static_cast<double>(o.rays) / kRaysPerPair;
    auto m = static_cast<std::size_t>(std::ceil(0.5 + std::sqrt(0.25 + 2.0 * wantPairs)));
    m = std::clamp<std::size_t>(m, 2, spheres.size());
    SegmentSampler pick(o.seed * 0x9e3779b97f4a7c15ULL + 7);
    for (std::size_t k = 0; k < m; ++k) {  // partial Fisher-Yates
      const auto r = k + static_cast<std::size_t>(pick.uniform() * (spheres.size() - k));
      std::swap(spheres[k], spheres[r]);
    }
    spheres.resize(m);

    // The same distribution: segments between uniform points of random pairs of the subset,
    // the first 32 segments of each pair's own generator.
    std::vector<Vec3> a(o.rays), b(o.rays);
    std::vector<std::uint8_t> blocked(o.rays);
    for (std::size_t k = 0; k < o.rays;) {
      auto i = static_cast<std::uint32_t>(pick.uniform() * m);
      auto j = static_cast<std::uint32_t>(pick.uniform() * m);
      if (i == j) continue;
      if (i > j) std::swap(i, j);
      SegmentSampler rng(pairSeed(o.seed, i, j));
      for (int r = 0; r < kRaysPerPair && k < o.rays; ++r, ++k)
        rng.segment(spheres[i], spheres[j], a[k], b[k]);
    }

    tbb::task_arena arena(threads);
    const auto runRaw = [&](bool batch) {
      const auto t0 = Clock::now();
      arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, o.rays, kBatch),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            const std::size_t n = r.size();
                            if (batch) {
                              scene.occluded(
                                  std::span<const Vec3>(a.data() + r.begin(), n),
                                  std::span<const Vec3>(b.data() + r.begin(), n),
                                  std::span<std::uint8_t>(blocked.data() + r.begin(), n));
                            } else {
                              for (std::size_t k = r.begin(); k != r.end(); ++k)
                                blocked[k] = scene.occluded(a[k], b[k]) ? 1 : 0;
                            }
                          });
      });
      return static_cast<double>(o.rays) / seconds(t0);
    };
    // Trace time only: each chunk's segments are copied to a small per-thread buffer (in
    // cache, as in the table), and only the occluded() calls are timed; the rate is rays
    // over the summed busy time divided by the thread count.
    const auto runTraceOnly = [&] {
      std::atomic<std::int64_t> busyNs{0};
      arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, o.rays, kBatch),
            [&](const tbb::blocked_range<std::size_t>& r) {
              thread_local std::vector<Vec3> ca, cb;
              thread_local std::vector<std::uint8_t> cblocked;
              const std::size_t n = r.size();
              ca.assign(a.begin() + r.begin(), a.begin() + r.end());
              cb.assign(b.begin() + r.begin(), b.begin() + r.end());
              cblocked.resize(n);
              const auto t0 = Clock::now();
              scene.occluded(ca, cb, cblocked);
              busyNs +=
                  std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count();
            });
      });
      return static_cast<double>(o.rays) * threads / (static_cast<double>(busyNs) * 1e-9);
    };
    runRaw(true);  // warm-up: page in the BVH and the buffers
    const double rawBatch = runRaw(true);
    const double rawSingle = runRaw(false);
    const double rawTraceOnly = runTraceOnly();
    std::size_t blockedCount = 0;
    for (const std::uint8_t x : blocked)
      blockedCount += x;

    VisibilityParams vp;
    vp.rays = kRaysPerPair;
    vp.earlyStopRays = kRaysPerPair / 2;
    vp.seed = o.seed;
    VisibilityStats vs;
    computeVisibility(scene, spheres, vp, threads, nullptr, &vs);
    const double raw = std::max({rawBatch, rawSingle, rawTraceOnly});
    const double ratio = vs.raysPerS / raw;

    if (o.json) {
      nlohmann::ordered_json j;
      j["threads"] = threads;
      j["spheres"] = m;
      j["rays"] = o.rays;
      j["blocked_fraction"] = static_cast<double>(blockedCount) / o.rays;
      j["raw_batch_rays_per_s"] = rawBatch;
      j["raw_single_rays_per_s"] = rawSingle;
      j["raw_trace_only_rays_per_s"] = rawTraceOnly;
      j["raw_rays_per_s"] = raw;
      j["table_rays"] = vs.rays;
      j["table_rays_per_s"] = vs.raysPerS;
      j["ratio"] = ratio;
      out << j.dump() << '\n';
    } else {
      out << "scene: " << source.description << ", " << threads << " threads, " << m << " spheres ("
          << (o.mapPath.empty() ? "quick sampler" : o.mapPath) << ")\n"
          << "raw occlusion, batch of " << kBatch << ": " << rawBatch / 1e6 << " Mrays/s\n"
          << "raw occlusion, one ray at a time: " << rawSingle / 1e6 << " Mrays/s ("
          << 100.0 * static_cast<double>(blockedCount) / o.rays << " % blocked)\n"
          << "raw occlusion, batch of " << kBatch
          << " in cache, trace time only: " << rawTraceOnly / 1e6 << " Mrays/s\n"
          << "visibility table: " << vs.raysPerS / 1e6 << " Mrays/s (" << vs.rays << " rays, "
          << vs.pairs << " pairs, " << vs.stoppedEarly << " stopped early)\n"
          << "ratio table / best raw: " << ratio << '\n';
    }
    return kExitOk;
  } catch (const RoadmapFileError& e) {
    err << "vtp bench-rays: " << e.what() << " [" << roadmapFileErrorName(e.kind()) << "]\n";
    return kExitError;
  } catch (const std::exception& e) {
    err << "vtp bench-rays: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
