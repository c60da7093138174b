#include "vtp/widgets/predicate_view.h"

#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "label_placement.h"
#include "view_overlay.h"
#include "view_text.h"
#include "vtp/geometry/ccc.h"
#include "vtp/geometry/oblique_cone.h"
#include "vtp/widgets/layers.h"
#include "vtp/widgets/verdict_text.h"

namespace vtp {
namespace {

constexpr double kRegionOpacity = 0.38;
constexpr double kBallOpacity = 0.6;

void styleText(vtkTextProperty* tp, int size, const Color& c, bool mono) {
  tp->SetFontSize(size);
  tp->SetColor(c.r, c.g, c.b);
  tp->SetShadow(true);
  if (mono)
    tp->SetFontFamilyToCourier();
  else
    tp->SetFontFamilyToArial();
}

// A bounding ball of a set of balls (not minimal; center of the bounding box).
Ball enclose(const std::vector<Ball>& balls) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Ball& b : balls) {
    lo = {std::min(lo.x, b.center.x - b.radius), std::min(lo.y, b.center.y - b.radius),
          std::min(lo.z, b.center.z - b.radius)};
    hi = {std::max(hi.x, b.center.x + b.radius), std::max(hi.y, b.center.y + b.radius),
          std::max(hi.z, b.center.z + b.radius)};
  }
  const Vec3 c = (lo + hi) * 0.5;
  double r = 0.0;
  for (const Ball& b : balls)
    r = std::max(r, distance(c, b.center) + b.radius);
  return {c, std::max(r, 1e-3)};
}

// A point on the rim of d, on the side of the view's "up" where labels go.
Vec3 rimPoint(const Disk& d, const Vec3& toward) {
  Vec3 t = toward - d.normal * dot(d.normal, toward);
  if (length(t) < 1e-12) t = anyPerpendicular(d.normal);
  return d.center + normalized(t) * d.radius;
}

}  // namespace

struct PredicateView::Impl {
  vtkNew<vtkRenderer> scene;
  vtkNew<vtkRenderer> marker;
  vtkNew<vtkRenderer> labels;  // labels on top (Layers::setLabelRenderer), the scene's camera
  vtkNew<vtkAxesActor> axes;
  ViewOverlay overlay;  // title and step line, the verdicts as its caption, the legend
  vtkNew<vtkCallbackCommand> syncMarker;
  Layers layers{scene};
  PredicateCase theCase;
  PredicateResult result;
  ThesisTrace trace;
  int step = 0;
  bool showLegend = true;
  bool showCaption = true;

  Impl();
  void rebuild();
  void rebuildConnection(const Vec3& up);
  void rebuildStep();
  void rebuildText();
  void rebuildLegend();
  Ball extent() const;
  static void onSceneStart(vtkObject*, unsigned long, void* self, void*);
};

PredicateView::Impl::Impl() {
  scene->SetBackground(palette::kBackgroundBottom.r, palette::kBackgroundBottom.g,
                       palette::kBackgroundBottom.b);
  scene->SetBackground2(palette::kBackgroundTop.r, palette::kBackgroundTop.g,
                        palette::kBackgroundTop.b);
  scene->GradientBackgroundOn();
  scene->SetUseDepthPeeling(false);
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

  // Axes marker in the lower right corner, following the scene camera's orientation.
  marker->SetViewport(0.86, 0.0, 1.0, 0.18);
  marker->SetLayer(1);
  marker->InteractiveOff();
  marker->AddViewProp(axes);
  axes->SetShaftTypeToCylinder();
  axes->SetTotalLength(1.0, 1.0, 1.0);
  axes->SetCylinderRadius(0.03);
  axes->SetConeRadius(0.12);
  for (vtkCaptionActor2D* c : {axes->GetXAxisCaptionActor2D(), axes->GetYAxisCaptionActor2D(),
                               axes->GetZAxisCaptionActor2D()}) {
    styleText(c->GetCaptionTextProperty(), 14, palette::kText, false);
    c->GetTextActor()->SetTextScaleModeToNone();
  }
  syncMarker->SetCallback(&Impl::onSceneStart);
  syncMarker->SetClientData(this);
  scene->AddObserver(vtkCommand::StartEvent, syncMarker);

  // Title and step line at the top left, verdicts at the bottom left (bold), the legend at
  // the right; no counts, no colour bar.
  overlay.attach(scene);
  overlay.caption->GetTextProperty()->SetFontFamilyToCourier();  // the verdicts in columns
  overlay.caption->GetTextProperty()->SetBold(true);
  overlay.counts->SetVisibility(false);
  overlay.colorBar->SetVisibility(false);
}

