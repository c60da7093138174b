#include "vtp/geometry/hull_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtp {

Vec3 support(const ClippedDisk& piece, const Vec3& dir) {
  const Disk& d = piece.disk;
  if (d.radius <= 0.0) return d.center;
  const Vec3 inPlane = inPlaneComponent(d.normal, dir);
  const double l = length(inPlane);
  const bool clipActive = piece.clipped && piece.clipOffset < d.radius;

  // Direction along the normal (below 1e-12 the in-plane part is rounding noise): every
  // point is extreme to within 1e-12 |dir| r; return one inside the piece.
  if (!(l > 1e-12 * length(dir))) {
    return clipActive && piece.clipOffset < 0.0 ? d.center + piece.clipDir * piece.clipOffset
                                                : d.center;
  }
  const Vec3 rimPoint = d.center + inPlane * (d.radius / l);
  if (!clipActive || dot(piece.clipDir, rimPoint - d.center) <= piece.clipOffset) return rimPoint;

  // The rim point is cut away: the maximum lies at an end of the chord.
  const double h = std::max(piece.clipOffset, -d.radius);
  const double halfChord = std::sqrt(std::max(0.0, d.radius * d.radius - h * h));
  const Vec3 mid = d.center + piece.clipDir * h;
  const Vec3 along = cross(d.normal, piece.clipDir) * halfChord;
  return dot(dir, along) >= 0.0 ? mid + along : mid - along;
}

namespace {

// Up to four points, relative to the query point, and the closest point of their hull.
struct Simplex {
  Vec3 p[4];
  int n = 0;
};

// Closest point to the origin on segment (a, b); reduces the simplex.
Vec3 closestOnSegment(Simplex& s) {
  const Vec3 a = s.p[0], b = s.p[1];
  const Vec3 ab = b - a;
  const double l2 = lengthSquared(ab);
  const double t = l2 > 0.0 ? -dot(a, ab) / l2 : 0.0;
  if (t <= 0.0) {
    s.n = 1;
    return a;
  }
  if (t >= 1.0) {
    s.p[0] = b;
    s.n = 1;
    return b;
  }
  return a + ab * t;
}

// Closest point to the origin on triangle (a, b, c) by Voronoi regions (Ericson 5.1.5).
Vec3 closestOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, Simplex& out) {
  const Vec3 ab = b - a, ac = c - a;
  // Vertex region a.
  const double d1 = -dot(ab, a), d2 = -dot(ac, a);
  if (d1 <= 0.0 && d2 <= 0.0) {
    out.p[0] = a;
    out.n = 1;
    return a;
  }
  // Vertex region b.
  const double d3 = -dot(ab, b), d4 = -dot(ac, b);
  if (d3 >= 0.0 && d4 <= d3) {
    out.p[0] = b;
    out.n = 1;
    return b;
  }
  // Edge region ab.
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    out.p[0] = a;
    out.p[1] = b;
    out.n = 2;
    return a + ab * v;
  }
  // Vertex region c.
  const double d5 = -dot(ab, c), d6 = -dot(ac, c);
  if (d6 >= 0.0 && d5 <= d6) {
    out.p[0] = c;
    out.n = 1;
    return c;
  }
  // Edge region ac.
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    out.p[0] = a;
    out.p[1] = c;
    out.n = 2;
    return a + ac * w;
  }
  // Edge region bc.
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    out.p[0] = b;
    out.p[1] = c;
    out.n = 2;
    return b + (c - b) * w;
  }
  // Face region.
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Degenerate (collinear) triangle: the best of its edges.
    Simplex e[3] = {{{a, b}, 2}, {{b, c}, 2}, {{a, c}, 2}};
    Vec3 best;
    double bestD = std::numeric_limits<double>::infinity();
    for (Simplex& s : e) {
      const Vec3 v = closestOnSegment(s);
      if (lengthSquared(v) < bestD) {
        bestD = lengthSquared(v);
        best = v;
        out = s;
      }
    }
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  out.p[0] = a;
  out.p[1] = b;
  out.p[2] = c;
  out.n = 3;
  return a + ab * v + ac * w;
}

