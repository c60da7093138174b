#pragma once
// The coarse path of the visibility-aware A* (SPEC 3): a sequence of nodes from start to
// goal; inner nodes are portal centers (their disks bound how far smoothing may move them).

#include <cstdint>
#include <optional>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/disk.h"

namespace vtp {

inline constexpr std::uint32_t kNoIndex = 0xffffffffu;

struct PathNode {
  Vec3 point;                       // the node (portal center, start or goal)
  std::uint32_t portal = kNoIndex;  // roadmap portal, kNoIndex for start and goal
  std::optional<Disk> disk;         // the portal's disk (not for start and goal)
  // Parent sphere of the segment from this node to the next one (kNoIndex when the
  // segment leaves the roadmap: an attachment outside every sphere).
  std::uint32_t sphereToNext = kNoIndex;
};

struct CoarsePath {
  std::vector<PathNode> nodes;  // nodes.front() is the start, nodes.back() the goal
  double cost = 0.0;
};

// A moving obstacle: a ball that moves with constant velocity, or along keyframes
// (piecewise linear in time, held before the first and after the last). Named
// ObstacleKeyframe so that it does not clash with io/scenario.h's Keyframe.
struct ObstacleKeyframe {
  double t = 0.0;
  Vec3 center;
};
struct Obstacle {
  Ball ball;                                // at time 0 (the radius is constant)
  Vec3 velocity;                            // used when keyframes is empty
  std::vector<ObstacleKeyframe> keyframes;  // strictly increasing t
  Ball at(double time) const;
  // Whether it ever leaves its place at time 0 (a velocity, or keyframes that differ).
  bool moves() const;
};

// The obstacle with its ball at time 0 put at `atZero` (and its radius taken from it): a
// keyframed obstacle's keyframes move by the same displacement, so that an obstacle dragged
// in the GUI takes its motion with it; a velocity goes on from the new place.
Obstacle movedTo(Obstacle o, const Ball& atZero);

// The obstacles' balls at one time.
std::vector<Ball> obstaclesAt(const std::vector<Obstacle>& obstacles, double time);

}  // namespace vtp
