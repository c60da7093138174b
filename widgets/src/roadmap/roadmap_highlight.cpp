// The current step's highlight (the newest sphere, portal or edge, the visibility source)
// and the picked element.

#include <vtkActor.h>
#include <vtkProperty.h>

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

// The current step's record in yellow, and the user's selection in white.
void RoadmapView::Impl::rebuildHighlight() {
  layers.clear();
  layers.setGlyphScale(glyphScale());
  if (map) {
    const int s = step;
    switch (stage) {
      case RoadmapStage::Scene:
        break;
      case RoadmapStage::Spheres:
        if (s >= 1 && s <= static_cast<int>(map->spheres.size())) {
          const Ball& b = map->spheres[s - 1];
          layers.addBall("step", b, 24).color(palette::kHighlight).wireframe(true);
          layers.raise("step");  // not lost among the solid balls of plasma's yellow
          layers.addLabel("step label", b.center + Vec3{0, b.radius, 0},
                          "sphere " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Portals:
        if (s >= 1 && s <= static_cast<int>(map->portals.size())) {
          const Portal& p = map->portals[s - 1];
          layers.addCircle("step", p.disk).color(palette::kHighlight);
          layers.raise("step");  // a small portal inside its parents' wireframes
          layers.addBall("step parent a", map->spheres[p.sphereA], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          layers.addBall("step parent b", map->spheres[p.sphereB], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          const Ball& a = map->spheres[p.sphereA];
          const Ball& b = map->spheres[p.sphereB];
          const double top = std::max(a.center.y + a.radius, b.center.y + b.radius);
          layers.addLabel("step label", {p.disk.center.x, top, p.disk.center.z},
                          "portal " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Graph:
        if (s >= 1 && s <= static_cast<int>(map->edges.size())) {
          const GraphEdge& e = map->edges[s - 1];
          const Vec3 ends[2] = {map->portals[e.portalA].disk.center,
                                map->portals[e.portalB].disk.center};
          // An edge among thousands, inside its parent's wireframe: drawn on top and wide, so
          // that it stands out of the component's edges (a review could not find it in the
          // last graph steps).
          layers.addSegments("step", ends, 5.0).color(palette::kHighlight);
          layers.raise("step");
          layers.addBall("step parent a", map->spheres[e.sphere], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          const Ball& parent = map->spheres[e.sphere];
          layers.addLabel("step label", parent.center + Vec3{0, parent.radius, 0},
                          "edge " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Visibility:
        if (s >= 0 && s < static_cast<int>(map->spheres.size())) {
          const Ball& b = map->spheres[s];
          layers.addBall("step", b, 24).color(palette::kFocus).wireframe(true);
          layers.addLabel("step label", b.center + Vec3{0, b.radius, 0},
                          "sphere " + std::to_string(s), palette::kFocus);
        }
        break;
    }

    // The picked element, in white, drawn on top and named like the step's own (a thin
    // ring alone was lost among thousands of portals: a new user's trial).
    const RoadmapPick& p = selection;
    if (p.kind == RoadmapPick::Kind::Sphere && p.index < map->spheres.size()) {
      const Ball& b = map->spheres[p.index];
      layers.addBall("selection", b, 24).color(palette::kFocus).wireframe(true);
      layers.addLabel("selection label", b.center + Vec3{0, b.radius, 0},
                      "picked sphere " + std::to_string(p.index), palette::kFocus);
    } else if (p.kind == RoadmapPick::Kind::Portal && p.index < map->portals.size()) {
      const Portal& portal = map->portals[p.index];
      const Disk& d = portal.disk;
      Layer& disk = layers.addDisk("selection", d).color(palette::kFocus).opacity(0.85);
      // Unlit: seen edge-on to the light a lit white face read grey, like the scene's walls.
      for (const auto& prop : disk.props())
        if (auto* actor = vtkActor::SafeDownCast(prop)) actor->GetProperty()->LightingOff();
      layers.raise("selection");
      // Above its parents, as the step's portal is labelled (clear of the disk itself).
      const Ball& a = map->spheres[portal.sphereA];
      const Ball& b = map->spheres[portal.sphereB];
      const double top = std::max(a.center.y + a.radius, b.center.y + b.radius);
      layers.addLabel("selection label", {d.center.x, top, d.center.z},
                      "picked portal " + std::to_string(p.index), palette::kFocus);
    } else if (p.kind == RoadmapPick::Kind::Edge && p.index < map->edges.size()) {
      const GraphEdge& e = map->edges[p.index];
      const Vec3 ends[2] = {map->portals[e.portalA].disk.center,
                            map->portals[e.portalB].disk.center};
      layers.addSegments("selection", ends, 5.0).color(palette::kFocus);
      layers.raise("selection");
      layers.addLabel("selection label", (ends[0] + ends[1]) * 0.5,
                      "picked edge " + std::to_string(p.index), palette::kFocus);
    }
  }
}

}  // namespace vtp