void PredicateView::Impl::onSceneStart(vtkObject*, unsigned long, void* self, void*) {
  auto* impl = static_cast<Impl*>(self);
  view_text::syncMarkerCamera(impl->scene, impl->marker);
  view_text::applyBackground(impl->scene);

  ViewOverlay::Frame frame;
  frame.scene = outline(impl->scene, impl->extent());
  impl->overlay.layout(impl->scene, frame);
}

// Everything the view must keep in frame: the volume, the ball, the focus.
Ball PredicateView::Impl::extent() const {
  std::vector<Ball> parts;
  const PredicateCase& c = theCase;
  if (c.kind == CaseKind::SegmentFrustum) {
    parts.push_back({c.pointA, 0.0});
    parts.push_back({c.pointB, 0.0});
    for (const Ball& b : c.balls)
      parts.push_back(b);
  } else {
    parts.push_back(boundingBall(connectionOf(c)));
    parts.push_back(c.ball);
  }
  if (c.focus) parts.push_back({*c.focus, 0.0});
  return enclose(parts);
}

void PredicateView::Impl::rebuild() {
  layers.clear();
  const Ball ext = extent();
  layers.setGlyphScale(ext.radius * 0.035);
  const Vec3 up{0.0, 0.0, 1.0};
  rebuildConnection(up);
  rebuildStep();
  rebuildText();
  rebuildLegend();
}

