// PlanView's overlay (view_overlay.h: title, step, counts and caption texts, the legend, the
// penalty colour bar), the camera stage's inset frame and compare mode's frame; created once
// (setup), filled per step (updateTexts) and laid out in pixels before each render (layout).
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

#include "../view_text.h"
#include "plan_view_impl.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

using namespace plan_palette;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;

namespace {

// Gives `actor` a closed rectangle (x0, y0)-(x1, y1) in its renderer's normalized viewport.
void setViewportFrame(vtkActor2D* actor, double x0, double y0, double x1, double y1) {
  vtkNew<vtkPoints> points;
  const double xy[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(5);
  for (const auto& q : xy)
    lines->InsertCellPoint(points->InsertNextPoint(q[0], q[1], 0.0));
  vtkNew<vtkPolyData> frame;
  frame->SetPoints(points);
  frame->SetLines(lines);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(frame);
  mapper->SetTransformCoordinate(normalized);
  actor->SetMapper(mapper);
}

}  // namespace

void PlanView::Impl::setup() {
  vtkRenderer* ren = base.renderer();
  overlay.attach(ren);
  for (vtkProp* p :
       {static_cast<vtkProp*>(overlay.title.Get()), static_cast<vtkProp*>(overlay.stepLabel.Get()),
        static_cast<vtkProp*>(overlay.counts.Get()), static_cast<vtkProp*>(overlay.caption.Get()),
        static_cast<vtkProp*>(overlay.legend.Get()), static_cast<vtkProp*>(overlay.colorBar.Get())})
    p->SetVisibility(false);
  penaltyTable = makeTable(&viridis, 0.0, 1.0);
  overlay.colorBar->SetLookupTable(penaltyTable);
  // SPEC 3: v(e) = v_static * (1 - covered): the share of the edge's visibility its
  // shadows leave (1: untouched, 0: in shadow all along).
  overlay.colorBar->SetTitle("visibility kept\n(1 - shadowed)");
  overlay.colorBar->SetLabelFormat("%.2f");
  cameraView->SetViewport(0.0, 0.0, 0.34, 0.34);
  cameraView->SetLayer(0);
  cameraView->SetBackground(0.06, 0.07, 0.09);
  cameraView->InteractiveOff();
  cameraView->SetDraw(false);
  styleText(insetText->GetTextProperty(), 13, palette::kText, true);
  insetText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  insetText->GetPositionCoordinate()->SetValue(0.03, 0.9);
  insetText->GetTextProperty()->SetVerticalJustificationToTop();
  {
    // A frame around the second view, in its normalized viewport.
    setViewportFrame(insetFrame, 0.002, 0.002, 0.998, 0.998);
    insetFrame->GetProperty()->SetColor(palette::kText.r, palette::kText.g, palette::kText.b);
    insetFrame->GetProperty()->SetLineWidth(2.0);
  }
  {
    // The timeline: cells coloured per frame (direct colours), rebuilt at layout.
    vtkNew<vtkPolyDataMapper2D> tm;
    tm->SetInputData(timelineCells);
    tm->SetColorModeToDirectScalars();
    tm->SetScalarModeToUseCellData();
    timeline->SetMapper(tm);
    timeline->PickableOff();
    timeline->SetVisibility(false);
    ren->AddViewProp(timeline);
    for (vtkTextActor* t : {timelineTitle.Get(), timelineTime.Get()}) {
      styleText(t->GetTextProperty(), 13, palette::kText, false);
      // On the title lines' plate: white on the light floor was hard to read (a review).
      t->GetTextProperty()->SetBackgroundColor(0.08, 0.09, 0.11);
      t->GetTextProperty()->SetBackgroundOpacity(0.6);
      t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
      t->PickableOff();
      t->SetVisibility(false);
      ren->AddViewProp(t);
    }
    timelineTitle->SetInput("timeline (click to seek)");
    timelineTime->GetTextProperty()->SetJustificationToRight();
  }
  {
    // Compare mode's frame around the whole view, in its normalized viewport.
    setViewportFrame(compareFrame, 0.002, 0.003, 0.998, 0.997);
    compareFrame->GetProperty()->SetLineWidth(4.0);
    compareFrame->PickableOff();
    compareFrame->SetVisibility(false);
    ren->AddViewProp(compareFrame);
  }
  onStart->SetCallback(&Impl::layoutCallback);
  onStart->SetClientData(this);
  startTag = ren->AddObserver(vtkCommand::StartEvent, onStart);
}

void PlanView::Impl::updateTexts() {
  for (vtkTextActor* t :
       {overlay.title.Get(), overlay.stepLabel.Get(), overlay.counts.Get(), overlay.caption.Get()})
    t->SetVisibility(shown);
  overlay.legend->SetVisibility(shown && !entries.empty());
  for (vtkProp* p :
       {static_cast<vtkProp*>(timeline.Get()), static_cast<vtkProp*>(timelineTitle.Get()),
        static_cast<vtkProp*>(timelineTime.Get())})
    p->SetVisibility(shown && timelineOn);
  compareFrame->SetVisibility(shown && !compareLabel.empty());
  if (!shown) {
    overlay.colorBar->SetVisibility(false);
    return;
  }
  std::string sceneName = base.titleText();
  if (auto c = sceneName.find(':'); c != std::string::npos) sceneName = sceneName.substr(0, c);
  std::string t = sceneName + ": " + stageName(stage);
  if (plan && !compareLabel.empty()) {
    // Compare mode: the plan's label and parameters first, in the label's colour.
    t = compareLabel + ": " + planLabel(*plan) + "   (" + t + ", rc " +
        fixed(plan->query.cameraRadius) + ")";
  } else if (plan) {
    t += "  (" + std::string(name(plan->query.strategy)) + ", alpha " +
         fixed(plan->query.alpha, 1) + ", rc " +
         fixed(plan->query.cameraRadius, lengthDecimals(2, plan->lengthUnit)) + ")";
  }
  const Color tc = compareLabel.empty() ? palette::kText : compareColor;
  overlay.title->GetTextProperty()->SetColor(tc.r, tc.g, tc.b);
  compareFrame->GetProperty()->SetColor(compareColor.r, compareColor.g, compareColor.b);
  overlay.title->SetInput(t.c_str());
  overlay.stepLabel->SetInput(stepLine.c_str());
  overlay.counts->SetInput(
      (refineLine.empty() ? countsLine : countsLine + "\n" + refineLine).c_str());
  overlay.caption->SetInput(captionLine.c_str());
  overlay.setLegend(entries);
}

void PlanView::Impl::layout() {
  vtkRenderer* ren = base.renderer();
  // The occlusion map's panel is drawn in pixels for the view's size: a resized view draws
  // the step again (before this render's props are gathered), so the panel keeps its place
  // and proportions instead of the size it had when the step was drawn.
  if (!occlusionPanel.empty()) {
    const double u = occlusionPanelScale();
    if (std::abs(u - occlusionPanelDrawnAt) > 1e-3 * occlusionPanelDrawnAt) rebuild();
  }
  const double k = view_text::textScale(ren);
  const int* size = ren->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  const double margin = view_text::layout::kMargin * k;
  if (shown && timelineOn && plan && !plan->cameraFrames().empty())
    layoutTimeline(w, k, margin);
  else
    std::fill(std::begin(timelineRect), std::end(timelineRect), 0.0);
  ViewOverlay::Frame frame;
  if (const Roadmap* m = map(); m != nullptr && !m->domain.empty())
    frame.scene = corners(m->domain);
  if (shown && plan) {
    frame.marks = {plan->query.start, plan->query.goal, plan->query.focus};
    for (const Ball& b : plan->query.obstacles)
      frame.marks.push_back(b.center);
  }
  frame.barWidth = 120.0;
  frame.barMaxHeight = 260.0;
  if (cameraView->GetDraw()) {
    frame.captionLift = 0.34 * h;
    frame.keepClear.push_back({0.0, 0.0, 0.34 * w, 0.34 * h});
  }
  frame.keepClear.push_back(
      {timelineRect[0], timelineRect[1], timelineRect[2], timelineRect[3] + 20.0 * k});
  frame.keepClear.push_back(occlusionPanel);
  overlay.layout(ren, frame);
  if (cameraView->GetDraw() && insetText->GetInput() != nullptr) {
    // The inset's title at the text scale, smaller where the inset is too narrow for it (a
    // portrait view between docks cut "focus hidden" to "focus hidd").
    view_text::shrinkToFit(insetText, cameraView, static_cast<int>(std::lround(13.0 * k)), 7,
                           0.34 * w * 0.94);
  }
}

}  // namespace vtp
