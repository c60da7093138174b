#include "roadmap_builder.h"

#include <QMetaObject>
#include <QPointer>

#include <algorithm>
#include <cmath>
#include <exception>

namespace vtp::studio {

RoadmapBuilder::RoadmapBuilder(QObject* parent) : QObject(parent) {}

RoadmapBuilder::~RoadmapBuilder() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

namespace {

// The build's messages name vtp build's options; the window's Roadmap dock has fields (the
// message said "lower --r-min or --camera-radius" to a user who had typed into "r min").
QString inFieldNames(QString m) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"--r-min", "r min"},
      {"--r-max", "r max"},
      {"--coverage", "coverage"},
      {"--camera-radius", "camera radius"},
      {"--rejection-budget", "rejection budget"},
      {"--visibility-rays", "visibility rays K"},
      {"--threads", "threads"},
      {"--max-spheres", "the sphere limit (vtp build --max-spheres)"}};
  for (const auto& [option, field] : kNames)
    m.replace(QString::fromLatin1(option), QString::fromLatin1(field));
  return m;
}

}  // namespace

double RoadmapBuilder::overallFraction(double f, const QString& stage) {
  f = std::clamp(f, 0.0, 1.0);
  if (stage == "spheres") return 0.15 * f;
  if (stage == "portals") return 0.15 + 0.03 * f;
  if (stage == "graph") return 0.18 + 0.02 * f;
  if (stage == "visibility") return 0.2 + 0.8 * f;
  return 0.0;
}

bool RoadmapBuilder::start(const SceneDocument& doc, const BuildSettings& settings) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  cancel_ = false;
  {
    std::lock_guard<std::mutex> lock(noteMutex_);
    note_.clear();
    noteStage_.clear();
  }
  lastPermille_ = -1;
  // The worker owns copies (the mesh is shared, read-only) and only posts results back.
  worker_ = std::thread([this, doc, settings] {
    Progress progress;
    progress.cancel = &cancel_;
    progress.note = [this](std::string_view detail) {
      std::lock_guard<std::mutex> lock(noteMutex_);
      note_ = QString::fromUtf8(detail.data(), static_cast<int>(detail.size()));
    };
    progress.report = [this](double fraction, std::string_view stage) {
      const QString name = QString::fromUtf8(stage.data(), static_cast<int>(stage.size()));
      {
        // A note is of the stage it came in: the table's first reports came with the
        // sampler's last note ("visibility table" over "coverage 0.742 of 0.800").
        std::lock_guard<std::mutex> lock(noteMutex_);
        if (name != noteStage_) {
          note_.clear();
          noteStage_ = name;
        }
      }
      const double overall = overallFraction(fraction, name);
      const int permille = static_cast<int>(std::lround(overall * 1000.0));
      if (lastPermille_.exchange(permille) == permille) return;  // throttle the event queue
      QMetaObject::invokeMethod(
          this, [this, overall, name] { emit progressed(overall, name); }, Qt::QueuedConnection);
    };
    try {
      BuildStats stats;
      auto map =
          std::make_shared<const Roadmap>(buildDocumentRoadmap(doc, settings, &progress, &stats));
      QMetaObject::invokeMethod(
          this,
          [this, map, stats] {
            done();
            emit finished(map, stats);
          },
          Qt::QueuedConnection);
    } catch (const BuildCancelled&) {
      QMetaObject::invokeMethod(
          this,
          [this] {
            done();
            emit cancelled();
          },
          Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = inFieldNames(QString::fromUtf8(e.what()));
      QMetaObject::invokeMethod(
          this,
          [this, message] {
            done();
            emit failed(message);
          },
          Qt::QueuedConnection);
    }
  });
  return true;
}

QString RoadmapBuilder::latestNote() const {
  std::lock_guard<std::mutex> lock(noteMutex_);
  return note_;
}

void RoadmapBuilder::cancel() {
  if (running_) cancel_ = true;
}

void RoadmapBuilder::done() {
  if (worker_.joinable()) worker_.join();  // it has posted its last event and is ending
  running_ = false;
}

}  // namespace vtp::studio
