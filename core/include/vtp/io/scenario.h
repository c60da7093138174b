#pragma once
// Scenario files (datasets/README.md, "Scenario files"): a scene, a roadmap (a file or build
// parameters), the query (focus, start, goal, camera radius, alpha, strategy), moving
// obstacles and a view. JSON text; errors name the field:
// `scenario "maze.json": field "obstacles[1].radius": expected a non-negative number`.
// Relative paths are resolved against the scenario file's folder. Plain values and free
// functions: no shared state, safe on any thread.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/vec3.h"
#include "vtp/io/predicate_json.h"  // InputError
#include "vtp/planning/path.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/visibility/visibility_builder.h"

namespace vtp {

// Exactly one of generator (a procedural scene) or file.
struct ScenarioScene {
  std::string generator;     // "maze", ...; empty when file is set
  std::uint64_t seed = 1;    // generator seed
  std::string file;          // as written in the scenario
  std::string resolvedFile;  // file resolved against the scenario's folder
  LoadOptions load;          // "scale", "up"
};

// Roadmap build parameters as written (they map onto SamplerParams and the visibility
// table's K). An r_min or r_max left out follows the scene's size, as in `vtp build`
// (vtp/io/build_recipe.h); coverage, seed and K default to SamplerParams's.
struct ScenarioBuild {
  std::optional<double> rMin;
  std::optional<double> rMax;
  double coverage = 0.9;
  std::uint64_t seed = 1;
  int visibilityRays = kDefaultVisibilityRays;
};

// Exactly one of file or build.
struct ScenarioRoadmap {
  std::string file;  // as written; empty when build is set
  std::string resolvedFile;
  std::optional<ScenarioBuild> build;
};

using Keyframe = ObstacleKeyframe;  // t in seconds, the centre then (planning/path.h)

// A moving obstacle ball: keyframes (piecewise linear, held before the first and after the
// last) when present, else center + velocity * t.
struct ScenarioObstacle {
  Vec3 center;
  double radius = 0.0;
  Vec3 velocity;
  std::vector<Keyframe> keyframes;  // strictly increasing t
  Vec3 centerAt(double t) const;
};

struct ScenarioView {
  Vec3 position;
  Vec3 focalPoint;
  Vec3 up{0, 1, 0};
};

// A named camera (the GUI's View > Camera > Bookmarks), saved with the scenario: "bookmarks":
// [{"name": "doorway", "position": [...], "focal_point": [...], "up": [...]}]. Names are
// unique, 1 to 80 characters; at most kMaxBookmarks.
struct ScenarioBookmark {
  std::string name;
  ScenarioView view;
};
inline constexpr std::size_t kMaxBookmarks = 100;

// One claim of a scenario ("expect"): a field of `vtp plan --json`'s output, named by its
// dotted path ("status", "metrics.visibility", "roadmap.spheres"), equal to a value or
// within a bound: "status": "ok", "metrics.edges_blocked": {"at_least": 1}.
struct ScenarioClaim {
  enum class Kind { Equals, AtLeast, AtMost };
  std::string field;
  Kind kind = Kind::Equals;
  std::string text;     // Equals a string
  double number = 0.0;  // Equals a number, or the bound
  bool isText = false;
  bool isBool = false;  // Equals true/false (in number: 1 or 0)
};

struct Scenario {
  std::string description;            // what the scenario shows, in a sentence or two
  std::vector<ScenarioClaim> expect;  // what it exists to show (vtp plan --check)
  ScenarioScene scene;
  ScenarioRoadmap roadmap;
  std::optional<Aabb> domain;  // sampling domain; default: the scene bounds
  double cameraRadius = 0.1;
  Vec3 focus;
  Vec3 start;
  Vec3 goal;
  double alpha = 1.0;
  Strategy strategy = Strategy::Hull;
  std::vector<ScenarioObstacle> obstacles;
  std::optional<ScenarioView> view;
  std::vector<ScenarioBookmark> bookmarks;
};

// Throws InputError naming the field. baseDir resolves relative paths ("" = the current
// directory); name labels the messages.
Scenario parseScenario(const std::string& jsonText, const std::string& baseDir = "",
                       const std::string& name = "scenario");
// Reads and parses a file; relative paths resolve against its folder.
Scenario readScenario(const std::string& path);

// JSON text of a scenario; paths as written (scene.file, roadmap.file).
std::string toJson(const Scenario& scenario);
// Writes atomically; relative paths are rewritten relative to the new file's folder.
void writeScenario(const std::string& path, const Scenario& scenario);

// The scenario's static geometry: the generator's mesh or the loaded file.
// Throws SceneError.
TriangleMesh loadScenarioScene(const Scenario& scenario, LoadReport* report = nullptr);

}  // namespace vtp
