#include "vtp/planning/planner.h"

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

namespace vtp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Allocates on 64-byte boundaries, so that a 64-byte landmark row or a 32-byte node state
// never straddles two cache lines (std::vector only guarantees 16).
template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) {}  // NOLINT: rebinding
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const {
    return true;
  }
};
template <class T>
using AlignedVector = std::vector<T, CacheAligned<T>>;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string pointText(const Vec3& p) {
  return "(" + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.z) + ")";
}

// An attachment edge (start to portal, portal to goal, start to goal), tested up front.
struct Attachment {
  std::uint32_t portal = kNoIndex;  // kNoIndex for the direct start-goal edge
  std::uint32_t sphere = kNoIndex;  // parent sphere, kNoIndex outside every sphere
  double cost = kInf;
  bool blocked = false;
};

// A dense uniform grid over balls for point location: every ball is listed in each cell its
// bounding box overlaps (ids ascending), so the balls containing a point are among the
// ids of the point's one cell.
class BallGrid {
 public:
  void build(const std::vector<Ball>& balls) {
    if (balls.empty()) return;
    Aabb box;
    double radii = 0.0;
    for (const Ball& b : balls) {
      box.extend(b.center - Vec3{b.radius, b.radius, b.radius});
      box.extend(b.center + Vec3{b.radius, b.radius, b.radius});
      radii += b.radius;
    }
    lo_ = box.lo;
    const Vec3 ext = box.size();
    // Cells about the mean diameter, at most kMaxCells of them.
    double cell = std::max(2.0 * radii / static_cast<double>(balls.size()), 1e-9);
    auto count = [&](double c) {
      return (std::floor(ext.x / c) + 1) * (std::floor(ext.y / c) + 1) *
             (std::floor(ext.z / c) + 1);
    };
    while (count(cell) > kMaxCells)
      cell *= 1.25;
    inv_ = 1.0 / cell;
    n_[0] = static_cast<int>(std::floor(ext.x * inv_)) + 1;
    n_[1] = static_cast<int>(std::floor(ext.y * inv_)) + 1;
    n_[2] = static_cast<int>(std::floor(ext.z * inv_)) + 1;
    const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    std::vector<std::uint32_t> fill(cells + 1, 0);
    auto forCells = [&](const Ball& b, auto&& f) {
      const Vec3 r{b.radius, b.radius, b.radius};
      int a[3], z[3];
      axisRange(b.center - r, b.center + r, a, z);
      for (int k = a[2]; k <= z[2]; ++k)
        for (int j = a[1]; j <= z[1]; ++j)
          for (int i = a[0]; i <= z[0]; ++i)
            f((static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i);
    };
    for (const Ball& b : balls)
      forCells(b, [&](std::size_t c) { ++fill[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c)
      fill[c + 1] += fill[c];
    begin_ = fill;
    ids_.resize(fill[cells]);
    for (std::uint32_t id = 0; id < balls.size(); ++id)
      forCells(balls[id], [&](std::size_t c) { ids_[fill[c]++] = id; });
  }

  // The candidate ids (ascending) for balls containing p; empty outside the grid.
  std::span<const std::uint32_t> candidates(const Vec3& p) const {
    if (begin_.empty()) return {};
    int c[3];
    const double v[3] = {p.x, p.y, p.z}, l[3] = {lo_.x, lo_.y, lo_.z};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((v[a] - l[a]) * inv_);
      if (!(f >= 0.0) || f >= n_[a]) return {};
      c[a] = static_cast<int>(f);
    }
    const std::size_t cell = (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
    return {ids_.data() + begin_[cell], begin_[cell + 1] - begin_[cell]};
  }

 private:
  static constexpr double kMaxCells = 4e6;
  void axisRange(const Vec3& a, const Vec3& b, int* from, int* to) const {
    const double x0[3] = {a.x, a.y, a.z}, x1[3] = {b.x, b.y, b.z}, l[3] = {lo_.x, lo_.y, lo_.z};
    for (int k = 0; k < 3; ++k) {
      from[k] = std::clamp(static_cast<int>(std::floor((x0[k] - l[k]) * inv_)), 0, n_[k] - 1);
      to[k] = std::clamp(static_cast<int>(std::floor((x1[k] - l[k]) * inv_)), 0, n_[k] - 1);
    }
  }
  Vec3 lo_;
  double inv_ = 1.0;
  int n_[3] = {0, 0, 0};
  std::vector<std::uint32_t> begin_, ids_;
};

}  // namespace

std::vector<ShadowFrustum> shadowFrusta(const Vec3& focus, const std::vector<Ball>& obstacles) {
  std::vector<ShadowFrustum> out;
  out.reserve(obstacles.size());
  for (const Ball& b : obstacles) {
    if (auto s = makeShadowFrustum(focus, b)) out.push_back(*s);
  }
  return out;
}

namespace detail {

// The planner's query-independent index of the roadmap (Planner::Impl).
//
// Search nodes are the portals renumbered in Morton order of their centers ("internal"
// indices; order[] maps back to roadmap portals, rank[] forward), so that the neighbours
// of a node, their adjacency lists, centers and landmark rows lie close in memory.
struct PlannerIndex {
  const Roadmap& map;
  const RayScene& scene;
  std::uint32_t portalCount = 0;
  std::vector<std::uint32_t> order, rank;  // internal -> portal, portal -> internal
  std::vector<Vec3> centers;               // per internal node: the portal's center
  // Portals of each sphere (CSR, roadmap portal indices).
  std::vector<std::uint32_t> spherePortalBegin, spherePortals;
  // Adjacency per internal node (CSR), the edge's length copied here (the search reads it
  // for every neighbour). A portal's edges lie in one of its two spheres: each node's list
  // holds first the edges in sphere A of its portal, then those in sphere B (adjacentSplit),
  // so the search looks up per-sphere state once per group, not once per edge.
  struct Adjacent {
    double length;
    std::uint32_t other;  // internal index of the other portal
    std::uint32_t edge;   // roadmap edge index
  };
  std::vector<std::uint32_t> adjacentBegin, adjacentSplit;
  AlignedVector<Adjacent> adjacent;
  std::vector<std::array<std::uint32_t, 2>> nodeSpheres;  // per internal node: sphere A, B
  // The obstacle-independent part of each edge's CCC test, prepared when the edge is first
  // tested (an edge in a sphere with obstacles): a large roadmap has ~800k edges, of which a
  // query tests thousands, and preparing them all took a third of `vtp plan`'s start and
  // 440 MB. State per edge: 0 empty, 1 being prepared, 2 ready (any thread may prepare).
  static_assert(std::is_trivially_destructible_v<PreparedCcc>);
  std::unique_ptr<std::atomic<std::uint8_t>[]> preparedState;
  std::unique_ptr<unsigned char[]> preparedStore;  // raw: untouched until an edge is prepared

  const PreparedCcc& preparedEdge(std::uint32_t e, std::optional<PreparedCcc>& scratch) const {
    std::atomic<std::uint8_t>& state = preparedState[e];
    auto* slot = reinterpret_cast<PreparedCcc*>(preparedStore.get()) + e;
    std::uint8_t s = state.load(std::memory_order_acquire);
    if (s == 2) return *std::launder(slot);
    const GraphEdge& g = map.edges[e];
    const Ccc ccc{map.portals[g.portalA].disk, map.portals[g.portalB].disk};
    if (s == 0 && state.compare_exchange_strong(s, 1, std::memory_order_acq_rel)) {
      new (slot) PreparedCcc(prepare(ccc));
      state.store(2, std::memory_order_release);
      return *std::launder(slot);
    }
    return scratch.emplace(prepare(ccc));  // another thread is preparing it right now
  }
  // Landmarks for the length lower bound (ALT): graph distances (edge lengths) from each
  // landmark to every node, node-major (landmarkDist[internal * landmarkCount + l]);
  // infinity where the landmark's component does not reach.
  static constexpr int kLandmarks = 8;
  int landmarkCount = 0;
  AlignedVector<double> landmarkDist;
  // Per sphere and landmark, the range of d_l over the sphere's portals (sphere-major,
  // lo then hi); an empty range (lo > hi) where no portal of the sphere is reached.
  std::vector<double> sphereLandmarkRange;
  // A quarter of the mean edge length: the refinement's bucket width per unit of cost
  // factor (Search::refine; any width > 0 gives the same costs).
  double reverseBucketLength = 1.0;
  BallGrid sphereGrid;                     // point location: the spheres containing a point
  std::vector<std::uint8_t> sphereMetric;  // per sphere: 1 where its edges are as built

  PlannerIndex(const Roadmap& m, const RayScene& s) : map(m), scene(s) {
    portalCount = static_cast<std::uint32_t>(map.portals.size());
    const std::size_t n = map.spheres.size();
    // Portals per sphere.
    std::vector<std::uint32_t> count(n + 1, 0);
    for (const Portal& p : map.portals) {
      ++count[p.sphereA];
      ++count[p.sphereB];
    }
    spherePortalBegin.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      spherePortalBegin[i + 1] = spherePortalBegin[i] + count[i];
    spherePortals.resize(spherePortalBegin[n]);
    std::vector<std::uint32_t> fill(spherePortalBegin.begin(), spherePortalBegin.end() - 1);
    for (std::uint32_t k = 0; k < portalCount; ++k) {
      spherePortals[fill[map.portals[k].sphereA]++] = k;
      spherePortals[fill[map.portals[k].sphereB]++] = k;
    }
    buildOrder();
    // Adjacency per node, in roadmap edge order (deterministic).
    std::vector<std::uint32_t> degree(portalCount + 1, 0);
    for (const GraphEdge& e : map.edges) {
      ++degree[rank[e.portalA]];
      ++degree[rank[e.portalB]];
    }
    adjacentBegin.assign(portalCount + 1, 0);
    for (std::uint32_t k = 0; k < portalCount; ++k)
      adjacentBegin[k + 1] = adjacentBegin[k] + degree[k];
    adjacent.resize(adjacentBegin[portalCount]);
    nodeSpheres.resize(portalCount);
    for (std::uint32_t k = 0; k < portalCount; ++k)
      nodeSpheres[k] = {map.portals[order[k]].sphereA, map.portals[order[k]].sphereB};
    // Two passes over the edges: those in each node's sphere A, then the rest (sphere B).
    adjacentSplit.assign(portalCount, 0);
    std::vector<std::uint32_t> at(adjacentBegin.begin(), adjacentBegin.end() - 1);
    for (int pass = 0; pass < 2; ++pass) {
      for (std::uint32_t e = 0; e < map.edges.size(); ++e) {
        const GraphEdge& g = map.edges[e];
        const std::uint32_t a = rank[g.portalA], b = rank[g.portalB];
        if ((g.sphere == nodeSpheres[a][0]) == (pass == 0)) adjacent[at[a]++] = {g.length, b, e};
        if ((g.sphere == nodeSpheres[b][0]) == (pass == 0)) adjacent[at[b]++] = {g.length, a, e};
      }
      if (pass == 0)
        for (std::uint32_t k = 0; k < portalCount; ++k)
          adjacentSplit[k] = at[k];
    }
    // Spheres whose edges are those the roadmap builder makes (every pair of the sphere's
    // portals once, at the distance of their centers): only there does the triangle
    // inequality hold along edges, which the uniform-sphere rule needs; a roadmap file may
    // hold fewer or other edges, and its spheres then relax every edge.
    {
      std::vector<std::array<std::uint32_t, 3>> pairs;
      pairs.reserve(map.edges.size());
      sphereMetric.assign(n, 1);
      std::vector<std::uint64_t> edgesIn(n, 0), distinct(n, 0);
      for (const GraphEdge& g : map.edges) {
        const double d =
            distance(map.portals[g.portalA].disk.center, map.portals[g.portalB].disk.center);
        if (!(g.length == d)) sphereMetric[g.sphere] = 0;
        ++edgesIn[g.sphere];
        pairs.push_back({g.sphere, std::min(g.portalA, g.portalB), std::max(g.portalA, g.portalB)});
      }
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      for (const auto& pr : pairs)
        if (pr[1] != pr[2]) ++distinct[pr[0]];
      // Every pair once: as many distinct pairs as edges (no repeats, no loops), all of them.
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t k = count[i];
        if (edgesIn[i] != distinct[i] || distinct[i] != k * (k - 1) / 2) sphereMetric[i] = 0;
      }
    }
    preparedState = std::make_unique<std::atomic<std::uint8_t>[]>(map.edges.size());
    preparedStore.reset(new unsigned char[map.edges.size() * sizeof(PreparedCcc)]);
    buildLandmarks();
    sphereGrid.build(map.spheres);
    double total = 0.0;
    for (const GraphEdge& e : map.edges)
      total += e.length;
    if (!map.edges.empty() && total > 0.0 && std::isfinite(total))
      reverseBucketLength = 0.25 * total / static_cast<double>(map.edges.size());
  }

  // Morton (Z-order) numbering of the portal centers on a 2^21 grid per axis; ties by index.
  void buildOrder() {
    Aabb box;
    for (const Portal& p : map.portals)
      box.extend(p.disk.center);
    const Vec3 ext = box.size();
    const double scale = 2097151.0 / std::max({ext.x, ext.y, ext.z, 1e-12});
    auto spread = [](std::uint64_t v) {  // 21 bits -> every third of 63
      v &= 0x1fffff;
      v = (v | v << 32) & 0x1f00000000ffffull;
      v = (v | v << 16) & 0x1f0000ff0000ffull;
      v = (v | v << 8) & 0x100f00f00f00f00full;
      v = (v | v << 4) & 0x10c30c30c30c30c3ull;
      v = (v | v << 2) & 0x1249249249249249ull;
      return v;
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(portalCount);
    for (std::uint32_t k = 0; k < portalCount; ++k) {
      const Vec3 c = (map.portals[k].disk.center - box.lo) * scale;
      const auto q = [](double v) { return static_cast<std::uint64_t>(std::max(0.0, v)); };
      keys[k] = {spread(q(c.x)) | spread(q(c.y)) << 1 | spread(q(c.z)) << 2, k};
    }
    std::sort(keys.begin(), keys.end());
    order.resize(portalCount);
    rank.resize(portalCount);
    centers.resize(portalCount);
    for (std::uint32_t i = 0; i < portalCount; ++i) {
      order[i] = keys[i].second;
      rank[keys[i].second] = i;
      centers[i] = map.portals[keys[i].second].disk.center;
    }
  }

  // The spheres containing p (closed balls), ascending.
  std::vector<std::uint32_t> spheresContaining(const Vec3& p) const {
    std::vector<std::uint32_t> out;
    for (const std::uint32_t s : sphereGrid.candidates(p))
      if (contains(map.spheres[s], p)) out.push_back(s);
    return out;
  }

  // Graph distances (edge lengths) from node `from` to every node (internal indices).
  std::vector<double> dijkstra(std::uint32_t from) const {
    std::vector<double> dist(portalCount, kInf);
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    dist[from] = 0.0;
    heap.push({0.0, from});
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      for (std::uint32_t i = adjacentBegin[u]; i < adjacentBegin[u + 1]; ++i) {
        const Adjacent& a = adjacent[i];
        const double nd = d + a.length;
        if (nd < dist[a.other]) {
          dist[a.other] = nd;
          heap.push({nd, a.other});
        }
      }
    }
    return dist;
  }

  // Farthest-point landmarks: each next landmark is the node farthest (in graph distance)
  // from those chosen, among the components holding at least a tenth of the portals (a
  // component not reached yet counts as infinitely far). Deterministic: ties to the
  // smaller index.
  void buildLandmarks() {
    if (portalCount == 0) return;
    std::vector<std::uint32_t> componentSize(map.componentCount + 1, 0);
    auto componentOf = [&](std::uint32_t k) {
      return std::min(map.component[order[k]], map.componentCount);
    };
    for (std::uint32_t k = 0; k < portalCount; ++k)
      ++componentSize[componentOf(k)];
    auto eligible = [&](std::uint32_t k) {
      return 10 * componentSize[componentOf(k)] >= portalCount;
    };
    std::vector<double> nearest(portalCount, kInf);  // distance to the nearest landmark
    std::vector<std::vector<double>> rows;
    // Seed: the farthest node from the first eligible one.
    std::uint32_t seed = 0;
    while (seed < portalCount && !eligible(seed))
      ++seed;
    if (seed == portalCount) return;
    const std::vector<double> fromSeed = dijkstra(seed);
    std::uint32_t next = seed;
    for (std::uint32_t k = 0; k < portalCount; ++k)
      if (std::isfinite(fromSeed[k]) && fromSeed[k] > fromSeed[next]) next = k;
    for (int l = 0; l < kLandmarks; ++l) {
      rows.push_back(dijkstra(next));
      const std::vector<double>& row = rows.back();
      for (std::uint32_t k = 0; k < portalCount; ++k)
        nearest[k] = std::min(nearest[k], row[k]);
      std::uint32_t best = kNoIndex;
      for (std::uint32_t k = 0; k < portalCount; ++k) {
        if (!eligible(k) || nearest[k] == 0.0) continue;
        if (best == kNoIndex || nearest[k] > nearest[best]) best = k;
      }
      if (best == kNoIndex) break;
      next = best;
    }
    landmarkCount = static_cast<int>(rows.size());
    const std::size_t L = rows.size();
    landmarkDist.assign(static_cast<std::size_t>(portalCount) * L, kInf);
    for (std::size_t l = 0; l < L; ++l)
      for (std::uint32_t k = 0; k < portalCount; ++k)
        landmarkDist[k * L + l] = rows[l][k];
    const std::size_t n = map.spheres.size();
    sphereLandmarkRange.resize(2 * n * L);
    for (std::size_t sp = 0; sp < n; ++sp) {
      double* range = sphereLandmarkRange.data() + 2 * sp * L;
      std::fill(range, range + L, kInf);
      std::fill(range + L, range + 2 * L, -kInf);
      for (std::uint32_t i = spherePortalBegin[sp]; i < spherePortalBegin[sp + 1]; ++i)
        for (std::size_t l = 0; l < L; ++l) {
          const double v = landmarkDist[rank[spherePortals[i]] * L + l];
          if (!std::isfinite(v)) continue;
          range[l] = std::min(range[l], v);
          range[L + l] = std::max(range[L + l], v);
        }
    }
  }

  std::uint32_t focusSphere(const Vec3& p) const {
    // Inside some sphere: the one with the nearest center (the grid lists every candidate).
    std::uint32_t best = kNoIndex;
    double bestD2 = kInf;
    for (const std::uint32_t s : sphereGrid.candidates(p)) {
      const double d2 = distanceSquared(map.spheres[s].center, p);
      if (d2 <= map.spheres[s].radius * map.spheres[s].radius && d2 < bestD2) bestD2 = d2, best = s;
    }
    if (best != kNoIndex) return best;
    std::uint32_t inside = kNoIndex, nearest = kNoIndex;
    double insideD2 = kInf, nearestGap = kInf;
    for (std::uint32_t i = 0; i < map.spheres.size(); ++i) {
      const Ball& b = map.spheres[i];
      const double d2 = distanceSquared(b.center, p);
      if (d2 <= b.radius * b.radius) {
        if (d2 < insideD2) insideD2 = d2, inside = i;
      } else if (inside == kNoIndex) {
        const double gap = std::sqrt(d2) - b.radius;
        if (gap < nearestGap) nearestGap = gap, nearest = i;
      }
    }
    return inside != kNoIndex ? inside : nearest;
  }
};

}  // namespace detail

struct Planner::Impl : detail::PlannerIndex {
  using PlannerIndex::PlannerIndex;
};

Planner::Planner(const Roadmap& roadmap, const RayScene& scene)
    : impl_(std::make_unique<Impl>(roadmap, scene)) {}
Planner::~Planner() = default;

const Roadmap& Planner::roadmap() const {
  return impl_->map;
}
const RayScene& Planner::scene() const {
  return impl_->scene;
}
std::string_view name(NoPathReason r) {
  switch (r) {
    case NoPathReason::None:
      return "none";
    case NoPathReason::InvalidQuery:
      return "invalid_query";
    case NoPathReason::CameraRadiusAboveMap:
      return "camera_radius_above_roadmap";
    case NoPathReason::FocusInsideGeometry:
      return "focus_inside_geometry";
    case NoPathReason::StartInsideGeometry:
      return "start_inside_geometry";
    case NoPathReason::GoalInsideGeometry:
      return "goal_inside_geometry";
    case NoPathReason::StartOutsideDomain:
      return "start_outside_domain";
    case NoPathReason::GoalOutsideDomain:
      return "goal_outside_domain";
    case NoPathReason::StartInsideObstacle:
      return "start_inside_obstacle";
    case NoPathReason::GoalInsideObstacle:
      return "goal_inside_obstacle";
    case NoPathReason::StartNotConnected:
      return "start_not_connected";
    case NoPathReason::GoalNotConnected:
      return "goal_not_connected";
    case NoPathReason::StartBlocked:
      return "start_blocked";
    case NoPathReason::GoalBlocked:
      return "goal_blocked";
    case NoPathReason::DifferentComponents:
      return "different_components";
    case NoPathReason::ObstaclesBlockEveryPath:
      return "obstacles_block_every_path";
  }
  return "unknown";
}

std::uint32_t Planner::focusSphere(const Vec3& p) const {
  return impl_->focusSphere(p);
}

namespace {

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

// The refinement's Dijkstra queue (Search::refine): Dial's buckets of width w with label
// correction, as in delta-stepping. Entries leave a bucket in any order; a node whose cost
// drops within the bucket being processed is pushed there again and processed again, so
// once bucket b is empty every cost below (b + 1) w is final (edge costs are >= 0).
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
  void push(double cost, std::uint32_t node) {
    const double x = cost * inverse_;
    const std::size_t b =
        x < static_cast<double>(kMaxBuckets - 1) ? static_cast<std::size_t>(x) : kMaxBuckets - 1;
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
  // The refinement's static Dijkstra from the goal (Search::refine), reset as a whole when
  // it starts (a refinement settles most of the roadmap; no stamp test per edge): per node
  // its tentative cost, and the sphere whose edges it need not relax (the uniform-sphere
  // rule: under static costs every sphere as built is uniform), | kWanted while it is a
  // start portal not yet processed, | kFrontier when it is in the search's open set. Valid
  // only in a query that refined.
  static constexpr std::uint32_t kWanted = 0x80000000u, kFrontier = 0x40000000u,
                                 kFlags = kWanted | kFrontier, kNoVia = 0x3fffffffu;
  void resetReverse() {
    std::fill(reverseCost_.begin(), reverseCost_.end(), kInf);
    std::fill(reverseVia_.begin(), reverseVia_.end(), kNoVia);
  }
  double* reverseCosts() { return reverseCost_.data(); }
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
  std::vector<std::pair<double, double>> frontier;  // the refinement's (f, g) of open nodes

 private:
  struct SphereState {
    SphereLists lists;
    std::uint32_t stamp = 0;
  };
  const void* owner_ = nullptr;
  std::uint32_t generation_ = 0;
  AlignedVector<NodeState> nodes_;
  AlignedVector<double> reverseCost_;
  std::vector<std::uint32_t> reverseVia_;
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
  void prepareHeuristic(const std::vector<Attachment>& toGoal);
  double heuristic(std::uint32_t node) const;  // of an internal node
  // The refinement (Heuristic in planner.h): the static Dijkstra from the goal, then the
  // open set re-keyed with the refined heuristic.
  void refine(const std::vector<Attachment>& fromStart, const std::vector<Attachment>& toGoal);
  bool refined_ = false;
  double radius_ = 0.0;  // R: every node not settled has C >= R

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
    double goalToU = 0.0;
    std::vector<double> range;
    // Dense over the kLandmarks slots of Dense below: the range of landmark slot m over U's
    // portals, (-big, +big) where it is empty or the slot unused (then it bounds nothing).
    std::array<double, detail::PlannerIndex::kLandmarks> lo{}, hi{};
  };
  std::vector<Level> levels_;
  std::vector<Landmark> landmarks_;
  // landmarks_ laid out in fixed slots so that heuristic()'s loops have a constant trip
  // count (the compiler unrolls and vectorises them); unused slots read 0 and bound nothing.
  struct Dense {
    std::array<std::uint32_t, detail::PlannerIndex::kLandmarks> index{};
    std::array<double, detail::PlannerIndex::kLandmarks> mid{}, half{};
    bool identity = false;  // index[m] == m for every slot (all landmarks kept)
  } dense_;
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

const SphereLists& Search::listsOf(std::uint32_t s) {
  auto [l, known] = scratch_.sphere(s);
  if (known) return l;
  const Ball& sphere = map_.spheres[s];
  l.obstacleBegin = static_cast<std::uint32_t>(obstaclePool_.size());
  forObstaclesMeeting(sphere, [&](std::uint32_t k) {
    obstaclePool_.push_back(k);
    return true;
  });
  l.obstacleEnd = static_cast<std::uint32_t>(obstaclePool_.size());
  l.frustumBegin = static_cast<std::uint32_t>(frustumPool_.size());
  // A sphere the focus does not see at all costs 1 + alpha per metre whatever the frusta
  // cover (v = v_static * penalty = 0): its frusta matter only to a record's penalties.
  const double vs = vStatic(s);
  if (vs > 0.0 || record_ != nullptr)
    for (std::size_t k = 0; k < frusta_.size(); ++k)
      if (reach_[k].mayReach(sphere)) frustumPool_.push_back(frusta_[k]);
  l.frustumEnd = static_cast<std::uint32_t>(frustumPool_.size());
  l.factor = costPerMetre(q_.alpha, vs);
  return l;
}

bool Search::meetsObstacle(std::uint32_t s) {
  std::uint64_t& known = scratch_.obstacleMet(s);
  if ((known >> 1) == scratch_.generation()) return (known & 1) != 0;
  known = std::uint64_t{scratch_.generation()} << 1;
  forObstaclesMeeting(map_.spheres[s], [&](std::uint32_t) {
    known |= 1;
    return false;
  });
  return (known & 1) != 0;
}

double Search::penalty(const Segment& seg, std::uint32_t sphere, const Ball* region) {
  if (frusta_.empty()) return 1.0;
  std::span<const ShadowFrustum> candidates;
  std::vector<ShadowFrustum> local;
  if (sphere != kNoIndex) {
    const SphereLists& l = listsOf(sphere);
    if (l.frustumBegin == l.frustumEnd) return 1.0;
    candidates = std::span<const ShadowFrustum>(frustumPool_.data() + l.frustumBegin,
                                                l.frustumEnd - l.frustumBegin);
  } else {
    for (std::size_t k = 0; k < frusta_.size(); ++k)
      if (region == nullptr || reach_[k].mayReach(*region)) local.push_back(frusta_[k]);
    candidates = local;
  }
  return 1.0 - coveredFraction(candidates, seg).fraction;
}

int Search::blockingObstacle(const Connection& c, std::uint32_t sphere, int* step) {
  if (inflated_.empty()) return -1;
  const Ball bound = boundingBall(c);
  const std::optional<Ball> parent =
      sphere != kNoIndex ? std::optional<Ball>(map_.spheres[sphere]) : std::optional<Ball>(bound);
  auto testOne = [&](std::uint32_t k) {
    const Ball& b = inflated_[k];
    if (q_.strategy != Strategy::Sphere && !intersects(bound, b)) return false;
    const TestResult r = test(q_.strategy, c, b, parent);
    if (r.intersects && step != nullptr) *step = r.step;
    return r.intersects;
  };
  if (sphere != kNoIndex) {
    const SphereLists& l = listsOf(sphere);
    for (std::uint32_t i = l.obstacleBegin; i < l.obstacleEnd; ++i)
      if (testOne(obstaclePool_[i])) return static_cast<int>(obstaclePool_[i]);
    return -1;
  }
  for (std::uint32_t k = 0; k < inflated_.size(); ++k)
    if (testOne(k)) return static_cast<int>(k);
  return -1;
}

int Search::blockingObstacleForEdge(std::uint32_t edge, std::uint32_t sphere, int* step) {
  if (inflated_.empty()) return -1;
  const SphereLists& l = listsOf(sphere);
  if (l.obstacleBegin == l.obstacleEnd) return -1;
  std::optional<PreparedCcc> scratch;
  const PreparedCcc& p = impl_.preparedEdge(edge, scratch);
  for (std::uint32_t i = l.obstacleBegin; i < l.obstacleEnd; ++i) {
    const std::uint32_t k = obstaclePool_[i];
    const Ball& b = inflated_[k];
    bool hit = false;
    switch (q_.strategy) {
      case Strategy::Sphere:
        hit = true;  // the list holds exactly the obstacles meeting the parent sphere
        break;
      case Strategy::Segment:
        hit = intersects(p.bound, b) && intersects(Segment{p.ccc.a.center, p.ccc.b.center}, b);
        break;
      case Strategy::Hull:
        hit = intersectsHull(p, b);
        break;
      case Strategy::Regions13:
        hit = intersects(p.bound, b) && intersectsRegions13(p, b);
        break;
      case Strategy::Thesis: {
        const ThesisVerdict v = thesisTest(p, b);
        hit = v.intersects;
        if (hit && step != nullptr) *step = v.step;
        break;
      }
    }
    if (hit) return static_cast<int>(k);
  }
  return -1;
}

void Search::prepareHeuristic(const std::vector<Attachment>& toGoal) {
  levels_.clear();
  landmarks_.clear();
  if (q_.heuristic != Heuristic::Visibility) return;
  const int L = impl_.landmarkCount;
  const double* dist = impl_.landmarkDist.data();
  // Landmarks (README, "Planner heuristic"): with a = max(d_l(n) - len_n) and
  // b = min(d_l(n) + len_n) over the goal's attachments (portal n, length len_n),
  // h_l(x) = max(0, |d_l(x) - (a + b) / 2| + (b - a) / 2) is 1-Lipschitz along the graph and
  // at most len_n at every attached portal, so it bounds the length to the goal from below.
  for (int l = 0; l < L; ++l) {
    double a = -kInf, b = kInf;
    for (const Attachment& at : toGoal) {
      if (at.portal == kNoIndex) continue;
      const std::uint32_t node = impl_.rank[at.portal];
      const double len = distance(impl_.centers[node], q_.goal);
      const double dl = dist[static_cast<std::size_t>(node) * L + l];
      if (!std::isfinite(dl)) continue;
      a = std::max(a, dl - len);
      b = std::min(b, dl + len);
    }
    if (std::isfinite(a) && std::isfinite(b))
      landmarks_.push_back({l, 0.5 * (a + b), 0.5 * (b - a)});
  }
  dense_ = {};
  dense_.half.fill(-1e300);
  dense_.identity = static_cast<int>(landmarks_.size()) == L;
  for (std::size_t m = 0; m < landmarks_.size(); ++m) {
    dense_.index[m] = static_cast<std::uint32_t>(landmarks_[m].index);
    dense_.mid[m] = landmarks_[m].mid;
    dense_.half[m] = landmarks_[m].half;
    dense_.identity = dense_.identity && landmarks_[m].index == static_cast<int>(m);
  }
  // The visibility part needs the table, alpha > 0 and a goal inside some sphere.
  if (vRow_.empty() || !(q_.alpha > 0.0)) return;
  const std::vector<std::uint32_t> goalSpheres = impl_.spheresContaining(q_.goal);
  if (goalSpheres.empty()) return;
  const std::size_t M = landmarks_.size();
  for (const double tau : kVisibleLevels) {
    Level lv;
    lv.weight = q_.alpha * (1.0 - tau);
    // The raw level at and above which a sphere belongs to U (dequantise(q) >= tau).
    for (int qv = 255; qv >= 0; --qv)
      if (VisibilityTable::dequantise(static_cast<std::uint8_t>(qv)) >= tau)
        lv.raw = static_cast<std::uint8_t>(qv);
    // Ranges over all L landmarks while scanning (contiguous), the usable ones kept below.
    lv.range.assign(2 * static_cast<std::size_t>(L), kInf);
    std::fill(lv.range.begin() + L, lv.range.end(), -kInf);
    levels_.push_back(std::move(lv));
  }
  // Per level: the landmark ranges over U's portals, and the Euclidean distance from the
  // goal to U.
  std::vector<double> goalToU(levels_.size(), kInf);
  for (std::uint32_t s = 0; s < map_.spheres.size(); ++s) {
    const std::uint8_t v = vRow_[s];
    if (v < levels_.front().raw) continue;  // levels ascend: not in any U
    const Ball& b = map_.spheres[s];
    const double gap = std::max(0.0, distance(b.center, q_.goal) - b.radius);
    const double* range = impl_.sphereLandmarkRange.data() + 2 * static_cast<std::size_t>(s) * L;
    for (std::size_t k = 0; k < levels_.size(); ++k) {
      Level& lv = levels_[k];
      if (v < lv.raw) break;
      goalToU[k] = std::min(goalToU[k], gap);
      double* lo = lv.range.data();
      double* hi = lo + L;
      for (int l = 0; l < L; ++l) {
        lo[l] = std::min(lo[l], range[l]);
        hi[l] = std::max(hi[l], range[L + l]);
      }
    }
  }
  for (Level& lv : levels_) {
    std::vector<double> kept(2 * M);
    for (std::size_t m = 0; m < M; ++m) {
      kept[2 * m] = lv.range[static_cast<std::size_t>(landmarks_[m].index)];
      kept[2 * m + 1] = lv.range[static_cast<std::size_t>(L + landmarks_[m].index)];
    }
    lv.range = std::move(kept);
  }
  // From U's last portal to the goal: nothing when the goal lies in U, else at least the
  // Euclidean distance and every landmark's bound from the range.
  constexpr double kBig = 1e300;
  for (Level& lv : levels_) {
    lv.lo.fill(-kBig);
    lv.hi.fill(kBig);
    for (std::size_t m = 0; m < M; ++m)
      if (lv.range[2 * m] <= lv.range[2 * m + 1]) {
        lv.lo[m] = lv.range[2 * m];
        lv.hi[m] = lv.range[2 * m + 1];
      }
  }
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& lv = levels_[k];
    lv.goalToU = 0.0;
    if (std::any_of(goalSpheres.begin(), goalSpheres.end(),
                    [&](std::uint32_t s) { return vRow_[s] >= lv.raw; }))
      continue;
    lv.goalToU = goalToU[k];
    for (std::size_t m = 0; m < M; ++m) {
      const double lo = lv.range[2 * m], hi = lv.range[2 * m + 1];
      if (lo <= hi)
        lv.goalToU =
            std::max(lv.goalToU, std::max({lo - landmarks_[m].mid, landmarks_[m].mid - hi, 0.0}) +
                                     landmarks_[m].half);
    }
  }
}

double Search::heuristic(std::uint32_t node) const {
  if (q_.heuristic == Heuristic::Zero) return 0.0;
  double d = distance(impl_.centers[node], q_.goal);
  if (q_.heuristic == Heuristic::Euclidean) return d;
  if (refined_) {  // exact where the static Dijkstra has settled the node (C <= R)
    const double c = scratch_.reverseCost(node);
    if (c <= radius_) return c;
  }
  const double* row =
      impl_.landmarkDist.data() + static_cast<std::size_t>(node) * impl_.landmarkCount;
  constexpr std::size_t K = detail::PlannerIndex::kLandmarks;
  static_assert(K % 2 == 0, "landmark slots go in pairs");
  const std::size_t M = landmarks_.size();
  // A landmark kept for this goal reaches every attached portal, so d_l(x) = infinity means
  // that x is in another component than the goal: h = infinity is then exact (and consistent:
  // no edge joins two components). Unused slots read 0 against half = -1e300, lo = -1e300
  // and hi = +1e300: they bound nothing.
  double v[K] = {};
  if (dense_.identity && M == K) {
    std::memcpy(v, row, sizeof v);
  } else {
    for (std::size_t m = 0; m < M; ++m)
      v[m] = row[dense_.index[m]];
  }
  Double2 x[K / 2];
  Double2 lm = {-kInf, -kInf};
  for (std::size_t k = 0; k < K / 2; ++k) {
    x[k] = load2(v + 2 * k);
    const Double2 e = x[k] - load2(dense_.mid.data() + 2 * k);
    lm = max2(lm, max2(e, -e) + load2(dense_.half.data() + 2 * k));  // |v - mid| + half
  }
  d = std::max(d, std::max(lm[0], lm[1]));
  if (!std::isfinite(d)) return kInf;
  double best = d;
  for (const Level& lv : levels_) {
    // A lower bound on the graph length from the node to U's portals (at least 0).
    Double2 t = {0.0, 0.0};
    for (std::size_t k = 0; k < K / 2; ++k)
      t = max2(t, max2(load2(lv.lo.data() + 2 * k) - x[k], x[k] - load2(lv.hi.data() + 2 * k)));
    const double toU = std::max(t[0], t[1]);
    best = std::max(best, d + lv.weight * std::min(d, toU + lv.goalToU));
  }
  return refined_ ? std::max(best, radius_) : best;
}

void Search::refine(const std::vector<Attachment>& fromStart,
                    const std::vector<Attachment>& toGoal) {
  constexpr std::uint32_t kWanted = SearchScratch::kWanted, kFrontier = SearchScratch::kFrontier,
                          kFlags = SearchScratch::kFlags, kNoVia = SearchScratch::kNoVia;
  SearchScratch& sc = scratch_;
  BucketQueue& queue = sc.reverseQueue;
  // Bucket width: a quarter of the mean edge cost where the focus is hidden (edges cost
  // between 1 and 1 + alpha times their length).
  queue.reset(impl_.reverseBucketLength * (1.0 + q_.alpha));
  sc.resetReverse();
  double* cost = sc.reverseCosts();
  std::uint32_t* via = sc.reverseVias();
  refined_ = true;
  for (const Attachment& a : toGoal) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    if (a.cost < cost[n]) {
      cost[n] = a.cost;
      queue.push(a.cost, n);
    }
  }
  std::size_t wanted = 0;  // free start portals not processed yet
  for (const Attachment& a : fromStart) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    if ((via[n] & kWanted) == 0) {
      via[n] |= kWanted;
      ++wanted;
    }
  }
  // The search's open nodes (its frontier) by their present f = g + h (once each), with the
  // least g among those of smaller f (prefix minima).
  const std::uint32_t P = impl_.portalCount;
  std::vector<std::pair<double, double>>& frontier = sc.frontier;  // (f, g)
  frontier.clear();
  sc.open.forEach([&](const OpenEntry& e) {
    if (e.node >= P) return;
    const NodeState& n = sc.node(e.node);
    if (n.closed != 0 || (via[e.node] & kFrontier) != 0) return;
    via[e.node] |= kFrontier;
    frontier.emplace_back(n.g + n.h, n.g);
  });
  std::sort(frontier.begin(), frontier.end());
  for (std::size_t k = 1; k < frontier.size(); ++k)
    frontier[k].second = std::min(frontier[k].second, frontier[k - 1].second);
  // F: the least g + C over the frontier nodes processed so far. The Dijkstra may stop at R
  // once every frontier node not processed has max(f, g + R) >= F (its refined f is at
  // least that): then the search's next expansions are processed nodes, of exact h. It
  // suffices that g + R >= F for the least g among the nodes of f < F.
  double frontierF = kInf;
  auto frontierCovered = [&](double r) {
    if (!(frontierF < kInf)) return false;
    const auto it = std::lower_bound(frontier.begin(), frontier.end(),
                                     std::pair<double, double>{frontierF, -kInf});
    return it == frontier.begin() || std::prev(it)->second + r >= frontierF;
  };
  // Static cost per metre in each sphere, 1 + alpha (1 - v_static), by raw visibility.
  std::array<double, 256> factorOf{};
  for (int v = 0; v < 256; ++v)
    factorOf[static_cast<std::size_t>(v)] =
        costPerMetre(q_.alpha, VisibilityTable::dequantise(static_cast<std::uint8_t>(v)));
  auto factor = [&](std::uint32_t sphere) { return vRow_.empty() ? 1.0 : factorOf[vRow_[sphere]]; };
  // R: the end of the bucket after which the Dijkstra stopped (every cost below it is
  // final), when it has processed every start portal or covered the frontier; infinity
  // when the queue runs out first (then every node the Dijkstra can reach is settled, and
  // the others cannot reach the goal).
  double radius = wanted == 0 ? 0.0 : kInf;
  const detail::PlannerIndex::Adjacent* adjacent = impl_.adjacent.data();
  // With `sphere` an obstacle meeting a sphere blocks every edge in it: the Dijkstra leaves
  // such spheres out, exactly and at no cost per edge (the other strategies block only some
  // edges there, which only their tests could tell: too slow here).
  const bool sphereBlocks = q_.strategy == Strategy::Sphere && !inflated_.empty();
  for (std::size_t b = 0; wanted > 0 && b < queue.used(); ++b) {
    // (The bucket is looked up again each time: a push may grow the list of buckets.)
    while (!queue.bucket(b).empty()) {
      const BucketQueue::Entry top = queue.bucket(b).back();
      queue.bucket(b).pop_back();
      const std::uint32_t u = top.node;
      if (top.cost > cost[u]) continue;  // left behind by an improvement
      ++result_.staticSettled;
      if ((via[u] & kWanted) != 0) {
        via[u] &= ~kWanted;
        --wanted;
      }
      if ((via[u] & kFrontier) != 0) frontierF = std::min(frontierF, sc.node(u).g + cost[u]);
      // Uniform rule: the parent offered this sphere's edges.
      const std::uint32_t skip = via[u] & ~kFlags;
      const double cu = cost[u];
      const std::uint32_t bounds[3] = {impl_.adjacentBegin[u], impl_.adjacentSplit[u],
                                       impl_.adjacentBegin[u + 1]};
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t sphere = impl_.nodeSpheres[u][side];
        if (sphere == skip || (sphereBlocks && meetsObstacle(sphere))) continue;
        const double f = factor(sphere);
        const std::uint32_t mark = impl_.sphereMetric[sphere] != 0 ? sphere : kNoVia;
        for (std::uint32_t i = bounds[side]; i < bounds[side + 1]; ++i) {
          const std::uint32_t v = adjacent[i].other;
          const double c = cu + adjacent[i].length * f;
          if (c < cost[v]) {
            cost[v] = c;
            via[v] = (via[v] & kFlags) | mark;
            queue.push(c, v);
          }
        }
      }
    }
    const double end =
        b + 1 < BucketQueue::kMaxBuckets ? static_cast<double>(b + 1) * queue.width() : kInf;
    if (wanted == 0 || frontierCovered(end)) {
      // Just below the bucket's end, so that no rounding of cost / width can have put a cost
      // below R into a later bucket.
      radius = end * (1.0 - 1e-12);
      break;
    }
  }
  radius_ = radius;
  // The open set re-keyed: each open node once, with its refined heuristic (never smaller,
  // up to rounding, which push() absorbs by raising a key below the last one taken out);
  // closed nodes and entries left behind by improvements drop out.
  sc.open.rekey([&](const OpenEntry& e) {
    NodeState& n = sc.node(e.node);
    if (n.closed != 0 || n.rekeyed != 0) return kInf;
    n.rekeyed = 1;
    if (e.node < P) n.h = heuristic(e.node);  // the goal keeps 0
    return n.g + n.h;
  });
}

