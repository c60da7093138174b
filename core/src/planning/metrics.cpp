#include "vtp/planning/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vtp/geometry/segment.h"

namespace vtp {
namespace {

// Position and time along the path at arc length s (prefix lengths in cum).
struct Locator {
  std::span<const Vec3> path;
  std::vector<double> cum;
  const MetricsInput& in;

  double timeAt(std::size_t i) const { return in.times.empty() ? in.startTime : in.times[i]; }

  void at(double s, Vec3& p, double& t) const {
    if (path.size() == 1) {
      p = path[0];
      t = timeAt(0);
      return;
    }
    auto it = std::upper_bound(cum.begin(), cum.end(), s);
    std::size_t i = it == cum.begin() ? 0 : static_cast<std::size_t>(it - cum.begin()) - 1;
    i = std::min(i, path.size() - 2);
    const double len = cum[i + 1] - cum[i];
    const double u = len > 0.0 ? std::clamp((s - cum[i]) / len, 0.0, 1.0) : 0.0;
    p = lerp(path[i], path[i + 1], u);
    t = timeAt(i) + (timeAt(i + 1) - timeAt(i)) * u;
  }
};

// Smallest distance between a point moving linearly from a0 to a1 and another moving
// linearly from b0 to b1 over the same time interval.
double closestApproach(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  return distance(Segment{a0 - b0, a1 - b1}, Vec3{});
}

}  // namespace

double staticClearance(const RayScene& scene, std::span<const Vec3> path, double cap) {
  double best = cap;
  if (path.size() == 1) return scene.distanceToGeometry(path[0], cap);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, scene.segmentDistance(path[i], path[i + 1], best));
  return best;
}

double obstacleClearance(std::span<const Vec3> path, const std::vector<Obstacle>& obstacles,
                         std::span<const double> times, double startTime) {
  double best = std::numeric_limits<double>::infinity();
  if (path.empty()) return best;
  const auto timeAt = [&](std::size_t i) { return times.empty() ? startTime : times[i]; };
  for (const Obstacle& o : obstacles) {
    if (path.size() == 1) {
      const Ball b = o.at(timeAt(0));
      best = std::min(best, distance(path[0], b.center) - b.radius);
      continue;
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      // Split the segment's time span at the keyframes inside it: between two breaks both
      // the path point and the obstacle move linearly, and the closest approach is exact.
      const double t0 = timeAt(i), t1 = timeAt(i + 1);
      if (!(t1 > t0)) {  // the whole segment at one time
        const Vec3 c = o.at(t0).center;
        best = std::min(best, closestApproach(path[i], path[i + 1], c, c) - o.ball.radius);
        continue;
      }
      std::vector<double> breaks{t0};
      for (const ObstacleKeyframe& k : o.keyframes)
        if (k.t > t0 && k.t < t1) breaks.push_back(k.t);
      breaks.push_back(t1);
      const auto at = [&](double t) { return lerp(path[i], path[i + 1], (t - t0) / (t1 - t0)); };
      for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
        const double a = breaks[k], b = breaks[k + 1];
        const double d =
            closestApproach(at(a), at(b), o.at(a).center, o.at(b).center) - o.ball.radius;
        best = std::min(best, d);
      }
    }
  }
  return best;
}

std::vector<Vec3> pathPoints(const CoarsePath& path) {
  std::vector<Vec3> out;
  out.reserve(path.nodes.size());
  for (const PathNode& n : path.nodes)
    out.push_back(n.point);
  return out;
}

PathMetrics measurePath(std::span<const Vec3> path, const MetricsInput& in,
                        const MetricsParams& params) {
  if (in.scene == nullptr) throw std::invalid_argument("measurePath: no scene");
  if (!in.times.empty() && in.times.size() != path.size())
    throw std::invalid_argument("measurePath: times and path differ in size");
  PathMetrics m;
  m.clearanceObstacles = std::numeric_limits<double>::infinity();
  if (path.empty()) return m;
  const RayScene& scene = *in.scene;

  // Length and prefix lengths.
  Locator loc{path, std::vector<double>(path.size(), 0.0), in};
  for (std::size_t i = 1; i < path.size(); ++i)
    loc.cum[i] = loc.cum[i - 1] + distance(path[i - 1], path[i]);
  m.length = loc.cum.back();

  // Visibility: equal arc-length pieces, one ray (and the obstacle balls) per middle.
  const int n =
      m.length > 0.0
          ? std::clamp(
                static_cast<int>(std::ceil(m.length / (params.visibilityStep * in.lengthUnit))), 1,
                std::max(1, params.maxVisibilitySamples))
          : 1;
  std::vector<Vec3> samples(static_cast<std::size_t>(n)), focus(samples.size(), in.focus);
  std::vector<double> sampleTimes(samples.size());
  for (int k = 0; k < n; ++k)
    loc.at((k + 0.5) * m.length / n, samples[static_cast<std::size_t>(k)],
           sampleTimes[static_cast<std::size_t>(k)]);
  std::vector<std::uint8_t> blocked(samples.size(), 0);
  scene.occluded(samples, focus, blocked);
  int visible = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (blocked[k]) continue;
    bool hidden = false;
    for (const Obstacle& o : in.obstacles) {
      if (blocksSight(o.at(sampleTimes[k]), samples[k], in.focus)) {
        hidden = true;
        break;
      }
    }
    if (!hidden) ++visible;
  }
  m.visibility = static_cast<double>(visible) / n;
  m.visibilitySamples = n;

  m.clearanceStatic = staticClearance(scene, path, params.clearanceCap * in.lengthUnit);
  m.clearanceObstacles = obstacleClearance(path, in.obstacles, in.times, in.startTime);

  // Smoothness: total absolute turning over the length.
  if (m.length > 0.0) {
    double turning = 0.0;
    Vec3 previous;
    bool havePrevious = false;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Vec3 d = path[i + 1] - path[i];
      if (lengthSquared(d) <= 1e-24) continue;
      const Vec3 u = normalized(d);
      if (havePrevious) turning += std::acos(std::clamp(dot(previous, u), -1.0, 1.0));
      previous = u;
      havePrevious = true;
    }
    m.smoothness = turning / m.length;
  }
  return m;
}

}  // namespace vtp
