#pragma once
// Planner: the runtime query of SPEC 3 on a prebuilt roadmap — focus sphere, start and
// goal attachment, obstacle tests per edge (one of the five strategies), shadow-frustum
// penalties, the cost length * (1 + alpha * (1 - v)), A* with deterministic tie-breaking
// and an admissible, consistent heuristic (Heuristic below; every choice finds a path of
// the same, optimal cost). Thread-safety: plan() is const and may run on many threads
// at once (each thread keeps its own search buffers, 32 bytes per portal and per sphere,
// reused by its next queries); the roadmap and scene must outlive the planner.
// The choices where SPEC 3 leaves room (attachment outside every usable ball, open-set
// order, lazy obstacle tests, uniform spheres, the no-path reasons) are in docs/planning.md.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/shadow_frustum.h"
#include "vtp/planning/path.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {

// Outside every sphere a start or goal attaches to at most this many portals, chosen
// nearest first among kAttachCandidates nearest.
inline constexpr int kAttachPortals = 8;
inline constexpr int kAttachCandidates = 64;

// The A* heuristic. All three are consistent, so they find paths of equal (optimal) cost;
// they differ in how many nodes the search expands (docs/planning.md, "Planner heuristic").
// - Euclidean: |x - goal| (SPEC 3; admissible because cost >= length).
// - Visibility (default): a tighter lower bound. L(x) = max(|x - g|, landmark bounds on the
//   graph length to the goal); for each level t of kVisibleLevels, U_t = the spheres with
//   V(focus sphere, s) >= t and A_t = alpha (1 - t): an edge whose parent is outside U_t
//   costs at least (1 + A_t) per metre, and a path either stays outside U_t's portals or
//   goes there and back, so
//     h(x) = max_t (L(x) + A_t * min(L(x), e_t(x) + g_t))
//   with e_t, g_t landmark bounds on the graph length from x to U_t's portals and from
//   them to the goal (g_t = 0 when the goal lies in U_t). The visibility part is left out
//   when the roadmap has no visibility table, alpha is 0, or the goal lies outside every
//   sphere.
//   Refinement: after Query::staticRefineAfter expansions (by default after the start's)
//   the search computes C(x), the exact cost to the goal over the static costs (each edge
//   at length * (1 + alpha (1 - v_static)), which no obstacle or frustum lowers; the goal's
//   attachments at their costs; the same products the search computes): an A* from the
//   goal towards the start (Dial's buckets with label correction, keyed C + H, with H the
//   bound above towards the start instead of the goal; with Strategy::Sphere the spheres
//   an obstacle meets left out, as that test blocks all their edges) up to a key K, where
//   every free start portal is settled or the search's frontier is covered (each open
//   node settled, or with max(f, g + K - H) at least the least g + C of the settled ones).
//   Then h(x) = C(x) where C(x) + H(x) <= K, else max(h(x), K - H(x)) (C(x) >= K - H(x)
//   there), consistent again, and the open set is re-keyed.
//   Costs are unchanged; the search expands little more than the path where the static
//   costs are right. What they cannot know (an obstacle that blocks a passage, a shadow)
//   still costs expansions.
// - Zero: Dijkstra (h = 0), the oracle the tests compare the other two against.
enum class Heuristic { Visibility, Euclidean, Zero };
inline constexpr Heuristic kAllHeuristics[] = {Heuristic::Visibility, Heuristic::Euclidean,
                                               Heuristic::Zero};
// "visibility", "euclidean", "dijkstra" (the CLI's --heuristic and the GUI's names).
constexpr std::string_view name(Heuristic h) {
  return h == Heuristic::Visibility  ? "visibility"
         : h == Heuristic::Euclidean ? "euclidean"
                                     : "dijkstra";
}
inline std::optional<Heuristic> heuristicFromName(std::string_view text) {
  for (Heuristic h : kAllHeuristics)
    if (text == name(h)) return h;
  return std::nullopt;
}
inline constexpr double kVisibleLevels[] = {0.002, 0.25, 0.5};  // t: V > 0, 0.25, 0.5
// The default Query::staticRefineAfter (docs/planning.md, "Planner heuristic": how it was
// chosen): after the start's expansion, when the search's frontier is the start's portals.
inline constexpr std::uint64_t kStaticRefineAfter = 1;
inline constexpr std::uint64_t kNeverRefine = ~std::uint64_t{0};
// The expansions after which a query's refinement starts: 0 counts as 1 (its stop rule needs
// the start's portals open).
inline std::uint64_t refinementStart(std::uint64_t staticRefineAfter) {
  return staticRefineAfter == 0 ? 1 : staticRefineAfter;
}

struct Query {
  Vec3 focus;
  Vec3 start;
  Vec3 goal;
  std::vector<Ball> obstacles;  // at the query's time, NOT inflated (the planner adds rc)
  Strategy strategy = Strategy::Hull;
  double alpha = 1.0;         // visibility weight >= 0
  double cameraRadius = 0.1;  // rc
  Heuristic heuristic = Heuristic::Visibility;
  // Heuristic::Visibility: expansions before the refinement with the exact static cost to
  // the goal (see Heuristic); 0 and 1 refine after the first (the start's), kNeverRefine
  // never.
  std::uint64_t staticRefineAfter = kStaticRefineAfter;
  // For fly() (flight.h): the start is a point of a path this planner returned (a replan
  // from the carrot), joined to a checked start by certified segments, so the inside vote of
  // RayScene::inside is not asked of it; its distance to the geometry still is. The vote,
  // five rays' majority, is fooled by a mesh that is not closed: it called points of
  // willowgarage_office's own returned paths "inside geometry". A caller that sets it vouches
  // for the start.
  bool startInFreeSpace = false;
};

