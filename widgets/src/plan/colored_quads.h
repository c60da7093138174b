#pragma once
// ColoredQuads: the 2D overlays' rectangles (the timeline strip, the occlusion-map panel and
// its legend), one colour each. Private to vtp_widgets.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "vtp/widgets/color.h"

namespace vtp {

// Axis-aligned rectangles, each in its own colour, for a 2D overlay (pixel coordinates).
class ColoredQuads {
 public:
  ColoredQuads() { colors_->SetNumberOfComponents(3); }
  // The rectangle with corners (ax, ay) and (bx, by).
  void addCorners(double ax, double ay, double bx, double by, const Color& c) {
    const vtkIdType ids[4] = {
        points_->InsertNextPoint(ax, ay, 0.0), points_->InsertNextPoint(bx, ay, 0.0),
        points_->InsertNextPoint(bx, by, 0.0), points_->InsertNextPoint(ax, by, 0.0)};
    cells_->InsertNextCell(4, ids);
    colors_->InsertNextTuple3(c.r * 255, c.g * 255, c.b * 255);
  }
  // The rectangle at (x, y) of size w x h.
  void add(double x, double y, double w, double h, const Color& c) {
    addCorners(x, y, x + w, y + h, c);
  }
  // Sets out's points, polygons and cell colours to these rectangles.
  void fill(vtkPolyData* out) const {
    out->SetPoints(points_);
    out->SetPolys(cells_);
    out->GetCellData()->SetScalars(colors_);
  }
  vtkSmartPointer<vtkPolyData> polyData() const {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    fill(out);
    return out;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkUnsignedCharArray> colors_;
};

}  // namespace vtp
