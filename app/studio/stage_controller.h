#pragma once
// StageController: the stage shown and its step. It knows the stage names (SPEC 7:
// `predicate`, the roadmap stages, the plan stages), routes a step to the view that shows
// the stage (PredicateView in the Predicate Lab, RoadmapView in the roadmap stages, PlanView
// over it in the plan stages, both of compare mode's views when it is on), swaps the lab's
// view and the scene's views in the render window when the lab is entered or left, and
// says how many steps the stage has and what its step shows. The window keeps the docks,
// the stage bar, the title and the status bar in step (MainWindow::setStage, setStep).

#include <QString>

#include <optional>
#include <string>

#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

class QVTKOpenGLNativeWidget;

namespace vtp {
class PredicateView;
}

namespace vtp::studio {

class CompareController;

class StageController {
 public:
  StageController(PredicateView& lab, RoadmapView& scene, PlanView& plan,
                  CompareController& compare, QVTKOpenGLNativeWidget* widget);

  // A stage name the tool knows.
  static bool known(const QString& name);

  const QString& stage() const { return stage_; }
  bool isLab() const { return stage_ == "predicate"; }
  std::optional<PlanStage> planStage() const;
  bool isPlan() const { return planStage().has_value(); }

  // Shows stage `name` (known()): the views swapped and set to it.
  void show(const QString& name);
  // The stage's step, in the view (or views) that show it.
  void setStep(int step);
  int step() const;
  // The stage's last step (the lab: its thesis steps).
  int lastStep() const;

 private:
  PredicateView& lab_;
  RoadmapView& scene_;
  PlanView& plan_;
  CompareController& compare_;
  QVTKOpenGLNativeWidget* widget_;
  QString stage_ = "predicate";
};

}  // namespace vtp::studio
