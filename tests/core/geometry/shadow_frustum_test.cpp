// Direct tests of the visibility shadow (shadow_frustum.h, thesis 4.1, SPEC 3 "Visibility
// cones"): its construction, the touching circle's plane as the near boundary, segment
// intervals, and the covered fraction as an exact union of intervals.

#include "vtp/geometry/shadow_frustum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace vtp {
namespace {

constexpr double kEps = 1e-9;

// Focus at the origin, ball (0, 0, 5) radius 3: d = 5, sin = 3/5, cos = 4/5, tan = 3/4.
// Touching circle: tangent points at distance sqrt(25 - 9) = 4 from f, i.e.
// (2.4, 0, 3.2); near offset (d² - r²)/d = 16/5 = 3.2, circle radius r sqrt(d² - r²)/d
// = 2.4. Beyond the plane z = 3.2 the frustum at height z has radius 3z/4.
const Vec3 kFocus{0, 0, 0};
const Ball kBall{{0, 0, 5}, 3.0};

ShadowFrustum frustum(const Ball& b) {
  const auto f = makeShadowFrustum(kFocus, b);
  EXPECT_TRUE(f.has_value());
  return f.value_or(ShadowFrustum{});
}

TEST(ShadowFrustum, Construction) {
  const ShadowFrustum s = frustum(kBall);
  EXPECT_EQ(s.cone.vertex, kFocus);
  EXPECT_NEAR(s.cone.axis.z, 1.0, kEps);
  EXPECT_NEAR(s.cone.cosHalfAngle, 0.8, kEps);
  EXPECT_NEAR(s.nearOffset, 3.2, kEps);
  EXPECT_EQ(s.occluder.radius, 3.0);
  const Disk t = touchingCircle(s);
  EXPECT_NEAR(t.center.z, 3.2, kEps);
  EXPECT_NEAR(t.radius, 2.4, kEps);
  EXPECT_NEAR(t.normal.z, 1.0, kEps);
  // The tangent point (2.4, 0, 3.2) is on the sphere.
  EXPECT_NEAR(distance(Vec3{2.4, 0, 3.2}, kBall.center), 3.0, kEps);
}

TEST(ShadowFrustum, BallContainingTheFocusCastsNone) {
  EXPECT_FALSE(makeShadowFrustum(kFocus, Ball{{0, 0, 1}, 2.0}).has_value());
  EXPECT_FALSE(makeShadowFrustum(kFocus, Ball{{0, 0, 0}, 1.0}).has_value());
  // The focus on the sphere (d = r) counts as contained.
  EXPECT_FALSE(makeShadowFrustum(kFocus, Ball{{0, 0, 2}, 2.0}).has_value());
  // A zero-radius ball casts none either.
  EXPECT_FALSE(makeShadowFrustum(kFocus, Ball{{0, 0, 2}, 0.0}).has_value());
  // Just outside: a very wide frustum.
  EXPECT_TRUE(makeShadowFrustum(kFocus, Ball{{0, 0, 2}, 2.0 - 1e-6}).has_value());
}

TEST(ShadowFrustum, ContainsOnlyBeyondTheTouchingPlane) {
  const ShadowFrustum s = frustum(kBall);
  EXPECT_TRUE(contains(s, {0, 0, 3.2}));  // on the plane, on the axis
  EXPECT_TRUE(contains(s, {0, 0, 3.2 + 1e-9}));
  EXPECT_FALSE(contains(s, {0, 0, 3.2 - 1e-6}));  // just before: inside the cone, not in
  EXPECT_FALSE(contains(s, {0, 0, 1}));           // between the focus and the ball
  EXPECT_FALSE(contains(s, {0, 0, -10}));         // behind the focus
  EXPECT_TRUE(contains(s, {0, 0, 100}));
  EXPECT_TRUE(contains(s, {74, 0, 100}));  // radius 75 at z = 100
  EXPECT_FALSE(contains(s, {76, 0, 100}));
  EXPECT_TRUE(contains(s, {0, 0, 8}));  // the ball's far pole
}

TEST(ShadowFrustum, SegmentAcrossTheShadow) {
  // z = 10 from x = -10 to 10: inside for |x| <= 7.5, t in [2.5/20, 17.5/20].
  const ShadowFrustum s = frustum(kBall);
  const auto i = segmentInterval(s, Segment{{-10, 0, 10}, {10, 0, 10}});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 0.125, kEps);
  EXPECT_NEAR(i->t1, 0.875, kEps);
}

