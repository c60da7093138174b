// Path metrics (SPEC 6) on hand-made paths with known answers.

#include <gtest/gtest.h>

#include <numbers>

#include "vtp/planning/certificate.h"
#include "vtp/planning/metrics.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {
namespace {

// One 2 x 2 x 2 box at the origin.
TriangleMesh boxMesh() {
  return meshBoxUnion({SolidBox{{-1, -1, -1}, {1, 1, 1}}});
}

TEST(Metrics, LengthClearanceAndSmoothnessOfAnLShape) {
  const TriangleMesh mesh = boxMesh();
  const RayScene scene(mesh);
  const std::vector<Vec3> path = {{-3, 2, 0}, {3, 2, 0}, {3, 2, 4}};
  MetricsInput in;
  in.scene = &scene;
  in.focus = {0, 5, 0};
  const PathMetrics m = measurePath(path, in);
  EXPECT_NEAR(m.length, 10.0, 1e-12);
  EXPECT_NEAR(m.clearanceStatic, 1.0, 1e-4);  // passes 1 m above the box's top
  EXPECT_NEAR(m.smoothness, std::numbers::pi / 2 / 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.visibility, 1.0);  // the focus is above the box
  EXPECT_TRUE(std::isinf(m.clearanceObstacles));
  EXPECT_EQ(m.visibilitySamples, 200);
}

TEST(Metrics, VisibilityCountsArcLengthBehindTheBox) {
  const TriangleMesh mesh = boxMesh();
  const RayScene scene(mesh);
  // Focus at x = -5; the path runs along x = 5 from z = -5 to z = 5, partly in the box's
  // shadow.
  MetricsInput in;
  in.scene = &scene;
  in.focus = {-5, 0, 0};
  const std::vector<Vec3> path = {{5, 0, -5}, {5, 0, 5}};
  const PathMetrics m = measurePath(path, in);
  // Silhouette: the near face x = -1 spans |z| <= 1 at distance 4 from the focus, so at
  // distance 10 the shadow spans |z| <= 2.5: 5 of 10 m hidden.
  EXPECT_NEAR(m.visibility, 0.5, 0.01);
}

TEST(Metrics, ObstacleClearanceIsExactAndNegativeOnIntrusion) {
  const TriangleMesh mesh = boxMesh();
  const RayScene scene(mesh);
  MetricsInput in;
  in.scene = &scene;
  in.focus = {0, 10, 0};
  in.obstacles = {Obstacle{Ball{{0, 3, 0.5}, 0.2}, {}, {}}};
  const std::vector<Vec3> path = {{-3, 3, 0}, {3, 3, 0}};
  EXPECT_NEAR(measurePath(path, in).clearanceObstacles, 0.3, 1e-12);
  in.obstacles[0].ball.radius = 0.8;
  EXPECT_NEAR(measurePath(path, in).clearanceObstacles, -0.3, 1e-12);
  // The ball hides the focus from the samples under it (it does not contain the focus).
  in.focus = {0, 3.5, 3};
  in.obstacles[0].ball = {{0, 3.25, 1.5}, 0.1};
  EXPECT_LT(measurePath(path, in).visibility, 1.0);
  // A ball that contains the focus is ignored.
  in.obstacles[0].ball = {{0, 3.5, 3}, 0.5};
  EXPECT_DOUBLE_EQ(measurePath(path, in).visibility, 1.0);
}

TEST(Metrics, TimedPathsMeetMovingObstaclesWhereTheyAre) {
  const TriangleMesh mesh = boxMesh();
  const RayScene scene(mesh);
  MetricsInput in;
  in.scene = &scene;
  in.focus = {0, 10, 0};
  // The camera goes from x = -3 to x = 3 in 6 s at y = 3; the ball crosses the line
  // x = 0 at t = 3 going +z: they meet.
  Obstacle o{Ball{{0, 3, -3}, 0.2}, {0, 0, 1}, {}};
  in.obstacles = {o};
  std::vector<Vec3> path;
  for (int k = 0; k <= 60; ++k) {
    path.push_back({-3.0 + 0.1 * k, 3, 0});
    in.times.push_back(0.1 * k);
  }
  EXPECT_NEAR(measurePath(path, in).clearanceObstacles, -0.2, 1e-9);
  // Starting 1 m further on, the ball crosses x = 0 a second earlier than the camera.
  in.obstacles[0].ball.center = {0, 3, -2};
  const double d = measurePath(path, in).clearanceObstacles;
  // relative position r(t) = (-3 + t, 0, 2 - t) (camera minus ball): min |r| at t = 2.5.
  EXPECT_NEAR(d, std::sqrt(0.5) - 0.2, 1e-9);
}

TEST(Metrics, KeyframedObstaclesHoldAtTheEnds) {
  Obstacle o{Ball{{0, 0, 0}, 1.0}, {}, {{1.0, {0, 0, 0}}, {3.0, {2, 0, 0}}}};
  EXPECT_EQ(o.at(0.0).center, Vec3(0, 0, 0));
  EXPECT_EQ(o.at(2.0).center, Vec3(1, 0, 0));
  EXPECT_EQ(o.at(9.0).center, Vec3(2, 0, 0));
  Obstacle v{Ball{{1, 2, 3}, 0.5}, {1, 0, 0}, {}};
  EXPECT_EQ(v.at(2.0).center, Vec3(3, 2, 3));
  EXPECT_EQ(v.at(2.0).radius, 0.5);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// certifyPlan, the verdict the CLI and the GUI give (certificate.h): a path through an
// obstacle is a bug for hull at one time, the known risk of a cheaper strategy, or of a
// flight; a path closer than rc to a wall is always a bug; a clear path is Ok.
TEST(CertifyPlan, VerdictsNameTheCauseWithTheNumbers) {
  const TriangleMesh mesh = boxMesh();  // [-1, 1]^3
  const RayScene scene(mesh);
  const Aabb domain{{-4, -4, -4}, {4, 4, 4}};
  const MotionValidator validator(scene, domain, 0.1);
  const std::vector<Vec3> clear = {{-2, 2, 0}, {2, 2, 0}};  // 1 from the box
  const std::vector<Obstacle> onPath = {{{{0, 2, 0}, 0.2}, {}, {}}};
  const std::vector<Obstacle> away = {{{{0, -3, 0}, 0.2}, {}, {}}};
  const PlanPart part{"smoothed path", clear, {}};

  PlanVerdict ok = certifyPlan(validator, {&part, 1}, away, true, false, "hull");
  EXPECT_EQ(ok.status, PlanVerdict::Status::Ok) << ok.reason;
  EXPECT_NEAR(ok.clearanceStatic, 0.2, 1e-9);  // capped at 2 rc
  EXPECT_NEAR(ok.clearanceObstacles, 5.0 - 0.2, 1e-9);

  const PlanVerdict hull = certifyPlan(validator, {&part, 1}, onPath, true, false, "hull");
  EXPECT_EQ(hull.status, PlanVerdict::Status::InternalError);
  EXPECT_NE(hull.reason.find("smoothed path"), std::string::npos) << hull.reason;
  const PlanVerdict thesis = certifyPlan(validator, {&part, 1}, onPath, false, false, "thesis");
  EXPECT_EQ(thesis.status, PlanVerdict::Status::ObstacleHit);
  EXPECT_NE(thesis.reason.find("thesis is not conservative"), std::string::npos) << thesis.reason;
  // A flight's frames (times per vertex): the obstacles move between replans.
  const std::vector<double> times = {0.0, 1.0};
  const PlanPart frames{"flight", clear, times};
  const PlanVerdict flight = certifyPlan(validator, {&frames, 1}, onPath, true, true, "hull");
  EXPECT_EQ(flight.status, PlanVerdict::Status::ObstacleHit);
  EXPECT_NE(flight.reason.find("between replans"), std::string::npos) << flight.reason;
  // A flight's first coarse path (no times: planned at time 0) is judged as a plan at one
  // time: for hull a bug (it said "an obstacle moved into the camera between replans").
  const PlanVerdict first = certifyPlan(validator, {&part, 1}, onPath, true, true, "hull");
  EXPECT_EQ(first.status, PlanVerdict::Status::InternalError) << first.reason;
  EXPECT_EQ(first.reason.find("between replans"), std::string::npos) << first.reason;

  const std::vector<Vec3> grazing = {{-2, 1.05, 0}, {2, 1.05, 0}};  // 0.05 from the box
  const PlanPart wall{"coarse path", grazing, {}};
  const PlanVerdict bug = certifyPlan(validator, {&wall, 1}, away, false, true, "thesis");
  EXPECT_EQ(bug.status, PlanVerdict::Status::InternalError);
  EXPECT_NE(bug.reason.find("coarse path"), std::string::npos) << bug.reason;
  EXPECT_NEAR(bug.clearanceStatic, 0.05, 1e-9);
}

}  // namespace
}  // namespace vtp
