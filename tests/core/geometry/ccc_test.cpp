// Direct tests of the circle-to-circle connection (ccc.h, thesis 3.4, SPEC 3.1):
// overlapping(), the regions of a concrete crossing constellation, the exact hull and
// regions-1-and-3 tests, gap(), and the thesis's 8 steps, each constructed to decide.

#include "vtp/geometry/ccc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vtp/geometry/random_cases.h"

namespace vtp {
namespace {

constexpr double kEps = 1e-9;

// Cylinder: unit disks at z = 0 and z = 2 on the z axis (parallel planes, one region).
const Ccc kCylinder{{{0, 0, 0}, {0, 0, 1}, 1.0}, {{0, 0, 2}, {0, 0, 1}, 1.0}};
// Frustum: radius 1 at z = 0, radius 2 at z = 2. Generator (1,0,0) -> (2,0,2).
const Ccc kFrustum{{{0, 0, 0}, {0, 0, 1}, 1.0}, {{0, 0, 2}, {0, 0, 1}, 2.0}};

// Crossing constellation: D1 in the plane y = 0 (normal +y) centered (0.5, 0, 0), D2 in
// the plane x = 0 (normal +x) centered (0, 0.5, 0), both radius 1. Each meets the z axis
// (the planes' common line) at distance 0.5 from its center, in the chord
// z in [-sqrt(0.75), sqrt(0.75)]: the chords coincide, the disks overlap.
// m = (0.25, 0.25, 0): s1 = y = 0.25 > 0, s2 = x = 0.25 > 0, so
//   region 1: x >= 0, y >= 0;  region 3: x <= 0, y <= 0;
//   region 2: y < 0, x >= 0 (behind D1);  region 4: x < 0, y >= 0 (behind D2).
// A point (x, y, 0) with x, y of any sign is in V when it is (1 - t)(a, 0) + t(0, b) with
// a, b in [-0.5, 1.5].
const Ccc kCross{{{0.5, 0, 0}, {0, 1, 0}, 1.0}, {{0, 0.5, 0}, {1, 0, 0}, 1.0}};
const Vec3 kInRegion1{0.3, 0.3, 0};    // midpoint of (0.6, 0, 0) and (0, 0.6, 0)
const Vec3 kInRegion3{-0.2, -0.2, 0};  // midpoint of (-0.4, 0, 0) and (0, -0.4, 0)
const Vec3 kInRegion2{0.5, -0.2, 0};   // midpoint of (1, 0, 0) and (0, -0.4, 0)
const Vec3 kInRegion4{-0.2, 0.5, 0};   // midpoint of (-0.4, 0, 0) and (0, 1, 0)

void expectTrace(const ThesisTrace& trace, const ThesisVerdict& v) {
  ASSERT_EQ(static_cast<int>(trace.size()), v.step);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_EQ(trace[i].number, static_cast<int>(i) + 1);
    EXPECT_EQ(trace[i].decided, i + 1 == trace.size()) << "step " << trace[i].number;
  }
  EXPECT_EQ(trace.back().result, v.intersects);
}

ThesisVerdict thesisWithTrace(const Ccc& c, const Ball& b) {
  ThesisTrace trace;
  const ThesisVerdict v = thesisTest(c, b, &trace);
  expectTrace(trace, v);
  const ThesisVerdict plain = thesisTest(c, b);
  EXPECT_EQ(plain.intersects, v.intersects);
  EXPECT_EQ(plain.step, v.step);
  EXPECT_EQ(plain.region, v.region);
  return v;
}

Disk inPlaneZ(const Vec3& center, double radius, double nz = 1.0) {
  return {center, {0, 0, nz}, radius};
}

// --- overlapping() ---

TEST(CccOverlapping, CrossingDisks) {
  EXPECT_TRUE(overlapping(kCross));
  EXPECT_TRUE(overlapping(kCross.b, kCross.a));
  EXPECT_TRUE(hasRegions(kCross));
}

TEST(CccOverlapping, CrossingPlanesDisjointDisks) {
  // D2 3 away from the z axis: it never reaches the common line.
  EXPECT_FALSE(overlapping(kCross.a, Disk{{0, 3, 0}, {1, 0, 0}, 1.0}));
  // Both reach the line but the chords [-0.866, 0.866] and [2.134, 3.866] are apart.
  EXPECT_FALSE(overlapping(kCross.a, Disk{{0, 0.5, 3}, {1, 0, 0}, 1.0}));
}

TEST(CccOverlapping, TouchingChordsCount) {
  // D1 center (0.6, 0, 0): half chord sqrt(1 - 0.36) = 0.8, chord [-0.8, 0.8].
  // D2 center (0, 0.6, 1.6): chord [0.8, 2.4]. They share the point (0, 0, 0.8).
  const Disk d1{{0.6, 0, 0}, {0, 1, 0}, 1.0};
  EXPECT_TRUE(overlapping(d1, Disk{{0, 0.6, 1.6}, {1, 0, 0}, 1.0}));
  EXPECT_FALSE(overlapping(d1, Disk{{0, 0.6, 1.6 + 1e-6}, {1, 0, 0}, 1.0}));
}

TEST(CccOverlapping, CoplanarDisks) {
  const Disk a = inPlaneZ({0, 0, 0}, 1.0);
  EXPECT_TRUE(overlapping(a, inPlaneZ({1.5, 0, 0}, 1.0)));        // overlapping
  EXPECT_TRUE(overlapping(a, inPlaneZ({2, 0, 0}, 1.0)));          // touching
  EXPECT_FALSE(overlapping(a, inPlaneZ({2 + 1e-6, 0, 0}, 1.0)));  // disjoint
  EXPECT_TRUE(overlapping(a, inPlaneZ({1.5, 0, 0}, 1.0, -1.0)));  // opposite normals
  EXPECT_TRUE(overlapping(a, inPlaneZ({0.1, 0, 0}, 0.2)));        // containment
  // Coplanar overlapping disks do not cut V into regions.
  EXPECT_FALSE(hasRegions(Ccc{a, inPlaneZ({1.5, 0, 0}, 1.0)}));
}

TEST(CccOverlapping, ParallelPlanes) {
  EXPECT_FALSE(overlapping(kCylinder));
  EXPECT_FALSE(hasRegions(kCylinder));
  EXPECT_FALSE(overlapping(inPlaneZ({0, 0, 0}, 1.0), inPlaneZ({0, 0, 1e-6}, 1.0)));
}

TEST(CccOverlapping, ZeroRadiusDisks) {
  const Disk point{{0.5, 0, 0}, {1, 0, 0}, 0.0};  // a point on D1's face
  EXPECT_TRUE(overlapping(kCross.a, point));
  EXPECT_FALSE(overlapping(kCross.a, Disk{{0.5, 1e-6, 0}, {1, 0, 0}, 0.0}));
}

// --- regions ---

TEST(CccRegion, PointsOfEachRegion) {
  EXPECT_EQ(region(kCross, kInRegion1), 1);
  EXPECT_EQ(region(kCross, kInRegion2), 2);
  EXPECT_EQ(region(kCross, kInRegion3), 3);
  EXPECT_EQ(region(kCross, kInRegion4), 4);
  // The center axis c1 -> c2 lies in region 1 (thesis: region 1 holds a).
  EXPECT_EQ(region(kCross, {0.25, 0.25, 0}), 1);
  EXPECT_EQ(region(kCross, {0.4, 0.1, 0.2}), 1);
}

TEST(CccRegion, OutsideIsRegionZero) {
  // (1, 1, 0): u = (1, 1, 0)/sqrt(2), u·p = 2/sqrt(2) > max support 1.5/sqrt(2).
  EXPECT_EQ(region(kCross, {1, 1, 0}), 0);
  EXPECT_EQ(region(kCross, {0, 0, 5}), 0);
  EXPECT_EQ(region(kCross, {-1, -1, 0}), 0);
}

TEST(CccRegion, PointsOnADividingPlaneGoToRegionOneOrThree) {
  EXPECT_EQ(region(kCross, {0.3, 0, 0}), 1);   // s1 = 0, s2 > 0
  EXPECT_EQ(region(kCross, {0, 0.3, 0}), 1);   // s2 = 0, s1 > 0
  EXPECT_EQ(region(kCross, {-0.3, 0, 0}), 3);  // s1 = 0, s2 < 0
  EXPECT_EQ(region(kCross, {0, -0.3, 0}), 3);  // s2 = 0, s1 < 0
  EXPECT_EQ(region(kCross, {0, 0, 0.5}), 1);   // on the crossing line
}

TEST(CccRegion, NonOverlappingGivesRegionOne) {
  EXPECT_EQ(region(kCylinder, {0.5, 0, 1}), 1);
  EXPECT_EQ(region(kCylinder, {0, 0, 0}), 1);  // a disk center
  EXPECT_EQ(region(kCylinder, {1, 0, 1}), 1);  // on the wall
  EXPECT_EQ(region(kCylinder, {2, 0, 1}), 0);
  EXPECT_EQ(region(kCylinder, {0, 0, -0.1}), 0);
}

TEST(CccRegion, RegionPiecesContainTheirPoints) {
  const Vec3 points[5] = {{}, kInRegion1, kInRegion2, kInRegion3, kInRegion4};
  for (int k = 1; k <= 4; ++k) {
    const auto pieces = regionPieces(kCross, k);
    EXPECT_EQ(distanceToHull(pieces[0], pieces[1], points[k]).distance, 0.0) << "region " << k;
  }
  // Region 1 lies in x >= 0, y >= 0: from the region-2 point (0.5, -0.2, 0) its nearest
  // point is (0.5, 0, 0), on D1 ∩ {x >= 0}: distance 0.2.
  const auto r1 = regionPieces(kCross, 1);
  EXPECT_NEAR(distanceToHull(r1[0], r1[1], kInRegion2).distance, 0.2, kEps);
  // Region 3 lies in x <= 0, y <= 0: from the region-4 point (-0.2, 0.5, 0) the nearest is
  // (-0.2, 0, 0) on D1 ∩ {x <= 0}: distance 0.5.
  const auto r3 = regionPieces(kCross, 3);
  EXPECT_NEAR(distanceToHull(r3[0], r3[1], kInRegion4).distance, 0.5, kEps);
  // k = 0 is the whole volume.
  const auto all = regionPieces(kCross, 0);
  EXPECT_FALSE(all[0].clipped);
  EXPECT_FALSE(all[1].clipped);
}

TEST(CccRegion, RegionPiecesWithoutRegions) {
  // Region 1 is V; regions 2 to 4 are empty.
  const auto r1 = regionPieces(kCylinder, 1);
  EXPECT_EQ(distanceToHull(r1[0], r1[1], {0.5, 0, 1}).distance, 0.0);
  for (int k = 2; k <= 4; ++k) {
    const auto pieces = regionPieces(kCylinder, k);
    EXPECT_TRUE(pieces[0].empty());
    EXPECT_TRUE(pieces[1].empty());
    EXPECT_EQ(distanceToHull(pieces[0], pieces[1], {0, 0, 1}).distance,
              std::numeric_limits<double>::infinity());
  }
}

// --- exact tests and gap ---

TEST(CccHull, BoundingBall) {
  const Ball b = boundingBall(kCylinder);  // center (0,0,1), radius 2/2 + 1
  EXPECT_NEAR(b.center.z, 1.0, kEps);
  EXPECT_NEAR(b.radius, 2.0, kEps);
  const Ball f = boundingBall(kFrustum);  // radius 1 + max(1, 2)
  EXPECT_NEAR(f.radius, 3.0, kEps);
  EXPECT_TRUE(contains(f, {2, 0, 2}));
}

TEST(CccHull, TangentBallCounts) {
  // Wall of the cylinder: ball (2, 0, 1) radius 1 touches (1, 0, 1); scale sqrt(5).
  EXPECT_TRUE(intersectsHull(kCylinder, Ball{{2, 0, 1}, 1.0}));
  EXPECT_FALSE(intersectsHull(kCylinder, Ball{{2, 0, 1}, 1.0 - 1e-6}));
  EXPECT_EQ(gap(kCylinder, Ball{{2, 0, 1}, 1.0}), 0.0);
  EXPECT_NEAR(gap(kCylinder, Ball{{2, 0, 1}, 1.0 - 1e-6}), 1e-6, 1e-9);
  // Top face: ball (0, 0, 3) radius 1 touches (0, 0, 2).
  EXPECT_TRUE(intersectsHull(kCylinder, Ball{{0, 0, 3}, 1.0}));
  EXPECT_FALSE(intersectsHull(kCylinder, Ball{{0, 0, 3 + 1e-6}, 1.0}));
}

TEST(CccHull, GapBesideACylinder) {
  // Ball (3, 0, 1) radius 0.5: 3 - 1 - 0.5 = 1.5.
  EXPECT_NEAR(gap(kCylinder, Ball{{3, 0, 1}, 0.5}), 1.5, kEps);
  EXPECT_FALSE(intersectsHull(kCylinder, Ball{{3, 0, 1}, 0.5}));
  // Beyond the top rim: (4, 0, 6) - (1, 0, 2) has length 5; radius 1 -> 4.
  EXPECT_NEAR(gap(kCylinder, Ball{{4, 0, 6}, 1.0}), 4.0, kEps);
}

TEST(CccHull, GapBesideAFrustum) {
  // From (3, 0, 0) the generator's foot is (1.4, 0, 0.8) at sqrt(3.2); radius 1.
  EXPECT_NEAR(gap(kFrustum, Ball{{3, 0, 0}, 1.0}), std::sqrt(3.2) - 1.0, kEps);
  EXPECT_TRUE(intersectsHull(kFrustum, Ball{{3, 0, 0}, std::sqrt(3.2)}));
  EXPECT_FALSE(intersectsHull(kFrustum, Ball{{3, 0, 0}, std::sqrt(3.2) - 1e-6}));
}

TEST(CccHull, Containment) {
  const Ball big{{0, 0, 1}, 5.0};  // contains the cylinder
  EXPECT_TRUE(intersectsHull(kCylinder, big));
  EXPECT_TRUE(intersectsRegions13(kCylinder, big));
  EXPECT_EQ(gap(kCylinder, big), 0.0);
  const Ball small{{0.2, 0.1, 1}, 0.1};  // inside the cylinder
  EXPECT_TRUE(intersectsHull(kCylinder, small));
  EXPECT_EQ(gap(kCylinder, small), 0.0);
}

TEST(CccHull, ZeroRadiusBallOnTheBoundary) {
  EXPECT_TRUE(intersectsHull(kCylinder, Ball{{1, 0, 1}, 0.0}));
  EXPECT_TRUE(intersectsHull(kCylinder, Ball{{0, 1, 2}, 0.0}));  // top rim
  EXPECT_FALSE(intersectsHull(kCylinder, Ball{{1 + 1e-6, 0, 1}, 0.0}));
  EXPECT_FALSE(intersectsHull(kCylinder, Ball{{0, 0, 2 + 1e-6}, 0.0}));
}

TEST(CccHull, ZeroRadiusDisksAreASegment) {
  const Ccc seg{{{0, 0, 0}, {0, 0, 1}, 0.0}, {{0, 0, 2}, {1, 0, 0}, 0.0}};
  EXPECT_TRUE(intersectsHull(seg, Ball{{1, 0, 1}, 1.0}));
  EXPECT_FALSE(intersectsHull(seg, Ball{{1, 0, 1}, 1.0 - 1e-6}));
  EXPECT_NEAR(gap(seg, Ball{{3, 0, 1}, 0.5}), 2.5, kEps);
}

TEST(CccHull, CoplanarDisks) {
  // Stadium in z = 0 (centers (0,0,0) and (3,0,0), radius 1): ball (1.5, 2, 0) radius 1
  // touches the flat side y = 1.
  const Ccc stadium{inPlaneZ({0, 0, 0}, 1.0), inPlaneZ({3, 0, 0}, 1.0)};
  EXPECT_TRUE(intersectsHull(stadium, Ball{{1.5, 2, 0}, 1.0}));
  EXPECT_FALSE(intersectsHull(stadium, Ball{{1.5, 2, 0}, 1.0 - 1e-6}));
  EXPECT_NEAR(gap(stadium, Ball{{1.5, 0, 3}, 1.0}), 2.0, kEps);
  EXPECT_EQ(region(stadium, {1.5, 0.5, 0}), 1);
}

TEST(CccHull, FarAwayIsRejected) {
  const Ball far{{100, 0, 0}, 1.0};
  EXPECT_FALSE(intersectsHull(kCylinder, far));
  EXPECT_FALSE(intersectsRegions13(kCylinder, far));
  // The nearest point is on the wall, (1, 0, z): 100 - 1 - radius 1 = 98.
  EXPECT_NEAR(gap(kCylinder, far), 98.0, kEps);
}

TEST(CccRegions13, BallsInRegionsOneAndThreeIntersect) {
  EXPECT_TRUE(intersectsRegions13(kCross, Ball{kInRegion1, 0.01}));
  EXPECT_TRUE(intersectsRegions13(kCross, Ball{kInRegion3, 0.01}));
  EXPECT_TRUE(intersectsHull(kCross, Ball{kInRegion1, 0.01}));
}

TEST(CccRegions13, SmallBallsDeepInRegionsTwoAndFourDoNot) {
  // (0.5, -0.2, 0) is 0.2 from region 1 and farther from region 3; radius 0.01.
  EXPECT_FALSE(intersectsRegions13(kCross, Ball{kInRegion2, 0.01}));
  EXPECT_TRUE(intersectsHull(kCross, Ball{kInRegion2, 0.01}));
  // (-0.2, 0.5, 0) is 0.2 from region 1 (at (0, 0.5, 0)) and 0.5 from region 3.
  EXPECT_FALSE(intersectsRegions13(kCross, Ball{kInRegion4, 0.01}));
  EXPECT_TRUE(intersectsHull(kCross, Ball{kInRegion4, 0.01}));
  // Grown to reach region 1 (radius 0.2, touching), it intersects.
  EXPECT_TRUE(intersectsRegions13(kCross, Ball{kInRegion2, 0.2}));
  EXPECT_FALSE(intersectsRegions13(kCross, Ball{kInRegion2, 0.2 - 1e-6}));
}

TEST(CccRegions13, WithoutRegionsIsTheHull) {
  EXPECT_TRUE(intersectsRegions13(kCylinder, Ball{{2, 0, 1}, 1.0}));
  EXPECT_FALSE(intersectsRegions13(kCylinder, Ball{{2, 0, 1}, 1.0 - 1e-6}));
}

// --- the thesis's 8 steps ---

TEST(CccThesis, Step1FarAway) {
  const auto v = thesisWithTrace(kCylinder, Ball{{100, 0, 0}, 1.0});
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 1);
  EXPECT_EQ(v.region, 0);
}

