#pragma once
// SCENE_OR_SCENARIO of `vtp build` and `vtp bench-rays`: a mesh file (vtp::loadScene), a
// procedural scene `NAME` or `gen:NAME[:SEED]` (vtp::makeProceduralScene, seed 1 by
// default), or a scenario JSON file (`.json`, vtp::readScenario): its scene, domain,
// roadmap build parameters and camera radius.

#include <optional>
#include <string>
#include <vector>

#include "vtp/io/scenario.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/triangle_mesh.h"

namespace vtp::cli {

struct SceneSource {
  TriangleMesh mesh;
  std::optional<Aabb> domain;  // from a scenario file; default: the mesh bounds
  std::string description;     // e.g. `procedural "maze" seed 1`, `file "x.dae"`
  // From a scenario file: its roadmap build parameters and camera radius.
  std::optional<ScenarioBuild> build;
  std::optional<double> cameraRadius;
  std::vector<std::string> files;  // the input files read (scenario, mesh): never outputs
  // A mesh file that stands on its side, as far as its extents tell (upAxisNote); empty
  // otherwise.
  std::string note;
};

// A note when a mesh looks like a floor plan standing on its side (vtp::sidewaysFloorPlan):
// the scenario option that turns it, with the mesh's absolute path. Empty for a plausible
// scene (a tower, a single wall, a floor plan lying flat).
std::string upAxisNote(const Aabb& bounds, const std::string& file);

// Throws InputError or SceneError with a message naming the argument.
SceneSource resolveScene(const std::string& arg);

}  // namespace vtp::cli
