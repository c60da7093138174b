// The camera stage (SPEC 7 `camera`): the trajectory, frame N's camera and view direction,
// the obstacles at the frame's time for a flight, and the second view (what the camera sees).
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <optional>

#include "../view_text.h"
#include "plan_view_impl.h"
#include "view_frustum.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

void PlanView::Impl::drawCamera() {
  const auto& frames = plan->cameraFrames();
  const bool flight = !plan->flightFrames.empty();
  cameraView->SetDraw(!frames.empty());
  // White, the path the camera follows (grey, it was lost on the grey floor).
  drawPolyline("smoothed path", plan->smoothed.points, kPath, 0.8);
  entries.push_back({"smoothed path", kPath});
  if (frames.empty()) {
    stepLine = "no frames";
    return;
  }
  std::vector<Vec3> traj;
  for (const auto& f : frames)
    traj.push_back(f.position);
  drawPolyline("trajectory", traj, kTrajectory, 1.4);
  const auto& f = frames[static_cast<std::size_t>(std::clamp(step, 0, lastStep()))];
  const Vec3 cam[1] = {f.position};
  layers.addPoints("camera", cam, 2.0).color(palette::kHighlight);
  const Vec3 dir = f.lookAt - f.position;
  const double len = std::min(length(dir), scale() * 25.0);
  const Vec3 tip = length(dir) > 0.0 ? f.position + dir * (len / length(dir)) : f.position;
  const Vec3 view[2] = {f.position, tip};
  layers.addSegments("view direction", view, 2.0).color(palette::kHighlight);
  // The rest of the way to the focus, where the view line stops short of it.
  const bool beyond = distance(tip, f.lookAt) > 1e-9;
  const Vec3 sight[2] = {tip, f.lookAt};
  if (beyond) layers.addSegments("line of sight", sight, 0.5).color(kFocusMark);
  // The view frustum of the inset (the same eye as below: 60 degrees vertical, up +y, the
  // inset's aspect), cut at the view line's length: what the camera view shows.
  const bool framed = addViewFrustum(f.position, f.lookAt, len);
  entries.push_back({"camera trajectory", kTrajectory});
  entries.push_back({framed ? "camera, view direction and frustum" : "camera, view direction",
                     palette::kHighlight});
  // Listed on every frame of a flight that draws it on some (the legend had gained and lost
  // the row from frame to frame, and jumped in size: a new user's trial).
  const bool anyBeyond = std::any_of(frames.begin(), frames.end(), [&](const CameraFrame& g) {
    return length(g.lookAt - g.position) > scale() * 25.0 + 1e-9;
  });
  if (beyond || anyBeyond) entries.push_back({"line of sight (on to the focus)", kFocusMark});
  timelineOn = true;
  entries.push_back({"timeline: focus visible", kTimelineSeen});
  entries.push_back({"timeline: focus hidden", kTimelineHidden});
  stepLine = "frame " + std::to_string(step) + " of " + std::to_string(frames.size() - 1) +
             ": t = " + fixed(f.t) + " s";
  if (flight) {
    // The moving obstacles where they are at the frame's time.
    const std::vector<Ball> now = obstaclesAt(plan->obstacles, f.t);
    const bool apart = now.size() <= kObstaclesDrawnApart;
    if (!apart) layers.addBalls("obstacles at t", now).color(palette::kHit).opacity(0.7);
    for (std::size_t k = 0; k < now.size() && k < kObstaclesDrawnApart; ++k) {
      if (apart)
        layers.addBall("obstacle " + std::to_string(k) + " at t", now[k], 32)
            .color(palette::kHit)
            .opacity(0.7);
      // Named too: the copy at time 0 carries "O0", this one moved on from it.
      if (k < plan->query.obstacles.size() &&
          distance(now[k].center, plan->query.obstacles[k].center) > now[k].radius)
        layers.addLabel("obstacle label " + std::to_string(k) + " at t",
                        now[k].center + Vec3{0, now[k].radius, 0},
                        "O" + std::to_string(k) + " at " + fixed(f.t, 1) + " s", palette::kHit);
    }
    entries.push_back({"obstacles at this frame's time", palette::kHit});
    stepLine += "  (flight: " + counted(plan->flightReplans, "replan", "replans") + ", " +
                std::to_string(plan->flightFailedReplans) + " failed";
    if (plan->flightCameraReplans > 0)
      stepLine += ", " + std::to_string(plan->flightCameraReplans) + " from the camera";
    stepLine += ")";
  }
  // The second view: every 3D actor of the scene seen from the frame's camera.
  cameraView->RemoveAllViewProps();
  // (GetViewProps, not GetActors: that one updates billboard labels, which needs a window.)
  // The camera's own marks (its point, view line, trajectory) would sit in its eye.
  std::vector<vtkProp*> own;
  // The start and goal marks too (the camera starts inside the one and ends inside the other:
  // the first and last frames showed a grey wash), and the focus's ball, which filled the
  // view near the focus: a mark of fixed size in pixels stands for it (below).
  std::vector<std::string> ownNames = {
      "camera",     "view direction", "line of sight",  "view frustum", "view frustum faces",
      "trajectory", "smoothed path",  "start and goal", "focus",        "focus cross"};
  // In a flight the camera sees the obstacles where they are at the frame's time only, not
  // also where they were at time 0.
  if (flight) {
    ownNames.push_back("obstacles");
    ownNames.push_back("obstacles inflated");
    for (std::size_t k = 0; k < plan->query.obstacles.size() && k < kObstaclesDrawnApart; ++k)
      for (const char* part : {"", " inflated"})
        ownNames.push_back("obstacle " + std::to_string(k) + part);
  }
  for (const std::string& n : ownNames)
    if (Layer* l = layers.find(n))
      for (const auto& p : l->props())
        own.push_back(p.Get());
  vtkPropCollection* props = base.renderer()->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp())
    if (auto* a = vtkActor::SafeDownCast(p);
        a != nullptr && a->GetVisibility() && std::find(own.begin(), own.end(), p) == own.end())
      cameraView->AddActor(a);
  const std::size_t fi = static_cast<std::size_t>(std::clamp(step, 0, lastStep()));
  const bool seen = fi < plan->frameFocusVisible.size() && plan->frameFocusVisible[fi] != 0;
  insetText->SetInput(seen ? "camera view: focus visible" : "camera view: focus hidden");
  const Color c = seen ? kFree : kBlocked;
  insetText->GetTextProperty()->SetColor(c.r, c.g, c.b);
  cameraView->AddViewProp(focusMarkOf(plan->query.focus));
  cameraView->AddViewProp(insetText);
  cameraView->AddViewProp(insetFrame);
  vtkCamera* eye = cameraView->GetActiveCamera();
  eye->SetPosition(f.position.x, f.position.y, f.position.z);
  eye->SetFocalPoint(f.lookAt.x, f.lookAt.y, f.lookAt.z);
  eye->SetViewUp(0.0, 1.0, 0.0);
  eye->SetViewAngle(kCameraViewAngle);
  const double far = map() ? distance(map()->domain.lo, map()->domain.hi) * 2.0 : 100.0;
  // (The near plane in the scene's unit: 2 cm fixed clipped a house scaled by 0.001 whole.)
  eye->SetClippingRange(std::max(plan->query.cameraRadius * 0.5, 0.02 * plan->lengthUnit), far);
  captionLine = std::string("focus ") + (seen ? "visible" : "hidden") +
                " from the camera at frame " + std::to_string(fi);
  // A camera that ends short of the goal says so, as `vtp plan` does (the picture of the
  // last frame showed a camera halfway, and nothing said it never arrived).
  const double away = distance(frames.back().position, plan->query.goal);
  if (away > std::max(plan->query.cameraRadius, 1e-9 * plan->lengthUnit))
    stepLine += "  (the camera ends " + fixed(away, lengthDecimals(2, plan->lengthUnit)) + " " +
                lengthUnitName(plan->lengthUnit) + " from the goal, not at it)";
}

