#include "build_controller.h"

#include <QProgressDialog>
#include <QWidget>

#include <cmath>

#include "roadmap_builder.h"
#include "roadmap_panel.h"

namespace vtp::studio {

BuildController::BuildController(QWidget* dialogParent, RoadmapPanel* panel,
                                 std::function<int()> generation)
    : QObject(dialogParent),
      dialogParent_(dialogParent),
      panel_(panel),
      generation_(std::move(generation)),
      builder_(new RoadmapBuilder(this)) {
  connect(builder_, &RoadmapBuilder::progressed, this, &BuildController::onProgress);
  connect(builder_, &RoadmapBuilder::finished, this, &BuildController::onFinished);
  connect(builder_, &RoadmapBuilder::cancelled, this,
          [this] { end("Build cancelled; the previous roadmap is kept."); });
  connect(builder_, &RoadmapBuilder::failed, this, [this](const QString& m) {
    end("Build failed: " + m);
    emit failed(m);
  });
}

BuildController::~BuildController() {
  delete builder_;  // cancels a running build and waits for its worker
  builder_ = nullptr;
}

bool BuildController::start(const SceneDocument& doc, QString* why) {
  if (running()) {
    *why = "A build is running; cancel it first.";
    return false;
  }
  if (!doc.mesh) {
    *why = "There is no scene: open a scene or a scenario first.";
    return false;
  }
  const BuildSettings s = panel_->settings();
  if (!(s.sampler.rMax >= s.sampler.rMin)) {
    *why = "r max must be at least r min.";
    return false;
  }
  if (!builder_->start(doc, s)) {
    *why = "The build could not start.";
    return false;
  }
  buildGeneration_ = generation_();
  sceneName_ = QString::fromStdString(doc.name);
  panel_->setBuilding(true);
  if (!progress_) {
    progress_ = new QProgressDialog(dialogParent_);
    progress_->setObjectName("buildProgress");
    progress_->setWindowTitle("Building roadmap");
    progress_->setRange(0, 1000);
    progress_->setWindowModality(Qt::NonModal);  // the window stays usable
    progress_->setMinimumDuration(0);
    progress_->setAutoClose(false);
    progress_->setAutoReset(false);
    connect(progress_, &QProgressDialog::canceled, this, &BuildController::cancel);
  }
  progress_->setLabelText("Building the roadmap of " + sceneName_ + "...");
  progress_->setValue(0);
  progress_->show();
  emit status("Building the roadmap of " + sceneName_ + "...");
  return true;
}

void BuildController::cancel() {
  if (!running()) return;
  builder_->cancel();
  if (progress_) progress_->setLabelText("Cancelling...");
  emit status("Cancelling the build...");
}

bool BuildController::running() const {
  return builder_ != nullptr && builder_->running();
}

void BuildController::onProgress(double fraction, const QString& stage) {
  if (!progress_ || builder_->cancelRequested()) return;
  const int permille = static_cast<int>(std::lround(fraction * 1000.0));
  progress_->setValue(permille);
  const bool table = stage == "visibility";
  const QString what = table ? "visibility table" : stage;
  // The per cent the bar shows (it truncates; the label had rounded: 48 % over a bar at 46).
  QString label =
      QString("Building the roadmap of %1: %2 (%3 %)").arg(sceneName_, what).arg(permille / 10);
  // The sampler and the table say what they have done (coverage so far, blocks settled).
  const QString note = table || stage == "spheres" ? builder_->latestNote() : QString();
  if (!note.isEmpty()) label += "\n" + note;
  progress_->setLabelText(label);
}

void BuildController::end(const QString& message) {
  panel_->setBuilding(false);
  if (progress_) progress_->hide();
  panel_->setSummary(message);
  emit ended(message);
}

void BuildController::onFinished(std::shared_ptr<const Roadmap> map, const BuildStats& stats) {
  if (buildGeneration_ != generation_()) {
    end("A build for the previous scene finished; it was discarded.");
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
  emit built(std::move(map), text);
  end(text);
}

}  // namespace vtp::studio
