#pragma once
// Flight: a scenario played with moving obstacles (SPEC 5 "With moving obstacles the
// planner replans from the camera's current position at a fixed rate").
//
// - A carrot moves along the current smoothed path by arc length. Its progress follows one
//   ease profile over the whole transition, q(t / duration) (camera_controller.h's
//   easeProfile); after a replan at time t_k from the carrot's position x_k, the new path
//   P_k (from x_k to the goal, length L_k) is traversed as
//   s(t) = L_k (q(t) - q(t_k)) / (1 - q(t_k)), so the carrot is continuous across replans
//   (s(t_k) = 0 is x_k) and arrives at the goal at the transition's end.
// - Replans every 1 / replanRate seconds with the obstacles where they are at that time, each
//   grown by the way it goes until the next replan (so that the path keeps rc from it over
//   that interval; where that finds no path, with the obstacles as they are). A
//   carrot passing an obstacle at rc can find every connection from it blocked (SPEC 3's cone
//   to each portal meets the inflated obstacle); that replan starts from a point further along
//   the current path instead (rc, 2 rc, ... 128 rc ahead, the first that plans), keeping the
//   stretch up to it when that stretch keeps rc from the obstacles where they are then. A
//   replan that finds no path keeps the previous path (counted in failedReplans). A camera
//   more than 4 rc from the carrot with an obstacle within 5 rc of it (held back by the
//   obstacle) replans from its own place instead (SPEC 5's rule; counted in cameraReplans),
//   and the carrot and the guard's trail restart there, the carrot then no faster than the
//   first leg's top speed (1.875 L / duration); while the camera keeps up, the carrot, where
//   it is going, is the start, so that the carrot's way stays one continuous path.
// - The camera follows the carrot through the position spring of the camera controller
//   (a critically damped spring with the carrot's velocity fed forward), no faster than
//   twice the first leg's top carrot speed, and looks at the focus. Frames at the frame rate
//   over [0, playTime].
// Thread-safety: a pure function of its arguments (planner and scene are read-only).

#include <cstdint>
#include <vector>

#include "vtp/camera/camera_controller.h"
#include "vtp/planning/planner.h"
#include "vtp/smoothing/smoother.h"

namespace vtp {

struct FlightParams {
  double playTime = 10.0;   // seconds played
  double duration = 10.0;   // transition time of the ease profile (s)
  double replanRate = 5.0;  // replans per second
  double frameRate = 30.0;
  double positionHalfLife = 0.15;
  bool smooth = true;  // smooth each plan (smoothPath) before following it
  SmoothingParams smoothing;
};

struct FlightResult {
  bool started = false;         // the first plan found a path
  PlanResult firstPlan;         // the plan at t = 0
  std::vector<Vec3> firstPath;  // its smoothed polyline
  std::vector<CameraFrame> frames;
  int replans = 0;  // plans after the first
  int failedReplans = 0;
  int cameraReplans = 0;  // replans from the camera's place, fallen behind (counted in replans)
  std::uint64_t expanded = 0, edgesTested = 0, edgesBlocked = 0;  // over every plan
  double searchMs = 0.0, smoothingMs = 0.0;                       // over every plan
};

// `query` gives focus, start, goal, strategy, alpha and rc; its obstacles are ignored
// (the moving `obstacles` are used at each plan's time).
FlightResult fly(const Planner& planner, const Query& query, const std::vector<Obstacle>& obstacles,
                 const FlightParams& params);

// The smoothing context of a query (obstacles inflated by rc, frusta of the uninflated).
SmoothingContext smoothingContext(const Planner& planner, const Query& query);

}  // namespace vtp
