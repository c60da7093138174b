#pragma once
// Path post-processing (SPEC 4, thesis ch. 5): occlusion maps per portal, regular
// smoothing within the disks, the skip rule, the adapted smoothing with the recursive
// subDivide and frozen inserted points, the thesis's cases 1 to 3.
//
// Per iteration, for every non-frozen inner point n_i with neighbours n_{i-1}, n_{i+1}:
//  - case 4 (neither neighbour inside a frustum) and the direct connection n_{i-1}n_{i+1}
//    meets an inflated obstacle or a frustum: adapted smoothing, subDivide on n_i's
//    occlusion map; the points it yields replace n_i and are frozen;
//  - otherwise regular smoothing: skip n_i when the direct connection keeps static
//    clearance rc, meets no inflated obstacle and (case 4 only) enters no frustum; else move
//    n_i within its disk to the minimiser of |n_{i-1} - x| + |x - n_{i+1}|, restricted to
//    visible texels when the node has an occlusion map that restricts it.
// Every move, skip and subDivide result is checked on its new segments: static clearance
// at least rc and inside the roadmap's domain (MotionValidator, exact); no inflated
// obstacle met deeper than before (none when the old segments met none); and (outside cases
// 1 to 3) no more frustum-covered length than before (plus adaptedFrustumSlack for subDivide). A
// rejected move is halved toward the old position up to 4 times, then the old position is kept.
// Occlusion maps are computed lazily, only for nodes whose parent spheres (of the segments
// before and after) are partially visible from the focus sphere (0 < V < 1) or whose disk a
// frustum may cut, and for any node subDivide needs.
// Robustness: clearance is exact segment-to-triangle distance in double (motion_validator.h);
// a coarse path in the roadmap's usable balls stays in the free configuration space.
// Thread-safety: smoothPath is a pure function of its arguments (the scene is read-only).

#include <cstdint>
#include <vector>

#include "vtp/geometry/shadow_frustum.h"
#include "vtp/planning/path.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/smoothing/occlusion_map.h"

namespace vtp {

struct SmoothingParams {
  int texels = 32;  // occlusion map resolution (texels per side)
  // Lengths in the scene's unit (SmoothingContext::lengthUnit; metres in a metre scene).
  double threshold = 1e-3;  // stop when the largest move is below this
  int maxIterations = 50;
  int subdivideDepth = 4;            // recursion cap of subDivide
  double subdivideMinLength = 1e-2;  // subDivide's "threshold reached": shorter halves stop
  // Frustum-covered length a subDivide result may add: the thesis accepts "some
  // smaller segment parts still intersecting the cone" (texel resolution, chords).
  double adaptedFrustumSlack = 0.05;
  bool allowSkips = true;
  // Compute an occlusion map for every inner node, for the record (tests, GUI); the path is
  // the same as without (a map restricts a node's moves only where the focus is partly
  // seen or a frustum may cut its disk).
  bool alwaysMap = false;
};

struct SmoothingContext {
  const Roadmap* roadmap = nullptr;  // may be null: no static visibility (V treated as 1)
  const RayScene* scene = nullptr;   // may be null: no static clearance or occlusion
  Vec3 focus;
  std::vector<Ball> obstacles;        // inflated by the camera radius
  std::vector<ShadowFrustum> frusta;  // of the (uninflated) obstacles from the focus
  double cameraRadius = 0.1;
  // The scene's length unit (Planner::lengthUnit): SmoothingParams' lengths
  // (threshold, subdivideMinLength, adaptedFrustumSlack) and the push-out margin are in it.
  double lengthUnit = 1.0;
  // The focus sphere of SPEC 3; kNoIndex: found here (the containing sphere with the
  // nearest center, else the nearest sphere).
  std::uint32_t focusSphere = kNoIndex;
};

// Add-only records for the `smoothing` stage (iterations and subDivide calls).
struct SmoothingRecord {
  struct Step {
    int iteration = 0;
    int node = 0;  // index into the path being smoothed (at that moment)
    enum class Kind { Move, Skip, SubDivide, Reject } kind = Kind::Move;
    Vec3 before, after;  // SubDivide: before = the midpoint, after = its projection
    Vec3 candidate;      // Move: the unrestricted minimiser on the disk
    int depth = 0;       // subDivide recursion depth (1 for the first call)
    int owner = -1;      // index of the coarse node the point belongs to
    // Move and Reject: where the move aimed (the candidate, or the occlusion map's best
    // allowed texel), how often it was halved toward `before` (Reject: every try failed),
    // and what refused the full move (None when it was taken whole).
    Vec3 target;
    int halvings = 0;
    enum class Refusal {
      None,
      Texel,      // the new point's texel of the occlusion map is not allowed
      Obstacle,   // a new segment goes deeper into an inflated obstacle
      Shadow,     // the new segments spend more length in the frusta
      Clearance,  // a new segment comes closer than rc to the geometry or leaves the domain
    } refused = Refusal::None;
    // Skip and SubDivide: the ends of the straight way they judged (a skip's neighbours, a
    // subDivide call's half). SubDivide: what that way met first, the inflated obstacle and
    // the shadow frustum (indices into the query's obstacles and frusta, -1: none) and the
    // length it runs inside each.
    Vec3 wayFrom, wayTo;
    int metObstacle = -1, metFrustum = -1;
    double obstacleLength = 0.0, frustumLength = 0.0;
    // Skip: whether the frustum rule held (case 4: no neighbour inside a frustum), and
    // whether the node's occlusion map made the skip keep the static visibility too.
    bool frustumRule = true;
    bool visibilityKept = false;
  };
  struct Map {
    int owner = -1;  // coarse node index
    std::uint32_t portal = kNoIndex;
    OcclusionMap map;
  };
  // One adapted smoothing of a node (thesis 5.1): its subDivide calls, recursion included,
  // are steps[firstStep, firstStep + calls); `points` are the points they inserted, in path
  // order (a call's point is inserted unless it lies closer than subdivideMinLength to an end
  // of its half). Pushed after the calls, when the result is judged: accepted, the points
  // replaced node `node` (and are frozen); else the node is smoothed regularly.
  struct SubDivision {
    int iteration = 0;
    int node = 0;    // index into the path being smoothed (at that moment)
    int owner = -1;  // coarse node index
    int firstStep = 0;
    int calls = 0;
    int depth = 0;  // the deepest call's depth
    std::vector<Vec3> points;
    bool accepted = false;
  };
  std::vector<Step> steps;
  std::vector<SubDivision> subdivisions;
  std::vector<Vec3> initial;                  // the coarse path's points
  std::vector<std::vector<Vec3>> iterations;  // the path after each iteration
  std::vector<Map> maps;                      // every occlusion map computed
};

struct SmoothedPath {
  std::vector<Vec3> points;  // the final polyline, start to goal
  std::vector<int> owner;    // per point: the coarse node it belongs to
  std::vector<bool> frozen;  // per point: inserted by subDivide (never moved again)
  int iterations = 0;
  int subdivisions = 0;  // accepted subDivide results
  double ms = 0.0;
};

SmoothedPath smoothPath(const CoarsePath& coarse, const SmoothingContext& context,
                        const SmoothingParams& params = {}, SmoothingRecord* record = nullptr);

// The point of the disk minimising |a - x| + |x - b|: the crossing of segment ab (or of a
// to b mirrored through the plane when both lie on one side) when it lies in the disk, else
// the best rim point (dense sampling, then golden-section refinement; to about 1e-12 rad).
Vec3 minimiseOnDisk(const Disk& d, const Vec3& a, const Vec3& b);

}  // namespace vtp
