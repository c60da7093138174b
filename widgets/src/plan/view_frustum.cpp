// The camera stage's view frustum (view_frustum.h).
#include "view_frustum.h"

#include <cmath>
#include <numbers>

namespace vtp {

std::optional<ViewFrustum> viewFrustum(const Vec3& eye, const Vec3& at, double depth,
                                       double viewAngleDegrees, double aspect) {
  const Vec3 dir = at - eye;
  const double d = length(dir);
  if (!(d > 0.0) || !(depth > 0.0) || !(aspect > 0.0) || !std::isfinite(depth)) return {};
  const Vec3 forward = dir / d;
  Vec3 right = cross(forward, Vec3{0.0, 1.0, 0.0});
  const double r = length(right);
  if (!(r > 1e-9)) return {};  // straight up or down: the up vector gives no frame
  right = right / r;
  const Vec3 up = cross(right, forward);
  const double halfHeight = depth * std::tan(0.5 * viewAngleDegrees * std::numbers::pi / 180.0);
  const double halfWidth = halfHeight * aspect;
  const Vec3 centre = eye + forward * depth;
  ViewFrustum f;
  f.eye = eye;
  f.corners = {
      centre - right * halfWidth - up * halfHeight, centre + right * halfWidth - up * halfHeight,
      centre + right * halfWidth + up * halfHeight, centre - right * halfWidth + up * halfHeight};
  return f;
}

}  // namespace vtp
