#include "plan_runner.h"

#include <chrono>

#include "vtp/camera/camera_controller.h"
#include "vtp/planning/flight.h"
#include "vtp/planning/metrics.h"
#include "vtp/smoothing/smoother.h"

namespace vtp::studio {

Query scenarioQuery(const Scenario& s) {
  Query q;
  q.focus = s.focus;
  q.start = s.start;
  q.goal = s.goal;
  q.strategy = s.strategy;
  q.alpha = s.alpha;
  q.cameraRadius = s.cameraRadius;
  for (const ScenarioObstacle& o : s.obstacles)
    q.obstacles.push_back(Ball{o.centerAt(0.0), o.radius});
  return q;
}

std::vector<Obstacle> scenarioObstacles(const Scenario& s) {
  std::vector<Obstacle> out;
  for (const ScenarioObstacle& o : s.obstacles) {
    Obstacle ob;
    ob.ball = Ball{o.centerAt(0.0), o.radius};
    ob.velocity = o.velocity;
    for (const Keyframe& k : o.keyframes)
      ob.keyframes.push_back({k.t, k.center});
    out.push_back(ob);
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
  // The plan's obstacles are where the query has them (a drag moves them).
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    obstacles[k].ball = q.obstacles[k];
    obstacles[k].keyframes.clear();
  }
  r->obstacles = obstacles;
  r->result = planner.plan(q, &r->search);
  if (r->result.status == PlanResult::Status::Ok) {
    SmoothingParams sp;
    sp.alwaysMap = true;
    r->smoothed = smoothPath(r->result.coarse, smoothingContext(planner, q), sp, &r->smoothing);
    r->frames = followPath(r->smoothed.points, q.focus);
    MetricsInput mi;
    mi.scene = &planner.scene();
    mi.focus = q.focus;
    for (const Ball& b : q.obstacles)
      mi.obstacles.push_back(Obstacle{b, {}, {}});
    const std::vector<Vec3> coarse = pathPoints(r->result.coarse);
    r->coarseMetrics = measurePath(coarse, mi);
    r->smoothedMetrics = measurePath(r->smoothed.points, mi);
  }
  r->totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace vtp::studio
