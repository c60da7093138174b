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
  const int n = m.length > 0.0
                    ? std::clamp(static_cast<int>(std::ceil(m.length / params.visibilityStep)), 1,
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
      const Ball b = o.at(sampleTimes[k]);
      if (contains(b, in.focus)) continue;  // a target's own ball is no occluder
      if (intersects(Segment{samples[k], in.focus}, b)) {
        hidden = true;
        break;
      }
    }
    if (!hidden) ++visible;
  }
  m.visibility = static_cast<double>(visible) / n;
  m.visibilitySamples = n;

  // Static clearance: dense samples along the arc and every vertex.
  const double cap = params.clearanceCap;
  double minStatic = cap;
  for (const Vec3& p : path)
    minStatic = std::min(minStatic, scene.distanceToGeometry(p, cap));
  if (m.length > 0.0) {
    const int c = std::clamp(static_cast<int>(std::ceil(m.length / params.clearanceStep)), 1,
                             std::max(1, params.maxClearanceSamples));
    for (int k = 1; k < c; ++k) {
      Vec3 p;
      double t = 0.0;
      loc.at(k * m.length / c, p, t);
      minStatic = std::min(minStatic, scene.distanceToGeometry(p, cap));
    }
  }
  m.clearanceStatic = minStatic;

  // Obstacle clearance: exact per segment (relative linear motion for timed paths).
  for (const Obstacle& o : in.obstacles) {
    if (path.size() == 1) {
      const Ball b = o.at(loc.timeAt(0));
      m.clearanceObstacles = std::min(m.clearanceObstacles, distance(path[0], b.center) - b.radius);
      continue;
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const Ball b0 = o.at(loc.timeAt(i)), b1 = o.at(loc.timeAt(i + 1));
      const double d = closestApproach(path[i], path[i + 1], b0.center, b1.center);
      m.clearanceObstacles = std::min(m.clearanceObstacles, d - o.ball.radius);
    }
  }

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
