#include "vtp/geometry/segment.h"

#include "vtp/geometry/oblique_cone.h"

#include "thesis_trace.h"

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

SegmentThesisResult thesisSegmentTest(const Segment& s, const Ball& b,
                                      std::vector<ThesisStep>* trace) {
  auto record = [&](int number, const char* title, bool decided, bool result, std::string why,
                    std::vector<Vec3> points = {}) {
    if (trace == nullptr) return;
    ThesisStep step;
    step.number = number;
    step.title = title;
    step.decided = decided;
    step.result = result;
    step.points = std::move(points);
    if (step.points.size() == 2) step.pointNames = {"first crossing i1", "second crossing i2"};
    step.segmentEnds = {s.a, s.b};
    step.why = std::move(why);
    trace->push_back(std::move(step));
  };
  using detail::num;
  const double da = length(s.a - b.center), db = length(s.b - b.center);
  // Step 1: an end point inside the sphere.
  const bool endInside = contains(b, s.a) || contains(b, s.b);
  record(1, "End point of the segment inside the obstacle", endInside, true,
         trace ? "Distances of the end points a and b to the obstacle's center: " + num(da) +
                     " and " + num(db) + " against its radius r = " + num(b.radius) +
                     (endInside ? ": an end point is inside, hit" : ": both are outside, go on")
               : std::string());
  if (endInside) return {true, 1};
  // Step 2: the line through distinct end points meets the sphere.
  const auto crossing = lineBallInterval(s, b);
  std::string lineWhy;
  if (trace) {
    const Vec3 d = s.b - s.a;
    const double dd = lengthSquared(d);
    const double t = dd > 0.0 ? dot(b.center - s.a, d) / dd : 0.0;
    const double lineDistance = length(s.a + d * t - b.center);
    lineWhy = "Distance of the center to the segment's infinite line: " + num(lineDistance) +
              (crossing ? " <= r = " : " > r = ") + num(b.radius) +
              " (its closest point at t = " + num(t) + " along a to b)" +
              (crossing ? ": the line meets the obstacle, go on" : ": the line misses it, miss");
  }
  record(2, "Line of the segment against the obstacle", !crossing, false, std::move(lineWhy));
  if (!crossing) return {false, 2};
  // Step 3: with both end points outside, the crossings lie both inside [0, 1] or both out.
  const bool inside = crossing->t0 >= 0.0 && crossing->t1 <= 1.0;
  const Vec3 d = s.b - s.a;
  record(3, "Both line crossings within the segment", true, inside,
         trace ? "The line enters the obstacle at t1 = " + num(crossing->t0) +
                     " and leaves it at t2 = " + num(crossing->t1) + " (a is t = 0, b is t = 1): " +
                     (inside ? "both within [0, 1], the segment passes through it: hit"
                             : "both outside [0, 1], on one side of the segment: miss")
               : std::string(),
         {s.a + d * crossing->t0, s.a + d * crossing->t1});
  return {inside, 3};
}

}  // namespace vtp
