#include "vtp/widgets/roadmap_view.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkBox.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkClipPolyData.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLegendBoxActor.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLShaderProperty.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkOutlineSource.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "vtp/widgets/color.h"
#include "vtp/widgets/layers.h"

#include "view_text.h"

namespace vtp {

const char* stageName(RoadmapStage s) {
  switch (s) {
    case RoadmapStage::Scene:
      return "scene";
    case RoadmapStage::Spheres:
      return "spheres";
    case RoadmapStage::Portals:
      return "portals";
    case RoadmapStage::Graph:
      return "graph";
    case RoadmapStage::Visibility:
      return "visibility";
  }
  return "";
}

std::optional<RoadmapStage> roadmapStageFromName(std::string_view name) {
  for (RoadmapStage s : kRoadmapStages)
    if (name == stageName(s)) return s;
  return std::nullopt;
}

std::vector<std::string> roadmapLayerNames() {
  using namespace roadmap_layer;
  return {kMesh,  kDomain,    kSpheres,  kFreeBalls, kPortals, kNodes,
          kEdges, kHighlight, kColorBar, kLegend,    kText};
}

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;

namespace {

constexpr double kSphereOpacity = 0.35;
constexpr double kVisibilityOpacity = 0.55;
constexpr int kSphereTheta = 16;  // low resolution: thousands of glyphs on llvmpipe
constexpr int kSpherePhi = 10;

// Ray parameter of the first entry into the ball (or 0 when the origin is inside).
std::optional<double> rayBall(const Vec3& o, const Vec3& d, const Ball& b) {
  const Vec3 oc = o - b.center;
  const double bq = dot(oc, d);
  const double c = dot(oc, oc) - b.radius * b.radius;
  const double disc = bq * bq - c;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t0 = -bq - s, t1 = -bq + s;
  if (t1 < 0.0) return std::nullopt;
  return std::max(t0, 0.0);
}

std::optional<double> rayDisk(const Vec3& o, const Vec3& d, const Disk& k) {
  const double den = dot(k.normal, d);
  if (std::abs(den) < 1e-12) return std::nullopt;
  const double t = dot(k.normal, k.center - o) / den;
  if (t < 0.0 || distanceSquared(o + d * t, k.center) > k.radius * k.radius) return std::nullopt;
  return t;
}

// Sphere impostors: vtkOpenGLSphereMapper (VTK 9.1) with shader replacements that make it
// cheaper on llvmpipe. They replace text of VTK 9.1's templates (its //VTK:: tags and two
// lines of its code); where a line is not found, VTK's own code stays, correct but slower
// (the tags are in every VTK 9 template). They cut the impostors' frame time by about a
// third (4,048 spheres alone at 1024 x 768: 68 to 45 ms, 13,552: 94 to 70 ms). A hexagon
// around the silhouette (1.1 instead of 1.65 times its area) was slower than the
// triangle: llvmpipe pays per triangle.

// Geometry shader: VTK's triangle surrounds the circle of radius r through the center,
// facing the eye; a sphere near the eye has a larger silhouette there,
// r / sqrt(1 - r^2 / d^2), and was cut at the triangle's sides. The same triangle around
// the silhouette, inserted before VTK's, which it leaves unreached.
constexpr const char* kImpostorTriangle = R"(
  float silhouette = radiusVCGSOutput;
  if (cameraParallel == 0) {
    float rd = radiusVCGSOutput / max(length(gl_in[0].gl_Position.xyz), 1e-30);
    silhouette = radiusVCGSOutput / sqrt(max(1.0 - rd * rd, 0.01));
  }
  const vec2 corner[3] = vec2[3](vec2(-1.73205, -1.0), vec2(1.73205, -1.0), vec2(0.0, 2.0));
  for (int k = 0; k < 3; ++k) {
    vertexVCGSOutput = gl_in[0].gl_Position + silhouette * (corner[k].x * base1 + corner[k].y * base2);
    gl_Position = VCDCMatrix * vertexVCGSOutput;
    EmitVertex();
  }
  EndPrimitive();
  return;
)";

// Fragment shader, in the translucent pass without depth peeling (order-independent
// blending, no depth writes): the ray cast without VTK's discard and gl_FragDepth. A pixel
// outside the sphere gets opacity 0 (`cover`), which adds nothing to the blend, and the
// last discard of that pass (opacity <= 0) is switched off: discarding cost more than
// blending nothing. The triangle's depth tests against the scene like the sphere's surface:
// spheres do not enter the geometry, so nothing lies between the two. Replaces
// //VTK::Depth::Impl with VTK's variables: vertexVC becomes the surface point.
constexpr const char* kImpostorRay = R"(
  vec3 rayDir = cameraParallel != 0 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  vec3 fromCenter = (vertexVC.xyz - centerVCVSOutput) / radiusVCVSOutput;
  float rayB = dot(fromCenter, rayDir);
  float rayDisc = rayB * rayB - dot(fromCenter, fromCenter) + 1.0;
  float cover = step(0.0, rayDisc);
  vec3 normalVCVSOutput = fromCenter - (rayB + sqrt(max(rayDisc, 0.0))) * rayDir;
  vertexVC.xyz = centerVCVSOutput + radiusVCVSOutput * normalVCVSOutput;
)";

// The lighting of VTK 9.1's fragment shader for `lights` directional lights (its uniforms
// lightColorN, lightDirectionVCN) with the specular power 1 of the spheres' property folded
// in: the same colours without one pow() per light and pixel (the light kit has 5 lights).
// Replaces //VTK::Light::Impl; with `cover`, its opacity is multiplied by cover (see
// kImpostorRay). Assumes what the constructor sets up: directional lights only, all on.
std::string impostorLighting(vtkLightCollection* lights, bool cover) {
  std::string code =
      "  vec3 diffuse = vec3(0.0);\n"
      "  vec3 specular = vec3(0.0);\n"
      "  vec3 toEye = normalize(-vertexVC.xyz);\n";
  for (int i = 0; i < lights->GetNumberOfItems(); ++i) {
    const std::string n = std::to_string(i);
    code += "  {\n    float df = max(0.0, dot(normalVCVSOutput, -lightDirectionVC" + n +
            "));\n    diffuse += df * lightColor" + n +
            ";\n    specular += sign(df) * max(0.0, dot(reflect(lightDirectionVC" + n +
            ", normalVCVSOutput), toEye)) * lightColor" + n + ";\n  }\n";
  }
  code += "  fragOutput0 = vec4(ambientColor + diffuse * diffuseColor + specular * specularColor, ";
  return code + (cover ? "opacity * cover);\n" : "opacity);\n");
}

