#include "vtp/camera/camera_controller.h"

#include "vtp/geometry/segment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

namespace vtp {

namespace {

constexpr double kHalfLifeOmega = 1.6783469900166603;  // (1 + u) exp(-u) = 1/2

double omegaFor(double halfLife) {
  return halfLife > 0.0 ? kHalfLifeOmega / halfLife : 0.0;  // 0: no spring (snap)
}

// Cumulative arc length at each vertex.
std::vector<double> cumulative(const std::vector<Vec3>& path) {
  std::vector<double> c(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k)
    c[k] = c[k - 1] + distance(path[k - 1], path[k]);
  return c;
}

Vec3 pointAt(const std::vector<Vec3>& path, const std::vector<double>& cum, double s) {
  if (path.empty()) return {};
  if (s <= 0.0) return path.front();
  if (s >= cum.back()) return path.back();
  const auto it = std::upper_bound(cum.begin(), cum.end(), s);
  const auto k = static_cast<std::size_t>(it - cum.begin());  // cum[k-1] <= s < cum[k]
  const double seg = cum[k] - cum[k - 1];
  return seg > 0.0 ? lerp(path[k - 1], path[k], (s - cum[k - 1]) / seg) : path[k];
}

// Critically damped spring toward a target moving linearly from g0 to g1 over dt, with the
// target's velocity fed forward; closed form in the error e = x - g.
void springStep(Vec3& x, Vec3& v, const Vec3& g0, const Vec3& g1, double dt, double omega) {
  const Vec3 vg = (g1 - g0) / dt;
  if (!(omega > 0.0)) {
    x = g1;
    v = vg;
    return;
  }
  const Vec3 e0 = x - g0, de0 = v - vg;
  const Vec3 c = de0 + e0 * omega;
  const double decay = std::exp(-omega * dt);
  x = g1 + (e0 + c * dt) * decay;
  v = vg + (de0 - c * (omega * dt)) * decay;
}

}  // namespace

Vec3 guardedMove(const MotionValidator& v, const std::vector<Vec3>& path, double s0, double s1,
                 const Vec3& from, const Vec3& to, bool* snapped,
                 const std::vector<Ball>& keepOut) {
  // How near each ball a move may come: rc, or, for a ball that has already come closer to
  // `from` than rc (an obstacle moving into the camera), no nearer than it is now. With rc
  // for those too no move at all was valid, and the camera stood while the obstacle ran into
  // it, even where the path led away.
  std::vector<double> keep(keepOut.size());
  bool invaded = false;
  for (std::size_t k = 0; k < keepOut.size(); ++k) {
    const double now = distance(from, keepOut[k].center) - keepOut[k].radius;
    keep[k] = std::min(v.cameraRadius(), now);
    invaded = invaded || now < v.cameraRadius();
  }
  const auto valid = [&](const Vec3& a, const Vec3& b) {
    if (!v.segmentValid(a, b)) return false;
    for (std::size_t k = 0; k < keepOut.size(); ++k)
      if (distance(Segment{a, b}, keepOut[k].center) - keepOut[k].radius < keep[k]) return false;
    return true;
  };
  // A move from `from`: valid, and, while a ball is closer than rc, ending farther from it
  // (standing still, or sliding round it, let it run into the camera).
  const auto moveValid = [&](const Vec3& b) {
    if (!valid(from, b)) return false;
    for (std::size_t k = 0; k < keepOut.size(); ++k)
      if (keep[k] < v.cameraRadius() &&
          !(distance(b, keepOut[k].center) - keepOut[k].radius > keep[k]))
        return false;
    return true;
  };
  if (snapped != nullptr) *snapped = false;
  if (path.empty()) return moveValid(to) ? to : from;
  const std::vector<double> cum = cumulative(path);
  // A spring move is taken only to where the target lies in straight reach: the next frame's
  // window starts at this target (its s0), so the camera always has a way back onto the path.
  // Without it a spring that had glided past a corner left the camera where neither the
  // target's window nor the path's closest point could be reached, for good (the maze, a
  // 0.5 s flight: 5.8 m short of the goal from 0.57 s on).
  const bool clear = moveValid(to);
  if (clear && valid(to, pointAt(path, cum, s1))) return to;
  if (snapped != nullptr) *snapped = true;
  // The candidates, furthest along the path first: the target, the vertices it passed, and
  // the target's last place; then, when none of those is in straight reach, the path's point
  // closest to the camera and the few vertices after it. Without those, a camera that no
  // straight move could bring back into the target's window (behind a corner it had cut, the
  // target gone on) stayed where it was for every later frame. A camera on the path always
  // reaches its next vertex (the path's own segment), so it then catches up a vertex a frame
  // at least. At most kAhead vertices after the closest point are tried: a camera far behind
  // on a path of thousands of vertices tested them all, every frame.
  constexpr std::size_t kAhead = 8;
  // When the spring's move was clear (only the target out of its sight), the candidate
  // nearest to where the spring went, so that the camera jumps as little as it can;
  // else the furthest along, so that a camera held back catches up.
  const auto tryArcs = [&](std::vector<double>& arcs, Vec3& out) {
    std::sort(arcs.begin(), arcs.end(), std::greater<>());
    arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
    bool found = false;
    double best = std::numeric_limits<double>::infinity();
    for (const double s : arcs) {
      const Vec3 c = pointAt(path, cum, s);
      if (clear && !(distance(c, to) < best)) continue;
      if (!moveValid(c)) continue;
      out = c;
      found = true;
      if (!clear) return true;
      best = distance(c, to);
    }
    return found;
  };
  Vec3 to2;
  std::vector<double> arcs{s1};
  for (std::size_t i = 0; i < path.size(); ++i)
    if (cum[i] > s0 && cum[i] < s1) arcs.push_back(cum[i]);
  if (s0 <= s1) arcs.push_back(s0);
  if (tryArcs(arcs, to2)) return to2;
  const double closest = arcLengthOfClosestPoint(path, from);
  if (!(closest <= s1)) return from;  // (not ahead of the target)
  arcs = {closest};
  const auto next = std::upper_bound(cum.begin(), cum.end(), closest);
  for (auto it = next; it != cum.end() && *it < s1 && arcs.size() <= kAhead; ++it)
    arcs.push_back(*it);
  if (tryArcs(arcs, to2)) return to2;
  if (!invaded) return from;
  // An obstacle closing in, and no way on: back along the path (the way the camera came is
  // clear of the geometry), up to kAhead vertices, the nearest first.
  const auto behind = static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), closest) -
                                               cum.begin());  // vertices before it
  for (std::size_t i = behind; i > 0 && behind - i < kAhead; --i)
    if (moveValid(path[i - 1])) return path[i - 1];
  return from;
}

