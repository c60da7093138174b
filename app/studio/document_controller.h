#pragma once
// DocumentController: the scene the window shows, as a document. It holds the
// SceneDocument (mesh, domain, scenario) and its generation (a new one per scene opened, so
// that a build or an undo step of the previous scene is discarded), the scene's camera
// bookmarks (saved with its scenario), and the recent files (QSettings "recentFiles", ten
// at most). It tells what a file holds and composes the scenario to save from what the
// window edits. The window applies a new document to its views and docks (loadDocument).

#include <QObject>
#include <QString>
#include <QStringList>

#include <vector>

#include "scene_document.h"
#include "vtp/planning/path.h"
#include "vtp/planning/planner.h"

class QSettings;

namespace vtp::studio {

class DocumentController : public QObject {
  Q_OBJECT

 public:
  enum class FileKind { Roadmap, Cases, Scenario, Mesh };

  DocumentController(QSettings* settings, QObject* parent);

  const SceneDocument& current() const { return doc_; }
  int generation() const { return generation_; }
  // doc becomes the current document: a new generation, the scenario's bookmarks.
  void replace(SceneDocument doc);

  // What the file holds: a roadmap (its magic), predicate cases or a scenario (JSON), else
  // a mesh. Throws std::runtime_error naming the file when it cannot be read.
  static FileKind kindOf(const QString& path);

  // The scene's camera bookmarks.
  std::vector<ScenarioBookmark>& bookmarks() { return bookmarks_; }
  const std::vector<ScenarioBookmark>& bookmarks() const { return bookmarks_; }

  // The scenario to save: the document's (or a new one for a bare scene) with the build
  // parameters, and, for a scenario, the query and obstacles as edited; the bookmarks.
  Scenario scenarioToSave(const BuildSettings& build, const Query& query,
                          const std::vector<Obstacle>& obstacles) const;

  // Recent files, newest first (absolute paths).
  QStringList recent() const;
  void addRecent(const QString& path);
  void clearRecent();

 signals:
  void recentChanged();

 private:
  QSettings* settings_;
  SceneDocument doc_;
  int generation_ = 0;
  std::vector<ScenarioBookmark> bookmarks_;
};

}  // namespace vtp::studio