// The shader replacements of the impostors: exact (VTK's ray cast with discard and
// gl_FragDepth, for depth peeling) or for order-independent blending (kImpostorRay).
void setImpostorShading(vtkOpenGLShaderProperty* sp, vtkLightCollection* lights, bool exact) {
  sp->ClearAllShaderReplacements();
  sp->AddGeometryShaderReplacement("// note 1.73205 = 2.0*cos(30)", true, kImpostorTriangle, false);
  sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, impostorLighting(lights, !exact),
                                   false);
  if (exact) return;
  sp->AddFragmentShaderReplacement("//VTK::Depth::Impl", true, kImpostorRay, false);
  sp->AddFragmentShaderReplacement("if (fragOutput0.a <= 0.0)", false, "if (false)", false);
}

}  // namespace

struct RoadmapView::Impl {
  vtkNew<vtkRenderer> scene;
  vtkNew<vtkRenderer> marker;
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkCallbackCommand> onStart;
  vtkNew<vtkTextActor> title;
  vtkNew<vtkTextActor> stepLabel;
  vtkNew<vtkTextActor> counts;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkScalarBarActor> colorBar;
  Layers layers{scene};  // the current step's highlight, rebuilt with the step

  // Persistent layers: their data change with the step, the actors stay.
  vtkNew<vtkPolyData> meshData;
  vtkNew<vtkActor> meshActor;
  vtkNew<vtkOutlineSource> domainBox;
  vtkNew<vtkActor> domainActor;
  vtkNew<vtkPolyData> sphereData;
  vtkNew<vtkSphereSource> sphereSource;
  vtkNew<vtkGlyph3DMapper> sphereMapper;
  vtkNew<vtkOpenGLSphereMapper> impostorMapper;     // the same data, one impostor per point
  vtkNew<vtkActor> sphereActor;                     // draws with one of the two
  vtkSmartPointer<vtkShaderProperty> glyphShading;  // the actor's own, for the glyphs
  vtkNew<vtkOpenGLShaderProperty> impostorShading;  // see setImpostorShading()
  std::optional<bool> impostorExact;                // its `exact`, once set
  // The free balls (usable radius + rc_b: the space the camera's body sweeps), fainter.
  vtkNew<vtkPolyData> freeData;
  vtkNew<vtkSphereSource> freeSource;
  vtkNew<vtkGlyph3DMapper> freeMapper;
  vtkNew<vtkActor> freeActor;
  vtkNew<vtkPolyData> portalData;
  vtkNew<vtkRegularPolygonSource> diskSource;
  vtkNew<vtkGlyph3DMapper> portalMapper;
  vtkNew<vtkActor> portalActor;
  vtkNew<vtkPolyData> nodeData;
  vtkNew<vtkSphereSource> nodeSource;
  vtkNew<vtkGlyph3DMapper> nodeMapper;
  vtkNew<vtkActor> nodeActor;
  vtkNew<vtkPolyData> edgeData;
  vtkNew<vtkPolyDataMapper> edgeMapper;
  vtkNew<vtkActor> edgeActor;
  vtkSmartPointer<vtkLookupTable> radiusTable;
  vtkSmartPointer<vtkLookupTable> visibilityTable;
  vtkNew<vtkLookupTable> parentTable;  // one colour: impostors without a visibility table

  bool sceneSet = false;
  std::string sceneName;
  Aabb domain;
  std::size_t triangleCount = 0;
  std::shared_ptr<const Roadmap> map;
  std::vector<std::uint32_t> componentRank;  // component id -> rank by size (0 = largest)
  std::vector<std::size_t> componentSize;    // by rank: number of portals
  RoadmapStage stage = RoadmapStage::Scene;
  int step = 0;
  // Each stage's own step (a stage's step means nothing in another: spheres 238 is not
  // portal 238); a stage not visited yet opens complete, at its last step.
  std::map<RoadmapStage, int> stageStep;
  SphereStyle sphereStyle = SphereStyle::Translucent;
  SphereRendering sphereRendering = SphereRendering::Auto;
  std::string spherePath = "none";  // what fillSpheres chose, see sphereRenderingText()
  std::set<std::string> hidden;     // layers the user switched off
  RoadmapPick selection;
  std::size_t legendChars = 0;  // longest legend entry, for the legend's width

