#pragma once
// RoadmapBuilder: runs buildRoadmap on a worker thread for the window, with progress and
// cancellation. Signals are emitted on the thread that owns the builder (the GUI thread);
// the worker only posts to it. One build at a time. The destructor cancels a running
// build and waits for the worker.

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "scene_document.h"

namespace vtp::studio {

class RoadmapBuilder : public QObject {
  Q_OBJECT

 public:
  explicit RoadmapBuilder(QObject* parent = nullptr);
  ~RoadmapBuilder() override;

  // Starts a build of the document's scene; false when one is running.
  bool start(const SceneDocument& doc, const BuildSettings& settings);
  // Asks the running build to stop; it ends with cancelled() soon after.
  void cancel();
  bool running() const { return running_; }
  bool cancelRequested() const { return cancel_.load(); }
  // The build's latest words on what it has done (Progress::note), or empty.
  QString latestNote() const;

  // Overall fraction in [0, 1] from the stage fractions (weights: spheres 15 %, portals and
  // graph 5 %, visibility 80 %).
  static double overallFraction(double stageFraction, const QString& stage);

 signals:
  void progressed(double fraction, const QString& stage);
  void finished(std::shared_ptr<const vtp::Roadmap> map, const vtp::BuildStats& stats);
  void failed(const QString& message);
  void cancelled();

 private:
  void done();
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  mutable std::mutex noteMutex_;
  QString note_;
  QString noteStage_;  // the stage of the last report (note_ is that stage's)
  std::atomic<int> lastPermille_{-1};
  bool running_ = false;
};

}  // namespace vtp::studio