void Search::recordEdge(std::uint32_t from, std::uint32_t to, std::uint32_t sphere, int obstacle,
                        int step, double pen) {
  ++result_.edgesTested;
  if (obstacle >= 0) ++result_.edgesBlocked;
  if (record_ == nullptr) return;
  SearchRecord::EdgeTest t;
  t.from = from;
  t.to = to;
  t.sphere = sphere;
  t.blocked = obstacle >= 0;
  t.obstacle = obstacle;
  t.thesisStep = step;
  t.penalty = pen;
  record_->edgeTests.push_back(t);
}

std::vector<Attachment> Search::attach(const Vec3& p, bool isStart) {
  std::vector<Attachment> out;
  const std::uint32_t P = impl_.portalCount;
  const std::uint32_t self = isStart ? P : P + 1;
  auto add = [&](std::uint32_t portal, std::uint32_t sphere) {
    const Disk& d = map_.portals[portal].disk;
    const Connection c = PointCircle{p, d};
    int step = 0;
    const int blocker = blockingObstacle(c, sphere, &step);
    Attachment a;
    a.portal = portal;
    a.sphere = sphere;
    a.blocked = blocker >= 0;
    // Outside every sphere: v_static of the portal's parent sphere nearer to the point.
    std::uint32_t vs = sphere;
    if (vs == kNoIndex) {
      const Portal& po = map_.portals[portal];
      vs = distance(map_.spheres[po.sphereA].center, p) <=
                   distance(map_.spheres[po.sphereB].center, p)
               ? po.sphereA
               : po.sphereB;
    }
    const Segment seg{p, d.center};
    const Ball region{(p + d.center) * 0.5, 0.5 * distance(p, d.center)};
    const double pen = a.blocked ? 1.0 : penalty(seg, sphere, &region);
    const double v = vStatic(vs) * pen;
    a.cost = distance(p, d.center) * costPerMetre(q_.alpha, v);
    recordEdge(isStart ? self : portal, isStart ? portal : self, sphere, blocker, step, pen);
    out.push_back(a);
  };
  // Every portal of every sphere containing p (sphere order, then portal order).
  bool contained = false;
  for (const std::uint32_t s : impl_.spheresContaining(p)) {
    contained = true;
    for (std::uint32_t i = impl_.spherePortalBegin[s]; i < impl_.spherePortalBegin[s + 1]; ++i)
      add(impl_.spherePortals[i], s);
  }
  if (contained || P == 0) return out;
  // Outside every sphere: the nearest portals in clear straight view.
  std::vector<std::pair<double, std::uint32_t>> byDistance;
  byDistance.reserve(P);
  for (std::uint32_t k = 0; k < P; ++k)
    byDistance.emplace_back(distanceSquared(map_.portals[k].disk.center, p), k);
  const std::size_t m = std::min<std::size_t>(kAttachCandidates, byDistance.size());
  std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<std::ptrdiff_t>(m),
                    byDistance.end());
  int added = 0;
  for (std::size_t i = 0; i < m && added < kAttachPortals; ++i) {
    const std::uint32_t k = byDistance[i].second;
    if (!validator_.segmentValid(p, map_.portals[k].disk.center)) continue;
    add(k, kNoIndex);
    ++added;
  }
  return out;
}

