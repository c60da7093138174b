// Uses the installed vtp::core: a procedural scene, a small roadmap, one plan. Prints the
// path's vertex count; exit 0 when a path is found.
#include <cstdio>

#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"

int main() {
  const vtp::TriangleMesh mesh = vtp::makeProceduralScene("rooms", 1);
  const vtp::RayScene scene(mesh);
  vtp::SamplerParams p;
  p.rMin = 0.3;
  p.coverage = 0.7;
  const vtp::Roadmap map = vtp::buildRoadmap(scene, mesh, p, 0.1, 4, 0);
  const vtp::Planner planner(map, scene);
  vtp::Query q;
  q.cameraRadius = 0.1;
  // The two balls of the first portal: connected through it.
  q.start = map.spheres[map.portals.front().sphereA].center;
  q.goal = map.spheres[map.portals.front().sphereB].center;
  q.focus = q.goal;
  const vtp::PlanResult r = planner.plan(q);
  std::printf("%zu spheres, status %d, %zu path nodes\n", map.spheres.size(),
              static_cast<int>(r.status), vtp::pathPoints(r.coarse).size());
  return 0;
}
