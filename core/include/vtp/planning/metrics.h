#pragma once
// Path metrics (SPEC 6): how a path is judged, computed from the path alone by ray casts
// and distance queries, independently of the planner's estimates (V, cone penalties).
// Thread-safety: measurePath is a pure function of its arguments (the scene is read-only).

#include <span>
#include <vector>

#include "vtp/planning/path.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {

// Lengths in the scene's unit (MetricsInput::lengthUnit; metres in a metre scene).
struct MetricsParams {
  double visibilityStep = 0.05;     // arc length between visibility samples
  int maxVisibilitySamples = 2000;  // the step grows so that the count stays within this
  double clearanceCap = 1e3;        // distances beyond this are reported as this
};

struct PathMetrics {
  double length = 0.0;      // arc length (m)
  double visibility = 0.0;  // fraction of arc length from which the focus is visible, [0, 1]
  // Smallest distance to the static geometry: exact per segment (RayScene::segmentDistance),
  // capped at clearanceCap.
  double clearanceStatic = 0.0;
  // Smallest distance to an obstacle's surface (uninflated balls); negative is an
  // intrusion; +infinity without obstacles. Exact per segment (for a timed path: exact
  // for obstacles that move linearly between the segment's two times).
  double clearanceObstacles = 0.0;
  double smoothness = 0.0;  // sum of |turning angle| at inner vertices / length (rad/m)
  int visibilitySamples = 0;
};

struct MetricsInput {
  const RayScene* scene = nullptr;
  Vec3 focus;
  std::vector<Obstacle> obstacles;  // moving balls, NOT inflated
  // Time at each path vertex (linear in between), or empty: every point at startTime.
  std::vector<double> times;
  double startTime = 0.0;
  // The scene's length unit (Planner::lengthUnit): MetricsParams' lengths
  // are in it.
  double lengthUnit = 1.0;
};

// Visibility: a sample sees the focus when the segment to it is blocked neither by the
// static geometry (RayScene::occluded) nor by an obstacle ball at the sample's time;
// balls that contain the focus are ignored. Samples sit at the middles of equal arc-length
// pieces, so each one stands for the same length. A zero-length path is one sample.
PathMetrics measurePath(std::span<const Vec3> path, const MetricsInput& input,
                        const MetricsParams& params = {});

// Smallest exact distance from the polyline (or its one point) to the geometry, at most cap.
double staticClearance(const RayScene& scene, std::span<const Vec3> path, double cap);

// Smallest distance from the polyline to an obstacle's surface (negative: an intrusion;
// +infinity without obstacles). times: per vertex, linear in between, or empty (every
// point at startTime). Exact: segments are split at the obstacles' keyframe times.
double obstacleClearance(std::span<const Vec3> path, const std::vector<Obstacle>& obstacles,
                         std::span<const double> times, double startTime);

// The node points of a coarse path, start to goal.
std::vector<Vec3> pathPoints(const CoarsePath& path);

}  // namespace vtp
