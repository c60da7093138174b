// The cones stage (SPEC 7 `cones`): the shadow frusta the obstacles cast from the focus,
// clipped to the domain, and the tested edges coloured by the visibility their shadows leave.
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../view_text.h"
#include "plan_view_impl.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

namespace {

// Ray exit distance from the box (the ray starts inside), else the farthest corner.
double clipToBox(const Vec3& o, const Vec3& d, const Aabb& box) {
  double tExit = std::numeric_limits<double>::infinity();
  const double oc[3] = {o.x, o.y, o.z}, dc[3] = {d.x, d.y, d.z};
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    if (oc[k] < lo[k] || oc[k] > hi[k]) inside = false;
    if (std::abs(dc[k]) < 1e-12) continue;
    const double t = ((dc[k] > 0 ? hi[k] : lo[k]) - oc[k]) / dc[k];
    tExit = std::min(tExit, t);
  }
  if (inside && std::isfinite(tExit)) return tExit;
  return distance(box.lo, box.hi);
}

}  // namespace

void PlanView::Impl::drawCones() {
  const auto& frusta = plan->result.frusta;
  const int n = step == 0 ? static_cast<int>(frusta.size())
                          : std::clamp(step, 0, static_cast<int>(frusta.size()));
  for (int k = 0; k < n; ++k) {
    const ShadowFrustum& s = frusta[static_cast<std::size_t>(k)];
    const double len = clipToBox(s.cone.vertex, s.cone.axis, map()->domain);
    layers.addFrustum("frustum " + std::to_string(k), s, len)
        .color(palette::kFrustum)
        .opacity(k + 1 == step ? 0.5 : 0.35);
  }
  if (n > 0) entries.push_back({"shadow frusta", palette::kFrustum});
  // Edges tested (free ones) coloured by penalty.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> pen;
  for (const auto& t : plan->search.edgeTests) {
    if (t.blocked || t.penalty > 0.999) continue;  // only the edges the cones touch
    const Vec3 a = searchNodePoint(*map(), *plan, t.from), b = searchNodePoint(*map(), *plan, t.to);
    const vtkIdType i0 = pts->InsertNextPoint(a.x, a.y, a.z);
    const vtkIdType i1 = pts->InsertNextPoint(b.x, b.y, b.z);
    const vtkIdType ids[2] = {i0, i1};
    lines->InsertNextCell(2, ids);
    pen->InsertNextValue(t.penalty);
  }
  if (lines->GetNumberOfCells() > 0) {
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(lines);
    poly->GetCellData()->SetScalars(pen);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetLookupTable(penaltyTable);
    mapper->SetScalarRange(0.0, 1.0);
    mapper->SetScalarModeToUseCellData();
    mapper->ScalarVisibilityOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(3.0);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    layers.addProps("edges by penalty", {vtkSmartPointer<vtkProp>(actor.Get())});
  }
  // White, as the start and goal it joins: not yellow, the colour bar's 1 (an edge no frustum
  // reaches), beside the path; not dark, which a scene without a floor (a real building
  // seen from above) hid against the background.
  drawPolyline("coarse path", pathPoints(plan->result.coarse), kPath, 1.8);
  entries.push_back({"coarse path", kPath});
  entries.push_back({"edges in shadow (by visibility kept)", viridis(0.3), &viridis});
  overlay.colorBar->SetVisibility(true);
  stepLine = step == 0 ? (frusta.size() == 1 ? std::string("the only frustum")
                                             : "all " + std::to_string(frusta.size()) + " frusta")
                       : "frustum " + std::to_string(n) + " of " + std::to_string(frusta.size());
}

}  // namespace vtp