TEST(ShadowFrustum, SegmentAlongTheAxisStartsAtThePlane) {
  // From the focus to (0, 0, 10): in the cone for t >= 0 but in the frustum only from
  // z = 3.2, t = 0.32.
  const ShadowFrustum s = frustum(kBall);
  const auto i = segmentInterval(s, Segment{{0, 0, 0}, {0, 0, 10}});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 0.32, kEps);
  EXPECT_NEAR(i->t1, 1.0, kEps);
  // Reversed: t in [0, 0.68].
  const auto r = segmentInterval(s, Segment{{0, 0, 10}, {0, 0, 0}});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->t0, 0.0, kEps);
  EXPECT_NEAR(r->t1, 0.68, kEps);
}

TEST(ShadowFrustum, SegmentsParallelToTheTouchingPlane) {
  const ShadowFrustum s = frustum(kBall);
  // Just before the plane: none of it counts, though it lies in the cone.
  EXPECT_FALSE(segmentInterval(s, Segment{{-1, 0, 3.2 - 1e-6}, {1, 0, 3.2 - 1e-6}}));
  EXPECT_FALSE(segmentInterval(s, Segment{{-1, 0, 3}, {1, 0, 3}}));
  // In the plane: the touching circle has radius 2.4, so x in [-1, 1] is inside.
  const auto on = segmentInterval(s, Segment{{-1, 0, 3.2}, {1, 0, 3.2}});
  ASSERT_TRUE(on.has_value());
  EXPECT_NEAR(on->t0, 0.0, kEps);
  EXPECT_NEAR(on->t1, 1.0, kEps);
}

TEST(ShadowFrustum, SegmentEndingAtThePlane) {
  // From (0, 0, 2) to (0, 0, 4): the part z >= 3.2 is t in [0.6, 1].
  const ShadowFrustum s = frustum(kBall);
  const auto i = segmentInterval(s, Segment{{0, 0, 2}, {0, 0, 4}});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->t0, 0.6, kEps);
  EXPECT_NEAR(i->t1, 1.0, kEps);
  // Entirely before the plane: nothing.
  EXPECT_FALSE(segmentInterval(s, Segment{{0, 0, 1}, {0, 0, 3.1}}).has_value());
}

TEST(ShadowFrustum, ZeroLengthSegment) {
  const ShadowFrustum s = frustum(kBall);
  const auto in = segmentInterval(s, Segment{{0, 0, 10}, {0, 0, 10}});
  ASSERT_TRUE(in.has_value());
  EXPECT_EQ(in->t0, 0.0);
  EXPECT_EQ(in->t1, 1.0);
  EXPECT_FALSE(segmentInterval(s, Segment{{0, 0, 1}, {0, 0, 1}}).has_value());
  const std::vector<ShadowFrustum> one{s};
  EXPECT_EQ(coveredFraction(one, Segment{{0, 0, 10}, {0, 0, 10}}).fraction, 1.0);
  EXPECT_EQ(coveredFraction(one, Segment{{0, 0, 1}, {0, 0, 1}}).fraction, 0.0);
  EXPECT_EQ(coveredFraction(one, Segment{{0, 0, 3.2 - 1e-6}, {0, 0, 3.2 - 1e-6}}).fraction, 0.0);
}

TEST(CoveredFraction, NoFrustaCoverNothing) {
  const std::vector<ShadowFrustum> none;
  const auto c = coveredFraction(none, Segment{{-10, 0, 10}, {10, 0, 10}});
  EXPECT_EQ(c.fraction, 0.0);
  EXPECT_TRUE(c.intervals.empty());
}

TEST(CoveredFraction, UnionOfOverlappingIntervals) {
  // Segment z = 10 from x = -10 to x = 20 (length 30), t = (x + 10)/30.
  // Frustum A (ball (0,0,5) r 3): x in [-7.5, 7.5] -> t in [1/12, 7/12], length 1/2.
  // Frustum B (ball (3,0,4) r 3: d = 5, axis at angle asin(3/5) from z, half-angle
  // asin(3/5) too): in the xz-plane its generators are at angles 0 and 2 asin(3/5) from z,
  // tan = 0 and 24/7: at z = 10, x in [0, 34.3] -> t in [1/3, 1], length 2/3. B's near
  // plane 0.6 x + 0.8 z >= 3.2 holds there.
  // Union: [1/12, 1] = 11/12. (A sum would be 7/6 -> 1; a product of penalties 5/6.)
  const std::vector<ShadowFrustum> fr{frustum(kBall), frustum(Ball{{3, 0, 4}, 3.0})};
  const Segment seg{{-10, 0, 10}, {20, 0, 10}};
  const auto c = coveredFraction(fr, seg);
  EXPECT_NEAR(c.fraction, 11.0 / 12.0, kEps);
  ASSERT_EQ(c.intervals.size(), 1u);
  EXPECT_NEAR(c.intervals[0].t0, 1.0 / 12.0, kEps);
  EXPECT_NEAR(c.intervals[0].t1, 1.0, kEps);
  // The order of the frusta does not matter.
  const std::vector<ShadowFrustum> swapped{fr[1], fr[0]};
  EXPECT_NEAR(coveredFraction(swapped, seg).fraction, 11.0 / 12.0, kEps);
}

