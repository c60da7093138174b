#pragma once
// Replaying a SearchRecord (SPEC 7 stage `search`): the state of A* after N expansions, as
// the GUI's search stage draws it and the tests check it. Exact: the record is replayed, not
// re-searched.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vtp/planning/planner.h"

namespace vtp {

// Closed and open search nodes (open: reached by a free tested edge from a closed node) and
// the best path (search nodes, start first) to the last expanded node, by the expansions'
// recorded parents.
struct SearchState {
  std::vector<std::uint32_t> closed;
  std::vector<std::uint32_t> open;
  std::vector<std::uint32_t> bestPath;
};

// The state after `expansions` expansions (clamped to the record) of a search over a roadmap
// of `portals` portals (search nodes 0 .. portals + 1).
SearchState searchStateAt(const SearchRecord& rec, std::size_t portals, int expansions);

}  // namespace vtp
