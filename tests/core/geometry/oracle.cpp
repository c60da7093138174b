#include "oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace vtp::oracle {

namespace {

constexpr double kPi = std::numbers::pi;

// A piece in its own 2D frame: y = (y1, y2) -> center + y1 e1 + y2 e2; clip g·y <= h.
struct Piece2 {
  Vec3 c, e1, e2;
  double r = 0.0;
  bool clipped = false;
  double g1 = 0.0, g2 = 0.0, h = 0.0;
  bool empty = false;
};

Piece2 toFrame(const ClippedDisk& p) {
  Piece2 f;
  f.c = p.disk.center;
  f.r = p.disk.radius;
  const Vec3 n = p.disk.normal;
  // A helper axis least aligned with n, then Gram-Schmidt.
  Vec3 t =
      std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : (std::abs(n.y) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  f.e1 = normalized(t - n * dot(t, n));
  f.e2 = cross(n, f.e1);
  if (p.clipped && p.clipOffset < f.r) {
    f.clipped = true;
    f.g1 = dot(p.clipDir, f.e1);
    f.g2 = dot(p.clipDir, f.e2);
    const double gl = std::hypot(f.g1, f.g2);
    f.g1 /= gl;
    f.g2 /= gl;
    f.h = p.clipOffset;
    f.empty = p.clipOffset < -f.r;
  }
  return f;
}

Vec3 at(const Piece2& f, double y1, double y2) {
  return f.c + f.e1 * y1 + f.e2 * y2;
}

// Support function h(u) = max over the piece of u·x, by rim angle and chord ends.
double supportValue(const Piece2& f, const Vec3& u) {
  if (f.r <= 0.0) return dot(u, f.c);
  const double a1 = dot(u, f.e1), a2 = dot(u, f.e2);
  const double theta = std::atan2(a2, a1);
  const double y1 = f.r * std::cos(theta), y2 = f.r * std::sin(theta);
  if (!f.clipped || f.g1 * y1 + f.g2 * y2 <= f.h) return dot(u, f.c) + a1 * y1 + a2 * y2;
  const double w = std::sqrt(std::max(0.0, f.r * f.r - f.h * f.h));
  const double m1 = f.h * f.g1, m2 = f.h * f.g2;  // chord midpoint
  const double p1 = -f.g2, p2 = f.g1;             // along the chord
  const double v1 = a1 * (m1 + w * p1) + a2 * (m2 + w * p2);
  const double v2 = a1 * (m1 - w * p1) + a2 * (m2 - w * p2);
  return dot(u, f.c) + std::max(v1, v2);
}

// Boundary point at parameter s in [0, 1): rim arc, then the chord.
Vec3 boundary(const Piece2& f, double s) {
  s -= std::floor(s);
  if (f.r <= 0.0) return f.c;
  if (!f.clipped) {
    const double th = 2.0 * kPi * s;
    return at(f, f.r * std::cos(th), f.r * std::sin(th));
  }
  const double alpha = std::acos(std::clamp(f.h / f.r, -1.0, 1.0));
  const double phi = std::atan2(f.g2, f.g1);
  const double arc = f.r * (2.0 * kPi - 2.0 * alpha), chord = 2.0 * f.r * std::sin(alpha);
  const double len = s * (arc + chord);
  if (len < arc) {
    const double th = phi + alpha + len / f.r;
    return at(f, f.r * std::cos(th), f.r * std::sin(th));
  }
  const double t = (len - arc) / std::max(chord, 1e-300);  // from angle phi - alpha to phi + alpha
  const double thA = phi - alpha, thB = phi + alpha;
  const double y1 = f.r * ((1 - t) * std::cos(thA) + t * std::cos(thB));
  const double y2 = f.r * ((1 - t) * std::sin(thA) + t * std::sin(thB));
  return at(f, y1, y2);
}

Vec3 closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& q) {
  const Vec3 d = b - a;
  const double l2 = lengthSquared(d);
  const double t = l2 > 0.0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
  return a + d * t;
}

double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& q) {
  return length(closestOnSegment(a, b, q) - q);
}

// Distance from q to the piece itself (a planar convex set), closed form.
double pieceDistance(const Piece2& f, const Vec3& q, Vec3* closest) {
  const Vec3 rel = q - f.c;
  const double y1 = dot(rel, f.e1), y2 = dot(rel, f.e2);
  const double off = dot(rel, cross(f.e1, f.e2));
  *closest = f.c;
  if (f.r <= 0.0) return length(rel);
  const bool inDisk = y1 * y1 + y2 * y2 <= f.r * f.r;
  const bool inClip = !f.clipped || f.g1 * y1 + f.g2 * y2 <= f.h;
  if (inDisk && inClip) {
    *closest = at(f, y1, y2);
    return std::abs(off);
  }
  // Closest on the boundary: the rim arc (radial direction, if on the arc) and the chord.
  double best = std::numeric_limits<double>::infinity();
  const double th = std::atan2(y2, y1);
  const double c1 = f.r * std::cos(th), c2 = f.r * std::sin(th);
  if (!f.clipped || f.g1 * c1 + f.g2 * c2 <= f.h) {
    best = length(at(f, c1, c2) - q);
    *closest = at(f, c1, c2);
  }
  if (f.clipped) {
    const double alpha = std::acos(std::clamp(f.h / f.r, -1.0, 1.0));
    const double phi = std::atan2(f.g2, f.g1);
    const Vec3 ea = at(f, f.r * std::cos(phi - alpha), f.r * std::sin(phi - alpha));
    const Vec3 eb = at(f, f.r * std::cos(phi + alpha), f.r * std::sin(phi + alpha));
    if (segmentDistance(ea, eb, q) < best) {
      best = segmentDistance(ea, eb, q);
      *closest = closestOnSegment(ea, eb, q);
    }
  }
  return best;
}

