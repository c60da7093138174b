#pragma once
// MotionValidator: the one answer to "does this motion keep the camera's clearance" (SPEC
// 2.0), shared by the planner (attachments outside every usable ball), the smoother (skips
// and moves), the metrics and the certification of every reported path (after OMPL's
// base/MotionValidator.h).
// A straight segment is valid when both ends lie in the domain (a box is convex) and its exact
// distance to the geometry (RayScene::segmentDistance, segment-to-triangle in double) is at
// least rc and above 0 (with rc = 0 a segment may touch a wall but not cross it).
// Robustness: exact in double; no sampling, no tolerance.
// Thread-safety: every member is const and may run on many threads; the scene must outlive it.

#include "vtp/geometry/vec3.h"
#include "vtp/scene/aabb.h"

namespace vtp {

class RayScene;

class MotionValidator {
 public:
  MotionValidator(const RayScene& scene, const Aabb& domain, double cameraRadius);

  bool segmentValid(const Vec3& a, const Vec3& b) const;
  // Exact distance from the segment to the geometry, at most cap().
  double segmentClearance(const Vec3& a, const Vec3& b) const;
  // The validity rule on a measured clearance: at least rc and above 0.
  bool keeps(double clearance) const { return clearance >= rc_ && clearance > 0.0; }
  // How far clearances are measured: 2 rc (1e-3 of the domain's diagonal when rc is 0).
  double cap() const { return cap_; }

  double cameraRadius() const { return rc_; }
  const Aabb& domain() const { return domain_; }
  const RayScene& scene() const { return *scene_; }

 private:
  const RayScene* scene_;
  Aabb domain_;
  double rc_;
  double cap_;
};

}  // namespace vtp
