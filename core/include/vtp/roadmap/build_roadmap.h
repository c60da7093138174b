#pragma once
// buildRoadmap: the whole precomputation of SPEC 2 (spheres, portals, graph, components,
// independent coverage, visibility table) with stage timings.

#include <cstdint>
#include <stdexcept>

#include "vtp/roadmap/roadmap.h"
#include "vtp/support/progress.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp {

class RayScene;
struct TriangleMesh;

struct BuildStats {
  double samplingS = 0.0;  // spheres + both coverage estimates
  double portalsS = 0.0;   // portals, graph, components
  double visibilityS = 0.0;
  double totalS = 0.0;
  VisibilityStats table;  // the visibility stage's rays and blocks (all 0 without a table)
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
