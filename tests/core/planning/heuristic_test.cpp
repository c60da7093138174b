// The A* heuristics (planner.h, Heuristic): Visibility and Euclidean must find paths of the
// same cost as Dijkstra (Heuristic::Zero, the oracle) on seeded queries of every
// procedural scene and of willowgarage_office.dae, with obstacles, several alpha values,
// and starts and goals outside every sphere; an inadmissible or inconsistent heuristic
// would return a costlier path on some of them. Visibility must also expand fewer nodes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "planning_fixtures.h"
#include "vtp/planning/planner.h"
#include "vtp/scene/procedural.h"

namespace vtp {
namespace {

using testing_support::componentOf;
using testing_support::freePoint;
using testing_support::randomObstacles;
using testing_support::Rng;
using testing_support::World;

// A free point outside every roadmap sphere (clear of the geometry by `margin`), or the
// fallback when the domain has none.
Vec3 pointOutsideSpheres(const World& w, Rng& rng, double margin, const Vec3& fallback) {
  const Aabb& d = w.map.domain;
  for (int tries = 0; tries < 20000; ++tries) {
    const Vec3 p{rng.uniform(d.lo.x, d.hi.x), rng.uniform(d.lo.y, d.hi.y),
                 rng.uniform(d.lo.z, d.hi.z)};
    if (std::any_of(w.map.spheres.begin(), w.map.spheres.end(),
                    [&](const Ball& b) { return contains(b, p); }))
      continue;
    if (w.scene->inside(p) || w.scene->distanceToGeometry(p, margin) < margin) continue;
    return p;
  }
  return fallback;
}

struct Totals {
  // Expansions; visibility with its refinement after kStaticRefineAfter (the default),
  // unrefined without it.
  std::uint64_t visibility = 0, unrefined = 0, euclidean = 0, zero = 0;
  std::uint64_t settled = 0;  // by the refinements
  int ok = 0, outside = 0;
};

// Plans `count` seeded queries four times (each heuristic, and the visibility one without
// its refinement, which otherwise starts after refineAfter expansions) and checks that
// status, reason and cost agree; returns the expansion totals.
Totals compareHeuristics(const World& w, int count, std::uint64_t seed0,
                         std::uint64_t refineAfter = kStaticRefineAfter) {
  Totals t;
  const double alphas[] = {0.0, 0.5, 2.0, 8.0};
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(i);
    Rng rng(seed);
    Query q;
    q.cameraRadius = w.rc;
    q.alpha = alphas[i % 4];
    q.strategy = i % 3 == 0 ? Strategy::Thesis : Strategy::Hull;
    q.focus = freePoint(w, rng, 0.0);
    q.start = freePoint(w, rng, 0.2);
    q.goal = freePoint(w, rng, 0.2);
    // Mostly in the start's roadmap component (pairs across components fail at once).
    const long component = componentOf(w, q.start);
    for (int tries = 0; tries < 200 && componentOf(w, q.goal) != component; ++tries)
      q.goal = freePoint(w, rng, 0.2);
    // Every fifth query: the goal (or the start) outside every sphere, attached by view.
    if (i % 5 == 1) q.goal = pointOutsideSpheres(w, rng, 0.2, q.goal);
    if (i % 5 == 3) q.start = pointOutsideSpheres(w, rng, 0.2, q.start);
    q.obstacles = randomObstacles(w, rng, i % 11, 0.15, 0.5, {q.start, q.goal});
    PlanResult r[4];
    const Heuristic kinds[4] = {Heuristic::Visibility, Heuristic::Visibility, Heuristic::Euclidean,
                                Heuristic::Zero};
    const char* labels[4] = {"visibility", "unrefined", "euclidean", "dijkstra"};
    for (int k = 0; k < 4; ++k) {
      q.heuristic = kinds[k];
      q.staticRefineAfter = k == 1 ? kNeverRefine : refineAfter;
      r[k] = w.planner->plan(q);
    }
    for (int k = 0; k < 3; ++k) {
      SCOPED_TRACE(w.name + " seed " + std::to_string(seed) + " heuristic " + labels[k] +
                   " alpha " + std::to_string(q.alpha));
      EXPECT_EQ(r[k].status, r[3].status) << r[k].reason << " | " << r[3].reason;
      if (r[k].status != r[3].status) continue;
      EXPECT_EQ(r[k].reason, r[3].reason);
      if (r[3].status != PlanResult::Status::Ok) continue;
      EXPECT_NEAR(r[k].coarse.cost, r[3].coarse.cost, 1e-9 * std::max(1.0, r[3].coarse.cost));
    }
    if (r[3].status == PlanResult::Status::Ok) {
      ++t.ok;
      if (i % 5 == 1 || i % 5 == 3) ++t.outside;
    }
    t.visibility += r[0].expanded;
    t.unrefined += r[1].expanded;
    t.euclidean += r[2].expanded;
    t.zero += r[3].expanded;
    t.settled += r[0].staticSettled;
    EXPECT_EQ(r[1].staticSettled, 0u);
    // Below refineAfter expansions the refinement never starts: the same search.
    if (r[1].expanded < refineAfter) {
      EXPECT_EQ(r[0].expanded, r[1].expanded);
    }
  }
  return t;
}

TEST(PlannerHeuristic, SameCostAsDijkstraOnEveryProceduralScene) {
  for (const std::string& name : proceduralSceneNames()) {
    const World* w = testing_support::world(name);
    ASSERT_NE(w, nullptr);
    const Totals t = compareHeuristics(*w, 120, 7100);
    std::printf(
        "%-8s ok %3d (%d with an end outside the spheres)  expanded: visibility %llu "
        "(unrefined %llu), euclidean %llu, dijkstra %llu\n",
        name.c_str(), t.ok, t.outside, static_cast<unsigned long long>(t.visibility),
        static_cast<unsigned long long>(t.unrefined), static_cast<unsigned long long>(t.euclidean),
        static_cast<unsigned long long>(t.zero));
    EXPECT_GT(t.ok, 60) << name;
    EXPECT_LE(t.visibility, t.unrefined) << name;
    EXPECT_LE(t.unrefined, t.euclidean) << name;
    EXPECT_LE(t.euclidean, t.zero) << name;
  }
}

TEST(PlannerHeuristic, SameCostAsDijkstraOnWillowgarageAndFewerExpansions) {
  const World* w = testing_support::world("willowgarage_office.dae", true);
  if (w == nullptr) GTEST_SKIP() << "willowgarage_office.dae not found";
  // (Its test roadmap is coarse: searches end within a few hundred expansions, so the
  // refinement starts after 50 here.)
  const Totals t = compareHeuristics(*w, 80, 9100, 50);
  std::printf(
      "willowgarage ok %d  expanded: visibility %llu (unrefined %llu; refinements settled "
      "%llu), euclidean %llu, dijkstra %llu\n",
      t.ok, static_cast<unsigned long long>(t.visibility),
      static_cast<unsigned long long>(t.unrefined), static_cast<unsigned long long>(t.settled),
      static_cast<unsigned long long>(t.euclidean), static_cast<unsigned long long>(t.zero));
  EXPECT_GT(t.ok, 40);
  // The visibility bound must pay on a real scene, not only tie; and its refinement on the
  // long searches.
  EXPECT_LT(static_cast<double>(t.unrefined), 0.9 * static_cast<double>(t.euclidean));
  EXPECT_GT(t.settled, 0u);
  EXPECT_LT(static_cast<double>(t.visibility), 0.8 * static_cast<double>(t.unrefined));
}

// A goal outside every sphere attaches by view to the portals it sees, which may belong to
// several roadmap components; the landmarks lie in the large components only (planner
// index, buildLandmarks). A landmark that reaches some of the goal's attached portals but
// not others must be dropped for that goal: bounding with it from the portals it reaches
// alone put every node of the other components at an infinite distance, and a start there
// found no path (undo the rule in Search::landmarksToward and this test fails). Each
// start is a portal center of a component with a portal near the goal; the oracle is
// Dijkstra (Heuristic::Zero).
TEST(PlannerHeuristic, AGoalAttachedToSeveralComponentsIsReachedFromEach) {
  std::vector<const World*> worlds;
  for (const std::string& name : proceduralSceneNames())
    worlds.push_back(testing_support::world(name));
  if (const World* w = testing_support::world("willowgarage_office.dae", true)) worlds.push_back(w);
  int goalsFromSeveral = 0, pairs = 0;
  for (const World* w : worlds) {
    ASSERT_NE(w, nullptr);
    const Roadmap& m = w->map;
    std::vector<std::uint32_t> size(m.componentCount, 0);
    for (const std::uint32_t c : m.component)
      ++size[c];
    Rng rng(7300);
    for (int g = 0; g < 60; ++g) {
      constexpr double kNone = std::numeric_limits<double>::infinity();
      const Vec3 goal = pointOutsideSpheres(*w, rng, 0.2, Vec3{kNone, kNone, kNone});
      if (!std::isfinite(goal.x)) break;
      // Per component, its portal nearest the goal, when within 3 m.
      std::vector<std::uint32_t> nearest(m.componentCount, kNoIndex);
      for (std::uint32_t k = 0; k < m.portals.size(); ++k) {
        const double d = distance(m.portals[k].disk.center, goal);
        std::uint32_t& best = nearest[m.component[k]];
        if (d < 3.0 && (best == kNoIndex || d < distance(m.portals[best].disk.center, goal)))
          best = k;
      }
      // Where the goal attaches to a large component and a small one, both ends matter.
      bool large = false, small = false;
      for (std::uint32_t c = 0; c < m.componentCount; ++c) {
        if (nearest[c] == kNoIndex) continue;
        (10 * size[c] >= m.portals.size() ? large : small) = true;
      }
      if (!large || !small) continue;
      int reached = 0;
      for (std::uint32_t c = 0; c < m.componentCount; ++c) {
        if (nearest[c] == kNoIndex) continue;
        Query q;
        q.cameraRadius = w->rc;
        q.alpha = 2.0;
        q.strategy = Strategy::Hull;
        q.start = m.portals[nearest[c]].disk.center;
        q.goal = goal;
        q.focus = goal;
        q.heuristic = Heuristic::Zero;
        const PlanResult oracle = w->planner->plan(q);
        q.heuristic = Heuristic::Visibility;
        const PlanResult r = w->planner->plan(q);
        SCOPED_TRACE(w->name + " goal " + std::to_string(g) + " component " + std::to_string(c) +
                     " of " + std::to_string(size[c]) + " portals");
        EXPECT_EQ(r.status, oracle.status) << r.reason << " | " << oracle.reason;
        if (oracle.status != PlanResult::Status::Ok || r.status != oracle.status) continue;
        EXPECT_NEAR(r.coarse.cost, oracle.coarse.cost, 1e-9 * std::max(1.0, oracle.coarse.cost));
        ++reached;
        ++pairs;
      }
      if (reached >= 2) ++goalsFromSeveral;
    }
  }
  std::printf("goals reached from two or more components: %d (%d start-goal pairs)\n",
              goalsFromSeveral, pairs);
  EXPECT_GT(goalsFromSeveral, 0)
      << "no goal attaches to several components: the test shows nothing";
}

}  // namespace
}  // namespace vtp
