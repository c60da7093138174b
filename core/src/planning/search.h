#pragma once
// Search: one A* query over the roadmap's portal graph (SPEC 3; internal to the planner).
// Its parts live in their own files: obstacles, frusta and edge costs (search.cpp, with the
// search loop), the heuristic and its static-cost refinement (search_heuristic.cpp), and
// attaching start and goal and validating the query (search_attach.cpp).

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <queue>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>

#include "vtp/geometry/ccc.h"
#include "vtp/geometry/double2.h"
#include "vtp/planning/open_set.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/support/input_limits.h"
#include "vtp/visibility/visibility_table.h"

#include "planner_index.h"

namespace vtp::detail {

inline std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// As written in a scenario (13.65, not 13.7): six significant digits.
inline std::string pointText(const Vec3& p) {
  std::ostringstream s;
  s.precision(6);
  s << '(' << p.x << ", " << p.y << ", " << p.z << ')';
  return s.str();
}

// An attachment edge (start to portal, portal to goal, start to goal), tested up front.
struct Attachment {
  std::uint32_t portal = kNoIndex;  // kNoIndex for the direct start-goal edge
  std::uint32_t sphere = kNoIndex;  // parent sphere, kNoIndex outside every sphere
  double cost = kInf;
  bool blocked = false;
};

// Per-node search state, in one 32-byte struct so that a relaxation touches one cache line
// (the sphere of the edge from the parent is found again for the path's nodes only).
struct NodeState {
  double g;
  double h;  // the heuristic, < 0 until computed
  std::uint32_t parent;
  std::int32_t goalEdge;  // index into the goal attachments, -1: none
  std::uint32_t stamp;    // the query that last reset it
  std::uint8_t closed;
  // 1: the edge from the parent lies in a uniform sphere (see Search::uniform), whose
  // portals the parent relaxed all at once; the node need not relax them again.
  std::uint8_t uniformParent;
  std::uint8_t rekeyed;  // 1: h is the refined heuristic's (Search::refine)
};
static_assert(sizeof(NodeState) == 32);

// Per query and sphere (computed on first use): the inflated obstacles that meet it and the
// frusta that can reach it (ranges into the Search's pools), and the cost per metre of an
// edge in it that no frustum reaches, 1 + alpha (1 - v_static).
struct SphereLists {
  std::uint32_t obstacleBegin = 0, obstacleEnd = 0;
  std::uint32_t frustumBegin = 0, frustumEnd = 0;
  double factor = 1.0;
  bool simple() const { return obstacleBegin == obstacleEnd && frustumBegin == frustumEnd; }
};

// The refinement's queue (Search::refine): Dial's buckets of width w with label correction,
// as in delta-stepping, over keys (cost + a consistent heuristic). Entries leave a bucket in
// any order; a node whose cost drops within the bucket being processed is pushed there
// again and processed again, so once bucket b is empty every key below (b + 1) w is final
// (reduced edge costs are >= 0).
// Cheaper per entry than a heap (a push is an index and a push_back). Costs from bucket
// kMaxBuckets - 1 up share it (processed the same way, only slower). Memory is kept.
class BucketQueue {
 public:
  struct Entry {
    double cost;
    std::uint32_t node;
  };
  static constexpr std::size_t kMaxBuckets = std::size_t{1} << 20;
  void reset(double width) {
    for (std::size_t b = 0; b < used_; ++b)
      buckets_[b].clear();
    used_ = 0;
    width_ = width;
    inverse_ = 1.0 / width;
  }
  double width() const { return width_; }
  std::size_t used() const { return used_; }  // buckets 0 to used() - 1 may hold entries
  // An entry of cost `cost` goes to the bucket of `key` (cost + the reverse heuristic), not
  // before bucket `floor`, the one being processed (rounding can put a key a little below
  // the last one taken out; it is processed again there).
  void push(double key, double cost, std::uint32_t node, std::size_t floor = 0) {
    const double x = key * inverse_;
    const std::size_t b =
        std::max(floor, x < static_cast<double>(kMaxBuckets - 1) ? static_cast<std::size_t>(x)
                                                                 : kMaxBuckets - 1);
    if (b >= buckets_.size())
      buckets_.resize(std::max(b + 1, std::min(2 * buckets_.size(), kMaxBuckets)));
    buckets_[b].push_back({cost, node});
    used_ = std::max(used_, b + 1);
  }
  std::vector<Entry>& bucket(std::size_t b) { return buckets_[b]; }

