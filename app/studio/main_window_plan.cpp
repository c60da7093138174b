// MainWindow's plan stages: the Plan and Plots docks, the plans they ask for, compare
// mode, and the obstacles stage's edge test opened in the Predicate Lab.

#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QDateTime>
#include <QDockWidget>
#include <QMessageBox>
#include <QStackedWidget>
#include <QStatusBar>
#include <QUndoCommand>
#include <QUndoStack>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "compare_controller.h"
#include "compare_widget.h"
#include "document_controller.h"
#include "length_field.h"
#include "plan_controller.h"
#include "plan_panel.h"
#include "plan_runner.h"
#include "plot_panel.h"
#include "roadmap_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/widgets/verdict_text.h"
#include "window_parts.h"

namespace vtp::studio {

namespace {

bool sameBall(const Ball& a, const Ball& b) {
  return a.center == b.center && a.radius == b.radius;
}

bool samePlanState(const PlanQueryState& a, const PlanQueryState& b) {
  const Query &p = a.query, &q = b.query;
  if (!(p.focus == q.focus && p.start == q.start && p.goal == q.goal && p.strategy == q.strategy &&
        p.alpha == q.alpha && p.cameraRadius == q.cameraRadius && p.heuristic == q.heuristic &&
        p.obstacles.size() == q.obstacles.size() && a.obstacles.size() == b.obstacles.size()))
    return false;
  for (std::size_t k = 0; k < p.obstacles.size(); ++k)
    if (!sameBall(p.obstacles[k], q.obstacles[k])) return false;
  for (std::size_t k = 0; k < a.obstacles.size(); ++k)
    if (!(a.obstacles[k].velocity == b.obstacles[k].velocity)) return false;
  return true;
}

// One undo step of the plan: the query and obstacles before and after an edit, in the scene
// (document generation) where it was made. Edits of the same fields in quick succession
// (typing "0.5" into a spin box is two value changes) merge into one step.
class PlanEditCommand : public QUndoCommand {
 public:
  PlanEditCommand(MainWindow* w, PlanQueryState before, PlanQueryState after, const QString& text)
      : QUndoCommand(text),
        window_(w),
        before_(std::move(before)),
        after_(std::move(after)),
        generation_(w->documentGeneration()),
        time_(QDateTime::currentMSecsSinceEpoch()) {}
  int id() const override { return 0x706c616e; }  // "plan"
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const PlanEditCommand*>(other);
    if (o->text() != text() || o->generation_ != generation_ || o->text().startsWith("Move") ||
        o->text().startsWith("Add") || o->text().startsWith("Delete") ||
        o->time_ - time_ > kMergeMs)
      return false;
    after_ = o->after_;
    time_ = o->time_;
    return true;
  }
  void undo() override { apply(before_); }
  void redo() override {
    if (first_) {  // pushed after the edit was made
      first_ = false;
      return;
    }
    apply(after_);
  }

 private:
  void apply(const PlanQueryState& s) {
    if (!window_->applyPlanState(s, generation_)) setObsolete(true);  // another scene
  }
  MainWindow* window_;
  PlanQueryState before_;
  PlanQueryState after_;
  static constexpr qint64 kMergeMs = 1500;
  int generation_;
  qint64 time_;
  bool first_ = true;
};

}  // namespace

void MainWindow::recordPlanEdit(const QString& text, const PlanQueryState& before) {
  if (samePlanState(before, planController_->state())) return;  // nothing changed
  sceneUndo_->push(new PlanEditCommand(this, before, planController_->state(), text));
}

bool MainWindow::applyPlanState(const PlanQueryState& s, int generation) {
  if (generation != docs_->generation()) return false;
  planController_->restore(s);
  return true;
}

