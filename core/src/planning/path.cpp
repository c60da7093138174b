#include "vtp/planning/path.h"

#include <algorithm>

namespace vtp {

Ball Obstacle::at(double time) const {
  if (keyframes.empty()) return {ball.center + velocity * time, ball.radius};
  // Held before the first keyframe and after the last, linear in between.
  if (time <= keyframes.front().t) return {keyframes.front().center, ball.radius};
  if (time >= keyframes.back().t) return {keyframes.back().center, ball.radius};
  const auto next = std::upper_bound(keyframes.begin(), keyframes.end(), time,
                                     [](double t, const ObstacleKeyframe& k) { return t < k.t; });
  const ObstacleKeyframe& b = *next;
  const ObstacleKeyframe& a = *(next - 1);
  const double span = b.t - a.t;
  const double u = span > 0.0 ? (time - a.t) / span : 1.0;
  return {lerp(a.center, b.center, u), ball.radius};
}

std::vector<Ball> obstaclesAt(const std::vector<Obstacle>& obstacles, double time) {
  std::vector<Ball> out;
  out.reserve(obstacles.size());
  for (const Obstacle& o : obstacles)
    out.push_back(o.at(time));
  return out;
}

}  // namespace vtp