// Closest point to the origin on tetrahedron s.p[0..3]; n = 4 afterwards means inside.
// A flat tetrahedron (volume below 1e-13 of its edge scale cubed, where the orientation
// signs are rounding noise) has no inside: its four faces cover it, and the best is taken.
Vec3 closestOnTetrahedron(Simplex& s) {
  const Vec3 a = s.p[0], b = s.p[1], c = s.p[2], d = s.p[3];
  const double volume = dot(b - a, cross(c - a, d - a));
  const double edge = std::max({lengthSquared(b - a), lengthSquared(c - a), lengthSquared(d - a)});
  const bool flat = std::abs(volume) <= 1e-13 * edge * std::sqrt(edge);
  const Vec3 faces[4][4] = {{a, b, c, d}, {a, c, d, b}, {a, d, b, c}, {b, d, c, a}};
  bool outside = false;
  double bestD = std::numeric_limits<double>::infinity();
  Vec3 best;
  Simplex bestS;
  for (const auto& f : faces) {
    // The origin and the opposite vertex on different sides of the face's plane.
    const Vec3 n = cross(f[1] - f[0], f[2] - f[0]);
    if (!flat && -dot(f[0], n) * dot(f[3] - f[0], n) > 0.0) continue;
    outside = true;
    Simplex fs;
    const Vec3 v = closestOnTriangle(f[0], f[1], f[2], fs);
    if (lengthSquared(v) < bestD) {
      bestD = lengthSquared(v);
      best = v;
      bestS = fs;
    }
  }
  if (!outside) return {};  // s.n stays 4: the origin is inside
  s = bestS;
  return best;
}

Vec3 closestOnSimplex(Simplex& s) {
  switch (s.n) {
    case 1:
      return s.p[0];
    case 2:
      return closestOnSegment(s);
    case 3: {
      Simplex out;
      const Vec3 v = closestOnTriangle(s.p[0], s.p[1], s.p[2], out);
      s = out;
      return v;
    }
    default:
      return closestOnTetrahedron(s);
  }
}

// The support map of conv(a ∪ b) relative to the query point q.
struct UnionSupport {
  const ClippedDisk* pieces[2];
  int count = 0;
  Vec3 q;

  Vec3 operator()(const Vec3& dir) const {
    Vec3 best = support(*pieces[0], dir);
    if (count == 2) {
      const Vec3 other = support(*pieces[1], dir);
      if (dot(other, dir) > dot(best, dir)) best = other;
    }
    return best - q;
  }
};

double scaleOf(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q) {
  double s = 1.0;
  for (const ClippedDisk* p : {&a, &b}) {
    s = std::max(s, p->disk.radius);
    s = std::max(s, length(p->disk.center - q));
  }
  return s;
}

// GJK. With kEarlyExit it stops as soon as a bound puts the distance on one side of
// `radius` and sets *decision to 1 (within) or 0 (beyond); otherwise *decision stays -1.
template <bool kEarlyExit>
HullDistance runGjk(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q, double radius,
                    int* decision, const Vec3* start = nullptr) {
  UnionSupport sup;
  if (!a.empty()) sup.pieces[sup.count++] = &a;
  if (!b.empty()) sup.pieces[sup.count++] = &b;
  HullDistance result;
  if (sup.count == 0) {
    result.distance = std::numeric_limits<double>::infinity();
    return result;
  }
  sup.q = q;
  const double scale = scaleOf(a, b, q);
  const double tol = kHullTolerance * scale;
  const double touch = kTouchTolerance * scale;
  const double reach = radius + touch;  // early exits decide dist <= radius + touch

  Simplex s;
  // Start from the given hull point, or from a support point toward q.
  Vec3 v = start ? *start - q : sup(q - sup.pieces[0]->disk.center);
  s.p[0] = v;
  s.n = 1;
  double vv = lengthSquared(v);
  constexpr int kMaxIterations = 128;
  int it = 0;
  for (; it < kMaxIterations; ++it) {
    // Upper bound: a point of the hull is within the radius.
    if (kEarlyExit && vv <= reach * reach) {
      *decision = 1;
      break;
    }
    const Vec3 w = sup(-v);
    const double vw = dot(v, w);
    const double vlen = std::sqrt(vv);
    // Lower bound: the plane through w normal to v separates q by vw / |v|.
    if (kEarlyExit && vw > reach * vlen) {
      *decision = 0;
      break;
    }
    if (vv - vw <= tol * vlen) break;  // duality gap closed
    s.p[s.n++] = w;
    const Vec3 next = closestOnSimplex(s);
    if (s.n == 4) {  // q inside the tetrahedron
      v = {};
      vv = 0.0;
      break;
    }
    const double nextvv = lengthSquared(next);
    if (nextvv >= vv) break;  // no progress: numerically converged
    v = next;
    vv = nextvv;
    if (vv <= touch * touch) break;
  }
  result.distance = vv <= touch * touch ? 0.0 : std::sqrt(vv);
  result.closest = result.distance == 0.0 ? q : q + v;
  result.iterations = it;
  return result;
}

}  // namespace

HullDistance distanceToHull(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q) {
  return runGjk<false>(a, b, q, 0.0, nullptr);
}

bool hullWithin(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q, double radius,
                const Vec3* start) {
  int decision = -1;
  const HullDistance d = runGjk<true>(a, b, q, radius, &decision, start);
  return decision >= 0 ? decision == 1 : d.distance <= radius + kTouchTolerance * scaleOf(a, b, q);
}

}  // namespace vtp
