// MainWindow's documents: scenes (mesh files, procedural scenes), scenarios and roadmap
// files, opened by menu, by recent files or by dropping them on the window.

#include "main_window.h"
#include "vtp/support/input_error.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>

#include <vtkCamera.h>

#include "document_controller.h"
#include "length_field.h"
#include "plan_controller.h"
#include "plan_panel.h"
#include "plan_runner.h"
#include "roadmap_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/scene/procedural.h"
#include "window_parts.h"

#ifndef VTP_DATASETS_DIR
#define VTP_DATASETS_DIR "datasets"
#endif

namespace vtp::studio {

// The datasets folder: $VTP_DATASETS when set; else the source tree's when it is there (a
// build); else the installed copy, PREFIX/share/vtp/datasets beside PREFIX/bin.
static QString datasetsFolder() {
  const QByteArray env = qgetenv("VTP_DATASETS");
  if (!env.isEmpty()) return QString::fromLocal8Bit(env);
  if (QDir(QStringLiteral(VTP_DATASETS_DIR)).exists()) return QStringLiteral(VTP_DATASETS_DIR);
  return QDir(QCoreApplication::applicationDirPath()).filePath("../share/vtp/datasets");
}

QString examplesFolder() {
  return QDir(datasetsFolder()).filePath("predicate");
}

QString scenariosFolder() {
  return QDir(datasetsFolder()).filePath("scenarios");
}

// Procedural scenes (seed 1) and the scenario files of datasets/scenarios.
void MainWindow::buildScenesMenu(QMenu* menu) {
  for (const std::string& name : proceduralSceneNames()) {
    const QString n = QString::fromStdString(name);
    menu->addAction(n + " (procedural)", this, [this, n] { openProceduralScene(n); });
  }
  menu->addSeparator();
  const QDir dir(scenariosFolder());
  const QStringList files = dir.entryList({"*.json"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) menu->addAction("(no scenarios in " + dir.path() + ")")->setEnabled(false);
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    menu->addAction(QFileInfo(f).completeBaseName() + " (scenario)", this,
                    [this, path] { openScenarioFile(path); });
  }
}

QStringList MainWindow::recentFiles() const {
  return docs_->recent();
}

void MainWindow::addRecent(const QString& path) {
  docs_->addRecent(path);  // recentChanged rebuilds the menu
}

int MainWindow::documentGeneration() const {
  return docs_->generation();
}

const SceneDocument& MainWindow::document() const {
  return docs_->current();
}

const std::vector<ScenarioBookmark>& MainWindow::bookmarks() const {
  return docs_->bookmarks();
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList list = recentFiles();
  if (list.isEmpty()) recentMenu_->addAction("(none)")->setEnabled(false);
  for (const QString& f : list)
    recentMenu_->addAction(QFileInfo(f).fileName() + "   " + QFileInfo(f).path(), this,
                           [this, f] { openAnyFile(f); });
  if (!list.isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction("Clear list", this, [this] { docs_->clearRecent(); });
  }
}

bool MainWindow::loadDocument(SceneDocument opened, const QString& path) {
  if (isBuilding()) cancelBuild();
  docs_->replace(std::move(opened));  // a new generation: the old scene's builds are dropped
  const SceneDocument& doc = docs_->current();
  roadmap_.reset();
  roadmapView_->setScene(*doc.mesh, doc.domain, doc.name);
  planController_->setScene(doc.mesh);
  planPanel_->clearComparison();
  // The scenario's build parameters, the unset ones from this scene's size: never the
  // previous scene's (they stayed). A domain with no free space keeps the plain defaults
  // (the build then says what is wrong).
  BuildSettings settings;
  lengthUnit_ = 1.0;
  try {
    settings = buildSettingsOf(doc, &lengthUnit_);
  } catch (const InputError&) {
  }
  // The panels' lengths in the scene's unit, before their values (a millimetre scene's were
  // clamped to ranges made for metres).
  roadmapPanel_->setLengthUnit(lengthUnit_);
  planPanel_->setLengthUnit(lengthUnit_);
  roadmapView_->setLengthUnit(lengthUnit_);
  roadmapPanel_->setSettings(settings);
  resetPlanQuery();
  rebuildBookmarksMenu();
  inspector_->clear();
  roadmapPanel_->setDescription(doc.scenario ? QString::fromStdString(doc.scenario->description)
                                             : QString());
  roadmapPanel_->setSummary(
      QString("%1 triangles. Press Build to compute the roadmap.").arg(doc.mesh->triangles.size()));
  if (doc.sideways) {
    const QString unit = lengthUnitText(lengthUnit_), axis = axisName(doc.sideways->axis);
    roadmapPanel_->setNotice(
        QString("the scene is %1 %2 tall along y, the up axis, and %3 %2 along %4: a floor plan "
                "standing on its side? (Its file names the wrong up axis or none.)")
            .arg(doc.sideways->height, 0, 'g', 3)
            .arg(unit)
            .arg(doc.sideways->thin, 0, 'g', 3)
            .arg(axis),
        "Turn it: " + axis + " is up");
  } else {
    roadmapPanel_->setNotice({}, {});
  }
  if (!path.isEmpty()) addRecent(path);
  setStage("scene");
  resetRoadmapCamera();
  statusBar()->showMessage("Opened " + QString::fromStdString(doc.name) + ": " +
                           QString::number(doc.mesh->triangles.size()) + " triangles");
  render();
  // A scenario that names a roadmap file: open it too.
  if (doc.scenario && !doc.scenario->roadmap.file.empty())
    openRoadmapFile(QString::fromStdString(doc.scenario->roadmap.resolvedFile));
  return true;
}

bool MainWindow::openSceneFile(const QString& path) {
  try {
    return loadDocument(meshDocument(path.toStdString()), path);
  } catch (const std::exception& e) {
    showError("Cannot open scene", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::turnSceneUp() {
  const SceneDocument& doc = docs_->current();
  if (!doc.sideways || doc.meshPath.empty()) return false;
  LoadOptions load = doc.load;
  load.up = doc.sideways->axis;
  const QString path = QString::fromStdString(doc.meshPath), axis = axisName(*load.up);
  try {
    if (!loadDocument(meshDocument(doc.meshPath, load), path)) return false;
  } catch (const std::exception& e) {
    showError("Cannot open scene", QString::fromUtf8(e.what()));
    return false;
  }
  statusBar()->showMessage("Opened " + QFileInfo(path).fileName() + " with " + axis +
                           " up (File > Save scenario keeps it as \"up\": \"" + axis + "\")");
  return true;
}

bool MainWindow::openProceduralScene(const QString& name, std::uint64_t seed) {
  try {
    return loadDocument(proceduralDocument(name.toStdString(), seed), {});
  } catch (const std::exception& e) {
    showError("Cannot make scene", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::openScenarioFile(const QString& path) {
  try {
    return loadDocument(scenarioDocument(path.toStdString()), path);
  } catch (const std::exception& e) {
    showError("Cannot open scenario", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::saveScenarioFile(const QString& path) {
  if (!docs_->current().mesh) {
    showError("Cannot save scenario", "There is no scene: open a scene or a scenario first.");
    return false;
  }
  try {
    const Scenario sc = docs_->scenarioToSave(roadmapPanel_->settings(), planController_->query(),
                                              planController_->obstacles());
    writeScenario(path.toStdString(), sc);
    statusBar()->showMessage("Saved scenario " + path);
    addRecent(path);
    return true;
  } catch (const std::exception& e) {
    showError("Cannot save scenario", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::openRoadmapFile(const QString& path) {
  if (!docs_->current().mesh) {
    showError("Cannot open roadmap",
              "Open the roadmap's scene first (File > Open scene, or the Scenes menu).");
    return false;
  }
  try {
    auto map = std::make_shared<const Roadmap>(
        readRoadmap(path.toStdString(), docs_->current().mesh->hash()));
    BuildSettings s = roadmapPanel_->settings();
    s.sampler.rMin = map->params.rMin;
    s.sampler.rMax = map->params.rMax;
    s.sampler.coverage = map->params.coverage;
    s.sampler.seed = map->params.seed;
    s.sampler.rejectionBudget = map->params.rejectionBudget;
    s.cameraRadius = map->cameraRadius;
    s.visibilityRays = map->visibilityRays;
    roadmapPanel_->setSettings(s);
    setRoadmap(map);
    addRecent(path);
    statusBar()->showMessage("Opened roadmap " + path);
    return true;
  } catch (const std::exception& e) {
    showError("Cannot open roadmap", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::saveRoadmapFile(const QString& path) {
  if (!roadmap_) {
    showError("Cannot save roadmap", "There is no roadmap: build one first.");
    return false;
  }
  try {
    writeRoadmap(path.toStdString(), *roadmap_);
    statusBar()->showMessage("Saved roadmap " + path);
    addRecent(path);
    return true;
  } catch (const std::exception& e) {
    showError("Cannot save roadmap", QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::openAnyFile(const QString& path) {
  try {
    switch (DocumentController::kindOf(path)) {
      case DocumentController::FileKind::Roadmap:
        return openRoadmapFile(path);
      case DocumentController::FileKind::Cases:
        return openCaseFile(path);
      case DocumentController::FileKind::Scenario:
        return openScenarioFile(path);
      case DocumentController::FileKind::Mesh:
        return openSceneFile(path);
    }
  } catch (const std::exception& e) {
    showError("Cannot open file", QString::fromUtf8(e.what()));
  }
  return false;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls())
    for (const QUrl& u : event->mimeData()->urls())
      if (u.isLocalFile()) {
        event->acceptProposedAction();
        return;
      }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& u : event->mimeData()->urls())
    if (u.isLocalFile()) {
      openAnyFile(u.toLocalFile());
      event->acceptProposedAction();
      return;
    }
}

}  // namespace vtp::studio