// Signed 2D distance of in-plane coordinates y from the piece's boundary (negative inside).
double signedDistance2(const Piece2& f, double y1, double y2) {
  double sd = std::hypot(y1, y2) - f.r;
  if (f.clipped) sd = std::max(sd, f.g1 * y1 + f.g2 * y2 - f.h);
  return sd;
}

// The line from a point a of `from` through q meets the plane of `to` at p = a + s (q - a).
// With s >= 1, the hull point (1 - 1/s) a + (1/s) b* (b* the point of `to` nearest p) lies
// within dist(p, to) / s of q. Searches a over `from` (grid, then zoom) and returns that
// bound; *inside is set when some a, b strictly inside their pieces (by margin) hold q.
double lineCertificate(const Piece2& from, const Piece2& to, const Vec3& q, double margin,
                       bool* inside) {
  const Vec3 nTo = cross(to.e1, to.e2);
  auto evaluate = [&](double y1, double y2, bool* strict) {
    *strict = false;
    if (from.r > 0.0 && signedDistance2(from, y1, y2) > 0.0) {
      return std::numeric_limits<double>::infinity();
    }
    const Vec3 a = from.r > 0.0 ? at(from, y1, y2) : from.c;
    const double denom = dot(nTo, q - a);
    if (std::abs(denom) < 1e-300) return std::numeric_limits<double>::infinity();
    const double sParam = dot(nTo, to.c - a) / denom;
    if (!(sParam >= 1.0)) return std::numeric_limits<double>::infinity();
    const Vec3 p = a + (q - a) * sParam;
    const double z1 = dot(p - to.c, to.e1), z2 = dot(p - to.c, to.e2);
    const double sd = to.r > 0.0 ? signedDistance2(to, z1, z2) : length(p - to.c);
    const bool aStrict = from.r <= 0.0 || signedDistance2(from, y1, y2) < -margin;
    *strict = to.r > 0.0 && sd < -margin && aStrict && sParam > 1.0 + margin &&
              (1.0 - 1.0 / sParam) > margin;
    if (sd <= 0.0) return 0.0;
    Vec3 nearest;
    return pieceDistance(to, p, &nearest) / sParam;  // p is in to's plane: distance to the piece
  };
  double best = std::numeric_limits<double>::infinity(), b1 = 0.0, b2 = 0.0;
  const int grid = from.r > 0.0 ? 20 : 1;
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      const double y1 = from.r * (2.0 * (i + 0.5) / grid - 1.0);
      const double y2 = from.r * (2.0 * (j + 0.5) / grid - 1.0);
      bool st = false;
      const double v = evaluate(y1, y2, &st);
      if (st) *inside = true;
      if (v < best) {
        best = v;
        b1 = y1;
        b2 = y2;
      }
    }
  }
  if (from.r <= 0.0 || !std::isfinite(best)) return best;
  double w = from.r / grid;
  for (int round = 0; round < 80 && w > 1e-13 * from.r; ++round) {
    bool improved = false;
    const double c1 = b1, c2 = b2;
    for (int i = -2; i <= 2; ++i) {
      for (int j = -2; j <= 2; ++j) {
        bool st = false;
        const double v = evaluate(c1 + i * w / 2.0, c2 + j * w / 2.0, &st);
        if (st) *inside = true;
        if (v < best) {
          best = v;
          b1 = c1 + i * w / 2.0;
          b2 = c2 + j * w / 2.0;
          improved = true;
        }
      }
    }
    if (!improved) w *= 0.45;
  }
  return best;
}

const std::vector<Vec3>& fibonacciDirections() {
  static const std::vector<Vec3> dirs = [] {
    constexpr int kCount = 700;
    std::vector<Vec3> out;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kCount; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / kCount;
      const double s = std::sqrt(1.0 - z * z);
      out.push_back({s * std::cos(golden * i), s * std::sin(golden * i), z});
    }
    return out;
  }();
  return dirs;
}

}  // namespace