void MainWindow::buildPlanDock() {
  planPanel_ = new PlanPanel(this);
  planDock_ = new QDockWidget("Plan", this);
  planDock_->setObjectName("planDock");
  planDock_->setWidget(scrolling(planPanel_));
  addDockWidget(Qt::RightDockWidgetArea, planDock_);
  plotPanel_ = new PlotPanel(this);
  plotDock_ = new QDockWidget("Plots", this);
  plotDock_->setObjectName("plotDock");
  plotDock_->setWidget(scrolling(plotPanel_));
  addDockWidget(Qt::RightDockWidgetArea, plotDock_);
  tabifyDockWidget(planDock_, plotDock_);
  planDock_->raise();
  PlanController* pc = planController_;
  connect(planPanel_, &PlanPanel::openInLabRequested, this, [this] { openEdgeTestInLab(); });
  connect(planPanel_, &PlanPanel::planRequested, this, [this] {
    if (!planController_->requestPlan())
      showError("Plan", "There is no roadmap to plan on: build or open one first.");
    planPanel_->showRecords(planController_->latest().get(), planController_->busy());
  });
  connect(planPanel_, &PlanPanel::parametersChanged, this,
          [this, pc](Strategy s, double alpha, double rc) {
            const PlanQueryState before = pc->state();
            Query q = pc->query();
            q.strategy = s;
            q.alpha = alpha;
            // A roadmap serves cameras up to its own radius (SPEC 2.0): a larger one needs a
            // roadmap built for it; offer that, else keep the radius the query had.
            if (roadmap_ && rc > roadmap_->cameraRadius) {
              const QString text =
                  QString(
                      "The roadmap was built for camera radius %1 %3 and serves cameras up to "
                      "that radius; a camera of %2 %3 needs a roadmap built for it.\n\n"
                      "Rebuild the roadmap with camera radius %2 %3?")
                      .arg(roadmap_->cameraRadius, 0, 'g', 4)
                      .arg(rc, 0, 'g', 4)
                      .arg(lengthUnitText(lengthUnit_));
              lastError_ = text;
              const bool rebuild =
                  !quiet_ &&
                  QMessageBox::question(this, "Camera radius", text,
                                        QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
              if (rebuild) {
                BuildSettings b = roadmapPanel_->settings();
                b.cameraRadius = rc;
                roadmapPanel_->setSettings(b);
                q.cameraRadius = rc;
                pc->setQuery(q, pc->obstacles());
                startBuild();
              } else {
                statusBar()->showMessage("Camera radius: kept at " +
                                         QString::number(q.cameraRadius, 'g', 4) + " " +
                                         lengthUnitText(lengthUnit_) + " (the roadmap's is " +
                                         QString::number(roadmap_->cameraRadius, 'g', 4) + " " +
                                         lengthUnitText(lengthUnit_) + ")");
                pc->setQuery(q, pc->obstacles());
                planPanel_->setQuery(pc->query(), pc->obstacles());
              }
              recordPlanEdit("Change plan parameters", before);
              return;
            }
            q.cameraRadius = rc;
            pc->setQuery(q, pc->obstacles());
            recordPlanEdit("Change plan parameters", before);
          });
  connect(planPanel_, &PlanPanel::heuristicChanged, this, [this, pc](Heuristic h) {
    const PlanQueryState before = pc->state();
    Query q = pc->query();
    q.heuristic = h;
    pc->setQuery(q, pc->obstacles());
    recordPlanEdit("Change heuristic", before);
  });
  connect(pc, &PlanController::edited, this, &MainWindow::recordPlanEdit);
  connect(planPanel_, &PlanPanel::addObstacleRequested, pc, &PlanController::addObstacle);
  connect(planPanel_, &PlanPanel::deleteObstacleRequested, this, [this](int k) {
    if (!planController_->deleteObstacle(k)) showError("Delete obstacle", "No obstacle selected.");
  });
  connect(planPanel_, &PlanPanel::obstacleEdited, this,
          [this](int k, double radius, const Vec3& velocity) {
            if (!planController_->setObstacle(k, radius, velocity))
              showError("Obstacle", "The radius must be positive.");
          });
  connect(pc, &PlanController::queryChanged, this, [this] {
    planPanel_->setQuery(planController_->query(), planController_->obstacles());
    planPanel_->showRecords(planController_->latest().get(), planController_->busy());
    render();
  });
  connect(pc, &PlanController::planned, this, [this] { onPlanned(); });
  connect(planPanel_, &PlanPanel::compareRequested, this, [this](Strategy st, double alpha) {
    if (!planController_->requestCompare(st, alpha)) {
      showError("Compare", "There is no roadmap to plan on: build or open one first.");
      return;
    }
    compare_->asked();
    statusBar()->showMessage("Comparing: planning the query with " +
                             QString::fromUtf8(name(st).data()) +
                             QString(", alpha %1 ...").arg(alpha, 0, 'f', 2));
  });
  connect(pc, &PlanController::compared, this, &MainWindow::onCompared);
}

void MainWindow::onCompared(std::shared_ptr<const PlanRecords> a,
                            std::shared_ptr<const PlanRecords> b) {
  planPanel_->showComparison(*a, *b);
  compare_->busy(planController_->comparing());
  if (compare_->showPlans(std::move(a), std::move(b), docs_->current(), roadmap_, isPlanStage())) {
    setCompareMode(true);
    return;
  }
  if (compare_->active()) {
    updateStageBar();
    render();
  }
}

bool MainWindow::compareMode() const {
  return compare_->active();
}

CompareWidget* MainWindow::compareWidget() const {
  return compare_->widget();
}

bool MainWindow::setCompareMode(bool on) {
  const auto planStage = planStageFromName(stage().toStdString());
  if (on && (!planStage || !compare_->hasPlans())) return false;
  if (on == compare_->active()) return true;
  if (on) {
    compare_->enter(
        *planStage, planController_->view().step(),
        static_cast<double>(std::max(1, vtkWidget_->width())) / std::max(1, vtkWidget_->height()));
  } else {
    compare_->leave();
    roadmapView_->renderer()->ResetCameraClippingRange();
  }
  updateDocks();  // compare mode makes room: no roadmap parameters dock
  QString title = windowTitle();
  title.remove(" - compare mode");
  setWindowTitle(on ? title + " - compare mode" : title);
  CompareView& cv = compare_->view();
  if (on)
    statusBar()->showMessage("Compare mode: A " + QString::fromStdString(planLabel(*cv.plan(0))) +
                             " (left) vs B " + QString::fromStdString(planLabel(*cv.plan(1))) +
                             " (right). Leave compare mode (Esc) for the single view.");
  else
    statusBar()->showMessage("Left compare mode.");
  updateStageBar();
  render();
  return true;
}

bool MainWindow::openEdgeTestInLab() {
  PlanView& pv = planController_->view();
  const int k = pv.shownEdgeTest();
  std::optional<PredicateCase> c;
  if (k >= 0 && roadmap_ && pv.plan()) c = edgeTestCase(*roadmap_, *pv.plan(), k);
  if (!c) {
    showError("Open in Predicate Lab",
              "Show an edge test first: the obstacles stage, with a plan that has obstacles.");
    return false;
  }
  setStage("predicate");
  loadCase(*c, "Edge test " + QString::number(k + 1) + " from the plan");
  return true;
}

void MainWindow::onPlanned() {
  planPanel_->showRecords(planController_->latest().get(), planController_->busy());
  plotPanel_->showRecords(planController_->latest().get());
  if (compare_->active() && planController_->requestCompare(planController_->compareStrategy(),
                                                            planController_->compareAlpha()))
    compare_->busy(true);  // the query changed: compare it again
  if (!isPlanStage()) return;
  PlanView& pv = planController_->view();
  // A new plan shows its whole stage; the camera stage starts at frame 0; the first plan
  // after start-up at the --step given.
  if (stepOfNextPlan_) {
    pv.setStep(std::min(*stepOfNextPlan_, pv.lastStep()));
    stepOfNextPlan_.reset();
  } else if (pv.stage() != PlanStage::Camera && pv.stage() != PlanStage::Cones) {
    pv.setStep(pv.lastStep());
  }
  updateStageBar();
  const PlanRecords* latest = planController_->latest().get();
  if (latest != nullptr && latest->verdict.status != PlanVerdict::Status::Ok) {
    lastError_ = QString::fromStdString(latest->verdict.reason);
    statusBar()->showMessage(lastError_);
  } else {
    statusBar()->showMessage(QString::fromStdString(pv.countsText()));
  }
  render();
}

void MainWindow::resetPlanQuery() {
  Query q;
  std::vector<Obstacle> obstacles;
  const SceneDocument& doc = docs_->current();
  if (doc.scenario) {
    q = scenarioQuery(*doc.scenario);
    obstacles = scenarioObstacles(*doc.scenario);
  } else {
    const Vec3 c = (doc.domain.lo + doc.domain.hi) * 0.5;
    const Vec3 d = doc.domain.hi - doc.domain.lo;
    q.focus = c;
    q.start = c - Vec3{d.x * 0.4, 0.0, 0.0};
    q.goal = c + Vec3{d.x * 0.4, 0.0, 0.0};
    // The camera radius the roadmap will be built for (the Roadmap and Plan docks agree).
    q.cameraRadius = roadmapPanel_->settings().cameraRadius;
  }
  planController_->setQuery(q, obstacles);
  placeholderQuery_.reset();
  if (!doc.scenario) placeholderQuery_ = q;
}

}  // namespace vtp::studio
