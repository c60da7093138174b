#pragma once
// Helpers shared by the views' texts and colour maps (RoadmapView, PlanView): text
// styles, number formatting, lookup tables from the palette's colour maps. Private to
// vtp_widgets.

#include <cstdio>
#include <string>

#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>

#include "vtp/geometry/vec3.h"
#include "vtp/widgets/color.h"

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

inline std::string vec(const Vec3& v) {
  return "(" + fixed(v.x) + ", " + fixed(v.y) + ", " + fixed(v.z) + ")";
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

}  // namespace vtp::view_text
