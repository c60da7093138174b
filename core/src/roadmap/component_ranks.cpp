#include "vtp/roadmap/component_ranks.h"

#include <algorithm>
#include <numeric>

namespace vtp {

ComponentRanks rankComponents(const Roadmap& map) {
  ComponentRanks out;
  std::vector<std::size_t> size(map.componentCount, 0);
  for (const std::uint32_t c : map.component)
    if (c < size.size()) ++size[c];
  std::vector<std::uint32_t> order(size.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
  out.rank.assign(size.size(), 0);
  for (std::uint32_t r = 0; r < order.size(); ++r) {
    out.rank[order[r]] = r;
    out.size.push_back(size[order[r]]);
  }
  return out;
}

}  // namespace vtp
