#pragma once
// Replaying a SmoothingRecord (SPEC 7 stage `smoothing`): the path after N recorded steps,
// as the GUI's smoothing stage draws it and the tests check it. Exact: moves, skips and
// accepted subDivides are applied to the previous iteration's recorded path.

#include <vector>

#include "vtp/geometry/vec3.h"
#include "vtp/smoothing/smoother.h"

namespace vtp {

// The path after `steps` smoothing-record steps (clamped; 0 = the coarse path).
std::vector<Vec3> smoothingPathAt(const SmoothingRecord& rec, int steps);

// The adapted smoothing whose subDivide calls include rec.steps[k]; nullptr for other steps.
const SmoothingRecord::SubDivision* subdivisionOfStep(const SmoothingRecord& rec, int k);

}  // namespace vtp