bool Search::validate() {
  // Finite and within the documented coordinate limit (Embree's float rays assert beyond
  // about 1.8e18).
  auto finite = [](const Vec3& v) {
    return isFinite(v) && std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate &&
           std::abs(v.z) <= kMaxCoordinate;
  };
  if (!finite(q_.focus) || !finite(q_.start) || !finite(q_.goal)) {
    fail(NoPathReason::InvalidQuery,
         "invalid query: focus, start and goal must be finite points within +-1e9");
    return false;
  }
  if (!(q_.alpha >= 0.0) || !(q_.alpha <= kMaxAlpha)) {
    fail(NoPathReason::InvalidQuery, "invalid query: alpha must be a number in [0, 1e6]");
    return false;
  }
  if (!(q_.cameraRadius >= 0.0) || !std::isfinite(q_.cameraRadius)) {
    fail(NoPathReason::InvalidQuery,
         "invalid query: the camera radius must be a finite number >= 0");
    return false;
  }
  if (q_.cameraRadius > map_.cameraRadius) {
    fail(NoPathReason::CameraRadiusAboveMap,
         "the roadmap was built for camera radius " + fmt(map_.cameraRadius) +
             " m and serves queries up to that radius; the query's camera radius is " +
             fmt(q_.cameraRadius) + " m (build a roadmap for it)");
    return false;
  }
  for (std::size_t k = 0; k < q_.obstacles.size(); ++k) {
    const Ball& b = q_.obstacles[k];
    if (!finite(b.center) || !(b.radius >= 0.0) || !(b.radius <= kMaxCoordinate)) {
      fail(NoPathReason::InvalidQuery, "invalid query: obstacle " + std::to_string(k) +
                                           " needs a finite center and a finite radius >= 0");
      return false;
    }
  }
  const RayScene& scene = impl_.scene;
  const double rc = q_.cameraRadius;
  if (scene.inside(q_.focus)) {
    fail(NoPathReason::FocusInsideGeometry, "focus " + pointText(q_.focus) + " is inside geometry");
    return false;
  }
  const std::pair<const char*, Vec3> ends[] = {{"start", q_.start}, {"goal", q_.goal}};
  for (const auto& [label, p] : ends) {
    const bool start = label == ends[0].first;
    if (scene.inside(p)) {
      fail(start ? NoPathReason::StartInsideGeometry : NoPathReason::GoalInsideGeometry,
           std::string(label) + " " + pointText(p) + " is inside geometry");
      return false;
    }
    if (rc > 0.0) {
      const double d = scene.distanceToGeometry(p, rc);
      if (d < rc) {
        fail(start ? NoPathReason::StartInsideGeometry : NoPathReason::GoalInsideGeometry,
             std::string(label) + " " + pointText(p) + " is inside geometry: " + fmt(d) +
                 " m from it, closer than the camera radius " + fmt(rc) + " m");
        return false;
      }
    }
    if (!map_.domain.empty() && !map_.domain.contains(p)) {
      fail(start ? NoPathReason::StartOutsideDomain : NoPathReason::GoalOutsideDomain,
           std::string(label) + " " + pointText(p) + " is outside the roadmap's domain " +
               pointText(map_.domain.lo) + " to " + pointText(map_.domain.hi));
      return false;
    }
  }
  for (const auto& [label, p] : ends) {
    for (std::size_t k = 0; k < inflated_.size(); ++k) {
      if (distance(inflated_[k].center, p) < inflated_[k].radius) {
        fail(label == ends[0].first ? NoPathReason::StartInsideObstacle
                                    : NoPathReason::GoalInsideObstacle,
             std::string(label) + " " + pointText(p) + " is inside obstacle " + std::to_string(k) +
                 " (inflated by the camera radius)");
        return false;
      }
    }
  }
  return true;
}

