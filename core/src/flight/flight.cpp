#include "vtp/flight/flight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtp {

SmoothingContext smoothingContext(const Planner& planner, const Query& query) {
  SmoothingContext c;
  c.roadmap = &planner.roadmap();
  c.scene = &planner.scene();
  c.focus = query.focus;
  c.cameraRadius = query.cameraRadius;
  c.lengthUnit = planner.lengthUnit();
  for (const Ball& b : query.obstacles)
    c.obstacles.push_back(inflated(b, query.cameraRadius));
  c.frusta = shadowFrusta(query.focus, query.obstacles);
  c.focusSphere = planner.focusSphere(query.focus);
  return c;
}

namespace {

struct Leg {
  std::vector<Vec3> path;
  double length = 0.0;
  double q0 = 0.0;  // ease progress when the leg started
  // A leg from a camera held back: the carrot goes no faster than speedCap from time t0 (the
  // ease alone, nearly done late in the flight, put it at the goal at once: a 5.5 m jump).
  double t0 = 0.0;
  double speedCap = std::numeric_limits<double>::infinity();
};

// The flight's trail is cut back when it holds more vertices than this, to kTrailMargin
// vertices before the camera's closest point and the guard's window.
constexpr std::size_t kTrailKept = 4096, kTrailMargin = 64;
// How many points ahead on the path a replan whose start is blocked tries (replanAhead).
constexpr int kAheadSteps = 8;
// A camera farther than this many camera radii from the carrot replans from where it is.
constexpr double kBehindRadii = 4.0;
// The camera moves at most this many times the first leg's top carrot speed.
constexpr double kTopSpeeds = 2.0;

// Appends to `trail` the part of `path` from arc length a to b (a <= b): its vertices
// strictly between, then the point at b (the trail already ends at the point at a).
void appendPiece(std::vector<Vec3>& trail, const std::vector<Vec3>& path, double a, double b) {
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    walked += distance(path[i], path[i + 1]);
    if (walked > a && walked < b) trail.push_back(path[i + 1]);
  }
  const Vec3 end = pointAtArcLength(path, b);
  if (trail.empty() || !(trail.back() == end)) trail.push_back(end);
}

}  // namespace

