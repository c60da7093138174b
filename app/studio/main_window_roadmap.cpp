// MainWindow's roadmap: the Roadmap, Inspector and Layers docks, and the built roadmap
// shown in the roadmap stages; the builds themselves are BuildController's.

#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QCheckBox>
#include <QDateTime>
#include <QDockWidget>
#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>

#include <vtkCamera.h>

#include <cmath>

#include "build_controller.h"
#include "compare_controller.h"
#include "document_controller.h"
#include "plan_controller.h"
#include "plan_runner.h"
#include "roadmap_panel.h"
#include "stage_bar.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/roadmap_file.h"
#include "window_parts.h"

namespace vtp::studio {

namespace {

bool sameSettings(const BuildSettings& a, const BuildSettings& b) {
  return a.sampler.rMin == b.sampler.rMin && a.sampler.rMax == b.sampler.rMax &&
         a.sampler.coverage == b.sampler.coverage && a.sampler.seed == b.sampler.seed &&
         a.sampler.rejectionBudget == b.sampler.rejectionBudget &&
         a.cameraRadius == b.cameraRadius && a.visibilityRays == b.visibilityRays &&
         a.threads == b.threads;
}

// One undo step of the Roadmap dock: its parameters before and after an edit of one field,
// in the scene (document generation) where it was made; quick edits of the same field
// (typing "0.25" is several value changes) merge into one.
class BuildSettingsCommand : public QUndoCommand {
 public:
  BuildSettingsCommand(RoadmapPanel* panel, BuildSettings before, BuildSettings after,
                       const QString& field, int generation, const MainWindow* window)
      : QUndoCommand("Edit " + field),
        panel_(panel),
        window_(window),
        before_(before),
        after_(after),
        generation_(generation),
        time_(QDateTime::currentMSecsSinceEpoch()) {}
  int id() const override { return 0x726f6164; }  // "road"
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const BuildSettingsCommand*>(other);
    if (o->text() != text() || o->generation_ != generation_ || o->time_ - time_ > 1500)
      return false;
    after_ = o->after_;
    time_ = o->time_;
    if (sameSettings(before_, after_)) setObsolete(true);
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
  void apply(const BuildSettings& s) {
    if (window_->documentGeneration() != generation_) {
      setObsolete(true);  // another scene is open: its parameters stay
      return;
    }
    panel_->setSettings(s);
  }
  RoadmapPanel* panel_;
  const MainWindow* window_;
  BuildSettings before_, after_;
  int generation_;
  qint64 time_;
  bool first_ = true;
};

}  // namespace

void MainWindow::buildRoadmapDocks() {
  // The stage bar above the view.
  stageBar_ = new StageBar(this);
  auto* bar = new QToolBar("Stages", this);
  bar->setObjectName("stageToolBar");
  bar->setMovable(false);
  bar->addWidget(stageBar_);
  addToolBar(Qt::TopToolBarArea, bar);
  connect(stageBar_, &StageBar::stageChanged, this, &MainWindow::setStage);
  connect(stageBar_, &StageBar::stepChanged, this, &MainWindow::setStep);

  roadmapPanel_ = new RoadmapPanel(this);
  roadmapDock_ = new QDockWidget("Roadmap parameters", this);
  roadmapDock_->setObjectName("roadmapDock");
  roadmapDock_->setWidget(scrolling(roadmapPanel_));
  addDockWidget(Qt::LeftDockWidgetArea, roadmapDock_);
  connect(roadmapPanel_, &RoadmapPanel::buildRequested, this, [this] { startBuild(); });
  connect(roadmapPanel_, &RoadmapPanel::noticeAccepted, this, [this] { turnSceneUp(); });
  connect(
      roadmapPanel_, &RoadmapPanel::settingsEdited, this,
      [this](const BuildSettings& before, const QString& field) {
        sceneUndo_->push(new BuildSettingsCommand(roadmapPanel_, before, roadmapPanel_->settings(),
                                                  field, docs_->generation(), this));
      });

  inspector_ = new QPlainTextEdit(this);
  inspector_->setObjectName("inspector");
  inspector_->setReadOnly(true);
  inspector_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  inspector_->setPlaceholderText("Click a sphere, portal or edge in the view.");
  inspectorDock_ = new QDockWidget("Inspector", this);
  inspectorDock_->setObjectName("inspectorDock");
  inspectorDock_->setWidget(scrolling(inspector_));
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock_);