  Impl();
  int lastStep() const;
  double glyphScale() const;
  bool wants(const std::string& layer) const;
  void rebuild();
  void fillSpheres(std::size_t count, bool byVisibility);
  void fillPortals(std::size_t count);
  void fillGraph(std::size_t edgeCount);
  void rebuildHighlight();
  void rebuildLegend();
  void applyVisibility();
  void rankComponents();
  std::string titleLine() const;
  std::string stepLine() const;
  std::string countsLine() const;
  static void onSceneStart(vtkObject*, unsigned long, void* self, void*);
};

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

  // Mesh: flat grey, back faces visible (open scenes are seen from inside too).
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputData(meshData);
  meshMapper->ScalarVisibilityOff();
  meshActor->SetMapper(meshMapper);
  vtkProperty* mp = meshActor->GetProperty();
  mp->SetColor(palette::kMesh.r, palette::kMesh.g, palette::kMesh.b);
  mp->SetInterpolationToFlat();
  mp->SetAmbient(0.25);
  mp->SetDiffuse(0.75);
  mp->BackfaceCullingOff();
  vtkNew<vtkProperty> back;
  back->SetColor(palette::kMeshBack.r, palette::kMeshBack.g, palette::kMeshBack.b);
  back->SetAmbient(0.25);
  back->SetDiffuse(0.75);
  meshActor->SetBackfaceProperty(back);
  mp->SetEdgeColor(0.25, 0.27, 0.30);
  scene->AddActor(meshActor);

  vtkNew<vtkPolyDataMapper> boxMapper;
  boxMapper->SetInputConnection(domainBox->GetOutputPort());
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

  radiusTable = makeTable(&plasma, 0.0, 1.0);
  visibilityTable = makeTable(&viridis, 0.0, 1.0);
  parentTable->SetNumberOfTableValues(1);
  parentTable->SetTableValue(0, palette::kParent.r, palette::kParent.g, palette::kParent.b, 1.0);

  // Texts: title, step line and counts at the top left; legend top right; colour bar on
  // the right below it. Sizes and places are set at render time (onSceneStart).
  for (vtkTextActor* t : {title.Get(), stepLabel.Get(), counts.Get()}) {
    t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    t->GetTextProperty()->SetVerticalJustificationToTop();
    scene->AddViewProp(t);
  }
  styleText(title->GetTextProperty(), 17, palette::kText, true);
  styleText(stepLabel->GetTextProperty(), 15, palette::kHighlight, false);
  styleText(counts->GetTextProperty(), 14, palette::kText, false);

  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.08, 0.09, 0.11);
  legend->SetBackgroundOpacity(0.75);
  legend->BorderOff();
  legend->LockBorderOff();
  legend->ScalarVisibilityOff();
  legend->SetPadding(4);
  styleText(legend->GetEntryTextProperty(), 14, palette::kText, false);
  legend->GetEntryTextProperty()->SetShadow(false);
  legend->PickableOff();
  scene->AddViewProp(legend);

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
  colorBar->GetBackgroundProperty()->SetOpacity(0.75);
  colorBar->PickableOff();
  scene->AddViewProp(colorBar);
}

void RoadmapView::Impl::onSceneStart(vtkObject*, unsigned long, void* self, void*) {
  auto* impl = static_cast<Impl*>(self);
  view_text::syncMarkerCamera(impl->scene, impl->marker);

  // Text scales with the window (designed at 800 x 600).
  const double k = view_text::textScale(impl->scene);
  const int* size = impl->scene->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  auto fit = [k](vtkTextProperty* tp, int base) { view_text::fitFont(tp, base, k); };
  fit(impl->title->GetTextProperty(), 17);
  fit(impl->stepLabel->GetTextProperty(), 15);
  fit(impl->counts->GetTextProperty(), 14);
  fit(impl->legend->GetEntryTextProperty(), 14);
  fit(impl->colorBar->GetTitleTextProperty(), 14);
  fit(impl->colorBar->GetLabelTextProperty(), 13);

  // The text block at the top left, line by line; its bottom and right edge in pixels.
  const double margin = 8.0 * k;
  double y = h - margin;
  double textRight = 0.0;
  for (vtkTextActor* t : {impl->title.Get(), impl->stepLabel.Get(), impl->counts.Get()}) {
    t->SetPosition(margin, y);
    if (!t->GetVisibility() || t->GetInput() == nullptr || *t->GetInput() == '\0') continue;
    double bb[4];
    t->GetBoundingBox(impl->scene, bb);
    y -= (bb[3] - bb[2]) + 4.0 * k;
    textRight = std::max(textRight, margin + (bb[1] - bb[0]));
  }
  const double textBottom = y;

  // The legend keeps its size in pixels at the top right; when the window is too narrow
  // for it beside the text block, it moves below the text (never over the title).
  const int entries = impl->legend->GetNumberOfEntries();
  // Width from the longest entry, a little under the text's natural width, so that the
  // height per entry (not the width) sets the font: the same size in every stage.
  const double chars = static_cast<double>(std::max<std::size_t>(impl->legendChars, 8));
  const double lw = (6.6 * chars + 30.0) * k;
  const double lh = (19.0 * entries + 8.0) * k;
  const double lx = w - lw - margin;
  double ly = h - lh - margin;
  if (lx < textRight + margin) ly = textBottom - lh - margin;
  impl->legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  impl->legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  impl->legend->GetPositionCoordinate()->SetValue(lx / w, ly / h);
  impl->legend->GetPosition2Coordinate()->SetValue(lw / w, lh / h);

  // The colour bar on the right, below the legend when that is at the top right, above
  // the axes marker.
  const double bw = 110.0 * k;
  const double top = (impl->legend->GetVisibility() ? ly : h) - margin;
  const double bottom = std::max(0.18 * h, margin);
  const double bh = std::clamp(top - bottom, 60.0 * k, 300.0 * k);
  impl->colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  impl->colorBar->GetPositionCoordinate()->SetValue((w - bw - margin) / w, (top - bh) / h);
  impl->colorBar->SetWidth(bw / w);
  impl->colorBar->SetHeight(bh / h);
}

int RoadmapView::Impl::lastStep() const {
  if (!map) return 0;
  switch (stage) {
    case RoadmapStage::Scene:
      return 0;
    case RoadmapStage::Spheres:
      return static_cast<int>(map->spheres.size());
    case RoadmapStage::Portals:
      return static_cast<int>(map->portals.size());
    case RoadmapStage::Graph:
      return static_cast<int>(map->edges.size());
    case RoadmapStage::Visibility:
      return std::max(0, static_cast<int>(map->spheres.size()) - 1);
  }
  return 0;
}

double RoadmapView::Impl::glyphScale() const {
  if (domain.empty()) return 0.05;
  const Vec3 s = domain.size();
  return std::max({s.x, s.y, s.z}) * 0.006;
}

// Whether a layer is shown: the stage uses it and the user has not switched it off.
bool RoadmapView::Impl::wants(const std::string& layer) const {
  using namespace roadmap_layer;
  if (hidden.count(layer)) return false;
  const bool has = map != nullptr;
  if (layer == kMesh || layer == kDomain || layer == kText || layer == kLegend)
    return sceneSet || layer == kText;
  if (layer == kSpheres)
    return has && (stage == RoadmapStage::Spheres || stage == RoadmapStage::Visibility);
  if (layer == kFreeBalls)
    return has && (stage == RoadmapStage::Spheres || stage == RoadmapStage::Portals ||
                   stage == RoadmapStage::Graph);
  if (layer == kPortals) return has && stage == RoadmapStage::Portals;
  if (layer == kNodes || layer == kEdges) return has && stage == RoadmapStage::Graph;
  if (layer == kColorBar)
    return has && (stage == RoadmapStage::Spheres ||
                   (stage == RoadmapStage::Visibility && map->visibility.size() > 0));
  if (layer == kHighlight) return has && stage != RoadmapStage::Scene;
  return true;
}