TEST(CccThesis, Step2RimOfTheFirstCircle) {
  // Rim point (1, 0, 0) is 0.5 from (1.5, 0, 0).
  const auto v = thesisWithTrace(kCylinder, Ball{{1.5, 0, 0}, 0.6});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 2);
}

TEST(CccThesis, Step3RimOfTheSecondCircle) {
  // (1, 0, 0) is sqrt(0.25 + 4) away; (1, 0, 2) is 0.5 away.
  const auto v = thesisWithTrace(kCylinder, Ball{{1.5, 0, 2}, 0.6});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 3);
}

TEST(CccThesis, Step4SegmentBetweenTheRimPoints) {
  // Rim points (1, 0, 0) and (1, 0, 2) are sqrt(1.25) away; the segment x = 1 is 0.5 away.
  const auto v = thesisWithTrace(kCylinder, Ball{{1.5, 0, 1}, 0.6});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 4);
}

TEST(CccThesis, Step4LineBeyondTheSegmentThenTheNearerCircle) {
  // Ball (0.9, 0, -0.3) radius 0.31: rim point (1, 0, 0) at sqrt(0.1) = 0.316 (no);
  // the line x = 1 passes 0.1 away below the segment; the nearer plane is D1's
  // (|h| = 0.3 vs 2.3), cut radius sqrt(0.0961 - 0.09) around (0.9, 0, 0): inside D1.
  ThesisTrace trace;
  const Ball b{{0.9, 0, -0.3}, 0.31};
  const auto v = thesisTest(kCylinder, b, &trace);
  expectTrace(trace, v);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 4);
  ASSERT_EQ(trace.back().disks.size(), 1u);
  EXPECT_NEAR(trace.back().disks[0].center.z, 0.0, kEps);  // D1's plane was cut
  EXPECT_TRUE(intersectsHull(kCylinder, b));
}

