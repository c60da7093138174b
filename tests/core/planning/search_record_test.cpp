// The search record (SPEC 7 stage `search`): every expansion names the node it was reached
// from, so the GUI draws A*'s best path to the expanded node exactly; the last expansion's
// parent chain is the coarse path. Seeded queries on the procedural scenes, with obstacles.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planning_fixtures.h"
#include "vtp/planning/planner.h"
#include "vtp/planning/search_replay.h"

namespace vtp {
namespace {

using testing_support::freePoint;
using testing_support::randomObstacles;
using testing_support::Rng;
using testing_support::World;

// The chain of search nodes from the start to expansion k's node, by the recorded parents
// (searchStateAt, as the GUI draws it); the record's portals are its search nodes below the
// start's.
std::vector<std::uint32_t> parentChain(const SearchRecord& rec, std::size_t k) {
  return searchStateAt(rec, rec.startNode, static_cast<int>(k) + 1).bestPath;
}

TEST(SearchRecord, ExpansionParentsGiveTheCoarsePath) {
  int checked = 0;
  for (const std::string scene : {"maze", "rooms", "pillars"}) {
    const World* w = testing_support::world(scene);
    for (int i = 0; i < 12; ++i) {
      const std::uint64_t seed = 4100 + static_cast<std::uint64_t>(i);
      SCOPED_TRACE(scene + " seed " + std::to_string(seed));
      Rng rng(seed);
      Query q;
      q.cameraRadius = w->rc;
      q.start = freePoint(*w, rng, 0.2);
      q.goal = freePoint(*w, rng, 0.2);
      q.focus = freePoint(*w, rng, 0.0);
      q.alpha = i % 3 == 0 ? 0.0 : 2.0;
      q.obstacles = randomObstacles(*w, rng, i % 4, 0.2, 0.5, {q.start, q.goal});
      SearchRecord rec;
      const PlanResult r = w->planner->plan(q, &rec);
      if (r.status != PlanResult::Status::Ok) continue;
      ASSERT_FALSE(rec.expansions.empty());
      EXPECT_EQ(rec.expansions.size(), r.expanded);
      EXPECT_EQ(rec.expansions.front().node, rec.startNode);
      EXPECT_EQ(rec.expansions.front().parent, kNoIndex);
      EXPECT_EQ(rec.expansions.back().node, rec.goalNode);
      // Parents close first: each expansion's parent was expanded before it.
      std::vector<bool> closed(rec.goalNode + 1, false);
      for (const auto& e : rec.expansions) {
        EXPECT_TRUE(e.parent == kNoIndex || closed[e.parent]) << "node " << e.node;
        closed[e.node] = true;
      }
      // Every expansion's chain starts at the start; the last one's is the coarse path.
      for (std::size_t k = 0; k < rec.expansions.size(); k += 7) {
        const auto chain = parentChain(rec, k);
        ASSERT_FALSE(chain.empty()) << "expansion " << k;
        EXPECT_EQ(chain.front(), rec.startNode);
      }
      const auto chain = parentChain(rec, rec.expansions.size() - 1);
      ASSERT_EQ(chain.size(), r.coarse.nodes.size());
      for (std::size_t k = 0; k < chain.size(); ++k) {
        const PathNode& n = r.coarse.nodes[k];
        const std::uint32_t want = k == 0                  ? rec.startNode
                                   : k + 1 == chain.size() ? rec.goalNode
                                                           : n.portal;
        EXPECT_EQ(chain[k], want) << "node " << k;
      }
      // Deterministic: the same query records the same parents.
      SearchRecord again;
      w->planner->plan(q, &again);
      ASSERT_EQ(again.expansions.size(), rec.expansions.size());
      for (std::size_t k = 0; k < rec.expansions.size(); ++k) {
        EXPECT_EQ(again.expansions[k].node, rec.expansions[k].node);
        EXPECT_EQ(again.expansions[k].parent, rec.expansions[k].parent);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace vtp
