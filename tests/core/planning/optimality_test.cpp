// The planner's path costs against a textbook Dijkstra written here from SPEC 3 alone: the
// graph is the roadmap's portals and edges plus the start and goal attached to every portal
// of every sphere containing them, each edge priced from the public predicates (the
// strategy's connection test against every inflated obstacle meeting the edge's sphere, the
// frusta's covered fraction, the focus sphere's visibility row). The planner prunes (the
// landmark and visibility heuristic and its refinement with the exact static cost to go,
// its closed set, edges of uniform spheres it skips);
// none of that is here, so a pruning rule that dropped a cheaper path would show as a
// costlier plan.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "planning_fixtures.h"
#include "vtp/geometry/connection_test.h"
#include "vtp/geometry/shadow_frustum.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/portal_graph.h"
#include "vtp/scene/procedural.h"

namespace vtp {
namespace {

using testing_support::componentOf;
using testing_support::freePoint;
using testing_support::randomObstacles;
using testing_support::Rng;
using testing_support::World;

constexpr double kInf = std::numeric_limits<double>::infinity();

// SPEC 3's cost of one connection lying in sphere s, or infinity when an obstacle blocks it.
class EdgePricer {
 public:
  EdgePricer(const World& w, const Query& q) : w_(w), q_(q) {
    for (const Ball& b : q.obstacles)
      inflated_.push_back(inflated(b, q.cameraRadius));
    frusta_ = shadowFrusta(q.focus, q.obstacles);
    focus_ = w.planner->focusSphere(q.focus);
    hasTable_ = w.map.visibility.size() == w.map.spheres.size() && focus_ != kNoIndex;
  }
  double cost(const Connection& c, const Segment& seg, std::uint32_t s) const {
    const Ball& sphere = w_.map.spheres[s];
    for (const Ball& b : inflated_)
      if (intersects(sphere, b) && test(q_.strategy, c, b, sphere).intersects) return kInf;
    const double covered = frusta_.empty() ? 0.0 : coveredFraction(frusta_, seg).fraction;
    const double v = (hasTable_ ? w_.map.visibility.get(focus_, s) : 1.0) * (1.0 - covered);
    return distance(seg.a, seg.b) * (1.0 + q_.alpha * (1.0 - v));
  }

 private:
  const World& w_;
  const Query& q_;
  std::vector<Ball> inflated_;
  std::vector<ShadowFrustum> frusta_;
  std::uint32_t focus_ = kNoIndex;
  bool hasTable_ = false;
};

// The cheapest costs from node `from` over the whole graph, up to node `stopAt` (infinity:
// not reached). Nodes: portals, then start (P) and goal (P + 1).
std::vector<double> dijkstraFrom(const World& w, const Query& q, std::uint32_t from,
                                 std::uint32_t stopAt) {
  const Roadmap& m = w.map;
  const std::uint32_t P = static_cast<std::uint32_t>(m.portals.size());
  const EdgePricer price(w, q);
  struct Arc {
    std::uint32_t to;
    double cost;
  };
  std::vector<std::vector<Arc>> arcs(P + 2);
  for (const GraphEdge& e : m.edges) {
    const Disk& a = m.portals[e.portalA].disk;
    const Disk& b = m.portals[e.portalB].disk;
    const double c = price.cost(CircleCircle{a, b}, Segment{a.center, b.center}, e.sphere);
    if (c == kInf) continue;
    arcs[e.portalA].push_back({e.portalB, c});
    arcs[e.portalB].push_back({e.portalA, c});
  }
  const std::pair<Vec3, std::uint32_t> ends[] = {{q.start, P}, {q.goal, P + 1}};
  for (const auto& [p, node] : ends)
    for (std::uint32_t s = 0; s < m.spheres.size(); ++s) {
      if (!contains(m.spheres[s], p)) continue;
      for (std::uint32_t k = 0; k < P; ++k) {
        if (m.portals[k].sphereA != s && m.portals[k].sphereB != s) continue;
        const Disk& d = m.portals[k].disk;
        const double c = price.cost(PointCircle{p, d}, Segment{p, d.center}, s);
        if (c == kInf) continue;
        arcs[node].push_back({k, c});
        arcs[k].push_back({node, c});
      }
    }
  std::vector<double> dist(P + 2, kInf);
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[from] = 0.0;
  heap.push({0.0, from});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[u]) continue;
    if (u == stopAt) break;
    for (const Arc& a : arcs[u])
      if (d + a.cost < dist[a.to]) {
        dist[a.to] = d + a.cost;
        heap.push({dist[a.to], a.to});
      }
  }
  return dist;
}

