// The portal graph: the first N edges, coloured by connected component (ranked by size).

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "../view_text.h"
#include "roadmap_view_impl.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

void RoadmapView::Impl::fillGraph(std::size_t edgeCount) {
  auto colorOf = [&](std::uint32_t portal, unsigned char out[3]) {
    const std::uint32_t c = portal < map->component.size() ? map->component[portal] : 0;
    const Color col = componentColor(c < componentRank.size() ? componentRank[c] : 0);
    out[0] = static_cast<unsigned char>(std::lround(col.r * 255));
    out[1] = static_cast<unsigned char>(std::lround(col.g * 255));
    out[2] = static_cast<unsigned char>(std::lround(col.b * 255));
  };
  vtkNew<vtkPoints> pts;
  vtkNew<vtkUnsignedCharArray> nodeRgb;
  nodeRgb->SetName("rgb");
  nodeRgb->SetNumberOfComponents(3);
  const std::size_t portals = map ? map->portals.size() : 0;
  for (std::size_t i = 0; i < portals; ++i) {
    const Vec3& c = map->portals[i].disk.center;
    pts->InsertNextPoint(c.x, c.y, c.z);
    unsigned char rgbv[3];
    colorOf(static_cast<std::uint32_t>(i), rgbv);
    nodeRgb->InsertNextTypedTuple(rgbv);
  }
  nodeData->Initialize();
  nodeData->SetPoints(pts);
  nodeData->GetPointData()->AddArray(nodeRgb);
  nodeData->Modified();
  nodeSource->SetRadius(glyphScale() * 0.9);

  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> edgeRgb;
  edgeRgb->SetName("rgb");
  edgeRgb->SetNumberOfComponents(3);
  edgeCount = map ? std::min(edgeCount, map->edges.size()) : 0;
  for (std::size_t i = 0; i < edgeCount; ++i) {
    const GraphEdge& e = map->edges[i];
    const vtkIdType ids[2] = {e.portalA, e.portalB};
    lines->InsertNextCell(2, ids);
    unsigned char rgbv[3];
    colorOf(e.portalA, rgbv);
    edgeRgb->InsertNextTypedTuple(rgbv);
  }
  edgeData->Initialize();
  edgeData->SetPoints(pts);
  edgeData->SetLines(lines);
  edgeData->GetCellData()->AddArray(edgeRgb);
  edgeData->Modified();
}

}  // namespace vtp