 private:
  std::vector<std::vector<Entry>> buckets_;
  std::size_t used_ = 0;
  double width_ = 1.0, inverse_ = 1.0;
};

// Buffers reused by the queries of one thread: a query resets only what it touches (stamps),
// so a plan() call on a large roadmap allocates and clears nothing in proportion to it.
class SearchScratch {
 public:
  void begin(const void* owner, std::size_t nodes, std::size_t spheres) {
    if (owner != owner_ || nodes != nodes_.size() || spheres != spheres_.size()) {
      owner_ = owner;
      nodes_.assign(nodes, NodeState{});
      reverseCost_.assign(nodes, kInf);
      reverseVia_.assign(nodes, kNoVia);
      reverseBound_.assign(nodes, -1.0);
      reverseTouched_.clear();
      spheres_.assign(spheres, SphereState{});
      obstacleMet_.assign(spheres, 0);
      generation_ = 0;
    }
    if (++generation_ == 0) {  // wrapped: forget every stamp
      for (NodeState& n : nodes_)
        n.stamp = 0;
      for (SphereState& s : spheres_)
        s.stamp = 0;
      std::fill(obstacleMet_.begin(), obstacleMet_.end(), 0);
      generation_ = 1;
    }
    open.clear();
  }
  NodeState& node(std::uint32_t i) { return reset(nodes_[i], generation_); }
  static NodeState& reset(NodeState& n, std::uint32_t generation) {
    if (n.stamp != generation) n = {kInf, -1.0, kNoIndex, -1, generation, 0, 0, 0};
    return n;
  }
  // The refinement's static A* from the goal (Search::refine): per node its tentative cost,
  // H (Search::reverseBound) once computed, and the sphere whose edges it need not relax
  // (the uniform-sphere rule: under static costs every sphere as built is uniform),
  // | kWanted while it is a start portal not yet processed, | kFrontier when it is in the
  // search's open set. Valid only in a query that refined. No stamp test per edge: a node's
  // three entries are first written when its H is computed (the A* computes H for every
  // node it gives a cost or a flag), which lists it, and the next refinement resets the
  // nodes listed (a fifth of the roadmap, where a whole reset wrote 1.5 MB per query).
  static constexpr std::uint32_t kWanted = 0x80000000u, kFrontier = 0x40000000u,
                                 kFlags = kWanted | kFrontier, kNoVia = 0x3fffffffu;
  void resetReverse() {
    for (const std::uint32_t n : reverseTouched_) {
      reverseCost_[n] = kInf;
      reverseVia_[n] = kNoVia;
      reverseBound_[n] = -1.0;
    }
    reverseTouched_.clear();
  }
  double* reverseCosts() { return reverseCost_.data(); }
  // The nodes whose refinement entries were written since the last reset.
  const std::vector<std::uint32_t>& reverseTouched() const { return reverseTouched_; }
  // Node n's H, computed by h(n) on first use.
  template <class F>
  double reverseBound(std::uint32_t n, F&& h) {
    double& b = reverseBound_[n];
    if (b < 0.0) {
      b = h(n);
      reverseTouched_.push_back(n);
    }
    return b;
  }
  std::uint32_t* reverseVias() { return reverseVia_.data(); }
  double reverseCost(std::uint32_t i) const { return reverseCost_[i]; }
  // Per sphere: the generation that tested it against the obstacles << 1 | whether one met
  // it (Search::meetsObstacle).
  std::uint64_t& obstacleMet(std::uint32_t s) { return obstacleMet_[s]; }

  // For loops that must not reload them after every write (aliasing).
  NodeState* nodes() { return nodes_.data(); }
  std::uint32_t generation() const { return generation_; }
  // Sphere s's lists, and whether they were set by this query (else the caller fills them).
  std::pair<SphereLists&, bool> sphere(std::uint32_t s) {
    SphereState& x = spheres_[s];
    const bool known = x.stamp == generation_;
    x.stamp = generation_;
    return {x.lists, known};
  }
  OpenSet open;
  BucketQueue reverseQueue;                         // the refinement's
  std::vector<BucketQueue::Entry> improved;         // the refinement's, per node processed
  std::vector<std::pair<double, double>> frontier;  // the refinement's (f, g - H) of open nodes

