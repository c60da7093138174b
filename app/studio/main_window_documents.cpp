// MainWindow's documents: scenes (mesh files, procedural scenes), scenarios and roadmap
// files, opened by menu, by recent files or by dropping them on the window.

#include "main_window.h"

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
  return settings_->value("recentFiles").toStringList();
}

void MainWindow::addRecent(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList list = recentFiles();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > 10)
    list.removeLast();
  settings_->setValue("recentFiles", list);
  rebuildRecentMenu();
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
    recentMenu_->addAction("Clear list", this, [this] {
      settings_->remove("recentFiles");
      rebuildRecentMenu();
    });
  }
}

bool MainWindow::loadDocument(SceneDocument doc, const QString& path) {
  if (isBuilding()) cancelBuild();
  ++generation_;
  doc_ = std::move(doc);
  roadmap_.reset();
  roadmapView_->setScene(*doc_.mesh, doc_.domain, doc_.name);
  planController_->setScene(doc_.mesh);
  planPanel_->clearComparison();
  // The scenario's build parameters, else the defaults for this scene's size: never the
  // previous scene's (they stayed).
  roadmapPanel_->setSettings(doc_.scenario ? buildSettingsOf(*doc_.scenario)
                                           : defaultBuildSettings(doc_));
  resetPlanQuery();
  bookmarks_ = doc_.scenario ? doc_.scenario->bookmarks : std::vector<ScenarioBookmark>{};
  rebuildBookmarksMenu();
  inspector_->clear();
  roadmapPanel_->setDescription(doc_.scenario ? QString::fromStdString(doc_.scenario->description)
                                              : QString());
  roadmapPanel_->setSummary(QString("%1 triangles. Press Build to compute the roadmap.")
                                .arg(doc_.mesh->triangles.size()));
  if (!path.isEmpty()) addRecent(path);
  setStage("scene");
  resetRoadmapCamera();
  statusBar()->showMessage("Opened " + QString::fromStdString(doc_.name) + ": " +
                           QString::number(doc_.mesh->triangles.size()) + " triangles");
  render();
  // A scenario that names a roadmap file: open it too.
  if (doc_.scenario && !doc_.scenario->roadmap.file.empty())
    openRoadmapFile(QString::fromStdString(doc_.scenario->roadmap.resolvedFile));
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
  if (!doc_.mesh) {
    showError("Cannot save scenario", "There is no scene: open a scene or a scenario first.");
    return false;
  }
  try {
    // The plan's query as edited in the plan stages (handles, panel); the camera radius
    // stays the build's (the roadmap's portals depend on it).
    Scenario sc = scenarioOf(doc_, roadmapPanel_->settings());
    const Query& q = planController_->query();
    if (doc_.scenario) {
      sc.focus = q.focus;
      sc.start = q.start;
      sc.goal = q.goal;
      sc.alpha = q.alpha;
      sc.strategy = q.strategy;
      sc.obstacles.clear();
      for (std::size_t k = 0; k < q.obstacles.size(); ++k) {
        ScenarioObstacle o;
        o.center = q.obstacles[k].center;
        o.radius = q.obstacles[k].radius;
        if (k < planController_->obstacles().size())
          o.velocity = planController_->obstacles()[k].velocity;
        sc.obstacles.push_back(o);
      }
    }
    sc.bookmarks = bookmarks_;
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
  if (!doc_.mesh) {
    showError("Cannot open roadmap",
              "Open the roadmap's scene first (File > Open scene, or the Scenes menu).");
    return false;
  }
  try {
    auto map = std::make_shared<const Roadmap>(readRoadmap(path.toStdString(), doc_.mesh->hash()));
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
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    showError("Cannot open file", path + ": " + f.errorString());
    return false;
  }
  const QByteArray head = f.read(4096);
  f.close();
  if (head.startsWith("VTPROADM")) return openRoadmapFile(path);
  if (path.endsWith(".json", Qt::CaseInsensitive)) {
    if (head.contains("\"cases\"")) return openCaseFile(path);
    return openScenarioFile(path);
  }
  return openSceneFile(path);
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