Bracket hullDistance(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q,
                     const double* decideRadius, double band) {
  std::vector<Piece2> pieces;
  for (const ClippedDisk* p : {&a, &b}) {
    Piece2 f = toFrame(*p);
    if (!f.empty) pieces.push_back(f);
  }
  Bracket br;
  if (pieces.empty()) {
    br.lower = br.upper = std::numeric_limits<double>::infinity();
    return br;
  }
  auto dual = [&](const Vec3& u) {
    double h = -std::numeric_limits<double>::infinity();
    for (const Piece2& f : pieces)
      h = std::max(h, supportValue(f, u));
    return dot(u, q) - h;
  };

  // Upper bound: the pieces themselves, and segments between boundary points.
  double up = std::numeric_limits<double>::infinity();
  Vec3 upPoint = q;
  for (const Piece2& f : pieces) {
    Vec3 x;
    const double d = pieceDistance(f, q, &x);
    if (d < up) {
      up = d;
      upPoint = x;
    }
  }

  // Cheap decisions when asked about one radius: every piece lies in its bounding ball
  // (center plus radius), so their union's hull lies in the ball around their midpoint.
  if (decideRadius) {
    Vec3 mid;
    for (const Piece2& f : pieces)
      mid += f.c * (1.0 / pieces.size());
    double reach = 0.0;
    for (const Piece2& f : pieces)
      reach = std::max(reach, length(f.c - mid) + f.r);
    const double far = length(q - mid) - reach;
    if (far > *decideRadius + band || up <= *decideRadius - band) {
      br.lower = far;  // <= distance to the bounding ball <= distance to the hull
      br.upper = up;
      return br;
    }
  }
  if (pieces.size() == 2) {
    constexpr int kGrid = 48;
    double bestS = 0.0, bestT = 0.0, bestD = std::numeric_limits<double>::infinity();
    std::vector<Vec3> pa(kGrid), pb(kGrid);
    for (int i = 0; i < kGrid; ++i) {
      pa[i] = boundary(pieces[0], double(i) / kGrid);
      pb[i] = boundary(pieces[1], double(i) / kGrid);
    }
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const double d = segmentDistance(pa[i], pb[j], q);
        if (d < bestD) {
          bestD = d;
          bestS = double(i) / kGrid;
          bestT = double(j) / kGrid;
        }
      }
    }
    double w = 1.0 / kGrid;
    for (int round = 0; round < 60 && w > 1e-14; ++round) {
      bool improved = false;
      const double s0 = bestS, t0 = bestT;
      for (int i = -3; i <= 3; ++i) {
        for (int j = -3; j <= 3; ++j) {
          const double s = s0 + i * w / 3.0, t = t0 + j * w / 3.0;
          const double d = segmentDistance(boundary(pieces[0], s), boundary(pieces[1], t), q);
          if (d < bestD) {
            bestD = d;
            bestS = s;
            bestT = t;
            improved = true;
          }
        }
      }
      if (!improved) w *= 0.4;
    }
    if (bestD < up) {
      up = bestD;
      upPoint = closestOnSegment(boundary(pieces[0], bestS), boundary(pieces[1], bestT), q);
    }
  }
  // Lower bound: best Fibonacci direction, then zoom with shrinking perturbations.
  Vec3 bestU;
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec3& u : fibonacciDirections()) {
    const double v = dual(u);
    if (v > best) {
      best = v;
      bestU = u;
    }
  }
  // The directions between q and the primal's best point are near-optimal: q - x when q
  // is outside, x - q (the outward normal at the nearest boundary point) when inside.
  if (length(q - upPoint) > 0.0) {
    for (const Vec3& u : {normalized(q - upPoint), normalized(upPoint - q)}) {
      if (dual(u) > best) {
        best = dual(u);
        bestU = u;
      }
    }
  }
  double step = 0.12;
  for (int round = 0; round < 200; ++round) {
    const Vec3 e1 = normalized(anyPerpendicular(bestU));
    const Vec3 e2 = cross(bestU, e1);
    bool improved = false;
    for (int i = -2; i <= 2; ++i) {
      for (int j = -2; j <= 2; ++j) {
        if (i == 0 && j == 0) continue;
        const Vec3 u = normalized(bestU + e1 * (i * step) + e2 * (j * step));
        const double v = dual(u);
        if (v > best) {
          best = v;
          bestU = u;
          improved = true;
        }
      }
    }
    if (!improved) step *= 0.45;
    if (step < 1e-13) break;
  }
  br.lower = best;

  // Upper bound and inside certificate from lines through q joining the two pieces.
  if (pieces.size() == 2) {
    constexpr double kMargin = 1e-9;
    up = std::min(up, lineCertificate(pieces[0], pieces[1], q, kMargin, &br.inside));
    up = std::min(up, lineCertificate(pieces[1], pieces[0], q, kMargin, &br.inside));
  }
  if (br.inside) up = 0.0;
  br.upper = up;
  return br;
}

int verdict(const Bracket& br, double r, double band) {
  if (br.lower > r + band) return 0;
  if (br.upper <= r - band) return 1;
  // Certified inside, and the dual puts q deeper than the band (for inside points the
  // dual's maximum is minus the depth).
  if (br.inside && br.lower < -band) return 1;
  return -1;
}

}  // namespace vtp::oracle