// Add-only records of the search (SPEC 7 stage `search`, `obstacles`, `cones`).
// Search nodes: 0 .. P-1 are the roadmap's portals, P is the start, P + 1 the goal
// (P = roadmap.portals.size(); see startNode and goalNode).
struct SearchRecord {
  std::uint32_t startNode = 0;
  std::uint32_t goalNode = 0;
  struct Expansion {
    std::uint32_t node = 0;  // search node (portal index, or start/goal pseudo nodes)
    double g = 0.0, f = 0.0;
    // The node it was reached from (closed before it; kNoIndex for the start): following
    // parents from any expansion gives A*'s best path to it, the last one's is the coarse path.
    std::uint32_t parent = kNoIndex;
  };
  struct EdgeTest {
    std::uint32_t from = 0, to = 0;
    std::uint32_t sphere = 0;  // parent sphere, kNoIndex for an attachment outside every sphere
    bool blocked = false;
    int obstacle = -1;     // the first obstacle found to block it, -1 when free
    int thesisStep = 0;    // when the strategy is thesis: the step that decided the block
    double penalty = 1.0;  // 1 - covered fraction by frusta
  };
  std::vector<Expansion> expansions;
  std::vector<EdgeTest> edgeTests;
  // The refinement (Heuristic), when it ran: the expansions before it, and the portals whose
  // exact static cost to the goal it settled (C + H <= K), cheapest first.
  std::uint64_t refinedAfter = 0;
  struct Settled {
    std::uint32_t portal = 0;
    double cost = 0.0;  // C, over the static costs
  };
  std::vector<Settled> settledByRefinement;
};

// SPEC 3's cost of a metre of path seen from the focus with visibility v in [0, 1]:
// 1 + alpha (1 - v). An edge costs its length times this (times the frusta's penalty).
inline double costPerMetre(double alpha, double visibility) {
  return 1.0 + alpha * (1.0 - visibility);
}

// Why there is no path: what tests, the CLI's JSON ("reason_code") and the GUI branch on;
// PlanResult::reason says it in words with the numbers.
enum class NoPathReason : std::uint8_t {
  None,                  // a path was found
  InvalidQuery,          // non-finite or out-of-limit numbers
  CameraRadiusAboveMap,  // the query's camera radius exceeds the roadmap's rc_b
  FocusInsideGeometry,
  StartInsideGeometry,
  GoalInsideGeometry,
  StartNearGeometry,  // outside the geometry, but closer to it than the camera radius
  GoalNearGeometry,
  StartOutsideDomain,
  GoalOutsideDomain,
  StartInsideObstacle,  // inside an obstacle inflated by the camera radius
  GoalInsideObstacle,
  StartNotConnected,  // no ball contains it and no portal is in clear straight view
  GoalNotConnected,
  StartBlocked,  // every connection from the start is blocked by obstacles
  GoalBlocked,
  DifferentComponents,      // start and goal in different components of the roadmap
  ObstaclesBlockEveryPath,  // the search exhausted the graph
};
// snake_case names: "start_inside_geometry", "different_components", ...
std::string_view name(NoPathReason r);

struct PlanResult {
  enum class Status { Ok, NoPath };
  Status status = Status::NoPath;
  NoPathReason why = NoPathReason::None;
  std::string reason;  // for NoPath: which of start, goal, focus is the problem, or why
  CoarsePath coarse;
  std::uint64_t expanded = 0;
  std::uint64_t edgesTested = 0;   // edges whose obstacle tests ran (attachments included)
  std::uint64_t edgesBlocked = 0;  // of those, blocked by an inflated obstacle
  // Nodes the refinement's Dijkstra processed (0: the search ended before it; Heuristic); a
  // node whose cost dropped within the bucket being processed counts again.
  std::uint64_t staticSettled = 0;
  double searchMs = 0.0;  // the whole plan() call
  std::uint32_t focusSphere = kNoIndex;
  std::vector<ShadowFrustum> frusta;  // of the uninflated obstacles from the focus
};

// The shadow frusta of the (uninflated) obstacles seen from the focus; balls that contain
// the focus cast none.
std::vector<ShadowFrustum> shadowFrusta(const Vec3& focus, const std::vector<Ball>& obstacles);

class Planner {
 public:
  Planner(const Roadmap& roadmap, const RayScene& scene);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  PlanResult plan(const Query& q, SearchRecord* record = nullptr) const;

  // SPEC 3 "Focus sphere": the sphere containing p whose center is nearest, else the sphere
  // whose surface is nearest; kNoIndex when the roadmap has no spheres.
  std::uint32_t focusSphere(const Vec3& p) const;

  const Roadmap& roadmap() const;
  const RayScene& scene() const;
  // The scene's length unit, as `vtp build` measures it (roadmap/scene_scale.h, on the
  // roadmap's domain with its seed): 1 for a scene in metres, 1000 for one in millimetres,
  // whatever r_min and r_max were chosen. The smoothing's and the metrics' fixed lengths
  // (their tolerances, steps and margins) are in it, so that a scaled copy of a scene is
  // smoothed and measured alike (a millimetre copy of a house got 4 smoothed points where
  // the metre one got 12).
  double lengthUnit() const { return lengthUnit_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double lengthUnit_ = 1.0;
};

}  // namespace vtp
