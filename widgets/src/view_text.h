#pragma once
// Helpers shared by the views' texts and colour maps (RoadmapView, PlanView): text
// styles, number formatting, lookup tables from the palette's colour maps. Private to
// vtp_widgets.

#include <cstdio>
#include <string>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "vtp/geometry/vec3.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/view_style.h"

namespace vtp::view_text {

inline void styleText(vtkTextProperty* tp, int size, const Color& c, bool bold) {
  tp->SetFontSize(size);
  tp->SetColor(c.r, c.g, c.b);
  tp->SetShadow(true);
  tp->SetBold(bold);
  tp->SetFontFamilyToArial();
}

inline std::string fixed(double v, int digits = 2) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// "1 node", "2 nodes".
inline std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

inline std::string vec(const Vec3& v, int digits = 2) {
  std::string s = "(";  // appended: GCC 12 warns of a false -Wrestrict for "(" + ...
  s += fixed(v.x, digits);
  s += ", ";
  s += fixed(v.y, digits);
  s += ", ";
  s += fixed(v.z, digits);
  s += ')';
  return s;
}

// A lookup table sampled from a colour map function.
inline vtkSmartPointer<vtkLookupTable> makeTable(Color (*map)(double), double lo, double hi) {
  auto t = vtkSmartPointer<vtkLookupTable>::New();
  constexpr int n = 256;
  t->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const Color c = map(i / (n - 1.0));
    t->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  t->SetTableRange(lo, hi > lo ? hi : lo + 1e-9);
  t->Build();
  return t;
}

// Scale of the views' texts for the renderer's size (designed at 800 x 600), times the
// style's (presentation mode).
// The text scale of a w x h pixel view (designed at 800 x 600).
inline double textScale(double w, double h) {
  return std::clamp(std::min(h / 600.0, w / 800.0), 0.65, 2.0) * viewStyle().textScale;
}

inline double textScale(vtkRenderer* r) {
  const int* size = r->GetSize();
  return textScale(std::max(size[0], 1), std::max(size[1], 1));
}

// The overlay's layout in pixels at text scale 1 (multiply by textScale): every view's
// overlay (roadmap_setup.cpp, plan_overlay.cpp) and the default camera that keeps the scene
// out of it (RoadmapView::fitDomainIntoFreeArea) read these.
namespace layout {
inline constexpr double kMargin = 8.0;                       // around the text block and legend
inline constexpr double kTextLines[3] = {24.0, 22.0, 21.0};  // title, step, counts lines
inline constexpr double kLegendCharWidth = 6.6;              // per character of the longest entry
inline constexpr double kLegendSwatch = 30.0;                // the symbol and its padding
inline constexpr double kLegendEntryHeight = 19.0;
inline constexpr double kLegendPadding = 8.0;
inline constexpr double kWidestLegendChars = 36.0;  // the widest legend of the stages
inline double legendWidth(double chars, double k) {
  return (kLegendCharWidth * chars + kLegendSwatch) * k;
}
inline double legendHeight(double entries, double k) {
  return (kLegendEntryHeight * entries + kLegendPadding) * k;
}
}  // namespace layout

// The scene renderer's background: the palette's gradient, or black in high contrast.
inline void applyBackground(vtkRenderer* scene) {
  if (viewStyle().highContrast) {
    scene->GradientBackgroundOff();
    scene->SetBackground(0.0, 0.0, 0.0);
  } else {
    scene->GradientBackgroundOn();
    scene->SetBackground(palette::kBackgroundBottom.r, palette::kBackgroundBottom.g,
                         palette::kBackgroundBottom.b);
    scene->SetBackground2(palette::kBackgroundTop.r, palette::kBackgroundTop.g,
                          palette::kBackgroundTop.b);
  }
}

// Sets the font size to designed * k (rounded) when it differs.
inline void fitFont(vtkTextProperty* tp, int designed, double k) {
  const int want = static_cast<int>(std::lround(designed * k));
  if (tp->GetFontSize() != want) tp->SetFontSize(want);
}

// A text at font `full`, one point smaller at a time while it is wider than `room` pixels,
// down to `smallest`: the overlay's lines in a narrow view, the camera inset's title.
// Returns its bounding box (pixels, relative to its anchor) at the font it keeps.
inline std::array<double, 4> shrinkToFit(vtkTextActor* t, vtkViewport* v, int full, int smallest,
                                         double room) {
  std::array<double, 4> bb{};
  int font = full;
  t->GetTextProperty()->SetFontSize(font);
  t->GetBoundingBox(v, bb.data());
  while (bb[1] - bb[0] > room && font > smallest) {
    t->GetTextProperty()->SetFontSize(--font);
    t->GetBoundingBox(v, bb.data());
  }
  return bb;
}

// The text of t (at its font) with its lines broken where their items part, "   " first,
// else after ", " or ": ", else at a space, so that each line fits in `room` pixels where a
// break can make it fit. Widths are measured once per line and taken as proportional to the
// characters.
inline std::string wrapToFit(vtkTextActor* t, vtkViewport* v, double room) {
  const std::string text = t->GetInput() != nullptr ? t->GetInput() : "";
  std::array<double, 4> bb{};
  t->GetBoundingBox(v, bb.data());
  if (bb[1] - bb[0] <= room || text.empty()) return text;
  std::string out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    const std::string line = text.substr(from, end - from);
    t->SetInput(line.c_str());
    t->GetBoundingBox(v, bb.data());
    const double perChar = line.empty() ? 0.0 : (bb[1] - bb[0]) / static_cast<double>(line.size());
    std::string rest = line;
    while (perChar * static_cast<double>(rest.size()) > room) {
      const std::size_t fit = static_cast<std::size_t>(room / std::max(perChar, 1e-9));
      std::size_t cut = std::string::npos, skip = 0;
      // keep: the separator's characters that stay at the line's end (a comma, a colon).
      for (const auto& [sep, keep] :
           {std::pair<const char*, std::size_t>{"   ", 0}, {", ", 1}, {": ", 1}, {" ", 0}}) {
        const std::size_t at = rest.rfind(sep, fit);
        if (at != std::string::npos && at > 0) {
          cut = at;
          skip = std::string(sep).size();
          out += rest.substr(0, cut + keep) + "\n";
          break;
        }
      }
      if (cut == std::string::npos) break;  // no break left: shrinkToFit's font does the rest
      rest = rest.substr(cut + skip);
    }
    out += rest;
    if (end >= text.size()) break;
    out += "\n";
    from = end + 1;
  }
  t->SetInput(text.c_str());
  return out;
}

// Points the orientation marker's camera (axes around (0.35, 0.35, 0.35)) the way the
// scene's camera looks.
inline void syncMarkerCamera(vtkRenderer* scene, vtkRenderer* marker) {
  vtkCamera* src = scene->GetActiveCamera();
  vtkCamera* dst = marker->GetActiveCamera();
  double dop[3], up[3];
  src->GetDirectionOfProjection(dop);
  src->GetViewUp(up);
  dst->SetFocalPoint(0.35, 0.35, 0.35);
  dst->SetPosition(0.35 - 4.2 * dop[0], 0.35 - 4.2 * dop[1], 0.35 - 4.2 * dop[2]);
  dst->SetViewUp(up);
  dst->SetViewAngle(30.0);
  marker->ResetCameraClippingRange();
}

}  // namespace vtp::view_text