void PredicateView::Impl::rebuildConnection(const Vec3& up) {
  const PredicateCase& c = theCase;
  const Ball ext = extent();
  auto addRegion = [&](int k, const HullMesh& mesh) {
    layers.addHull("region " + std::to_string(k), mesh)
        .color(palette::kRegion[k])
        .opacity(kRegionOpacity)
        .specular(0.25);
  };

  switch (c.kind) {
    case CaseKind::CircleCircle: {
      const Ccc ccc{c.diskA, c.diskB};
      for (const RegionMesh& r : cccRegionMeshes(ccc))
        addRegion(r.region, r.mesh);
      layers.addDisk("disk A", c.diskA).color(palette::kDisk);
      layers.addDisk("disk B", c.diskB).color(palette::kDisk);
      layers.addLabel("label A", rimPoint(c.diskA, up), "D1");
      layers.addLabel("label B", rimPoint(c.diskB, up), "D2");
      const Vec3 axis[2] = {c.diskA.center, c.diskB.center};
      layers.addSegments("axis", axis, 0.8).color(palette::kSegment);
      layers.addPoints("centers", axis, 0.7).color(palette::kSegment);
      break;
    }
    case CaseKind::PointCircle: {
      addRegion(1, hullOfPieces(ClippedDisk::point(c.pointA), ClippedDisk::whole(c.diskB)));
      layers.addDisk("disk B", c.diskB).color(palette::kDisk);
      layers.addPoints("apex", std::span<const Vec3>(&c.pointA, 1), 1.2).color(palette::kDisk);
      layers.addLabel("label A", c.pointA, "p");
      layers.addLabel("label B", rimPoint(c.diskB, up), "D");
      const Vec3 axis[2] = {c.pointA, c.diskB.center};
      layers.addSegments("axis", axis, 0.8).color(palette::kSegment);
      break;
    }
    case CaseKind::PointPoint: {
      const Vec3 ends[2] = {c.pointA, c.pointB};
      layers.addSegments("region 1", ends, 2.5).color(palette::kRegion[1]);
      layers.addPoints("ends", ends, 1.2).color(palette::kDisk);
      layers.addLabel("label A", c.pointA, "a");
      layers.addLabel("label B", c.pointB, "b");
      break;
    }
    case CaseKind::SegmentFrustum: {
      const Vec3 ends[2] = {c.pointA, c.pointB};
      layers.addSegments("segment", ends, 1.2).color(palette::kSegment);
      layers.addPoints("ends", ends, 1.2).color(palette::kDisk);
      layers.addLabel("label A", c.pointA, "a");
      layers.addLabel("label B", c.pointB, "b");
      std::vector<Vec3> covered;
      for (const auto& i : result.covered.intervals) {
        covered.push_back(lerp(c.pointA, c.pointB, i.t0));
        covered.push_back(lerp(c.pointA, c.pointB, i.t1));
      }
      if (!covered.empty()) layers.addSegments("covered", covered, 2.2).color(palette::kCovered);
      if (c.focus) {
        const double far = distance(*c.focus, ext.center) + ext.radius;
        for (std::size_t i = 0; i < c.balls.size(); ++i) {
          const std::string n = std::to_string(i + 1);
          layers.addBall("ball " + n, c.balls[i])
              .color(palette::kBall)
              .opacity(kBallOpacity)
              .specular(0.4);
          if (auto s = makeShadowFrustum(*c.focus, c.balls[i]))
            layers.addFrustum("frustum " + n, *s, far).color(palette::kFrustum).opacity(0.28);
        }
      }
      break;
    }
  }

  if (c.kind != CaseKind::SegmentFrustum) {
    layers.addBall("ball", c.ball).color(palette::kBall).opacity(kBallOpacity).specular(0.4);
    // Named on top: behind a disk and inside a translucent region the ball's colour is lost.
    layers.addLabel("label ball", c.ball.center + up * c.ball.radius, "ball", palette::kBall);
    if (c.parent)
      layers.addBall("parent", *c.parent, 28).color(palette::kParent).opacity(0.1).wireframe(true);
    if (c.focus) {
      const double far = distance(*c.focus, ext.center) + ext.radius;
      if (auto s = makeShadowFrustum(*c.focus, c.ball))
        layers.addFrustum("frustum", *s, far).color(palette::kFrustum).opacity(0.28);
    }
  }
  if (c.focus) {
    layers.addPoints("focus", std::span<const Vec3>(&*c.focus, 1), 1.4).color(palette::kFocus);
    layers.addLabel("label focus", *c.focus, "f");
  }
}

// What the highlighted thesis step computed, in yellow; earlier steps' points muted.
void PredicateView::Impl::rebuildStep() {
  if (step <= 0 || step > static_cast<int>(trace.size())) return;
  std::vector<Vec3> past;
  for (int i = 0; i + 1 < step; ++i)
    past.insert(past.end(), trace[i].points.begin(), trace[i].points.end());
  if (!past.empty()) layers.addPoints("earlier steps", past, 0.8).color(palette::kPastStep);

  const ThesisStep& s = trace[step - 1];
  const std::string n = std::to_string(s.number);
  if (!s.points.empty()) layers.addPoints("step points", s.points, 2.2).color(palette::kHighlight);
  // Markers by the names the Explain text uses (P, Q, closest rim point of D1), else numbered.
  for (std::size_t i = 0; i < s.points.size(); ++i)
    layers.addLabel("step label " + std::to_string(i), s.points[i],
                    i < s.pointNames.size() && !s.pointNames[i].empty()
                        ? s.pointNames[i]
                        : n + "." + std::to_string(i + 1),
                    palette::kHighlight);
  if (!s.segmentEnds.empty())
    layers.addSegments("step segments", s.segmentEnds, 1.4).color(palette::kHighlight);
  for (std::size_t i = 0; i < s.balls.size(); ++i)
    layers.addBall("step ball " + std::to_string(i), s.balls[i], 36)
        .color(palette::kHighlight)
        .opacity(0.35)
        .wireframe(true);
  for (std::size_t i = 0; i < s.disks.size(); ++i)
    layers.addCircle("step circle " + std::to_string(i), s.disks[i]).color(palette::kHighlight);
}

