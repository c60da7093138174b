// Direct tests of the point-to-circle connection (oblique_cone.h, thesis 3.3): the exact
// hull test and gap at the degenerate cases, and the thesis's 7 steps, each constructed to
// decide, with its trace.

#include "vtp/geometry/oblique_cone.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vtp/geometry/random_cases.h"

namespace vtp {
namespace {

constexpr double kEps = 1e-9;

// Right cone: apex (0, 0, 2) over the unit disk in z = 0. Its lateral generator in the
// xz-plane runs from the apex to (1, 0, 0), direction (1, 0, -2)/sqrt(5); the outward
// normal of that side is (2, 0, 1)/sqrt(5).
const ObliqueCone kRight{{0, 0, 2}, {{0, 0, 0}, {0, 0, 1}, 1.0}};

// One entry per executed step, numbered 1, 2, ..., only the last one decided, with the
// verdict's answer.
void expectTrace(const ThesisTrace& trace, const ThesisVerdict& v) {
  ASSERT_EQ(static_cast<int>(trace.size()), v.step);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    EXPECT_EQ(trace[i].number, static_cast<int>(i) + 1);
    EXPECT_EQ(trace[i].decided, i + 1 == trace.size()) << "step " << trace[i].number;
    EXPECT_NE(trace[i].title, nullptr);
  }
  EXPECT_EQ(trace.back().result, v.intersects);
}

ThesisVerdict thesisWithTrace(const ObliqueCone& c, const Ball& b) {
  ThesisTrace trace;
  const ThesisVerdict v = thesisTest(c, b, &trace);
  expectTrace(trace, v);
  // The trace does not change the answer.
  const ThesisVerdict plain = thesisTest(c, b);
  EXPECT_EQ(plain.intersects, v.intersects);
  EXPECT_EQ(plain.step, v.step);
  return v;
}

TEST(ObliqueCone, BoundingBall) {
  // Center midway between apex and base center, radius half that distance plus r.
  const Ball b = boundingBall(kRight);
  EXPECT_NEAR(b.center.z, 1.0, kEps);
  EXPECT_NEAR(b.radius, 2.0, kEps);
  // It contains the whole cone: apex and rim points.
  EXPECT_TRUE(contains(b, kRight.apex));
  EXPECT_TRUE(contains(b, {1, 0, 0}));
  EXPECT_TRUE(contains(b, {0, -1, 0}));
}

TEST(ObliqueCone, TangentToTheLateralSurface) {
  // Ball center (0.5, 0, 1) + sqrt(5) (2, 0, 1)/sqrt(5) = (2.5, 0, 2), radius sqrt(5):
  // touches the generator at its midpoint (0.5, 0, 1). (Rim and apex are 2.5 away.)
  const Ball touching{{2.5, 0, 2}, std::sqrt(5.0)};
  EXPECT_TRUE(intersects(kRight, touching));
  EXPECT_EQ(gap(kRight, touching), 0.0);
  // 1e-6 short (scale 3.2, touch tolerance 3.2e-7): no.
  const Ball shy{{2.5, 0, 2}, std::sqrt(5.0) - 1e-6};
  EXPECT_FALSE(intersects(kRight, shy));
  EXPECT_NEAR(gap(kRight, shy), 1e-6, 1e-9);
  // gap = sqrt(5) - 2 for radius 2.
  EXPECT_NEAR(gap(kRight, Ball{{2.5, 0, 2}, 2.0}), std::sqrt(5.0) - 2.0, kEps);
}

TEST(ObliqueCone, ApexOnTheBallBoundary) {
  // Ball (0, 0, 3) radius 1 touches the apex.
  const Ball b{{0, 0, 3}, 1.0};
  EXPECT_TRUE(intersects(kRight, b));
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 2);
  // 1e-6 higher: the exact test says no.
  EXPECT_FALSE(intersects(kRight, Ball{{0, 0, 3 + 1e-6}, 1.0}));
}

TEST(ObliqueCone, ZeroRadiusBall) {
  EXPECT_TRUE(intersects(kRight, Ball{{0, 0, 1}, 0.0}));    // on the axis, inside
  EXPECT_TRUE(intersects(kRight, Ball{{0.5, 0, 1}, 0.0}));  // on the lateral surface
  // 1e-6 outward along the side's normal (2, 0, 1)/sqrt(5).
  const Vec3 out = Vec3{0.5, 0, 1} + Vec3{2, 0, 1} * (1e-6 / std::sqrt(5.0));
  EXPECT_FALSE(intersects(kRight, Ball{out, 0.0}));
  EXPECT_NEAR(gap(kRight, Ball{out, 0.0}), 1e-6, 1e-9);
  EXPECT_TRUE(intersects(kRight, Ball{{0, 0, 2}, 0.0}));  // the apex
  EXPECT_TRUE(intersects(kRight, Ball{{1, 0, 0}, 0.0}));  // a rim point
}

