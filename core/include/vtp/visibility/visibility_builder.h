#pragma once
// Computing the visibility table of SPEC 2.4 with Embree occlusion rays on every core.
//
// Early stopping (per pair): after the first k0 = earlyStopRays rays, a pair whose rays
// all agree (all blocked or all free) stops with V = 0 or 1; otherwise all K rays are
// cast and V = free / K. Bound: a pair with true visibility p >= eps is stopped at 0 with
// probability (1 - p)^k0 <= (1 - eps)^k0 (symmetrically at 1 when p <= 1 - eps). With the
// default k0 = 16: eps = 0.17 -> 5.1 %, eps = 0.25 -> 1.0 %, eps = 0.35 -> 0.1 %. For
// comparison the K = 32 estimate itself misses p = 0.5 by 0.17 or more with probability
// 5.5 %, so the rule adds no error beyond K's own noise at that level. Pairs that are not
// stopped are binomial(K, p) / K, standard deviation sqrt(p (1 - p) / K); the 8-bit
// storage adds at most 1/510. V[i][i] = 1 without rays (a ball is convex and clear).
//
// Parallelism: tbb::task_arena with `threads` threads over rows of the table; pairs are
// traced in blocks through RayScene's batch occluded() (packets/streams). Each pair seeds
// its own generator (pairSeed), so the table is identical for every thread count.

#include <cstdint>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/support/progress.h"
#include "vtp/visibility/visibility_table.h"

namespace vtp {

class RayScene;

// K of SPEC 2.4 by default: rays per sphere pair (the CLI, scenarios and the GUI use it).
inline constexpr int kDefaultVisibilityRays = 32;

struct VisibilityParams {
  int rays = kDefaultVisibilityRays;  // K
  int earlyStopRays = 16;             // k0; 0 or >= rays: never stop early
  std::uint64_t seed = 1;
};

struct VisibilityStats {
  std::uint64_t pairs = 0;
  std::uint64_t rays = 0;
  std::uint64_t stoppedEarly = 0;
  double seconds = 0.0;
  double raysPerS = 0.0;
};

// threads <= 0: all cores. Throws CapacityError (more than kMaxSpheres spheres) and
// BuildCancelled (progress->cancel set).
VisibilityTable computeVisibility(const RayScene& scene, const std::vector<Ball>& spheres,
                                  const VisibilityParams& params, int threads,
                                  Progress* progress = nullptr, VisibilityStats* stats = nullptr);

// The estimate of one pair exactly as the table computes it, unquantised (for tests).
double pairVisibility(const RayScene& scene, const Ball& a, const Ball& b, std::uint64_t pairSeed,
                      const VisibilityParams& params, int* raysCast = nullptr);

}  // namespace vtp
