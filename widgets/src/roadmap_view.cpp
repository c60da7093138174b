#include "vtp/widgets/roadmap_view.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkClipPolyData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "roadmap/roadmap_view_impl.h"
#include "view_text.h"
#include "vtp/widgets/view_style.h"

// RoadmapView's API; its drawing is in roadmap/ (roadmap_view_impl.h lists the files).

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;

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
  // the scene does not crowd the picture; and at the domain's top (y), so that a ceiling or
  // a roof above the space the camera may use does not hide the roadmap from above (the
  // pillars hall showed its ceiling slab and nothing else).
  const Aabb bounds = mesh.bounds();
  const Aabb& dom = impl_->domain;
  const double margin = 0.08 * std::max({dom.size().x, dom.size().y, dom.size().z});
  const bool inside = bounds.lo.x >= dom.lo.x - margin && bounds.lo.y >= dom.lo.y - margin &&
                      bounds.lo.z >= dom.lo.z - margin && bounds.hi.x <= dom.hi.x + margin &&
                      bounds.hi.z <= dom.hi.z + margin;
  impl_->cutAtTop = !dom.empty() && bounds.hi.y > dom.hi.y;
  if ((inside && !impl_->cutAtTop) || dom.empty()) {
    impl_->meshData->ShallowCopy(full);
  } else {
    // Just below the top: a ceiling's underside lying in it goes too.
    const double top = impl_->cutAtTop ? dom.hi.y - 1e-4 * dom.size().y : dom.hi.y + margin;
    // One plane at a time: a clip interpolates its function linearly along each edge, which
    // is exact for a plane, while a box's distance is not linear: a floor triangle larger than
    // the box, all its corners outside it, was dropped whole (holes in maze-plan's floor).
    const double lo[3] = {dom.lo.x - margin, dom.lo.y - margin, dom.lo.z - margin};
    const double hi[3] = {dom.hi.x + margin, top, dom.hi.z + margin};
    vtkSmartPointer<vtkPolyData> cut = full.Get();
    for (int axis = 0; axis < 3; ++axis)
      for (const int side : {1, -1}) {
        vtkNew<vtkPlane> plane;
        double origin[3] = {0.0, 0.0, 0.0}, normal[3] = {0.0, 0.0, 0.0};
        origin[axis] = side > 0 ? lo[axis] : hi[axis];
        normal[axis] = side;  // kept: the side the normal points to
        plane->SetOrigin(origin);
        plane->SetNormal(normal);
        vtkNew<vtkClipPolyData> clip;
        clip->SetInputData(cut);
        clip->SetClipFunction(plane);
        clip->Update();
        cut = clip->GetOutput();
      }
    impl_->meshData->ShallowCopy(cut);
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

void RoadmapView::setLengthUnit(double unit) {
  if (impl_->lengthUnit == unit) return;
  impl_->lengthUnit = unit;
  impl_->rebuild();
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
      if (i.blockActor->GetVisibility() && i.blocks.cluster) {
        s.sourceCluster = i.blocks.cluster;
        s.blocksHidden = i.blocks.counts.hidden;
        s.blocksVisible = i.blocks.counts.visible;
        s.blocksOtherUniform = i.blocks.counts.otherUniform;
        s.blocksMixed = i.blocks.counts.stored;
      }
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
  impl_->meshBackActor->GetProperty()->SetEdgeVisibility(on);
}

void RoadmapView::setDepthPeeling(bool on) {
  impl_->scene->SetUseDepthPeeling(on);
  impl_->rebuild();  // the impostors' shaders depend on it
}

void RoadmapView::setLayerVisible(const std::string& layer, bool on) {
  if (on) {
    impl_->hidden.erase(layer);
    impl_->shownByUser.insert(layer);
  } else {
    impl_->hidden.insert(layer);
    impl_->shownByUser.erase(layer);
  }
  impl_->rebuildLegend();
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

namespace {

// The domain's box as the camera projects it, in pixels of a w x h view.
void projectedBox(vtkCamera& cam, const Aabb& d, double aspect, double w, double h, double box[4]) {
  vtkMatrix4x4* m = cam.GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  box[0] = box[2] = std::numeric_limits<double>::infinity();
  box[1] = box[3] = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const double p[4] = {c & 1 ? d.hi.x : d.lo.x, c & 2 ? d.hi.y : d.lo.y, c & 4 ? d.hi.z : d.lo.z,
                         1.0};
    double q[4];
    m->MultiplyPoint(p, q);
    if (!(q[3] > 0.0)) continue;  // behind the camera
    const double x = (q[0] / q[3] + 1.0) * 0.5 * w, y = (q[1] / q[3] + 1.0) * 0.5 * h;
    box[0] = std::min(box[0], x);
    box[1] = std::max(box[1], x);
    box[2] = std::min(box[2], y);
    box[3] = std::max(box[3], y);
  }
}

}  // namespace

// The free part of the view: below the three text lines at the top left, left of the legend
// and colour bar column at the right (the widest legend of the stages, 36 characters), above
// a bottom margin for the caption lines; sizes as the overlay layout computes them
// (roadmap_setup.cpp, plan_overlay.cpp). Zoom scales the projection about the view's centre,
// the window centre shifts it: the box's centre goes to the free part's centre.
void RoadmapView::fitDomainIntoFreeArea(vtkCamera& cam, const Aabb& d, double aspect, int widthPx) {
  const double w = widthPx > 0 ? widthPx : 800.0, h = w / std::max(aspect, 1e-3);
  namespace layout = view_text::layout;
  const double k = view_text::textScale(w, h);
  const double margin = layout::kMargin * k;
  const double column = layout::legendWidth(layout::kWidestLegendChars, k) + 2.0 * margin;
  const double textBlock =
      (layout::kTextLines[0] + layout::kTextLines[1] + layout::kTextLines[2]) * k;
  const double free[4] = {margin, w - column, 0.06 * h, h - textBlock - 2.0 * margin};
  // Too narrow for a column beside the scene: the legend goes below the text block anyway.
  if (free[1] - free[0] < 0.45 * w || free[3] - free[2] < 0.5 * h) return;
  double box[4];
  projectedBox(cam, d, aspect, w, h, box);
  if (!(box[1] > box[0]) || !(box[3] > box[2])) return;
  const double s =
      std::min((free[1] - free[0]) / (box[1] - box[0]), (free[3] - free[2]) / (box[3] - box[2]));
  cam.Zoom(s);
  projectedBox(cam, d, aspect, w, h, box);
  // Window centre (cx, cy) moves the image by (-cx, -cy) in normalized coordinates.
  const double dx = 0.5 * (free[0] + free[1]) - 0.5 * (box[0] + box[1]);
  const double dy = 0.5 * (free[2] + free[3]) - 0.5 * (box[2] + box[3]);
  cam.SetWindowCenter(-2.0 * dx / w, -2.0 * dy / h);
}

void RoadmapView::resetCamera(double aspect, int widthPx) {
  const Aabb& d = impl_->domain;
  vtkCamera* cam = impl_->scene->GetActiveCamera();
  impl_->explicitView = false;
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
  cam->SetWindowCenter(0.0, 0.0);
  fitDomainIntoFreeArea(*cam, d, aspect, widthPx > 0 ? widthPx : impl_->scene->GetSize()[0]);
  impl_->scene->ResetCameraClippingRange();
}

void RoadmapView::setCamera(const Vec3& position, const Vec3& focalPoint, const Vec3& up) {
  vtkCamera* cam = impl_->scene->GetActiveCamera();
  impl_->explicitView = true;
  cam->SetViewAngle(30.0);
  cam->SetWindowCenter(0.0, 0.0);
  cam->SetPosition(position.x, position.y, position.z);
  cam->SetFocalPoint(focalPoint.x, focalPoint.y, focalPoint.z);
  // An up along the view direction (a view straight down with the default up +y) leaves
  // the roll undefined and VTK's view matrix degenerate: the world axis most perpendicular
  // to the direction takes its place (a top view then has -z up).
  Vec3 u = up;
  const Vec3 dir = focalPoint - position;
  if (!(length(cross(dir, u)) > 1e-9 * length(dir) * length(u))) {
    const Vec3 axes[3] = {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}};
    u = axes[0];
    for (const Vec3& a : axes)
      if (std::abs(dot(a, dir)) < std::abs(dot(u, dir))) u = a;
  }
  cam->SetViewUp(u.x, u.y, u.z);
  cam->OrthogonalizeViewUp();
  impl_->scene->ResetCameraClippingRange();
}

void RoadmapView::attach(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  window->AddRenderer(impl_->scene);
  window->AddRenderer(impl_->labels);
  window->AddRenderer(impl_->marker);
}

void RoadmapView::detach(vtkRenderWindow* window) {
  window->RemoveRenderer(impl_->scene);
  window->RemoveRenderer(impl_->labels);
  window->RemoveRenderer(impl_->marker);
}

vtkRenderer* RoadmapView::renderer() const {
  return impl_->scene;
}

vtkRenderer* RoadmapView::labelRenderer() const {
  return impl_->labels;
}

}  // namespace vtp