void PredicateView::Impl::rebuildText() {
  overlay.title->SetInput(caseTitle(theCase, result).c_str());
  overlay.caption->SetInput(verdictLines(result).c_str());
  overlay.caption->SetVisibility(showCaption);
  overlay.title->SetVisibility(showCaption);
  const std::string st = stepText(trace, step, thesisStepCount(theCase.kind));
  overlay.stepLabel->SetInput(st.c_str());
  overlay.stepLabel->SetVisibility(showCaption && !st.empty());
}

void PredicateView::Impl::rebuildLegend() {
  std::vector<ViewOverlay::Entry> entries;
  const bool regions =
      theCase.kind == CaseKind::CircleCircle && hasRegions(Ccc{theCase.diskA, theCase.diskB});
  if (regions) {
    entries.push_back({"region 1 (axis)", palette::kRegion[1]});
    entries.push_back({"region 2 (behind D1)", palette::kRegion[2]});
    entries.push_back({"region 3 (opposite 1)", palette::kRegion[3]});
    entries.push_back({"region 4 (behind D2)", palette::kRegion[4]});
  } else if (theCase.kind != CaseKind::SegmentFrustum) {
    entries.push_back({"connection volume", palette::kRegion[1]});
  }
  if (theCase.kind == CaseKind::CircleCircle || theCase.kind == CaseKind::PointCircle) {
    entries.push_back({"axis (centre to centre)", palette::kSegment});
  } else if (theCase.kind == CaseKind::SegmentFrustum) {
    entries.push_back({"segment (not covered)", palette::kSegment});
    entries.push_back({"covered part", palette::kCovered});
  }
  entries.push_back({"obstacle ball", palette::kBall});
  if (theCase.parent && theCase.kind != CaseKind::SegmentFrustum)
    entries.push_back({"parent sphere", palette::kParent});
  // Named only where one is drawn (a focus inside the ball casts none).
  bool frustum = false;
  if (theCase.focus) {
    if (theCase.kind != CaseKind::SegmentFrustum)
      frustum = makeShadowFrustum(*theCase.focus, theCase.ball).has_value();
    for (const Ball& b :
         theCase.kind == CaseKind::SegmentFrustum ? theCase.balls : std::vector<Ball>{})
      frustum = frustum || makeShadowFrustum(*theCase.focus, b).has_value();
  }
  if (frustum) entries.push_back({"shadow frustum", palette::kFrustum});
  if (step > 0) entries.push_back({"thesis step " + std::to_string(step), palette::kHighlight});

  overlay.setLegend(entries);
  overlay.legend->SetVisibility(showLegend);  // placed and sized at render time (onSceneStart)
}

PredicateView::PredicateView() : impl_(std::make_unique<Impl>()) {}
PredicateView::~PredicateView() = default;

void PredicateView::setCase(const PredicateCase& c) {
  impl_->theCase = c;
  impl_->trace.clear();
  impl_->result = evaluate(c, &impl_->trace);
  impl_->step = std::clamp(impl_->step, 0, stepCount());
  impl_->rebuild();
}

const PredicateCase& PredicateView::predicateCase() const {
  return impl_->theCase;
}
const PredicateResult& PredicateView::result() const {
  return impl_->result;
}
const ThesisTrace& PredicateView::trace() const {
  return impl_->trace;
}
int PredicateView::stepCount() const {
  return static_cast<int>(impl_->trace.size());
}
int PredicateView::step() const {
  return impl_->step;
}

