#pragma once
// A screenshot manifest: the shots a suite renders in one vtp-studio process
// (`vtp-studio --shots MANIFEST.json --out DIR`), and the bounds its comparison uses.
//   {"shots": [{"name": "ball_in_region_1",
//               "scenario": "../datasets/predicate/ball-in-region-1.json",
//               "stage": "predicate", "step": 0, "size": [800, 600], "case": "id",
//               "compare": "hull:0", "bound": 0.5,
//               "camera": {"position": [x, y, z], "focal_point": [x, y, z], "up": [0, 0, 1]},
//               "description": "what the shot shows"}]}
// Only name and scenario are required; paths are relative to the manifest's folder.
// docs/testing.md, "Screenshot suites", describes the format for users.

#include <optional>
#include <string>
#include <vector>

#include "vtp/io/scenario.h"
#include "vtp/planning/planner.h"

namespace vtp::studio {

struct Shot {
  std::string name;      // the output's file stem: NAME.png and NAME.text.json
  std::string scenario;  // a predicate cases file or a scenario (resolved path)
  std::string caseId;    // predicate stage: the case (empty: the first)
  std::string stage = "predicate";
  int step = 0;
  int width = 800;
  int height = 600;
  // Compare mode (plan stages): plan B's strategy and alpha (each unset: plan A's).
  bool compare = false;
  std::optional<Strategy> compareStrategy;
  std::optional<double> compareAlpha;
  std::optional<ScenarioView> camera;  // roadmap and plan stages: instead of the scenario's
  double bound = 0.5;                  // the comparison's bound, per cent of a window
  std::string description;
};

// "STRATEGY:ALPHA", "STRATEGY" or ":ALPHA" (the omitted part stays unset). Throws
// UsageError naming `what` ("--compare", "field \"compare\"").
void parseCompare(const std::string& text, const std::string& what,
                  std::optional<Strategy>& strategy, std::optional<double>& alpha);

// Throws InputError naming the manifest, the shot and the field.
std::vector<Shot> readShotManifest(const std::string& path);

}  // namespace vtp::studio
