#pragma once
// Segment{a, b}: a closed line segment, the point-to-point connection (thesis 3.2).
// Robustness: naive floating point; a zero-length segment is the point a.

#include <optional>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/vec3.h"

namespace vtp {

struct Segment {
  Vec3 a;
  Vec3 b;
};

// Parameter t in [0, 1] of the segment point closest to p.
double closestParameter(const Segment& s, const Vec3& p);
inline Vec3 closestPoint(const Segment& s, const Vec3& p) {
  return lerp(s.a, s.b, closestParameter(s, p));
}
inline double distance(const Segment& s, const Vec3& p) {
  return distance(closestPoint(s, p), p);
}

// Exact segment against ball: the closest segment point lies in the ball. Touching counts.
bool intersects(const Segment& s, const Ball& b);

// Whether ball b hides `target` from `eye`: the line of sight meets it, unless it holds the
// target itself (a target's own ball is no occluder). Metrics, the GUI's flight frames and
// Explain judge an obstacle's shadow with it.
inline bool blocksSight(const Ball& b, const Vec3& eye, const Vec3& target) {
  return !contains(b, target) && intersects(Segment{eye, target}, b);
}

// The thesis's three steps (3.2.1): an end point inside, else the line's two crossings of
// the sphere, both within [0, 1]. Returns the step (1 to 3) that decided; records each step
// it ran into *trace when given (the Predicate Lab lists and draws them).
struct SegmentThesisResult {
  bool intersects = false;
  int step = 0;  // 1: an end point inside; 2: the line misses; 3: crossing parameters
};
struct ThesisStep;  // vtp/geometry/oblique_cone.h
SegmentThesisResult thesisSegmentTest(const Segment& s, const Ball& b,
                                      std::vector<ThesisStep>* trace = nullptr);

// Parameters [t0, t1] (unclamped, t0 <= t1) where the segment's line is inside the ball;
// nullopt when the line misses it or the segment has zero length.
struct LineInterval {
  double t0 = 0.0;
  double t1 = 0.0;
};
std::optional<LineInterval> lineBallInterval(const Segment& s, const Ball& b);

// Whether the segment's infinite line meets the ball (a zero-length segment: its point).
inline bool lineMeetsBall(const Segment& s, const Ball& b) {
  const Vec3 d = s.b - s.a, m = b.center - s.a;
  const double dd = lengthSquared(d);
  const double r2 = b.radius * b.radius;
  if (dd <= 0.0) return lengthSquared(m) <= r2;
  const double along = dot(m, d);
  return lengthSquared(m) * dd - along * along <= r2 * dd;
}

}  // namespace vtp
