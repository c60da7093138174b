// The search stage (SPEC 7 `search`): closed and open sets and the best path after N
// expansions, replayed from the search record (searchStateAt).

#include "vtp/planning/search_replay.h"

#include "../view_text.h"
#include "plan_view_impl.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

void PlanView::Impl::drawSearch() {
  const SearchState st = searchStateAt(plan->search, map()->portals.size(), step);
  std::vector<Vec3> closed, open, best;
  for (auto v : st.closed)
    closed.push_back(searchNodePoint(*map(), *plan, v));
  for (auto v : st.open)
    open.push_back(searchNodePoint(*map(), *plan, v));
  for (auto v : st.bestPath)
    best.push_back(searchNodePoint(*map(), *plan, v));
  // From the refinement on: the portals whose exact static cost to the goal it knows, small
  // and pale under the closed and open sets (planner.h, Heuristic).
  const auto& settled = plan->search.settledByRefinement;
  const bool refined =
      !settled.empty() && static_cast<std::uint64_t>(step) >= plan->search.refinedAfter;
  if (refined) {
    std::vector<Vec3> known;
    known.reserve(settled.size());
    for (const SearchRecord::Settled& s : settled)
      known.push_back(map()->portals[s.portal].disk.center);
    layers.addPoints("exact static cost known", known, 0.4).color(kStaticKnown);
  }
  if (!closed.empty()) layers.addPoints("closed set", closed, 0.9).color(kClosedSet);
  if (!open.empty()) layers.addPoints("open set", open, 1.1).color(kOpen);
  drawPolyline("best path", best, palette::kHighlight, 2.2);
  if (!best.empty()) {
    const Vec3 cur[1] = {best.back()};
    layers.addPoints("current node", cur, 1.6).color(palette::kHighlight);
  }
  entries.push_back({"closed set (" + std::to_string(closed.size()) + ")", kClosedSet});
  entries.push_back({"open set (" + std::to_string(open.size()) + ")", kOpen});
  entries.push_back({"best path to the expanded node", palette::kHighlight});
  if (refined) {  // (appended piece by piece: GCC 12 warns of a false -Wrestrict otherwise)
    std::string known = "exact static cost to the goal known (";
    known += std::to_string(settled.size());
    known += ')';
    entries.push_back({known, kStaticKnown});
  }
  const auto& ex = plan->search.expansions;
  if (step > 0 && step <= static_cast<int>(ex.size())) {
    const auto& e = ex[static_cast<std::size_t>(step - 1)];
    const std::string node = e.node == plan->search.startNode  ? "start"
                             : e.node == plan->search.goalNode ? "goal"
                                                               : "portal " + std::to_string(e.node);
    stepLine = "step " + std::to_string(step) + " of " + std::to_string(ex.size()) + ": expanded " +
               node + "  g = " + fixed(e.g) + "  f = " + fixed(e.f);
  } else {
    stepLine = "step 0 of " + std::to_string(ex.size()) + ": before the first expansion";
  }
}

}  // namespace vtp
