#include "bench_table_command.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "error_text.h"
#include "exit_codes.h"
#include "scene_source.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/support/input_error.h"
#include "vtp/visibility/segment_sampler.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp::cli {
namespace {

struct Errors {
  double mean = 0, p99 = 0, p999 = 0, max = 0;
  std::size_t above10 = 0, above25 = 0;  // errors above 0.1 and 0.25
};

Errors summarise(std::vector<double> e) {
  Errors s;
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  for (const double x : e) {
    s.mean += x / static_cast<double>(e.size());
    s.above10 += x > 0.1 ? 1 : 0;
    s.above25 += x > 0.25 ? 1 : 0;
  }
  const auto at = [&](double q) {
    return e[std::min(e.size() - 1, static_cast<std::size_t>(std::ceil(q * e.size())) - 1)];
  };
  s.p99 = at(0.99);
  s.p999 = at(0.999);
  s.max = e.back();
  return s;
}

nlohmann::ordered_json toJson(const Errors& s) {
  return {{"mean", s.mean}, {"p99", s.p99},           {"p999", s.p999},
          {"max", s.max},   {"above_0.1", s.above10}, {"above_0.25", s.above25}};
}

}  // namespace

int runBenchTable(const BenchTableOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.pairs < 1 || o.brute < 16) throw InputError("--pairs must be >= 1 and --brute >= 16");
    SceneSource source = resolveScene(o.scene);
    const RayScene scene(source.mesh);
    const Roadmap map = readRoadmap(o.mapPath, source.mesh.hash());
    const auto n = static_cast<std::uint32_t>(map.spheres.size());
    if (map.visibility.size() != n || n < 2)
      throw InputError("roadmap " + o.mapPath + " has no visibility table of 2 or more spheres");
    const std::uint64_t possible = static_cast<std::uint64_t>(n) * (n - 1) / 2;
    const std::uint32_t count =
        static_cast<std::uint32_t>(std::min<std::uint64_t>(o.pairs, possible));

    // Distinct seeded pairs i < j.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    SplitMix64 pick(o.seed * 0x9e3779b97f4a7c15ULL + 11);
    while (pairs.size() < count) {
      auto i = static_cast<std::uint32_t>(pick.next() % n);
      auto j = static_cast<std::uint32_t>(pick.next() % n);
      if (i == j) continue;
      if (i > j) std::swap(i, j);
      if (seen.insert({i, j}).second) pairs.push_back({i, j});
    }

    VisibilityParams vp;
    vp.rays = map.visibilityRays;
    vp.earlyStopRays = map.earlyStopRays;
    vp.seed = map.params.seed;
    vp.stratified = false;  // the reference: the pair rule with independent rays
    VisibilityParams stratifiedRule = vp;
    stratifiedRule.stratified = true;
    std::vector<double> brute(count), table(count), pairRule(count), stratifiedPairs(count);
    const int threads = o.threads > 0 ? o.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::uint32_t>(0, count, 8),
          [&](const tbb::blocked_range<std::uint32_t>& r) {
            std::vector<Vec3> a(o.brute), b(o.brute);
            std::vector<std::uint8_t> blocked(o.brute);
            for (std::uint32_t k = r.begin(); k != r.end(); ++k) {
              const auto [i, j] = pairs[k];
              const Ball& bi = map.spheres[i];
              const Ball& bj = map.spheres[j];
              SegmentSampler rng(pairSeed(o.seed ^ 0xb2e7e5eedULL, i, j));
              for (std::uint32_t q = 0; q < o.brute; ++q) {
                a[q] = rng.inBall(bi);
                b[q] = rng.inBall(bj);
              }
              scene.occluded(a, b, blocked);
              std::uint32_t free = 0;
              for (const std::uint8_t x : blocked)
                free += x ? 0 : 1;
              brute[k] = static_cast<double>(free) / o.brute;
              table[k] = map.visibility.get(i, j);
              pairRule[k] = VisibilityTable::dequantise(VisibilityTable::quantise(
                  pairVisibility(scene, bi, bj, pairSeed(vp.seed, i, j), vp)));
              stratifiedPairs[k] = VisibilityTable::dequantise(VisibilityTable::quantise(
                  pairVisibility(scene, bi, bj, pairSeed(vp.seed, i, j), stratifiedRule)));
            }
          });
    });
    std::vector<double> eTable(count), ePair(count), eStratified(count);
    std::size_t differ = 0;
    for (std::uint32_t k = 0; k < count; ++k) {
      eTable[k] = std::abs(table[k] - brute[k]);
      ePair[k] = std::abs(pairRule[k] - brute[k]);
      eStratified[k] = std::abs(stratifiedPairs[k] - brute[k]);
      differ += table[k] != pairRule[k] ? 1 : 0;
    }
    const Errors t = summarise(eTable), p = summarise(ePair), ps = summarise(eStratified);
    if (o.json) {
      nlohmann::ordered_json j;
      j["spheres"] = n;
      j["pairs"] = count;
      j["brute_rays"] = o.brute;
      j["differ"] = differ;
      j["table"] = toJson(t);
      j["pair_rule"] = toJson(p);
      j["pair_rule_stratified"] = toJson(ps);
      out << j.dump() << '\n';
    } else {
      const auto line = [&](const char* name, const Errors& e) {
        out << name << ": mean " << e.mean << ", p99 " << e.p99 << ", p99.9 " << e.p999 << ", max "
            << e.max << ", above 0.1: " << e.above10 << ", above 0.25: " << e.above25 << '\n';
      };
      out << n << " spheres, " << count << " random pairs, brute force " << o.brute
          << " uniform rays each; " << differ << " pairs differ between the two\n";
      out << "absolute error against brute force\n";
      line("  table (blocks)", t);
      line("  pair rule alone", p);
      line("  pair rule alone, stratified rays", ps);
    }
    return kExitOk;
  } catch (const RoadmapFileError& e) {
    err << "vtp bench-table: " << e.what() << " [" << roadmapFileErrorName(e.kind()) << "]\n";
    return kExitError;
  } catch (const std::exception& e) {
    err << "vtp bench-table: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
