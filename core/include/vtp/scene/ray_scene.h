#pragma once
// RayScene: the static geometry in Embree for occlusion rays, closest-point queries and
// the inside test (SPEC 1). Owns its device and scene (RAII); the error callback is set
// first and Embree errors become SceneError. Thread-safety: every const member may be
// called from many threads at once; the scene is committed in the constructor and never
// changes afterwards. Robustness: Embree's single-precision ray tests in robust mode
// (RTC_SCENE_FLAG_ROBUST); distances and the inside test's face sides in double.
//
// Floating-point mode: Embree wants flush-to-zero and denormals-are-zero on tracing
// threads. Every tracing call sets both for its duration and restores the caller's mode
// (a FlushToZeroScope). A worker that traces in a loop may hold one FlushToZeroScope for
// the whole loop; the per-call scopes then find the mode set and only read the register.

#include <cstdint>
#include <memory>
#include <span>

#include "vtp/geometry/vec3.h"
#include "vtp/scene/triangle_mesh.h"

namespace vtp {

// Sets flush-to-zero and denormals-are-zero (MXCSR) on this thread while alive, restores the
// previous mode on destruction. Not copyable; use it on one thread.
class FlushToZeroScope {
 public:
  FlushToZeroScope();
  ~FlushToZeroScope();
  FlushToZeroScope(const FlushToZeroScope&) = delete;
  FlushToZeroScope& operator=(const FlushToZeroScope&) = delete;

 private:
  unsigned saved_ = 0;
  bool changed_ = false;
};

class RayScene {
 public:
  explicit RayScene(const TriangleMesh& mesh);  // throws SceneError on Embree errors
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;

  // Whether the open segment (a, b) hits a triangle. The open segment leaves out a gap of
  // kSegmentEpsilon x max(1, |b - a|, largest |coordinate| of a and b, relative to the float
  // origin below) at each end (1 um per metre of scale, above float resolution), so an
  // endpoint on a surface does not block itself. A segment shorter than two gaps is never occluded.
  // (Coordinates are taken relative to the scene's float origin: the centre of its bounds when the
  // scene lies farther from the origin than its own size, else the origin; so a scene far out, in
  // UTM coordinates, is resolved as finely as one around the origin.)
  bool occluded(const Vec3& a, const Vec3& b) const;
  // Batch form (8-wide Embree packets, rtcOccluded8, on the calling thread);
  // blocked[i] = 1 when segment (a[i], b[i]) is occluded, else 0. Same answers as the
  // single form. Throws std::invalid_argument when the spans differ in size.
  void occluded(std::span<const Vec3> a, std::span<const Vec3> b,
                std::span<std::uint8_t> blocked) const;

  // Distance from p to the nearest triangle, at most maxDistance (returned when none nearer).
  // Embree point query with a closest-point-on-triangle callback that shrinks the radius;
  // the search ball is widened by a few float ulps of the coordinates, so that the BVH's
  // float rounding never hides a nearer triangle (the distance itself is in double).
  double distanceToGeometry(const Vec3& p, double maxDistance) const;
  // Smallest distance from the closed segment ab to a triangle, at most maxDistance
  // (returned when none is nearer): exact in double (segmentTriangleDistance) for every
  // triangle the BVH finds near the segment, not a sampling. The certified clearance of
  // a path (motion_validator.h) and the metrics' clearance_static use it.
  double segmentDistance(const Vec3& a, const Vec3& b, double maxDistance) const;

  // SPEC 1: inside when the majority of 5 fixed-direction rays first hits a back face (the
  // triangle's normal, right-hand rule on its corner order, points along the ray). A mesh
  // found to be inconsistently oriented is treated as two-sided: inside() is always false.
  bool inside(const Vec3& p) const;

  // Orientation check made at construction: among the edges shared by two or more
  // triangles (corners welded by exact position), the fraction whose triangles do not
  // traverse it equally often in both directions. Above kTwoSidedFraction the mesh is
  // treated as two-sided.
  bool twoSided() const;
  double inconsistentEdgeFraction() const;
  std::size_t sharedEdgeCount() const;

  std::size_t triangleCount() const;

  static constexpr double kSegmentEpsilon = 1e-6;
  static constexpr double kTwoSidedFraction = 0.02;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp
