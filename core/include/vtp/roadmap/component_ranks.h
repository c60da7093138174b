#pragma once
// The graph's components numbered by size, largest first (ties in the roadmap's order): the
// numbering every message and view says "component N" in (N = rank + 1), the planner's
// no-path reason and the GUI's graph legend, Explain and picks alike. The roadmap file's own
// component ids are another order.

#include <cstdint>
#include <vector>

#include "vtp/roadmap/roadmap.h"

namespace vtp {

struct ComponentRanks {
  std::vector<std::uint32_t> rank;  // component id -> 0 for the largest, 1 for the next...
  std::vector<std::size_t> size;    // by rank: nodes (portals) in the component
};
ComponentRanks rankComponents(const Roadmap& map);

}  // namespace vtp
