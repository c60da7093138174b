#pragma once
// buildRoadmap: the whole precomputation of SPEC 2 (spheres, portals, graph, components,
// independent coverage, visibility table) with stage timings.

#include <cstdint>
#include <stdexcept>

#include "vtp/roadmap/roadmap.h"
#include "vtp/support/progress.h"

namespace vtp {

class RayScene;
struct TriangleMesh;

struct BuildStats {
  double samplingS = 0.0;  // spheres + both coverage estimates
  double portalsS = 0.0;   // portals, graph, components
  double visibilityS = 0.0;
  double totalS = 0.0;
  std::uint64_t rays = 0;               // occlusion rays cast for the visibility table
  double raysPerS = 0.0;                // rays / visibilityS
  std::uint64_t pairsStoppedEarly = 0;  // by the pair rule's first k0 rays
  std::uint64_t tableBytes = 0;         // the table in memory (index and mixed blocks)
  std::uint64_t blocks = 0;             // blocks of 16 x 16 pairs of two clusters
  std::uint64_t blocksSettled = 0;      // settled by one ray per pair
  std::uint64_t quadrantsSettled = 0;   // 8 x 8 quadrants settled by 4 rays per pair
  std::uint64_t pairsByBlocks = 0;      // pairs set by a settled block or quadrant
  std::uint64_t subBlocksSettled = 0;   // 4 x 4 quarters settled on the quadrant's rays
  std::uint64_t codedBlocks = 0;        // blocks stored coded (VisibilityTable)
  std::uint64_t denseBlocks = 0;        // blocks stored a byte per pair
};

// The parameters give no usable roadmap (no usable ball at all); the message names the
// parameter to change.
class EmptyRoadmapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The sampler stopped below the coverage target (SamplerParams::requireCoverage); the
// message names the parameters to change.
class CoverageShortError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// threads <= 0: all cores. visibilityRays = K of SPEC 2.4 (0 skips the table).
// Throws CapacityError when the sampler produced more spheres than the table's memory limit
// (kDefaultTableBytes) allows, EmptyRoadmapError when it produced none, CoverageShortError (see
// above), BuildCancelled when progress->cancel is set.
Roadmap buildRoadmap(const RayScene& scene, const TriangleMesh& mesh, const SamplerParams& params,
                     double cameraRadius, int visibilityRays, int threads,
                     Progress* progress = nullptr, BuildStats* stats = nullptr);

}  // namespace vtp
