// Roadmap precomputation on willowgarage_office.dae (../shared/datasets/scenes):
//  - BM_Table/N: the visibility table of the first N spheres of the default sampler
//    (r_min 0.05, r_max 2, coverage 0.95), K = 32 with early stopping; counters: rays/s,
//    table MiB, peak RSS, stopped-early fraction;
//  - BM_RawRays/N: raw occlusion rate of the same ray distribution (segments of random
//    pairs of those spheres, in cache, batches of 512 as the table traces them);
//  - BM_Build/N: spheres + portals + graph + table for N spheres (r_min chosen by N).
// Run in a Release build on the target thread count, e.g.
//   build/release/tests/bench/vtp_bench_roadmap --benchmark_filter=Table --threads 2
// (--threads T is read by this program before Google Benchmark's own flags).

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <memory>
#include <span>
#include <thread>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/portal_graph.h"
#include "vtp/roadmap/sphere_sampler.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/visibility/segment_sampler.h"
#include "vtp/visibility/visibility_builder.h"

#ifndef VTP_SCENES_DIR
#define VTP_SCENES_DIR ""
#endif

namespace {

int gThreads = 2;

struct Office {
  vtp::TriangleMesh mesh;
  std::unique_ptr<vtp::RayScene> scene;
  std::vector<vtp::Ball> spheres;  // the first 16,000 spheres of the default sampler
};

const Office* office() {
  static const std::unique_ptr<Office> o = []() -> std::unique_ptr<Office> {
    const std::string path = std::string(VTP_SCENES_DIR) + "/willowgarage_office.dae";
    if (!std::filesystem::exists(path)) return nullptr;
    auto out = std::make_unique<Office>();
    out->mesh = vtp::loadScene(path);
    out->scene = std::make_unique<vtp::RayScene>(out->mesh);
    out->spheres = vtp::sampleSpheres(*out->scene, out->mesh.bounds(), vtp::SamplerParams{},
                                      gThreads, nullptr, 16000)
                       .spheres;
    return out;
  }();
  return o.get();
}

double peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_Table(benchmark::State& state) {
  const Office* o = office();
  if (o == nullptr) return state.SkipWithError("willowgarage_office.dae not found");
  const std::vector<vtp::Ball> spheres(o->spheres.begin(), o->spheres.begin() + state.range(0));
  vtp::VisibilityStats stats;
  for (auto _ : state) {
    const vtp::VisibilityTable t =
        vtp::computeVisibility(*o->scene, spheres, {}, gThreads, nullptr, &stats);
    benchmark::DoNotOptimize(t.storedBlocks());
  }
  state.counters["spheres"] = static_cast<double>(spheres.size());
  state.counters["Mrays_per_s"] = stats.raysPerS / 1e6;
  state.counters["rays_per_pair"] = static_cast<double>(stats.rays) / stats.pairs;
  state.counters["early_fraction"] = static_cast<double>(stats.stoppedEarly) / stats.pairs;
  state.counters["pairs_by_blocks"] = static_cast<double>(stats.pairsByBlocks) / stats.pairs;
  state.counters["table_MiB"] = static_cast<double>(stats.tableBytes) / 1048576.0;
  state.counters["peak_rss_MiB"] = peakRssMiB();
}

void BM_RawRays(benchmark::State& state) {
  const Office* o = office();
  if (o == nullptr) return state.SkipWithError("willowgarage_office.dae not found");
  const auto m = static_cast<std::uint32_t>(state.range(0));
  constexpr std::size_t kRays = 2'000'000, kBatch = 512;
  std::vector<vtp::Vec3> a(kRays), b(kRays);
  vtp::SegmentSampler pick(11);
  for (std::size_t k = 0; k < kRays;) {
    auto i = static_cast<std::uint32_t>(pick.uniform() * m);
    auto j = static_cast<std::uint32_t>(pick.uniform() * m);
    if (i == j) continue;
    vtp::SegmentSampler rng(vtp::pairSeed(1, std::min(i, j), std::max(i, j)));
    for (int r = 0; r < 16 && k < kRays; ++r, ++k)
      rng.segment(o->spheres[std::min(i, j)], o->spheres[std::max(i, j)], a[k], b[k]);
  }
  // The same thread count as the table: trace batches from gThreads std::threads.
  for (auto _ : state) {
    std::vector<std::thread> workers;
    std::atomic<std::size_t> next{0};
    for (int t = 0; t < gThreads; ++t)
      workers.emplace_back([&] {
        std::vector<vtp::Vec3> ca(kBatch), cb(kBatch);
        std::vector<std::uint8_t> blocked(kBatch);
        for (std::size_t s; (s = next.fetch_add(kBatch)) < kRays;) {
          const std::size_t n = std::min(kBatch, kRays - s);
          std::copy_n(a.begin() + s, n, ca.begin());
          std::copy_n(b.begin() + s, n, cb.begin());
          o->scene->occluded(std::span<const vtp::Vec3>(ca.data(), n),
                             std::span<const vtp::Vec3>(cb.data(), n),
                             std::span<std::uint8_t>(blocked.data(), n));
        }
      });
    for (std::thread& w : workers)
      w.join();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRays));
}

void BM_Build(benchmark::State& state) {
  const Office* o = office();
  if (o == nullptr) return state.SkipWithError("willowgarage_office.dae not found");
  vtp::SamplerParams p;
  p.rMin = static_cast<double>(state.range(0)) / 1000.0;  // r_min in mm
  p.coverage = 0.8;
  vtp::BuildStats stats;
  vtp::Roadmap map;
  for (auto _ : state) {
    map = vtp::buildRoadmap(*o->scene, o->mesh, p, 0.1, 32, gThreads, nullptr, &stats);
  }
  state.counters["spheres"] = static_cast<double>(map.spheres.size());
  state.counters["portals"] = static_cast<double>(map.portals.size());
  state.counters["sampling_s"] = stats.samplingS;
  state.counters["portals_s"] = stats.portalsS;
  state.counters["visibility_s"] = stats.visibilityS;
  state.counters["Mrays_per_s"] = stats.table.raysPerS / 1e6;
  state.counters["table_MiB"] = stats.table.tableBytes / 1048576.0;
  state.counters["peak_rss_MiB"] = peakRssMiB();
}

BENCHMARK(BM_Table)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(4000)
    ->Arg(8000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_RawRays)->Arg(1000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Build)
    ->Arg(400)
    ->Arg(300)
    ->Arg(200)
    ->Arg(150)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // --threads T (ours), then Google Benchmark's flags.
  std::vector<char*> rest;
  for (int k = 0; k < argc; ++k) {
    if (std::strcmp(argv[k], "--threads") == 0 && k + 1 < argc) {
      gThreads = std::max(1, std::atoi(argv[++k]));
      continue;
    }
    rest.push_back(argv[k]);
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
