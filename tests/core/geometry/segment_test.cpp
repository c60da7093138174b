// Direct tests of the point-to-point connection (segment.h, thesis 3.2): the exact test,
// the thesis's three steps, and the line-ball interval at their degenerate cases.

#include "vtp/geometry/segment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vtp {
namespace {

// Segment from the origin to (4, 0, 0).
const Segment kSeg{{0, 0, 0}, {4, 0, 0}};

TEST(Segment, ClosestParameterIsClamped) {
  // (1, 3, 0) projects to x = 1: t = 1/4.
  EXPECT_DOUBLE_EQ(closestParameter(kSeg, {1, 3, 0}), 0.25);
  EXPECT_DOUBLE_EQ(closestParameter(kSeg, {-2, 1, 0}), 0.0);
  EXPECT_DOUBLE_EQ(closestParameter(kSeg, {9, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(distance(kSeg, {1, 3, 0}), 3.0);
  // Beyond the end: distance to (4, 0, 0) of (7, 4, 0) is 5.
  EXPECT_DOUBLE_EQ(distance(kSeg, {7, 4, 0}), 5.0);
}

TEST(Segment, ZeroLengthSegmentIsItsPoint) {
  const Segment s{{1, 1, 1}, {1, 1, 1}};
  EXPECT_DOUBLE_EQ(closestParameter(s, {5, 1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(distance(s, {1, 1, 3}), 2.0);
  // Ball (1, 1, 3) radius 2 touches the point; radius 2 - 1e-6 does not.
  EXPECT_TRUE(intersects(s, Ball{{1, 1, 3}, 2.0}));
  EXPECT_FALSE(intersects(s, Ball{{1, 1, 3}, 2.0 - 1e-6}));
  // No line: no interval.
  EXPECT_FALSE(lineBallInterval(s, Ball{{1, 1, 1}, 1.0}).has_value());
  // The thesis: step 1 finds the point inside, else step 2 has no line and answers no.
  EXPECT_EQ(thesisSegmentTest(s, Ball{{1, 1, 2}, 1.0}).step, 1);
  EXPECT_TRUE(thesisSegmentTest(s, Ball{{1, 1, 2}, 1.0}).intersects);
  const auto miss = thesisSegmentTest(s, Ball{{1, 1, 2 + 1e-6}, 1.0});
  EXPECT_FALSE(miss.intersects);
  EXPECT_EQ(miss.step, 2);
}

TEST(Segment, TangentBallCounts) {
  // Ball (2, 1, 0) radius 1 touches the segment at (2, 0, 0).
  EXPECT_TRUE(intersects(kSeg, Ball{{2, 1, 0}, 1.0}));
  EXPECT_FALSE(intersects(kSeg, Ball{{2, 1 + 1e-6, 0}, 1.0}));
  EXPECT_FALSE(intersects(kSeg, Ball{{2, 1, 0}, 1.0 - 1e-6}));
  // Touching at an end point: ball (5, 0, 0) radius 1 touches (4, 0, 0).
  EXPECT_TRUE(intersects(kSeg, Ball{{5, 0, 0}, 1.0}));
  EXPECT_FALSE(intersects(kSeg, Ball{{5 + 1e-6, 0, 0}, 1.0}));
}

TEST(Segment, ZeroRadiusBall) {
  EXPECT_TRUE(intersects(kSeg, Ball{{2, 0, 0}, 0.0}));
  EXPECT_TRUE(intersects(kSeg, Ball{{4, 0, 0}, 0.0}));  // the end point
  EXPECT_FALSE(intersects(kSeg, Ball{{2, 1e-9, 0}, 0.0}));
  EXPECT_FALSE(intersects(kSeg, Ball{{4 + 1e-9, 0, 0}, 0.0}));
}

TEST(Segment, LineBallInterval) {
  // Ball (2, 0, 0) radius 1 on the line: x in [1, 3] -> t in [1/4, 3/4].
  const auto i = lineBallInterval(kSeg, Ball{{2, 0, 0}, 1.0});
  ASSERT_TRUE(i.has_value());
  EXPECT_DOUBLE_EQ(i->t0, 0.25);
  EXPECT_DOUBLE_EQ(i->t1, 0.75);
  // Unclamped: ball (8, 0, 0) radius 2 -> x in [6, 10] -> t in [1.5, 2.5].
  const auto beyond = lineBallInterval(kSeg, Ball{{8, 0, 0}, 2.0});
  ASSERT_TRUE(beyond.has_value());
  EXPECT_DOUBLE_EQ(beyond->t0, 1.5);
  EXPECT_DOUBLE_EQ(beyond->t1, 2.5);
  // Tangent line: one point, t = 1/2.
  const auto tangent = lineBallInterval(kSeg, Ball{{2, 1, 0}, 1.0});
  ASSERT_TRUE(tangent.has_value());
  EXPECT_DOUBLE_EQ(tangent->t0, 0.5);
  EXPECT_DOUBLE_EQ(tangent->t1, 0.5);
  EXPECT_FALSE(lineBallInterval(kSeg, Ball{{2, 1 + 1e-6, 0}, 1.0}).has_value());
  // Reversed segment, t = (4 - x)/4: ball (3, 0, 0) radius 0.5 covers x in [2.5, 3.5],
  // so t in [0.125, 0.375].
  const auto rev = lineBallInterval(Segment{{4, 0, 0}, {0, 0, 0}}, Ball{{3, 0, 0}, 0.5});
  ASSERT_TRUE(rev.has_value());
  EXPECT_DOUBLE_EQ(rev->t0, 0.125);
  EXPECT_DOUBLE_EQ(rev->t1, 0.375);
}

TEST(SegmentThesis, StepOneEndPointInside) {
  // Containment: a ball containing the whole segment is decided at step 1.
  const auto r = thesisSegmentTest(kSeg, Ball{{2, 0, 0}, 10.0});
  EXPECT_TRUE(r.intersects);
  EXPECT_EQ(r.step, 1);
  // The end point on the sphere counts (touching).
  const auto touch = thesisSegmentTest(kSeg, Ball{{5, 0, 0}, 1.0});
  EXPECT_TRUE(touch.intersects);
  EXPECT_EQ(touch.step, 1);
}

TEST(SegmentThesis, StepTwoLineMisses) {
  const auto r = thesisSegmentTest(kSeg, Ball{{2, 3, 0}, 1.0});
  EXPECT_FALSE(r.intersects);
  EXPECT_EQ(r.step, 2);
}

TEST(SegmentThesis, StepThreeCrossings) {
  // The ball sits on the segment's interior with both end points outside:
  // ball (2, 0.5, 0) radius 1 -> x in 2 +- sqrt(0.75), both crossings in [0, 1].
  const auto in = thesisSegmentTest(kSeg, Ball{{2, 0.5, 0}, 1.0});
  EXPECT_TRUE(in.intersects);
  EXPECT_EQ(in.step, 3);
  // The line meets the ball beyond the end: t in [1.25, 1.75].
  const auto out = thesisSegmentTest(kSeg, Ball{{6, 0, 0}, 1.0});
  EXPECT_FALSE(out.intersects);
  EXPECT_EQ(out.step, 3);
  // Before the start.
  const auto before = thesisSegmentTest(kSeg, Ball{{-3, 0.2, 0}, 1.0});
  EXPECT_FALSE(before.intersects);
  EXPECT_EQ(before.step, 3);
}

TEST(SegmentThesis, AgreesWithTheExactTestAwayFromTangency) {
  // The three steps are exact up to rounding for segments.
  const std::vector<Ball> balls = {{{2, 0, 0}, 0.5},  {{2, 0.9, 0}, 1.0}, {{2, 1.1, 0}, 1.0},
                                   {{-1, 0, 0}, 0.5}, {{-1, 0, 0}, 1.5},  {{4.5, 0.5, 0}, 1},
                                   {{1, 1, 1}, 1.5},  {{3, -2, 2}, 2.0},  {{3, -2, 2}, 3.0},
                                   {{0, 0, 0}, 0.0},  {{2, 0, 0.3}, 0.2}, {{100, 0, 0}, 1.0}};
  for (const Ball& b : balls) {
    const auto r = thesisSegmentTest(kSeg, b);
    EXPECT_EQ(r.intersects, intersects(kSeg, b))
        << "ball (" << b.center.x << ", " << b.center.y << ", " << b.center.z << ") r " << b.radius;
    EXPECT_GE(r.step, 1);
    EXPECT_LE(r.step, 3);
  }
}

}  // namespace
}  // namespace vtp
