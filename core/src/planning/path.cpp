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

bool Obstacle::moves() const {
  if (keyframes.empty()) return velocity.x != 0.0 || velocity.y != 0.0 || velocity.z != 0.0;
  return std::any_of(keyframes.begin(), keyframes.end(), [&](const ObstacleKeyframe& k) {
    return !(k.center == keyframes.front().center);
  });
}

Obstacle movedTo(Obstacle o, const Ball& atZero) {
  const Vec3 shift = atZero.center - o.at(0.0).center;
  for (ObstacleKeyframe& k : o.keyframes)
    k.center = k.center + shift;
  o.ball = atZero;
  return o;
}

std::vector<Ball> obstaclesAt(const std::vector<Obstacle>& obstacles, double time) {
  std::vector<Ball> out;
  out.reserve(obstacles.size());
  for (const Obstacle& o : obstacles)
    out.push_back(o.at(time));
  return out;
}

}  // namespace vtp
