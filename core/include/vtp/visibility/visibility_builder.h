#pragma once
// Computing the visibility table of SPEC 2.4 with Embree occlusion rays on every core, a
// block of 16 x 16 sphere pairs at a time: a block, then its quadrants and quarters, settled
// when their rays agree, and the per-pair rule (early stop after k0 rays, else K) for the
// rest. Each pair draws its own segments from pairSeed(seed, i, j), so the table is the same
// for every thread count. The estimator, its error bounds and the measurements are in
// docs/visibility.md. Parallelism: the cluster rows on `threads` threads, the rays of a block
// traced together through RayScene's batch occluded().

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
  // Ray order: the pair's rays spread over both balls (StratifiedSegments), or independent
  // (SegmentSampler, the table before stratification; bench-table's reference).
  bool stratified = true;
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
