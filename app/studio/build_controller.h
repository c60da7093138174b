#pragma once
// BuildController: the window's roadmap builds. It checks the Roadmap dock's parameters,
// runs RoadmapBuilder on its worker thread, shows the progress dialog (Cancel stops the
// build, the window stays usable) and hands the roadmap over, with a summary, unless the
// window opened another scene meanwhile. One build at a time; the destructor cancels a
// running build and waits for its worker.

#include <QObject>
#include <QString>

#include <functional>
#include <memory>

#include "scene_document.h"

class QProgressDialog;
class QWidget;

namespace vtp::studio {

class RoadmapBuilder;
class RoadmapPanel;

class BuildController : public QObject {
  Q_OBJECT

 public:
  // `dialogParent` owns the progress dialog; `generation` says which document the window
  // shows now (a build started for another one is discarded when it ends).
  BuildController(QWidget* dialogParent, RoadmapPanel* panel, std::function<int()> generation);
  ~BuildController() override;

  // Starts building doc's roadmap with the panel's parameters; false, with the reason in
  // `why`, when there is no scene, the parameters are bad or a build runs.
  bool start(const SceneDocument& doc, QString* why);
  void cancel();
  bool running() const;
  QProgressDialog* progressDialog() const { return progress_; }

 signals:
  // A build of the document still shown ended with this roadmap; `summary` counts it.
  void built(std::shared_ptr<const vtp::Roadmap> map, const QString& summary);
  // Any end of a build (after built(), or cancelled, failed, discarded): for the status bar.
  void ended(const QString& message);
  // A build failed: the message box's text.
  void failed(const QString& message);
  // Progress words for the status bar.
  void status(const QString& message);

 private:
  void onProgress(double fraction, const QString& stage);
  void onFinished(std::shared_ptr<const Roadmap> map, const BuildStats& stats);
  void end(const QString& message);

  QWidget* dialogParent_;
  RoadmapPanel* panel_;
  std::function<int()> generation_;
  RoadmapBuilder* builder_;
  QProgressDialog* progress_ = nullptr;
  QString sceneName_;        // of the running build
  int buildGeneration_ = 0;  // the generation it was started for
};

}  // namespace vtp::studio
