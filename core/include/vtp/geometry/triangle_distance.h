#pragma once
// Distances between points, segments and triangles: the exact clearance queries behind
// RayScene::distanceToGeometry and RayScene::segmentDistance (SPEC 2.0: a path keeps rc
// from every triangle). Robustness: double precision, no epsilon; a degenerate triangle
// (collinear or coincident corners) is measured as the segments of its edges.

#include "vtp/geometry/vec3.h"

namespace vtp {

// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Smallest distance between segments p0p1 and q0q1 (Ericson 5.1.9; a zero-length segment is
// its point; parallel segments included).
double segmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// Smallest distance between segment p0p1 and the filled triangle abc; 0 when they meet.
// The minimum of a convex pair lies at an end point of the segment, on an edge of the
// triangle, or is 0 where the segment crosses the triangle's plane inside it.
double segmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                               const Vec3& c);

}  // namespace vtp
