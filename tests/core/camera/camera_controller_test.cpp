// Camera controller (SPEC 5): start and end, the ease profile, continuity, the look-at
// spring, stability for large steps, and the CSV and JSON exports.

#include "vtp/camera/camera_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "vtp/geometry/segment.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/triangle_mesh.h"
#include "vtp/support/splitmix.h"

namespace vtp {
namespace {

const std::vector<Vec3> kPath{{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {6, 3, 2}};  // corners
const Vec3 kFocus{2, 5, 1};

double maxSpeed(const std::vector<Vec3>& path, const CameraParams& p) {
  return 1.875 * polylineLength(path) / p.duration;  // peak of the quintic profile
}

TEST(Camera, StartsAtTheStartAndSettlesAtTheGoal) {
  const CameraParams p;
  const auto frames = followPath(kPath, kFocus, p);
  ASSERT_GT(frames.size(), 2u);
  EXPECT_EQ(frames.front().t, 0.0);
  EXPECT_EQ(frames.front().position, kPath.front());
  EXPECT_LE(distance(frames.back().position, kPath.back()), 1e-3);
  EXPECT_LE(distance(frames.back().position, kPath.back()), p.settleTolerance);
  EXPECT_GE(frames.back().t, p.duration);
  EXPECT_LE(frames.back().t, p.duration + p.maxSettle + 1e-9);
  // Uniform frame times.
  for (std::size_t k = 1; k < frames.size(); ++k)
    EXPECT_NEAR(frames[k].t - frames[k - 1].t, 1.0 / p.frameRate, 1e-12);
  std::printf("settled %.3f s after the duration (%zu frames)\n", frames.back().t - p.duration,
              frames.size());
}

TEST(Camera, SpeedProfileEases) {
  const CameraParams p;
  const auto frames = followPath(kPath, kFocus, p);
  const double vmax = maxSpeed(kPath, p), dt = 1.0 / p.frameRate;
  const auto speed = [&](std::size_t k) {
    return distance(frames[k].position, frames[k - 1].position) / dt;
  };
  EXPECT_LT(speed(1), 0.05 * vmax);
  // Around mid-time the camera moves near the peak speed.
  const std::size_t mid = static_cast<std::size_t>(0.5 * p.duration * p.frameRate);
  EXPECT_GT(speed(mid), 0.5 * vmax);
  const std::size_t end = static_cast<std::size_t>(p.duration * p.frameRate);
  EXPECT_LT(speed(end), 0.05 * vmax);
  // The eased target itself.
  EXPECT_EQ(easeProfile(0.0), 0.0);
  EXPECT_EQ(easeProfile(1.0), 1.0);
  EXPECT_NEAR(easeProfile(0.5), 0.5, 1e-15);
  EXPECT_NEAR(easeProfileDerivative(0.5), 1.875, 1e-15);
  EXPECT_EQ(easeProfileDerivative(0.0), 0.0);
}

TEST(Camera, ContinuousAndCloseToThePath) {
  for (const double fps : {30.0, 60.0, 144.0}) {
    CameraParams p;
    p.frameRate = fps;
    const auto frames = followPath(kPath, kFocus, p);
    const double vmax = maxSpeed(kPath, p), dt = 1.0 / fps;
    double worstJump = 0.0, farthest = 0.0;
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const double jump = distance(frames[k].position, frames[k - 1].position);
      worstJump = std::max(worstJump, jump / (vmax * dt));
      EXPECT_LE(jump, 2.0 * vmax * dt) << "frame " << k;
    }
    for (const CameraFrame& f : frames) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k < kPath.size(); ++k)
        d = std::min(d, distance(Segment{kPath[k - 1], kPath[k]}, f.position));
      farthest = std::max(farthest, d);
    }
    EXPECT_LT(farthest, 0.2);  // corners rounded by the spring, not cut far
    std::printf("fps %.0f: largest step %.3f x vmax dt, farthest from the path %.4f m\n", fps,
                worstJump, farthest);
  }
}

