#include "plan_runner.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/geometry/segment.h"
#include "vtp/planning/certificate.h"
#include "vtp/planning/metrics.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/smoothing/smoother.h"

namespace vtp::studio {

PathProfile pathProfile(const RayScene& scene, const std::vector<Vec3>& path, const Query& q,
                        double unit, int maxSamples) {
  const double step = 0.05 * unit;
  PathProfile out;
  const double total = polylineLength(path);
  if (path.empty()) return out;
  const int n = path.size() == 1
                    ? 1
                    : std::clamp(static_cast<int>(total / step) + 1, 2, std::max(2, maxSamples));
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? total * i / (n - 1) : 0.0;
    const Vec3 p = pointAtArcLength(path, s);
    bool visible = !scene.occluded(p, q.focus);
    double obstacle = std::numeric_limits<double>::infinity();
    for (const Ball& b : q.obstacles) {
      obstacle = std::min(obstacle, distance(p, b.center) - b.radius);
      if (visible && blocksSight(b, p, q.focus)) visible = false;
    }
    out.s.push_back(s);
    out.visible.push_back(visible ? 1.0 : 0.0);
    out.clearanceStatic.push_back(scene.distanceToGeometry(p, 10.0 * unit));
    if (!q.obstacles.empty()) out.clearanceObstacles.push_back(obstacle);
  }
  return out;
}

std::shared_ptr<PlanRecords> runPlan(const Planner& planner, const Query& q,
                                     std::vector<Obstacle> obstacles, std::uint64_t generation) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = std::make_shared<PlanRecords>();
  r->generation = generation;
  r->query = q;
  if (obstacles.size() != q.obstacles.size()) {
    obstacles.clear();
    for (const Ball& b : q.obstacles)
      obstacles.push_back(Obstacle{b, {}, {}});
  }
  // The plan's obstacles are where the query has them at time 0 (a drag moves them, with
  // their keyframes).
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    obstacles[k] = movedTo(obstacles[k], q.obstacles[k]);
  r->obstacles = obstacles;
  r->lengthUnit = planner.lengthUnit();
  r->result = planner.plan(q, &r->search);
  if (r->result.status == PlanResult::Status::Ok) {
    SmoothingParams sp;
    sp.alwaysMap = true;
    r->smoothed = smoothPath(r->result.coarse, smoothingContext(planner, q), sp, &r->smoothing);
    // The camera keeps the camera radius (the guard of camera_controller.h).
    const MotionValidator validator(planner.scene(), planner.roadmap().domain, q.cameraRadius);
    const double unit = planner.lengthUnit();  // the scene's (Planner::lengthUnit)
    CameraParams cp;
    cp.settleTolerance *= unit;
    cp.validator = &validator;
    cp.keepOut = q.obstacles;
    r->frames = followPath(r->smoothed.points, q.focus, cp);
    // Moving obstacles: the flight, replanning as they move.
    const bool moving = std::any_of(obstacles.begin(), obstacles.end(),
                                    [](const Obstacle& o) { return o.moves(); });
    if (moving) {
      FlightParams fp;
      fp.playTime = 6.0;
      fp.duration = 6.0;
      const FlightResult flight = fly(planner, q, obstacles, fp);
      if (flight.started) {
        r->flightFrames = flight.frames;
        r->flightReplans = flight.replans;
        r->flightFailedReplans = flight.failedReplans;
        r->flightCameraReplans = flight.cameraReplans;
        r->flightExpanded = flight.expanded;
        r->flightEdgesTested = flight.edgesTested;
        r->flightEdgesBlocked = flight.edgesBlocked;
        MetricsInput fm;
        fm.scene = &planner.scene();
        fm.focus = q.focus;
        fm.obstacles = obstacles;
        fm.lengthUnit = unit;
        std::vector<Vec3> points;
        for (const CameraFrame& f : flight.frames) {
          points.push_back(f.position);
          fm.times.push_back(f.t);
        }
        r->flightMetrics = measurePath(points, fm);
      }
    }
    // Certified as `vtp plan` certifies it.
    const std::vector<Vec3> coarsePoints = pathPoints(r->result.coarse);
    std::vector<Vec3> framePoints;
    std::vector<double> frameTimes;
    for (const CameraFrame& f : r->cameraFrames()) {
      framePoints.push_back(f.position);
      frameTimes.push_back(f.t);
    }
    const bool flying = !r->flightFrames.empty();
    std::vector<PlanPart> parts = {{"coarse path", coarsePoints, {}},
                                   {"smoothed path", r->smoothed.points, {}}};
    if (flying) {
      parts.push_back({"flight", framePoints, frameTimes});
    } else {
      parts.push_back({"camera frames", framePoints, {}});
    }
    r->verdict = certifyPlan(validator, parts, obstacles, q.strategy == Strategy::Hull, flying,
                             std::string(name(q.strategy)), unit);
    for (const CameraFrame& f : r->cameraFrames()) {
      Query at = q;
      at.obstacles = obstaclesAt(obstacles, f.t);
      const PathProfile one = pathProfile(planner.scene(), {f.position}, at, unit, 1);
      r->frameFocusVisible.push_back(!one.visible.empty() && one.visible[0] > 0.5 ? 1 : 0);
    }
    MetricsInput mi;
    mi.scene = &planner.scene();
    mi.focus = q.focus;
    mi.lengthUnit = unit;
    for (const Ball& b : q.obstacles)
      mi.obstacles.push_back(Obstacle{b, {}, {}});
    const std::vector<Vec3> coarse = pathPoints(r->result.coarse);
    r->coarseMetrics = measurePath(coarse, mi);
    r->smoothedMetrics = measurePath(r->smoothed.points, mi);
    r->coarseProfile = pathProfile(planner.scene(), coarse, q, unit);
    r->smoothedProfile = pathProfile(planner.scene(), r->smoothed.points, q, unit);
  }
  r->totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vtp::studio
