#pragma once
// PlannerIndex: the planner's query-independent index of a roadmap (internal to the planner;
// planner.cpp's Search reads it): portals in Morton order, CSR adjacency, landmarks, the
// spheres' point location and each edge's CCC test prepared on first use.

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <queue>
#include <type_traits>
#include <utility>
#include <vector>

#include "../support/parallel.h"
#include "ball_grid.h"
#include "cache_aligned.h"
#include "vtp/geometry/ccc.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/ray_scene.h"

namespace vtp::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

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
  // Stored as floats rounded outwards (lo down, hi up): a wider range only weakens the
  // bounds taken from it (Search::prepareHeuristic), and each query scans it whole.
  std::vector<float> sphereLandmarkRange;
  // An eighth of the mean edge length: the refinement's bucket width per unit of cost
  // factor (Search::refine; any width > 0 gives the same costs).
  double reverseBucketLength = 1.0;
  BallGrid sphereGrid;                     // point location: the spheres containing a point
  std::vector<std::uint8_t> sphereMetric;  // per sphere: 1 where its edges are as built
  double lengthUnit = 1.0;  // the scene's (Planner::lengthUnit), for the messages' lengths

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
    // The landmarks (most of the start: Dijkstras over the whole graph) on one thread, the
    // rest on another; neither writes what the other reads.
    const ParallelRunner runner(2);
    runner.forChunks(2, 1, [&](std::size_t begin, std::size_t) {
      if (begin == 0) {
        buildLandmarks();
        return;
      }
      buildSphereMetric(count);
      preparedState = std::make_unique<std::atomic<std::uint8_t>[]>(map.edges.size());
      preparedStore.reset(new unsigned char[map.edges.size() * sizeof(PreparedCcc)]);
      sphereGrid.build(map.spheres);
      double total = 0.0;
      for (const GraphEdge& e : map.edges)
        total += e.length;
      if (!map.edges.empty() && total > 0.0 && std::isfinite(total))
        reverseBucketLength = 0.125 * total / static_cast<double>(map.edges.size());
    });
  }

  // Spheres whose edges are those the roadmap builder makes (every pair of the sphere's
  // portals once, at the distance of their centers): only there does the triangle
  // inequality hold along edges, which the uniform-sphere rule needs; a roadmap file may
  // hold fewer or other edges, and its spheres then relax every edge. `count`: portals per
  // sphere.
  void buildSphereMetric(const std::vector<std::uint32_t>& count) {
    const std::size_t n = map.spheres.size();
    sphereMetric.assign(n, 1);
    std::vector<std::uint64_t> edgesIn(n, 0), distinct(n, 0);
    using Key = std::array<std::uint32_t, 3>;
    const auto keyOf = [](const GraphEdge& g) -> Key {
      return {g.sphere, std::min(g.portalA, g.portalB), std::max(g.portalA, g.portalB)};
    };
    for (const GraphEdge& g : map.edges) {
      const double d =
          distance(map.portals[g.portalA].disk.center, map.portals[g.portalB].disk.center);
      if (!(g.length == d)) sphereMetric[g.sphere] = 0;
      ++edgesIn[g.sphere];
    }
    // Distinct (sphere, portal, portal) keys: in one pass when the edges come sorted by them
    // (as the builder writes them), else after sorting a copy.
    const auto countDistinct = [&](auto begin, auto end, auto key) {
      for (auto it = begin; it != end; ++it) {
        const Key k = key(*it);
        if (k[1] != k[2] && (it == begin || key(*(it - 1)) != k)) ++distinct[k[0]];
      }
    };
    const bool sorted =
        std::is_sorted(map.edges.begin(), map.edges.end(),
                       [&](const GraphEdge& x, const GraphEdge& y) { return keyOf(x) < keyOf(y); });
    if (sorted) {
      countDistinct(map.edges.begin(), map.edges.end(), keyOf);
    } else {
      std::vector<Key> keys;
      keys.reserve(map.edges.size());
      for (const GraphEdge& g : map.edges)
        keys.push_back(keyOf(g));
      std::sort(keys.begin(), keys.end());
      countDistinct(keys.begin(), keys.end(), [](const Key& k) { return k; });
    }
    // Every pair once: as many distinct pairs as edges (no repeats, no loops), all of them.
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t k = count[i];
      if (edgesIn[i] != distinct[i] || distinct[i] != k * (k - 1) / 2) sphereMetric[i] = 0;
    }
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

  // Graph distances (edge lengths) from node `from` to every node (internal indices). The
  // queue is a radix heap on the bits of the (non-negative) distances, which order as the
  // distances do; the distances are those of any exact Dijkstra, bit for bit (each is the
  // least of final distance + edge length over the node's neighbours, in whatever order).
  std::vector<double> dijkstra(std::uint32_t from) const {
    std::vector<double> dist(portalCount, kInf);
    RadixHeap heap;
    dist[from] = 0.0;
    heap.push(0.0, from);
    while (!heap.empty()) {
      const auto [d, u] = heap.pop();
      if (d > dist[u]) continue;
      for (std::uint32_t i = adjacentBegin[u]; i < adjacentBegin[u + 1]; ++i) {
        const Adjacent& a = adjacent[i];
        const double nd = d + a.length;
        if (nd < dist[a.other]) {
          dist[a.other] = nd;
          heap.push(nd, a.other);
        }
      }
    }
    return dist;
  }

  // A monotone priority queue of (distance, node) (Ahuja et al. 1990): a popped key is never
  // above a later push, as in Dijkstra. Bucket b holds the keys whose highest bit differing
  // from the last popped key is bit b - 1.
  class RadixHeap {
   public:
    bool empty() const { return size_ == 0; }
    void push(double d, std::uint32_t v) {
      const std::uint64_t k = std::bit_cast<std::uint64_t>(d);
      buckets_[bucket(k)].push_back({k, v});
      ++size_;
    }
    std::pair<double, std::uint32_t> pop() {
      if (buckets_[0].empty()) {
        std::size_t b = 1;
        while (buckets_[b].empty())
          ++b;
        std::uint64_t least = buckets_[b][0].first;
        for (const auto& item : buckets_[b])
          least = std::min(least, item.first);
        last_ = least;
        for (const auto& item : buckets_[b])
          buckets_[bucket(item.first)].push_back(item);
        buckets_[b].clear();
      }
      const auto [k, v] = buckets_[0].back();
      buckets_[0].pop_back();
      --size_;
      return {std::bit_cast<double>(k), v};
    }

   private:
    std::size_t bucket(std::uint64_t k) const {
      return k == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(k ^ last_));
    }
    std::array<std::vector<std::pair<std::uint64_t, std::uint32_t>>, 65> buckets_;
    std::uint64_t last_ = 0;
    std::size_t size_ = 0;
  };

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
    std::vector<double> range(2 * L);
    for (std::size_t sp = 0; sp < n; ++sp) {
      std::fill(range.begin(), range.begin() + static_cast<std::ptrdiff_t>(L), kInf);
      std::fill(range.begin() + static_cast<std::ptrdiff_t>(L), range.end(), -kInf);
      for (std::uint32_t i = spherePortalBegin[sp]; i < spherePortalBegin[sp + 1]; ++i)
        for (std::size_t l = 0; l < L; ++l) {
          const double v = landmarkDist[rank[spherePortals[i]] * L + l];
          if (!std::isfinite(v)) continue;
          range[l] = std::min(range[l], v);
          range[L + l] = std::max(range[L + l], v);
        }
      float* out = sphereLandmarkRange.data() + 2 * sp * L;
      constexpr float kFloatInf = std::numeric_limits<float>::infinity();
      for (std::size_t l = 0; l < L; ++l) {
        const double lo = range[l], hi = range[L + l];
        const float down = static_cast<float>(lo), up = static_cast<float>(hi);
        out[l] = static_cast<double>(down) > lo ? std::nextafter(down, -kFloatInf) : down;
        out[L + l] = static_cast<double>(up) < hi ? std::nextafter(up, kFloatInf) : up;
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

}  // namespace vtp::detail
