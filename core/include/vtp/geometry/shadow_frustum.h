#pragma once
// ShadowFrustum: the visibility shadow an obstacle ball casts from the focus (thesis 4.1,
// SPEC 3 "Visibility cones"). Apex f, axis a = (c - f)/d, half-angle asin(r/d), keeping
// only points beyond the touching circle's plane: a·(x - f) >= (d² - r²)/d.
// Robustness: naive floating point.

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
