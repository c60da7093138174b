// MainWindow's roadmap: the Roadmap, Inspector and Layers docks, builds on a worker
// thread with a progress dialog and Cancel, and the built roadmap shown in the roadmap stages.

#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QCheckBox>
#include <QDockWidget>
#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <vtkCamera.h>

#include <cmath>

#include "plan_controller.h"
#include "plan_runner.h"
#include "roadmap_builder.h"
#include "roadmap_panel.h"
#include "stage_bar.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/roadmap_file.h"
#include "window_parts.h"

namespace vtp::studio {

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

  connect(builder_, &RoadmapBuilder::progressed, this, &MainWindow::onBuildProgress);
  connect(builder_, &RoadmapBuilder::finished, this, &MainWindow::onBuildFinished);
  connect(builder_, &RoadmapBuilder::cancelled, this,
          [this] { onBuildEnded("Build cancelled; the previous roadmap is kept."); });
  connect(builder_, &RoadmapBuilder::failed, this, [this](const QString& m) {
    onBuildEnded("Build failed: " + m);
    showError("Build failed", m);
  });
}

void MainWindow::resetRoadmapCamera() {
  if (doc_.scenario && doc_.scenario->view) {
    const ScenarioView& v = *doc_.scenario->view;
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
  if (isBuilding()) {
    showError("Build roadmap", "A build is running; cancel it first.");
    return false;
  }
  if (!doc_.mesh) {
    showError("Build roadmap", "There is no scene: open a scene or a scenario first.");
    return false;
  }
  const BuildSettings s = roadmapPanel_->settings();
  if (!(s.sampler.rMax >= s.sampler.rMin)) {
    showError("Build roadmap", "r max must be at least r min.");
    return false;
  }
  if (!builder_->start(doc_, s)) return false;
  buildGeneration_ = generation_;
  roadmapPanel_->setBuilding(true);
  if (!progress_) {
    progress_ = new QProgressDialog(this);
    progress_->setObjectName("buildProgress");
    progress_->setWindowTitle("Building roadmap");
    progress_->setRange(0, 1000);
    progress_->setWindowModality(Qt::NonModal);  // the window stays usable
    progress_->setMinimumDuration(0);
    progress_->setAutoClose(false);
    progress_->setAutoReset(false);
    connect(progress_, &QProgressDialog::canceled, this, &MainWindow::cancelBuild);
  }
  progress_->setLabelText("Building the roadmap of " + QString::fromStdString(doc_.name) + "...");
  progress_->setValue(0);
  progress_->show();
  statusBar()->showMessage("Building the roadmap of " + QString::fromStdString(doc_.name) + "...");
  return true;
}

void MainWindow::cancelBuild() {
  if (!isBuilding()) return;
  builder_->cancel();
  if (progress_) progress_->setLabelText("Cancelling...");
  statusBar()->showMessage("Cancelling the build...");
}

bool MainWindow::isBuilding() const {
  return builder_ && builder_->running();
}

void MainWindow::onBuildProgress(double fraction, const QString& stage) {
  if (!progress_ || builder_->cancelRequested()) return;
  progress_->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
  const bool table = stage == "visibility";
  const QString what = table ? "visibility table" : stage;
  QString label = QString("Building the roadmap of %1: %2 (%3 %)")
                      .arg(QString::fromStdString(doc_.name), what)
                      .arg(fraction * 100.0, 0, 'f', 0);
  // The sampler and the table say what they have done (coverage so far, blocks settled).
  const QString note = table || stage == "spheres" ? builder_->latestNote() : QString();
  if (!note.isEmpty()) label += "\n" + note;
  progress_->setLabelText(label);
}

void MainWindow::onBuildEnded(const QString& message) {
  roadmapPanel_->setBuilding(false);
  if (progress_) progress_->hide();
  statusBar()->showMessage(message);
  roadmapPanel_->setSummary(message);
}

void MainWindow::onBuildFinished(std::shared_ptr<const Roadmap> map, const BuildStats& stats) {
  if (buildGeneration_ != generation_) {
    onBuildEnded("A build for the previous scene finished; it was discarded.");
    return;
  }
  const QString text =
      QString(
          "Built: %1 spheres, %2 portals, %3 edges, %4, coverage %5, in %6 s "
          "(visibility %7 s, %8 Mrays/s).")
          .arg(map->spheres.size())
          .arg(map->portals.size())
          .arg(map->edges.size())
          .arg(map->componentCount == 1 ? QString("1 component")
                                        : QString("%1 components").arg(map->componentCount))
          .arg(map->coverage, 0, 'f', 3)
          .arg(stats.totalS, 0, 'f', 2)
          .arg(stats.visibilityS, 0, 'f', 2)
          .arg(stats.table.raysPerS / 1e6, 0, 'f', 1);
  setRoadmap(std::move(map));
  onBuildEnded(text);
}

void MainWindow::setRoadmap(std::shared_ptr<const Roadmap> map) {
  if (compareMode_) setCompareMode(false);  // its plans are of the previous roadmap
  roadmap_ = std::move(map);
  roadmapView_->setRoadmap(roadmap_);
  try {
    planController_->setRoadmap(roadmap_);
  } catch (const std::exception& e) {
    showError("Planner", QString::fromStdString(e.what()));
  }
  inspector_->clear();
  if (isPlanStage()) {
    planController_->requestPlan();
    roadmapView_->setStage(RoadmapStage::Scene);
    updateStageBar();
    render();
    return;
  }
  if (stage_ == "predicate" || stage_ == "scene") setStage("spheres");
  // A new roadmap shows the whole stage (every sphere, portal, edge).
  if (roadmapView_->stage() != RoadmapStage::Visibility)
    roadmapView_->setStep(roadmapView_->lastStep());
  updateStageBar();
  showRoadmapStatus();
  render();
}

}  // namespace vtp::studio
