#include "vtp/geometry/oblique_cone.h"

#include <algorithm>
#include <cmath>

#include "thesis_trace.h"
#include "vtp/geometry/segment.h"

namespace vtp {

Ball boundingBall(const ObliqueCone& c) {
  const Vec3 m = (c.apex + c.base.center) * 0.5;
  const double half = distance(c.apex, c.base.center) * 0.5;
  return {m, half + c.base.radius};
}

bool intersects(const ObliqueCone& c, const Ball& b) {
  const Ball bound = boundingBall(c);
  if (!intersects(bound, b)) return false;
  // Cheap bounds: the cone lies within base.radius of its axis segment apex -> center
  // (each point (1 - t) p + t x is within t r of (1 - t) p + t c); a ball meeting the
  // axis or the base meets the cone. The rejection keeps GJK's touching tolerance.
  const Segment axis{c.apex, c.base.center};
  const double axisDist2 = distanceSquared(closestPoint(axis, b.center), b.center);
  const double reach =
      b.radius + c.base.radius + 4.0 * kTouchTolerance * std::max(1.0, bound.radius + b.radius);
  if (axisDist2 > reach * reach) return false;
  const double r2 = b.radius * b.radius;
  if (axisDist2 <= r2) return true;
  const Vec3 onBase = closestPoint(c.base, b.center);
  if (distanceSquared(onBase, b.center) <= r2) return true;
  return hullWithin(ClippedDisk::point(c.apex), ClippedDisk::whole(c.base), b.center, b.radius,
                    &onBase);
}

double gap(const ObliqueCone& c, const Ball& b) {
  const double d =
      distanceToHull(ClippedDisk::point(c.apex), ClippedDisk::whole(c.base), b.center).distance;
  return d - b.radius <= kTouchTolerance * std::max(1.0, d) ? 0.0 : d - b.radius;
}

ThesisVerdict thesisTest(const ObliqueCone& c, const Ball& b, ThesisTrace* trace) {
  detail::TraceRecorder rec(trace);
  const Disk& disk = c.base;

  // Step 1: bounding sphere of the whole cone.
  rec.begin(1, "Bounding sphere of the cone against the obstacle");
  const Ball bound = boundingBall(c);
  rec.ball(bound);
  rec.why([&] {
    return "Distance between the centers " +
           detail::compared(distance(bound.center, b.center), "d", bound.radius + b.radius,
                            "R + r") +
           (intersects(bound, b) ? ": they meet, go on" : ": they miss, so the cone does");
  });
  if (!intersects(bound, b)) return rec.decide(1, false);

  // Step 2: the apex inside the obstacle.
  rec.begin(2, "Apex inside the obstacle");
  rec.point(c.apex, "apex");
  rec.why([&] {
    return "The apex (the point end): " +
           detail::compared(distance(c.apex, b.center), "its distance to the center", b.radius,
                            "r") +
           (contains(b, c.apex) ? ": inside, hit" : ": outside, go on");
  });
  if (contains(b, c.apex)) return rec.decide(2, true);

  // Step 3: segment from the apex to the rim point closest to the obstacle (A.1); when
  // the line meets the sphere outside the segment, the disk itself (A.2).
  rec.begin(3, "Segment apex to closest rim point");
  const Vec3 rim = closestPointOnRim(disk, b.center);
  rec.point(rim, "closest rim point");
  rec.segment(c.apex, rim);
  const Segment toRim{c.apex, rim};
  rec.why([&] {
    return "The segment from the apex to the rim point closest to the obstacle: " +
           detail::compared(distance(toRim, b.center), "its distance to the center", b.radius,
                            "r") +
           (intersects(toRim, b) ? ": hit"
                                 : ": go on (or the circle, when the line meets the obstacle)");
  });
  if (intersects(toRim, b)) return rec.decide(3, true);
  if (lineMeetsBall(toRim, b) && intersects(disk, b)) {
    rec.disk(detail::planeCut(disk, b));
    return rec.decide(3, true);
  }

  // Step 4: the obstacle crosses the circle's plane with its cut center inside the circle.
  rec.begin(4, "Obstacle cuts the circle's plane inside the circle");
  const double h = planeOffset(disk, b.center);
  const Disk cut = detail::planeCut(disk, b);
  rec.disk(cut);
  rec.point(cut.center, "cut center");
  rec.why([&] {
    std::string t =
        "The obstacle's distance to the circle's plane |h| = " + detail::num(std::abs(h)) +
        (std::abs(h) <= b.radius ? " <= " : " > ") + "r = " + detail::num(b.radius);
    if (std::abs(h) > b.radius) return t + ": no cut, go on";
    const double off = distance(cut.center, disk.center);
    return t + "; the cut's center lies " + detail::num(off) + " from the circle's center, " +
           (off <= disk.radius ? "inside" : "outside") + " its radius " + detail::num(disk.radius) +
           (off <= disk.radius ? ": hit" : ": the cut's center lies outside the circle, go on");
  });
  if (std::abs(h) <= b.radius && distance(cut.center, disk.center) <= disk.radius) {
    return rec.decide(4, true);
  }

  // Steps 5 and 6: the ray from the apex through the obstacle's center meets the base
  // plane at apex + s * w; the center is in the (single, infinite) cone when s > 0 and
  // the hit lies in the disk.
  rec.begin(5, "Vectors apex to center and apex to base plane");
  const Vec3 w = b.center - c.apex;
  const double wn = dot(w, disk.normal);
  const double toPlane = dot(disk.center - c.apex, disk.normal);
  const double s = wn != 0.0 ? toPlane / wn : -1.0;
  const Vec3 hit = c.apex + w * s;
  rec.segment(c.apex, b.center);
  if (s > 0.0) rec.point(hit, "ray meets the plane");
  rec.why([&] {
    return "The ray from the apex through the obstacle center meets the circle's plane at s = " +
           detail::num(s) + " (s > 0: ahead of the apex; s >= 1: beyond the center)";
  });

  rec.begin(6, "Obstacle center inside the infinite cone");
  rec.why([&] {
    if (!(s > 0.0)) return std::string("s <= 0: the center is behind the apex, outside the cone");
    const double off = distance(hit, disk.center);
    return "The ray's hit lies " + detail::num(off) + " from the circle's center, " +
           (off <= disk.radius ? "inside" : "outside") + " its radius " + detail::num(disk.radius) +
           (off <= disk.radius ? ": hit" : ": the cut's center lies outside the circle, go on");
  });
  if (!(s > 0.0) || distanceSquared(hit, disk.center) > disk.radius * disk.radius) {
    return rec.decide(6, false);
  }

  // Step 7: on the apex's side of the circle (not beyond the cut).
  rec.begin(7, "Obstacle center between apex and circle");
  rec.point(b.center, "obstacle center");
  rec.why([&] {
    return "s = " + detail::num(s) +
           (s >= 1.0 ? " >= 1: the center lies between the apex and the circle, hit"
                     : " < 1: the center lies beyond the circle, miss");
  });
  return rec.decide(7, s >= 1.0);
}

}  // namespace vtp
