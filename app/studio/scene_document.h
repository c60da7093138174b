#pragma once
// SceneDocument: what the roadmap stages of vtp-studio work on — the static geometry, its
// sampling domain, where it came from (procedural scene, mesh file or scenario) and the
// roadmap build settings. No Qt: the headless screenshot mode and the window share it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "vtp/io/scenario.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/scene/triangle_mesh.h"
#include "vtp/scene/up_axis_check.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp::studio {

// Everything buildRoadmap takes besides the scene.
struct BuildSettings {
  SamplerParams sampler;  // sampler.domain is set from the document when building
  double cameraRadius = 0.1;
  int visibilityRays = kDefaultVisibilityRays;  // K; 0 skips the table
  int threads = 0;  // <= 0: all cores (the result does not depend on it)
};

struct SceneDocument {
  std::shared_ptr<const TriangleMesh> mesh;
  std::string name;  // for titles: "maze", "office.dae", "maze-small"
  Aabb domain;       // the sampling domain (scenario's, else the mesh bounds)
  bool domainFromScenario = false;
  std::optional<Scenario> scenario;  // when opened from a scenario file
  std::string scenarioPath;
  std::string meshPath;  // when opened from a mesh file
  LoadOptions load;      // a mesh file's (its up axis and scale; a scenario's are its own)
  // A mesh file opened without an up axis that looks like a floor plan on its side
  // (vtp::sidewaysFloorPlan): the window offers to turn it.
  std::optional<SidewaysPlan> sideways;
  std::string generator;  // when procedural
  std::uint64_t seed = 1;
};

// Loaders; throw SceneError or InputError with a message naming the file.
SceneDocument proceduralDocument(const std::string& generator, std::uint64_t seed = 1);
SceneDocument meshDocument(const std::string& path, const LoadOptions& load = {});
SceneDocument scenarioDocument(const std::string& path);

// The document's build settings by the rule `vtp build` and `vtp plan` follow
// (vtp/io/build_recipe.h): its scenario's parameters and camera radius, the unset ones (or
// all, without a scenario) from the scene's size (r_min 0.25 u, r_max 2 u, camera radius
// 0.1 u); a default r_min may be halved where the free space is narrower. Throws InputError
// when the domain has no free space. lengthUnit, when given, gets the scene's length unit
// as the planner will measure it (Planner::lengthUnit, on the domain with the settings'
// seed): 1 in metres, 1000 in millimetres.
BuildSettings buildSettingsOf(const SceneDocument& doc, double* lengthUnit = nullptr);

// A scenario describing the document and the settings, to save: the loaded scenario's
// query and obstacles are kept; a document without one gets the domain's center as focus,
// start and goal.
Scenario scenarioOf(const SceneDocument& doc, const BuildSettings& settings);

// The query a scene opened without a scenario starts with, moved onto the roadmap once
// there is one: start, goal and focus at the centres of the usable balls nearest to where
// `placeholder` put them (the goal's in the start's component, another ball than the start's
// when the component has one), so that the first plan has free ends (the domain's centre and
// a line through it had put the hospital's focus inside a wall: "focus ... is inside
// geometry"). `placeholder` unchanged when the roadmap has no portal.
Query queryOnRoadmap(const Roadmap& map, const Query& placeholder);

// buildRoadmap on the document's scene (its RayScene is built here). Throws BuildCancelled,
// CapacityError, SceneError.
Roadmap buildDocumentRoadmap(const SceneDocument& doc, const BuildSettings& settings,
                             Progress* progress = nullptr, BuildStats* stats = nullptr);

// The scenario's roadmap: its file (checked against the scene) or a build with its
// parameters. Throws RoadmapFileError and the errors of buildDocumentRoadmap.
Roadmap scenarioRoadmap(const SceneDocument& doc);

}  // namespace vtp::studio
