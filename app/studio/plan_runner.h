#pragma once
// PlanRunner: one query from the planner to the camera (plan with records, smooth, follow,
// measure), as the GUI's worker and the headless screenshot mode run it. No Qt.
// Thread-safety: runPlan is a pure function of its arguments (planner is read-only).

#include <cstdint>
#include <memory>
#include <vector>

#include "vtp/io/scenario.h"
#include "vtp/io/scenario_query.h"
#include "vtp/planning/planner.h"
#include "vtp/widgets/plan_view.h"

namespace vtp::studio {

// Samples of the path every 0.05 units (5 cm in a metre scene; `unit`: the scene's length
// unit, Planner::lengthUnit), at most maxSamples: SPEC 6's visibility test and clearances
// (capped at 10 units), for the plot panel.
PathProfile pathProfile(const RayScene& scene, const std::vector<Vec3>& path, const Query& q,
                        double unit = 1.0, int maxSamples = 600);

// Plans q (records on), smooths (every occlusion map kept for display), samples the camera
// and measures coarse and smoothed paths. obstacles: q.obstacles with velocities (may be
// empty: then q.obstacles at rest).
std::shared_ptr<PlanRecords> runPlan(const Planner& planner, const Query& q,
                                     std::vector<Obstacle> obstacles, std::uint64_t generation = 0);

}  // namespace vtp::studio
