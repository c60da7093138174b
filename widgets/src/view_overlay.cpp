#include "view_overlay.h"

#include "vtp/widgets/convex_hull.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "view_text.h"

namespace vtp {

using view_text::styleText;

double OverlayRect::overlap(const OverlayRect& o) const {
  if (empty() || o.empty()) return 0.0;
  const double w = std::min(x1, o.x1) - std::max(x0, o.x0);
  const double h = std::min(y1, o.y1) - std::max(y0, o.y0);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

std::vector<Vec3> corners(const Aabb& b) {
  if (b.empty()) return {};
  std::vector<Vec3> c;
  for (int i = 0; i < 8; ++i)
    c.push_back({i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z});
  return c;
}

std::vector<Vec3> outline(vtkRenderer* r, const Ball& b) {
  vtkCamera* cam = r->GetActiveCamera();
  double up[3], dop[3];
  cam->GetViewUp(up);
  cam->GetDirectionOfProjection(dop);
  const Vec3 u = normalized(Vec3{up[0], up[1], up[2]});
  const Vec3 right = normalized(cross(Vec3{dop[0], dop[1], dop[2]}, u));
  std::vector<Vec3> pts;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      pts.push_back(b.center + right * (sx * b.radius) + u * (sy * b.radius));
  return pts;
}

OverlayPolygon projectedHull(vtkRenderer* r, const std::vector<Vec3>& points) {
  const int* size = r->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  if (points.empty()) return {};
  const OverlayPolygon whole = {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}};
  vtkMatrix4x4* m = r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(w / h, -1, 1);
  OverlayPolygon pts;
  for (const Vec3& v : points) {
    const double p[4] = {v.x, v.y, v.z, 1.0};
    double q[4];
    m->MultiplyPoint(p, q);
    if (!(q[3] > 1e-12)) return whole;  // behind the camera: the scene surrounds the view
    pts.push_back({(q[0] / q[3] + 1.0) * 0.5 * w, (q[1] / q[3] + 1.0) * 0.5 * h});
  }
  OverlayPolygon hull;
  for (const std::size_t i : convexHull2d(pts))
    hull.push_back(pts[i]);
  return hull;
}

double overlapArea(const OverlayRect& rect, const OverlayPolygon& polygon) {
  if (rect.empty() || polygon.size() < 3) return 0.0;
  // Sutherland-Hodgman: the polygon clipped by the rectangle's four sides, then its area.
  OverlayPolygon poly = polygon;
  auto clip = [&poly](int axis, double bound, bool keepBelow) {
    OverlayPolygon out;
    auto inside = [&](const std::array<double, 2>& p) {
      return keepBelow ? p[axis] <= bound : p[axis] >= bound;
    };
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& a = poly[i];
      const auto& b = poly[(i + 1) % poly.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) {
        const double t = (bound - a[axis]) / (b[axis] - a[axis]);
        out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
      }
    }
    poly = std::move(out);
  };
  clip(0, rect.x0, false);
  clip(0, rect.x1, true);
  clip(1, rect.y0, false);
  clip(1, rect.y1, true);
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * std::abs(area);
}

