#include "document_controller.h"

#include <QFile>
#include <QFileInfo>
#include <QSettings>

#include <stdexcept>

namespace vtp::studio {

DocumentController::DocumentController(QSettings* settings, QObject* parent)
    : QObject(parent), settings_(settings) {}

void DocumentController::replace(SceneDocument doc) {
  ++generation_;
  doc_ = std::move(doc);
  bookmarks_ = doc_.scenario ? doc_.scenario->bookmarks : std::vector<ScenarioBookmark>{};
}

DocumentController::FileKind DocumentController::kindOf(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw std::runtime_error((path + ": " + f.errorString()).toStdString());
  const QByteArray head = f.read(4096);
  if (head.startsWith("VTPROADM")) return FileKind::Roadmap;
  if (path.endsWith(".json", Qt::CaseInsensitive))
    return head.contains("\"cases\"") ? FileKind::Cases : FileKind::Scenario;
  return FileKind::Mesh;
}

Scenario DocumentController::scenarioToSave(const BuildSettings& build, const Query& q,
                                            const std::vector<Obstacle>& obstacles) const {
  // The plan's query as edited in the plan stages (handles, panel); the camera radius stays
  // the build's (the roadmap's portals depend on it).
  // Also for a scene opened without a scenario: its saved query was the domain's centre
  // three times over, whatever the window showed and planned (a new user's trial).
  Scenario sc = scenarioOf(doc_, build);
  {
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
      if (k < obstacles.size()) {  // its motion, keyframes moved with a drag (movedTo)
        const Obstacle moved = movedTo(obstacles[k], q.obstacles[k]);
        o.velocity = moved.keyframes.empty() ? moved.velocity : Vec3{};  // one motion
        for (const ObstacleKeyframe& f : moved.keyframes)
          o.keyframes.push_back({f.t, f.center});
      }
      sc.obstacles.push_back(o);
    }
  }
  sc.bookmarks = bookmarks_;
  return sc;
}

QStringList DocumentController::recent() const {
  return settings_->value("recentFiles").toStringList();
}

void DocumentController::addRecent(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList list = recent();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > 10)
    list.removeLast();
  settings_->setValue("recentFiles", list);
  emit recentChanged();
}

void DocumentController::clearRecent() {
  settings_->remove("recentFiles");
  emit recentChanged();
}

}  // namespace vtp::studio
