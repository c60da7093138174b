#pragma once
// Distance from a point to conv(A ∪ B), where A and B are planar convex pieces: a point,
// a disk, or a disk cut by a half-plane (a circular segment). Every connection volume of
// thesis ch. 3 is such a hull: segment = conv(point ∪ point), oblique cone =
// conv(point ∪ disk), CCC = conv(disk ∪ disk), CCC regions = conv(segment ∪ segment).
//
// Method: GJK (Gilbert, Johnson, Keerthi 1988) on the support map of the union, with
// Johnson's sub-algorithm done by Voronoi-region tests (Ericson, RTCD 9.5).
// Robustness: epsilon. The scale s is the largest of 1, the pieces' radii and their
// distances from the query point. Iteration stops when the duality gap |v| - v·w/|v|
// falls below kHullTolerance s. Distances below kTouchTolerance s are reported as 0 and
// count as touching: near curved rims double precision cannot resolve the hull's
// boundary more finely (measured: GJK stalls at about 3e-8 s for points just inside).

#include "vtp/geometry/disk.h"
#include "vtp/geometry/vec3.h"

namespace vtp {

inline constexpr double kHullTolerance = 1e-10;
inline constexpr double kTouchTolerance = 1e-7;

// A disk, optionally intersected with the half-plane {x : dot(clipDir, x - center) <= clipOffset}
// of its own plane (clipDir is a unit vector in the plane). Radius 0 gives a point.
struct ClippedDisk {
  Disk disk;
  bool clipped = false;
  Vec3 clipDir;
  double clipOffset = 0.0;

  static ClippedDisk point(const Vec3& p) { return {Disk{p, {0, 0, 1}, 0.0}, false, {}, 0.0}; }
  static ClippedDisk whole(const Disk& d) { return {d, false, {}, 0.0}; }
  // Empty when the half-plane misses the disk.
  bool empty() const { return clipped && clipOffset < -disk.radius; }
};

// Extreme point of a non-empty piece in direction dir.
Vec3 support(const ClippedDisk& piece, const Vec3& dir);

struct HullDistance {
  double distance = 0.0;  // 0 when q is inside the hull (within tolerance)
  Vec3 closest;           // the hull point nearest to q (q itself when inside)
  int iterations = 0;
};

// Distance from q to conv(a ∪ b). An empty piece is left out; both empty gives +infinity.
HullDistance distanceToHull(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q);

// Whether dist(q, conv(a ∪ b)) <= radius + kTouchTolerance s; stops as soon as a bound
// decides. `start`, when given, is a point of the hull to start from (a good guess of the
// closest point saves iterations).
bool hullWithin(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q, double radius,
                const Vec3* start = nullptr);

}  // namespace vtp
