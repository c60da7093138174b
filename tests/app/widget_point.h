#pragma once
// The GUI tests' way from a world point to the pixel a real mouse event must hit on the
// render widget (the drag and click tests of plan_gui_test, predicate_lab_test and
// roadmap_gui_test).

#include <QPoint>
#include <QWidget>

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "vtp/geometry/vec3.h"

namespace vtp::testing_support {

// Where the renderer last drew world point p, in the widget's coordinates (Qt's y runs
// down, VTK's up). Flipped with the size VTK rendered at (under load Qt's may already be
// newer), divided by the device pixel ratio. Needs a rendered frame (its camera).
inline QPoint widgetPointOf(vtkRenderer* ren, const QWidget* w, const Vec3& p) {
  ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  const double scale = w->devicePixelRatioF();
  const int renderedHeight = ren->GetRenderWindow()->GetSize()[1];
  return {static_cast<int>(std::lround(d[0] / scale)),
          static_cast<int>(std::lround((renderedHeight - 1 - d[1]) / scale))};
}

}  // namespace vtp::testing_support
