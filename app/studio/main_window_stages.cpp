// MainWindow's stages: which stage and step the view shows, which docks go with it,
// picking by clicks on the 3D view, screenshots and the stage exported as images.

#include "main_window.h"

#include "compare_controller.h"
#include "document_controller.h"
#include "stage_controller.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QUndoGroup>

#include <cstring>
#include <filesystem>

#include <vtkCamera.h>
#include <vtkInteractorObserver.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "compare_widget.h"
#include "plan_controller.h"
#include "plan_runner.h"
#include "plot_panel.h"
#include "stage_bar.h"
#include "studio_options.h"
#include "verdict_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/widgets/explain.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/verdict_text.h"
#include "vtp/widgets/video_writer.h"
#include "window_parts.h"

namespace vtp::studio {

void MainWindow::setStep(int step) {
  stages_->setStep(step);
  stageBar_->setRange(stages_->lastStep(), stages_->step());
  if (isPlanStage()) {
    if (compare_->active()) {
      CompareView& cv = compare_->view();
      statusBar()->showMessage("A: " + QString::fromStdString(cv.view(0).stepText()) +
                               "   |   B: " + QString::fromStdString(cv.view(1).stepText()));
    } else {
      statusBar()->showMessage(QString::fromStdString(planController_->view().stepText()));
    }
  } else if (stage() != "predicate") {
    showRoadmapStatus();
  } else {
    verdictPanel_->showResult(view_->result(), view_->trace(), view_->step());
    const std::string t =
        stepText(view_->trace(), view_->step(), thesisStepCount(view_->result().kind));
    if (!t.empty()) statusBar()->showMessage(QString::fromStdString(t));
  }
  render();
}

bool MainWindow::isPlanStage() const {
  return stages_->isPlan();
}

QUndoStack* MainWindow::undoStack() const {
  return undoGroup_->activeStack();
}

int MainWindow::step() const {
  return stages_->step();
}

const QString& MainWindow::stage() const {
  return stages_->stage();
}

void MainWindow::setStage(const QString& name) {
  if (!StageController::known(name)) {
    showError("Stage", "unknown stage \"" + name + "\"");
    return;
  }
  stepOfNextPlan_.reset();  // a step given at start-up was for the stage given with it
  const bool toPredicate = name == "predicate";
  const auto planStage = planStageFromName(name.toStdString());
  if (compare_->active() && !planStage) setCompareMode(false);  // compare mode is for plan stages
  // A sphere, portal or edge picked in a roadmap stage is the roadmap stages' (their
  // Inspector): in the plan stages it stayed drawn, a white ball with no legend and no
  // Inspector to say what it was (a new user's trial).
  if ((planStage || toPredicate) && roadmapView_->selection().kind != RoadmapPick::Kind::None) {
    roadmapView_->setSelection({});
    inspector_->clear();
  }
  stages_->show(name);
  // Ctrl+Z undoes what the stage shows: the lab's cases or the scene's edits.
  undoGroup_->setActiveStack(toPredicate ? labUndo_ : sceneUndo_);
  PlanView& pv = planController_->view();
  if (planStage) {
    if (!pv.plan() && planController_->canPlan() && !planController_->busy())
      planController_->requestPlan();
    if (!planController_->canPlan())
      statusBar()->showMessage("Build or open the roadmap first (Roadmap parameters > Build).");
  }
  setWindowTitle(toPredicate
                     ? "VTP Studio - Predicate Lab"
                     : "VTP Studio - " +
                           QString::fromStdString(
                               docs_->current().name.empty() ? "no scene" : docs_->current().name) +
                           (compare_->active() ? " - compare mode" : ""));
  {
    const QSignalBlocker block(stageBar_);
    stageBar_->setStage(name);
  }
  updateStageBar();
  updateDocks();
  updateHandles();
  if (planStage)
    statusBar()->showMessage(QString::fromStdString(pv.stepText()));
  else if (!toPredicate)
    showRoadmapStatus();
  render();
}

void MainWindow::updateStageBar() {
  // The camera stage's steps are the flight's frames (plan_runner.cpp: the default rate).
  stageBar_->setNaturalRate(stage() == "camera" ? CameraParams{}.frameRate : 0.0);
  stageBar_->setRange(stages_->lastStep(), stages_->step());
  // The Lab's steps are those the case takes; its caption numbers them as the thesis does
  // ("3 of 7" beside "Step 3 of 8" read as a contradiction: a new user's trial).
  stageBar_->setCountNote(stage() == "predicate" ? " steps taken" : QString());
}

void MainWindow::updateDocks() {
  const bool predicate = stage() == "predicate";
  caseDock_->setVisible(predicate);
  verdictDock_->setVisible(predicate);
  roadmapDock_->setVisible(!predicate && !compare_->active());
  layersDock_->setVisible(!predicate && !isPlanStage());
  inspectorDock_->setVisible(!predicate && !isPlanStage());
  planDock_->setVisible(isPlanStage());
  plotDock_->setVisible(isPlanStage());
}

void MainWindow::updatePlotCursor() {
  const PlanRecords* r = planController_ ? planController_->latest().get() : nullptr;
  if (stage() != "camera" || compare_->active() || r == nullptr || r->smoothed.points.empty()) {
    plotPanel_->setCursor(std::nullopt);
    return;
  }
  const auto& frames = r->cameraFrames();
  const int k = planController_->view().step();
  if (k < 0 || k >= static_cast<int>(frames.size())) {
    plotPanel_->setCursor(std::nullopt);
    return;
  }
  const CameraFrame& f = frames[static_cast<std::size_t>(k)];
  plotPanel_->setCursor(arcLengthOfClosestPoint(r->smoothed.points, f.target), "camera");
}

void MainWindow::updateExplain() {
  if (explain_ == nullptr || !explainDock_->isVisible()) return;
  Explanation e;
  if (isPlanStage()) {
    // In compare mode the words are plan A's, as its view shows it (they had kept the single
    // view's selected edge test: "Edge test 865" beside A's 1320 and B's 1125).
    const bool comparing = compare_->active() && compare_->view().view(0).plan() != nullptr;
    const PlanView& pv = comparing ? compare_->view().view(0) : planController_->view();
    if (pv.plan() == nullptr || !roadmap_) {
      e.title = "Plan: no plan yet";
      e.text = roadmap_ ? "The Plan dock plans the query; the stage shows it when it is done."
                        : "Build or open a roadmap first (Tools > Build roadmap, Ctrl+B).";
    } else {
      e = explainPlanStep(*roadmap_, *pv.plan(), pv.stage(), pv.step(), pv.shownEdgeTest());
      if (comparing) e.title = "A (" + planLabel(*pv.plan()) + "): " + e.title;
    }
  } else if (stage() != "predicate") {
    if (roadmap_) {
      e = explainRoadmapStep(*roadmap_, roadmapView_->stage(), roadmapView_->step(), lengthUnit_);
    } else {
      e.title = "Scene";
      e.text = docs_->current().mesh
                   ? "Press Build in the Roadmap dock (Ctrl+B) to compute the roadmap, then "
                     "step through its stages."
                   : "Open a scene (File or Scenes menu).";
    }
  } else {
    e = explainPredicateStep(lab_->current(), view_->result(), view_->trace(), view_->step());
  }
  const QString html = QString::fromStdString(explanationHtml(e));
  if (html != explainHtml_) {  // setHtml resets the scroll position: only on a change
    explain_->setHtml(html);
    explainHtml_ = html;
  }
}

QImage MainWindow::grabView() {
  render();
  if (compare_->active())
    return compare_->widget()->grab().toImage();  // both views, banner and table
  return vtkWidget_->grabFramebuffer();
}

bool MainWindow::exportScreenshot(const QString& path) {
  const QImage image = grabView();
  if (image.isNull() || !image.save(path, "PNG")) {
    showError("Cannot export screenshot", "Writing " + path + " failed.");
    return false;
  }
  statusBar()->showMessage("Exported " + path);
  return true;
}

int MainWindow::exportStageImages(const QString& folder, int from, int to, int by) {
  const int original = step();
  const int count = to >= from && by > 0 ? (to - from) / by + 1 : 0;
  QProgressDialog progress("Exporting the " + stage() + " stage as images...", "Cancel", 0, count,
                           this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  // Each image goes to a temporary name beside its own, and all are renamed into place only
  // when every one is written: a Cancel or an error leaves the folder as it was (Cancel had
  // left the images written so far and said "Exported 49 images", a new user's trial).
  std::vector<std::pair<std::string, std::string>> written;  // temporary, final
  const auto removeTemporaries = [&] {
    for (const auto& [temporary, final] : written) {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
    }
  };
  bool failed = false;
  for (int k = 0; k < count && !progress.wasCanceled(); ++k) {
    const int s = from + k * by;
    setStep(s);
    const QString path =
        QDir(folder).filePath(QString("%1_%2.png").arg(stage()).arg(s, 4, 10, QChar('0')));
    const QString temporary = QDir(folder).filePath(QString(".%1.%2.tmp")
                                                        .arg(QFileInfo(path).fileName())
                                                        .arg(QCoreApplication::applicationPid()));
    if (!grabView().save(temporary, "PNG")) {
      std::error_code ec;
      std::filesystem::remove(temporary.toStdString(), ec);
      showError("Cannot export images", "Writing " + path + " failed; no image was exported.");
      failed = true;
      break;
    }
    written.emplace_back(temporary.toStdString(), path.toStdString());
    progress.setValue(k + 1);
    QApplication::processEvents();
  }
  setStep(original);
  if (failed || progress.wasCanceled()) {
    removeTemporaries();
    if (!failed)
      statusBar()->showMessage("Export of the " + stage() + " stage cancelled: no image written");
    return 0;
  }
  for (std::size_t i = 0; i < written.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(written[i].first, written[i].second, ec);
    if (ec) {
      for (std::size_t j = i; j < written.size(); ++j) {
        std::error_code ignored;
        std::filesystem::remove(written[j].first, ignored);
      }
      showError("Cannot export images", QString::fromStdString("Renaming to " + written[i].second +
                                                               " failed (" + ec.message() + "); ") +
                                            QString::number(i) + " of " +
                                            QString::number(written.size()) +
                                            " images were exported.");
      return static_cast<int>(i);
    }
  }
  statusBar()->showMessage(QString("Exported %1 images of the %2 stage to %3 (File > Export "
                                   "stage as video makes one video of them)")
                               .arg(written.size())
                               .arg(stage(), folder));
  return static_cast<int>(written.size());
}

int MainWindow::exportStageVideo(const QString& path, int from, int to, int by, int fps) {
  const int original = step();
  const int count = to >= from && by > 0 ? (to - from) / by + 1 : 0;
  if (fps <= 0) fps = stage() == "camera" ? static_cast<int>(CameraParams{}.frameRate) : 10;
  QProgressDialog progress("Exporting the " + stage() + " stage as a video...", "Cancel", 0, count,
                           this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  int written = 0;
  QString done;  // the status bar's last words
  try {
    VideoWriter video(path.toStdString(), fps);
    for (int k = 0; k < count; ++k) {
      if (progress.wasCanceled()) break;
      setStep(from + k * by);
      const QImage shot = grabView().convertToFormat(QImage::Format_RGB888);
      RgbImage frame;
      frame.width = shot.width();
      frame.height = shot.height();
      frame.rgb.resize(static_cast<std::size_t>(frame.width) * frame.height * 3);
      for (int y = 0; y < frame.height; ++y)
        std::memcpy(frame.pixel(0, y), shot.constScanLine(y),
                    static_cast<std::size_t>(frame.width) * 3);
      video.add(frame);
      progress.setValue(k + 1);
      QApplication::processEvents();
    }
    if (progress.wasCanceled()) {
      written = 0;  // the writer removes its temporary file; the target is untouched
      done = "Video export cancelled: nothing written";
    } else {
      video.finish();
      written = video.frames();
      done = QString("Exported %1 frames of the %2 stage at %3 per second to %4")
                 .arg(written)
                 .arg(stage())
                 .arg(fps)
                 .arg(path);
    }
  } catch (const std::exception& e) {
    written = 0;
    showError("Cannot export the video", QString::fromStdString(e.what()));
  }
  setStep(original);
  // After the step is back: showing it writes the status bar too.
  if (!done.isEmpty()) statusBar()->showMessage(done);
  return written;
}

void MainWindow::exportDialog() {
  // Named after what is shown, in the home folder (not the working directory: started from
  // a clone, that was the source tree).
  const QString name = stage() == "predicate"
                           ? QString::fromStdString(lab_->current().id)
                           : QString::fromStdString(docs_->current().name) + "_" + stage();
  const QString path = QFileDialog::getSaveFileName(this, "Export screenshot",
                                                    QDir(exportFolder()).filePath(name + ".png"),
                                                    "PNG images (*.png)");
  if (path.isEmpty()) return;
  rememberExportFolder(path);
  exportScreenshot(path);
}

// The folder of the last export (screenshot, images, video), kept across sessions; the home
// folder at first (not the working folder, often the source tree). Each dialog had started
// in its own place and none remembered the last (a new user's trial).
QString MainWindow::exportFolder() const {
  const QString last = QSettings().value("lastExportFolder").toString();
  return !last.isEmpty() && QDir(last).exists() ? last : QDir::homePath();
}

void MainWindow::rememberExportFolder(const QString& path) {
  QSettings().setValue("lastExportFolder", QFileInfo(path).absolutePath());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // The window's shortcuts (Ctrl+Right / Ctrl+Left step, Ctrl+B build, ...) also when the
  // 3D view has the focus: there the key reached VTK's interactor and no action fired.
  if (watched == vtkWidget_ && event->type() == QEvent::KeyPress) {
    const auto* e = static_cast<QKeyEvent*>(event);
    // Escape on the view lets go of a pick in a roadmap stage (as a click on empty space).
    if (e->key() == Qt::Key_Escape && e->modifiers() == Qt::NoModifier && !isPlanStage() &&
        stage() != "predicate" && roadmapView_->selection().kind != RoadmapPick::Kind::None) {
      roadmapView_->setSelection({});
      inspector_->clear();
      statusBar()->showMessage("Pick cleared.");
      render();
      return true;
    }
    const QKeySequence pressed(static_cast<int>(e->modifiers()) | e->key());
    for (QAction* a : findChildren<QAction*>()) {
      if (a->isEnabled() && !a->shortcut().isEmpty() && a->shortcut() == pressed) {
        a->trigger();
        return true;
      }
    }
  }
  if (watched == vtkWidget_ &&
      (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonRelease)) {
    const auto* e = static_cast<QMouseEvent*>(event);
    if (e->button() == Qt::LeftButton) {
      if (event->type() == QEvent::MouseButtonPress) {
        clickStart_ = e->pos();
      } else if (stage() != "predicate" && (e->pos() - clickStart_).manhattanLength() <= 3) {
        // VTK's display coordinates, as QVTKInteractorAdapter computes them.
        const double ratio = vtkWidget_->devicePixelRatioF();
        const int x = static_cast<int>(e->pos().x() * ratio);
        const int y = static_cast<int>((vtkWidget_->height() - e->pos().y() - 1) * ratio);
        pickAt(x, y);
      }
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

RoadmapPick MainWindow::pickAt(int x, int y) {
  if (stage() == "predicate") return {};
  if (isPlanStage()) {
    // The obstacles stage: a click selects an edge test (its CCC and thesis step are shown).
    PlanView& pv = planController_->view();
    if (const int frame = pv.timelineFrameAt(x, y); frame >= 0) {
      setStep(frame);  // the camera stage's timeline: seek
      return {};
    }
    if (pv.stage() == PlanStage::Obstacles) {
      const int k = pv.pickEdgeTest(x, y);
      pv.setSelectedEdge(k);
      statusBar()->showMessage(k >= 0 ? "Edge test " + QString::number(k + 1) + " selected."
                                      : "No edge test there; showing the step's.");
      render();
    }
    return {};
  }
  const RoadmapPick p = roadmapView_->pick(x, y);
  if (p.kind == RoadmapPick::Kind::Sphere && roadmapView_->stage() == RoadmapStage::Visibility) {
    setStep(static_cast<int>(p.index));
  }
  roadmapView_->setSelection(p);
  inspector_->setPlainText(
      roadmap_ ? QString::fromStdString(describePick(*roadmap_, p, lengthUnit_)) : "");
  if (p.kind == RoadmapPick::Kind::None)
    statusBar()->showMessage("Nothing picked there.");
  else
    statusBar()->showMessage("Picked " + inspector_->toPlainText().section('\n', 0, 0));
  render();
  return p;
}

}  // namespace vtp::studio
