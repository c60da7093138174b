#include "label_placement.h"

#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "text_extent.h"
#include "view_overlay.h"
#include "view_text.h"

namespace vtp {
namespace {

constexpr int kDesignedFont = 15;          // Layers::addLabel's, at text scale 1
constexpr double kGap = 8.0, kLift = 6.0;  // the designed offset from the anchor
constexpr double kCentredLift = 10.0;      // above or below the anchor, centred

// What labels keep clear of, in display pixels: every visible text, legend and colour bar
// of the window's renderers, and the insets.
std::vector<OverlayRect> overlaysOf(vtkRenderWindow* window) {
  std::vector<OverlayRect> out;
  vtkRendererCollection* renderers = window->GetRenderers();
  vtkCollectionSimpleIterator it;
  renderers->InitTraversal(it);
  while (vtkRenderer* ren = renderers->GetNextRenderer(it)) {
    if (const auto inset = insetRect(ren)) out.push_back(*inset);
    vtkPropCollection* props = ren->GetViewProps();
    vtkCollectionSimpleIterator pit;
    props->InitTraversal(pit);
    while (vtkProp* prop = props->GetNextProp(pit)) {
      if (!prop->GetVisibility()) continue;
      if (auto* t = vtkTextActor::SafeDownCast(prop)) {
        if (t->GetInput() != nullptr && *t->GetInput() != '\0') out.push_back(textRect(t, ren));
      } else if (auto* l = vtkLegendBoxActor::SafeDownCast(prop)) {
        if (l->GetNumberOfEntries() > 0) out.push_back(actorRect(l, ren));
      } else if (auto* b = vtkScalarBarActor::SafeDownCast(prop)) {
        out.push_back(actorRect(b, ren));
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
  std::vector<OverlayRect> keep = overlaysOf(window);
  const int* origin = labels->GetOrigin();
  const int* size = labels->GetSize();
  const OverlayRect view{double(origin[0]), double(origin[1]), double(origin[0] + size[0]),
                         double(origin[1] + size[1])};
  vtkPropCollection* props = labels->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it)) {
    auto* l = vtkBillboardTextActor3D::SafeDownCast(prop);
    if (l == nullptr || !l->GetVisibility()) continue;
    view_text::fitFont(l->GetTextProperty(), kDesignedFont, k);
    const std::optional<LabelExtent> extent = LabelExtent::of(l, labels);
    if (!extent) continue;  // not drawn
    const int* full = extent->full();
    const double lw = extent->lettersWidth();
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
      const double c = cost(extent->lettersAt(places[i][0], places[i][1]), view, keep);
      if (bestCost < 0.0 || c < bestCost) best = i, bestCost = c;
      if (c == 0.0) break;
    }
    const int ox = static_cast<int>(places[best][0]), oy = static_cast<int>(places[best][1]);
    const int* was = l->GetDisplayOffset();
    if (was[0] != ox || was[1] != oy) l->SetDisplayOffset(ox, oy);
    keep.push_back(extent->lettersAt(ox, oy));
  }
}

}  // namespace vtp