TEST(ObliqueCone, ZeroRadiusBaseIsASegment) {
  // conv({(0,0,2)} ∪ {(0,0,0)}): ball (1, 0, 1) radius 1 touches (0, 0, 1).
  const ObliqueCone seg{{0, 0, 2}, {{0, 0, 0}, {0, 0, 1}, 0.0}};
  EXPECT_TRUE(intersects(seg, Ball{{1, 0, 1}, 1.0}));
  EXPECT_FALSE(intersects(seg, Ball{{1, 0, 1}, 1.0 - 1e-6}));
  EXPECT_NEAR(gap(seg, Ball{{3, 0, 1}, 1.0}), 2.0, kEps);
}

TEST(ObliqueCone, ApexOnTheDiskPlaneIsFlat) {
  // Apex (2, 0, 0) in the base plane: the volume is a flat teardrop in z = 0.
  const ObliqueCone flat{{2, 0, 0}, {{0, 0, 0}, {0, 0, 1}, 1.0}};
  EXPECT_TRUE(intersects(flat, Ball{{0, 0, 1}, 1.0}));  // touches the center
  EXPECT_FALSE(intersects(flat, Ball{{0, 0, 1}, 1.0 - 1e-6}));
  // Above the segment from (1, 0, 0) to the apex: touches (1.5, 0, 0).
  EXPECT_TRUE(intersects(flat, Ball{{1.5, 0, 0.5}, 0.5}));
  EXPECT_FALSE(intersects(flat, Ball{{1.5, 0, 0.5 + 1e-6}, 0.5}));
  EXPECT_NEAR(gap(flat, Ball{{1.5, 0, 3}, 1.0}), 2.0, kEps);
}

TEST(ObliqueCone, ApexOnTheRimIsTheDisk) {
  const ObliqueCone onRim{{1, 0, 0}, {{0, 0, 0}, {0, 0, 1}, 1.0}};
  EXPECT_TRUE(intersects(onRim, Ball{{0, 0, 1}, 1.0}));
  EXPECT_FALSE(intersects(onRim, Ball{{0, 0, 1 + 1e-6}, 1.0}));
  EXPECT_NEAR(gap(onRim, Ball{{3, 0, 0}, 1.0}), 1.0, kEps);  // 3 - 1 (rim) - 1 (radius)
  // The thesis's apex test fires on the rim too.
  const auto v = thesisWithTrace(onRim, Ball{{1.5, 0, 0}, 0.5});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 2);
}

TEST(ObliqueCone, TrulyObliqueCone) {
  // Apex (2, 0, 2) over the unit disk: the generator from (1, 0, 0) to (2, 0, 2) has
  // direction (1, 0, 2)/sqrt(5); from (3, 0, 0) the foot is (1.4, 0, 0.8) at sqrt(3.2).
  const ObliqueCone oblique{{2, 0, 2}, {{0, 0, 0}, {0, 0, 1}, 1.0}};
  EXPECT_NEAR(gap(oblique, Ball{{3, 0, 0}, 1.0}), std::sqrt(3.2) - 1.0, kEps);
  EXPECT_TRUE(intersects(oblique, Ball{{3, 0, 0}, std::sqrt(3.2)}));
  EXPECT_FALSE(intersects(oblique, Ball{{3, 0, 0}, std::sqrt(3.2) - 1e-6}));
  // The other side: (-1, 0, 0) is the rim point nearest (-2, 0, 0).
  EXPECT_NEAR(gap(oblique, Ball{{-2, 0, 0}, 0.5}), 0.5, kEps);
}

TEST(ObliqueCone, Containment) {
  // The ball contains the cone.
  EXPECT_TRUE(intersects(kRight, Ball{{0, 0, 1}, 3.0}));
  EXPECT_EQ(gap(kRight, Ball{{0, 0, 1}, 3.0}), 0.0);
  // The cone contains the ball.
  EXPECT_TRUE(intersects(kRight, Ball{{0, 0, 0.5}, 0.1}));
  EXPECT_EQ(gap(kRight, Ball{{0, 0, 0.5}, 0.1}), 0.0);
}

TEST(ObliqueConeThesis, Step1FarAway) {
  // Bounding ball (0,0,1) radius 2; obstacle (100, 0, 0) radius 1. Gap: 100 - 1 - 1 = 98.
  const Ball far{{100, 0, 0}, 1.0};
  const auto v = thesisWithTrace(kRight, far);
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 1);
  EXPECT_EQ(v.region, 0);
  EXPECT_FALSE(intersects(kRight, far));
  EXPECT_NEAR(gap(kRight, far), 98.0, kEps);
}

TEST(ObliqueConeThesis, Step2ContainingBall) {
  const auto v = thesisWithTrace(kRight, Ball{{0, 0, 1}, 3.0});
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 2);
}

