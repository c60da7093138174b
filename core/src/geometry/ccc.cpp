#include "vtp/geometry/ccc.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "thesis_trace.h"
#include "vtp/geometry/segment.h"

namespace vtp {

namespace {

// Chord [lo, hi] of disk d on the line p0 + t u (u unit, in d's plane); empty when lo > hi.
std::pair<double, double> chordOnLine(const Disk& d, const Vec3& p0, const Vec3& u) {
  const double t = dot(d.center - p0, u);
  const double e2 = distanceSquared(d.center, p0 + u * t);
  const double r2 = d.radius * d.radius;
  if (e2 > r2) return {1.0, -1.0};
  const double half = std::sqrt(r2 - e2);
  return {t - half, t + half};
}

// Sign (+1 or -1) of plane i's function at the midpoint of the centers; +1 on the plane.
struct Signs {
  double s1 = 1.0;
  double s2 = 1.0;
};
Signs regionSigns(const Ccc& c) {
  const Vec3 m = (c.a.center + c.b.center) * 0.5;
  return {planeOffset(c.a, m) < 0.0 ? -1.0 : 1.0, planeOffset(c.b, m) < 0.0 ? -1.0 : 1.0};
}

// Disk d cut to {x in d : rho * plane.normal·(x - plane.center) >= 0}.
ClippedDisk clipByPlane(const Disk& d, const Disk& plane, double rho) {
  const Vec3 inPlane = plane.normal - d.normal * dot(plane.normal, d.normal);
  const double l = length(inPlane);
  ClippedDisk piece = ClippedDisk::whole(d);
  piece.clipped = true;
  // rho (n·(c_d - c_p) + n_p·y) >= 0  <=>  (-rho n_p / l)·y <= rho n·(c_d - c_p) / l
  piece.clipDir = inPlane * (-rho / l);
  piece.clipOffset = rho * dot(plane.normal, d.center - plane.center) / l;
  return piece;
}

ClippedDisk emptyPiece(const Disk& d) {
  ClippedDisk piece = ClippedDisk::whole(d);
  piece.clipped = true;
  piece.clipDir = anyPerpendicular(d.normal);
  piece.clipOffset = -std::numeric_limits<double>::infinity();
  return piece;
}

}  // namespace

bool overlapping(const Disk& a, const Disk& b) {
  const double eps = 1e-12 * std::max({1.0, a.radius, b.radius, distance(a.center, b.center)});
  const Vec3 u = cross(a.normal, b.normal);
  const double sine = length(u);
  if (sine < kParallelSine) {
    // Parallel planes: they must coincide, then two coplanar circles.
    if (std::abs(planeOffset(a, b.center)) > eps) return false;
    return distance(projectToPlane(a, b.center), a.center) <= a.radius + b.radius + eps;
  }
  // Both disks meet the planes' common line in chords; the disks overlap when the chords do.
  const Vec3 m = (a.center + b.center) * 0.5;
  const double d1 = dot(a.normal, a.center - m), d2 = dot(b.normal, b.center - m);
  const Vec3 p0 = m + cross(a.normal * -d2 + b.normal * d1, u) / (sine * sine);
  const Vec3 dir = u / sine;
  const auto [lo1, hi1] = chordOnLine(a, p0, dir);
  const auto [lo2, hi2] = chordOnLine(b, p0, dir);
  if (lo1 > hi1 || lo2 > hi2) return false;
  return std::max(lo1, lo2) <= std::min(hi1, hi2) + eps;
}

bool hasRegions(const Ccc& c) {
  return length(cross(c.a.normal, c.b.normal)) >= kParallelSine && overlapping(c);
}

std::array<ClippedDisk, 2> regionPieces(const Ccc& c, int k) {
  if (k == 0 || !hasRegions(c)) {
    if (k <= 1) return {ClippedDisk::whole(c.a), ClippedDisk::whole(c.b)};
    return {emptyPiece(c.a), emptyPiece(c.b)};
  }
  // Region k keeps (tau1 sigma1 s1 >= 0, tau2 sigma2 s2 >= 0); plane 2 cuts D1, plane 1 cuts D2.
  const Signs sigma = regionSigns(c);
  const double tau1 = (k == 2 || k == 3) ? -1.0 : 1.0;
  const double tau2 = (k == 3 || k == 4) ? -1.0 : 1.0;
  return {clipByPlane(c.a, c.b, tau2 * sigma.s2), clipByPlane(c.b, c.a, tau1 * sigma.s1)};
}

int region(const Ccc& c, const Vec3& p) {
  const double d = distanceToHull(ClippedDisk::whole(c.a), ClippedDisk::whole(c.b), p).distance;
  if (d > 0.0) return 0;  // distances below kTouchTolerance are reported as 0
  if (!hasRegions(c)) return 1;
  const Signs sigma = regionSigns(c);
  const double s1 = sigma.s1 * planeOffset(c.a, p);
  const double s2 = sigma.s2 * planeOffset(c.b, p);
  if (s1 >= 0.0 && s2 >= 0.0) return 1;
  if (s1 <= 0.0 && s2 <= 0.0) return 3;
  return s1 < 0.0 ? 2 : 4;
}

Ball boundingBall(const Ccc& c) {
  return {(c.a.center + c.b.center) * 0.5,
          distance(c.a.center, c.b.center) * 0.5 + std::max(c.a.radius, c.b.radius)};
}

namespace {

// The obstacle-independent data every test needs; regions are filled in by prepare().
PreparedCcc prepareBounds(const Ccc& c) {
  PreparedCcc p;
  p.ccc = c;
  p.bound = boundingBall(c);
  p.maxRadius = std::max(c.a.radius, c.b.radius);
  return p;
}

}  // namespace

PreparedCcc prepare(const Ccc& c) {
  PreparedCcc p = prepareBounds(c);
  p.regionsKnown = true;
  p.regions = hasRegions(c);
  const Signs sigma = regionSigns(c);
  p.sigma1 = sigma.s1;
  p.sigma2 = sigma.s2;
  p.region1 = regionPieces(c, 1);
  p.region3 = regionPieces(c, 3);
  return p;
}

namespace {

// Cheap bounds before GJK. V lies within the capsule of radius max(r1, r2) around the
// axis segment c1 c2 (each point (1 - t) a + t b is within (1 - t) r1 + t r2 of
// (1 - t) c1 + t c2); a ball meeting a disk or the axis meets V, and regions 1 ∪ 3 too
// (the axis lies in region 1, every disk point in the closure of region 1 or 3).
// Returns +1 (meets), 0 (misses) or -1 (undecided), and the nearer disk point in *start.
int quickHullTest(const PreparedCcc& p, const Ball& b, Vec3* start) {
  const Ccc& c = p.ccc;
  const Segment axis{c.a.center, c.b.center};
  const double axisDist2 = distanceSquared(closestPoint(axis, b.center), b.center);
  // The rejection keeps GJK's touching tolerance (hull_distance.h).
  const double reach =
      b.radius + p.maxRadius + 4.0 * kTouchTolerance * std::max(1.0, p.bound.radius + b.radius);
  if (axisDist2 > reach * reach) return 0;
  const double r2 = b.radius * b.radius;
  if (axisDist2 <= r2) return 1;
  const Vec3 pa = closestPoint(c.a, b.center), pb = closestPoint(c.b, b.center);
  const double da = distanceSquared(pa, b.center), db = distanceSquared(pb, b.center);
  if (da <= r2 || db <= r2) return 1;
  *start = da <= db ? pa : pb;
  return -1;
}

}  // namespace

bool intersectsHull(const Ccc& c, const Ball& b) {
  return intersectsHull(prepareBounds(c), b);
}

bool intersectsHull(const PreparedCcc& p, const Ball& b) {
  if (!intersects(p.bound, b)) return false;
  Vec3 start;
  const int quick = quickHullTest(p, b, &start);
  if (quick >= 0) return quick == 1;
  return hullWithin(ClippedDisk::whole(p.ccc.a), ClippedDisk::whole(p.ccc.b), b.center, b.radius,
                    &start);
}

double gap(const Ccc& c, const Ball& b) {
  const double d =
      distanceToHull(ClippedDisk::whole(c.a), ClippedDisk::whole(c.b), b.center).distance;
  return d - b.radius <= kTouchTolerance * std::max(1.0, d) ? 0.0 : d - b.radius;
}

bool intersectsRegions13(const Ccc& c, const Ball& b) {
  if (!intersects(boundingBall(c), b)) return false;
  return intersectsRegions13(prepare(c), b);
}

bool intersectsRegions13(const PreparedCcc& p, const Ball& b) {
  if (!intersects(p.bound, b)) return false;
  Vec3 start;
  const int quick = quickHullTest(p, b, &start);
  if (quick >= 0) return quick == 1;
  if (!p.regions) {
    return hullWithin(ClippedDisk::whole(p.ccc.a), ClippedDisk::whole(p.ccc.b), b.center, b.radius,
                      &start);
  }
  // Start each region's GJK from the nearer disk point when it lies in that region.
  const double s1 = p.sigma1 * planeOffset(p.ccc.a, start);
  const double s2 = p.sigma2 * planeOffset(p.ccc.b, start);
  const bool inRegion1 = s1 >= 0.0 && s2 >= 0.0, inRegion3 = s1 <= 0.0 && s2 <= 0.0;
  return hullWithin(p.region1[0], p.region1[1], b.center, b.radius, inRegion1 ? &start : nullptr) ||
         hullWithin(p.region3[0], p.region3[1], b.center, b.radius, inRegion3 ? &start : nullptr);
}

ThesisVerdict thesisTest(const Ccc& c, const Ball& b, ThesisTrace* trace) {
  // The region data is needed at step 8 only; thesisTest computes it there when missing.
  return thesisTest(prepareBounds(c), b, trace);
}

namespace {

// Steps 7 and 8, shared by the traced and the untraced path.
ThesisVerdict midpointAndRegion(const PreparedCcc& prepared, const Ball& b, const Vec3& p1,
                                const Vec3& p2, detail::TraceRecorder& rec) {
  const Ccc& c = prepared.ccc;
  const Disk& c1 = c.a;
  const Disk& c2 = c.b;
  // Step 7: midpoint test (A.3). P is the center's foot on the axis c1 -> c2, l2 the line
  // P -> center, l1 the line through the rim points, Q their closest approach (the midpoint
  // of the shortest segment between the lines, A.3). The center is inside when
  // |P m| < |P Q| (condition A.1, taken literally: Q may lie on either side of the axis).
  rec.begin(7, "Midpoint test: obstacle center inside the volume");
  const Vec3 axis = c2.center - c1.center;
  const double axisLength2 = lengthSquared(axis);
  const double along = axisLength2 > 0.0 ? dot(b.center - c1.center, axis) / axisLength2 : 0.0;
  const Vec3 foot = c1.center + axis * along;
  rec.point(foot, "P");
  const Vec3 radial = b.center - foot;
  const double radial2 = lengthSquared(radial);
  bool inside = false;
  if (radial2 <= 1e-24 * (1.0 + axisLength2 + lengthSquared(b.center - c1.center))) {
    inside = along >= 0.0 && along <= 1.0;  // on the axis
    rec.why([&] {
      return std::string("The obstacle center lies on the axis, at ") + detail::num(along) +
             " of its length: " + (inside ? "inside" : "outside") + " the volume";
    });
  } else {
    // Closest approach of l1 (p1 + s e) and l2 (foot + t radial).
    const Vec3 e = p2 - p1;
    const Vec3 r = p1 - foot;
    const double ee = dot(e, e), ef = dot(e, radial), ff = radial2;
    const double er = dot(e, r), fr = dot(radial, r);
    const double denom = ee * ff - ef * ef;
    if (denom > 1e-24 * ee * ff) {
      const double s = (ef * fr - ff * er) / denom;
      const double t = (ee * fr - ef * er) / denom;
      const Vec3 q = ((p1 + e * s) + (foot + radial * t)) * 0.5;
      rec.point(q, "Q");
      rec.segment(foot, q);
      inside = radial2 < distanceSquared(foot, q);
      rec.why([&] {
        return "m is the obstacle center, P its foot on the axis from D1's center to D2's, Q "
               "the closest approach of the line from P through m and the line through the "
               "closest rim points. |Pm| = " +
               detail::num(std::sqrt(radial2)) + (inside ? " < " : " >= ") +
               "|PQ| = " + detail::num(distance(foot, q)) + ": the test takes the center as " +
               (inside ? "inside" : "outside") + " the volume";
      });
    }
  }
  if (!inside) return rec.decide(7, false);
  const bool unprepared = !prepared.regionsKnown;
  if (unprepared ? !hasRegions(c) : !prepared.regions) return rec.decide(7, true);

  // Step 8: overlapping circles: the region of the center decides (regions 1 and 3 count).
  rec.begin(8, "Overlapping circles: region of the obstacle center");
  rec.point(b.center, "obstacle center");
  const Signs sigma = unprepared ? regionSigns(c) : Signs{prepared.sigma1, prepared.sigma2};
  const double s1 = sigma.s1 * planeOffset(c1, b.center);
  const double s2 = sigma.s2 * planeOffset(c2, b.center);
  const int k = (s1 >= 0.0 && s2 >= 0.0) ? 1 : (s1 <= 0.0 && s2 <= 0.0) ? 3 : (s1 < 0.0 ? 2 : 4);
  rec.why([&] {
    return "Signed distances of the center to the planes of D1 and D2 (toward region 1): " +
           detail::num(s1) + " and " + detail::num(s2) + ", so region " + std::to_string(k) +
           (k == 1 || k == 3 ? " (regions 1 and 3 count: hit)"
                             : " (regions 2 and 4 do not count: miss)");
  });
  return rec.decide(8, k == 1 || k == 3, k);
}

// Point-segment distance test without a division.
bool segmentWithin(const Vec3& a, const Vec3& bEnd, const Vec3& q, double r2) {
  const Vec3 d = bEnd - a, m = q - a;
  const double along = dot(m, d), dd = dot(d, d);
  if (along <= 0.0) return dot(m, m) <= r2;
  if (along >= dd) return distanceSquared(bEnd, q) <= r2;
  return dot(m, m) * dd - along * along <= r2 * dd;
}

// The same procedure as the traced thesisTest below, for the untraced fast path: steps 2
// to 6 are evaluated without early exits (their branches are unpredictable on real
// data), then the first step that holds decides. Tested equal to the traced version.
ThesisVerdict thesisUntraced(const PreparedCcc& prepared, const Ball& b) {
  const Ccc& c = prepared.ccc;
  const Disk& c1 = c.a;
  const Disk& c2 = c.b;
  if (!intersects(prepared.bound, b)) return {false, 1, 0};
  const double r2 = b.radius * b.radius;
  const Vec3 p1 = closestPointOnRim(c1, b.center);
  const Vec3 p2 = closestPointOnRim(c2, b.center);
  const double h1 = planeOffset(c1, b.center), h2 = planeOffset(c2, b.center);
  const Vec3 cut1 = b.center - c1.normal * h1, cut2 = b.center - c2.normal * h2;
  const bool step2 = distanceSquared(p1, b.center) <= r2;
  const bool step3 = distanceSquared(p2, b.center) <= r2;
  const bool segmentHit = segmentWithin(p1, p2, b.center, r2);
  const bool step5 =
      std::abs(h1) <= b.radius && distanceSquared(cut1, c1.center) <= c1.radius * c1.radius;
  const bool step6 =
      std::abs(h2) <= b.radius && distanceSquared(cut2, c2.center) <= c2.radius * c2.radius;
  if (step2) return {true, 2, 0};
  if (step3) return {true, 3, 0};
  if (segmentHit) return {true, 4, 0};
  if (lineMeetsBall(Segment{p1, p2}, b) && intersects(std::abs(h1) <= std::abs(h2) ? c1 : c2, b)) {
    return {true, 4, 0};
  }
  if (step5) return {true, 5, 0};
  if (step6) return {true, 6, 0};
  detail::TraceRecorder none(nullptr);
  return midpointAndRegion(prepared, b, p1, p2, none);
}

}  // namespace

ThesisVerdict thesisTest(const PreparedCcc& prepared, const Ball& b, ThesisTrace* trace) {
  detail::TraceRecorder rec(trace);
  if (!trace) return thesisUntraced(prepared, b);
  const Ccc& c = prepared.ccc;
  const Disk& c1 = c.a;
  const Disk& c2 = c.b;

  // Step 1: bounding sphere of the CCC.
  rec.begin(1, "Bounding sphere of the CCC against the obstacle");
  rec.ball(prepared.bound);
  rec.why([&] {
    return "Distance between the centers " +
           detail::compared(distance(prepared.bound.center, b.center), "d",
                            prepared.bound.radius + b.radius, "R + r") +
           (intersects(prepared.bound, b) ? ": they meet, go on" : ": they miss, so the CCC does");
  });
  if (!intersects(prepared.bound, b)) return rec.decide(1, false);

  // Steps 2 and 3: the rim points of D1 and D2 closest to the obstacle (A.1).
  rec.begin(2, "Closest rim point of D1 inside the obstacle");
  const Vec3 p1 = closestPointOnRim(c1, b.center);
  rec.point(p1, "closest rim point of D1");
  rec.why([&] {
    return "The rim point of D1 closest to the obstacle center: " +
           detail::compared(distance(p1, b.center), "its distance", b.radius, "r") +
           (contains(b, p1) ? ": inside, hit" : ": outside, go on");
  });
  if (contains(b, p1)) return rec.decide(2, true);

  rec.begin(3, "Closest rim point of D2 inside the obstacle");
  const Vec3 p2 = closestPointOnRim(c2, b.center);
  rec.point(p2, "closest rim point of D2");
  rec.why([&] {
    return "The rim point of D2 closest to the obstacle center: " +
           detail::compared(distance(p2, b.center), "its distance", b.radius, "r") +
           (contains(b, p2) ? ": inside, hit" : ": outside, go on");
  });
  if (contains(b, p2)) return rec.decide(3, true);

  // Step 4: the segment between them; when the line meets the sphere outside the
  // segment, the circle whose plane is nearer to the obstacle (A.2).
  rec.begin(4, "Segment between the closest rim points");
  rec.segment(p1, p2);
  const Segment rims{p1, p2};
  rec.why([&] {
    const bool within = segmentWithin(p1, p2, b.center, b.radius * b.radius);
    std::string t =
        "The segment between the two closest rim points: " +
        detail::compared(distance(rims, b.center), "its distance to the center", b.radius, "r");
    if (within) return t + ": it passes through the obstacle, hit";
    // The line through the rim points, checked apart from the segment (thesis A.2).
    const Vec3 d = p2 - p1;
    const double dd = lengthSquared(d);
    const double along = dd > 0.0 ? dot(b.center - p1, d) / dd : 0.0;
    const double lineDistance = distance(p1 + d * along, b.center);
    t += "; the line through them: distance " + detail::num(lineDistance) +
         (lineDistance <= b.radius ? " <= r" : " > r") + ", closest at t = " + detail::num(along) +
         " (the segment is t in [0, 1])";
    if (!lineMeetsBall(rims, b)) return t + ": the line misses the obstacle too, go on";
    const bool c1Nearer =
        std::abs(planeOffset(c1, b.center)) <= std::abs(planeOffset(c2, b.center));
    const Disk& nearer = c1Nearer ? c1 : c2;
    const char* name = c1Nearer ? "D1" : "D2";
    return t +
           ": the line meets the obstacle beyond the segment, so the circle whose plane is "
           "nearer decides: " +
           name + " (|h| = " + detail::num(std::abs(planeOffset(nearer, b.center))) +
           "); the obstacle " +
           (intersects(nearer, b) ? std::string("meets ") + name + "'s disk, hit"
                                  : std::string("does not meet ") + name + "'s disk, go on");
  });
  if (segmentWithin(p1, p2, b.center, b.radius * b.radius)) return rec.decide(4, true);
  if (lineMeetsBall(rims, b)) {
    const Disk& nearer =
        std::abs(planeOffset(c1, b.center)) <= std::abs(planeOffset(c2, b.center)) ? c1 : c2;
    rec.disk(detail::planeCut(nearer, b));
    if (intersects(nearer, b)) return rec.decide(4, true);
  }

  // Steps 5 and 6: the obstacle cuts a circle's plane with its cut center inside the circle.
  int number = 5;
  for (const Disk* d : {&c1, &c2}) {
    rec.begin(number, number == 5 ? "Obstacle cuts D1's plane inside D1"
                                  : "Obstacle cuts D2's plane inside D2");
    const double h = planeOffset(*d, b.center);
    const Vec3 cutCenter = b.center - d->normal * h;
    if (rec.active()) {
      rec.disk(detail::planeCut(*d, b));
      rec.point(cutCenter, number == 5 ? "cut center in D1's plane" : "cut center in D2's plane");
      rec.why([&] {
        const char* circle = number == 5 ? "D1" : "D2";
        std::string t = std::string("The obstacle's distance to ") + circle +
                        "'s plane |h| = " + detail::num(std::abs(h)) +
                        (std::abs(h) <= b.radius ? " <= " : " > ") + "r = " + detail::num(b.radius);
        if (std::abs(h) > b.radius) return t + ": it does not cut the plane, go on";
        const double off = distance(cutCenter, d->center);
        return t + "; the cut's center lies " + detail::num(off) + " from " + circle +
               "'s center, " + (off <= d->radius ? "inside" : "outside") + " its radius " +
               detail::num(d->radius) +
               (off <= d->radius
                    ? std::string(": hit")
                    : std::string(": the cut's center lies outside ") + circle + ", go on");
      });
    }
    if (std::abs(h) <= b.radius && distanceSquared(cutCenter, d->center) <= d->radius * d->radius) {
      return rec.decide(number, true);
    }
    ++number;
  }

  return midpointAndRegion(prepared, b, p1, p2, rec);
}

}  // namespace vtp