TEST(CccThesis, Step5FirstCirclesPlane) {
  // Below D1's center: |h| = 0.5 <= 0.6, cut center = D1's center. The rim points (on
  // the axis: a fixed rim direction) and the wall segment are >= 1 away.
  const auto v = thesisWithTrace(kCylinder, Ball{{0, 0, -0.5}, 0.6});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 5);
}

TEST(CccThesis, Step6SecondCirclesPlane) {
  const auto v = thesisWithTrace(kCylinder, Ball{{0, 0, 2.5}, 0.6});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 6);
}

TEST(CccThesis, Step7MidpointTestInside) {
  // (0.3, 0, 1) radius 0.1: P = (0, 0, 1), l1 is x = 1 (through (1,0,0) and (1,0,2)),
  // l2 runs from P along +x, Q = (1, 0, 1); |P m| = 0.3 < |P Q| = 1. No regions.
  const auto v = thesisWithTrace(kCylinder, Ball{{0.3, 0, 1}, 0.1});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 7);
  EXPECT_EQ(v.region, 0);
  // On the axis.
  const auto onAxis = thesisWithTrace(kCylinder, Ball{{0, 0, 1}, 0.1});
  EXPECT_TRUE(onAxis.intersects);
  EXPECT_EQ(onAxis.step, 7);
}

