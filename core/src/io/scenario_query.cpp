#include "vtp/io/scenario_query.h"

namespace vtp {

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

}  // namespace vtp