void RoadmapView::Impl::applyVisibility() {
  using namespace roadmap_layer;
  meshActor->SetVisibility(wants(kMesh));
  domainActor->SetVisibility(wants(kDomain));
  sphereActor->SetVisibility(wants(kSpheres));
  freeActor->SetVisibility(wants(kFreeBalls));
  portalActor->SetVisibility(wants(kPortals));
  nodeActor->SetVisibility(wants(kNodes));
  edgeActor->SetVisibility(wants(kEdges));
  colorBar->SetVisibility(wants(kColorBar));
  legend->SetVisibility(wants(kLegend) && legend->GetNumberOfEntries() > 0);
  const bool text = wants(kText);
  title->SetVisibility(text);
  stepLabel->SetVisibility(text);
  counts->SetVisibility(text);
  const bool hl = wants(kHighlight);
  for (const std::string& n :
       {std::string("step"), std::string("step parent a"), std::string("step parent b"),
        std::string("step label"), std::string("selection"), std::string("selection label")})
    if (Layer* l = layers.find(n)) l->visible(n.rfind("selection", 0) == 0 || hl);
}

void RoadmapView::Impl::rankComponents() {
  componentRank.clear();
  componentSize.clear();
  if (!map) return;
  std::vector<std::size_t> size(map->componentCount, 0);
  for (std::uint32_t c : map->component)
    if (c < size.size()) ++size[c];
  std::vector<std::uint32_t> order(size.size());
  for (std::uint32_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
  componentRank.assign(size.size(), 0);
  for (std::uint32_t r = 0; r < order.size(); ++r) {
    componentRank[order[r]] = r;
    componentSize.push_back(size[order[r]]);
  }
}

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
      colorBar->SetLookupTable(visibilityTable);
      colorBar->SetTitle(("visibility from\nsphere " + std::to_string(source)).c_str());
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
    colorBar->SetLookupTable(radiusTable);
    colorBar->SetTitle("usable radius\n(m)");
  }
}

void RoadmapView::Impl::fillPortals(std::size_t count) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkDoubleArray> normal;
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  count = map ? std::min(count, map->portals.size()) : 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Disk& d = map->portals[i].disk;
    pts->InsertNextPoint(d.center.x, d.center.y, d.center.z);
    radius->InsertNextValue(d.radius);
    normal->InsertNextTuple3(d.normal.x, d.normal.y, d.normal.z);
  }
  portalData->Initialize();
  portalData->SetPoints(pts);
  portalData->GetPointData()->AddArray(radius);
  portalData->GetPointData()->AddArray(normal);
  portalData->Modified();
}

void RoadmapView::Impl::fillGraph(std::size_t edgeCount) {
  auto colorOf = [&](std::uint32_t portal, unsigned char out[3]) {
    const std::uint32_t c = portal < map->component.size() ? map->component[portal] : 0;
    const Color col = componentColor(c < componentRank.size() ? componentRank[c] : 0);
    out[0] = static_cast<unsigned char>(std::lround(col.r * 255));
    out[1] = static_cast<unsigned char>(std::lround(col.g * 255));
    out[2] = static_cast<unsigned char>(std::lround(col.b * 255));
  };
  vtkNew<vtkPoints> pts;
  vtkNew<vtkUnsignedCharArray> nodeRgb;
  nodeRgb->SetName("rgb");
  nodeRgb->SetNumberOfComponents(3);
  const std::size_t portals = map ? map->portals.size() : 0;
  for (std::size_t i = 0; i < portals; ++i) {
    const Vec3& c = map->portals[i].disk.center;
    pts->InsertNextPoint(c.x, c.y, c.z);
    unsigned char rgbv[3];
    colorOf(static_cast<std::uint32_t>(i), rgbv);
    nodeRgb->InsertNextTypedTuple(rgbv);
  }
  nodeData->Initialize();
  nodeData->SetPoints(pts);
  nodeData->GetPointData()->AddArray(nodeRgb);
  nodeData->Modified();
  nodeSource->SetRadius(glyphScale() * 0.9);

  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> edgeRgb;
  edgeRgb->SetName("rgb");
  edgeRgb->SetNumberOfComponents(3);
  edgeCount = map ? std::min(edgeCount, map->edges.size()) : 0;
  for (std::size_t i = 0; i < edgeCount; ++i) {
    const GraphEdge& e = map->edges[i];
    const vtkIdType ids[2] = {e.portalA, e.portalB};
    lines->InsertNextCell(2, ids);
    unsigned char rgbv[3];
    colorOf(e.portalA, rgbv);
    edgeRgb->InsertNextTypedTuple(rgbv);
  }
  edgeData->Initialize();
  edgeData->SetPoints(pts);
  edgeData->SetLines(lines);
  edgeData->GetCellData()->AddArray(edgeRgb);
  edgeData->Modified();
}

