// PlanView's overlay: title, step, counts and caption texts, the legend, the penalty colour
// bar, the camera stage's inset frame and compare mode's frame; created once (setup), filled
// per step (updateTexts) and laid out in pixels before each render (layout).
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include "../view_text.h"
#include "plan_view_impl.h"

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
  const double ys[4] = {0.985, 0.945, 0.91, 0.02};
  vtkTextActor* texts[4] = {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()};
  for (int i = 0; i < 4; ++i) {
    texts[i]->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    texts[i]->GetPositionCoordinate()->SetValue(0.012, ys[i]);
    texts[i]->GetTextProperty()->SetVerticalJustificationToTop();
    texts[i]->PickableOff();
    texts[i]->SetVisibility(false);
    ren->AddViewProp(texts[i]);
  }
  caption->GetTextProperty()->SetVerticalJustificationToBottom();
  caption->GetPositionCoordinate()->SetValue(0.012, 0.02);
  styleText(title->GetTextProperty(), 17, palette::kText, true);
  styleText(stepLabel->GetTextProperty(), 15, palette::kHighlight, false);
  styleText(counts->GetTextProperty(), 14, palette::kText, false);
  styleText(caption->GetTextProperty(), 14, palette::kText, false);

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
  legend->SetVisibility(false);
  ren->AddViewProp(legend);

  penaltyTable = makeTable(&viridis, 0.0, 1.0);
  colorBar->SetLookupTable(penaltyTable);
  // SPEC 3: v(e) = v_static * (1 - covered): the share of the edge's visibility its
  // shadows leave (1: untouched, 0: in shadow all along).
  colorBar->SetTitle("visibility kept\n(1 - shadowed)");
  colorBar->SetOrientationToVertical();
  colorBar->SetNumberOfLabels(5);
  colorBar->SetLabelFormat("%.2f");
  colorBar->UnconstrainedFontSizeOn();
  colorBar->SetBarRatio(0.3);
  colorBar->SetTextPositionToPrecedeScalarBar();
  colorBar->SetMaximumWidthInPixels(140);
  styleText(colorBar->GetTitleTextProperty(), 14, palette::kText, true);
  styleText(colorBar->GetLabelTextProperty(), 13, palette::kText, false);
  colorBar->GetTitleTextProperty()->SetShadow(false);
  colorBar->GetLabelTextProperty()->SetShadow(false);
  colorBar->DrawBackgroundOn();
  colorBar->GetBackgroundProperty()->SetColor(0.08, 0.09, 0.11);
  colorBar->GetBackgroundProperty()->SetOpacity(0.75);
  colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  colorBar->GetPositionCoordinate()->SetValue(0.85, 0.2);
  colorBar->SetWidth(0.14);
  colorBar->SetHeight(0.4);
  colorBar->PickableOff();
  colorBar->SetVisibility(false);
  ren->AddViewProp(colorBar);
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
  vtkTextActor* texts[4] = {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()};
  for (vtkTextActor* t : texts)
    t->SetVisibility(shown);
  legend->SetVisibility(shown && !entries.empty());
  for (vtkProp* p :
       {static_cast<vtkProp*>(timeline.Get()), static_cast<vtkProp*>(timelineTitle.Get()),
        static_cast<vtkProp*>(timelineTime.Get())})
    p->SetVisibility(shown && timelineOn);
  compareFrame->SetVisibility(shown && !compareLabel.empty());
  if (!shown) {
    colorBar->SetVisibility(false);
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
         fixed(plan->query.alpha, 1) + ", rc " + fixed(plan->query.cameraRadius) + ")";
  }
  const Color tc = compareLabel.empty() ? palette::kText : compareColor;
  title->GetTextProperty()->SetColor(tc.r, tc.g, tc.b);
  compareFrame->GetProperty()->SetColor(compareColor.r, compareColor.g, compareColor.b);
  title->SetInput(t.c_str());
  stepLabel->SetInput(stepLine.c_str());
  counts->SetInput((refineLine.empty() ? countsLine : countsLine + "\n" + refineLine).c_str());
  caption->SetInput(captionLine.c_str());
  vtkNew<vtkPlaneSource> square;
  square->Update();
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  std::size_t chars = 8;
  for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
    double c[3] = {entries[i].color.r, entries[i].color.g, entries[i].color.b};
    legend->SetEntry(i, square->GetOutput(), entries[i].text.c_str(), c);
    chars = std::max(chars, entries[i].text.size());
  }
  legendChars = chars;
}

void PlanView::Impl::layout() {
  vtkRenderer* ren = base.renderer();
  const double k = view_text::textScale(ren);
  const int* size = ren->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  auto fit = [k](vtkTextProperty* tp, int designed) { view_text::fitFont(tp, designed, k); };
  fit(title->GetTextProperty(), 17);
  fit(stepLabel->GetTextProperty(), 15);
  fit(counts->GetTextProperty(), 14);
  fit(caption->GetTextProperty(), 14);
  fit(legend->GetEntryTextProperty(), 14);
  fit(colorBar->GetTitleTextProperty(), 14);
  fit(colorBar->GetLabelTextProperty(), 13);
  const double margin = view_text::layout::kMargin * k;
  const double lineH[3] = {view_text::layout::kTextLines[0] * k,
                           view_text::layout::kTextLines[1] * k,
                           view_text::layout::kTextLines[2] * k};
  double y = h - margin;
  vtkTextActor* lines[3] = {title.Get(), stepLabel.Get(), counts.Get()};
  for (int i = 0; i < 3; ++i) {
    lines[i]->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    lines[i]->GetPositionCoordinate()->SetValue(margin, y);
    y -= lineH[i];
  }
  caption->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  caption->GetPositionCoordinate()->SetValue(margin,
                                             (cameraView->GetDraw() ? 0.34 * h : 0.0) + margin);
  // The legend at the right below the text block, the colour bar below it.
  const double entriesN = static_cast<double>(legend->GetNumberOfEntries());
  const double lw =
      std::min(view_text::layout::legendWidth(static_cast<double>(legendChars), k), 0.5 * w);
  const double lh = view_text::layout::legendHeight(entriesN, k);
  const double top = y - margin;
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue((w - lw - margin) / w, (top - lh) / h);
  legend->GetPosition2Coordinate()->SetValue(lw / w, lh / h);
  const double bw = 120.0 * k;
  const double barTop = top - lh - margin;
  const double bh = std::clamp(barTop - 0.18 * h, 60.0 * k, 260.0 * k);
  colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  colorBar->GetPositionCoordinate()->SetValue((w - bw - margin) / w, (barTop - bh) / h);
  colorBar->SetWidth(bw / w);
  colorBar->SetHeight(bh / h);
  if (shown && timelineOn && plan && !plan->cameraFrames().empty())
    layoutTimeline(w, k, margin);
  else
    std::fill(std::begin(timelineRect), std::end(timelineRect), 0.0);
}

}  // namespace vtp