// A point drawn the same size in pixels however near the camera is: the focus in the
// camera's own view.
vtkSmartPointer<vtkActor> PlanView::Impl::focusMarkOf(const Vec3& p) {
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkCellArray> verts;
  const vtkIdType id = 0;
  verts->InsertNextCell(1, &id);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(kFocusMark.r, kFocusMark.g, kFocusMark.b);
  actor->GetProperty()->SetPointSize(9.0);
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->LightingOff();
  return actor;
}

bool PlanView::Impl::addViewFrustum(const Vec3& eye, const Vec3& at, double depth) {
  // The inset fills the same fraction of the window's width and height: the window's aspect.
  double aspect = 4.0 / 3.0;
  if (vtkRenderWindow* w = base.renderer()->GetRenderWindow()) {
    const int* size = w->GetSize();
    if (size[0] > 0 && size[1] > 0) aspect = static_cast<double>(size[0]) / size[1];
  }
  const std::optional<ViewFrustum> f = viewFrustum(eye, at, depth, kCameraViewAngle, aspect);
  if (!f) return false;
  std::vector<Vec3> edges;
  for (std::size_t k = 0; k < 4; ++k) {
    edges.insert(edges.end(), {f->eye, f->corners[k]});
    edges.insert(edges.end(), {f->corners[k], f->corners[(k + 1) % 4]});
  }
  layers.addSegments("view frustum", edges, 0.8).color(palette::kHighlight);
  HullMesh pyramid;
  pyramid.vertices = {f->eye, f->corners[0], f->corners[1], f->corners[2], f->corners[3]};
  pyramid.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3}, {1, 3, 4}};
  layers.addHull("view frustum faces", pyramid).color(palette::kHighlight).opacity(0.12);
  return true;
}

void PlanView::attachCameraView(vtkRenderWindow* window) {
  if (!window->HasRenderer(impl_->cameraView)) window->AddRenderer(impl_->cameraView);
}

void PlanView::detachCameraView(vtkRenderWindow* window) {
  if (window->HasRenderer(impl_->cameraView)) window->RemoveRenderer(impl_->cameraView);
}

}  // namespace vtp