TEST(CccThesis, Step7MidpointTestOutside) {
  // (1.5, 0, 1) radius 0.1: |P m| = 1.5 > |P Q| = 1. Exact gap 0.5 - 0.1.
  const Ball b{{1.5, 0, 1}, 0.1};
  const auto v = thesisWithTrace(kCylinder, b);
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 7);
  EXPECT_NEAR(gap(kCylinder, b), 0.4, kEps);
}

TEST(CccThesis, Step8RegionOneOnTheAxis) {
  // The midpoint m = (0.25, 0.25, 0) of the crossing constellation, radius 0.01: on the
  // axis, inside; region 1 counts.
  const auto v = thesisWithTrace(kCross, Ball{{0.25, 0.25, 0}, 0.01});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 8);
  EXPECT_EQ(v.region, 1);
}

TEST(CccThesis, Step8RegionThree) {
  // (-0.2, -0.2, 0): rim points (-0.5, 0, 0) and (0, -0.5, 0), l1: x + y = -0.5 is
  // 0.1/sqrt(2) = 0.07 away (> 0.01). P = m, Q = (-0.25, -0.25, 0): |P m_s| = 0.636 < 0.707.
  const auto v = thesisWithTrace(kCross, Ball{kInRegion3, 0.01});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 8);
  EXPECT_EQ(v.region, 3);
}

