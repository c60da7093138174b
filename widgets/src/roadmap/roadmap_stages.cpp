// RoadmapView's stages (SPEC 7 `scene`, `spheres`, `portals`, `graph`, `visibility`):
// their names, their steps, which layers each shows, and one step drawn (rebuild).

#include <algorithm>

#include "../component_rank.h"
#include "../view_text.h"
#include "roadmap_view_impl.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

const char* stageName(RoadmapStage s) {
  switch (s) {
    case RoadmapStage::Scene:
      return "scene";
    case RoadmapStage::Spheres:
      return "spheres";
    case RoadmapStage::Portals:
      return "portals";
    case RoadmapStage::Graph:
      return "graph";
    case RoadmapStage::Visibility:
      return "visibility";
  }
  return "";
}

std::optional<RoadmapStage> roadmapStageFromName(std::string_view name) {
  for (RoadmapStage s : kRoadmapStages)
    if (name == stageName(s)) return s;
  return std::nullopt;
}

std::vector<std::string> roadmapLayerNames() {
  using namespace roadmap_layer;
  return {kMesh,  kDomain, kSpheres,   kFreeBalls, kPortals, kNodes,
          kEdges, kBlocks, kHighlight, kColorBar,  kLegend,  kText};
}

int RoadmapView::Impl::lastStep() const {
  if (!map) return 0;
  switch (stage) {
    case RoadmapStage::Scene:
      return 0;
    case RoadmapStage::Spheres:
      return static_cast<int>(map->spheres.size());
    case RoadmapStage::Portals:
      return static_cast<int>(map->portals.size());
    case RoadmapStage::Graph:
      return static_cast<int>(map->edges.size());
    case RoadmapStage::Visibility:
      return std::max(0, static_cast<int>(map->spheres.size()) - 1);
  }
  return 0;
}

double RoadmapView::Impl::glyphScale() const {
  if (domain.empty()) return 0.05;
  const Vec3 s = domain.size();
  return std::max({s.x, s.y, s.z}) * 0.006;
}

// Whether a layer is shown: the stage uses it and the user has not switched it off.
bool RoadmapView::Impl::wants(const std::string& layer) const {
  using namespace roadmap_layer;
  if (hidden.count(layer)) return false;
  const bool has = map != nullptr;
  if (layer == kMesh || layer == kDomain || layer == kText || layer == kLegend)
    return sceneSet || layer == kText;
  if (layer == kSpheres)
    return has && (stage == RoadmapStage::Spheres || stage == RoadmapStage::Visibility);
  if (layer == kFreeBalls)
    return has && (stage == RoadmapStage::Spheres || stage == RoadmapStage::Portals ||
                   stage == RoadmapStage::Graph);
  if (layer == kPortals) return has && stage == RoadmapStage::Portals;
  if (layer == kNodes || layer == kEdges) return has && stage == RoadmapStage::Graph;
  if (layer == kBlocks)
    return has && stage == RoadmapStage::Visibility && !map->spheres.empty() &&
           map->visibility.size() == map->spheres.size() &&
           (map->spheres.size() <= kBlocksShownUpTo || shownByUser.count(layer) > 0);
  if (layer == kColorBar)
    return has && (stage == RoadmapStage::Spheres ||
                   (stage == RoadmapStage::Visibility && map->visibility.size() > 0));
  if (layer == kHighlight) return has && stage != RoadmapStage::Scene;
  return true;
}

void RoadmapView::Impl::applyVisibility() {
  using namespace roadmap_layer;
  meshActor->SetVisibility(wants(kMesh));
  meshBackActor->SetVisibility(wants(kMesh));
  meshEdgeActor->SetVisibility(wants(kMesh));
  domainActor->SetVisibility(wants(kDomain));
  sphereActor->SetVisibility(wants(kSpheres));
  freeActor->SetVisibility(wants(kFreeBalls));
  portalActor->SetVisibility(wants(kPortals));
  nodeActor->SetVisibility(wants(kNodes));
  edgeActor->SetVisibility(wants(kEdges));
  blockActor->SetVisibility(wants(kBlocks));
  overlay.colorBar->SetVisibility(wants(kColorBar));
  overlay.legend->SetVisibility(wants(kLegend) && overlay.legend->GetNumberOfEntries() > 0);
  const bool text = wants(kText);
  overlay.title->SetVisibility(text);
  overlay.stepLabel->SetVisibility(text);
  overlay.counts->SetVisibility(text);
  const bool hl = wants(kHighlight);
  for (const std::string& n :
       {std::string("step"), std::string("step parent a"), std::string("step parent b"),
        std::string("step label"), std::string("selection"), std::string("selection label")})
    if (Layer* l = layers.find(n)) l->visible(n.rfind("selection", 0) == 0 || hl);
}

void RoadmapView::Impl::rankComponents() {
  componentRank.clear();
  componentSize.clear();
  if (!map) return;
  ComponentRanks ranks = vtp::rankComponents(*map);  // the numbering Explain and picks use
  componentRank = std::move(ranks.rank);
  componentSize = std::move(ranks.size);
}

void RoadmapView::Impl::rebuild() {
  step = std::clamp(step, 0, lastStep());
  const auto n = static_cast<std::size_t>(step);
  fillSpheres(stage == RoadmapStage::Visibility ? (map ? map->spheres.size() : 0)
                                                : (stage == RoadmapStage::Spheres ? n : 0),
              stage == RoadmapStage::Visibility);
  fillPortals(stage == RoadmapStage::Portals ? n : 0);
  fillGraph(stage == RoadmapStage::Graph ? n : 0);
  fillBlocks(stage == RoadmapStage::Visibility);
  rebuildHighlight();
  rebuildLegend();
  overlay.title->SetInput(titleLine().c_str());
  overlay.stepLabel->SetInput(stepLine().c_str());
  overlay.counts->SetInput(countsLine().c_str());
  applyVisibility();
}

}  // namespace vtp