// The current step's record in yellow, and the user's selection in white.
void RoadmapView::Impl::rebuildHighlight() {
  layers.clear();
  layers.setGlyphScale(glyphScale());
  if (map) {
    const int s = step;
    switch (stage) {
      case RoadmapStage::Scene:
        break;
      case RoadmapStage::Spheres:
        if (s >= 1 && s <= static_cast<int>(map->spheres.size())) {
          const Ball& b = map->spheres[s - 1];
          layers.addBall("step", b, 24).color(palette::kHighlight).wireframe(true);
          layers.addLabel("step label", b.center + Vec3{0, b.radius, 0},
                          "sphere " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Portals:
        if (s >= 1 && s <= static_cast<int>(map->portals.size())) {
          const Portal& p = map->portals[s - 1];
          layers.addCircle("step", p.disk).color(palette::kHighlight);
          layers.addBall("step parent a", map->spheres[p.sphereA], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          layers.addBall("step parent b", map->spheres[p.sphereB], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          const Ball& a = map->spheres[p.sphereA];
          const Ball& b = map->spheres[p.sphereB];
          const double top = std::max(a.center.y + a.radius, b.center.y + b.radius);
          layers.addLabel("step label", {p.disk.center.x, top, p.disk.center.z},
                          "portal " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Graph:
        if (s >= 1 && s <= static_cast<int>(map->edges.size())) {
          const GraphEdge& e = map->edges[s - 1];
          const Vec3 ends[2] = {map->portals[e.portalA].disk.center,
                                map->portals[e.portalB].disk.center};
          layers.addSegments("step", ends, 2.0).color(palette::kHighlight);
          layers.addBall("step parent a", map->spheres[e.sphere], 20)
              .color(palette::kHighlight)
              .opacity(0.5)
              .wireframe(true);
          const Ball& parent = map->spheres[e.sphere];
          layers.addLabel("step label", parent.center + Vec3{0, parent.radius, 0},
                          "edge " + std::to_string(s - 1), palette::kHighlight);
        }
        break;
      case RoadmapStage::Visibility:
        if (s >= 0 && s < static_cast<int>(map->spheres.size())) {
          const Ball& b = map->spheres[s];
          layers.addBall("step", b, 24).color(palette::kFocus).wireframe(true);
          layers.addLabel("step label", b.center + Vec3{0, b.radius, 0},
                          "sphere " + std::to_string(s), palette::kFocus);
        }
        break;
    }

    // The picked element, in white.
    const RoadmapPick& p = selection;
    if (p.kind == RoadmapPick::Kind::Sphere && p.index < map->spheres.size()) {
      layers.addBall("selection", map->spheres[p.index], 24).color(palette::kFocus).wireframe(true);
    } else if (p.kind == RoadmapPick::Kind::Portal && p.index < map->portals.size()) {
      layers.addCircle("selection", map->portals[p.index].disk).color(palette::kFocus);
    } else if (p.kind == RoadmapPick::Kind::Edge && p.index < map->edges.size()) {
      const GraphEdge& e = map->edges[p.index];
      const Vec3 ends[2] = {map->portals[e.portalA].disk.center,
                            map->portals[e.portalB].disk.center};
      layers.addSegments("selection", ends, 2.0).color(palette::kFocus);
    }
  }
}

void RoadmapView::Impl::rebuildLegend() {
  struct Entry {
    std::string text;
    Color color;
  };
  std::vector<Entry> entries;
  if (sceneSet) {
    entries.push_back({"scene geometry", palette::kMesh});
    entries.push_back({"sampling domain", palette::kDomain});
  }
  if (map) {
    if (wants(roadmap_layer::kFreeBalls))
      entries.push_back(
          {"free balls (usable + camera radius " + fixed(map->cameraRadius, 2) + " m)",
           rgb(0x8C8C99)});
    switch (stage) {
      case RoadmapStage::Scene:
        break;
      case RoadmapStage::Spheres:
        entries.push_back({"usable balls (by radius)", plasma(0.6)});
        if (step > 0) entries.push_back({"sphere inserted at this step", palette::kHighlight});
        break;
      case RoadmapStage::Portals:
        entries.push_back({"portals", palette::kPortal});
        if (step > 0) entries.push_back({"this step's portal, parents", palette::kHighlight});
        break;
      case RoadmapStage::Graph: {
        const std::size_t shownComponents = std::min<std::size_t>(componentSize.size(), 4);
        for (std::size_t r = 0; r < shownComponents; ++r)
          entries.push_back({"component " + std::to_string(r + 1) + " (" +
                                 counted(componentSize[r], "node", "nodes") + ")",
                             componentColor(r)});
        if (componentSize.size() > shownComponents)
          entries.push_back(
              {counted(componentSize.size() - shownComponents, "more component", "more components"),
               componentColor(shownComponents)});
        if (step > 0) entries.push_back({"this step's edge, parent", palette::kHighlight});
        break;
      }
      case RoadmapStage::Visibility:
        entries.push_back({"source sphere", palette::kFocus});
        break;
    }
    if (selection.kind != RoadmapPick::Kind::None && stage != RoadmapStage::Visibility)
      entries.push_back({"picked", palette::kFocus});
  }
  vtkNew<vtkPlaneSource> square;
  square->Update();
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  legendChars = 0;
  for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
    double rgbv[3] = {entries[i].color.r, entries[i].color.g, entries[i].color.b};
    legend->SetEntry(i, square->GetOutput(), entries[i].text.c_str(), rgbv);
    legendChars = std::max(legendChars, entries[i].text.size());
  }
}

std::string RoadmapView::Impl::titleLine() const {
  if (!sceneSet) return "No scene: File > Open scene, or pick one in the Scenes menu";
  return sceneName + ": " + stageName(stage);
}

std::string RoadmapView::Impl::stepLine() const {
  if (!sceneSet) return "";
  if (!map) {
    return stage == RoadmapStage::Scene ? "step 0 of 0: the mesh and the sampling domain"
                                        : "no roadmap: set the parameters and press Build";
  }
  const std::string of = "step " + std::to_string(step) + " of " + std::to_string(lastStep());
  switch (stage) {
    case RoadmapStage::Scene:
      return of + ": the mesh and the sampling domain";
    case RoadmapStage::Spheres:
      if (step == 0) return of + ": no spheres yet";
      return of + ": sphere id " + std::to_string(step - 1) +
             " added (r = " + fixed(map->spheres[step - 1].radius) + " m), coverage estimate " +
             fixed(map->insertions.size() >= static_cast<std::size_t>(step)
                       ? static_cast<double>(map->insertions[step - 1].coverageEstimate)
                       : 0.0);
    case RoadmapStage::Portals:
      if (step == 0) return of + ": no portals yet";
      return of + ": portal id " + std::to_string(step - 1) +
             " added (r = " + fixed(map->portals[step - 1].disk.radius) + " m)";
    case RoadmapStage::Graph:
      if (step == 0) return of + ": nodes only";
      return of + ": edge id " + std::to_string(step - 1) + " added (length " +
             fixed(map->edges[step - 1].length) + " m)";
    case RoadmapStage::Visibility:
      if (map->spheres.empty()) return of + ": no spheres";
      if (map->visibility.size() != map->spheres.size())
        return of + ": no visibility table (built with K = 0)";
      return "step " + std::to_string(step) + " of " + std::to_string(lastStep()) +
             ": visibility from sphere " + std::to_string(step) +
             " (K = " + std::to_string(map->visibilityRays) + " rays per pair)";
  }
  return of;
}

std::string RoadmapView::Impl::countsLine() const {
  if (!sceneSet) return "";
  std::string s = std::to_string(triangleCount) + " triangles";
  if (map) {
    s += ", " + counted(map->spheres.size(), "sphere", "spheres") + ", " +
         counted(map->portals.size(), "portal", "portals") + "\n" +
         counted(map->edges.size(), "edge", "edges") + ", " +
         counted(map->componentCount, "component", "components") + ", coverage " +
         fixed(map->coverage);
  }
  return s;
}

void RoadmapView::Impl::rebuild() {
  step = std::clamp(step, 0, lastStep());
  const auto n = static_cast<std::size_t>(step);
  fillSpheres(stage == RoadmapStage::Visibility ? (map ? map->spheres.size() : 0)
                                                : (stage == RoadmapStage::Spheres ? n : 0),
              stage == RoadmapStage::Visibility);
  fillPortals(stage == RoadmapStage::Portals ? n : 0);
  fillGraph(stage == RoadmapStage::Graph ? n : 0);
  rebuildHighlight();
  rebuildLegend();
  title->SetInput(titleLine().c_str());
  stepLabel->SetInput(stepLine().c_str());
  counts->SetInput(countsLine().c_str());
  applyVisibility();
}

RoadmapView::RoadmapView() : impl_(std::make_unique<Impl>()) {
  impl_->rebuild();
}

RoadmapView::~RoadmapView() = default;

void RoadmapView::setScene(const TriangleMesh& mesh, const Aabb& domain, const std::string& name) {
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    pts->SetPoint(static_cast<vtkIdType>(i), v.x, v.y, v.z);
  }
  vtkNew<vtkCellArray> tris;
  tris->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()),
                      static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    tris->InsertNextCell(3, ids);
  }
  impl_->triangleCount = mesh.triangles.size();
  impl_->domain = domain.empty() ? mesh.bounds() : domain;
  vtkNew<vtkPolyData> full;
  full->SetPoints(pts);
  full->SetPolys(tris);
  impl_->meshData->Initialize();
  // A domain smaller than the scene: the mesh is cut a margin outside it, so the rest of
  // the scene does not crowd the picture.
  const Aabb bounds = mesh.bounds();
  const Aabb& dom = impl_->domain;
  const double margin = 0.08 * std::max({dom.size().x, dom.size().y, dom.size().z});
  const bool inside = bounds.lo.x >= dom.lo.x - margin && bounds.lo.y >= dom.lo.y - margin &&
                      bounds.lo.z >= dom.lo.z - margin && bounds.hi.x <= dom.hi.x + margin &&
                      bounds.hi.y <= dom.hi.y + margin && bounds.hi.z <= dom.hi.z + margin;
  if (inside || dom.empty()) {
    impl_->meshData->ShallowCopy(full);
  } else {
    vtkNew<vtkBox> box;
    box->SetBounds(dom.lo.x - margin, dom.hi.x + margin, dom.lo.y - margin, dom.hi.y + margin,
                   dom.lo.z - margin, dom.hi.z + margin);
    vtkNew<vtkClipPolyData> clip;
    clip->SetInputData(full);
    clip->SetClipFunction(box);
    clip->InsideOutOn();
    clip->Update();
    impl_->meshData->ShallowCopy(clip->GetOutput());
  }
  impl_->meshData->Modified();
  const Aabb& d = impl_->domain;
  if (!d.empty()) impl_->domainBox->SetBounds(d.lo.x, d.hi.x, d.lo.y, d.hi.y, d.lo.z, d.hi.z);
  impl_->sceneName = name;
  impl_->sceneSet = true;
  impl_->map.reset();
  impl_->componentRank.clear();
  impl_->componentSize.clear();
  impl_->selection = {};
  impl_->rebuild();
}

void RoadmapView::clearScene() {
  impl_->meshData->Initialize();
  impl_->sceneSet = false;
  impl_->map.reset();
  impl_->selection = {};
  impl_->rebuild();
}

bool RoadmapView::hasScene() const {
  return impl_->sceneSet;
}

void RoadmapView::setRoadmap(std::shared_ptr<const Roadmap> map) {
  impl_->map = std::move(map);
  impl_->selection = {};
  impl_->stageStep.clear();
  impl_->rankComponents();
  impl_->rebuild();
}

const Roadmap* RoadmapView::roadmap() const {
  return impl_->map.get();
}

void RoadmapView::setStage(RoadmapStage s) {
  if (impl_->stage == s) return;
  impl_->stageStep[impl_->stage] = impl_->step;
  impl_->stage = s;
  const auto it = impl_->stageStep.find(s);
  impl_->step = std::clamp(it != impl_->stageStep.end() ? it->second : impl_->lastStep(), 0,
                           impl_->lastStep());
  impl_->rebuild();
}

RoadmapStage RoadmapView::stage() const {
  return impl_->stage;
}

int RoadmapView::lastStep() const {
  return impl_->lastStep();
}

int RoadmapView::step() const {
  return impl_->step;
}

void RoadmapView::setStep(int step) {
  step = std::clamp(step, 0, impl_->lastStep());
  if (step == impl_->step) return;
  impl_->step = step;
  impl_->rebuild();
}

RoadmapView::Shown RoadmapView::shown() const {
  Shown s;
  const Impl& i = *impl_;
  if (!i.map) return s;
  const auto n = static_cast<std::size_t>(i.step);
  switch (i.stage) {
    case RoadmapStage::Scene:
      break;
    case RoadmapStage::Spheres:
      s.spheres = n;
      break;
    case RoadmapStage::Portals:
      s.portals = n;
      break;
    case RoadmapStage::Graph:
      s.edges = n;
      break;
    case RoadmapStage::Visibility:
      s.spheres = i.map->spheres.size();
      if (!i.map->spheres.empty()) s.visibilitySource = static_cast<std::uint32_t>(i.step);
      break;
  }
  return s;
}

std::string RoadmapView::titleText() const {
  return impl_->titleLine();
}
std::string RoadmapView::stepText() const {
  return impl_->stepLine();
}
std::string RoadmapView::countsText() const {
  return impl_->countsLine();
}

void RoadmapView::setSphereStyle(SphereStyle s) {
  impl_->sphereStyle = s;
  impl_->rebuild();
}

SphereStyle RoadmapView::sphereStyle() const {
  return impl_->sphereStyle;
}

void RoadmapView::setSphereRendering(SphereRendering r) {
  impl_->sphereRendering = r;
  impl_->rebuild();
}

std::string RoadmapView::sphereRenderingText() const {
  return impl_->spherePath;
}

void RoadmapView::setMeshWireframe(bool on) {
  impl_->meshActor->GetProperty()->SetEdgeVisibility(on);
}

void RoadmapView::setDepthPeeling(bool on) {
  impl_->scene->SetUseDepthPeeling(on);
  impl_->rebuild();  // the impostors' shaders depend on it
}

void RoadmapView::setLayerVisible(const std::string& layer, bool on) {
  if (on)
    impl_->hidden.erase(layer);
  else
    impl_->hidden.insert(layer);
  impl_->applyVisibility();
}

bool RoadmapView::layerVisible(const std::string& layer) const {
  return impl_->hidden.count(layer) == 0;
}

void RoadmapView::setSelection(const RoadmapPick& p) {
  impl_->selection = p;
  impl_->rebuildHighlight();
  impl_->rebuildLegend();
  impl_->applyVisibility();
}

const RoadmapPick& RoadmapView::selection() const {
  return impl_->selection;
}

void RoadmapView::resetCamera(double aspect) {
  const Aabb& d = impl_->domain;
  vtkCamera* cam = impl_->scene->GetActiveCamera();
  if (d.empty()) {
    impl_->scene->ResetCamera();
    return;
  }
  const Vec3 c = d.center();
  const double radius = std::max(length(d.size()) * 0.5, 1e-3);
  // From the south-west (-x, +z), high above (about 60 degrees): walls hide little.
  const Vec3 dir = normalized(Vec3{-0.5, 2.0, 1.0});
  const double angle = 30.0;
  const double halfV = angle * 0.5 * std::numbers::pi / 180.0;
  double dist = radius / std::sin(halfV);
  if (aspect < 1.0) dist /= aspect;
  dist *= 0.95;  // the box's corners may touch the frame
  const Vec3 pos = c + dir * dist;
  cam->SetViewAngle(angle);
  cam->SetFocalPoint(c.x, c.y, c.z);
  cam->SetPosition(pos.x, pos.y, pos.z);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->OrthogonalizeViewUp();
  impl_->scene->ResetCameraClippingRange();
}

void RoadmapView::setCamera(const Vec3& position, const Vec3& focalPoint, const Vec3& up) {
  vtkCamera* cam = impl_->scene->GetActiveCamera();
  cam->SetViewAngle(30.0);
  cam->SetPosition(position.x, position.y, position.z);
  cam->SetFocalPoint(focalPoint.x, focalPoint.y, focalPoint.z);
  cam->SetViewUp(up.x, up.y, up.z);
  cam->OrthogonalizeViewUp();
  impl_->scene->ResetCameraClippingRange();
}

RoadmapPick RoadmapView::pick(double x, double y) const {
  const Impl& i = *impl_;
  RoadmapPick best;
  if (!i.map || i.scene->GetRenderWindow() == nullptr) return best;
  vtkRenderer* ren = i.scene;

  // The pick ray through the pixel, from the near to the far clipping plane.
  auto unproject = [ren](double px, double py, double z) {
    ren->SetDisplayPoint(px, py, z);
    ren->DisplayToWorld();
    const double* w = ren->GetWorldPoint();
    return Vec3{w[0] / w[3], w[1] / w[3], w[2] / w[3]};
  };
  auto project = [ren](const Vec3& p, double& px, double& py) {
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* dsp = ren->GetDisplayPoint();
    px = dsp[0];
    py = dsp[1];
  };
  const Vec3 o = unproject(x, y, 0.0);
  const Vec3 far = unproject(x, y, 1.0);
  const double len = length(far - o);
  if (!(len > 0.0)) return best;
  const Vec3 dir = (far - o) / len;

  // The mesh in front hides what is behind it.
  double limit = len;
  if (i.meshActor->GetVisibility()) {
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.0005);
    picker->PickFromListOn();
    picker->AddPickList(i.meshActor);
    if (picker->Pick(x, y, 0.0, ren) && picker->GetCellId() >= 0) {
      const double* p = picker->GetPickPosition();
      limit = dot(Vec3{p[0], p[1], p[2]} - o, dir);
    }
  }
  double bestT = limit;
  const Shown s = shown();

  // Spheres: the first one the ray enters.
  if (i.sphereActor->GetVisibility()) {
    for (std::size_t k = 0; k < s.spheres; ++k)
      if (auto t = rayBall(o, dir, i.map->spheres[k]); t && *t < bestT) {
        bestT = *t;
        best = {RoadmapPick::Kind::Sphere, static_cast<std::uint32_t>(k), o + dir * *t};
      }
  }
  // Portals: the first disk the ray crosses.
  if (i.portalActor->GetVisibility()) {
    for (std::size_t k = 0; k < s.portals; ++k)
      if (auto t = rayDisk(o, dir, i.map->portals[k].disk); t && *t < bestT) {
        bestT = *t;
        best = {RoadmapPick::Kind::Portal, static_cast<std::uint32_t>(k), o + dir * *t};
      }
  }
  // Graph: nodes within 6 pixels, else edges within 4 pixels (closest on screen).
  if (i.edgeActor->GetVisibility() || i.nodeActor->GetVisibility()) {
    constexpr double kNodePx = 6.0, kEdgePx = 4.0;
    double bestPx = kNodePx;
    auto depthOk = [&](const Vec3& p) { return dot(p - o, dir) <= limit; };
    if (i.nodeActor->GetVisibility()) {
      for (std::size_t k = 0; k < i.map->portals.size(); ++k) {
        const Vec3& c = i.map->portals[k].disk.center;
        double px, py;
        project(c, px, py);
        const double dpx = std::hypot(px - x, py - y);
        if (dpx < bestPx && depthOk(c)) {
          bestPx = dpx;
          best = {RoadmapPick::Kind::Portal, static_cast<std::uint32_t>(k), c};
        }
      }
    }
    if (best.kind == RoadmapPick::Kind::None && i.edgeActor->GetVisibility()) {
      bestPx = kEdgePx;
      for (std::size_t k = 0; k < s.edges; ++k) {
        const GraphEdge& e = i.map->edges[k];
        const Vec3& a = i.map->portals[e.portalA].disk.center;
        const Vec3& b = i.map->portals[e.portalB].disk.center;
        double ax, ay, bx, by;
        project(a, ax, ay);
        project(b, bx, by);
        const double vx = bx - ax, vy = by - ay;
        const double l2 = vx * vx + vy * vy;
        const double u =
            l2 > 0.0 ? std::clamp(((x - ax) * vx + (y - ay) * vy) / l2, 0.0, 1.0) : 0.0;
        const double dpx = std::hypot(ax + u * vx - x, ay + u * vy - y);
        const Vec3 p = lerp(a, b, u);
        if (dpx < bestPx && depthOk(p)) {
          bestPx = dpx;
          best = {RoadmapPick::Kind::Edge, static_cast<std::uint32_t>(k), p};
        }
      }
    }
  }
  return best;
}

void RoadmapView::attach(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  window->AddRenderer(impl_->scene);
  window->AddRenderer(impl_->marker);
}

void RoadmapView::detach(vtkRenderWindow* window) {
  window->RemoveRenderer(impl_->scene);
  window->RemoveRenderer(impl_->marker);
}

vtkRenderer* RoadmapView::renderer() const {
  return impl_->scene;
}

std::string describePick(const Roadmap& map, const RoadmapPick& p) {
  std::ostringstream out;
  switch (p.kind) {
    case RoadmapPick::Kind::None:
      return {};
    case RoadmapPick::Kind::Sphere: {
      if (p.index >= map.spheres.size()) return {};
      const Ball& b = map.spheres[p.index];
      out << "sphere " << p.index << "\n"
          << "center " << vec(b.center) << "\n"
          << "radius " << fixed(b.radius, 3) << " m\n";
      if (p.index < map.insertions.size()) {
        const SphereInsertion& in = map.insertions[p.index];
        out << "inserted at step " << p.index + 1 << " (candidate " << in.candidate << ", "
            << in.rejectedBefore << " rejected before; coverage estimate "
            << fixed(static_cast<double>(in.coverageEstimate), 3) << ")\n";
      }
      std::size_t portals = 0;
      for (const Portal& q : map.portals)
        if (q.sphereA == p.index || q.sphereB == p.index) ++portals;
      out << "portals on it: " << portals << "\n";
      const std::uint32_t n = map.visibility.size();
      if (n == map.spheres.size() && n > 1) {
        double sum = 0.0, lo = 1.0, hi = 0.0;
        std::size_t zero = 0, full = 0;
        for (std::uint32_t j = 0; j < n; ++j) {
          if (j == p.index) continue;
          const double v = map.visibility.get(p.index, j);
          sum += v;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          zero += v == 0.0;
          full += v == 1.0;
        }
        out << "visibility row (" << n - 1 << " other spheres): mean " << fixed(sum / (n - 1), 3)
            << ", min " << fixed(lo, 3) << ", max " << fixed(hi, 3) << "\n"
            << "  fully hidden " << zero << ", fully visible " << full << "\n";
        // The table's blocks (docs/visibility.md): this sphere's cluster of 16 against each
        // cluster, stored as one value (all hidden or all visible) or pair by pair.
        const VisibilityTable& t = map.visibility;
        const std::uint32_t c = t.position(p.index) / VisibilityTable::kCluster;
        std::size_t hidden = 0, visible = 0, mixed = 0;
        for (std::uint32_t other = 0; other < t.clusterCount(); ++other) {
          const std::uint32_t e = t.entries()[t.blockIndex(std::min(other, c), std::max(other, c))];
          if (!(e & VisibilityTable::kUniform))
            ++mixed;
          else if ((e & 0xffu) == 0)
            ++hidden;
          else if ((e & 0xffu) == 255)
            ++visible;
          else
            ++mixed;
        }
        out << "table cluster " << c << " (" << t.clusterCount() << " clusters of "
            << VisibilityTable::kCluster << "): its blocks " << hidden << " all hidden, " << visible
            << " all visible, " << mixed << " pair by pair\n";
      } else {
        out << "no visibility table\n";
      }
      break;
    }
    case RoadmapPick::Kind::Portal: {
      if (p.index >= map.portals.size()) return {};
      const Portal& q = map.portals[p.index];
      out << "portal " << p.index << "\n"
          << "parents: spheres " << q.sphereA << " and " << q.sphereB << "\n"
          << "center " << vec(q.disk.center) << "\n"
          << "normal " << vec(q.disk.normal) << "\n"
          << "radius " << fixed(q.disk.radius, 3) << " m\n";
      if (p.index < map.component.size()) out << "component " << map.component[p.index] << "\n";
      std::size_t degree = 0;
      for (const GraphEdge& e : map.edges)
        if (e.portalA == p.index || e.portalB == p.index) ++degree;
      out << "graph degree " << degree << "\n";
      if (map.visibility.size() == map.spheres.size() && map.spheres.size() > 1)
        out << "V between its parents " << fixed(map.visibility.get(q.sphereA, q.sphereB), 3)
            << "\n";
      break;
    }
    case RoadmapPick::Kind::Edge: {
      if (p.index >= map.edges.size()) return {};
      const GraphEdge& e = map.edges[p.index];
      out << "edge " << p.index << "\n"
          << "portals " << e.portalA << " and " << e.portalB << "\n"
          << "parent sphere " << e.sphere << "\n"
          << "length " << fixed(e.length, 3) << " m\n";
      if (e.portalA < map.component.size()) out << "component " << map.component[e.portalA] << "\n";
      break;
    }
  }
  return out.str();
}

}  // namespace vtp