TEST(Camera, LookAtConvergesToTheFocus) {
  CameraParams p;
  p.initial = CameraState{kPath.front(), {}, kFocus + Vec3{3, -2, 1}, {}};
  const auto frames = followPath(kPath, kFocus, p);
  double last = std::numeric_limits<double>::infinity();
  for (const CameraFrame& f : frames) {
    const double d = distance(f.lookAt, kFocus);
    EXPECT_LE(d, last + 1e-12);  // critically damped from rest: no overshoot
    last = d;
  }
  EXPECT_LE(last, 1e-3);
  // Without an initial state the look-at stays on the focus.
  for (const CameraFrame& f : followPath(kPath, kFocus))
    EXPECT_LE(distance(f.lookAt, kFocus), 1e-12);
}

TEST(Camera, StableForLargeSteps) {
  CameraParams p;
  p.frameRate = 2.0;  // dt far above the half-lives
  p.maxSettle = 10.0;
  const auto frames = followPath(kPath, kFocus, p);
  for (const CameraFrame& f : frames)
    EXPECT_TRUE(isFinite(f.position));
  EXPECT_LE(distance(frames.back().position, kPath.back()), 1e-3);
}

TEST(Camera, ContinuesFromAState) {
  const auto first = followPath(kPath, kFocus);
  const CameraFrame& mid = first[first.size() / 3];
  CameraParams p;
  p.initial = stateAt(mid);
  const std::vector<Vec3> replanned{mid.position, {5, 1, 1}, {6, 3, 2}};
  const auto second = followPath(replanned, kFocus, p);
  EXPECT_EQ(second.front().position, mid.position);
  EXPECT_LE(distance(second[1].position, second[0].position), 2.0 * 1.875 * 5 / 5.0 / 30.0 * 3);
}

TEST(Camera, DegeneratePaths) {
  EXPECT_TRUE(followPath({}, kFocus).empty());
  const auto single = followPath({{1, 2, 3}}, kFocus);
  ASSERT_FALSE(single.empty());
  for (const CameraFrame& f : single)
    EXPECT_EQ(f.position, Vec3(1, 2, 3));
  CameraParams p;
  p.duration = 0.0;
  const auto instant = followPath(kPath, kFocus, p);
  EXPECT_LE(distance(instant.back().position, kPath.back()), 1e-3);
}

TEST(Camera, CsvAndJson) {
  const auto frames = followPath(kPath, kFocus);
  const std::string csv = trajectoryCsv(frames);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x,y,z,look_x,look_y,look_z");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 6);
  }
  EXPECT_EQ(rows, frames.size());

  const auto j = nlohmann::json::parse(trajectoryJson(frames));
  ASSERT_EQ(j.at("frames").size(), frames.size());
  EXPECT_DOUBLE_EQ(j["frames"].back()["position"][0].get<double>(), frames.back().position.x);
  EXPECT_DOUBLE_EQ(j["frames"][3]["t"].get<double>(), frames[3].t);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The clearance guard keeps the camera radius from obstacles too: a fast turn round a
// corner with a small ball inside it. The path keeps rc from the ball, the unguarded
// spring cuts the corner to within rc of it (what maze-cone.json's camera did: 0.29935 m
// from O1 at rc 0.3, an internal error of vtp plan), the guarded frames do not.
TEST(CameraGuard, FramesKeepTheCameraRadiusFromObstacles) {
  TriangleMesh far;  // one triangle far away: static clearance is no constraint
  far.vertices = {{100, 100, 100}, {101, 100, 100}, {100, 101, 100}};
  far.triangles = {{0, 1, 2}};
  const RayScene scene(far);
  const double rc = 0.05;
  const MotionValidator validator(scene, Aabb{{-10, -10, -10}, {110, 110, 110}}, rc);
  const std::vector<Vec3> path{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  const Ball ball{{1.94, 0.06, 0.0}, 0.005};  // 0.055 from both legs: rc + 0.005
  auto closest = [&](const std::vector<CameraFrame>& frames) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < frames.size(); ++i)
      d = std::min(d, distance(Segment{frames[i].position, frames[i + 1].position}, ball.center) -
                          ball.radius);
    return d;
  };
  CameraParams p;
  p.duration = 1.0;
  p.validator = &validator;
  const double unguarded = closest(followPath(path, {1, 1, 5}, p));
  p.keepOut = {ball};
  const auto frames = followPath(path, {1, 1, 5}, p);
  const double guarded = closest(frames);
  EXPECT_LT(unguarded, rc) << "the corner is not cut: the test shows nothing";
  EXPECT_GE(guarded, rc) << "the guard let a frame within rc of the ball";
  EXPECT_LT(distance(frames.back().position, path.back()), 1e-3);  // it still arrives
}

}  // namespace
}  // namespace vtp

