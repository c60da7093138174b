#include "vtp/scene/motion_validator.h"

#include "vtp/scene/ray_scene.h"

namespace vtp {

MotionValidator::MotionValidator(const RayScene& scene, const Aabb& domain, double cameraRadius)
    : scene_(&scene),
      domain_(domain),
      rc_(cameraRadius),
      cap_(cameraRadius > 0.0 ? 2.0 * cameraRadius : 1e-3 * length(domain.size())) {}

bool MotionValidator::segmentValid(const Vec3& a, const Vec3& b) const {
  if (!isFinite(a) || !isFinite(b) || !domain_.contains(a) || !domain_.contains(b)) return false;
  return keeps(segmentClearance(a, b));
}

double MotionValidator::segmentClearance(const Vec3& a, const Vec3& b) const {
  // Up to the cap beyond rc, so that "exactly rc" is told from "capped at rc".
  return scene_->segmentDistance(a, b, cap_);
}

}  // namespace vtp
