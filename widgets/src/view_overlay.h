#pragma once
// The overlay every view draws over its scene (RoadmapView, PlanView, PredicateView): the
// text block at the top left (title, step line, counts), a caption at the bottom left, and
// the legend with the colour bar below it at the right. One style, sized with the view
// (view_text::textScale), laid out in display pixels before each render. The legend and the
// colour bar keep out of the scene: of four places (the top right, the bottom right, below
// the text block, the bottom left) they stay at the first unless another covers less than
// half as much of the scene's projected outline (then the one that covers least). The
// default cameras leave the first place free (RoadmapView::fitDomainIntoFreeArea); views
// from the scenario, presets, bookmarks and orbiting can move the legend.
// Private to vtp_widgets.

#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/scene/aabb.h"
#include "vtp/widgets/color.h"

namespace vtp {

// A rectangle in display pixels (origin bottom left); empty when x1 <= x0 or y1 <= y0.
struct OverlayRect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool empty() const { return !(x1 > x0) || !(y1 > y0); }
  // The area the two share (0 when either is empty).
  double overlap(const OverlayRect& o) const;
  bool meets(const OverlayRect& o) const { return overlap(o) > 0.0; }
};

// A convex polygon in display pixels, counter-clockwise.
using OverlayPolygon = std::vector<std::array<double, 2>>;
// The convex hull of the points' projection through r's active camera: the outline of what
// they span on screen; the whole viewport when a point lies behind the camera (a camera
// inside the scene), empty for no points.
OverlayPolygon projectedHull(vtkRenderer* r, const std::vector<Vec3>& points);
// The area rect and the convex polygon share.
double overlapArea(const OverlayRect& rect, const OverlayPolygon& polygon);
// The corners of b; the outline of a ball as seen by r's camera (centre +- radius along the
// view's right and up).
std::vector<Vec3> corners(const Aabb& b);
std::vector<Vec3> outline(vtkRenderer* r, const Ball& b);

class ViewOverlay {
 public:
  struct Entry {
    std::string text;
    Color color;
    // A colour-mapped layer: its swatch is a strip of the map (0 to 1, left to right) and
    // its text the map's colour at 0.6; nullptr: one colour.
    Color (*ramp)(double) = nullptr;
  };

  vtkNew<vtkTextActor> title;
  vtkNew<vtkTextActor> stepLabel;
  vtkNew<vtkTextActor> counts;
  vtkNew<vtkTextActor> caption;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkScalarBarActor> colorBar;

  // Styles the actors and adds them to r. Visibility stays the caller's: layout() places
  // what is visible.
  void attach(vtkRenderer* r);
  // The legend's entries (a square swatch each, in the colour drawn, outlined where that is
  // too dark for the plate; a strip for a colour map); its width follows the longest text.
  void setLegend(const std::vector<Entry>& entries);

  struct Frame {
    // The scene the legend and the colour bar keep out of (world points: corners(),
    // outline()); none: they stay at the top right.
    std::vector<Vec3> scene;
    // Display rectangles they must not cover at all (an inset view, a timeline).
    std::vector<OverlayRect> keepClear;
    // Points they should leave in sight with their labels (the plan view's: the query's
    // start, goal, focus and obstacles' centres at time 0): a place that covers fewer of them
    // wins over any area of the scene (the colour bar sat on rooms' goal in the view its
    // scenario gave).
    std::vector<Vec3> marks;
    double captionLift = 0.0;     // pixels below the caption: an inset under it
    double barWidth = 110.0;      // designed width of the colour bar (times the text scale)
    double barMaxHeight = 300.0;  // designed
    double bottomLimit = 0.18;    // share of the height kept free at the right: the axes
  };
  // Sizes the fonts for r's viewport and places everything visible.
  void layout(vtkRenderer* r, const Frame& frame);

  // Where the last layout() put them (empty when hidden).
  const OverlayRect& textRect() const { return text_; }
  const OverlayRect& captionRect() const { return captionRect_; }
  const OverlayRect& legendRect() const { return legendRect_; }
  const OverlayRect& colorBarRect() const { return barRect_; }

 private:
  std::size_t legendChars_ = 8;
  // The top-left lines as the view set them, and as layout() wrapped them to fit (a line
  // set again, different from what layout() left, is new).
  std::array<std::string, 3> unwrapped_, wrapped_;
  std::array<std::pair<int, double>, 3> wrappedFor_{};  // the font and room of wrapped_
  OverlayRect text_, captionRect_, legendRect_, barRect_;
};

}  // namespace vtp