// The arc length of the closest point against dense sampling: every polyline sampled every
// 1e-4 of its length; the nearest sample's arc length (ties far apart excluded by checking
// the distances, which must agree).
TEST(Polyline, ArcLengthOfTheClosestPointAgreesWithDenseSampling) {
  vtp::SplitMix64 rng(20261223);
  for (int c = 0; c < 50; ++c) {
    std::vector<vtp::Vec3> path;
    const int n = 2 + rng.below(6);
    for (int i = 0; i < n; ++i)
      path.push_back({rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)});
    const vtp::Vec3 p{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)};
    const double total = vtp::polylineLength(path);
    double bestD = std::numeric_limits<double>::infinity(), bestS = 0.0;
    for (int k = 0; k <= 10000; ++k) {
      const double s = total * k / 10000.0;
      const double d = vtp::distance(vtp::pointAtArcLength(path, s), p);
      if (d < bestD) {
        bestD = d;
        bestS = s;
      }
    }
    const double s = vtp::arcLengthOfClosestPoint(path, p);
    const double d = vtp::distance(vtp::pointAtArcLength(path, s), p);
    EXPECT_LE(d, bestD + 1e-9) << "case " << c << " (seed 20261223)";
    EXPECT_NEAR(d, bestD, total * 1e-4 + 1e-9) << "case " << c;
    // The same place unless two far-apart points are (nearly) as close.
    if (std::abs(s - bestS) > total * 1e-3) {
      EXPECT_NEAR(d, bestD, 1e-6) << "case " << c;
    }
  }
  EXPECT_EQ(vtp::arcLengthOfClosestPoint({}, {1, 2, 3}), 0.0);
  EXPECT_EQ(vtp::arcLengthOfClosestPoint({{1, 1, 1}}, {1, 2, 3}), 0.0);
  // A point beyond the end: the whole length.
  EXPECT_DOUBLE_EQ(vtp::arcLengthOfClosestPoint({{0, 0, 0}, {2, 0, 0}}, {5, 1, 0}), 2.0);
}

