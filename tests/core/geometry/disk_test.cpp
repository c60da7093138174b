// Direct tests of Disk (disk.h): plane offset, closest points (thesis A.1), the disk-ball
// test (thesis A.2) at its degenerate cases, and the support map.

#include "vtp/geometry/disk.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vtp {
namespace {

constexpr double kEps = 1e-12;

void expectNear(const Vec3& got, const Vec3& want, double tol = kEps) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

// The unit disk in the plane z = 0.
const Disk kUnit{{0, 0, 0}, {0, 0, 1}, 1.0};

TEST(Disk, PlaneOffsetIsSignedAlongTheNormal) {
  EXPECT_DOUBLE_EQ(planeOffset(kUnit, {3, 4, 2}), 2.0);
  EXPECT_DOUBLE_EQ(planeOffset(kUnit, {3, 4, -2}), -2.0);
  const Disk flipped{{0, 0, 1}, {0, 0, -1}, 1.0};
  // n·(p - c) = -1 * (2 - 1) = -1.
  EXPECT_DOUBLE_EQ(planeOffset(flipped, {0, 0, 2}), -1.0);
  expectNear(projectToPlane(kUnit, {3, 4, 2}), {3, 4, 0});
}

TEST(Disk, InPlaneComponentHasNoNormalPart) {
  const Vec3 n = normalized(Vec3{1, 2, 3});
  const Vec3 v = n * 5.0 + Vec3{1e-9, -2e-9, 0};
  EXPECT_NEAR(dot(inPlaneComponent(n, v), n), 0.0, 1e-20);
}

TEST(Disk, ClosestPointOnRimFollowsTheProjection) {
  // p = (3, 4, 2) projects to (3, 4, 0); radial direction (3, 4)/5; rim point (0.6, 0.8, 0).
  expectNear(closestPointOnRim(kUnit, {3, 4, 2}), {0.6, 0.8, 0});
  // A point inside the disk's cylinder still goes to the rim: (0.3, 0.4) -> (0.6, 0.8).
  expectNear(closestPointOnRim(kUnit, {0.3, 0.4, -7}), {0.6, 0.8, 0});
}

TEST(Disk, ClosestPointOnRimOnTheAxisIsSomeRimPoint) {
  // On the axis every rim point is equally close: any returned point must be on the rim.
  const Vec3 p = closestPointOnRim(kUnit, {0, 0, 5});
  EXPECT_NEAR(distance(p, kUnit.center), 1.0, kEps);
  EXPECT_NEAR(p.z, 0.0, kEps);
  // The same for a tilted disk, and stable (the fixed choice is deterministic).
  const Disk tilted{{1, 2, 3}, normalized(Vec3{1, 1, 1}), 2.0};
  const Vec3 q = closestPointOnRim(tilted, tilted.center + tilted.normal * 3.0);
  EXPECT_NEAR(distance(q, tilted.center), 2.0, kEps);
  EXPECT_NEAR(planeOffset(tilted, q), 0.0, kEps);
  EXPECT_EQ(q, closestPointOnRim(tilted, tilted.center + tilted.normal * 3.0));
}

TEST(Disk, ClosestPointOfTheFilledDisk) {
  // Inside the cylinder: straight down. (0.3, 0.4, 2) -> (0.3, 0.4, 0).
  expectNear(closestPoint(kUnit, {0.3, 0.4, 2}), {0.3, 0.4, 0});
  // Outside: the rim point. (3, 4, 2) -> (0.6, 0.8, 0);
  // distance² = 2.4² + 3.2² + 2² = 5.76 + 10.24 + 4 = 20.
  expectNear(closestPoint(kUnit, {3, 4, 2}), {0.6, 0.8, 0});
  EXPECT_NEAR(distance(kUnit, {3, 4, 2}), std::sqrt(20.0), kEps);
  // A point on the boundary is its own closest point.
  expectNear(closestPoint(kUnit, {1, 0, 0}), {1, 0, 0});
  EXPECT_NEAR(distance(kUnit, {1, 0, 0}), 0.0, kEps);
}

TEST(Disk, ZeroRadiusDiskIsItsCenter) {
  const Disk point{{1, 2, 3}, {0, 0, 1}, 0.0};
  expectNear(closestPoint(point, {5, 5, 5}), {1, 2, 3});
  expectNear(support(point, {1, -1, 0.5}), {1, 2, 3});
  // Ball (1, 2, 4) radius 1 touches the point (distance 1); 1e-6 farther it does not.
  EXPECT_TRUE(intersects(point, Ball{{1, 2, 4}, 1.0}));
  EXPECT_FALSE(intersects(point, Ball{{1, 2, 4 + 1e-6}, 1.0}));
}

TEST(Disk, BallTouchingTheFaceCounts) {
  // Ball (0, 0, 2) radius 2: h = 2, cut radius² = 4 - 4 = 0, cut center = disk center.
  EXPECT_TRUE(intersects(kUnit, Ball{{0, 0, 2}, 2.0}));
  EXPECT_TRUE(intersects(kUnit, Ball{{0.5, 0.5, -2}, 2.0}));
  // 1e-6 farther: h > r, the plane is missed.
  EXPECT_FALSE(intersects(kUnit, Ball{{0, 0, 2 + 1e-6}, 2.0}));
}

TEST(Disk, BallTouchingTheRimCounts) {
  // In the plane: ball (2, 0, 0) radius 1 touches the rim at (1, 0, 0);
  // cut radius 1, |cut center - c| = 2 = 1 + 1.
  EXPECT_TRUE(intersects(kUnit, Ball{{2, 0, 0}, 1.0}));
  EXPECT_FALSE(intersects(kUnit, Ball{{2 + 1e-6, 0, 0}, 1.0}));
  // Off the plane (3-4-5): ball (4, 0, 4) radius 5 -> h = 4, cut radius 3, cut center
  // (4, 0, 0) at distance 4 = 1 + 3 from the center: touching at (1, 0, 0).
  EXPECT_TRUE(intersects(kUnit, Ball{{4, 0, 4}, 5.0}));
  EXPECT_FALSE(intersects(kUnit, Ball{{4 + 1e-6, 0, 4}, 5.0}));
}

TEST(Disk, ZeroRadiusBallIsAPoint) {
  EXPECT_TRUE(intersects(kUnit, Ball{{0.5, 0, 0}, 0.0}));  // on the face
  EXPECT_TRUE(intersects(kUnit, Ball{{1, 0, 0}, 0.0}));    // on the rim
  EXPECT_TRUE(intersects(kUnit, Ball{{0.6, 0.8, 0}, 0.0}));
  EXPECT_FALSE(intersects(kUnit, Ball{{0.5, 0, 1e-6}, 0.0}));  // just above the face
  EXPECT_FALSE(intersects(kUnit, Ball{{1 + 1e-6, 0, 0}, 0.0}));
}

TEST(Disk, ContainmentBothWays) {
  // A ball containing the whole disk.
  EXPECT_TRUE(intersects(kUnit, Ball{{0, 0, 0.1}, 10.0}));
  // A small ball inside the disk (centered on the face).
  EXPECT_TRUE(intersects(kUnit, Ball{{0.2, 0.1, 0}, 0.01}));
}

TEST(Disk, MissesWhenThePlaneCutIsBesideTheDisk) {
  // Ball (3, 0, 0.5) radius 1: cut radius sqrt(0.75) = 0.866, reach 1.866 < 3.
  EXPECT_FALSE(intersects(kUnit, Ball{{3, 0, 0.5}, 1.0}));
  // Far away.
  EXPECT_FALSE(intersects(kUnit, Ball{{100, 0, 0}, 1.0}));
}

TEST(Disk, SupportMap) {
  // Direction (1, 1, 0): the rim point (1, 1)/sqrt(2).
  expectNear(support(kUnit, {1, 1, 0}), {std::sqrt(0.5), std::sqrt(0.5), 0});
  // The normal part of the direction does not matter: (1, 0, 5) -> (1, 0, 0).
  expectNear(support(kUnit, {1, 0, 5}), {1, 0, 0});
  // Along the normal every point is extreme: the center.
  expectNear(support(kUnit, {0, 0, 1}), {0, 0, 0});
  expectNear(support(kUnit, {0, 0, -3}), {0, 0, 0});
  // A scaled, shifted disk: center (1, 2, 3), radius 2, direction -x -> (-1, 2, 3).
  const Disk d{{1, 2, 3}, {0, 0, 1}, 2.0};
  expectNear(support(d, {-4, 0, 1}), {-1, 2, 3});
}

}  // namespace
}  // namespace vtp
