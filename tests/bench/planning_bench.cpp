// Runtime planning on willowgarage_office.dae (../shared/datasets/scenes): 1,000 seeded
// queries (start, goal, focus: free points of the roadmap; 20 obstacles in free space that
// keep clear of start and goal; goal in the start's roadmap component), alpha 2, on a
// roadmap built here with
//   r_min 0.25, r_max 2, coverage 0.8, seed 7, rejection budget 5000, K = 16, rc 0.1
// (7,761 spheres, 21,218 portals, 153,528 edges; 15 s on 2 threads; --r-min, --coverage
// change them: r_min 0.15, coverage 0.9 gives 93k portals in 157 s). Reports, per strategy, the
// latencies of plan() (obstacle tests and cones included) as p50 / p99 / max in ms, of plan() +
// smoothPath() as p50 / p99, and the growth of plan() with 1, 10 and 100 obstacles (hull). Plain
// program (no Google Benchmark loop: percentiles over fixed queries are the figures wanted):
//   build/release/tests/bench/vtp_bench_planning [--queries N] [--threads T] [--repeat R]
//                                                [--clock wall|cpu] [--cache FILE]
//                                                [--only
//                                                strategies|heuristics|visibility|obstacles]
//                                                [--worst N] [--refine-after T] [--pick I,J,...]
//                                                [--scene MESH --map FILE]
// (--repeat R: each timed call runs R times and the fastest counts; --clock cpu: thread CPU
// time. Both make the figures robust on a shared machine; the defaults are 1 and wall.
// --worst N: the N slowest queries per heuristic, with their expansions and costs;
// --refine-after T: Query::staticRefineAfter of the strategy runs and of the heuristics
// table's first row, default kStaticRefineAfter. --only visibility: that first row alone.
// --pick I,J,...: only these of the N seeded queries, with their seeds (query 227 of 300 is
// the same query alone), e.g. the slowest that --worst names, to profile them.
// --scene MESH --map FILE: another scene (any format vtp reads) and its roadmap as it is,
// read only (e.g. `vtp build MESH --out FILE` with the defaults); the roadmap must be the
// scene's and built for a camera radius of at least 0.1.)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "vtp/flight/flight.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/support/splitmix.h"

#ifndef VTP_SCENES_DIR
#define VTP_SCENES_DIR ""
#endif

