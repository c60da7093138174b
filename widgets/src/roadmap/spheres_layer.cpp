// The roadmap's spheres (usable balls, and the free balls fainter on request): glyphs, or
// impostors above a few hundred spheres, coloured by radius or by visibility.

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

#include <algorithm>

#include "../view_text.h"
#include "roadmap_view_impl.h"
#include "sphere_impostors.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

// Sphere glyphs: the first `count` spheres, coloured by radius or by V from the source.
void RoadmapView::Impl::fillSpheres(std::size_t count, bool byVisibility) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkFloatArray> radius32;
  radius32->SetName("radius32");
  vtkNew<vtkDoubleArray> value;
  value->SetName("value");
  count = map ? std::min(count, map->spheres.size()) : 0;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(count));
  radius->SetNumberOfValues(static_cast<vtkIdType>(count));
  radius32->SetNumberOfValues(static_cast<vtkIdType>(count));
  value->SetNumberOfValues(static_cast<vtkIdType>(count));
  const bool table = byVisibility && map && map->visibility.size() == map->spheres.size();
  const auto source = static_cast<std::uint32_t>(step);
  for (std::size_t i = 0; i < count; ++i) {
    const Ball& b = map->spheres[i];
    const auto id = static_cast<vtkIdType>(i);
    pts->SetPoint(id, b.center.x, b.center.y, b.center.z);
    radius->SetValue(id, b.radius);
    radius32->SetValue(id, static_cast<float>(b.radius));
    value->SetValue(id,
                    table ? map->visibility.get(source, static_cast<std::uint32_t>(i)) : b.radius);
  }
  // The free balls of the same spheres (radius + rc_b).
  {
    vtkNew<vtkDoubleArray> grown;
    grown->SetName("radius");
    grown->SetNumberOfValues(static_cast<vtkIdType>(count));
    for (std::size_t i = 0; i < count; ++i)
      grown->SetValue(static_cast<vtkIdType>(i),
                      freeBall(map->spheres[i], map->cameraRadius).radius);
    freeData->Initialize();
    freeData->SetPoints(pts);
    freeData->GetPointData()->AddArray(grown);
    freeData->Modified();
  }
  sphereData->Initialize();
  sphereData->SetPoints(pts);
  sphereData->GetPointData()->AddArray(radius);
  sphereData->GetPointData()->AddArray(radius32);
  sphereData->GetPointData()->AddArray(value);
  sphereData->Modified();

  // The path: frame time on llvmpipe follows the glyph triangles, an impostor costs one
  // point and its pixels (vtp_bench_render measures both).
  vtkProperty* p = sphereActor->GetProperty();
  const bool wireframe = sphereStyle == SphereStyle::Wireframe;
  const bool impostors =
      !wireframe && count > 0 &&
      (sphereRendering == SphereRendering::Impostors ||
       (sphereRendering == SphereRendering::Auto && count >= kSphereImpostorsFrom));
  sphereActor->SetMapper(impostors ? static_cast<vtkMapper*>(impostorMapper)
                                   : static_cast<vtkMapper*>(sphereMapper));
  // Set only when it changes: every change recompiles the shaders.
  const bool exact = scene->GetUseDepthPeeling();
  if (impostors && impostorExact != exact) {
    setImpostorShading(impostorShading, scene->GetLights(), exact);
    impostorExact = exact;
  }
  sphereActor->SetShaderProperty(impostors ? impostorShading.Get() : glyphShading.Get());
  if (impostors) {
    // The sphere mapper draws nothing for polydata without cells: one vertex per sphere.
    vtkNew<vtkCellArray> verts;
    verts->AllocateExact(static_cast<vtkIdType>(count), static_cast<vtkIdType>(count));
    for (vtkIdType id = 0; id < static_cast<vtkIdType>(count); ++id)
      verts->InsertNextCell(1, &id);
    sphereData->SetVerts(verts);
  }
  if (wireframe) {
    p->SetRepresentationToWireframe();
    p->SetOpacity(1.0);
    p->SetLineWidth(1.0);
    sphereSource->SetThetaResolution(12);
    sphereSource->SetPhiResolution(7);
    spherePath = "glyphs 12x7 wireframe";
  } else {
    p->SetRepresentationToSurface();
    p->SetOpacity(byVisibility ? kVisibilityOpacity : kSphereOpacity);
    // Forced glyphs past kCoarseGlyphsFrom spheres: about a third of the triangles each.
    const bool coarse = count >= kCoarseGlyphsFrom;
    sphereSource->SetThetaResolution(coarse ? 10 : kSphereTheta);
    sphereSource->SetPhiResolution(coarse ? 6 : kSpherePhi);
    spherePath = impostors ? "impostors" : coarse ? "glyphs 10x6" : "glyphs 16x10";
  }
  // Translucent impostors without culling are drawn twice (back, then front half): twice
  // the pixels and denser than the glyphs look. Front halves only.
  p->SetBackfaceCulling(impostors);
  if (count == 0) spherePath = "none";
  p->SetSpecular(0.2);
  if (byVisibility) {
    if (table) {
      sphereMapper->ScalarVisibilityOn();
      sphereMapper->SetLookupTable(visibilityTable);
      impostorMapper->ScalarVisibilityOn();
      impostorMapper->SetLookupTable(visibilityTable);
      overlay.colorBar->SetLookupTable(visibilityTable);
      overlay.colorBar->SetTitle(("visibility from\nsphere " + std::to_string(source)).c_str());
      overlay.colorBar->SetLabelFormat("%.2f");
    } else {
      sphereMapper->ScalarVisibilityOff();
      p->SetColor(palette::kParent.r, palette::kParent.g, palette::kParent.b);
      // Without scalars the sphere mapper puts the opacity in its colours too, and the
      // shader multiplies it in again: one colour through a table instead.
      impostorMapper->ScalarVisibilityOn();
      impostorMapper->SetLookupTable(parentTable);
    }
  } else {
    const double lo = map ? map->params.rMin : 0.0;
    double hi = map ? map->params.rMax : 1.0;
    if (map) {
      double maxR = 0.0;
      for (const Ball& b : map->spheres)
        maxR = std::max(maxR, b.radius);
      hi = std::min(hi, std::max(maxR, lo + 1e-6));
    }
    radiusTable->SetTableRange(lo, hi > lo ? hi : lo + 1e-6);
    sphereMapper->ScalarVisibilityOn();
    sphereMapper->SetLookupTable(radiusTable);
    impostorMapper->ScalarVisibilityOn();
    impostorMapper->SetLookupTable(radiusTable);
    overlay.colorBar->SetLookupTable(radiusTable);
    // Radii in the scene's unit, with the decimals a unit below 1 needs (view_text.h).
    overlay.colorBar->SetLabelFormat(
        ("%." + std::to_string(lengthDecimals(2, lengthUnit)) + "f").c_str());
    overlay.colorBar->SetTitle(
        (std::string("usable radius\n(") + lengthUnitName(lengthUnit) + ")").c_str());
  }
}

}  // namespace vtp
