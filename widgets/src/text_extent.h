#pragma once
// Where VTK draws a view's texts and insets, in display pixels (x right, y up from the
// window's bottom-left): a 2D actor's rectangle, a text actor's box, a billboard label's
// letters. One computation for the label placement (label_placement.h), which keeps labels
// clear of the others, and for the screenshot sidecar's boxes (offscreen.cpp), which the
// layout test reads: the test checks the boxes the placement used. Private to vtp_widgets.

#include <optional>
#include <string>

#include "view_overlay.h"

class vtkActor2D;
class vtkBillboardTextActor3D;
class vtkRenderer;
class vtkTextActor;
class vtkViewport;

namespace vtp {

// The rectangle between a 2D actor's position and position 2 (a legend, a colour bar, a
// caption).
OverlayRect actorRect(vtkActor2D* a, vtkViewport* v);
// A text actor's box where it is drawn.
OverlayRect textRect(vtkTextActor* t, vtkViewport* v);
// A renderer's viewport when it is an inset: smaller than half the window, and drawing
// something (the camera's view, the axes).
std::optional<OverlayRect> insetRect(vtkRenderer* r);

// A billboard label's anchor and text extent, measured once; its letters' box for any
// display offset, without the leading spaces that keep it off its marker ("  focus").
class LabelExtent {
 public:
  // None when the label draws nothing: no letters, or its anchor outside the view's depth
  // range (r renders it).
  static std::optional<LabelExtent> of(vtkBillboardTextActor3D* l, vtkRenderer* r);
  // At the display offset the label has now.
  OverlayRect letters() const { return lettersAt(offset_[0], offset_[1]); }
  OverlayRect lettersAt(double ox, double oy) const {
    const double x = anchor_[0] + ox, y = anchor_[1] + oy;
    return {x + full_[1] - width_, y + full_[2], x + full_[1], y + full_[3]};
  }
  // The text's extent from its anchor (with the spaces): xmin, xmax, ymin, ymax.
  const int* full() const { return full_; }
  double lettersWidth() const { return width_; }

 private:
  double anchor_[2] = {0.0, 0.0};  // as vtkBillboardTextActor3D places it: rounded down
  int offset_[2] = {0, 0};
  int full_[4] = {0, 0, 0, 0};
  double width_ = 0.0;
};

}  // namespace vtp
