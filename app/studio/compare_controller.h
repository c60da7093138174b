#pragma once
// CompareController: compare mode of the plan stages. It keeps plan A and plan B of the
// last comparison in the CompareWidget, swaps the window's central area between the single
// 3D view and the two views side by side (entering with the single view's camera, stage and
// step; leaving with the single view looking the way the pair was orbited), keeps the
// View > Compare mode action (Ctrl+M) checked with it, and remembers that a comparison was
// asked for, to enter the mode when it comes. The window keeps the docks, title, status
// bar and stage bar in step (MainWindow::setCompareMode).

#include <QObject>

#include <functional>
#include <memory>
#include <optional>

#include "vtp/widgets/plan_view.h"

class QAction;
class QStackedWidget;
class QWidget;
class vtkCamera;

namespace vtp {
struct Roadmap;
struct TriangleMesh;
class CompareView;
}  // namespace vtp

namespace vtp::studio {

class CompareWidget;
struct SceneDocument;

class CompareController : public QObject {
  Q_OBJECT

 public:
  // `single` is the window's 3D view widget, `singleCamera` gives its camera; `parent` owns
  // the central area (central()), which the window sets as its central widget.
  CompareController(QWidget* single, std::function<vtkCamera*()> singleCamera, QWidget* parent);

  QStackedWidget* central() const { return central_; }
  CompareWidget* widget() const { return widget_; }
  CompareView& view() const;
  // View > Compare mode: checkable, Ctrl+M; triggered() emits toggleRequested.
  QAction* action() const { return action_; }
  bool active() const { return active_; }
  bool hasPlans() const;

  // A comparison was asked for (Plan dock > Compare): show it when it comes.
  void asked();
  // The query changed while comparing: a new comparison runs.
  void busy(bool on);
  // Plan A and plan B arrived, for the document and roadmap shown; true when compare mode
  // should open now (it was asked for and `planStage` is true).
  bool showPlans(std::shared_ptr<const PlanRecords> a, std::shared_ptr<const PlanRecords> b,
                 const SceneDocument& doc, std::shared_ptr<const Roadmap> map, bool planStage);
  // Enters at `stage` and `step` (false without two plans), or leaves.
  bool enter(PlanStage stage, int step, double aspect);
  void leave();
  // While active: the pair looks the way the single camera now does.
  void followSingleCamera(double aspect);
  void render();

 signals:
  void toggleRequested(bool on);
  void leaveRequested();
  void seekRequested(int frame);

 private:
  void check(bool on);
  QWidget* single_;
  std::function<vtkCamera*()> singleCamera_;
  QStackedWidget* central_;
  CompareWidget* widget_;
  QAction* action_;
  bool active_ = false;
  bool asked_ = false;
};

}  // namespace vtp::studio