void PredicateView::setStep(int step) {
  impl_->step = std::clamp(step, 0, stepCount());
  impl_->rebuild();
}

void PredicateView::resetCamera(double aspect) {
  const PredicateCase& c = impl_->theCase;
  const Ball ext = impl_->extent();

  // Screen right = the connection's axis; look along the disks' crossing line when
  // there is one, else along the world axis most perpendicular to the connection.
  Vec3 a0, a1;
  switch (c.kind) {
    case CaseKind::CircleCircle:
      a0 = c.diskA.center, a1 = c.diskB.center;
      break;
    case CaseKind::PointCircle:
      a0 = c.pointA, a1 = c.diskB.center;
      break;
    default:
      a0 = c.pointA, a1 = c.pointB;
  }
  Vec3 axis = normalized(a1 - a0);
  if (length(axis) == 0.0) axis = {1.0, 0.0, 0.0};
  Vec3 view;
  const Vec3 crossing = cross(c.diskA.normal, c.diskB.normal);
  if (c.focus) {
    // Side view of the frustum: perpendicular to the axis and to the focus direction.
    view = cross(axis, *c.focus - ext.center);
  } else if (c.kind == CaseKind::CircleCircle && length(crossing) > 1e-6) {
    view = crossing - axis * dot(crossing, axis);
  }
  if (length(view) < 1e-6 * std::max(1.0, ext.radius)) {
    for (const Vec3& w : {Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{1, 0, 0}}) {
      view = w - axis * dot(w, axis);
      if (length(view) > 0.3) break;
    }
  }
  view = normalized(view);
  Vec3 up = cross(axis, view);
  if (up.z < 0.0 || (up.z == 0.0 && up.y < 0.0)) {
    view = -view;
    up = -up;
  }

  vtkCamera* cam = impl_->scene->GetActiveCamera();
  const double angle = 30.0;
  const double halfV = angle * 0.5 * std::numbers::pi / 180.0;
  double dist = ext.radius / std::sin(halfV);
  if (aspect < 1.0) dist /= aspect;
  dist *= 1.2;  // room for the caption and the legend
  cam->SetViewAngle(angle);
  cam->SetFocalPoint(ext.center.x, ext.center.y, ext.center.z);
  const Vec3 pos = ext.center - view * dist;
  cam->SetPosition(pos.x, pos.y, pos.z);
  cam->SetViewUp(up.x, up.y, up.z);
  // Slightly oblique, so the view shows depth but the X of the regions stays open.
  // Disks without a crossing line (parallel, coplanar) and cones are seen from higher up,
  // so their faces do not collapse to lines.
  const bool crossingView = c.kind == CaseKind::CircleCircle && !c.focus && length(crossing) > 1e-6;
  // Looking along the crossing line, no azimuth: both disks stay almost edge-on, so all
  // four regions show as the thesis's X.
  cam->Azimuth(crossingView ? 0.0 : -12.0);
  cam->Elevation(crossingView || c.focus ? 10.0 : 32.0);
  cam->OrthogonalizeViewUp();
  impl_->scene->ResetCameraClippingRange();
}

void PredicateView::setShowLegend(bool on) {
  impl_->showLegend = on;
  impl_->overlay.legend->SetVisibility(on);
}

void PredicateView::setShowCaption(bool on) {
  impl_->showCaption = on;
  impl_->rebuildText();
}

void PredicateView::attach(vtkRenderWindow* window) {
  window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
  window->AddRenderer(impl_->scene);
  window->AddRenderer(impl_->labels);
  window->AddRenderer(impl_->marker);
}

void PredicateView::detach(vtkRenderWindow* window) {
  window->RemoveRenderer(impl_->scene);
  window->RemoveRenderer(impl_->labels);
  window->RemoveRenderer(impl_->marker);
}

vtkRenderer* PredicateView::renderer() const {
  return impl_->scene;
}

}  // namespace vtp