 private:
  struct SphereState {
    SphereLists lists;
    std::uint32_t stamp = 0;
  };
  const void* owner_ = nullptr;
  std::uint32_t generation_ = 0;
  AlignedVector<NodeState> nodes_;
  AlignedVector<double> reverseCost_, reverseBound_;
  std::vector<std::uint32_t> reverseVia_, reverseTouched_;
  std::vector<std::uint64_t> obstacleMet_;
  AlignedVector<SphereState> spheres_;
};

// Everything one query computes; local to a plan() call.
class Search {
 public:
  Search(const detail::PlannerIndex& impl, const Query& q, SearchRecord* record, PlanResult& result,
         SearchScratch& scratch)
      : impl_(impl),
        map_(impl.map),
        q_(q),
        record_(record),
        result_(result),
        scratch_(scratch),
        validator_(impl.scene, impl.map.domain, q.cameraRadius) {}

  void run();

 private:
  // Obstacles and frusta that can reach sphere s, and its factor (computed on first use).
  const SphereLists& listsOf(std::uint32_t s);
  // Whether some inflated obstacle meets sphere s: listsOf's test, without its lists
  // (remembered per query).
  bool meetsObstacle(std::uint32_t s);
  // Calls f(k) for each inflated obstacle k meeting the ball, ascending, until f returns
  // false: intersects(sphere, inflated_[k]) two obstacles at a time, in its operation order
  // (so bit for bit the same verdicts).
  template <class F>
  void forObstaclesMeeting(const Ball& sphere, F&& f) const {
    const Double2 cx = splat2(sphere.center.x), cy = splat2(sphere.center.y),
                  cz = splat2(sphere.center.z), rs = splat2(sphere.radius);
    for (std::uint32_t k = 0; k < obstacleX_.size(); k += 2) {
      const Double2 dx = cx - load2(&obstacleX_[k]), dy = cy - load2(&obstacleY_[k]),
                    dz = cz - load2(&obstacleZ_[k]);
      const Double2 r = rs + load2(&obstacleR_[k]);
      const auto hit = dx * dx + dy * dy + dz * dz <= r * r;
      if ((hit[0] | hit[1]) == 0) continue;
      if (hit[0] != 0 && !f(k)) return;
      if (hit[1] != 0 && !f(k + 1)) return;
    }
  }

  double penalty(const Segment& seg, std::uint32_t sphere, const Ball* region);
  // Tests one connection against the candidate obstacles; returns the blocking obstacle or -1.
  int blockingObstacle(const Connection& c, std::uint32_t sphere, int* step);
  int blockingObstacleForEdge(std::uint32_t edge, std::uint32_t sphere, int* step);
  // A sphere is uniform when every edge in it costs its length times l.factor: no obstacle
  // meets it, and no frustum reaches it or the focus does not see it at all (v_static = 0,
  // the cost is 1 + alpha per metre whatever the frusta cover). Within a uniform sphere
  // edge costs satisfy the triangle inequality, so a node reached by an edge in a uniform
  // sphere cannot improve another portal of that sphere: g(u) + c|uv| >= g(p) + c|pu| +
  // c|uv| >= g(p) + c|pv|, which its parent p has offered already.
  // (Only in a sphere whose edges are as built: PlannerIndex::sphereMetric.)
  bool uniform(std::uint32_t s, const SphereLists& l, double vs) const {
    return impl_.sphereMetric[s] != 0 && l.obstacleBegin == l.obstacleEnd &&
           (l.frustumBegin == l.frustumEnd || vs == 0.0);
  }
  // Relaxes the edges adjacent[begin, end) of internal node u, all in `sphere`.
  void relaxGroup(std::uint32_t u, double gu, std::uint32_t sphere, std::uint32_t begin,
                  std::uint32_t end);

  std::vector<Attachment> attach(const Vec3& p, bool isStart);
  bool validate();
  void recordEdge(std::uint32_t from, std::uint32_t to, std::uint32_t sphere, int obstacle,
                  int step, double pen);
  void fail(NoPathReason why, std::string reason) {
    result_.status = PlanResult::Status::NoPath;
    result_.why = why;
    result_.reason = std::move(reason);
  }

