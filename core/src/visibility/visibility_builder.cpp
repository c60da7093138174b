#include "vtp/visibility/visibility_builder.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <span>
#include <string>
#if defined(__SSE__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "../support/parallel.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/visibility/cluster_order.h"
#include "vtp/visibility/segment_sampler.h"

namespace vtp {
namespace {

constexpr std::uint32_t kS = VisibilityTable::kCluster;
constexpr std::uint32_t kHalf = kS / 2;
constexpr std::uint32_t kQuarter = kS / 4;

// One sphere pair of a block: its spheres (i < j), its generator's state and its rays so far.
struct Pair {
  std::uint32_t i = 0, j = 0;
  std::uint64_t rng = 0;
  int cast = 0, free = 0;
};

struct Rules {
  int k0 = 0;    // the pair rule's first phase
  int rays = 0;  // K
  bool early = false;
  int blockRays = 0;     // M; 0: no block rule
  int subBlockRays = 0;  // M' of the 4 x 4 quarters; 0: none
  int quadrantRaysPerPair = 0;
  bool stratified = true;
};

Rules rulesOf(const VisibilityParams& p) {
  Rules r;
  r.rays = p.rays;
  r.early = p.earlyStopRays > 0 && p.earlyStopRays < p.rays;
  r.k0 = r.early ? p.earlyStopRays : p.rays;
  r.blockRays = r.early ? std::max(0, p.blockRays) : 0;
  r.subBlockRays = r.blockRays > 0 ? std::max(0, p.subBlockRays) : 0;
  r.quadrantRaysPerPair = std::min(4, r.k0);
  r.stratified = p.stratified;
  return r;
}

// Traces the pairs of one block of the table, rule by rule (see the header).
class BlockTracer {
 public:
  BlockTracer(const RayScene& scene, const std::vector<Ball>& spheres, const Rules& rules)
      : scene_(scene), spheres_(spheres), rules_(rules) {}

  // The top level's verdict on block (a, b): its first ray per pair all blocked (0), all
  // free (1), or neither, or too few rays to settle (kMixed).
  static constexpr std::uint8_t kMixed = 2;
  std::uint8_t verdict(const VisibilityTable& t, std::uint64_t seed, std::uint32_t a,
                       std::uint32_t b, VisibilityStats& c) {
    const std::span<const std::uint16_t> all = start(t, seed, a, b);
    if (rules_.blockRays <= 0) return kMixed;
    castTo(all, 1, c);
    if (a == b || static_cast<std::int64_t>(all.size()) < rules_.blockRays) return kMixed;
    return agreement(all);
  }

  // After verdict() on the same block, when it did not settle the block: fills
  // cells[ra * kS + cb] for its pairs (only ra < cb when a == b) by the rules below the top
  // level. With a block rule, verdict() has cast every pair's first ray.
  void block(std::uint8_t* cells, VisibilityStats& c) {
    const std::span<const std::uint16_t> all(index_.data(), count_);
    if (rules_.blockRays <= 0) {
      pairRule(all, cells, c);
      return;
    }
    // Quadrants, 4 rays per pair, then their 4 x 4 quarters on the same rays.
    for (std::uint32_t qr = 0; qr < kS; qr += kHalf)
      for (std::uint32_t qc = 0; qc < kS; qc += kHalf) {
        std::array<std::uint16_t, kHalf * kHalf> qi;
        const std::uint32_t qn = select(all, qr, qc, kHalf, qi.data());
        if (qn == 0) continue;
        const std::span<const std::uint16_t> q(qi.data(), qn);
        ++c.quadrants;
        castTo(q, rules_.quadrantRaysPerPair, c);
        if (settled(q, rules_.quadrantRaysPerPair, rules_.blockRays, cells, c)) {
          ++c.quadrantsSettled;
          continue;
        }
        for (std::uint32_t sr = qr; sr < qr + kHalf; sr += kQuarter)
          for (std::uint32_t sc = qc; sc < qc + kHalf; sc += kQuarter) {
            std::array<std::uint16_t, kQuarter * kQuarter> si;
            const std::uint32_t sn = select(q, sr, sc, kQuarter, si.data());
            if (sn == 0) continue;
            const std::span<const std::uint16_t> sub(si.data(), sn);
            if (rules_.subBlockRays > 0 &&
                settled(sub, rules_.quadrantRaysPerPair, rules_.subBlockRays, cells, c)) {
              ++c.subBlocksSettled;
              continue;
            }
            pairRule(sub, cells, c);
          }
      }
  }

