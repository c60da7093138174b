// The roadmap's portals: the first N circles where two usable balls meet.

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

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

void RoadmapView::Impl::fillPortals(std::size_t count) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  count = map ? std::min(count, map->portals.size()) : 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Disk& d = map->portals[i].disk;
    pts->InsertNextPoint(d.center.x, d.center.y, d.center.z);
    radius->InsertNextValue(d.radius);
    normal->InsertNextTuple3(d.normal.x, d.normal.y, d.normal.z);
  }
  portalData->Initialize();
  portalData->SetPoints(pts);
  portalData->GetPointData()->AddArray(radius);
  portalData->GetPointData()->AddArray(normal);
  portalData->Modified();
}

}  // namespace vtp
