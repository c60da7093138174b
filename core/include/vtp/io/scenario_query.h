#pragma once
// The planner query and the moving obstacles a scenario describes, as the CLI (`vtp plan`)
// and the GUI both plan them. Pure functions.

#include <vector>

#include "vtp/io/scenario.h"
#include "vtp/planning/path.h"
#include "vtp/planning/planner.h"

namespace vtp {

// Focus, start, goal, strategy, alpha and camera radius of the scenario, its obstacles at
// time 0 (not inflated; the planner adds the camera radius), the default heuristic.
Query scenarioQuery(const Scenario& s);

// The scenario's obstacles with their velocities or keyframes (ball: at time 0).
std::vector<Obstacle> scenarioObstacles(const Scenario& s);

}  // namespace vtp