 private:
  // Sets up the pairs of block (a, b); returns their cells.
  std::span<const std::uint16_t> start(const VisibilityTable& t, std::uint64_t seed,
                                       std::uint32_t a, std::uint32_t b) {
    const std::vector<std::uint32_t>& order = t.order();
    const std::uint32_t n = t.size();
    const std::uint32_t rowsUsed = std::min(kS, n - a * kS), colsUsed = std::min(kS, n - b * kS);
    std::uint32_t count = 0;
    for (std::uint32_t ra = 0; ra < rowsUsed; ++ra)
      for (std::uint32_t cb = 0; cb < colsUsed; ++cb) {
        if (a == b && cb <= ra) continue;
        const std::uint32_t si = order[a * kS + ra], sj = order[b * kS + cb];
        Pair& p = pairs_[ra * kS + cb];
        p.i = std::min(si, sj);
        p.j = std::max(si, sj);
        p.rng = pairSeed(seed, p.i, p.j);
        p.cast = p.free = 0;
        index_[count++] = static_cast<std::uint16_t>(ra * kS + cb);
      }
    count_ = count;
    return {index_.data(), count};
  }

  // Casts rays until each pair of `which` has `target` of them, in one batch.
  void castTo(std::span<const std::uint16_t> which, int target, VisibilityStats& c) {
    std::size_t n = 0;
    for (const std::uint16_t k : which)
      n += static_cast<std::size_t>(std::max(0, target - pairs_[k].cast));
    if (n == 0) return;
    if (pa_.size() < n) {
      pa_.resize(n);
      pb_.resize(n);
      blocked_.resize(n);
    }
    n = 0;
    for (const std::uint16_t k : which) {
      Pair& p = pairs_[k];
      if (rules_.stratified) {
        const StratifiedSegments rays(p.rng);
        for (int r = p.cast; r < target; ++r, ++n)
          rays.segment(static_cast<std::uint32_t>(r), spheres_[p.i], spheres_[p.j], pa_[n], pb_[n]);
        continue;
      }
      SegmentSampler rng(p.rng);
      for (int r = p.cast; r < target; ++r, ++n)
        rng.segment(spheres_[p.i], spheres_[p.j], pa_[n], pb_[n]);
      p.rng = rng.state();
    }
    scene_.occluded(std::span<const Vec3>(pa_.data(), n), std::span<const Vec3>(pb_.data(), n),
                    std::span<std::uint8_t>(blocked_.data(), n));
    c.rays += n;
    n = 0;
    for (const std::uint16_t k : which) {
      Pair& p = pairs_[k];
      for (; p.cast < target; ++p.cast, ++n)
        p.free += blocked_[n] ? 0 : 1;
    }
  }

  // The cells of `which` in the square of `size` cells from (row, column) into out.
  static std::uint32_t select(std::span<const std::uint16_t> which, std::uint32_t row,
                              std::uint32_t column, std::uint32_t size, std::uint16_t* out) {
    std::uint32_t n = 0;
    for (const std::uint16_t k : which)
      if (k / kS >= row && k / kS < row + size && k % kS >= column && k % kS < column + size)
        out[n++] = k;
    return n;
  }

  // Whether the rays cast so far for the pairs of `which` agree: all blocked (0), all free
  // (1), or not (kMixed). (Both at once only for pairs without rays, which no caller has.)
  std::uint8_t agreement(std::span<const std::uint16_t> which) const {
    bool allBlocked = true, allFree = true;
    for (const std::uint16_t k : which) {
      allBlocked = allBlocked && pairs_[k].free == 0;
      allFree = allFree && pairs_[k].free == pairs_[k].cast;
    }
    return allBlocked ? 0 : allFree ? 1 : kMixed;
  }

  // The block rule: at least `minRays` rays, all blocked or all free.
  bool settled(std::span<const std::uint16_t> which, int raysPerPair, int minRays,
               std::uint8_t* cells, VisibilityStats& c) {
    if (minRays <= 0 || static_cast<std::int64_t>(which.size()) * raysPerPair < minRays)
      return false;
    const std::uint8_t v = agreement(which);
    if (v == kMixed) return false;
    for (const std::uint16_t k : which)
      cells[k] = v == 1 ? 255 : 0;
    c.pairsByBlocks += which.size();
    return true;
  }

