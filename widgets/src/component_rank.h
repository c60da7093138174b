#pragma once
// How the GUI names a portal's component (numbered by size: vtp/roadmap/component_ranks.h).
// Private to vtp_widgets.

#include <cstdint>
#include <string>

#include "vtp/roadmap/component_ranks.h"
#include "vtp/roadmap/roadmap.h"

namespace vtp {

// "component 3 (91 nodes; id 0 in the roadmap)": how the legend names the portal's
// component, with its id; empty for an index out of range.
std::string componentOfPortal(const Roadmap& map, const ComponentRanks& ranks,
                              std::uint32_t portal);

}  // namespace vtp
