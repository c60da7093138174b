// RoadmapView's persistent actors (mesh, domain, spheres, free balls, portals, graph),
// its overlay and axes marker, created once; the overlay laid out before each render.

#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkFeatureEdges.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../label_placement.h"
#include "../view_text.h"
#include "roadmap_view_impl.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

RoadmapView::Impl::Impl() {
  scene->SetBackground(palette::kBackgroundBottom.r, palette::kBackgroundBottom.g,
                       palette::kBackgroundBottom.b);
  scene->SetBackground2(palette::kBackgroundTop.r, palette::kBackgroundTop.g,
                        palette::kBackgroundTop.b);
  scene->GradientBackgroundOn();
  scene->SetUseDepthPeeling(false);
  scene->SetMaximumNumberOfPeels(4);
  scene->AutomaticLightCreationOff();
  vtkNew<vtkLightKit> lights;
  lights->SetKeyLightIntensity(0.85);
  lights->AddLightsToRenderer(scene);

  // Labels: drawn after the scene, with its camera, never hidden by its geometry.
  labels->SetLayer(1);
  labels->InteractiveOff();
  labels->SetActiveCamera(scene->GetActiveCamera());
  layers.setLabelRenderer(labels);
  installLabelPlacer(labels);  // clear of the overlays, scaled with the view

  // Axes marker in the lower right corner, following the scene camera.
  marker->SetViewport(0.88, 0.0, 1.0, 0.16);
  marker->SetLayer(1);
  marker->InteractiveOff();
  marker->AddViewProp(axes);
  axes->SetShaftTypeToCylinder();
  axes->SetCylinderRadius(0.03);
  axes->SetConeRadius(0.12);
  for (vtkCaptionActor2D* c : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
                               axes->GetZAxisCaptionActor2D()}) {
    styleText(c->GetCaptionTextProperty(), 14, palette::kText, false);
    c->GetTextActor()->SetTextScaleModeToNone();
  }
  onStart->SetCallback(&Impl::onSceneStart);
  onStart->SetClientData(this);
  scene->AddObserver(vtkCommand::StartEvent, onStart);

  // Mesh: flat grey, back faces visible and darker (open scenes are seen from inside too).
  // Front and back faces are two actors, the back faces pushed away in depth: real scenes
  // hold coplanar faces of opposite orientation (double-sided walls and floors modelled as
  // two overlapping sheets, as on willowgarage_office), where one actor with a back-face
  // colour showed stripes of both colours (z-fighting); now the front face always wins.
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputData(meshData);
  meshMapper->ScalarVisibilityOff();
  meshActor->SetMapper(meshMapper);
  vtkProperty* mp = meshActor->GetProperty();
  mp->SetColor(palette::kMesh.r, palette::kMesh.g, palette::kMesh.b);
  mp->SetInterpolationToFlat();
  mp->SetAmbient(0.25);
  mp->SetDiffuse(0.75);
  mp->BackfaceCullingOn();
  mp->SetEdgeColor(0.25, 0.27, 0.30);
  scene->AddActor(meshActor);
  vtkNew<vtkPolyDataMapper> meshBackMapper;
  meshBackMapper->SetInputData(meshData);
  meshBackMapper->ScalarVisibilityOff();
  meshBackMapper->SetResolveCoincidentTopologyToPolygonOffset();
  meshBackMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
  meshBackActor->SetMapper(meshBackMapper);
  meshBackActor->PickableOff();
  vtkProperty* bp = meshBackActor->GetProperty();
  bp->SetColor(palette::kMeshBack.r, palette::kMeshBack.g, palette::kMeshBack.b);
  bp->SetInterpolationToFlat();
  bp->SetAmbient(0.25);
  bp->SetDiffuse(0.75);
  bp->FrontfaceCullingOn();
  bp->SetEdgeColor(0.25, 0.27, 0.30);
  scene->AddActor(meshBackActor);
  // The mesh's creases and borders as dark lines: flat-lit faces of one orientation have one
  // grey, so from above a wall's top was the floor's colour and the walls that hid a path
  // could not be seen (a review). Lines drawn just in front of the faces they lie on.
  meshEdges->SetInputData(meshData);
  meshEdges->BoundaryEdgesOn();
  meshEdges->FeatureEdgesOn();
  meshEdges->SetFeatureAngle(40.0);
  meshEdges->NonManifoldEdgesOff();
  meshEdges->ManifoldEdgesOff();
  meshEdges->ColoringOff();
  vtkNew<vtkPolyDataMapper> creaseMapper;
  creaseMapper->SetInputConnection(meshEdges->GetOutputPort());
  creaseMapper->ScalarVisibilityOff();
  creaseMapper->SetResolveCoincidentTopologyToPolygonOffset();
  creaseMapper->SetRelativeCoincidentTopologyLineOffsetParameters(0.0, -4.0);
  meshEdgeActor->SetMapper(creaseMapper);
  meshEdgeActor->PickableOff();
  vtkProperty* ep = meshEdgeActor->GetProperty();
  ep->SetColor(palette::kMeshEdge.r, palette::kMeshEdge.g, palette::kMeshEdge.b);
  ep->SetLineWidth(1.0);
  ep->LightingOff();
  scene->AddActor(meshEdgeActor);

  vtkNew<vtkPolyDataMapper> boxMapper;
  boxMapper->SetInputConnection(domainBox->GetOutputPort());
  // The box's lower edges often lie on a floor (the domain's bottom at the ground): drawn in
  // front of it, as the creases are, not half hidden in it.
  boxMapper->SetResolveCoincidentTopologyToPolygonOffset();
  boxMapper->SetRelativeCoincidentTopologyLineOffsetParameters(0.0, -4.0);
  domainActor->SetMapper(boxMapper);
  domainActor->GetProperty()->SetColor(palette::kDomain.r, palette::kDomain.g, palette::kDomain.b);
  domainActor->GetProperty()->SetLineWidth(1.5);
  domainActor->GetProperty()->LightingOff();
  domainActor->PickableOff();
  scene->AddActor(domainActor);

  // Spheres: unit sphere glyphs scaled by the radius, coloured by an array.
  sphereSource->SetRadius(1.0);
  sphereSource->SetThetaResolution(kSphereTheta);
  sphereSource->SetPhiResolution(kSpherePhi);
  sphereMapper->SetInputData(sphereData);
  sphereMapper->SetSourceConnection(sphereSource->GetOutputPort());
  sphereMapper->SetScaleArray("radius");
  sphereMapper->SetScaleModeToScaleByMagnitude();
  sphereMapper->SetScaleFactor(1.0);
  sphereMapper->OrientOff();
  sphereMapper->SetScalarModeToUsePointFieldData();
  sphereMapper->SelectColorArray("value");
  sphereMapper->ScalarVisibilityOn();
  sphereMapper->UseLookupTableScalarRangeOn();
  // Impostors of the same points (its scale array must be floats), one actor for both:
  // fillSpheres picks the mapper and its shader property. Picking never asks the mappers
  // (pick() casts the ray against the spheres), so it is the same on both paths.
  impostorMapper->SetInputData(sphereData);
  impostorMapper->SetScaleArray("radius32");
  impostorMapper->SetScalarModeToUsePointFieldData();
  impostorMapper->SelectColorArray("value");
  impostorMapper->ScalarVisibilityOn();
  impostorMapper->UseLookupTableScalarRangeOn();
  sphereActor->SetMapper(sphereMapper);
  sphereActor->PickableOff();
  glyphShading = sphereActor->GetShaderProperty();
  scene->AddActor(sphereActor);

  // Free balls: faint grey wireframes, off until the user asks (View > Layers).
  freeSource->SetRadius(1.0);
  freeSource->SetThetaResolution(12);
  freeSource->SetPhiResolution(7);
  freeMapper->SetInputData(freeData);
  freeMapper->SetSourceConnection(freeSource->GetOutputPort());
  freeMapper->SetScaleArray("radius");
  freeMapper->SetScaleModeToScaleByMagnitude();
  freeMapper->SetScaleFactor(1.0);
  freeMapper->OrientOff();
  freeMapper->ScalarVisibilityOff();
  freeActor->SetMapper(freeMapper);
  freeActor->PickableOff();
  freeActor->GetProperty()->SetRepresentationToWireframe();
  freeActor->GetProperty()->SetColor(0.55, 0.55, 0.6);
  freeActor->GetProperty()->SetOpacity(0.35);
  freeActor->GetProperty()->LightingOff();
  scene->AddActor(freeActor);
  hidden.insert(roadmap_layer::kFreeBalls);

  // Portals: unit disks (normal +x) oriented along the portal normal, scaled by radius.
  diskSource->SetNormal(1.0, 0.0, 0.0);
  diskSource->SetRadius(1.0);
  diskSource->SetNumberOfSides(24);
  diskSource->GeneratePolygonOn();
  diskSource->GeneratePolylineOff();
  portalMapper->SetInputData(portalData);
  portalMapper->SetSourceConnection(diskSource->GetOutputPort());
  portalMapper->SetScaleArray("radius");
  portalMapper->SetScaleModeToScaleByMagnitude();
  portalMapper->SetOrientationArray("normal");
  portalMapper->SetOrientationModeToDirection();
  portalMapper->ScalarVisibilityOff();
  portalActor->SetMapper(portalMapper);
  portalActor->GetProperty()->SetColor(palette::kPortal.r, palette::kPortal.g, palette::kPortal.b);
  portalActor->GetProperty()->SetOpacity(0.8);
  portalActor->GetProperty()->BackfaceCullingOff();
  portalActor->PickableOff();
  scene->AddActor(portalActor);

  // Graph: node glyphs and one polydata of lines, both with direct RGB colours.
  nodeSource->SetThetaResolution(8);
  nodeSource->SetPhiResolution(6);
  nodeMapper->SetInputData(nodeData);
  nodeMapper->SetSourceConnection(nodeSource->GetOutputPort());
  nodeMapper->ScalingOff();
  nodeMapper->OrientOff();
  nodeMapper->SetScalarModeToUsePointFieldData();
  nodeMapper->SelectColorArray("rgb");
  nodeMapper->SetColorModeToDirectScalars();
  nodeMapper->ScalarVisibilityOn();
  nodeActor->SetMapper(nodeMapper);
  nodeActor->PickableOff();
  scene->AddActor(nodeActor);
  edgeMapper->SetInputData(edgeData);
  edgeMapper->SetScalarModeToUseCellFieldData();
  edgeMapper->SelectColorArray("rgb");
  edgeMapper->SetColorModeToDirectScalars();
  edgeMapper->ScalarVisibilityOn();
  edgeActor->SetMapper(edgeMapper);
  edgeActor->GetProperty()->SetLineWidth(1.5);
  edgeActor->GetProperty()->LightingOff();
  edgeActor->PickableOff();
  scene->AddActor(edgeActor);
  blockMapper->SetInputData(blockData);
  blockMapper->SetScalarModeToUseCellFieldData();
  blockMapper->SelectColorArray("rgb");
  blockMapper->SetColorModeToDirectScalars();
  blockMapper->ScalarVisibilityOn();
  blockActor->SetMapper(blockMapper);
  blockActor->GetProperty()->SetLineWidth(1.5);
  blockActor->GetProperty()->LightingOff();
  blockActor->PickableOff();
  scene->AddActor(blockActor);

  radiusTable = makeTable(&plasma, 0.0, 1.0);
  visibilityTable = makeTable(&viridis, 0.0, 1.0);
  parentTable->SetNumberOfTableValues(1);
  parentTable->SetTableValue(0, palette::kParent.r, palette::kParent.g, palette::kParent.b, 1.0);

  // Texts at the top left, the legend and colour bar at the right: placed at render time
  // (onSceneStart).
  overlay.attach(scene);
}

