#include "label_placement.h"

#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "view_overlay.h"
#include "view_text.h"

namespace vtp {
namespace {

constexpr int kDesignedFont = 15;          // Layers::addLabel's, at text scale 1
constexpr double kGap = 8.0, kLift = 6.0;  // the designed offset from the anchor
constexpr double kCentredLift = 10.0;      // above or below the anchor, centred

OverlayRect rectOf(vtkActor2D* a, vtkViewport* v) {
  const int* lo = a->GetPositionCoordinate()->GetComputedDisplayValue(v);
  const double x0 = lo[0], y0 = lo[1];
  const int* hi = a->GetPosition2Coordinate()->GetComputedDisplayValue(v);
  return {std::min(x0, double(hi[0])), std::min(y0, double(hi[1])), std::max(x0, double(hi[0])),
          std::max(y0, double(hi[1]))};
}

// What labels keep clear of, in display pixels: every visible text, legend and colour bar
// of the window's renderers, and the inset views (smaller than half the window) that draw
// something.
std::vector<OverlayRect> overlaysOf(vtkRenderWindow* window) {
  std::vector<OverlayRect> out;
  const int* size = window->GetSize();
  vtkRendererCollection* renderers = window->GetRenderers();
  vtkCollectionSimpleIterator it;
  renderers->InitTraversal(it);
  while (vtkRenderer* ren = renderers->GetNextRenderer(it)) {
    const double* vp = ren->GetViewport();
    if ((vp[2] - vp[0]) * (vp[3] - vp[1]) < 0.5 && ren->VisibleActorCount() > 0)
      out.push_back({vp[0] * size[0], vp[1] * size[1], vp[2] * size[0], vp[3] * size[1]});
    vtkPropCollection* props = ren->GetViewProps();
    vtkCollectionSimpleIterator pit;
    props->InitTraversal(pit);
    while (vtkProp* prop = props->GetNextProp(pit)) {
      if (!prop->GetVisibility()) continue;
      if (auto* t = vtkTextActor::SafeDownCast(prop)) {
        if (t->GetInput() == nullptr || *t->GetInput() == '\0') continue;
        double bb[4];  // relative to the actor's position
        t->GetBoundingBox(ren, bb);
        const int* at = t->GetPositionCoordinate()->GetComputedDisplayValue(ren);
        out.push_back({at[0] + bb[0], at[1] + bb[2], at[0] + bb[1], at[1] + bb[3]});
      } else if (auto* l = vtkLegendBoxActor::SafeDownCast(prop)) {
        if (l->GetNumberOfEntries() > 0) out.push_back(rectOf(l, ren));
      } else if (auto* b = vtkScalarBarActor::SafeDownCast(prop)) {
        out.push_back(rectOf(b, ren));
      }
    }
  }
  return out;
}

// How much of box a place covers that it should not: its area outside the view, and what
// it shares with each rectangle to keep clear of.
double cost(const OverlayRect& box, const OverlayRect& view, const std::vector<OverlayRect>& keep) {
  const double area = (box.x1 - box.x0) * (box.y1 - box.y0);
  double c = area - box.overlap(view);
  for (const OverlayRect& k : keep)
    c += box.overlap(k);
  return c;
}

void onStart(vtkObject* caller, unsigned long, void*, void*) {
  placeLabels(static_cast<vtkRenderer*>(caller));
}

}  // namespace

void installLabelPlacer(vtkRenderer* labels) {
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(&onStart);
  labels->AddObserver(vtkCommand::StartEvent, command);
}

void placeLabels(vtkRenderer* labels) {
  vtkRenderWindow* window = labels->GetRenderWindow();
  if (window == nullptr) return;
  const double k = view_text::textScale(labels);
  const int dpi = window->GetDPI();
  std::vector<OverlayRect> keep = overlaysOf(window);
  const int* origin = labels->GetOrigin();
  const int* size = labels->GetSize();
  const OverlayRect view{double(origin[0]), double(origin[1]), double(origin[0] + size[0]),
                         double(origin[1] + size[1])};
  vtkTextRenderer* tr = vtkTextRenderer::GetInstance();
  vtkPropCollection* props = labels->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    auto* l = vtkBillboardTextActor3D::SafeDownCast(prop);
    if (l == nullptr || !l->GetVisibility() || l->GetInput() == nullptr) continue;
    const std::string text = l->GetInput();
    const std::size_t first = text.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    view_text::fitFont(l->GetTextProperty(), kDesignedFont, k);
    const double* p = l->GetPosition();
    labels->SetWorldPoint(p[0], p[1], p[2], 1.0);
    labels->WorldToDisplay();
    double anchor[3];
    labels->GetDisplayPoint(anchor);
    if (!(anchor[2] >= 0.0 && anchor[2] <= 1.0)) continue;  // not drawn
    anchor[0] = std::floor(anchor[0]);
    anchor[1] = std::floor(anchor[1]);
    int full[4] = {0, 0, 0, 0}, letters[4] = {0, 0, 0, 0};
    if (!tr->GetBoundingBox(l->GetTextProperty(), text, full, dpi) ||
        !tr->GetBoundingBox(l->GetTextProperty(), text.substr(first), letters, dpi))
      continue;
    const double lw = letters[1] - letters[0];
    // The letters' box for a display offset (ox, oy): the text's extent, less its spaces.
    auto lettersAt = [&](double ox, double oy) {
      const double x = anchor[0] + ox, y = anchor[1] + oy;
      return OverlayRect{x + full[1] - lw, y + full[2], x + full[1], y + full[3]};
    };
    const double gap = std::round(kGap * k), lift = std::round(kLift * k),
                 centred = std::round(kCentredLift * k);
    const double left = -gap - full[1], below = -lift - full[3], h = full[3] - full[2];
    const double middle = std::round(lw / 2.0 - full[1]),
                 level = -std::round((full[2] + full[3]) / 2.0);
    // Nearest first; then a line further out, for an anchor at an overlay's edge.
    const std::array<std::array<double, 2>, 12> places = {{{gap, lift},
                                                           {left, lift},
                                                           {gap, below},
                                                           {left, below},
                                                           {middle, centred},
                                                           {middle, -centred - full[3]},
                                                           {gap, level},
                                                           {left, level},
                                                           {gap, below - h},
                                                           {left, below - h},
                                                           {middle, centred + h},
                                                           {middle, -centred - full[3] - h}}};
    std::size_t best = 0;
    double bestCost = -1.0;
    for (std::size_t i = 0; i < places.size(); ++i) {
      const double c = cost(lettersAt(places[i][0], places[i][1]), view, keep);
      if (bestCost < 0.0 || c < bestCost) best = i, bestCost = c;
      if (c == 0.0) break;
    }
    const int ox = static_cast<int>(places[best][0]), oy = static_cast<int>(places[best][1]);
    const int* was = l->GetDisplayOffset();
    if (was[0] != ox || was[1] != oy) l->SetDisplayOffset(ox, oy);
    keep.push_back(lettersAt(ox, oy));
  }
}

}  // namespace vtp