FlightResult fly(const Planner& planner, const Query& query, const std::vector<Obstacle>& obstacles,
                 const FlightParams& params) {
  FlightResult out;
  const double duration = std::max(params.duration, 1e-6);
  const double frameDt = 1.0 / std::max(params.frameRate, 1e-3);
  const double replanDt = 1.0 / std::max(params.replanRate, 1e-3);
  auto progress = [&](double t) { return easeProfile(t / duration); };

  // Plans from `from` at time t; fills leg when a path is found.
  auto planLeg = [&](const Vec3& from, double t, Leg& leg, PlanResult* keep,
                     NoPathReason* why = nullptr) {
    Query q = query;
    q.start = from;
    // A replan starts at the carrot, on a path the planner returned (an attachment of the
    // first plan's start included).
    q.startInFreeSpace = q.startInFreeSpace || t > 0.0;
    q.obstacles = obstaclesAt(obstacles, t);
    auto plan = [&](const Query& qq) {
      PlanResult r = planner.plan(qq);
      out.expanded += r.expanded;
      out.edgesTested += r.edgesTested;
      out.edgesBlocked += r.edgesBlocked;
      out.searchMs += r.searchMs;
      return r;
    };
    // A replan keeps the camera radius from each moving obstacle over the interval until the
    // next one: first with each ball grown by the way it goes in that time (planned where it
    // is, a path the obstacle then moved onto ran into the camera: 17 of a review's 394
    // flights against 12), else, when that finds no path, where they are.
    PlanResult r;
    bool swept = false;
    if (t > 0.0) {
      Query grown = q;
      const std::vector<Ball> later = obstaclesAt(obstacles, t + replanDt);
      for (std::size_t k = 0; k < grown.obstacles.size(); ++k) {
        const double way = distance(grown.obstacles[k].center, later[k].center);
        grown.obstacles[k].radius += way;
        swept = swept || way > 0.0;
      }
      if (swept) {
        r = plan(grown);
        if (r.status == PlanResult::Status::Ok)
          q = std::move(grown);
        else
          swept = false;
      }
    }
    if (!swept) r = plan(q);
    const bool ok = r.status == PlanResult::Status::Ok;
    if (ok) {
      std::vector<Vec3> pts;
      if (params.smooth) {
        const SmoothedPath s = smoothPath(r.coarse, smoothingContext(planner, q), params.smoothing);
        out.smoothingMs += s.ms;
        pts = s.points;
      } else {
        for (const PathNode& n : r.coarse.nodes)
          pts.push_back(n.point);
      }
      leg.path = std::move(pts);
      leg.length = polylineLength(leg.path);
      leg.q0 = progress(t);
    }
    if (why != nullptr) *why = r.why;
    if (keep != nullptr) *keep = std::move(r);
    return ok;
  };

  Leg leg;
  out.started = planLeg(query.start, 0.0, leg, &out.firstPlan);
  if (out.started) out.firstPath = leg.path;
  // The carrot's arc length on the current leg at time t, and its point.
  auto carrotArc = [&](double t) {
    const double remaining = 1.0 - leg.q0;
    const double u = remaining > 1e-12 ? (progress(t) - leg.q0) / remaining : 1.0;
    return std::min(std::clamp(u, 0.0, 1.0) * leg.length, leg.speedCap * std::max(t - leg.t0, 0.0));
  };
  auto carrotAt = [&](double t) {
    if (!out.started) return query.start;
    return pointAtArcLength(leg.path, carrotArc(t));
  };

  // A replan from a carrot passing an obstacle at rc finds every connection from it blocked
  // (the cone from the carrot to each portal of its balls meets the inflated obstacle, SPEC 3),
  // though the current path is a way on. So it replans from a point further along that path,
  // the first of kAheadSteps at 1, 2, 4, ... times the step ahead whose stretch from the carrot
  // keeps rc from the obstacles at time t, and the new leg keeps that stretch. (Past still
  // obstacles, 6 of the contract's 80 flights had failed 1 to 12 replans this way.)
  // The flight's length scale: the camera radius, at least a tenth of the scene's unit.
  const double radius = std::max(query.cameraRadius, 0.1 * planner.lengthUnit());
  auto replanAhead = [&](double arc, double t, Leg& fresh) {
    const std::vector<Ball> balls = obstaclesAt(obstacles, t);
    std::vector<Vec3> stretch{pointAtArcLength(leg.path, arc)};
    double reached = arc;
    for (int i = 0; i < kAheadSteps && reached < leg.length; ++i) {
      const double next = std::min(arc + radius * std::ldexp(1.0, i), leg.length);
      const std::size_t from = stretch.size() - 1;
      appendPiece(stretch, leg.path, reached, next);
      reached = next;
      for (std::size_t k = from; k + 1 < stretch.size(); ++k)
        for (const Ball& o : balls)
          if (distance(Segment{stretch[k], stretch[k + 1]}, o.center) - o.radius <
              query.cameraRadius * (1.0 - 1e-9))
            return false;  // the stretch itself meets an obstacle where it is now (a path
                           // at rc exactly from a still one, rounding aside, does not)
      if (!planLeg(stretch.back(), t, fresh, nullptr)) continue;
      std::vector<Vec3> joined = stretch;
      const bool same = !fresh.path.empty() && fresh.path.front() == stretch.back();
      joined.insert(joined.end(), fresh.path.begin() + (same ? 1 : 0), fresh.path.end());
      fresh.path = std::move(joined);
      fresh.length = polylineLength(fresh.path);
      return true;
    }
    return false;
  };

  // Camera: critically damped spring on the carrot with its velocity fed forward, advanced
  // in closed form per frame (the carrot taken as linear between frames).
  const double w =
      params.positionHalfLife > 0.0 ? 1.6783469900166603 / params.positionHalfLife : 0.0;
  const MotionValidator validator(planner.scene(), planner.roadmap().domain, query.cameraRadius);
  Vec3 position = query.start, velocity{};
  Vec3 carrot = query.start;
  double nextReplan = replanDt;
  // The carrot's way so far, piece by piece of the legs it followed (each a certified
  // path): the guard takes the camera along it. With the current leg alone, a camera that had
  // fallen behind the leg's start (the carrot's place at the last replan) around a corner could
  // reach no point of it and stayed there for every later frame (maze-small, --time 2: frozen 2.4 m
  // short, exit 0).
  std::vector<Vec3> trail{query.start};
  double trailLength = 0.0, consumed = 0.0;  // consumed: the arc of the leg on the trail
  auto extendTrail = [&](double arc) {
    if (!(arc > consumed)) return;
    const std::size_t from = trail.size() - 1;
    appendPiece(trail, leg.path, consumed, arc);
    for (std::size_t i = from; i + 1 < trail.size(); ++i)
      trailLength += distance(trail[i], trail[i + 1]);
    consumed = arc;
  };
  // How far the camera may trail the carrot before it replans from its own place, when an
  // obstacle is that near it (spring lag and corners alone, with no obstacle about, restarted
  // fast flights and left them farther from the goal: the review).
  const double behind = kBehindRadii * radius;
  auto obstacleNear = [&](const Vec3& p, double t) {
    for (const Ball& b : obstaclesAt(obstacles, t))
      if (distance(p, b.center) - b.radius < query.cameraRadius + behind) return true;
    return false;
  };
  // The first leg's top carrot speed (the ease's derivative peaks at 1.875): a restarted leg's.
  const double topSpeed = std::max(1.875 * leg.length / duration, behind);
  const double maxStep = kTopSpeeds * topSpeed * frameDt;  // the camera's, per frame
  const int frames = static_cast<int>(std::floor(params.playTime / frameDt + 1e-9));
  for (int k = 0; k <= frames; ++k) {
    const double t = k * frameDt;
    if (k > 0) {
      // The last frame's carrot on the trail: the guard's window starts there (before a
      // replan below extends the trail to its own start).
      double previous = trailLength;
      // Replans due in (t0, t]: from the carrot's position at the replan time, or from the
      // camera's when it has fallen behind.
      while (out.started && nextReplan <= t + 1e-12) {
        const Vec3 from = carrotAt(nextReplan);
        Leg fresh;
        ++out.replans;
        // A camera held back (an obstacle in its way, one moving along its corridor) was left
        // following a path from the carrot, far ahead, that led through the obstacle: it
        // replans from where it is (SPEC 5), and the carrot and the trail restart there.
        if (w > 0.0 && distance(position, from) > behind && obstacleNear(position, nextReplan) &&
            planLeg(position, nextReplan, fresh, nullptr)) {
          fresh.t0 = nextReplan;
          fresh.speedCap = topSpeed;
          leg = std::move(fresh);
          trail.assign(1, position);
          trailLength = previous = consumed = 0.0;
          carrot = position;
          ++out.cameraReplans;
          nextReplan += replanDt;
          continue;
        }
        NoPathReason why = NoPathReason::None;
        bool planned = planLeg(from, nextReplan, fresh, nullptr, &why);
        if (!planned && why == NoPathReason::StartBlocked)
          planned = replanAhead(carrotArc(nextReplan), nextReplan, fresh);
        if (planned) {
          extendTrail(carrotArc(nextReplan));
          leg = std::move(fresh);
          consumed = 0.0;
        } else {
          ++out.failedReplans;
        }
        nextReplan += replanDt;
      }
      const Vec3 next = carrotAt(t);
      const Vec3 carrotVelocity = (next - carrot) / frameDt;
      if (w > 0.0) {
        // Error e = x - g with e'' + 2 w e' + w^2 e = 0 for a linear target.
        const Vec3 e0 = position - carrot, v0 = velocity - carrotVelocity;
        const double decay = std::exp(-w * frameDt);
        const Vec3 c1 = v0 + e0 * w;
        const Vec3 e = (e0 + c1 * frameDt) * decay;
        const Vec3 ev = (c1 - (e0 + c1 * frameDt) * w) * decay;
        const Vec3 before = position;
        position = next + e;
        velocity = carrotVelocity + ev;
        // The clearance guard of camera_controller.h: no spring move that loses rc (back
        // onto the carrot's way, from its place at the last frame to its place now), from
        // the geometry nor from the obstacles where they are at the frame's time (without
        // them a spring cutting a corner met an obstacle that never moved: "obstacle_hit").
        if (out.started) {
          bool snapped = false;
          extendTrail(carrotArc(t));
          position = guardedMove(validator, trail, previous, trailLength, before, position,
                                 &snapped, obstaclesAt(obstacles, t));
          if (snapped) velocity = carrotVelocity;
          // No faster than twice the carrot's top speed: a camera freed after an obstacle had
          // held it back, or the spring far behind its carrot, had jumped up to 1.8 m in a
          // frame (18 times the carrot's top step). The guard certified the straight move;
          // a stretch of it keeps what the whole did.
          const double step = distance(before, position);
          if (step > maxStep) {
            position = lerp(before, position, maxStep / step);
            velocity = (position - before) / frameDt;
          }
          // The trail's far past is dropped (the guard reads it whole every frame: an hour's
          // flight made that quadratic), up to some vertices before the camera's closest
          // point and the window's start, which are all the guard can need.
          if (trail.size() > kTrailKept) {
            const double keep = std::min(previous, arcLengthOfClosestPoint(trail, position));
            std::size_t first = 0;
            double walked = 0.0;
            for (std::size_t i = 0; i + 1 < trail.size(); ++i) {
              walked += distance(trail[i], trail[i + 1]);
              if (walked >= keep) break;
              first = i + 1;
            }
            first = first > kTrailMargin ? first - kTrailMargin : 0;
            if (first > 0) {
              trail.erase(trail.begin(), trail.begin() + static_cast<std::ptrdiff_t>(first));
              trailLength = polylineLength(trail);  // summed as the guard sums it
            }
          }
        }
      } else {
        position = next;
        velocity = carrotVelocity;
      }
      carrot = next;
    }
    CameraFrame f;
    f.t = t;
    f.position = position;
    f.lookAt = query.focus;
    f.target = carrot;
    f.velocity = velocity;
    out.frames.push_back(f);
  }
  return out;
}

}  // namespace vtp
