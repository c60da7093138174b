#include "vtp/geometry/random_cases.h"

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "vtp/geometry/hull_distance.h"

namespace vtp {

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Vec3 Rng::unitVector() {
  const double z = uniform(-1.0, 1.0);
  const double phi = uniform(0.0, 2.0 * std::numbers::pi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

Vec3 Rng::inBall(double radius) {
  return unitVector() * (radius * std::cbrt(uniform()));
}

int Rng::below(int n) {
  return static_cast<int>(uniform() * n);
}

namespace {

// A tiny signed offset spanning many magnitudes: +-10^[-9, -3] times scale.
double tinyOffset(Rng& rng, double scale) {
  const double mag = std::pow(10.0, rng.uniform(-9.0, -3.0)) * scale;
  return rng.uniform() < 0.5 ? -mag : mag;
}

// Intersection circle of sphere (0, R) with sphere (center, r); the normal points to it.
Disk sphereCut(double bigR, const Vec3& center, double r) {
  const double d = length(center);
  const double x = (d * d + bigR * bigR - r * r) / (2.0 * d);
  const Vec3 n = center / d;
  return {n * x, n, std::sqrt(std::max(0.0, bigR * bigR - x * x))};
}

// A sphere overlapping the unit-free parent (0, bigR) without either containing the
// other's center (the roadmap's rule), as (center, radius).
Ball neighbourSphere(Rng& rng, double bigR) {
  const double r = rng.uniform(0.3, 1.6) * bigR;
  const double lo = std::max(bigR, r), hi = bigR + r;
  const double d = lo + (hi - lo) * rng.uniform(0.02, 0.98);
  return {rng.unitVector() * d, r};
}

struct Pieces {
  ClippedDisk a, b;
  double scale = 1.0;
};

// A point on the boundary of conv(a ∪ b) with outward unit normal u.
Vec3 boundaryPoint(const Pieces& p, const Vec3& u) {
  const Vec3 sa = support(p.a, u), sb = support(p.b, u);
  return dot(sa, u) >= dot(sb, u) ? sa : sb;
}

// Places the obstacle ball in one of several constellations relative to the pieces.
Ball placeBall(Rng& rng, const Pieces& p, const Ball& bound, const std::optional<Vec3>& crossing) {
  const double s = p.scale;
  switch (rng.below(6)) {
    case 0:  // anywhere near the volume
      return {bound.center + rng.inBall(bound.radius * 1.4), rng.uniform(0.0, 0.6) * s};
    case 1:
    case 2: {  // within 1e-9 to 1e-3 of touching: distance r + delta from the volume
      const Vec3 u = rng.unitVector();
      const double r = rng.uniform() < 0.15 ? 0.0 : rng.uniform(0.0, 0.8) * s;
      return {boundaryPoint(p, u) + u * (r + tinyOffset(rng, s)), r};
    }
    case 3:  // center inside the volume
      return {lerp(support(p.a, rng.unitVector()), support(p.b, rng.unitVector()), rng.uniform()),
              rng.uniform(0.0, 0.3) * s};
    case 4:  // near the crossing line of overlapping disks (or the axis otherwise)
      if (crossing) return {*crossing + rng.inBall(0.1 * s), rng.uniform(0.0, 0.1) * s};
      return {lerp(p.a.disk.center, p.b.disk.center, rng.uniform(-0.2, 1.2)) + rng.inBall(0.3 * s),
              rng.uniform(0.0, 0.3) * s};
    default:  // zero radius, anywhere
      return {bound.center + rng.inBall(bound.radius * 1.2), 0.0};
  }
}

Disk randomDisk(Rng& rng, double spread) {
  return {rng.inBall(spread), rng.unitVector(), rng.uniform(0.05, 1.0)};
}

// Two disks whose planes cross in a line that both disks meet, with overlapping chords.
std::pair<Disk, Disk> crossingDisks(Rng& rng, Vec3* crossing) {
  const Vec3 u = rng.unitVector();
  const Vec3 p0 = rng.inBall(0.5);
  const Vec3 w1 = normalized(cross(u, rng.unitVector()));
  const Vec3 w2 = normalized(cross(u, rng.unitVector()));
  const double r1 = rng.uniform(0.2, 1.0), r2 = rng.uniform(0.2, 1.0);
  // Centers off the line by less than the radius, along the line by a shared window.
  const double t = rng.uniform(-0.3, 0.3);
  const Disk a{p0 + w1 * rng.uniform(-0.95, 0.95) * r1, normalized(cross(u, w1)), r1};
  const Disk b{p0 + u * t + w2 * rng.uniform(-0.95, 0.95) * r2, normalized(cross(u, w2)), r2};
  *crossing = p0 + u * (t * 0.5);
  return {a, b};
}

}  // namespace

PredicateCase randomCase(std::uint64_t seed, std::optional<CaseKind> kind) {
  Rng rng(seed);
  PredicateCase c;
  c.id = std::to_string(seed);
  c.id.insert(c.id.begin(), 'r');
  if (kind) {
    c.kind = *kind;
  } else {
    constexpr CaseKind kMix[] = {CaseKind::PointPoint,   CaseKind::PointCircle,
                                 CaseKind::PointCircle,  CaseKind::CircleCircle,
                                 CaseKind::CircleCircle, CaseKind::CircleCircle,
                                 CaseKind::CircleCircle};
    c.kind = kMix[rng.below(7)];
  }

  if (c.kind == CaseKind::SegmentFrustum) {
    c.pointA = rng.inBall(3.0);
    c.pointB = rng.uniform() < 0.05 ? c.pointA : rng.inBall(3.0);
    c.focus = rng.inBall(3.0) + Vec3{0, 0, 4};
    const int n = 1 + rng.below(5);
    for (int i = 0; i < n; ++i) {
      // Between the focus and the segment, sometimes around the focus (no cone).
      const Vec3 target = lerp(c.pointA, c.pointB, rng.uniform());
      const Vec3 at =
          rng.uniform() < 0.1 ? *c.focus : lerp(*c.focus, target, rng.uniform(0.1, 0.9));
      c.balls.push_back({at + rng.inBall(0.5), rng.uniform(0.05, 1.0)});
    }
    return c;
  }

  const double bigR = 1.0;
  Pieces p;
  std::optional<Vec3> crossing;
  const int shape = rng.below(6);
  if (c.kind == CaseKind::PointPoint) {
    c.pointA = rng.inBall(1.0);
    c.pointB = rng.uniform() < 0.05 ? c.pointA : rng.inBall(1.0);
    p = {ClippedDisk::point(c.pointA), ClippedDisk::point(c.pointB), 1.0};
  } else if (c.kind == CaseKind::PointCircle) {
    if (shape < 3) {  // roadmap-like: apex inside the parent, disk cut by a neighbour
      const Ball n = neighbourSphere(rng, bigR);
      c.diskB = sphereCut(bigR, n.center, n.radius);
      c.pointA = rng.inBall(bigR * 0.95);
      c.parent = Ball{{}, bigR};
    } else {
      c.diskB = randomDisk(rng, 1.0);
      c.pointA =
          shape == 5 ? c.diskB.center + c.diskB.normal * tinyOffset(rng, 1.0) : rng.inBall(1.5);
    }
    p = {ClippedDisk::point(c.pointA), ClippedDisk::whole(c.diskB), 1.0};
  } else {
    if (shape < 2) {  // roadmap-like: two neighbours of the parent sphere
      Ball n1 = neighbourSphere(rng, bigR), n2 = neighbourSphere(rng, bigR);
      for (int tries = 0; tries < 16; ++tries) {
        const double d = distance(n1.center, n2.center);
        if (d > std::max(n1.radius, n2.radius)) break;
        n2 = neighbourSphere(rng, bigR);
      }
      c.diskA = sphereCut(bigR, n1.center, n1.radius);
      c.diskB = sphereCut(bigR, n2.center, n2.radius);
      c.parent = Ball{{}, bigR};
    } else if (shape == 2) {
      c.diskA = randomDisk(rng, 1.0);
      c.diskB = randomDisk(rng, 1.0);
    } else if (shape == 3) {  // almost parallel, sometimes exactly parallel or coplanar
      c.diskA = randomDisk(rng, 1.0);
      c.diskB = randomDisk(rng, 1.0);
      const double eps = rng.uniform() < 0.2 ? 0.0 : std::pow(10.0, rng.uniform(-12.0, -2.0));
      c.diskB.normal = normalized(c.diskA.normal + rng.unitVector() * eps);
      if (rng.uniform() < 0.4) {
        c.diskB.center = projectToPlane(c.diskA, c.diskB.center) +
                         c.diskA.normal * (rng.uniform() < 0.5 ? 0.0 : tinyOffset(rng, 1.0));
      }
    } else {  // overlapping by construction, with the crossing line known
      Vec3 x;
      std::tie(c.diskA, c.diskB) = crossingDisks(rng, &x);
      crossing = x;
    }
    p = {ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB), 1.0};
  }

  const Ball bound = boundingBall(connectionOf(c));
  c.ball = placeBall(rng, p, bound, crossing);
  if (!c.parent && rng.uniform() < 0.5) {
    c.parent = Ball{bound.center + rng.inBall(0.2), bound.radius * rng.uniform(1.0, 1.3)};
  }
  if (rng.uniform() < 0.25) c.focus = bound.center + rng.unitVector() * (bound.radius * 3.0);
  return c;
}

}  // namespace vtp
