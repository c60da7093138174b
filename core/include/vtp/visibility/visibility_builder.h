#pragma once
// Computing the visibility table of SPEC 2.4 with Embree occlusion rays on every core,
// a block of 16 x 16 sphere pairs at a time (docs/visibility.md has the estimator, the bounds
// and the measurements).
//
// Each pair (i, j), i < j, draws its own sequence of segments from pairSeed(seed, i, j); ray
// r of a pair is always the same segment, whichever rule asks for it, so the table is
// identical for every thread count.
//
// Block rule (blockRays = M, default 256): the spheres are ordered in clusters of 16
// (clusterOrder). For the block of two clusters, one ray per pair is cast; when the block
// has at least M rays and all agree (all blocked or all free), every pair of the block is
// set to 0 or 1. Otherwise each 8 x 8 quadrant gets 4 rays per pair (its first ray reused)
// and is settled the same way when it has at least M rays that agree. Bound: the m >= M rays
// of a block are independent, each free with the probability p_ij of its pair, so a block
// whose mean true visibility is mu is settled at 0 with probability at most
// prod (1 - p_ij)^r <= exp(-m mu): mu >= 0.02 -> 0.6 %, mu >= 0.05 -> 3e-6 at m = 256; the
// expected error of a settled block's mean is at most max mu exp(-m mu) = 1 / (e m) = 0.0014
// (symmetrically at 1). A pair that is never blocked (p = 1) is never set to 0. A quadrant
// that is not settled is split in four 4 x 4 quarters, settled the same way on the same rays
// when their m = 64 >= subBlockRays rays agree: bound exp(-64 mu) (mu >= 0.05 -> 4 %), mean
// error at most 1 / (64 e) = 0.0057, still a quarter of the pair rule's (below: at most
// max p (1 - p)^16 = 0.022 for a pair stopped early).
//
// Pair rule, for the pairs of unsettled quadrants and of diagonal blocks (k0 = earlyStopRays):
// after the pair's first k0 rays, a pair whose rays all agree stops at 0 or 1; otherwise all
// K rays are cast and V = free / K. Bound: a pair with true visibility p >= eps is stopped
// at 0 with probability (1 - p)^k0 <= (1 - eps)^k0 (k0 = 16: eps = 0.17 -> 5.1 %, 0.25 ->
// 1.0 %, 0.35 -> 0.1 %), within the K = 32 estimate's own noise (it misses p = 0.5 by 0.17 or
// more with probability 5.5 %). The values of these pairs are those of the per-pair rule
// alone, ray for ray (pairVisibility). V[i][i] = 1 without rays.
//
// Parallelism: tbb::task_arena with `threads` threads over the cluster rows; the rays of a
// block (or quadrant) are traced together through RayScene's batch occluded().

#include <cstdint>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/support/progress.h"
#include "vtp/visibility/visibility_table.h"

namespace vtp {

class RayScene;

// K of SPEC 2.4 by default: rays per sphere pair (the CLI, scenarios and the GUI use it).
inline constexpr int kDefaultVisibilityRays = 32;
// The memory a table may take by default (index and mixed blocks), 4 GiB.
inline constexpr std::uint64_t kDefaultTableBytes = 4ull << 30;

struct VisibilityParams {
  int rays = kDefaultVisibilityRays;  // K
  int earlyStopRays = 16;             // k0; 0 or >= rays: never stop early
  int blockRays = 256;                // M; 0: no block rule (every pair by the pair rule)
  int subBlockRays = 64;              // M' of the 4 x 4 quarters; 0: quarters not settled
  std::uint64_t seed = 1;
  std::uint64_t maxBytes = kDefaultTableBytes;
};

struct VisibilityStats {
  std::uint64_t pairs = 0;
  std::uint64_t rays = 0;
  std::uint64_t stoppedEarly = 0;   // pairs settled by the pair rule's first k0 rays
  std::uint64_t blocks = 0;         // blocks of two different clusters
  std::uint64_t blocksSettled = 0;  // of them, settled by their first ray per pair
  std::uint64_t quadrants = 0;      // quadrants of the unsettled blocks
  std::uint64_t quadrantsSettled = 0;
  std::uint64_t subBlocksSettled = 0;  // 4 x 4 quarters settled on the quadrant's rays
  std::uint64_t pairsByBlocks = 0;     // pairs set by a settled block, quadrant or quarter
  std::uint64_t codedBlocks = 0;       // blocks stored coded (VisibilityTable)
  std::uint64_t denseBlocks = 0;       // blocks stored a byte per pair
  std::uint64_t tableBytes = 0;
  double seconds = 0.0;
  double raysPerS = 0.0;

  // Adds the counters of `o` (rays through denseBlocks); pairs, tableBytes, seconds and
  // raysPerS, which describe a whole table, stay.
  VisibilityStats& operator+=(const VisibilityStats& o) {
    rays += o.rays;
    stoppedEarly += o.stoppedEarly;
    blocks += o.blocks;
    blocksSettled += o.blocksSettled;
    quadrants += o.quadrants;
    quadrantsSettled += o.quadrantsSettled;
    subBlocksSettled += o.subBlocksSettled;
    pairsByBlocks += o.pairsByBlocks;
    codedBlocks += o.codedBlocks;
    denseBlocks += o.denseBlocks;
    return *this;
  }
};

// threads <= 0: all cores. Throws CapacityError (the table would exceed params.maxBytes,
// stated in bytes) and BuildCancelled (progress->cancel set).
VisibilityTable computeVisibility(const RayScene& scene, const std::vector<Ball>& spheres,
                                  const VisibilityParams& params, int threads,
                                  Progress* progress = nullptr, VisibilityStats* stats = nullptr);

// The pair rule's estimate of one pair exactly as the table computes it for pairs that no
// block settles, unquantised (for tests).
double pairVisibility(const RayScene& scene, const Ball& a, const Ball& b, std::uint64_t pairSeed,
                      const VisibilityParams& params, int* raysCast = nullptr);

}  // namespace vtp