// The cheapest start-goal cost over the whole graph (infinity: no path).
double dijkstraCost(const World& w, const Query& q) {
  const std::uint32_t P = static_cast<std::uint32_t>(w.map.portals.size());
  return dijkstraFrom(w, q, P, P + 1)[P + 1];
}

bool inSomeSphere(const World& w, const Vec3& p) {
  return std::any_of(w.map.spheres.begin(), w.map.spheres.end(),
                     [&](const Ball& b) { return contains(b, p); });
}
bool shareASphere(const World& w, const Vec3& a, const Vec3& b) {
  return std::any_of(w.map.spheres.begin(), w.map.spheres.end(),
                     [&](const Ball& s) { return contains(s, a) && contains(s, b); });
}

struct Counts {
  int ok = 0, noPath = 0;
  int refined = 0;  // plans whose refinement ran (Heuristic in planner.h)
};

// `count` seeded queries (every strategy, alpha 0 to 4, 0 to 12 obstacles, some of them
// placed on the path so that edges are blocked and frusta cut): the planner's status and
// cost against the oracle's. Queries whose start and goal share a sphere are redrawn (the
// direct connection is priced in the planner's sphere order, not part of this check).
Counts compareWithOracle(const World& w, int count, std::uint64_t seed0) {
  Counts n;
  const double alphas[] = {0.0, 1.0, 2.0, 4.0};
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(i);
    Rng rng(seed);
    Query q;
    q.cameraRadius = w.rc;
    q.alpha = alphas[i % 4];
    q.strategy = kAllStrategies[i % 5];
    q.focus = freePoint(w, rng, 0.0);
    q.start = freePoint(w, rng, 0.2);
    q.goal = freePoint(w, rng, 0.2);
    // Mostly in the start's component (pairs across components fail at once).
    const long component = componentOf(w, q.start);
    for (int tries = 0;
         tries < 200 && (shareASphere(w, q.start, q.goal) || componentOf(w, q.goal) != component);
         ++tries)
      q.goal = freePoint(w, rng, 0.2);
    if (shareASphere(w, q.start, q.goal) || !inSomeSphere(w, q.start) || !inSomeSphere(w, q.goal))
      continue;
    q.obstacles = randomObstacles(w, rng, i % 13, 0.15, 0.6, {q.start, q.goal});
    // Without obstacles, the plan's path tells where to put some that matter.
    const PlanResult free = w.planner->plan(q);
    if (free.status == PlanResult::Status::Ok && i % 2 == 0) {
      const std::vector<PathNode>& nodes = free.coarse.nodes;
      for (int k = 1; k <= 3 && nodes.size() > 2; ++k) {
        const Vec3 c = nodes[nodes.size() * static_cast<std::size_t>(k) / 4].point;
        const Ball b{c, rng.uniform(0.1, 0.4)};
        if (distance(c, q.start) > b.radius + 3 * w.rc && distance(c, q.goal) > b.radius + 3 * w.rc)
          q.obstacles.push_back(b);
      }
    }
    const double oracle = dijkstraCost(w, q);
    SCOPED_TRACE(w.name + " seed " + std::to_string(seed) + " strategy " +
                 std::string(name(q.strategy)) + " alpha " + std::to_string(q.alpha) +
                 " obstacles " + std::to_string(q.obstacles.size()));
    (oracle == kInf ? n.noPath : n.ok) += 1;
    // As configured (refinement after kStaticRefineAfter expansions), never refined, and
    // refined before the first expansion, after the first and after a few (the refinement
    // must leave status and cost unchanged wherever it starts).
    const std::uint64_t refineAfter[] = {q.staticRefineAfter, kNeverRefine, 0, 1,
                                         3 + static_cast<std::uint64_t>(i % 60)};
    for (const std::uint64_t after : refineAfter) {
      SCOPED_TRACE("refinement after " + std::to_string(after) + " expansions");
      Query qr = q;
      qr.staticRefineAfter = after;
      const PlanResult r = w.planner->plan(qr);
      if (r.staticSettled > 0) ++n.refined;
      if (oracle == kInf) {
        EXPECT_EQ(r.status, PlanResult::Status::NoPath) << "cost " << r.coarse.cost;
        continue;
      }
      EXPECT_EQ(r.status, PlanResult::Status::Ok) << r.reason;
      if (r.status != PlanResult::Status::Ok) continue;
      EXPECT_NEAR(r.coarse.cost, oracle, 1e-9 * std::max(1.0, oracle));
    }
  }
  return n;
}