  // Layer toggles and display options.
  auto* layers = new QWidget(this);
  auto* box = new QVBoxLayout(layers);
  for (const std::string& name : roadmapLayerNames()) {
    auto* check = new QCheckBox(QString::fromStdString(name), layers);
    check->setObjectName("layer." + QString::fromStdString(name));
    check->setChecked(true);
    connect(check, &QCheckBox::toggled, this, [this, name](bool on) {
      roadmapView_->setLayerVisible(name, on);
      render();
    });
    box->addWidget(check);
  }
  auto* wire = new QCheckBox("spheres as wireframe", layers);
  wire->setObjectName("sphereWireframe");
  connect(wire, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setSphereStyle(on ? SphereStyle::Wireframe : SphereStyle::Translucent);
    render();
  });
  auto* meshWire = new QCheckBox("mesh edges", layers);
  meshWire->setObjectName("meshWireframe");
  connect(meshWire, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setMeshWireframe(on);
    render();
  });
  auto* peel = new QCheckBox("depth peeling (slow on llvmpipe)", layers);
  peel->setObjectName("depthPeeling");
  connect(peel, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setDepthPeeling(on);
    render();
  });
  box->addSpacing(6);
  box->addWidget(wire);
  box->addWidget(meshWire);
  box->addWidget(peel);
  box->addStretch(1);
  layersDock_ = new QDockWidget("Layers", this);
  layersDock_->setObjectName("layersDock");
  layersDock_->setWidget(scrolling(layers));
  addDockWidget(Qt::RightDockWidgetArea, layersDock_);

  builds_ = new BuildController(this, roadmapPanel_, [this] { return docs_->generation(); });
  connect(
      builds_, &BuildController::built, this,
      [this](std::shared_ptr<const Roadmap> map, const QString&) { setRoadmap(std::move(map)); });
  connect(builds_, &BuildController::ended, this,
          [this](const QString& m) { statusBar()->showMessage(m); });
  connect(builds_, &BuildController::status, this,
          [this](const QString& m) { statusBar()->showMessage(m); });
  connect(builds_, &BuildController::failed, this,
          [this](const QString& m) { showError("Build failed", m); });
}

void MainWindow::resetRoadmapCamera() {
  if (docs_->current().scenario && docs_->current().scenario->view) {
    const ScenarioView& v = *docs_->current().scenario->view;
    roadmapView_->setCamera(v.position, v.focalPoint, v.up);
  } else {
    roadmapView_->resetCamera(
        std::max(1, vtkWidget_->width()) / static_cast<double>(std::max(1, vtkWidget_->height())),
        std::max(1, vtkWidget_->width()));
  }
}

void MainWindow::showRoadmapStatus() {
  statusBar()->showMessage(QString::fromStdString(roadmapView_->stepText()));
}

bool MainWindow::startBuild() {
  QString why;
  if (builds_->start(docs_->current(), &why)) return true;
  showError("Build roadmap", why);
  return false;
}

void MainWindow::cancelBuild() {
  builds_->cancel();
}

bool MainWindow::isBuilding() const {
  return builds_ != nullptr && builds_->running();
}

QProgressDialog* MainWindow::progressDialog() const {
  return builds_->progressDialog();
}

void MainWindow::setRoadmap(std::shared_ptr<const Roadmap> map) {
  if (compare_->active()) setCompareMode(false);  // its plans are of the previous roadmap
  roadmap_ = std::move(map);
  roadmapView_->setRoadmap(roadmap_);
  try {
    planController_->setRoadmap(roadmap_);
  } catch (const std::exception& e) {
    showError("Planner", QString::fromStdString(e.what()));
  }
  // A scene without a scenario: its placeholder query (the domain's centre and a line
  // through it), while the user has not changed it, onto the roadmap's free space.
  if (placeholderQuery_ && roadmap_) {
    const Query& now = planController_->query();
    const Query& was = *placeholderQuery_;
    if (now.start == was.start && now.goal == was.goal && now.focus == was.focus) {
      const Query moved = queryOnRoadmap(*roadmap_, now);
      planController_->setQuery(moved, planController_->obstacles());
      placeholderQuery_ = moved;
    }
  }
  inspector_->clear();
  if (isPlanStage()) {
    planController_->requestPlan();
    roadmapView_->setStage(RoadmapStage::Scene);
    updateStageBar();
    render();
    return;
  }
  if (stage() == "predicate" || stage() == "scene") setStage("spheres");
  // A new roadmap shows the whole stage (every sphere, portal, edge).
  if (roadmapView_->stage() != RoadmapStage::Visibility)
    roadmapView_->setStep(roadmapView_->lastStep());
  updateStageBar();
  showRoadmapStatus();
  render();
}

}  // namespace vtp::studio