namespace vtp {
namespace {

// The guard brings a camera the target has left behind a corner back onto the path: the
// camera on the first leg, the target's window wholly on the second, a block filling the
// inside of the corner. No straight move reaches the window (what the parking garage's
// camera met: it stayed 2.6 s into a 5 s transition, 32 m short of the goal, for every
// later frame); the corner's vertex, along the path's own segment, is reached.
TEST(CameraGuard, ACameraLeftBehindACornerGoesOnAlongThePath) {
  const TriangleMesh mesh = meshBoxUnion({SolidBox{{0, 0.3, -1}, {3.7, 4, 1}}});
  const RayScene scene(mesh);
  const MotionValidator validator(scene, Aabb{{-1, -1, -2}, {6, 6, 2}}, 0.05);
  const std::vector<Vec3> path{{0, 0, 0}, {4, 0, 0}, {4, 3, 0}};
  const Vec3 from{3.5, 0, 0}, proposed{3.6, 1.2, 0};  // the spring: into the block
  ASSERT_FALSE(validator.segmentValid(from, proposed));
  ASSERT_FALSE(validator.segmentValid(from, {4, 1, 0}));  // the window: out of reach
  bool snapped = false;
  const Vec3 to = guardedMove(validator, path, 5.0, 5.5, from, proposed, &snapped);
  EXPECT_TRUE(snapped);
  EXPECT_EQ(to, Vec3(4, 0, 0)) << "the camera stays behind the corner";
  EXPECT_TRUE(validator.segmentValid(from, to));
  // From the vertex the window is in reach again.
  EXPECT_EQ(guardedMove(validator, path, 5.5, 6.0, to, {3.6, 2.1, 0}, &snapped), Vec3(4, 2, 0));
}

// An obstacle that has moved closer to the camera than rc: a move that goes no nearer to it
// is taken (one from behind: on along the path; one ahead, where the path goes: back the way
// the camera came). With rc required of every move, none was valid, and the camera stood
// while the obstacle ran into it (7 % of the contract's flights past moving obstacles).
TEST(CameraGuard, ACameraGivesWayToAnObstacleClosingIn) {
  const TriangleMesh mesh = meshBoxUnion({SolidBox{{0, 2, -1}, {1, 3, 1}}});  // far off
  const RayScene scene(mesh);
  const double rc = 0.3;
  const MotionValidator validator(scene, Aabb{{-2, -2, -2}, {12, 2, 2}}, rc);
  const std::vector<Vec3> path{{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {6, 0, 0}, {8, 0, 0}};
  const Vec3 from{4, 0, 0};
  bool snapped = false;
  // From behind, 0.1 from the camera (inside its radius): on along the path, never nearer.
  const Ball behind{{3.5, 0, 0}, 0.4};
  const Vec3 ahead = guardedMove(validator, path, 8.0, 8.3, from, {4.3, 0, 0}, &snapped, {behind});
  EXPECT_GT(distance(ahead, behind.center), distance(from, behind.center))
      << "the camera stays while the obstacle runs into it";
  // Ahead, where the path goes: back along the path.
  const Ball front{{4.5, 0, 0}, 0.4};
  const Vec3 back = guardedMove(validator, path, 8.0, 8.3, from, {4.3, 0, 0}, &snapped, {front});
  EXPECT_GT(distance(back, front.center), distance(from, front.center))
      << "the camera stays while the obstacle runs into it";
  EXPECT_TRUE(validator.segmentValid(from, back));
  EXPECT_LT(back.x, from.x);
  // An obstacle farther than rc still keeps every move rc away from it.
  const Ball clear{{5.0, 0, 0}, 0.4};
  const Vec3 held = guardedMove(validator, path, 8.0, 8.3, from, {4.5, 0, 0}, &snapped, {clear});
  EXPECT_GE(distance(Segment{from, held}, clear.center) - clear.radius, rc - 1e-12);
}

// The whole flight: a zigzag corridor of three corners flown in a second, so fast that the
// spring cuts every corner; the guarded camera still arrives at the goal, every move certified.
TEST(CameraGuard, AFastFlightRoundCornersArrives) {
  const TriangleMesh mesh =
      meshBoxUnion({SolidBox{{-1, 0.3, -1}, {3.7, 5, 1}}, SolidBox{{4.3, -1, -1}, {9, 3.7, 1}},
                    SolidBox{{4.3, 4.3, -1}, {7.7, 9, 1}}});
  const RayScene scene(mesh);
  const double rc = 0.05;
  const MotionValidator validator(scene, Aabb{{-2, -2, -2}, {10, 10, 2}}, rc);
  const std::vector<Vec3> path{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {8, 4, 0}, {8, 8, 0}};
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    ASSERT_TRUE(validator.segmentValid(path[i], path[i + 1]));
  for (const double duration : {0.4, 0.6, 1.0, 2.0}) {
    CameraParams p;
    p.duration = duration;
    p.validator = &validator;
    const auto frames = followPath(path, {2, 6, 3}, p);
    for (std::size_t i = 0; i + 1 < frames.size(); ++i)
      ASSERT_TRUE(validator.segmentValid(frames[i].position, frames[i + 1].position))
          << "duration " << duration << ", frame " << i;
    EXPECT_LE(distance(frames.back().position, path.back()), 1e-3)
        << "duration " << duration << ": the camera ends at " << frames.back().position.x << ", "
        << frames.back().position.y;
  }
}

}  // namespace
}  // namespace vtp
