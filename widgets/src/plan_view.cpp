#include "vtp/widgets/plan_view.h"

#include <vtkRenderer.h>

#include <algorithm>

#include "plan/plan_view_impl.h"

// PlanView's API; its drawing is in plan/ (plan_view_impl.h lists the files).

namespace vtp {

PlanView::PlanView(RoadmapView& base) : impl_(std::make_unique<Impl>(base)) {
  impl_->setup();
}

PlanView::~PlanView() {
  impl_->layers.clear();
  vtkRenderer* ren = impl_->base.renderer();
  ren->RemoveObserver(impl_->startTag);
  for (vtkProp* p : {static_cast<vtkProp*>(impl_->overlay.title.Get()),
                     static_cast<vtkProp*>(impl_->overlay.stepLabel.Get()),
                     static_cast<vtkProp*>(impl_->overlay.counts.Get()),
                     static_cast<vtkProp*>(impl_->overlay.caption.Get()),
                     static_cast<vtkProp*>(impl_->overlay.legend.Get()),
                     static_cast<vtkProp*>(impl_->overlay.colorBar.Get()),
                     static_cast<vtkProp*>(impl_->timeline.Get()),
                     static_cast<vtkProp*>(impl_->timelineTitle.Get()),
                     static_cast<vtkProp*>(impl_->timelineTime.Get()),
                     static_cast<vtkProp*>(impl_->compareFrame.Get())})
    ren->RemoveViewProp(p);
}

void PlanView::setPlan(std::shared_ptr<const PlanRecords> plan) {
  impl_->plan = std::move(plan);
  impl_->selectedEdge = -1;  // indices of the previous plan's records
  impl_->selectedMap = -1;
  if (impl_->plan) impl_->preview.reset();
  impl_->step = std::clamp(impl_->step, 0, impl_->lastStep());
  impl_->rebuild();
}

const PlanRecords* PlanView::plan() const {
  return impl_->plan.get();
}

void PlanView::setQueryPreview(const Query& q) {
  impl_->preview = q;
  impl_->plan.reset();
  impl_->rebuild();
}

void PlanView::setShown(bool on) {
  if (impl_->shown == on) return;
  impl_->shown = on;
  for (const char* l : {roadmap_layer::kText, roadmap_layer::kLegend, roadmap_layer::kColorBar})
    impl_->base.setLayerVisible(l, !on);
  impl_->rebuild();
}

bool PlanView::shown() const {
  return impl_->shown;
}

void PlanView::setStage(PlanStage s) {
  if (s != impl_->stage) {
    impl_->stageStep[impl_->stage] = impl_->step;
    const auto it = impl_->stageStep.find(s);
    impl_->stage = s;
    impl_->step = it != impl_->stageStep.end() ? it->second : impl_->lastStep();
  }
  impl_->step = std::clamp(impl_->step, 0, impl_->lastStep());
  impl_->rebuild();
}

PlanStage PlanView::stage() const {
  return impl_->stage;
}
int PlanView::lastStep() const {
  return impl_->lastStep();
}
int PlanView::step() const {
  return impl_->step;
}

void PlanView::setStep(int step) {
  impl_->step = std::clamp(step, 0, impl_->lastStep());
  impl_->rebuild();
}

void PlanView::setSelectedEdge(int edgeTest) {
  impl_->selectedEdge = edgeTest;
  impl_->rebuild();
}

void PlanView::setSelectedMap(int map) {
  impl_->selectedMap = map;
  impl_->rebuild();
}

void PlanView::setCompareLabel(const std::string& label, const Color& color) {
  impl_->compareLabel = label;
  impl_->compareColor = color;
  impl_->rebuild();
}

const std::string& PlanView::compareLabel() const {
  return impl_->compareLabel;
}

std::string PlanView::titleText() const {
  return impl_->overlay.title->GetInput() ? impl_->overlay.title->GetInput() : "";
}
std::string PlanView::stepText() const {
  return impl_->stepLine;
}
std::string PlanView::countsText() const {
  return impl_->refineLine.empty() ? impl_->countsLine
                                   : impl_->countsLine + "   " + impl_->refineLine;
}

}  // namespace vtp
