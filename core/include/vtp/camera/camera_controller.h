#pragma once
// Camera controller (SPEC 5): a point moves along the path by arc length with an
// ease-in/ease-out profile over the transition time; the camera follows it with a
// critically damped spring and looks at the focus through a second damped spring.
//
// - The moving point g(t) follows the polyline itself (no curve fitting, so it never leaves
//   the smoothed path's clearance); its arc length is s(t) = L * q(t / duration) with the
//   quintic smootherstep q(x) = 6x^5 - 15x^4 + 10x^3: zero speed and zero acceleration at
//   both ends, peak speed 1.875 L / duration at mid-time.
// - Position spring, critically damped with the target's velocity fed forward:
//   x'' = w^2 (g - x) + 2 w (g' - x'), so the error e = x - g obeys e'' + 2 w e' + w^2 e = -g''.
//   Between two frames g is taken as linear (the chord of the path between the frames), and
//   the error is advanced in closed form, e(t) = (e0 + (e0' + w e0) t) exp(-w t): exact for
//   that target and stable for any dt. Corners are rounded by the spring (the error decays
//   with the half-life), instead of being cut by a lagging camera.
// - Look-at spring: the same update with a target at rest at the focus (no feed-forward).
// - Half-life h: (1 + w h) exp(-w h) = 1/2, i.e. w = 1.6783469900166603 / h.
// - Frames at t = k / frameRate for t in [0, duration], then on past the duration (the
//   settle phase) until both the position is within settleTolerance of the goal and the
//   look-at within settleTolerance of the focus, or for at most maxSettle seconds. The last
//   frame is the first that meets the tolerance.
// Thread-safety: pure functions.

#include <optional>
#include <string>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/vec3.h"
#include "vtp/scene/motion_validator.h"

namespace vtp {

// Spring state, e.g. to continue a flight across a replan without a jump.
struct CameraState {
  Vec3 position;
  Vec3 velocity;
  Vec3 lookAt;
  Vec3 lookVelocity;
};

struct CameraParams {
  double duration = 5.0;           // transition time (s)
  double frameRate = 30.0;         // frames per second
  double positionHalfLife = 0.15;  // spring response (s) of the position
  double lookHalfLife = 0.25;      // spring response (s) of the look-at point
  double settleTolerance = 1e-4;   // metres in a metre scene (scale it by the scene's unit)
  double maxSettle = 3.0;          // seconds sampled past the duration at most
  // Where the springs start; default: at rest, the position at the path's start and the
  // look-at on the focus.
  std::optional<CameraState> initial;
  // The clearance guard (SPEC 2.0, guardedMove): when set, a frame whose move from the
  // previous frame the validator rejects (a spring cutting a corner toward a wall or out of
  // the domain) goes back onto the path instead, at the target's velocity.
  const MotionValidator* validator = nullptr;
  // Obstacle balls the guard keeps the camera radius from as well (the obstacles where the
  // path was planned; the flight's replanning handles obstacles that move).
  std::vector<Ball> keepOut;
};

struct CameraFrame {
  double t = 0.0;
  Vec3 position;
  Vec3 lookAt;
  Vec3 target;    // the eased point on the path at time t
  Vec3 velocity;  // of the camera position
};

// Empty path: no frames. Non-positive duration: the target sits at the goal from t = 0.
std::vector<CameraFrame> followPath(const std::vector<Vec3>& path, const Vec3& focus,
                                    const CameraParams& params = {});

// The spring state at a frame (to continue a flight from it).
CameraState stateAt(const CameraFrame& frame, const Vec3& lookVelocity = {});

// The clearance guard of both camera followers: where the camera goes from `from` when the
// spring proposes `to` and the target moved along `path` from arc length s0 to s1.
// - `to`, when that move is valid and so is the straight way from `to` to the target (the
//   point at s1): the next frame's window starts there, so a camera the spring took can
//   always go back onto the path.
// - Else a point of the path that a valid straight move reaches: among the target, the
//   path's vertices between s0 and s1 and the target's last place (s0), the one nearest to
//   `to` when the spring's move itself was valid (the least jump), else the furthest along
//   (a camera held back catches up); then the path's point closest to `from` and the 8
//   vertices after it (up to s1), the same way (a camera left behind a corner goes on along
//   the path).
// - Else `from` (no move this frame).
// A frame-to-frame move is then always certified. A valid move also keeps the camera radius
// from every ball of keepOut.
Vec3 guardedMove(const MotionValidator& validator, const std::vector<Vec3>& path, double s0,
                 double s1, const Vec3& from, const Vec3& to, bool* snapped = nullptr,
                 const std::vector<Ball>& keepOut = {});

// Arc length of the polyline and the point at arc length s (clamped to [0, length]).
double polylineLength(const std::vector<Vec3>& path);
Vec3 pointAtArcLength(const std::vector<Vec3>& path, double s);
// The arc length of the polyline's point closest to p (the first such point on a tie; 0 for
// an empty path).
double arcLengthOfClosestPoint(const std::vector<Vec3>& path, const Vec3& p);

// The ease profile q(x) on [0, 1] (clamped outside) and its derivative.
double easeProfile(double x);
double easeProfileDerivative(double x);

// CSV: header "t,x,y,z,look_x,look_y,look_z", one line per frame, %.9g.
std::string trajectoryCsv(const std::vector<CameraFrame>& frames);
// JSON: {"frames": [{"t": t, "position": [x, y, z], "look_at": [x, y, z]}, ...]}.
std::string trajectoryJson(const std::vector<CameraFrame>& frames);

}  // namespace vtp