void Search::relaxGroup(std::uint32_t u, double gu, std::uint32_t sphere, std::uint32_t begin,
                        std::uint32_t end) {
  if (begin == end) return;
  const SphereLists& l = listsOf(sphere);
  SearchScratch& sc = scratch_;
  const detail::PlannerIndex::Adjacent* adjacent = impl_.adjacent.data();
  if (l.simple() && record_ == nullptr) {
    // No obstacle meets the sphere and no frustum reaches it: every edge costs its length
    // times the sphere's factor (the common case, kept tight).
    std::uint64_t tested = 0;
    NodeState* nodes = sc.nodes();
    const std::uint32_t generation = sc.generation();
    const double factor = l.factor;
    const std::uint8_t uniformSphere = impl_.sphereMetric[sphere];  // uniform() holds else
    for (std::uint32_t i = begin; i < end; ++i) {
      const detail::PlannerIndex::Adjacent& e = adjacent[i];
      NodeState& n = SearchScratch::reset(nodes[e.other], generation);
      if (n.closed) continue;
      ++tested;
      relax(u, gu, e.other, n, e.length * factor, uniformSphere);
    }
    result_.edgesTested += tested;
    return;
  }
  const double vs = vStatic(sphere);
  const std::uint8_t uniformSphere = uniform(sphere, l, vs) ? 1 : 0;
  for (std::uint32_t i = begin; i < end; ++i) {
    const detail::PlannerIndex::Adjacent& e = adjacent[i];
    const std::uint32_t v = e.other;
    NodeState& n = sc.node(v);
    if (n.closed) continue;
    int step = 0;
    const int blocker = blockingObstacleForEdge(e.edge, sphere, &step);
    double pen = 1.0;
    if (blocker < 0 && l.frustumBegin != l.frustumEnd)
      pen = penalty(Segment{impl_.centers[u], impl_.centers[v]}, sphere, nullptr);
    recordEdge(impl_.order[u], impl_.order[v], sphere, blocker, step, pen);
    if (blocker >= 0) continue;
    relax(u, gu, v, n, e.length * (1.0 + q_.alpha * (1.0 - vs * pen)), uniformSphere);
  }
}

