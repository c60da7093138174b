#pragma once
// `vtp plan SCENARIO`: plan, smooth and follow a scenario's query (issue 4, section 5).

#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct PlanOptions {
  std::string scenario;
  std::optional<std::string> strategy;   // overrides the scenario's
  std::optional<double> alpha;           // overrides the scenario's
  std::string heuristic = "visibility";  // A* heuristic: visibility, euclidean or dijkstra
  bool json = false;
  std::string trajectoryPath;      // CSV of the camera frames
  std::optional<double> playTime;  // --time T: play the moving obstacles for T s
  std::optional<double> duration;  // transition time (s)
  std::string cachePath;           // roadmap cache (load when it matches, else write)
  int threads = 0;                 // roadmap build threads (0: all cores)
  bool check = false;              // check the scenario's claims ("expect"): exit 0 or 1
};

int runPlan(const PlanOptions& o, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
