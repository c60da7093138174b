#pragma once
// A shadow frustum's cut of a disk's plane, clipped to the disk (thesis Fig. 5.1): what an
// occlusion map's texels are classified against, drawn by the GUI's smoothing stage.
// Robustness: naive floating point; the conic's ends are found by bisection.

#include <vector>

#include "vtp/geometry/disk.h"
#include "vtp/geometry/shadow_frustum.h"
#include "vtp/geometry/vec3.h"

namespace vtp {

// Polylines of 3D points in the disk's plane: the conic where the cone's surface meets the
// plane beyond the touching circle's plane (sampled along the cone's generators, `samples`
// per turn), and the chord of the touching circle's disk where that plane cuts the disk's
// plane. Empty when the frustum misses the disk or the plane holds the apex.
std::vector<std::vector<Vec3>> frustumCut(const ShadowFrustum& s, const Disk& d, int samples = 720);

}  // namespace vtp