void RoadmapView::Impl::onSceneStart(vtkObject*, unsigned long, void* self, void*) {
  auto* impl = static_cast<Impl*>(self);
  view_text::syncMarkerCamera(impl->scene, impl->marker);
  view_text::applyBackground(impl->scene);

  if (impl->explicitView) {
    // 30 degrees high at 4:3 and wider; narrower (a portrait view between docks) the same
    // horizontal field, so that the sides the view was made to show are not cut off.
    const int* size = impl->scene->GetSize();
    const double aspect = std::max(size[0], 1) / static_cast<double>(std::max(size[1], 1));
    constexpr double kDesigned = 4.0 / 3.0;
    const double angle =
        aspect >= kDesigned
            ? 30.0
            : 2.0 * std::atan(std::tan(15.0 * std::numbers::pi / 180.0) * kDesigned / aspect) *
                  180.0 / std::numbers::pi;
    vtkCamera* cam = impl->scene->GetActiveCamera();
    if (std::abs(cam->GetViewAngle() - angle) > 1e-9) {
      cam->SetViewAngle(angle);
      impl->scene->ResetCameraClippingRange();
    }
  }
  ViewOverlay::Frame frame;
  if (impl->sceneSet && !impl->domain.empty()) frame.scene = corners(impl->domain);
  impl->overlay.layout(impl->scene, frame);
}

}  // namespace vtp
