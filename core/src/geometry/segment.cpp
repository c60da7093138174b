#include "vtp/geometry/segment.h"

#include <algorithm>
#include <cmath>

namespace vtp {

double closestParameter(const Segment& s, const Vec3& p) {
  const Vec3 d = s.b - s.a;
  const double l2 = lengthSquared(d);
  if (l2 <= 0.0) return 0.0;
  return std::clamp(dot(p - s.a, d) / l2, 0.0, 1.0);
}

bool intersects(const Segment& s, const Ball& b) {
  return distanceSquared(closestPoint(s, b.center), b.center) <= b.radius * b.radius;
}

std::optional<LineInterval> lineBallInterval(const Segment& s, const Ball& b) {
  // |a + t d - c|² = r²  ->  t² |d|² + 2 t d·(a - c) + |a - c|² - r² = 0
  const Vec3 d = s.b - s.a;
  const Vec3 m = s.a - b.center;
  const double qa = lengthSquared(d);
  if (qa <= 0.0) return std::nullopt;
  const double qb = dot(d, m);
  const double qc = lengthSquared(m) - b.radius * b.radius;
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) return std::nullopt;
  // Numerically stable roots.
  const double root = std::sqrt(disc);
  const double q = qb >= 0.0 ? -(qb + root) : -(qb - root);
  double t0 = q / qa;
  double t1 = q != 0.0 ? qc / q : -t0;
  if (t0 > t1) std::swap(t0, t1);
  return LineInterval{t0, t1};
}

SegmentThesisResult thesisSegmentTest(const Segment& s, const Ball& b) {
  // Step 1: an end point inside the sphere.
  if (contains(b, s.a) || contains(b, s.b)) return {true, 1};
  // Step 2: the line through distinct end points meets the sphere.
  const auto crossing = lineBallInterval(s, b);
  if (!crossing) return {false, 2};
  // Step 3: with both end points outside, the crossings lie both inside [0, 1] or both out.
  const bool inside = crossing->t0 >= 0.0 && crossing->t1 <= 1.0;
  return {inside, 3};
}

}  // namespace vtp
