#pragma once
// Cone{vertex, unit axis, half-angle}: a single (not double) infinite solid cone,
// {x : axis·(x - vertex) >= |x - vertex| cos(halfAngle)}, with halfAngle in (0, pi/2).
// Line against cone follows thesis A.4 with the nappe of the squared equation removed.
// Robustness: naive floating point; tangent lines may report an empty or a one-point interval.

#include <optional>

#include "vtp/geometry/vec3.h"

namespace vtp {

struct Cone {
  Vec3 vertex;
  Vec3 axis{0.0, 0.0, 1.0};
  double cosHalfAngle = 0.5;
};

inline bool contains(const Cone& c, const Vec3& p) {
  const Vec3 q = p - c.vertex;
  const double along = dot(c.axis, q);
  return along >= 0.0 && along * along >= lengthSquared(q) * c.cosHalfAngle * c.cosHalfAngle;
}

// Parameter interval {t : origin + t * dir in cone}. The single cone is convex, so the set
// is one interval; its ends may be infinite. nullopt when the line misses the cone.
struct ConeInterval {
  double t0 = 0.0;
  double t1 = 0.0;
};
std::optional<ConeInterval> lineConeInterval(const Cone& c, const Vec3& origin, const Vec3& dir);

}  // namespace vtp
