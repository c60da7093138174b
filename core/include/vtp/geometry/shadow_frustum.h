#pragma once
// ShadowFrustum: the visibility shadow an obstacle ball casts from the focus (thesis 4.1,
// SPEC 3 "Visibility cones"). Apex f, axis a = (c - f)/d, half-angle asin(r/d), keeping
// only points beyond the touching circle's plane: a·(x - f) >= (d² - r²)/d.
// Robustness: naive floating point.

#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/cone.h"
#include "vtp/geometry/disk.h"
#include "vtp/geometry/segment.h"

namespace vtp {

struct ShadowFrustum {
  Cone cone;
  double nearOffset = 0.0;  // a·(x - f) of the touching circle's plane
  Ball occluder;            // the ball that casts it
};

// The frustum of ball b seen from focus f; nullopt when the ball contains f (a target's
// own bounding ball is no occluder) or has zero radius.
std::optional<ShadowFrustum> makeShadowFrustum(const Vec3& focus, const Ball& b);

bool contains(const ShadowFrustum& s, const Vec3& p);

// A cheap conservative culling test against many balls, prepared once per frustum:
// mayReach(b) is false only when ball b cannot meet the frustum (b lies wholly before the
// near plane, or outside the cone). No square root or division per ball: the points within
// r of a cone of half angle C < 90 degrees lie in the same cone with its apex moved back
// along the axis by r / sin C, so b meets the cone only if its center lies in that one.
class FrustumReach {
 public:
  explicit FrustumReach(const ShadowFrustum& s)
      : vertex_(s.cone.vertex), axis_(s.cone.axis), nearOffset_(s.nearOffset) {
    const double c = s.cone.cosHalfAngle < -1.0  ? -1.0
                     : s.cone.cosHalfAngle > 1.0 ? 1.0
                                                 : s.cone.cosHalfAngle;
    const double sinC = std::sqrt(1.0 - c * c);
    wide_ = !(c > 0.0) || !(sinC > 0.0);
    cos2_ = c * c;
    invSin_ = wide_ ? 0.0 : 1.0 / sinC;
  }
  bool mayReach(const Ball& b) const {
    const Vec3 d = b.center - vertex_;
    const double along = dot(axis_, d);
    if (along + b.radius < nearOffset_) return false;
    if (wide_) return true;
    // Relative to the moved apex: along' = along + shift, |d'|^2 = |d|^2 + 2 along shift +
    // shift^2; inside that cone when along' >= 0 and along'^2 >= cos^2 C |d'|^2.
    const double shift = b.radius * invSin_;
    const double a = along + shift;
    if (a < 0.0) return false;
    const double d2 = dot(d, d) + 2.0 * along * shift + shift * shift;
    return a * a >= cos2_ * d2 * (1.0 - 1e-12) - 1e-12;
  }

 private:
  Vec3 vertex_, axis_;
  double nearOffset_ = 0.0, cos2_ = 1.0, invSin_ = 0.0;
  bool wide_ = false;  // half angle of 90 degrees or more (never for a shadow): no cone test
};

// The touching circle (where the frustum starts) as a disk.
Disk touchingCircle(const ShadowFrustum& s);

// Parameter interval of the segment inside the frustum, clamped to [0, 1]. A frustum is
// convex, so this is one interval. A zero-length segment gives [0, 1] when its point is
// inside.
std::optional<ConeInterval> segmentInterval(const ShadowFrustum& s, const Segment& seg);

struct CoveredFraction {
  double fraction = 0.0;                // covered length / segment length, in [0, 1]
  std::vector<ConeInterval> intervals;  // disjoint, sorted, merged, within [0, 1]
};

// Length of the segment inside the union of the frusta over its length: the exact union
// of the per-frustum parameter intervals (no product of penalties).
CoveredFraction coveredFraction(std::span<const ShadowFrustum> frusta, const Segment& seg);

}  // namespace vtp
