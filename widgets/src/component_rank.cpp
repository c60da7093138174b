#include "component_rank.h"

#include <algorithm>
#include <numeric>

namespace vtp {

std::string componentOfPortal(const Roadmap& map, const ComponentRanks& ranks,
                              std::uint32_t portal) {
  if (portal >= map.component.size()) return {};
  const std::uint32_t id = map.component[portal];
  if (id >= ranks.rank.size()) return {};
  const std::uint32_t r = ranks.rank[id];
  const std::size_t n = ranks.size[r];
  return "component " + std::to_string(r + 1) + " (" + std::to_string(n) +
         (n == 1 ? " node" : " nodes") + "; id " + std::to_string(id) + " in the roadmap)";
}

}  // namespace vtp
