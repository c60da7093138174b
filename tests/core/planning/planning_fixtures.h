#pragma once
// Shared worlds (scene + coarse roadmap + planner) and seeded query generators for the
// planning tests. Worlds are built once per process and cached.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vtp/planning/planner.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/triangle_mesh.h"
#include "vtp/support/splitmix.h"

namespace vtp::testing_support {

// The project's seeded generator with the integers the tests draw.
class Rng : public SplitMix64 {
 public:
  using SplitMix64::SplitMix64;
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % (hi - lo + 1)); }
};

struct World {
  std::string name;
  TriangleMesh mesh;
  std::unique_ptr<RayScene> scene;
  Roadmap map;
  std::unique_ptr<Planner> planner;
  double rc = 0.1;
};

// Procedural scene NAME (seed 1) or a file of ../shared/datasets/scenes (nullptr when the
// file is absent). Coarse roadmap: r_min 0.2, r_max 2, coverage 0.7, K = 8, rc 0.1.
const World* world(const std::string& name, bool file = false, int threads = 2);
SamplerParams coarseParams();
// A procedural scene (seed 1) with other roadmap parameters (cached by name and parameters).
const World* worldWith(const std::string& name, const SamplerParams& params, double rc,
                       int visibilityRays);

// A free point: not inside geometry, at least `margin` from it, inside a roadmap sphere.
Vec3 freePoint(const World& w, Rng& rng, double margin);

// Random obstacles in free space that keep `keepClear` (inflated by rc) away from the points.
std::vector<Ball> randomObstacles(const World& w, Rng& rng, int count, double rMin, double rMax,
                                  const std::vector<Vec3>& keepClear);

// Component of the first portal (in portal order) with a sphere containing p (-1: none).
long componentOf(const World& w, const Vec3& p);
// Smallest distance from the polyline to the static geometry, sampled every `step`.
double staticClearance(const RayScene& scene, const std::vector<Vec3>& path, double step);

}  // namespace vtp::testing_support
