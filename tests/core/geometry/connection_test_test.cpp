// Tests of the ConnectionTest interface (connection_test.h, SPEC 3.2): strategy names,
// every strategy on every connection kind for a clear hit and a clear miss, the sphere
// strategy's parent, and what each strategy trades away.

#include "vtp/geometry/connection_test.h"

#include <gtest/gtest.h>

#include <cmath>

#include <set>
#include <string>
#include <vector>

namespace vtp {
namespace {

constexpr double kEps = 1e-9;

const Disk kUnitZ0{{0, 0, 0}, {0, 0, 1}, 1.0};
const Disk kUnitZ2{{0, 0, 2}, {0, 0, 1}, 1.0};

struct KindCase {
  Connection connection;
  Ball hit;     // clearly inside the volume, on the node segment
  Ball parent;  // contains the whole volume
};

std::vector<KindCase> kinds() {
  return {
      // Segment (0,0,0)-(4,0,0); ball around (2, 0.1, 0).
      {PointPoint{{0, 0, 0}, {4, 0, 0}}, {{2, 0.1, 0}, 0.5}, {{2, 0, 0}, 5.0}},
      // Right cone, apex (0,0,2) over the unit disk; ball on the axis at height 1.
      {PointCircle{{0, 0, 2}, kUnitZ0}, {{0, 0, 1}, 0.2}, {{0, 0, 1}, 3.0}},
      // Cylinder between the unit disks at z = 0 and z = 2.
      {CircleCircle{kUnitZ0, kUnitZ2}, {{0, 0, 1}, 0.2}, {{0, 0, 1}, 3.0}},
  };
}

TEST(Strategy, NamesRoundTrip) {
  std::set<std::string> names;
  for (Strategy s : kAllStrategies) {
    const auto back = strategyFromName(name(s));
    ASSERT_TRUE(back.has_value()) << name(s);
    EXPECT_EQ(*back, s);
    names.insert(std::string(name(s)));
  }
  EXPECT_EQ(names, (std::set<std::string>{"thesis", "regions13", "hull", "sphere", "segment"}));
  EXPECT_FALSE(strategyFromName("").has_value());
  EXPECT_FALSE(strategyFromName("gjk").has_value());
  EXPECT_FALSE(strategyFromName("hull ").has_value());
}

TEST(Connection, KindNamesSegmentsAndBounds) {
  const auto k = kinds();
  EXPECT_EQ(kindName(k[0].connection), "point-point");
  EXPECT_EQ(kindName(k[1].connection), "point-circle");
  EXPECT_EQ(kindName(k[2].connection), "circle-circle");
  // Node segments: the points, and the disks' centers.
  const Segment s1 = nodeSegment(k[1].connection);
  EXPECT_EQ(s1.a, (Vec3{0, 0, 2}));
  EXPECT_EQ(s1.b, (Vec3{0, 0, 0}));
  const Segment s2 = nodeSegment(k[2].connection);
  EXPECT_EQ(s2.a, (Vec3{0, 0, 0}));
  EXPECT_EQ(s2.b, (Vec3{0, 0, 2}));
  // Bounding balls: segment (2,0,0) radius 2; cone and cylinder (0,0,1) radius 1 + 1.
  const Ball b0 = boundingBall(k[0].connection);
  EXPECT_NEAR(b0.center.x, 2.0, kEps);
  EXPECT_NEAR(b0.radius, 2.0, kEps);
  EXPECT_NEAR(boundingBall(k[1].connection).radius, 2.0, kEps);
  EXPECT_NEAR(boundingBall(k[2].connection).radius, 2.0, kEps);
}

TEST(ConnectionTest, EveryStrategyOnEveryKindClearHit) {
  for (const KindCase& kc : kinds()) {
    for (Strategy s : kAllStrategies) {
      const TestResult r = test(s, kc.connection, kc.hit, kc.parent);
      EXPECT_TRUE(r.intersects) << name(s) << " on " << kindName(kc.connection);
    }
  }
}

TEST(ConnectionTest, EveryStrategyOnEveryKindClearMiss) {
  const Ball far{{100, 100, 100}, 1.0};
  for (const KindCase& kc : kinds()) {
    for (Strategy s : kAllStrategies) {
      const TestResult r = test(s, kc.connection, far, kc.parent, true);
      EXPECT_FALSE(r.intersects) << name(s) << " on " << kindName(kc.connection);
      if (s == Strategy::Thesis) {
        // Cone and CCC: rejected by the bounding sphere (step 1); the segment's own
        // three steps (thesis 3.2.1): the line misses (step 2).
        EXPECT_EQ(r.step, kc.connection.index() == 0 ? 2 : 1) << kindName(kc.connection);
      }
    }
  }
}

TEST(ConnectionTest, SphereWithoutParentAnswersFalse) {
  for (const KindCase& kc : kinds()) {
    EXPECT_FALSE(test(Strategy::Sphere, kc.connection, kc.hit).intersects)
        << kindName(kc.connection);
    EXPECT_FALSE(test(Strategy::Sphere, kc.connection, kc.hit, std::nullopt).intersects);
  }
}

TEST(ConnectionTest, SphereTestsTheParentOnly) {
  // Ball (2.5, 0, 1) radius 0.3 beside the cylinder (gap 1.5 - 0.3 = 1.2) but within the
  // parent (0, 0, 1) radius 3.
  const Connection cc = CircleCircle{kUnitZ0, kUnitZ2};
  const Ball b{{2.5, 0, 1}, 0.3};
  EXPECT_TRUE(test(Strategy::Sphere, cc, b, Ball{{0, 0, 1}, 3.0}).intersects);
  EXPECT_FALSE(test(Strategy::Hull, cc, b).intersects);
  EXPECT_NEAR(test(Strategy::Hull, cc, b, std::nullopt, true).gap, 1.2, kEps);
  // Parent touching the ball counts: |(2.5,0,1) - (0,0,1)| = 2.5 = 2.2 + 0.3.
  EXPECT_TRUE(test(Strategy::Sphere, cc, b, Ball{{0, 0, 1}, 2.2}).intersects);
  EXPECT_FALSE(test(Strategy::Sphere, cc, b, Ball{{0, 0, 1}, 2.2 - 1e-6}).intersects);
}

TEST(ConnectionTest, SegmentMissesWhatTheVolumeCatches) {
  // Ball (1.2, 0, 1) radius 0.3: 0.2 from the cylinder wall, 1.2 from the axis.
  const Connection cc = CircleCircle{kUnitZ0, kUnitZ2};
  const Ball b{{1.2, 0, 1}, 0.3};
  EXPECT_FALSE(test(Strategy::Segment, cc, b).intersects);
  EXPECT_TRUE(test(Strategy::Hull, cc, b).intersects);
  EXPECT_TRUE(test(Strategy::Regions13, cc, b).intersects);
  const TestResult thesis = test(Strategy::Thesis, cc, b);
  EXPECT_TRUE(thesis.intersects);
  EXPECT_EQ(thesis.step, 4);  // the segment between the rim points (1,0,0), (1,0,2)
}

TEST(ConnectionTest, HullGapWhenAsked) {
  // Segment: (2, 3, 0) radius 1 -> 3 - 1. Cone: (100, 0, 0) radius 1 -> 99 - 1.
  // Cylinder: (3, 0, 1) radius 0.5 -> 2 - 0.5.
  const auto k = kinds();
  EXPECT_NEAR(test(Strategy::Hull, k[0].connection, {{2, 3, 0}, 1.0}, {}, true).gap, 2.0, kEps);
  EXPECT_NEAR(test(Strategy::Hull, k[1].connection, {{100, 0, 0}, 1.0}, {}, true).gap, 98.0, kEps);
  EXPECT_NEAR(test(Strategy::Hull, k[2].connection, {{3, 0, 1}, 0.5}, {}, true).gap, 1.5, kEps);
  // On a hit the gap is 0; without asking it is left 0.
  EXPECT_EQ(test(Strategy::Hull, k[2].connection, k[2].hit, {}, true).gap, 0.0);
  EXPECT_EQ(test(Strategy::Hull, k[2].connection, {{3, 0, 1}, 0.5}).gap, 0.0);
}

TEST(ConnectionTest, ThesisReportsStepRegionAndTrace) {
  // Segment kind: the steps of thesis 3.2.1 (the line misses: step 2), traced: step 1
  // undecided, step 2 deciding a miss (the Predicate Lab lists them).
  ThesisTrace trace;
  const auto pp = test(Strategy::Thesis, PointPoint{{0, 0, 0}, {4, 0, 0}}, {{2, 3, 0}, 1.0},
                       std::nullopt, false, &trace);
  EXPECT_FALSE(pp.intersects);
  EXPECT_EQ(pp.step, 2);
  ASSERT_EQ(trace.size(), 2u);
  EXPECT_FALSE(trace[0].decided);
  EXPECT_TRUE(trace[1].decided);
  EXPECT_FALSE(trace[1].result);
  // A crossing ball: step 3 decides a hit, with the two crossing points.
  trace.clear();
  const auto hit = test(Strategy::Thesis, PointPoint{{0, 0, 0}, {4, 0, 0}}, {{2, 0.5, 0}, 1.0},
                        std::nullopt, false, &trace);
  EXPECT_TRUE(hit.intersects);
  ASSERT_EQ(trace.size(), 3u);
  EXPECT_EQ(trace[2].number, 3);
  EXPECT_TRUE(trace[2].decided && trace[2].result);
  ASSERT_EQ(trace[2].points.size(), 2u);
  EXPECT_NEAR(trace[2].points[0].x, 2.0 - std::sqrt(0.75), 1e-12);
  trace.clear();
  // Cone kind: the ball on the axis inside is found at step 7, traced.
  const auto pc = test(Strategy::Thesis, PointCircle{{0, 0, 2}, kUnitZ0}, {{0, 0, 1}, 0.2},
                       std::nullopt, false, &trace);
  EXPECT_TRUE(pc.intersects);
  EXPECT_EQ(pc.step, 7);
  EXPECT_EQ(trace.size(), 7u);
  // Crossing disks (planes y = 0 and x = 0, see ccc_test.cpp): a small ball in region 2
  // is inside the hull but not in regions 1 and 3: thesis step 8, region 2.
  const Connection cross =
      CircleCircle{{{0.5, 0, 0}, {0, 1, 0}, 1.0}, {{0, 0.5, 0}, {1, 0, 0}, 1.0}};
  const Ball inRegion2{{0.5, -0.2, 0}, 0.01};
  const auto cc = test(Strategy::Thesis, cross, inRegion2);
  EXPECT_FALSE(cc.intersects);
  EXPECT_EQ(cc.step, 8);
  EXPECT_EQ(cc.region, 2);
  EXPECT_FALSE(test(Strategy::Regions13, cross, inRegion2).intersects);
  EXPECT_TRUE(test(Strategy::Hull, cross, inRegion2).intersects);
  // Non-thesis strategies leave step and region 0.
  const auto hull = test(Strategy::Hull, cross, inRegion2);
  EXPECT_EQ(hull.step, 0);
  EXPECT_EQ(hull.region, 0);
}

}  // namespace
}  // namespace vtp
