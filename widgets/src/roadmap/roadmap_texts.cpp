// RoadmapView's words: the legend of the stage shown, the title, the step line and the counts.

#include <vtkNew.h>
#include <vtkPlaneSource.h>

#include <algorithm>

#include "../view_text.h"
#include "roadmap_view_impl.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

void RoadmapView::Impl::rebuildLegend() {
  std::vector<ViewOverlay::Entry> entries;
  if (sceneSet) {
    entries.push_back(
        {cutAtTop ? "scene geometry (cut at the domain's top)" : "scene geometry", palette::kMesh});
    entries.push_back({"sampling domain", palette::kDomain});
  }
  if (map) {
    if (wants(roadmap_layer::kFreeBalls))
      entries.push_back({"free balls (+ camera radius " +
                             fixed(map->cameraRadius, lengthDecimals(2, lengthUnit)) + " " +
                             lengthUnitName(lengthUnit) + ")",
                         rgb(0x8C8C99)});
    switch (stage) {
      case RoadmapStage::Scene:
        break;
      case RoadmapStage::Spheres:
        entries.push_back({"usable balls (by radius)", plasma(0.6), &plasma});
        if (step > 0) entries.push_back({"sphere inserted at this step", palette::kHighlight});
        break;
      case RoadmapStage::Portals:
        entries.push_back({"portals", palette::kPortal});
        if (step > 0) entries.push_back({"this step's portal, parents", palette::kHighlight});
        break;
      case RoadmapStage::Graph: {
        const std::size_t shownComponents =
            std::min<std::size_t>(componentSize.size(), kNamedComponents);
        for (std::size_t r = 0; r < shownComponents; ++r)
          entries.push_back({"component " + std::to_string(r + 1) + " (" +
                                 counted(componentSize[r], "node", "nodes") + ")",
                             componentColor(r)});
        if (componentSize.size() > shownComponents)
          entries.push_back(
              {counted(componentSize.size() - shownComponents, "more component", "more components"),
               componentColor(shownComponents)});
        if (step > 0) entries.push_back({"this step's edge, parent", palette::kHighlight});
        break;
      }
      case RoadmapStage::Visibility:
        entries.push_back({"source sphere", palette::kFocus});
        if (wants(roadmap_layer::kBlocks) && blocks.cluster) {
          entries.push_back({"its cluster (16 spheres)", palette::kFocus});
          // Only the kinds this row has: a legend names what is drawn.
          if (blocks.counts.hidden > 0)
            entries.push_back({"block all hidden (one value: 0)", palette::kHit});
          if (blocks.counts.visible > 0)
            entries.push_back({"block all visible (one value: 1)", palette::kMiss});
          if (blocks.counts.otherUniform > 0)
            entries.push_back({"block of one other value", palette::kHighlight});
          if (blocks.counts.stored > 0)
            entries.push_back({"mixed block (a value per pair)", palette::kPortal});
        }
        break;
    }
    if (selection.kind != RoadmapPick::Kind::None && stage != RoadmapStage::Visibility)
      entries.push_back({"picked", palette::kFocus});
  }
  overlay.setLegend(entries);
}

std::string RoadmapView::Impl::titleLine() const {
  if (!sceneSet) return "No scene: File > Open scene, or pick one in the Scenes menu";
  return sceneName + ": " + stageName(stage);
}

std::string RoadmapView::Impl::stepLine() const {
  if (!sceneSet) return "";
  if (!map) {
    return stage == RoadmapStage::Scene ? "step 0 of 0: the mesh and the sampling domain"
                                        : "no roadmap: set the parameters and press Build";
  }
  const std::string of = "step " + std::to_string(step) + " of " + std::to_string(lastStep());
  switch (stage) {
    case RoadmapStage::Scene:
      return of + ": the mesh and the sampling domain";
    case RoadmapStage::Spheres:
      if (step == 0) return of + ": no spheres yet";
      return of + ": sphere id " + std::to_string(step - 1) +
             " added (r = " + fixed(map->spheres[step - 1].radius, lengthDecimals(2, lengthUnit)) +
             " " + lengthUnitName(lengthUnit) + "), coverage estimate " +
             fixed(map->insertions.size() >= static_cast<std::size_t>(step)
                       ? static_cast<double>(map->insertions[step - 1].coverageEstimate)
                       : 0.0);
    case RoadmapStage::Portals:
      if (step == 0) return of + ": no portals yet";
      return of + ": portal id " + std::to_string(step - 1) + " added (r = " +
             fixed(map->portals[step - 1].disk.radius, lengthDecimals(2, lengthUnit)) + " " +
             lengthUnitName(lengthUnit) + ")";
    case RoadmapStage::Graph:
      if (step == 0) return of + ": nodes only";
      return of + ": edge id " + std::to_string(step - 1) + " added (length " +
             fixed(map->edges[step - 1].length, lengthDecimals(2, lengthUnit)) + " " +
             lengthUnitName(lengthUnit) + ")";
    case RoadmapStage::Visibility:
      if (map->spheres.empty()) return of + ": no spheres";
      if (map->visibility.size() != map->spheres.size())
        return of + ": no visibility table (built with K = 0)";
      // The steps are the sphere ids (from 0), unlike the building stages' (from 1): said
      // as ids, not as "step 60 of 288" beside "step 50 of 289: sphere id 49".
      return "visibility from sphere id " + std::to_string(step) + " (ids 0 to " +
             std::to_string(lastStep()) + "; K = " + std::to_string(map->visibilityRays) +
             " rays per pair)";
  }
  return of;
}

std::string RoadmapView::Impl::countsLine() const {
  if (!sceneSet) return "";
  std::string s = std::to_string(triangleCount) + " triangles";
  if (map) {
    s += ", " + counted(map->spheres.size(), "sphere", "spheres") + ", " +
         counted(map->portals.size(), "portal", "portals") + "\n" +
         counted(map->edges.size(), "edge", "edges") + ", " +
         counted(map->componentCount, "component", "components") + ", coverage " +
         fixed(map->coverage);
  }
  return s;
}

}  // namespace vtp
