#pragma once
// Ball{center, radius}: a solid sphere. Obstacles, roadmap spheres and bounding spheres.
// Robustness: naive floating point; boundary points count as inside.

#include "vtp/geometry/vec3.h"

namespace vtp {

struct Ball {
  Vec3 center;
  double radius = 0.0;
};

inline bool contains(const Ball& b, const Vec3& p) {
  return distanceSquared(b.center, p) <= b.radius * b.radius;
}

// True when the two closed balls share a point (touching counts).
inline bool intersects(const Ball& a, const Ball& b) {
  const double r = a.radius + b.radius;
  return distanceSquared(a.center, b.center) <= r * r;
}

inline Ball inflated(const Ball& b, double by) {
  return {b.center, b.radius + by};
}

}  // namespace vtp
