#include "vtp/geometry/disk.h"

#include <cmath>

namespace vtp {

Vec3 closestPointOnRim(const Disk& d, const Vec3& p) {
  // Thesis A.1: project p along the normal onto the plane, scale the radial vector to r.
  const Vec3 rel = p - d.center;
  const Vec3 radial = inPlaneComponent(d.normal, rel);
  const double l2 = lengthSquared(radial);
  // Below 1e-12 of p's distance the direction is rounding noise: p is on the axis.
  if (!(l2 > 1e-24 * lengthSquared(rel))) return d.center + anyPerpendicular(d.normal) * d.radius;
  return d.center + radial * (d.radius / std::sqrt(l2));
}

Vec3 closestPoint(const Disk& d, const Vec3& p) {
  const Vec3 radial = inPlaneComponent(d.normal, p - d.center);
  const Vec3 onPlane = d.center + radial;
  const double l2 = lengthSquared(radial);
  if (l2 <= d.radius * d.radius) return onPlane;
  return d.center + radial * (d.radius / std::sqrt(l2));
}

bool intersects(const Disk& d, const Ball& b) {
  // Thesis A.2: the ball's cut with the plane, then two coplanar circles.
  const double h = planeOffset(d, b.center);
  const double cutSquared = b.radius * b.radius - h * h;
  if (cutSquared < 0.0) return false;
  const Vec3 cutCenter = b.center - d.normal * h;
  const double reach = std::sqrt(cutSquared) + d.radius;
  return distanceSquared(cutCenter, d.center) <= reach * reach;
}

Vec3 support(const Disk& d, const Vec3& dir) {
  const Vec3 inPlane = inPlaneComponent(d.normal, dir);
  const double l = length(inPlane);
  if (!(l > 1e-12 * length(dir))) return d.center;  // along the normal: every point is extreme
  return d.center + inPlane * (d.radius / l);
}

}  // namespace vtp