// The portals the refinement reports settled (SearchRecord::settledByRefinement, drawn in
// the search stage) carry the exact static cost to the goal: the oracle's Dijkstra from the
// goal, on queries without obstacles (where every cost is static), alpha 0 to 4.
TEST(PlannerOptimality, TheRefinementsSettledPortalsCarryTheStaticCostToTheGoal) {
  const double alphas[] = {0.0, 1.0, 2.0, 4.0};
  for (const std::string& name : proceduralSceneNames()) {
    const World* w = testing_support::world(name);
    ASSERT_NE(w, nullptr);
    const std::uint32_t P = static_cast<std::uint32_t>(w->map.portals.size());
    std::size_t checked = 0;
    int refined = 0;
    for (int i = 0; i < 24; ++i) {
      const std::uint64_t seed = 47000 + static_cast<std::uint64_t>(i);
      Rng rng(seed);
      Query q;
      q.cameraRadius = w->rc;
      q.alpha = alphas[i % 4];
      q.focus = freePoint(*w, rng, 0.0);
      q.start = freePoint(*w, rng, 0.2);
      q.goal = freePoint(*w, rng, 0.2);
      if (!inSomeSphere(*w, q.goal) || shareASphere(*w, q.start, q.goal)) continue;
      SearchRecord record;
      const PlanResult r = w->planner->plan(q, &record);
      if (r.status != PlanResult::Status::Ok) continue;
      if (!record.settledByRefinement.empty()) ++refined;
      const std::vector<double> oracle = dijkstraFrom(*w, q, P + 1, kNoIndex);
      for (const SearchRecord::Settled& s : record.settledByRefinement) {
        ASSERT_LT(s.portal, P);
        EXPECT_NEAR(s.cost, oracle[s.portal], 1e-9 * std::max(1.0, oracle[s.portal]))
            << name << " seed " << seed << " portal " << s.portal;
        ++checked;
      }
      EXPECT_EQ(record.refinedAfter, 1u) << name << " seed " << seed;
    }
    std::printf("%-8s %d plans refined, %zu settled portals checked\n", name.c_str(), refined,
                checked);
    EXPECT_GT(refined, 5) << name;
    EXPECT_GT(checked, 100u) << name;
  }
}

TEST(PlannerOptimality, CostEqualsATextbookDijkstraOnEveryProceduralScene) {
  for (const std::string& name : proceduralSceneNames()) {
    const World* w = testing_support::world(name);
    ASSERT_NE(w, nullptr);
    const Counts n = compareWithOracle(*w, 60, 31000);
    std::printf("%-8s %d paths, %d without, %d plans refined\n", name.c_str(), n.ok, n.noPath,
                n.refined);
    EXPECT_GT(n.ok, 20) << name;
    EXPECT_GT(n.refined, 2 * n.ok) << name;
  }
}

// A roadmap file may hold fewer edges than the builder makes: there a portal's neighbours
// in a sphere differ from its parent's, and the uniform-sphere rule must not apply. With
// every third edge dropped, the planner must still match the oracle on the thinned graph.
TEST(PlannerOptimality, CostEqualsATextbookDijkstraOnAThinnedRoadmap) {
  for (const std::string& name : {std::string("maze"), std::string("pillars")}) {
    const World* full = testing_support::world(name);
    ASSERT_NE(full, nullptr);
    World w;
    w.name = name + " thinned";
    w.mesh = full->mesh;
    w.scene = std::make_unique<RayScene>(w.mesh);
    w.map = full->map;
    w.rc = full->rc;
    std::vector<GraphEdge> kept;
    for (std::size_t e = 0; e < full->map.edges.size(); ++e)
      if (e % 3 != 0) kept.push_back(full->map.edges[e]);
    w.map.edges = kept;
    w.map.componentCount = connectedComponents(w.map.portals.size(), w.map.edges, w.map.component);
    w.planner = std::make_unique<Planner>(w.map, *w.scene);
    const Counts n = compareWithOracle(w, 60, 33000);
    std::printf("%-16s %d paths, %d without, %d plans refined\n", w.name.c_str(), n.ok, n.noPath,
                n.refined);
    EXPECT_GT(n.ok, 15) << w.name;
    EXPECT_GT(n.refined, 2 * n.ok) << w.name;
  }
}

TEST(PlannerOptimality, CostEqualsATextbookDijkstraOnWillowgarage) {
  const World* w = testing_support::world("willowgarage_office.dae", true);
  if (w == nullptr) GTEST_SKIP() << "willowgarage_office.dae not found";
  const Counts n = compareWithOracle(*w, 30, 32000);
  std::printf("willowgarage %d paths, %d without, %d plans refined\n", n.ok, n.noPath, n.refined);
  EXPECT_GT(n.ok, 15);
  EXPECT_GT(n.refined, 2 * n.ok);
}

}  // namespace
}  // namespace vtp
