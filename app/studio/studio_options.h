#pragma once
// Command line of vtp-studio:
//   vtp-studio [FILE] [--scenario FILE] [--case ID] [--stage STAGE] [--step N]
//              [--compare STRATEGY:ALPHA] [--screenshot OUT.png] [--size WxH]
//   vtp-studio --shots MANIFEST.json --out DIR
// STAGE is `predicate` (FILE is a predicate cases file) or one of the roadmap stages
// (without --stage: `predicate` for a cases file or with --case, else `scene`)
// `scene`, `spheres`, `portals`, `graph`, `visibility` (FILE is a scenario: its roadmap
// file, or a deterministic build with its parameters), or one of the plan stages `search`,
// `obstacles`, `cones`, `smoothing`, `camera` (the scenario's query planned on it). With
// --screenshot it renders headless exactly what the view shows, then exits. --compare
// (plan stages, headless) renders compare mode: the query planned again with another
// strategy and/or alpha ("sphere:0", "segment", ":0.5"; the omitted part is the
// scenario's), A left, B right, above the metrics table.

#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtp/geometry/predicate_case.h"

namespace vtp::studio {

struct StudioOptions {
  std::string scenario;  // a predicate cases file (stage predicate) or a scenario file
  std::string caseId;    // empty: the first case
  std::string stage = "predicate";
  int step = 0;            // the stage's step (thesis step for predicate; 0 = none)
  bool stepGiven = false;  // --step was given (a plan stage then opens at it)
  std::string screenshot;  // headless mode when set
  // --explain OUT.txt (or - for standard output): the Explain panel's text of the stage and
  // step, written headless (no X server needed); with --screenshot as well, of that shot.
  std::string explain;
  int width = 800;
  int height = 600;
  bool help = false;
  // --compare: plan B's strategy and alpha (each unset: plan A's).
  bool compare = false;
  std::optional<Strategy> compareStrategy;
  std::optional<double> compareAlpha;
  // --steps FROM:TO[:BY] with --screenshot OUT.png: an image sequence OUT_0000.png, ...
  // (one per step, numbered by step), e.g. for slides or a video.
  std::optional<int> stepsFrom, stepsTo;
  int stepsBy = 1;
  // With --screenshot OUT.ogv and --steps: one video of the steps instead, at --fps frames
  // per second (0: the stage's own rate, 30 for the camera stage, else 10).
  int fps = 0;
  // --shots MANIFEST --out DIR: a screenshot suite (headless.h).
  std::string shots;
  std::string outDir;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UsageError with a message on unknown options or bad values.
StudioOptions parseOptions(const std::vector<std::string>& args);
std::string usage();

// The case `id` of the file (the first one when id is empty). Throws InputError (bad
// file) or UsageError (no such case, or a segment-frustum file for the connection lab).
PredicateCase loadCase(const std::string& path, const std::string& id);

// Whether an output path is a video (".ogv").
bool isVideoPath(const std::string& path);

// Whether the stage is one of the roadmap stages (not `predicate`).
bool isRoadmapStage(const std::string& stage);

// Whether the stage is one of the plan stages (search, obstacles, cones, smoothing, camera).
bool isPlanStage(const std::string& stage);

}  // namespace vtp::studio