namespace {

using namespace vtp;
using Clock = std::chrono::steady_clock;

using Rng = SplitMix64;

Vec3 freePoint(const Roadmap& map, const RayScene& scene, Rng& rng, double margin) {
  const Aabb& d = map.domain;
  for (int tries = 0; tries < 100000; ++tries) {
    const Vec3 p{rng.uniform(d.lo.x, d.hi.x), rng.uniform(d.lo.y, d.hi.y),
                 rng.uniform(d.lo.z, d.hi.z)};
    bool in = false;
    for (const Ball& b : map.spheres)
      if (contains(b, p)) {
        in = true;
        break;
      }
    if (in && !scene.inside(p) && scene.distanceToGeometry(p, margin) >= margin) return p;
  }
  return map.spheres.front().center;
}

// Component of the roadmap around p (-1: no sphere with a portal contains it).
long componentOf(const Roadmap& map, const std::vector<long>& sphereComponent, const Vec3& p) {
  for (std::uint32_t s = 0; s < map.spheres.size(); ++s)
    if (sphereComponent[s] >= 0 && contains(map.spheres[s], p)) return sphereComponent[s];
  return -1;
}

std::vector<Query> makeQueries(const Roadmap& map, const RayScene& scene, int count, int obstacles,
                               double rc) {
  std::vector<long> sphereComponent(map.spheres.size(), -1);
  for (std::uint32_t k = 0; k < map.portals.size(); ++k) {
    sphereComponent[map.portals[k].sphereA] = map.component[k];
    sphereComponent[map.portals[k].sphereB] = map.component[k];
  }
  std::vector<Query> out;
  for (int i = 0; i < count; ++i) {
    Rng rng(900000 + static_cast<std::uint64_t>(i));
    Query q;
    q.cameraRadius = rc;
    q.alpha = 2.0;
    q.start = freePoint(map, scene, rng, 0.2);
    // The goal in the start's component (pairs across components fail at once).
    const long c = componentOf(map, sphereComponent, q.start);
    q.goal = freePoint(map, scene, rng, 0.2);
    for (int tries = 0; tries < 500 && componentOf(map, sphereComponent, q.goal) != c; ++tries)
      q.goal = freePoint(map, scene, rng, 0.2);
    q.focus = freePoint(map, scene, rng, 0.0);
    for (int k = 0, tries = 0; k < obstacles && tries < 100 * obstacles; ++tries) {
      const Ball b{freePoint(map, scene, rng, 0.0), rng.uniform(0.2, 0.6)};
      if (distance(b.center, q.start) <= b.radius + rc ||
          distance(b.center, q.goal) <= b.radius + rc)
        continue;
      q.obstacles.push_back(b);
      ++k;
    }
    out.push_back(q);
  }
  return out;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[k];
}

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// --repeat R: every timed call runs R times and the fastest counts (other processes on a
// shared machine only ever add time).
// --clock cpu: the calling thread's CPU time instead of wall time (a loaded machine then
// adds no time spent waiting for a core, only cache contention).
int gRepeat = 1;
bool gCpuClock = false;

double nowMs() {
  if (gCpuClock) {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
  return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

template <class F>
double fastestMs(F&& f) {
  double best = 1e300;
  for (int i = 0; i < gRepeat; ++i) {
    const double t0 = nowMs();
    f();
    best = std::min(best, nowMs() - t0);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int queries = 1000, threads = 2, worst = 0;
  std::uint64_t refineAfter = kStaticRefineAfter;
  std::string cachePath, only;  // --only strategies|heuristics|obstacles: one table
  const std::string defaultScene = std::string(VTP_SCENES_DIR) + "/willowgarage_office.dae";
  std::string path = defaultScene, mapPath;  // --scene, --map
  std::string pick;                          // --pick I,J,...: only these of the seeded queries
  double coverage = 0.8, rMin = 0.25;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--queries") == 0) queries = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--coverage") == 0) coverage = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--r-min") == 0) rMin = std::atof(argv[i + 1]);
    if (std::strcmp(argv[i], "--cache") == 0) cachePath = argv[i + 1];
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
    if (std::strcmp(argv[i], "--repeat") == 0) gRepeat = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--clock") == 0) gCpuClock = std::strcmp(argv[i + 1], "cpu") == 0;
    if (std::strcmp(argv[i], "--worst") == 0) worst = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--refine-after") == 0)
      refineAfter = std::strtoull(argv[i + 1], nullptr, 10);
    if (std::strcmp(argv[i], "--scene") == 0) path = argv[i + 1];
    if (std::strcmp(argv[i], "--map") == 0) mapPath = argv[i + 1];
    if (std::strcmp(argv[i], "--pick") == 0) pick = argv[i + 1];
  }
  if (!std::filesystem::exists(path)) {
    if (path != defaultScene) {  // the user's scene: an error, not a skip
      std::fprintf(stderr, "vtp_bench_planning: %s not found\n", path.c_str());
      return 2;
    }
    std::printf("skipped: %s not found\n", path.c_str());
    return 0;
  }
  const TriangleMesh mesh = loadScene(path);
  const RayScene scene(mesh);
  SamplerParams p;
  p.rMin = rMin;
  p.rMax = 2.0;
  p.coverage = coverage;
  p.seed = 7;
  p.rejectionBudget = 5000;
  const double rc = 0.1;
  BuildStats stats;
  const auto tb = Clock::now();
  // --cache FILE: the roadmap is read from FILE when it holds this scene's, else built and
  // written there (repeated runs then skip the 15 s build).
  Roadmap map;
  bool cached = false;
  if (!mapPath.empty()) {  // --map: as it is, or not at all
    try {
      map = readRoadmap(mapPath, mesh.hash());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vtp_bench_planning: %s: %s\n", mapPath.c_str(), e.what());
      return 2;
    }
    if (map.cameraRadius < rc) {
      std::fprintf(stderr, "vtp_bench_planning: %s was built for camera radius %g, below 0.1\n",
                   mapPath.c_str(), map.cameraRadius);
      return 2;
    }
    cached = true;
  } else if (!cachePath.empty() && std::filesystem::exists(cachePath)) {
    try {
      map = readRoadmap(cachePath, mesh.hash());
      cached = map.params.rMin == p.rMin && map.params.coverage == p.coverage;
    } catch (const std::exception& e) {
      std::printf("cache %s not used: %s\n", cachePath.c_str(), e.what());
    }
  }
  if (!cached) {
    map = buildRoadmap(scene, mesh, p, rc, 16, threads, nullptr, &stats);
    if (!cachePath.empty()) writeRoadmap(cachePath, map);
  }
  const auto tp = Clock::now();
  const Planner planner(map, scene);
  std::printf(
      "roadmap: %zu spheres, %zu portals, %zu edges, %u components; built in %.1f s, "
      "planner index %.1f ms\n",
      map.spheres.size(), map.portals.size(), map.edges.size(), map.componentCount, stats.totalS,
      ms(tp, Clock::now()));
  (void)tb;
  std::printf(
      "parameters%s: r_min %.3g, r_max %.3g, coverage %.3g, seed %llu, rejection budget %d, "
      "K %d, rc_b %.3g, query rc 0.1, %d threads\n",
      cached ? " (of the cached roadmap)" : "", map.params.rMin, map.params.rMax,
      map.params.coverage, static_cast<unsigned long long>(map.params.seed),
      map.params.rejectionBudget, map.visibilityRays, map.cameraRadius, threads);

  // Per strategy, 20 obstacles: search (obstacle tests + cones), search + smoothing.
  const int seeded = queries;  // the queries made; --pick runs some of them
  std::vector<Query> base = makeQueries(map, scene, queries, 20, rc);
  std::vector<std::size_t> seedOf(base.size());  // a query's index among the seeded ones
  for (std::size_t i = 0; i < seedOf.size(); ++i)
    seedOf[i] = i;
  if (!pick.empty()) {  // the queries keep their seeds: query 227 is the same with or without
    std::vector<Query> picked;
    seedOf.clear();
    for (const char* c = pick.c_str(); *c != '\0';) {
      char* end = nullptr;
      const long i = std::strtol(c, &end, 10);
      if (end == c || i < 0 || i >= static_cast<long>(base.size())) {
        std::fprintf(stderr, "vtp_bench_planning: --pick %s: not query indices below %d\n",
                     pick.c_str(), queries);
        return 2;
      }
      picked.push_back(base[static_cast<std::size_t>(i)]);
      seedOf.push_back(static_cast<std::size_t>(i));
      c = *end == ',' ? end + 1 : end;
    }
    base = picked;
    queries = static_cast<int>(base.size());
  }
  std::printf("\n%d queries, 20 obstacles, alpha 2; %s clock, fastest of %d\n", queries,
              gCpuClock ? "thread CPU" : "wall", gRepeat);
  std::printf("%-10s %8s %8s %8s %8s | %10s %10s | %6s %9s %9s %8s\n", "strategy", "p50 ms",
              "p99 ms", "max ms", "mean ms", "+smooth50", "+smooth99", "ok", "expanded", "tested",
              "settled");
  for (Strategy s : kAllStrategies) {
    if (!only.empty() && only != "strategies") break;
    std::vector<double> search, total;
    int ok = 0;
    double expanded = 0, tested = 0, settled = 0;
    for (Query q : base) {
      q.strategy = s;
      q.staticRefineAfter = refineAfter;
      PlanResult r;
      const double searchMs = fastestMs([&] { r = planner.plan(q); });
      search.push_back(searchMs);
      expanded += static_cast<double>(r.expanded);
      tested += static_cast<double>(r.edgesTested);
      settled += static_cast<double>(r.staticSettled);
      if (r.status != PlanResult::Status::Ok) continue;
      ++ok;
      const SmoothingContext context = smoothingContext(planner, q);
      total.push_back(searchMs + fastestMs([&] { (void)smoothPath(r.coarse, context); }));
    }
    double mean = 0;
    for (double v : search)
      mean += v;
    mean /= static_cast<double>(search.size());
    std::printf("%-10s %8.3f %8.3f %8.3f %8.3f | %10.3f %10.3f | %6d %9.0f %9.0f %8.0f\n",
                std::string(name(s)).c_str(), percentile(search, 0.5), percentile(search, 0.99),
                percentile(search, 1.0), mean, percentile(total, 0.5), percentile(total, 0.99), ok,
                expanded / queries, tested / queries, settled / queries);
  }

  // The heuristics (hull, 20 obstacles): same costs, different numbers of expansions; the
  // visibility heuristic with its refinement after refineAfter expansions (--refine-after)
  // and without it.
  std::printf(
      "\nhull, 20 obstacles, by heuristic (refinement after %llu expansions)\n%-13s %8s %8s %8s "
      "%9s %8s %12s\n",
      static_cast<unsigned long long>(refineAfter), "heuristic", "p50 ms", "p99 ms", "mean ms",
      "expanded", "settled", "cost differs");
  struct Row {
    const char* label;
    Heuristic heuristic;
    std::uint64_t refineAfter;
  };
  const Row rows[] = {{"visibility", Heuristic::Visibility, refineAfter},
                      {"unrefined", Heuristic::Visibility, kNeverRefine},
                      {"euclidean", Heuristic::Euclidean, kNeverRefine},
                      {"zero", Heuristic::Zero, kNeverRefine}};
  std::vector<double> firstCost;
  for (const Row& row : rows) {
    if (!only.empty() && only != "heuristics" && !(only == "visibility" && &row == rows)) break;
    std::vector<double> t, costOf;
    std::vector<PlanResult> results;
    double mean = 0, expanded = 0, settled = 0;
    int differs = 0;
    for (std::size_t i = 0; i < base.size(); ++i) {
      Query q = base[i];
      q.strategy = Strategy::Hull;
      q.heuristic = row.heuristic;
      q.staticRefineAfter = row.refineAfter;
      PlanResult r;
      t.push_back(fastestMs([&] { r = planner.plan(q); }));
      mean += t.back();
      expanded += static_cast<double>(r.expanded);
      settled += static_cast<double>(r.staticSettled);
      const double cost = r.status == PlanResult::Status::Ok ? r.coarse.cost : -1.0;
      costOf.push_back(cost);
      if (&row == rows)
        firstCost.push_back(cost);
      else if (std::abs(cost - firstCost[i]) > 1e-9 * std::max(1.0, std::abs(cost)))
        ++differs;
      r.coarse = {};
      r.frusta.clear();
      results.push_back(std::move(r));
    }
    std::printf("%-13s %8.3f %8.3f %8.3f %9.0f %8.0f %12d\n", row.label, percentile(t, 0.5),
                percentile(t, 0.99), mean / queries, expanded / queries, settled / queries,
                differs);
    std::vector<double> ex;
    for (const PlanResult& r : results)
      ex.push_back(static_cast<double>(r.expanded));
    std::printf("  expanded: p25 %.0f, p50 %.0f, p75 %.0f, p90 %.0f, p99 %.0f\n",
                percentile(ex, 0.25), percentile(ex, 0.5), percentile(ex, 0.75),
                percentile(ex, 0.9), percentile(ex, 0.99));
    if (worst > 0) {  // --worst N: the N slowest queries of this row
      std::vector<std::size_t> idx(t.size());
      for (std::size_t i = 0; i < idx.size(); ++i)
        idx[i] = i;
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return t[a] > t[b]; });
      for (std::size_t k = 0; k < std::min<std::size_t>(worst, idx.size()); ++k) {
        const std::size_t i = idx[k];
        std::printf(
            "  query %4zu  %7.3f ms  %6llu expanded  %6llu settled  cost %8.3f  |start - goal| "
            "%6.2f\n",
            seedOf[i], t[i], static_cast<unsigned long long>(results[i].expanded),
            static_cast<unsigned long long>(results[i].staticSettled), costOf[i],
            distance(base[i].start, base[i].goal));
      }
    }
  }

  // Growth with the number of obstacles (hull).
  std::printf("\nhull, search only, by obstacle count\n%-10s %8s %8s %8s\n", "obstacles", "p50 ms",
              "p99 ms", "mean ms");
  for (int n : {0, 1, 10, 20, 100}) {
    if (!only.empty() && only != "obstacles") break;
    // The same seeded queries (--pick: the picked ones) with n obstacles.
    const std::vector<Query> all = makeQueries(map, scene, seeded, n, rc);
    std::vector<Query> qs;
    for (const std::size_t i : seedOf)
      qs.push_back(all[i]);
    std::vector<double> t;
    double mean = 0;
    for (const Query& q : qs) {
      t.push_back(fastestMs([&] { (void)planner.plan(q); }));
      mean += t.back();
    }
    std::printf("%-10d %8.3f %8.3f %8.3f\n", n, percentile(t, 0.5), percentile(t, 0.99),
                mean / queries);
  }
  return 0;
}
