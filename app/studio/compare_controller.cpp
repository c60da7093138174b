#include "compare_controller.h"

#include <QAction>
#include <QSignalBlocker>
#include <QStackedWidget>

#include <vtkCamera.h>

#include "compare_widget.h"
#include "scene_document.h"
#include "vtp/widgets/compare_view.h"

namespace vtp::studio {

CompareController::CompareController(QWidget* single, std::function<vtkCamera*()> singleCamera,
                                     QWidget* parent)
    : QObject(parent), single_(single), singleCamera_(std::move(singleCamera)) {
  central_ = new QStackedWidget(parent);
  central_->addWidget(single_);
  widget_ = new CompareWidget(central_);
  central_->addWidget(widget_);
  central_->setCurrentWidget(single_);
  connect(widget_, &CompareWidget::leaveRequested, this, &CompareController::leaveRequested);
  connect(widget_, &CompareWidget::seekRequested, this, &CompareController::seekRequested);
  action_ = new QAction("Compare mode", this);
  action_->setCheckable(true);
  action_->setShortcut(QKeySequence("Ctrl+M"));
  action_->setToolTip("Plan A and plan B of the same query side by side (plan stages)");
  connect(action_, &QAction::triggered, this, [this](bool on) {
    check(active_);  // the window decides (setCompareMode checks it when it enters)
    emit toggleRequested(on);
  });
}

CompareView& CompareController::view() const {
  return widget_->view();
}

bool CompareController::hasPlans() const {
  return view().plan(0) != nullptr && view().plan(1) != nullptr;
}

void CompareController::asked() {
  asked_ = true;
  widget_->setBusy(true);
}

void CompareController::busy(bool on) {
  widget_->setBusy(on);
}

bool CompareController::showPlans(std::shared_ptr<const PlanRecords> a,
                                  std::shared_ptr<const PlanRecords> b, const SceneDocument& doc,
                                  std::shared_ptr<const Roadmap> map, bool planStage) {
  if (!doc.mesh || !map) return false;
  widget_->setScene(doc.mesh, doc.domain, doc.name);
  widget_->setRoadmap(std::move(map));
  widget_->showPlans(std::move(a), std::move(b));
  if (asked_ && planStage) {
    asked_ = false;
    return true;
  }
  return false;
}

bool CompareController::enter(PlanStage stage, int step, double aspect) {
  if (!hasPlans()) return false;
  active_ = true;
  // The same camera as the single view, the same stage and step.
  central_->setCurrentWidget(widget_);
  widget_->matchCamera(singleCamera_(), aspect);
  view().setStage(stage);
  view().setStep(step);
  check(true);
  return true;
}

void CompareController::leave() {
  active_ = false;
  // Back to the single view, looking the way the comparison was orbited.
  vtkCamera* single = singleCamera_();
  single->DeepCopy(view().camera());
  single->SetViewAngle(widget_->referenceAngle());
  central_->setCurrentWidget(single_);
  check(false);
}

void CompareController::followSingleCamera(double aspect) {
  if (active_) widget_->matchCamera(singleCamera_(), aspect);
}

void CompareController::render() {
  widget_->render();
}

void CompareController::check(bool on) {
  const QSignalBlocker block(action_);
  action_->setChecked(on);
}

}  // namespace vtp::studio