void ViewOverlay::attach(vtkRenderer* r) {
  for (vtkTextActor* t : {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()}) {
    t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    t->GetTextProperty()->SetVerticalJustificationToTop();
    t->PickableOff();
    r->AddViewProp(t);
  }
  caption->GetTextProperty()->SetVerticalJustificationToBottom();
  styleText(title->GetTextProperty(), 17, palette::kText, true);
  styleText(stepLabel->GetTextProperty(), 15, palette::kHighlight, false);
  styleText(counts->GetTextProperty(), 14, palette::kText, false);
  styleText(caption->GetTextProperty(), 14, palette::kText, false);
  // The title lines and the caption on the legend's plate: a wall or the domain box behind
  // them no longer runs through the words.
  for (vtkTextActor* t : {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()}) {
    t->GetTextProperty()->SetBackgroundColor(0.08, 0.09, 0.11);
    t->GetTextProperty()->SetBackgroundOpacity(0.75);
  }

  // Plates nearly opaque: at 0.75 the domain box and the walls behind ran through the
  // legend's and the colour bar's words (a new user's trial).
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.08, 0.09, 0.11);
  legend->SetBackgroundOpacity(0.9);
  legend->BorderOff();
  legend->LockBorderOff();
  legend->ScalarVisibilityOn();  // swatches with their own colours (swatch() in setLegend)
  legend->SetPadding(4);
  styleText(legend->GetEntryTextProperty(), 14, palette::kText, false);
  legend->GetEntryTextProperty()->SetShadow(false);
  legend->PickableOff();
  r->AddViewProp(legend);

  colorBar->SetOrientationToVertical();
  colorBar->SetNumberOfLabels(5);
  colorBar->SetLabelFormat("%.2f");
  colorBar->UnconstrainedFontSizeOn();
  colorBar->SetBarRatio(0.3);
  colorBar->SetTextPositionToPrecedeScalarBar();
  colorBar->SetVerticalTitleSeparation(8);
  colorBar->SetMaximumWidthInPixels(140);
  styleText(colorBar->GetTitleTextProperty(), 14, palette::kText, true);
  styleText(colorBar->GetLabelTextProperty(), 13, palette::kText, false);
  colorBar->GetTitleTextProperty()->SetShadow(false);
  colorBar->GetLabelTextProperty()->SetShadow(false);
  colorBar->DrawBackgroundOn();
  colorBar->GetBackgroundProperty()->SetColor(0.08, 0.09, 0.11);
  colorBar->GetBackgroundProperty()->SetOpacity(0.9);
  colorBar->PickableOff();
  r->AddViewProp(colorBar);
}

namespace {

// A legend swatch with its own colours (the legend box draws a symbol's colour scalars):
// the colour framed in light grey (the plate is nearly as dark as it), or a strip of the
// colour map. Unit square about the origin, as vtkPlaneSource's; quads paint in order.
vtkSmartPointer<vtkPolyData> swatch(const Color& fill, Color (*ramp)(double)) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  const auto quad = [&](double x0, double y0, double x1, double y1, const Color& c) {
    const vtkIdType ids[4] = {pts->InsertNextPoint(x0, y0, 0), pts->InsertNextPoint(x1, y0, 0),
                              pts->InsertNextPoint(x1, y1, 0), pts->InsertNextPoint(x0, y1, 0)};
    polys->InsertNextCell(4, ids);
    colors->InsertNextTuple3(std::round(c.r * 255), std::round(c.g * 255), std::round(c.b * 255));
  };
  if (ramp != nullptr) {
    constexpr int kStrips = 8;
    for (int k = 0; k < kStrips; ++k)
      quad(-0.5 + static_cast<double>(k) / kStrips, -0.5,
           -0.5 + static_cast<double>(k + 1) / kStrips, 0.5, ramp((k + 0.5) / kStrips));
  } else {
    quad(-0.5, -0.5, 0.5, 0.5, rgb(0xB0B4BC));
    quad(-0.3, -0.3, 0.3, 0.3, fill);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetPolys(polys);
  poly->GetCellData()->SetScalars(colors);
  return poly;
}

}  // namespace

void ViewOverlay::setLegend(const std::vector<Entry>& entries) {
  vtkNew<vtkPlaneSource> square;
  square->Update();
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  legendChars_ = 8;
  for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
    // vtkLegendBoxActor draws an entry's text in its colour: one too dark to read on the
    // plate (the open set's blue, shadowed edges' navy, the cones stage's dark path) is
    // lifted a third of the way to white, keeping its hue; its swatch keeps the colour the
    // view draws (a lifted swatch named a grey the view did not show), outlined.
    const Color c = entries[i].ramp != nullptr ? entries[i].ramp(0.6) : entries[i].color;
    const auto linear = [](double v) {
      return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    const auto luminanceOf = [&](double lift) {  // relative (WCAG), lifted towards white
      return 0.2126 * linear(c.r + (1.0 - c.r) * lift) + 0.7152 * linear(c.g + (1.0 - c.g) * lift) +
             0.0722 * linear(c.b + (1.0 - c.b) * lift);
    };
    // Lifted until it reads at 5 : 1 against the plate at least (a third of the way had
    // left the closed set's and the scene's greys hard to read: a new user's trial).
    double lift = 0.0;
    while (luminanceOf(lift) < 0.25 && lift < 0.9)
      lift += 0.05;
    double rgb[3] = {c.r + (1.0 - c.r) * lift, c.g + (1.0 - c.g) * lift, c.b + (1.0 - c.b) * lift};
    if (entries[i].ramp != nullptr || lift > 0.0)
      legend->SetEntry(i, swatch(c, entries[i].ramp).Get(), entries[i].text.c_str(), rgb);
    else
      legend->SetEntry(i, square->GetOutput(), entries[i].text.c_str(), rgb);
    legendChars_ = std::max(legendChars_, entries[i].text.size());
  }
}

