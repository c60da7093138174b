// Obstacle safety on 1,000 seeded queries with 1 to 30 obstacles per strategy (slow):
// with hull no coarse path meets an inflated obstacle (exact segment-ball distances); the
// other strategies' intrusions are counted and printed.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "planning_fixtures.h"
#include "vtp/flight/flight.h"
#include "vtp/geometry/segment.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/smoothing/smoother.h"

namespace vtp {
namespace {

using testing_support::freePoint;
using testing_support::Rng;
using testing_support::World;

// --- obstacle safety: 1,000 seeded queries with 1 to 30 obstacles ------------------------

double segmentIntrusion(const std::vector<Vec3>& pts, const std::vector<Ball>& obstacles,
                        double rc) {
  double worst = 1e9;  // smallest (distance to center - inflated radius)
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (const Ball& b : obstacles)
      worst = std::min(worst, distance(Segment{pts[i], pts[i + 1]}, b.center) - b.radius - rc);
  return worst;
}

struct SafetyTally {
  int queries = 0, ok = 0, intrusions = 0;
  int smoothedIntrusions = 0;  // smoothed paths (smoothPath) that meet an inflated obstacle
};

SafetyTally runSafety(Strategy strategy, int queries) {
  const char* scenes[] = {"maze", "rooms", "pillars", "city"};
  SafetyTally t;
  for (int i = 0; i < queries; ++i) {
    const World* w = testing_support::world(scenes[i % 4]);
    const std::uint64_t seed = 50000 + static_cast<std::uint64_t>(i);
    Rng rng(seed);
    Query q;
    q.cameraRadius = w->rc;
    q.strategy = strategy;
    q.alpha = 1.0;
    q.start = freePoint(*w, rng, 0.2);
    q.goal = freePoint(*w, rng, 0.2);
    q.focus = freePoint(*w, rng, 0.0);
    // Obstacles along the straight start-goal line, where paths want to go.
    const int count = 1 + static_cast<int>(rng.next() % 30);
    for (int k = 0; k < count; ++k) {
      const Vec3 around = lerp(q.start, q.goal, rng.uniform());
      const Ball b{around + Vec3{rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-2, 2)},
                   rng.uniform(0.1, 0.7)};
      if (distance(b.center, q.start) > b.radius + q.cameraRadius + 1e-3 &&
          distance(b.center, q.goal) > b.radius + q.cameraRadius + 1e-3)
        q.obstacles.push_back(b);
    }
    ++t.queries;
    const PlanResult r = w->planner->plan(q);
    if (r.status != PlanResult::Status::Ok) continue;
    ++t.ok;
    const double gap = segmentIntrusion(pathPoints(r.coarse), q.obstacles, q.cameraRadius);
    if (gap < -1e-9) {
      ++t.intrusions;
      if (strategy == Strategy::Hull) ADD_FAILURE() << "seed " << seed << ": intrusion " << gap;
    }
    const SmoothedPath smoothed = smoothPath(r.coarse, smoothingContext(*w->planner, q));
    if (segmentIntrusion(smoothed.points, q.obstacles, q.cameraRadius) < -1e-9)
      ++t.smoothedIntrusions;
  }
  return t;
}

TEST(PlannerSafety, HullCoarsePathsNeverMeetAnInflatedObstacle) {
  const SafetyTally t = runSafety(Strategy::Hull, 1000);
  std::printf("[ safety ] hull: %d queries, %d paths, %d intrusions (smoothed: %d)\n", t.queries,
              t.ok, t.intrusions, t.smoothedIntrusions);
  EXPECT_EQ(t.smoothedIntrusions, 0);
  EXPECT_EQ(t.intrusions, 0);
  EXPECT_GT(t.ok, 500);
}

TEST(PlannerSafety, OtherStrategiesCountTheirIntrusions) {
  for (Strategy s : {Strategy::Thesis, Strategy::Regions13, Strategy::Sphere, Strategy::Segment}) {
    const SafetyTally t = runSafety(s, 1000);
    std::printf(
        "[ safety ] %s: %d queries, %d paths, %d coarse and %d smoothed paths meet an inflated "
        "obstacle\n",
        std::string(name(s)).c_str(), t.queries, t.ok, t.intrusions, t.smoothedIntrusions);
    // The node-to-node segments lie inside the volumes that regions13, sphere and segment
    // test, so their coarse paths never meet an obstacle; thesis decides steps 7 and 8 on
    // the ball's center alone (ccc.h) and lets some through: the thesis's trade, reported.
    if (s != Strategy::Thesis) {
      EXPECT_EQ(t.intrusions, 0) << name(s);
    }
  }
}

}  // namespace
}  // namespace vtp