double polylineLength(const std::vector<Vec3>& path) {
  return path.empty() ? 0.0 : cumulative(path).back();
}

Vec3 pointAtArcLength(const std::vector<Vec3>& path, double s) {
  return pointAt(path, cumulative(path), s);
}

double arcLengthOfClosestPoint(const std::vector<Vec3>& path, const Vec3& p) {
  if (path.size() < 2) return 0.0;
  double best = std::numeric_limits<double>::infinity(), at = 0.0, walked = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Segment seg{path[i], path[i + 1]};
    const double t = closestParameter(seg, p);
    const double d = distance(lerp(seg.a, seg.b, t), p);
    const double len = distance(seg.a, seg.b);
    if (d < best) {
      best = d;
      at = walked + t * len;
    }
    walked += len;
  }
  return at;
}

double easeProfile(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}

double easeProfileDerivative(double x) {
  if (x <= 0.0 || x >= 1.0) return 0.0;
  return 30.0 * x * x * (x - 1.0) * (x - 1.0);
}

CameraState stateAt(const CameraFrame& frame, const Vec3& lookVelocity) {
  return {frame.position, frame.velocity, frame.lookAt, lookVelocity};
}

std::vector<CameraFrame> followPath(const std::vector<Vec3>& path, const Vec3& focus,
                                    const CameraParams& params) {
  std::vector<CameraFrame> frames;
  if (path.empty()) return frames;
  const std::vector<double> cum = cumulative(path);
  const double length = cum.back();
  const double duration = std::max(0.0, params.duration);
  const double fps = params.frameRate > 0.0 ? params.frameRate : 30.0;
  const double dt = 1.0 / fps;
  const double wPos = omegaFor(params.positionHalfLife), wLook = omegaFor(params.lookHalfLife);

  // The eased arc length and point on the path at time t.
  const auto arc = [&](double t) {
    return duration > 0.0 ? length * easeProfile(t / duration) : length;
  };
  const auto target = [&](double t) { return pointAt(path, cum, arc(t)); };

  CameraState s = params.initial.value_or(CameraState{path.front(), {}, focus, {}});
  CameraFrame f;
  f.t = 0.0;
  f.position = s.position;
  f.lookAt = s.lookAt;
  f.target = target(0.0);
  f.velocity = s.velocity;
  frames.push_back(f);

  // Fixed frame count for [0, duration], then the settle phase.
  const auto last =
      static_cast<long>(std::ceil((duration + std::max(0.0, params.maxSettle)) * fps));
  Vec3 g0 = f.target;
  for (long k = 1; k <= last; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec3 g1 = target(t);
    const Vec3 before = s.position;
    springStep(s.position, s.velocity, g0, g1, dt, wPos);
    if (params.validator != nullptr) {
      bool snapped = false;
      s.position = guardedMove(*params.validator, path, arc(t - dt), arc(t), before, s.position,
                               &snapped, params.keepOut);
      if (snapped) s.velocity = (g1 - g0) / dt;
    }
    springStep(s.lookAt, s.lookVelocity, focus, focus, dt, wLook);
    g0 = g1;
    f.t = t;
    f.position = s.position;
    f.lookAt = s.lookAt;
    f.target = g1;
    f.velocity = s.velocity;
    frames.push_back(f);
    if (t >= duration && distance(s.position, path.back()) <= params.settleTolerance &&
        distance(s.lookAt, focus) <= params.settleTolerance)
      break;
  }
  return frames;
}

std::string trajectoryCsv(const std::vector<CameraFrame>& frames) {
  std::string out = "t,x,y,z,look_x,look_y,look_z\n";
  char line[256];
  for (const CameraFrame& f : frames) {
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", f.t, f.position.x,
                  f.position.y, f.position.z, f.lookAt.x, f.lookAt.y, f.lookAt.z);
    out += line;
  }
  return out;
}

std::string trajectoryJson(const std::vector<CameraFrame>& frames) {
  nlohmann::json list = nlohmann::json::array();
  for (const CameraFrame& f : frames) {
    list.push_back({{"t", f.t},
                    {"position", {f.position.x, f.position.y, f.position.z}},
                    {"look_at", {f.lookAt.x, f.lookAt.y, f.lookAt.z}}});
  }
  return nlohmann::json{{"frames", list}}.dump();
}

}  // namespace vtp