TEST(CccThesis, Step8RegionTwo) {
  // (0.5, -0.2, 0): rim points (1.5, 0, 0) (on D1's axis: the fixed direction +x) and
  // (0, -0.5, 0); P = (0.6, -0.1, 0), Q = (0.3, -0.4, 0): |P m_s| = 0.141 < 0.424, inside;
  // region 2 does not count.
  const auto v = thesisWithTrace(kCross, Ball{kInRegion2, 0.01});
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 8);
  EXPECT_EQ(v.region, 2);
}

TEST(CccThesis, Step8RegionFour) {
  // (-0.2, 0.5, 0): rim points (-0.5, 0, 0) and (0, 0.5, -1) (on D2's axis); P =
  // (-0.1, 0.6, 0); closest approach of l1 and l2 at s = 0, t = 5: Q = (-0.55, 0.05, 0),
  // |P m_s| = 0.141 < 0.71, inside; region 4 does not count.
  const auto v = thesisWithTrace(kCross, Ball{kInRegion4, 0.01});
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 8);
  EXPECT_EQ(v.region, 4);
}

TEST(CccThesis, GuaranteesHoldOnRandomCases) {
  // Negative at step 1 and positive at steps 2 to 6 are always right for the hull.
  int decidedEarly = 0;
  int reached[9] = {};
  for (std::uint64_t i = 0; i < 5000; ++i) {
    const std::uint64_t seed = 4200 + i;
    const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
    const Ccc ccc{c.diskA, c.diskB};
    const ThesisVerdict v = thesisTest(ccc, c.ball);
    ASSERT_GE(v.step, 1);
    ASSERT_LE(v.step, 8);
    ++reached[v.step];
    const bool exact = intersectsHull(ccc, c.ball);
    if (v.step == 1) {
      ASSERT_FALSE(v.intersects) << "seed " << seed;
      EXPECT_FALSE(exact) << "seed " << seed;
      ++decidedEarly;
    } else if (v.step <= 6) {
      ASSERT_TRUE(v.intersects) << "seed " << seed;
      EXPECT_TRUE(exact) << "seed " << seed;
      ++decidedEarly;
    }
    if (v.step == 8) {
      EXPECT_GE(v.region, 1) << "seed " << seed;
      EXPECT_TRUE(hasRegions(ccc)) << "seed " << seed;
    } else {
      EXPECT_EQ(v.region, 0) << "seed " << seed;
    }
  }
  EXPECT_GT(decidedEarly, 1000);
  for (int step = 1; step <= 8; ++step)
    EXPECT_GT(reached[step], 0) << "step " << step;
}

// The untraced fast path evaluates steps 2 to 6 without early exits; it must decide
// exactly as the traced, step-by-step procedure does.
TEST(CccThesis, UntracedPathEqualsTracedProcedure) {
  int differ = 0;
  for (std::uint64_t seed = 0; seed < 100'000; ++seed) {
    const PredicateCase c = randomCase(0xfa57'0000 + seed, CaseKind::CircleCircle);
    const PreparedCcc p = prepare(Ccc{c.diskA, c.diskB});
    ThesisTrace trace;
    const ThesisVerdict fast = thesisTest(p, c.ball);
    const ThesisVerdict traced = thesisTest(p, c.ball, &trace);
    const ThesisVerdict plain = thesisTest(Ccc{c.diskA, c.diskB}, c.ball);
    if (fast.intersects != traced.intersects || fast.step != traced.step ||
        fast.region != traced.region || plain.step != traced.step) {
      ++differ;
      ADD_FAILURE() << "seed " << 0xfa57'0000 + seed << ": fast step " << fast.step
                    << ", traced step " << traced.step;
      if (differ > 10) break;
    }
  }
}

}  // namespace
}  // namespace vtp