TEST(ObliqueConeThesis, Step3SegmentToTheRim) {
  // Ball (0.8, 0, 1) radius 0.3: rim point (1, 0, 0); the generator's foot is at
  // t = (0.8 + 2)/5 = 0.56 -> (0.56, 0, 0.88), distance sqrt(0.0576 + 0.0144) = 0.268.
  const Ball b{{0.8, 0, 1}, 0.3};
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 3);
  EXPECT_TRUE(intersects(kRight, b));
}

TEST(ObliqueConeThesis, Step3LineBeyondTheSegmentThenTheDisk) {
  // Ball (0.9, 0, -0.3) radius 0.31. Rim point (1, 0, 0) at distance sqrt(0.1) = 0.316:
  // the segment misses. The line (t, 0, 2 - 2t) passes closest at t = 1.1, point
  // (1.1, 0, -0.2), distance sqrt(0.05) = 0.224: the line hits beyond the segment. Then
  // the disk: h = -0.3, cut radius sqrt(0.0961 - 0.09) = 0.078 around (0.9, 0, 0), inside.
  ThesisTrace trace;
  const Ball b{{0.9, 0, -0.3}, 0.31};
  const auto v = thesisTest(kRight, b, &trace);
  expectTrace(trace, v);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 3);
  EXPECT_EQ(trace.back().disks.size(), 1u);  // the plane cut was recorded
  EXPECT_TRUE(intersects(kRight, b));
}

TEST(ObliqueConeThesis, Step4PlaneCutInsideTheCircle) {
  // Ball (0.5, 0, -0.5) radius 0.6: rim (1,0,0) at sqrt(0.5) = 0.707; the line
  // (t, 0, 2 - 2t) is closest at t = 1.1 with distance sqrt(0.45) = 0.67: both miss.
  // |h| = 0.5 <= 0.6 and the cut center (0.5, 0, 0) is inside the unit circle.
  const Ball b{{0.5, 0, -0.5}, 0.6};
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 4);
  EXPECT_TRUE(intersects(kRight, b));
}

TEST(ObliqueConeThesis, Step6CenterOutsideTheInfiniteCone) {
  // Ball (1.5, 0, 2) radius 0.2, beside the apex: the ray apex -> center is parallel to
  // the base plane (s < 0). Exact gap: distance to the generator 1.5 * 2/sqrt(5) = 1.342,
  // minus 0.2.
  const Ball b{{1.5, 0, 2}, 0.2};
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 6);
  EXPECT_NEAR(gap(kRight, b), 3.0 / std::sqrt(5.0) - 0.2, kEps);
}

TEST(ObliqueConeThesis, Step6ApexSideBeyondTheVertex) {
  // Above the apex, 1e-6 clear of it: the ray apex -> center points away from the base.
  const auto v = thesisWithTrace(kRight, Ball{{0, 0, 3 + 1e-6}, 1.0});
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 6);
}

TEST(ObliqueConeThesis, Step7CenterBetweenApexAndCircle) {
  // Ball (0, 0, 0.5) radius 0.1 inside the cone: the ray hits the base plane at the
  // center with s = 2/1.5 >= 1.
  const Ball b{{0, 0, 0.5}, 0.1};
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_TRUE(v.intersects);
  EXPECT_EQ(v.step, 7);
  EXPECT_TRUE(intersects(kRight, b));
}

TEST(ObliqueConeThesis, Step7CenterBeyondTheCircle) {
  // Ball (0, 0, -1) radius 0.5 below the base, in the infinite cone: s = 2/3 < 1.
  // Exact gap 1 - 0.5.
  const Ball b{{0, 0, -1}, 0.5};
  const auto v = thesisWithTrace(kRight, b);
  EXPECT_FALSE(v.intersects);
  EXPECT_EQ(v.step, 7);
  EXPECT_NEAR(gap(kRight, b), 0.5, kEps);
}

TEST(ObliqueConeThesis, GuaranteesHoldOnRandomCases) {
  // Negative at step 1 and positive at steps 2 to 4 are always right for the hull.
  int decidedEarly = 0;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    const std::uint64_t seed = 9000 + i;
    const PredicateCase c = randomCase(seed, CaseKind::PointCircle);
    const ObliqueCone cone{c.pointA, c.diskB};
    const ThesisVerdict v = thesisTest(cone, c.ball);
    const bool exact = intersects(cone, c.ball);
    if (v.step == 1) {
      ASSERT_FALSE(v.intersects) << "seed " << seed;
      EXPECT_FALSE(exact) << "seed " << seed;
      ++decidedEarly;
    } else if (v.step >= 2 && v.step <= 4) {
      ASSERT_TRUE(v.intersects) << "seed " << seed;
      EXPECT_TRUE(exact) << "seed " << seed;
      ++decidedEarly;
    }
  }
  EXPECT_GT(decidedEarly, 1000);
}

}  // namespace
}  // namespace vtp
