#include "vtp/planning/search_replay.h"

#include <algorithm>

namespace vtp {

SearchState searchStateAt(const SearchRecord& rec, std::size_t portals, int expansions) {
  SearchState out;
  const std::size_t nodes = portals + 2;
  const int n = std::clamp(expansions, 0, static_cast<int>(rec.expansions.size()));
  std::vector<std::vector<std::size_t>> from(nodes);
  for (std::size_t k = 0; k < rec.edgeTests.size(); ++k) {
    const auto& t = rec.edgeTests[k];
    if (t.blocked || t.from >= nodes || t.to >= nodes) continue;
    from[t.from].push_back(k);
  }
  std::vector<std::uint32_t> parent(nodes, kNoIndex);
  std::vector<std::uint8_t> closed(nodes, 0), open(nodes, 0);
  // Replay: each expansion closes its node, with the parent A* reached it from; the free
  // edges tested from it open their ends.
  for (int k = 0; k < n; ++k) {
    const auto& e = rec.expansions[static_cast<std::size_t>(k)];
    if (e.node >= nodes) continue;
    parent[e.node] = e.parent < nodes ? e.parent : kNoIndex;
    closed[e.node] = 1;
    for (std::size_t i : from[e.node])
      open[rec.edgeTests[i].to] = 1;
  }
  for (std::uint32_t v = 0; v < nodes; ++v) {
    if (closed[v])
      out.closed.push_back(v);
    else if (open[v])
      out.open.push_back(v);
  }
  if (n > 0) {
    std::uint32_t v = rec.expansions[static_cast<std::size_t>(n - 1)].node;
    for (std::size_t guard = 0; v != kNoIndex && guard < nodes; ++guard) {
      out.bestPath.push_back(v);
      v = parent[v];
    }
    std::reverse(out.bestPath.begin(), out.bestPath.end());
  }
  return out;
}

}  // namespace vtp
