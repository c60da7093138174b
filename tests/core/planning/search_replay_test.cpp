// Replaying a search record (planning/search_replay.h): closed and open sets and the best
// path after N expansions, from the record's parents, on a hand-made record.

#include "vtp/planning/search_replay.h"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace vtp {
namespace {

// Search nodes 0..3 are portals, 4 the start, 5 the goal.
TEST(SearchState, BestPathFollowsTheRecordedParents) {
  constexpr std::size_t kPortals = 4;
  SearchRecord r;
  r.startNode = 4;
  r.goalNode = 5;
  // The start reaches 0 and 1; 1 reaches 2 and 3, 3 reaches the goal; 0 is a dead end.
  const std::pair<std::uint32_t, std::uint32_t> free[] = {{4, 0}, {4, 1}, {1, 2}, {1, 3}, {3, 5}};
  for (const auto& [a, b] : free)
    r.edgeTests.push_back({a, b, 0, false, -1, 0, 1.0});
  r.edgeTests.push_back({1, 0, 0, true, 0, 0, 1.0});  // blocked: opens nothing
  r.expansions = {{4, 0, 5, kNoIndex}, {1, 2, 5, 4}, {0, 1, 6, 4}, {3, 4, 6, 1}, {5, 6, 6, 3}};
  const SearchState s0 = searchStateAt(r, kPortals, 0);
  EXPECT_TRUE(s0.closed.empty() && s0.open.empty() && s0.bestPath.empty());
  const SearchState s2 = searchStateAt(r, kPortals, 2);
  EXPECT_EQ(s2.closed, (std::vector<std::uint32_t>{1, 4}));
  EXPECT_EQ(s2.open, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(s2.bestPath, (std::vector<std::uint32_t>{4, 1}));
  const SearchState s3 = searchStateAt(r, kPortals, 3);
  EXPECT_EQ(s3.bestPath, (std::vector<std::uint32_t>{4, 0}));  // the node just expanded
  const SearchState s5 = searchStateAt(r, kPortals, 99);
  EXPECT_EQ(s5.bestPath, (std::vector<std::uint32_t>{4, 1, 3, 5}));
  EXPECT_EQ(s5.open, (std::vector<std::uint32_t>{2}));
}

}  // namespace
}  // namespace vtp