TEST(CoveredFraction, IdenticalFrustaCountOnce) {
  // Twice the same shadow: 1/2, not 1 (sum) and not 3/4 (product of penalties).
  const std::vector<ShadowFrustum> fr{frustum(kBall), frustum(kBall)};
  const auto c = coveredFraction(fr, Segment{{-10, 0, 10}, {20, 0, 10}});
  EXPECT_NEAR(c.fraction, 0.5, kEps);
  EXPECT_EQ(c.intervals.size(), 1u);
}

TEST(CoveredFraction, DisjointIntervalsStaySeparate) {
  // A: x in [-7.5, 7.5], t in [1/12, 7/12]. D: ball (12, 0, 8) radius 1, d = sqrt(208),
  // axis at phi = atan(12/8) from z, half-angle alpha = asin(1/sqrt(208)): at z = 10,
  // x in [10 tan(phi - alpha), 10 tan(phi + alpha)] = [12.9, 17.5], beyond D's near plane.
  const ShadowFrustum a = frustum(kBall);
  const ShadowFrustum d = frustum(Ball{{12, 0, 8}, 1.0});
  const double phi = std::atan2(12.0, 8.0), alpha = std::asin(1.0 / std::sqrt(208.0));
  const double d0 = (10.0 * std::tan(phi - alpha) + 10.0) / 30.0;
  const double d1 = (10.0 * std::tan(phi + alpha) + 10.0) / 30.0;
  const Segment seg{{-10, 0, 10}, {20, 0, 10}};
  const std::vector<ShadowFrustum> fr{d, a};
  const auto c = coveredFraction(fr, seg);
  ASSERT_EQ(c.intervals.size(), 2u);
  EXPECT_NEAR(c.intervals[0].t0, 1.0 / 12.0, kEps);  // sorted by start
  EXPECT_NEAR(c.intervals[0].t1, 7.0 / 12.0, kEps);
  EXPECT_NEAR(c.intervals[1].t0, d0, kEps);
  EXPECT_NEAR(c.intervals[1].t1, d1, kEps);
  EXPECT_NEAR(c.fraction, 0.5 + (d1 - d0), kEps);
}

TEST(CoveredFraction, FullyCoveredSegment) {
  // A segment deep in the shadow: fraction 1.
  const std::vector<ShadowFrustum> fr{frustum(kBall)};
  const auto c = coveredFraction(fr, Segment{{-1, 0, 10}, {1, 0, 10}});
  EXPECT_NEAR(c.fraction, 1.0, kEps);
}

// FrustumReach, the planner's culling prefilter, against dense sampling: a ball holding a
// sampled point of the frustum is never rejected, and the filter does reject (a filter that
// always says yes would pass the first check).
TEST(FrustumReach, NeverRejectsABallThatMeetsTheFrustum) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto inBall = [&](const Ball& b) {
    for (;;) {
      const Vec3 p{u(rng), u(rng), u(rng)};
      if (dot(p, p) <= 1.0) return b.center + p * b.radius;
    }
  };
  int cases = 0, rejected = 0, meeting = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 focus{3 * u(rng), 3 * u(rng), 3 * u(rng)};
    const Ball occluder{{4 * u(rng), 4 * u(rng), 4 * u(rng)}, 0.1 + 1.5 * (u(rng) + 1.0)};
    const auto s = makeShadowFrustum(focus, occluder);
    if (!s) continue;
    const FrustumReach reach(*s);
    const Ball b{{8 * u(rng), 8 * u(rng), 8 * u(rng)}, 0.05 + (u(rng) + 1.0)};
    ++cases;
    bool meets = contains(*s, b.center);
    for (int i = 0; i < 600 && !meets; ++i)
      meets = contains(*s, inBall(b));
    // Points on the sphere too (the ball may only graze the frustum).
    for (int i = 0; i < 600 && !meets; ++i) {
      Vec3 d{u(rng), u(rng), u(rng)};
      if (length(d) < 1e-9) continue;
      meets = contains(*s, b.center + normalized(d) * b.radius);
    }
    meeting += meets;
    const bool may = reach.mayReach(b);
    rejected += !may;
    ASSERT_TRUE(may || !meets) << "case " << k << ": a ball meeting the frustum was rejected";
  }
  ASSERT_GT(cases, 2000);
  EXPECT_GT(meeting, cases / 20) << "too few meeting cases to mean anything";
  EXPECT_GT(rejected, cases / 4) << "the filter rejects almost nothing";
}

}  // namespace
}  // namespace vtp