  void pairRule(std::span<const std::uint16_t> which, std::uint8_t* cells, VisibilityStats& c) {
    castTo(which, rules_.k0, c);
    std::array<std::uint16_t, kS * kS> rest;
    std::uint32_t restCount = 0;
    for (const std::uint16_t k : which) {
      const Pair& p = pairs_[k];
      if (rules_.early && (p.free == 0 || p.free == p.cast)) {
        cells[k] = p.free == 0 ? 0 : 255;
        ++c.stoppedEarly;
      } else {
        rest[restCount++] = k;
      }
    }
    const std::span<const std::uint16_t> r(rest.data(), restCount);
    castTo(r, rules_.rays, c);
    for (const std::uint16_t k : r)
      cells[k] = VisibilityTable::quantise(static_cast<double>(pairs_[k].free) / rules_.rays);
  }

  const RayScene& scene_;
  const std::vector<Ball>& spheres_;
  const Rules& rules_;
  std::array<Pair, kS * kS> pairs_;
  std::array<std::uint16_t, kS * kS> index_;
  std::uint32_t count_ = 0;
  std::vector<Vec3> pa_, pb_;
  std::vector<std::uint8_t> blocked_;
};

std::string mib(std::uint64_t bytes) {
  if (bytes < (1u << 20)) return std::to_string(bytes) + " bytes";
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB (" + std::to_string(bytes) +
         " bytes)";
}

}  // namespace

double pairVisibility(const RayScene& scene, const Ball& a, const Ball& b, std::uint64_t seed,
                      const VisibilityParams& params, int* raysCast) {
  const Rules rules = rulesOf(params);
  std::vector<Vec3> pa(static_cast<std::size_t>(params.rays)), pb(pa.size());
  std::vector<std::uint8_t> blocked(pa.size());
  if (rules.stratified) {
    const StratifiedSegments rays(seed);
    for (int r = 0; r < params.rays; ++r)
      rays.segment(static_cast<std::uint32_t>(r), a, b, pa[r], pb[r]);
  } else {
    SegmentSampler rng(seed);
    for (int r = 0; r < params.rays; ++r)
      rng.segment(a, b, pa[r], pb[r]);
  }
  const int k0 = rules.k0;
  scene.occluded(std::span<const Vec3>(pa.data(), k0), std::span<const Vec3>(pb.data(), k0),
                 std::span<std::uint8_t>(blocked.data(), k0));
  int freeCount = 0;
  for (int r = 0; r < k0; ++r)
    freeCount += blocked[r] ? 0 : 1;
  if (raysCast) *raysCast = k0;
  if (!rules.early) return static_cast<double>(freeCount) / params.rays;
  if (freeCount == 0) return 0.0;
  if (freeCount == k0) return 1.0;
  const int kRest = params.rays - k0;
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
  if (params.rays <= 0) throw std::invalid_argument("visibility rays must be positive");
  if (spheres.size() > 0xffffffffu ||
      VisibilityTable::bytesAtLeast(spheres.size()) > params.maxBytes) {
    throw CapacityError("the visibility table of " + std::to_string(spheres.size()) +
                        " spheres needs at least " +
                        mib(VisibilityTable::bytesAtLeast(spheres.size())) +
                        " (its block index), more than the limit of " + mib(params.maxBytes) +
                        ": raise r_min or lower the coverage target");
  }
  VisibilityTable table(clusterOrder(spheres, VisibilityTable::kCluster));
  const std::uint32_t n = table.size();
  const std::uint32_t clusters = table.clusterCount();
  const Rules rules = rulesOf(params);

  const std::uint64_t totalPairs = n < 2 ? 0 : static_cast<std::uint64_t>(n) * (n - 1) / 2;
  std::atomic<std::uint64_t> pairsDone{0}, storedBytes{0};
  std::atomic<bool> cancelled{false}, overBudget{false};
  std::mutex countsMutex;
  VisibilityStats total;  // the counters, summed over the cluster rows
  const std::uint64_t reportEvery = std::max<std::uint64_t>(1, totalPairs / 200);
  std::atomic<std::uint64_t> nextReport{reportEvery};
  const std::uint64_t indexBytes = VisibilityTable::bytesAtLeast(n);

  const detail::ParallelRunner runner(threads);
  const auto forRows = [&](auto&& body) {
    runner.forChunks(clusters, 1, [&](std::size_t begin, std::size_t end) {
#if defined(__SSE__)
      // Embree: flush-to-zero and denormals-are-zero in every tracing thread.
      _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
      _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
      BlockTracer tracer(scene, spheres, rules);
      for (auto a = static_cast<std::uint32_t>(begin); a != end; ++a)
        body(a, tracer);
    });
  };
  const auto pairsOf = [&](std::uint32_t a, std::uint32_t b) -> std::uint64_t {
    const std::uint64_t rowsUsed = std::min(kS, n - a * kS), colsUsed = std::min(kS, n - b * kS);
    return a == b ? rowsUsed * (rowsUsed - 1) / 2 : rowsUsed * colsUsed;
  };
  const auto report = [&](std::uint64_t done) {
    if (progress == nullptr) return;
    std::uint64_t expected = nextReport.load();
    if (progress->report && done >= expected &&
        nextReport.compare_exchange_strong(expected, done + reportEvery)) {
      std::lock_guard<std::mutex> lock(countsMutex);
      progress->report(static_cast<double>(done) / static_cast<double>(totalPairs), "visibility");
      if (progress->note) {
        const std::uint64_t blocks = std::uint64_t{clusters} * (clusters - 1) / 2;
        char text[160];
        std::snprintf(
            text, sizeof text, "%llu of %llu blocks settled by one ray a pair, %.1f M rays",
            static_cast<unsigned long long>(total.blocksSettled),
            static_cast<unsigned long long>(blocks), static_cast<double>(total.rays) / 1e6);
        progress->note(text);
      }
    }
  };
  const auto addCounts = [&](const VisibilityStats& c) {
    std::lock_guard<std::mutex> lock(countsMutex);
    total += c;
  };

  // Each block: the top level's verdict, then the levels below when it does not settle it.
  forRows([&](std::uint32_t a, BlockTracer& tracer) {
    VisibilityStats c;
    std::uint64_t rowPairs = 0;
    std::uint8_t cells[VisibilityTable::kBlockCells];
    for (std::uint32_t b = a; b < clusters; ++b) {
      if (progress != nullptr && progress->cancelled()) cancelled = true;
      if (cancelled.load(std::memory_order_relaxed)) return;
      rowPairs += pairsOf(a, b);
      if (a != b) ++c.blocks;
      const std::uint8_t v = tracer.verdict(table, params.seed, a, b, c);
      if (v != BlockTracer::kMixed) {
        table.setUniform(a, b, v == 0 ? 0 : 255);
        ++c.blocksSettled;
        c.pairsByBlocks += pairsOf(a, b);
        continue;
      }
      std::fill(std::begin(cells), std::end(cells), std::uint8_t{0});
      tracer.block(cells, c);
      const std::size_t before = table.rowStore(a).size();
      table.setBlock(a, b, cells);
      const std::uint32_t e = table.entries()[table.blockIndex(a, b)];
      if (!(e & VisibilityTable::kUniform)) {
        ++((e & VisibilityTable::kCoded) ? c.codedBlocks : c.denseBlocks);
        if (indexBytes + (storedBytes += table.rowStore(a).size() - before) > params.maxBytes) {
          overBudget = true;
          cancelled = true;
        }
      }
    }
    addCounts(c);
    report(pairsDone += rowPairs);
  });

  if (overBudget) {
    throw CapacityError("the visibility table of " + std::to_string(n) +
                        " spheres outgrew the limit of " + mib(params.maxBytes) +
                        " (with its stored blocks): raise r_min or lower the coverage target");
  }
  if (cancelled) throw BuildCancelled();
  table.shrinkToFit();
  if (progress != nullptr && progress->report) progress->report(1.0, "visibility");

  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (stats != nullptr) {
    *stats = total;
    stats->pairs = totalPairs;
    stats->tableBytes = table.bytes();
    stats->seconds = seconds;
    stats->raysPerS = seconds > 0.0 ? static_cast<double>(total.rays) / seconds : 0.0;
  }
  return table;
}

}  // namespace vtp