  // Static visibility of sphere s from the focus sphere (the table's row, copied once).
  double vStatic(std::uint32_t s) const {
    return s == kNoIndex || vRow_.empty() ? 1.0 : VisibilityTable::dequantise(vRow_[s]);
  }
  void prepareHeuristic(const std::vector<Attachment>& fromStart,
                        const std::vector<Attachment>& toGoal);
  double heuristic(std::uint32_t node) const;  // of an internal node
  // The refinement (Heuristic in planner.h): the static A* from the goal towards the start,
  // then the open set re-keyed with the refined heuristic.
  void refine(const std::vector<Attachment>& fromStart, const std::vector<Attachment>& toGoal);
  bool refined_ = false;
  // K: the refinement's A* from the goal is keyed C + H, H a lower bound on the static cost
  // from the start; a node x with C(x) + H(x) <= K is settled (C exact), every other has
  // C(x) >= K - H(x).
  double settledKey_ = 0.0;
  // H(x): the heuristic's bound (lowerBound) towards the start instead of the goal, on the
  // static cost between the start and x; consistent, computed once per node.
  double reverseBound(std::uint32_t node) const;

  const detail::PlannerIndex& impl_;
  const Roadmap& map_;
  const Query& q_;
  std::vector<std::uint8_t> vRow_;  // raw V(focus sphere, s); empty: no table (all visible)
  // Visibility heuristic (see planner.h): the landmarks usable for this goal (h_l(x) =
  // max(0, |d_l(x) - mid| + half)) and, per level of kVisibleLevels, A, the ranges of d_l
  // over U's portals (lo, hi per landmark) and the bound from U to the goal.
  struct Landmark {
    int index = 0;
    double mid = 0.0, half = 0.0;
  };
  struct Level {
    std::uint8_t raw = 255;  // spheres with raw V at least this form U
    double weight = 0.0;     // A = alpha (1 - level)
    // Per end point (goal; start, for the refinement's H): the bound from U to the point,
    // and the range of landmark slot m (of the point's Dense below) over U's portals,
    // (-big, +big) where it is empty or the slot unused (then it bounds nothing).
    struct Side {
      double toU = 0.0;
      std::array<double, detail::PlannerIndex::kLandmarks> lo{}, hi{};
    };
    Side goal, start;
  };
  std::vector<Level> levels_;
  // The landmarks usable towards point p, reached through the attachments `at`.
  std::vector<Landmark> landmarksToward(const std::vector<Attachment>& at, const Vec3& p) const;
  // The landmarks kept for an end point laid out in fixed slots so that heuristic()'s loops have a
  // constant trip count (the compiler unrolls and vectorises them); unused slots read 0 and bound
  // nothing.
  struct Dense {
    std::array<std::uint32_t, detail::PlannerIndex::kLandmarks> index{};
    std::array<double, detail::PlannerIndex::kLandmarks> mid{}, half{};
    bool identity = false;  // index[m] == m for every slot (all landmarks kept)
  };
  static Dense denseOf(const std::vector<Landmark>& landmarks);
  Dense dense_, startDense_;  // towards the goal, towards the start
  bool startLevels_ = false;  // the levels' start sides are set (the start lies in a sphere)
  // The bound above (the landmarks of d and the levels' side of the point) on the cost
  // between the node and p, the goal or (towardStart) the start.
  double lowerBound(std::uint32_t node, const Vec3& p, const Dense& d, bool towardStart) const;
  SearchRecord* record_;
  PlanResult& result_;

  std::vector<Ball> inflated_;
  // The inflated obstacles' coordinates and radii by component, padded to an even count
  // with balls that meet nothing (listsOf tests them two at a time).
  std::vector<double> obstacleX_, obstacleY_, obstacleZ_, obstacleR_;
  std::vector<ShadowFrustum> frusta_;
  std::vector<FrustumReach> reach_;  // one per frustum
  std::uint32_t focusSphere_ = kNoIndex;
  SearchScratch& scratch_;
  MotionValidator validator_;  // rc of the query, the roadmap's domain
  std::vector<std::uint32_t> obstaclePool_;
  std::vector<ShadowFrustum> frustumPool_;
  // The open set (a binary heap in scratch_) and the heuristic, used by relaxGroup.
  // A node with h = infinity cannot reach the goal (see heuristic()): it never enters the
  // open set.
  void push(const OpenEntry& e) {
    if (e.f < kInf) scratch_.open.push(e);
  }
  double h(std::uint32_t node, NodeState& n) {
    if (n.h < 0.0) n.h = heuristic(node);
    return n.h;
  }
  void relax(std::uint32_t from, double gFrom, std::uint32_t to, NodeState& n, double cost,
             std::uint8_t uniformSphere = 0) {
    const double ng = gFrom + cost;
    if (ng < n.g) {
      n.g = ng;
      n.parent = from;
      n.uniformParent = uniformSphere;
      push({ng + h(to, n), to});
    }
  }
};

}  // namespace vtp::detail
