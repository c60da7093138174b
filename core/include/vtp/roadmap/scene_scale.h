#pragma once
// Defaults that follow the scene's size (SPEC 2.0): a scene in millimetres, kilometres or
// unnamed units builds as well as one in metres.
// The scene's size is the median clearance m of its free space: the median distance to
// the geometry of uniform domain points outside it (seeded). The unit is the power of ten
// nearest to m / kReferenceClearance (the median clearance of building-scale scenes in
// metres), and the defaults are the metre ones times the unit: r_min 0.25 u, r_max 2 u,
// camera radius 0.1 u. Metre scenes (m within a factor sqrt(10) of the reference) keep the
// metre defaults exactly; a copy scaled by a power of ten gets exactly scaled defaults.
// Thread-safety: measureSceneScale is a pure function (the scene is read-only).

#include <cstdint>

#include "vtp/scene/aabb.h"

namespace vtp {

class RayScene;

// About the median clearance of the shared scenes in metres (0.5 to 3.4 m; docs/roadmap.md).
inline constexpr double kReferenceClearance = 1.2;
inline constexpr double kDefaultRMin = 0.25, kDefaultRMax = 2.0, kDefaultCameraRadius = 0.1;

struct SceneScale {
  double medianClearance = 0.0;  // m (0 when no sample point is free)
  int freeSamples = 0;           // sample points outside geometry
  double unit = 1.0;             // a power of ten
  double rMin() const { return kDefaultRMin * unit; }
  double rMax() const { return kDefaultRMax * unit; }
  double cameraRadius() const { return kDefaultCameraRadius * unit; }
};

// `samples` uniform points of the domain (seeded, stream 3 of the sampler's seed).
SceneScale measureSceneScale(const RayScene& scene, const Aabb& domain, std::uint64_t seed = 1,
                             int samples = 2000);

// The word lengths are printed with in a scene of this unit: "m" for unit 1 (a scene in
// metres), else "units", the scene's own (a scene in millimetres said "12791.5 m").
// perLengthUnitName: "m" or "unit", after a slash ("rad/m", "rad/unit").
const char* lengthUnitName(double unit);
const char* perLengthUnitName(double unit);

// The decimals of a length shown with `digits` in a scene in metres, in a scene of `unit`:
// as many more as the unit lies below 1 (a house scaled by 0.001 read "rc 0.00" and
// "flight 0.01 units"); a unit of 1 or more keeps them.
int lengthDecimals(int digits, double unit);

}  // namespace vtp
