#include "text_extent.h"

#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCoordinate.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>

namespace vtp {

OverlayRect actorRect(vtkActor2D* a, vtkViewport* v) {
  const int* lo = a->GetPositionCoordinate()->GetComputedDisplayValue(v);
  const double x0 = lo[0], y0 = lo[1];  // copied: the next call may reuse the array
  const int* hi = a->GetPosition2Coordinate()->GetComputedDisplayValue(v);
  return {std::min(x0, double(hi[0])), std::min(y0, double(hi[1])), std::max(x0, double(hi[0])),
          std::max(y0, double(hi[1]))};
}

OverlayRect textRect(vtkTextActor* t, vtkViewport* v) {
  double bb[4];  // relative to the actor's position
  t->GetBoundingBox(v, bb);
  const int* at = t->GetPositionCoordinate()->GetComputedDisplayValue(v);
  return {at[0] + bb[0], at[1] + bb[2], at[0] + bb[1], at[1] + bb[3]};
}

std::optional<OverlayRect> insetRect(vtkRenderer* r) {
  const double* vp = r->GetViewport();
  vtkRenderWindow* w = r->GetRenderWindow();
  if (w == nullptr || (vp[2] - vp[0]) * (vp[3] - vp[1]) >= 0.5 || r->VisibleActorCount() == 0)
    return std::nullopt;
  const int* size = w->GetSize();
  return OverlayRect{vp[0] * size[0], vp[1] * size[1], vp[2] * size[0], vp[3] * size[1]};
}

std::optional<LabelExtent> LabelExtent::of(vtkBillboardTextActor3D* l, vtkRenderer* r) {
  vtkRenderWindow* w = r->GetRenderWindow();
  if (w == nullptr || l->GetInput() == nullptr) return std::nullopt;
  const std::string text = l->GetInput();
  const std::size_t first = text.find_first_not_of(' ');
  if (first == std::string::npos) return std::nullopt;
  // The anchor as vtkBillboardTextActor3D places it (its AnchorDC is not updated for a
  // label outside the view): the position in display pixels, rounded down.
  const double* p = l->GetPosition();
  r->SetWorldPoint(p[0], p[1], p[2], 1.0);
  r->WorldToDisplay();
  double anchor[3];
  r->GetDisplayPoint(anchor);
  if (!(anchor[2] >= 0.0 && anchor[2] <= 1.0)) return std::nullopt;  // not between the planes
  LabelExtent e;
  int letters[4] = {0, 0, 0, 0};
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  if (!tr->GetBoundingBox(l->GetTextProperty(), text, e.full_, w->GetDPI()) ||
      !tr->GetBoundingBox(l->GetTextProperty(), text.substr(first), letters, w->GetDPI()))
    return std::nullopt;
  e.anchor_[0] = std::floor(anchor[0]);
  e.anchor_[1] = std::floor(anchor[1]);
  e.offset_[0] = l->GetDisplayOffset()[0];
  e.offset_[1] = l->GetDisplayOffset()[1];
  e.width_ = letters[1] - letters[0];
  return e;
}

}  // namespace vtp
