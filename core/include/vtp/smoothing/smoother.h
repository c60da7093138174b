#pragma once
// Path post-processing (SPEC 4, thesis ch. 5): occlusion maps per portal, regular
// smoothing within the disks, the skip rule, the adapted smoothing with the recursive
// subDivide and frozen inserted points, the thesis's cases 1 to 3.
// Thread-safety: smoothPath is a pure function of its arguments (the scene is read-only).

#include <cstdint>
#include <vector>

#include "vtp/geometry/shadow_frustum.h"
#include "vtp/planning/path.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {

struct SmoothingParams {
  int texels = 32;             // occlusion map resolution (texels per side)
  double threshold = 1e-3;     // stop when the largest move is below this (metres)
  int maxIterations = 50;
  int subdivideDepth = 4;      // recursion cap of subDivide
};

struct SmoothingContext {
  const Roadmap* roadmap = nullptr;
  const RayScene* scene = nullptr;
  Vec3 focus;
  std::vector<Ball> obstacles;          // inflated by the camera radius
  std::vector<ShadowFrustum> frusta;    // of the (uninflated) obstacles from the focus
  double cameraRadius = 0.1;
};

// Add-only records for the `smoothing` stage (iterations and subDivide calls).
struct SmoothingRecord {
  struct Step {
    int iteration = 0;
    int node = 0;                // index into the path being smoothed
    enum class Kind { Move, Skip, SubDivide } kind = Kind::Move;
    Vec3 before, after;
    int depth = 0;               // subDivide recursion depth
  };
  std::vector<Step> steps;
  std::vector<std::vector<Vec3>> iterations;  // the path after each iteration
};

struct SmoothedPath {
  std::vector<Vec3> points;   // the final polyline, start to goal
  int iterations = 0;
  double ms = 0.0;
};

SmoothedPath smoothPath(const CoarsePath& coarse, const SmoothingContext& context,
                        const SmoothingParams& params = {}, SmoothingRecord* record = nullptr);

}  // namespace vtp