void Search::run() {
  const std::uint32_t P = impl_.portalCount;
  const std::uint32_t startNode = P, goalNode = P + 1;
  if (record_ != nullptr) {
    record_->startNode = startNode;
    record_->goalNode = goalNode;
  }
  // Obstacles inflated by rc (tests), frusta of the uninflated balls (cones).
  inflated_.reserve(q_.obstacles.size());
  for (const Ball& b : q_.obstacles)
    inflated_.push_back(inflated(b, q_.cameraRadius));
  for (const Ball& b : inflated_) {
    obstacleX_.push_back(b.center.x);
    obstacleY_.push_back(b.center.y);
    obstacleZ_.push_back(b.center.z);
    obstacleR_.push_back(b.radius);
  }
  if (inflated_.size() % 2 != 0) {  // at 1e300 the squared distance is infinite
    obstacleX_.push_back(1e300);
    obstacleY_.push_back(1e300);
    obstacleZ_.push_back(1e300);
    obstacleR_.push_back(0.0);
  }
  if (!validate()) return;
  frusta_ = shadowFrusta(q_.focus, q_.obstacles);
  result_.frusta = frusta_;
  reach_.reserve(frusta_.size());
  for (const ShadowFrustum& f : frusta_)
    reach_.emplace_back(f);
  focusSphere_ = impl_.focusSphere(q_.focus);
  result_.focusSphere = focusSphere_;
  if (focusSphere_ != kNoIndex && map_.visibility.size() == map_.spheres.size()) {
    vRow_.resize(map_.spheres.size());
    map_.visibility.rawRow(focusSphere_, vRow_.data());
  }
  scratch_.begin(&impl_, impl_.portalCount + 2, map_.spheres.size());

  // Attachments, and the direct start-goal connection when they share a sphere.
  const std::vector<Attachment> fromStart = attach(q_.start, true);
  const std::vector<Attachment> toGoal = attach(q_.goal, false);
  Attachment direct;
  for (const std::uint32_t s : impl_.spheresContaining(q_.start)) {
    if (!contains(map_.spheres[s], q_.goal)) continue;
    int step = 0;
    const int blocker = blockingObstacle(PointPoint{q_.start, q_.goal}, s, &step);
    const Segment seg{q_.start, q_.goal};
    const double pen = blocker >= 0 ? 1.0 : penalty(seg, s, nullptr);
    direct.sphere = s;
    direct.blocked = blocker >= 0;
    direct.cost = distance(q_.start, q_.goal) * (1.0 + q_.alpha * (1.0 - vStatic(s) * pen));
    recordEdge(startNode, goalNode, s, blocker, step, pen);
    break;
  }
  const bool hasDirect = direct.sphere != kNoIndex;
  auto anyFree = [](const std::vector<Attachment>& v) {
    return std::any_of(v.begin(), v.end(), [](const Attachment& a) { return !a.blocked; });
  };
  if (!hasDirect || direct.blocked) {
    if (fromStart.empty()) {
      fail(NoPathReason::StartNotConnected,
           "start " + pointText(q_.start) +
               " is not connected to the roadmap: no sphere contains it and no portal is in clear "
               "straight view");
      return;
    }
    if (toGoal.empty()) {
      fail(NoPathReason::GoalNotConnected,
           "goal " + pointText(q_.goal) +
               " is not connected to the roadmap: no sphere contains it and no portal is in clear "
               "straight view");
      return;
    }
    if (!anyFree(fromStart)) {
      fail(NoPathReason::StartBlocked, "every connection from the start is blocked by obstacles");
      return;
    }
    if (!anyFree(toGoal)) {
      fail(NoPathReason::GoalBlocked, "every connection to the goal is blocked by obstacles");
      return;
    }
    // Components: some free start portal must share one with some free goal portal.
    std::vector<std::uint32_t> startComponents, goalComponents;
    for (const Attachment& a : fromStart)
      if (!a.blocked) startComponents.push_back(map_.component[a.portal]);
    for (const Attachment& a : toGoal)
      if (!a.blocked) goalComponents.push_back(map_.component[a.portal]);
    std::sort(startComponents.begin(), startComponents.end());
    std::sort(goalComponents.begin(), goalComponents.end());
    std::vector<std::uint32_t> common;
    std::set_intersection(startComponents.begin(), startComponents.end(), goalComponents.begin(),
                          goalComponents.end(), std::back_inserter(common));
    if (common.empty()) {
      fail(NoPathReason::DifferentComponents,
           "start and goal are in different components of the roadmap");
      return;
    }
  }

  // A* over the internal nodes (portals in PlannerIndex order) + start + goal.
  const std::vector<std::uint32_t>& rank = impl_.rank;
  auto external = [&](std::uint32_t node) { return node < P ? impl_.order[node] : node; };
  SearchScratch& sc = scratch_;
  for (std::size_t i = 0; i < toGoal.size(); ++i)
    if (!toGoal[i].blocked) {
      NodeState& n = sc.node(rank[toGoal[i].portal]);
      // Several spheres may offer the same portal: keep the cheaper attachment.
      if (n.goalEdge < 0 || toGoal[i].cost < toGoal[static_cast<std::size_t>(n.goalEdge)].cost)
        n.goalEdge = static_cast<std::int32_t>(i);
    }
  prepareHeuristic(toGoal);
  OpenSet& open = sc.open;
  {
    NodeState& s0 = sc.node(startNode);
    s0.g = 0.0;
    s0.h = q_.heuristic == Heuristic::Zero ? 0.0 : distance(q_.start, q_.goal);
    sc.node(goalNode).h = 0.0;
    push({s0.h, startNode});
  }
  const bool mayRefine = q_.heuristic == Heuristic::Visibility;
  while (!open.empty()) {
    if (mayRefine && !refined_ && result_.expanded >= q_.staticRefineAfter) {
      refine(fromStart, toGoal);
      if (open.empty()) break;
    }
    const OpenEntry top = open.pop();
    // An entry left behind by a later improvement of its node pops after the improved one
    // (a larger f), when the node is closed already.
    NodeState& cur = sc.node(top.node);
    if (cur.closed) continue;
    cur.closed = 1;
    ++result_.expanded;
    if (record_ != nullptr) {
      record_->expansions.push_back({external(top.node), cur.g, top.f,
                                     cur.parent == kNoIndex ? kNoIndex : external(cur.parent)});
    }
    if (top.node == goalNode) break;
    const double gu = cur.g;
    if (top.node == startNode) {
      for (const Attachment& a : fromStart) {
        if (a.blocked) continue;
        NodeState& n = sc.node(rank[a.portal]);
        if (!n.closed) relax(startNode, gu, rank[a.portal], n, a.cost);
      }
      if (hasDirect && !direct.blocked)
        relax(startNode, gu, goalNode, sc.node(goalNode), direct.cost);
      continue;
    }
    const std::uint32_t u = top.node;
    if (cur.goalEdge >= 0) {
      const Attachment& a = toGoal[static_cast<std::size_t>(cur.goalEdge)];
      relax(u, gu, goalNode, sc.node(goalNode), a.cost);
    }
    const std::array<std::uint32_t, 2>& spheres = impl_.nodeSpheres[u];
    // Reached through a uniform sphere from another portal: skip that sphere's edges (see
    // uniform()); the parent's two spheres, one of which u shares.
    std::uint32_t via = kNoIndex;
    if (cur.uniformParent != 0 && cur.parent < P) {
      const std::array<std::uint32_t, 2>& ps = impl_.nodeSpheres[cur.parent];
      via = spheres[0] == ps[0] || spheres[0] == ps[1] ? spheres[0] : spheres[1];
    }
    if (spheres[0] != via)
      relaxGroup(u, gu, spheres[0], impl_.adjacentBegin[u], impl_.adjacentSplit[u]);
    if (spheres[1] != via)
      relaxGroup(u, gu, spheres[1], impl_.adjacentSplit[u], impl_.adjacentBegin[u + 1]);
  }
  if (!sc.node(goalNode).closed) {
    fail(NoPathReason::ObstaclesBlockEveryPath, "obstacles block every path from start to goal");
    return;
  }

  // The sphere of the edge the search took from node a to its successor b on the path.
  auto sphereBetween = [&](std::uint32_t a, std::uint32_t b) -> std::uint32_t {
    if (a == startNode && b == goalNode) return direct.sphere;
    if (b == goalNode) return toGoal[static_cast<std::size_t>(sc.node(a).goalEdge)].sphere;
    if (a == startNode) {  // the first free attachment of b at its cost (as relaxed)
      for (const Attachment& at : fromStart)
        if (!at.blocked && rank[at.portal] == b && at.cost == sc.node(b).g) return at.sphere;
      return kNoIndex;
    }
    const std::array<std::uint32_t, 2>&sa = impl_.nodeSpheres[a], &sb = impl_.nodeSpheres[b];
    return sa[0] == sb[0] || sa[0] == sb[1] ? sa[0] : sa[1];
  };
  // The coarse path, start to goal.
  std::vector<std::uint32_t> chain;
  for (std::uint32_t n = goalNode; n != kNoIndex; n = sc.node(n).parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  CoarsePath& path = result_.coarse;
  path.nodes.reserve(chain.size());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const std::uint32_t n = chain[i];
    PathNode node;
    if (n == startNode) {
      node.point = q_.start;
    } else if (n == goalNode) {
      node.point = q_.goal;
    } else {
      const std::uint32_t portal = impl_.order[n];
      node.point = map_.portals[portal].disk.center;
      node.portal = portal;
      node.disk = map_.portals[portal].disk;
    }
    if (i + 1 < chain.size()) node.sphereToNext = sphereBetween(n, chain[i + 1]);
    path.nodes.push_back(node);
  }
  path.cost = sc.node(goalNode).g;
  result_.status = PlanResult::Status::Ok;
  result_.reason.clear();
}

}  // namespace

PlanResult Planner::plan(const Query& q, SearchRecord* record) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  thread_local SearchScratch scratch;
  Search search(*impl_, q, record, result, scratch);
  search.run();
  result.searchMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace vtp
