#include "stage_controller.h"

#include <QVTKOpenGLNativeWidget.h>

#include <vtkInteractorObserver.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include "compare_controller.h"
#include "vtp/widgets/compare_view.h"
#include "vtp/widgets/predicate_view.h"

namespace vtp::studio {

StageController::StageController(PredicateView& lab, RoadmapView& scene, PlanView& plan,
                                 CompareController& compare, QVTKOpenGLNativeWidget* widget)
    : lab_(lab), scene_(scene), plan_(plan), compare_(compare), widget_(widget) {}

bool StageController::known(const QString& name) {
  const std::string n = name.toStdString();
  return name == "predicate" || roadmapStageFromName(n) || planStageFromName(n);
}

std::optional<PlanStage> StageController::planStage() const {
  return planStageFromName(stage_.toStdString());
}

void StageController::show(const QString& name) {
  vtkRenderWindow* window = widget_->renderWindow();
  const bool toLab = name == "predicate";
  if (isLab() != toLab) {
    if (isLab()) {
      lab_.detach(window);
      scene_.attach(window);
      plan_.attachCameraView(window);
    } else {
      plan_.detachCameraView(window);
      scene_.detach(window);
      lab_.attach(window);
    }
    widget_->interactor()->GetInteractorStyle()->SetDefaultRenderer(toLab ? lab_.renderer()
                                                                          : scene_.renderer());
  }
  stage_ = name;
  if (const auto p = planStage()) {
    scene_.setStage(RoadmapStage::Scene);
    plan_.setShown(true);
    plan_.setStage(*p);
    if (compare_.active()) compare_.view().setStage(*p);
  } else {
    plan_.setShown(false);
    if (!toLab) scene_.setStage(*roadmapStageFromName(name.toStdString()));
  }
}

void StageController::setStep(int step) {
  if (isPlan()) {
    plan_.setStep(step);
    if (compare_.active()) compare_.view().setStep(step);
  } else if (isLab()) {
    lab_.setStep(step);
  } else {
    scene_.setStep(step);
  }
}

int StageController::step() const {
  if (isPlan()) return compare_.active() ? compare_.view().step() : plan_.step();
  return isLab() ? lab_.step() : scene_.step();
}

int StageController::lastStep() const {
  if (isPlan()) return compare_.active() ? compare_.view().lastStep() : plan_.lastStep();
  return isLab() ? lab_.stepCount() : scene_.lastStep();
}

}  // namespace vtp::studio
