#pragma once
// Disk{center, unit normal, radius}: a filled circle in 3D, e.g. a portal.
// Robustness: naive floating point. A zero radius is a point; the normal must be unit length.

#include "vtp/geometry/ball.h"
#include "vtp/geometry/vec3.h"

namespace vtp {

struct Disk {
  Vec3 center;
  Vec3 normal{0.0, 0.0, 1.0};
  double radius = 0.0;
};

// Signed distance of p from the disk's plane, positive on the normal's side.
inline double planeOffset(const Disk& d, const Vec3& p) {
  return dot(d.normal, p - d.center);
}

// The component of v in the plane with unit normal n. Projected twice, so that the result
// has no normal component beyond rounding even when v is almost parallel to n.
inline Vec3 inPlaneComponent(const Vec3& n, const Vec3& v) {
  const Vec3 once = v - n * dot(v, n);
  return once - n * dot(once, n);
}

// Projection of p onto the disk's plane.
inline Vec3 projectToPlane(const Disk& d, const Vec3& p) {
  return p - d.normal * planeOffset(d, p);
}

// The rim point closest to p (thesis A.1). When p projects onto the center every rim
// point is equally close; a fixed one (along anyPerpendicular(normal)) is returned.
Vec3 closestPointOnRim(const Disk& d, const Vec3& p);

// The point of the filled disk closest to p.
Vec3 closestPoint(const Disk& d, const Vec3& p);

inline double distance(const Disk& d, const Vec3& p) {
  return distance(closestPoint(d, p), p);
}

// Disk against ball (thesis A.2): the ball's cut with the disk's plane is a circle of
// radius sqrt(r² - h²); the two coplanar circles meet when their centers are no farther
// apart than the sum of the radii. Exact up to rounding; touching counts.
bool intersects(const Disk& d, const Ball& b);

// Extreme point of the disk in direction dir (support map). For dir along the normal the
// center is returned.
Vec3 support(const Disk& d, const Vec3& dir);

}  // namespace vtp
