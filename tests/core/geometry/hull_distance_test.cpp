// Direct tests of the GJK hull distance (hull_distance.h): support maps of clipped disks,
// hand-computed distances to segments, cylinders, frusta, stadiums and flat cones, the
// documented touch tolerance, and a small local brute-force bracket.

#include "vtp/geometry/hull_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "vtp/geometry/random_cases.h"

namespace vtp {
namespace {

constexpr double kEps = 1e-9;

void expectNear(const Vec3& got, const Vec3& want, double tol = kEps) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

const Disk kUnit{{0, 0, 0}, {0, 0, 1}, 1.0};

// The unit disk cut to x <= offset.
ClippedDisk unitCutAt(double offset) {
  return {kUnit, true, {1, 0, 0}, offset};
}

double dist(const ClippedDisk& a, const ClippedDisk& b, const Vec3& q) {
  return distanceToHull(a, b, q).distance;
}

TEST(ClippedDiskSupport, WholeDiskIsTheDiskSupport) {
  expectNear(support(ClippedDisk::whole(kUnit), {0, 3, 1}), {0, 1, 0});
  expectNear(support(ClippedDisk::point({1, 2, 3}), {5, 0, 0}), {1, 2, 3});
}

TEST(ClippedDiskSupport, CutAwayRimPointGoesToTheChordEnd) {
  // Keep x <= -0.5: chord at x = -0.5 with half length sqrt(1 - 0.25).
  const ClippedDisk piece = unitCutAt(-0.5);
  const double half = std::sqrt(0.75);
  expectNear(support(piece, {-1, 0, 0}), {-1, 0, 0});  // rim point kept
  expectNear(support(piece, {0, -1, 0}), {-0.5, -half, 0});
  expectNear(support(piece, {1, 1, 0}), {-0.5, half, 0});
  // +x: both chord ends are extreme (value -0.5).
  EXPECT_NEAR(support(piece, {1, 0, 0}).x, -0.5, kEps);
  // Along the normal, a point of the piece (here the chord's midpoint).
  const Vec3 up = support(piece, {0, 0, 1});
  EXPECT_LE(up.x, -0.5 + kEps);
  EXPECT_LE(lengthSquared(up), 1.0 + kEps);
}

TEST(ClippedDiskSupport, EmptyOnlyWhenTheHalfPlaneMissesTheDisk) {
  EXPECT_TRUE(unitCutAt(-1.5).empty());
  EXPECT_FALSE(unitCutAt(-1.0).empty());  // a single point x = -1 is left
  EXPECT_FALSE(unitCutAt(0.0).empty());
  EXPECT_FALSE(ClippedDisk::whole(kUnit).empty());
}

TEST(HullDistance, PointPointIsTheSegment) {
  const auto a = ClippedDisk::point({0, 0, 0}), b = ClippedDisk::point({4, 0, 0});
  const HullDistance h = distanceToHull(a, b, {2, 3, 0});
  EXPECT_NEAR(h.distance, 3.0, kEps);
  expectNear(h.closest, {2, 0, 0});
  // Beyond the end: (7, 4, 0) to (4, 0, 0) is 5 (3-4-5).
  EXPECT_NEAR(dist(a, b, {7, 4, 0}), 5.0, kEps);
  // On the segment.
  EXPECT_EQ(dist(a, b, {1, 0, 0}), 0.0);
}

TEST(HullDistance, CoaxialEqualDisksAreACylinder) {
  // Radius 1 at z = 0 and z = 2.
  const auto a = ClippedDisk::whole(kUnit);
  const auto b = ClippedDisk::whole(Disk{{0, 0, 2}, {0, 0, 1}, 1.0});
  const HullDistance inside = distanceToHull(a, b, {0.5, 0, 1});
  EXPECT_EQ(inside.distance, 0.0);
  EXPECT_EQ(inside.closest, (Vec3{0.5, 0, 1}));
  // Beside the wall: 3 - 1 = 2, closest (1, 0, 1).
  const HullDistance side = distanceToHull(a, b, {3, 0, 1});
  EXPECT_NEAR(side.distance, 2.0, kEps);
  expectNear(side.closest, {1, 0, 1});
  // Above the top face: 5 - 2 = 3.
  EXPECT_NEAR(dist(a, b, {0, 0, 5}), 3.0, kEps);
  // Beyond the top rim: (4, 0, 6) - (1, 0, 2) = (3, 0, 4), length 5.
  EXPECT_NEAR(dist(a, b, {4, 0, 6}), 5.0, kEps);
  // The disks' order does not matter.
  EXPECT_NEAR(dist(b, a, {4, 0, 6}), 5.0, kEps);
}

TEST(HullDistance, CoaxialUnequalDisksAreAFrustum) {
  // Radius 1 at z = 0, radius 2 at z = 2. The generator in the xz-plane runs from
  // (1, 0, 0) to (2, 0, 2), direction (1, 0, 2)/sqrt(5). From q = (3, 0, 0):
  // q - (1, 0, 0) = (2, 0, 0), t = 2/5 -> foot (1.4, 0, 0.8), distance
  // |(1.6, 0, -0.8)| = sqrt(3.2) (less than 2 to the bottom rim).
  const auto a = ClippedDisk::whole(kUnit);
  const auto b = ClippedDisk::whole(Disk{{0, 0, 2}, {0, 0, 1}, 2.0});
  const HullDistance h = distanceToHull(a, b, {3, 0, 0});
  EXPECT_NEAR(h.distance, std::sqrt(3.2), kEps);
  expectNear(h.closest, {1.4, 0, 0.8});
}

TEST(HullDistance, CoplanarDisksAreAStadium) {
  const auto a = ClippedDisk::whole(kUnit);
  const auto b = ClippedDisk::whole(Disk{{3, 0, 0}, {0, 0, 1}, 1.0});
  EXPECT_NEAR(dist(a, b, {1.5, 2, 0}), 1.0, kEps);  // beside the flat side y = 1
  EXPECT_NEAR(dist(a, b, {1.5, 0, 1}), 1.0, kEps);  // above the flat hull
  EXPECT_EQ(dist(a, b, {1.5, 0.5, 0}), 0.0);        // in the waist
  EXPECT_NEAR(dist(a, b, {6, 0, 0}), 2.0, kEps);    // beyond the far cap
  // Opposite normals describe the same disks.
  const auto bFlipped = ClippedDisk::whole(Disk{{3, 0, 0}, {0, 0, -1}, 1.0});
  EXPECT_NEAR(dist(a, bFlipped, {1.5, 2, 0}), 1.0, kEps);
}

TEST(HullDistance, CoincidentDisksAreTheDisk) {
  const auto a = ClippedDisk::whole(kUnit);
  EXPECT_NEAR(dist(a, a, {0, 0, 2}), 2.0, kEps);
  EXPECT_NEAR(dist(a, a, {3, 0, 0}), 2.0, kEps);
  EXPECT_EQ(dist(a, a, {0.3, 0.3, 0}), 0.0);
}

TEST(HullDistance, ApexOnTheDiskPlaneIsFlat) {
  // conv({(2, 0, 0)} ∪ unit disk) lies in z = 0: from (1.5, 0, 1) straight down is 1.
  const auto apex = ClippedDisk::point({2, 0, 0});
  const auto base = ClippedDisk::whole(kUnit);
  EXPECT_NEAR(dist(apex, base, {1.5, 0, 1}), 1.0, kEps);
  EXPECT_NEAR(dist(apex, base, {0, 0, -1}), 1.0, kEps);
  EXPECT_NEAR(dist(apex, base, {3, 0, 0}), 1.0, kEps);
  // Apex on the rim: the hull is the disk itself.
  const auto rimApex = ClippedDisk::point({1, 0, 0});
  EXPECT_NEAR(dist(rimApex, base, {2, 0, 0}), 1.0, kEps);
  EXPECT_NEAR(dist(rimApex, base, {0, 0, 3}), 3.0, kEps);
}

TEST(HullDistance, EmptyPiecesAreLeftOut) {
  const auto empty = unitCutAt(-2.0);
  ASSERT_TRUE(empty.empty());
  EXPECT_NEAR(dist(empty, ClippedDisk::point({0, 0, 5}), {0, 0, 0}), 5.0, kEps);
  EXPECT_NEAR(dist(ClippedDisk::point({0, 0, 5}), empty, {0, 0, 0}), 5.0, kEps);
  EXPECT_EQ(dist(empty, empty, {0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(HullDistance, ClippedPieces) {
  // Half-disk x <= 0 with a point at its own center: the half-disk.
  const auto half = unitCutAt(0.0);
  const auto center = ClippedDisk::point({0, 0, 0});
  EXPECT_NEAR(dist(half, center, {1, 0, 0}), 1.0, kEps);  // closest (0, 0, 0)
  // (0.5, 2, 0) to the chord end (0, 1, 0): sqrt(0.25 + 1).
  EXPECT_NEAR(dist(half, center, {0.5, 2, 0}), std::sqrt(1.25), kEps);
  EXPECT_NEAR(dist(half, center, {-2, 0, 0}), 1.0, kEps);
  EXPECT_EQ(dist(half, center, {-0.5, 0.1, 0}), 0.0);
}

TEST(HullDistance, TouchToleranceIsDocumented) {
  // Below kTouchTolerance s (s = 1 here) the distance is reported as 0.
  const auto a = ClippedDisk::whole(kUnit);
  EXPECT_EQ(dist(a, a, {0, 0, 1e-8}), 0.0);
  // Above it, the distance is accurate to kHullTolerance s.
  EXPECT_NEAR(dist(a, a, {0, 0, 1e-5}), 1e-5, 1e-10);
  EXPECT_NEAR(dist(a, a, {0, 0, 1e-6}), 1e-6, 1e-10);
}

TEST(HullWithin, TangentBallCountsAndOneMicronFartherDoesNot) {
  // Segment (0,0,0)-(4,0,0), q = (2, 1, 0) at distance 1. Scale s = sqrt(5), so the
  // touch tolerance 1e-7 s = 2.2e-7 is below the 1e-6 margins.
  const auto a = ClippedDisk::point({0, 0, 0}), b = ClippedDisk::point({4, 0, 0});
  EXPECT_TRUE(hullWithin(a, b, {2, 1, 0}, 1.0));
  EXPECT_TRUE(hullWithin(a, b, {2, 1, 0}, 1.0 + 1e-6));
  EXPECT_FALSE(hullWithin(a, b, {2, 1, 0}, 1.0 - 1e-6));
  EXPECT_FALSE(hullWithin(a, b, {2, 1 + 1e-6, 0}, 1.0));
  // Within the documented tolerance it still counts as touching.
  EXPECT_TRUE(hullWithin(a, b, {2, 1, 0}, 1.0 - 1e-8));
  // Zero radius: the point itself.
  EXPECT_TRUE(hullWithin(a, b, {3, 0, 0}, 0.0));
  EXPECT_FALSE(hullWithin(a, b, {3, 1e-6, 0}, 0.0));
  // Far away.
  EXPECT_FALSE(hullWithin(a, b, {100, 100, 0}, 1.0));
}

TEST(HullWithin, CylinderWallAndFace) {
  const auto a = ClippedDisk::whole(kUnit);
  const auto b = ClippedDisk::whole(Disk{{0, 0, 2}, {0, 0, 1}, 1.0});
  EXPECT_TRUE(hullWithin(a, b, {2, 0, 1}, 1.0));          // touches the wall
  EXPECT_FALSE(hullWithin(a, b, {2, 0, 1}, 1.0 - 1e-6));  // 1e-6 short
  EXPECT_TRUE(hullWithin(a, b, {0, 0, 3}, 1.0));          // touches the top face
  EXPECT_FALSE(hullWithin(a, b, {0, 0, 3 + 1e-6}, 1.0));
  EXPECT_TRUE(hullWithin(a, b, {0, 0, 1}, 0.0));    // inside, zero radius
  EXPECT_TRUE(hullWithin(a, b, {0, 0, 1}, 100.0));  // ball contains the volume
}

// --- A local brute-force bracket for conv(D1 ∪ D2) of whole disks. ---
//
// Lower bound: for every unit u, dist(q, V) >= u·q - h(u), with the exact support function
// h(u) = max_i (u·c_i + r_i |u - (u·n_i) n_i|). Upper bound: the hull's boundary consists
// of the two faces and segments between rim points, all inside V, so the distance to any
// of them (rims sampled) bounds the distance from above.

double supportFunction(const Disk& d, const Vec3& u) {
  const Vec3 inPlane = u - d.normal * dot(u, d.normal);
  return dot(u, d.center) + d.radius * length(inPlane);
}

double lowerBound(const Disk& a, const Disk& b, const Vec3& q) {
  constexpr int kDirections = 6000;
  double best = 0.0;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kDirections;
    const double s = std::sqrt(1.0 - z * z);
    const Vec3 u{s * std::cos(golden * i), s * std::sin(golden * i), z};
    best = std::max(best, dot(u, q) - std::max(supportFunction(a, u), supportFunction(b, u)));
  }
  return best;
}

double pointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return length(p - (a + d * t));
}

double pointDiskDistance(const Disk& d, const Vec3& p) {
  const double h = dot(p - d.center, d.normal);
  const Vec3 radial = (p - d.center) - d.normal * h;
  const double out = std::max(0.0, length(radial) - d.radius);
  return std::sqrt(h * h + out * out);
}

std::vector<Vec3> rim(const Disk& d, int n) {
  Vec3 e1 = cross(d.normal, Vec3{1, 0, 0});
  if (length(e1) < 0.5) e1 = cross(d.normal, Vec3{0, 1, 0});
  e1 = normalized(e1);
  const Vec3 e2 = cross(d.normal, e1);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    pts.push_back(d.center + (e1 * std::cos(t) + e2 * std::sin(t)) * d.radius);
  }
  return pts;
}

double upperBound(const Disk& a, const Disk& b, const Vec3& q) {
  constexpr int kRim = 360;
  double best = std::min(pointDiskDistance(a, q), pointDiskDistance(b, q));
  const auto ra = rim(a, kRim), rb = rim(b, kRim);
  for (const Vec3& x : ra) {
    for (const Vec3& y : rb)
      best = std::min(best, pointSegmentDistance(q, x, y));
  }
  return best;
}

TEST(HullDistance, WithinALocalBruteForceBracket) {
  Rng rng(20240601);
  int judged = 0;
  for (int i = 0; i < 60; ++i) {
    const Disk a{rng.inBall(1.0), rng.unitVector(), rng.uniform(0.0, 1.0)};
    const Disk b{rng.inBall(1.0), rng.unitVector(), rng.uniform(0.0, 1.0)};
    const Vec3 q = rng.inBall(3.0);
    const double got = dist(ClippedDisk::whole(a), ClippedDisk::whole(b), q);
    const double lo = lowerBound(a, b, q), hi = upperBound(a, b, q);
    EXPECT_GE(got, lo - 1e-9) << "case " << i;
    // A point inside has a positive distance to the sampled boundary but distance 0.
    if (lo > 0.0) {
      ++judged;
      EXPECT_LE(got, hi + 1e-9) << "case " << i;
      EXPECT_LT(hi - lo, 0.02) << "case " << i << ": the bracket itself is too loose";
    }
  }
  EXPECT_GT(judged, 30);
}

TEST(HullDistance, PointsBetweenTheDisksAreInside) {
  // Convex combinations of a point of D1 and a point of D2 lie in V.
  Rng rng(77);
  for (int i = 0; i < 200; ++i) {
    const Disk a{rng.inBall(1.0), rng.unitVector(), rng.uniform(0.05, 1.0)};
    const Disk b{rng.inBall(1.0), rng.unitVector(), rng.uniform(0.05, 1.0)};
    // A point of each disk at 0.9 of the radius, then a point between them.
    auto onDisk = [&rng](const Disk& d) {
      const Vec3 u = normalized(cross(d.normal, rng.unitVector()));
      return d.center + u * (0.9 * d.radius * rng.uniform());
    };
    const Vec3 q = lerp(onDisk(a), onDisk(b), rng.uniform());
    EXPECT_EQ(dist(ClippedDisk::whole(a), ClippedDisk::whole(b), q), 0.0) << "case " << i;
    EXPECT_TRUE(hullWithin(ClippedDisk::whole(a), ClippedDisk::whole(b), q, 0.0)) << "case " << i;
  }
}

}  // namespace
}  // namespace vtp
