#pragma once
// The graph's components numbered as the legend numbers them: by size, largest first,
// from 1 (ties in the roadmap's order). The graph stage's legend, its Explain text and the
// inspector's pick text all say "component N" in this numbering; the roadmap file's own
// component ids are another order. Private to vtp_widgets.

#include <cstdint>
#include <string>
#include <vector>

#include "vtp/roadmap/roadmap.h"

namespace vtp {

struct ComponentRanks {
  std::vector<std::uint32_t> rank;  // component id -> 0 for the largest, 1 for the next...
  std::vector<std::size_t> size;    // by rank: nodes (portals) in the component
};
ComponentRanks rankComponents(const Roadmap& map);

// "component 3 (91 nodes; id 0 in the roadmap)": how the legend names the portal's
// component, with its id; empty for an index out of range.
std::string componentOfPortal(const Roadmap& map, const ComponentRanks& ranks,
                              std::uint32_t portal);

}  // namespace vtp
