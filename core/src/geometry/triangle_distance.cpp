#include "vtp/geometry/triangle_distance.h"

#include <algorithm>
#include <cmath>

namespace vtp {

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = dot(ab, ap);
  const double d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp);
  const double d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp);
  const double d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double sum = va + vb + vc;
  // A degenerate triangle that reached the face region: its nearest edge point instead.
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    const auto onEdge = [&p](const Vec3& u, const Vec3& v) {
      const Vec3 d = v - u;
      const double dd = lengthSquared(d);
      const double t = dd > 0.0 ? std::clamp(dot(p - u, d) / dd, 0.0, 1.0) : 0.0;
      return u + d * t;
    };
    Vec3 best = onEdge(a, b);
    for (const Vec3& q : {onEdge(b, c), onEdge(c, a)})
      if (distanceSquared(p, q) < distanceSquared(p, best)) best = q;
    return best;
  }
  const double denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return distance(p0, q0);
  if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2);
      const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return distance(p0 + d1 * s, q0 + d2 * t);
}

double segmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                               const Vec3& c) {
  // Where the segment crosses the triangle's plane inside the triangle, they meet.
  const Vec3 n = cross(b - a, c - a);
  const double s0 = dot(n, p0 - a), s1 = dot(n, p1 - a);
  if (lengthSquared(n) > 0.0 && ((s0 <= 0.0 && s1 >= 0.0) || (s0 >= 0.0 && s1 <= 0.0)) &&
      s0 != s1) {
    const Vec3 x = lerp(p0, p1, s0 / (s0 - s1));
    const double e0 = dot(cross(b - a, x - a), n), e1 = dot(cross(c - b, x - b), n),
                 e2 = dot(cross(a - c, x - c), n);
    if (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) return 0.0;
  }
  double best = std::min(distance(p0, closestPointOnTriangle(p0, a, b, c)),
                         distance(p1, closestPointOnTriangle(p1, a, b, c)));
  best = std::min(best, segmentSegmentDistance(p0, p1, a, b));
  best = std::min(best, segmentSegmentDistance(p0, p1, b, c));
  best = std::min(best, segmentSegmentDistance(p0, p1, c, a));
  return best;
}

}  // namespace vtp
