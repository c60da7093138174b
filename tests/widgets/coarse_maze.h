#pragma once
// The widgets tests' quick roadmap: the procedural maze (seed 1) with spheres of at least
// 0.5 m to coverage 0.5 and 4 neighbours per sphere, built in well under a second (the
// overlay and view tests of roadmap_view_test and view_overlay_test).

#include <memory>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"

namespace vtp::testing_support {

struct CoarseMaze {
  TriangleMesh mesh = makeProceduralScene("maze", 1);
  std::shared_ptr<Roadmap> map;
  CoarseMaze() {
    const RayScene scene(mesh);
    SamplerParams params;
    params.rMin = 0.5;
    params.coverage = 0.5;
    map = std::make_shared<Roadmap>(buildRoadmap(scene, mesh, params, 0.1, 4, 2));
  }
};

}  // namespace vtp::testing_support