namespace {

bool hasText(vtkTextActor* t) {
  return t->GetVisibility() && t->GetInput() != nullptr && *t->GetInput() != '\0';
}

void placeNormalized(vtkActor2D* a, const OverlayRect& rc, double w, double h) {
  a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  a->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  a->GetPositionCoordinate()->SetValue(rc.x0 / w, rc.y0 / h);
  a->GetPosition2Coordinate()->SetValue((rc.x1 - rc.x0) / w, (rc.y1 - rc.y0) / h);
}

}  // namespace

void ViewOverlay::layout(vtkRenderer* r, const Frame& frame) {
  const double k = view_text::textScale(r);
  const int* size = r->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  // (The title, step and counts lines take their fonts below, as they fit.)
  view_text::fitFont(caption->GetTextProperty(), 14, k);
  view_text::fitFont(legend->GetEntryTextProperty(), 14, k);
  view_text::fitFont(colorBar->GetTitleTextProperty(), 14, k);
  view_text::fitFont(colorBar->GetLabelTextProperty(), 13, k);
  const double margin = view_text::layout::kMargin * k;

  // The text block at the top left, line by line, as tall as each text is. A line wider
  // than the view (a narrow view between docks, presentation mode) is broken where its
  // items part (view_text::wrapToFit), and what is still too wide takes a smaller font, down to
  // 60 % of its size, rather than run off the edge (the counts line alone had shrunk to 60 %
  // in presentation mode, smaller than without it).
  double y = h - margin;
  text_ = {};
  const int designed[3] = {17, 15, 14};
  int line = 0;
  for (vtkTextActor* t : {title.Get(), stepLabel.Get(), counts.Get()}) {
    t->SetPosition(margin, y);
    const std::size_t i = static_cast<std::size_t>(line);
    const int full = static_cast<int>(std::lround(designed[line++] * k));
    if (!hasText(t)) continue;
    // Wrapped again only when the text, its font or the room changed (layout runs every frame;
    // setting the text back and forth made VTK draw its texture anew each time).
    const double room = w - 2.0 * margin;
    if (wrapped_[i] != t->GetInput()) {
      unwrapped_[i] = t->GetInput();
      wrappedFor_[i] = {};
    }
    if (wrappedFor_[i] != std::pair<int, double>{full, room}) {
      t->SetInput(unwrapped_[i].c_str());
      t->GetTextProperty()->SetFontSize(full);
      wrapped_[i] = view_text::wrapToFit(t, r, room);
      t->SetInput(wrapped_[i].c_str());
      wrappedFor_[i] = {full, room};
    }
    const std::array<double, 4> bb =
        view_text::shrinkToFit(t, r, full, std::max(8, full * 6 / 10), room);
    const double right = margin + (bb[1] - bb[0]);
    y -= (bb[3] - bb[2]) + 4.0 * k;
    text_ = {margin, y, std::max(text_.x1, right), h - margin};
  }
  const double textBottom = text_.empty() ? h - margin : text_.y0;

  caption->SetPosition(margin, frame.captionLift + margin);
  captionRect_ = {};
  if (hasText(caption)) {
    double bb[4];
    caption->GetBoundingBox(r, bb);
    captionRect_ = {margin, frame.captionLift + margin, margin + (bb[1] - bb[0]),
                    frame.captionLift + margin + (bb[3] - bb[2])};
  }

  // The column: the legend (its width from the longest entry, its height from the entries)
  // over the colour bar.
  const bool legendOn = legend->GetVisibility() && legend->GetNumberOfEntries() > 0;
  const bool barOn = colorBar->GetVisibility();
  legendRect_ = barRect_ = {};
  if (!legendOn && !barOn) return;
  const double lw =
      legendOn
          ? std::min(view_text::layout::legendWidth(static_cast<double>(legendChars_), k), 0.5 * w)
          : 0.0;
  const double lh =
      legendOn ? view_text::layout::legendHeight(legend->GetNumberOfEntries(), k) : 0.0;
  const double bw = frame.barWidth * k;
  const double bottom = std::max(frame.bottomLimit * h, margin);
  // The first place: the top right, or below the text block when the window is too narrow
  // for the legend beside it (never over the title). The bar fills down to `bottom`.
  double top = h - margin;
  if (w - (legendOn ? lw : bw) - margin < text_.x1 + margin) top = textBottom - margin;
  const double barTop = legendOn ? top - lh - margin : top;
  const double bh = barOn ? std::clamp(barTop - bottom, 60.0 * k, frame.barMaxHeight * k) : 0.0;
  const double columnH = (legendOn ? lh : 0.0) + (legendOn && barOn ? margin : 0.0) + bh;
  const double columnW = std::max(lw, bw);

  // The column's top-left corner at each place, in the order they are preferred.
  const double rightX = w - columnW - margin, leftX = margin;
  const double lowTop = bottom + columnH;
  const double captionTop = captionRect_.empty() ? frame.captionLift : captionRect_.y1;
  const std::array<std::array<double, 2>, 4> places = {{{rightX, top},
                                                        {rightX, lowTop},
                                                        {leftX, textBottom - margin},
                                                        {leftX, captionTop + margin + columnH}}};
  const OverlayPolygon scene = projectedHull(r, frame.scene);  // empty without a scene
  // Each mark with its label (drawn to its right), in display pixels; behind the camera: none.
  std::vector<OverlayRect> marks;
  for (const Vec3& v : frame.marks) {
    const OverlayPolygon at = projectedHull(r, {v});
    if (at.size() != 1) continue;
    const double mx = at[0][0], my = at[0][1];
    marks.push_back({mx - 8.0 * k, my - 10.0 * k, mx + 60.0 * k, my + 10.0 * k});
  }
  // Right-aligned in the column at the right, left-aligned at the left.
  auto rectsAt = [&](double x, double yTop) {
    const bool right = x > 0.5 * w;
    const double lx = right ? x + columnW - lw : x, bx = right ? x + columnW - bw : x;
    const OverlayRect l = legendOn ? OverlayRect{lx, yTop - lh, lx + lw, yTop} : OverlayRect{};
    const double bTop = legendOn ? yTop - lh - margin : yTop;
    const OverlayRect b = barOn ? OverlayRect{bx, bTop - bh, bx + bw, bTop} : OverlayRect{};
    return std::pair{l, b};
  };
  int best = 0;
  double bestCost = std::numeric_limits<double>::infinity(), firstCost = 0.0;
  for (int i = 0; i < static_cast<int>(places.size()); ++i) {
    const auto [l, b] = rectsAt(places[i][0], places[i][1]);
    const OverlayRect column{places[i][0], places[i][1] - columnH, places[i][0] + columnW,
                             places[i][1]};
    if (i > 0) {
      // Another place must fit in the view and cover no text, inset or timeline.
      bool fits = column.y0 >= 0.0 && column.y1 <= h && column.x0 >= 0.0 && column.x1 <= w &&
                  !column.meets(text_) && !column.meets(captionRect_);
      for (const OverlayRect& keep : frame.keepClear)
        fits = fits && !column.meets(keep);
      if (!fits) continue;
    }
    double covered = 0.0;
    for (const OverlayRect& m : marks)
      covered += m.meets(l) || m.meets(b) ? 1.0 : 0.0;
    const double cost = covered * 1e12 + overlapArea(l, scene) + overlapArea(b, scene);
    if (i == 0) firstCost = cost;
    if (cost < bestCost - 1e-6) best = i, bestCost = cost;
    if (bestCost <= 0.0) break;
  }
  // A small gain is not worth a jump: the legend leaves the first place only for half.
  if (bestCost > 0.5 * firstCost) best = 0;
  const auto [l, b] = rectsAt(places[best][0], places[best][1]);
  legendRect_ = l;
  barRect_ = b;
  if (legendOn) placeNormalized(legend, l, w, h);
  if (barOn) {
    colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    colorBar->GetPositionCoordinate()->SetValue(b.x0 / w, b.y0 / h);
    colorBar->SetWidth((b.x1 - b.x0) / w);
    colorBar->SetHeight((b.y1 - b.y0) / h);
  }
}

}  // namespace vtp
