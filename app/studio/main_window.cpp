// MainWindow: the window's layout (the 3D view, docks, stage bar), its menus, camera presets,
// help dialogs and error messages. The rest of its work is in main_window_*.cpp: the
// Predicate Lab (lab), scenes, scenarios and roadmap files (documents), roadmap builds
// (builds), stages and steps, picking and export (stages), the Plan dock and compare mode (plan).

#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QResizeEvent>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTimer>
#include <QUndoGroup>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkHandleWidget.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "build_controller.h"
#include "case_panel.h"
#include "compare_controller.h"
#include "compare_widget.h"
#include "disagreement.h"
#include "document_controller.h"
#include "help_texts.h"
#include "plan_controller.h"
#include "plan_panel.h"
#include "plan_runner.h"
#include "stage_bar.h"
#include "stage_controller.h"
#include "studio_options.h"
#include "timeline_scrub.h"
#include "verdict_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/support/utf8.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/verdict_text.h"
#include "vtp/widgets/view_style.h"
#include "wheel_guard.h"
#include "window_parts.h"

namespace vtp::studio {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      view_(std::make_unique<PredicateView>()),
      roadmapView_(std::make_unique<RoadmapView>()) {
  setWindowTitle("VTP Studio - Predicate Lab");
  setAcceptDrops(true);
  // Fields take the wheel only when focused; else it scrolls their dock.
  qApp->installEventFilter(new WheelGuard(this));
  undoGroup_ = new QUndoGroup(this);
  labUndo_ = new QUndoStack(undoGroup_);
  sceneUndo_ = new QUndoStack(undoGroup_);
  undoGroup_->setActiveStack(labUndo_);
  settings_ = new QSettings(this);
  docs_ = new DocumentController(settings_, this);
  connect(docs_, &DocumentController::recentChanged, this, &MainWindow::rebuildRecentMenu);

  // The 3D view.
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkWidget_->setRenderWindow(window);
  view_->attach(window);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkWidget_->interactor()->SetInteractorStyle(style);
  // Picking listens to the widget's Qt events: a VTK observer on the interactor never sees
  // the release, which the trackball style takes while it holds the mouse (issue 16).
  vtkWidget_->installEventFilter(this);
  // The central area: the single view, or in compare mode plan A and plan B side by side.
  compare_ = new CompareController(
      vtkWidget_, [this] { return roadmapView_->renderer()->GetActiveCamera(); }, this);
  setCentralWidget(compare_->central());
  connect(compare_, &CompareController::leaveRequested, this, [this] { setCompareMode(false); });
  connect(compare_, &CompareController::seekRequested, this, [this](int frame) { setStep(frame); });
  // The camera stage's timeline: click or drag on it to seek.
  scrub_ = std::make_unique<TimelineScrub>(
      vtkWidget_->interactor(),
      [this](int x, int y) {
        return isPlanStage() && !compare_->active() ? planController_->view().timelineFrameAt(x, y)
                                                    : -1;
      },
      [this](int frame) { setStep(frame); });

  // Docks.
  casePanel_ = new CasePanel(this);
  auto* caseDock = new QDockWidget("Case", this);
  caseDock_ = caseDock;
  caseDock->setObjectName("caseDock");
  caseDock->setWidget(scrolling(casePanel_));
  addDockWidget(Qt::LeftDockWidgetArea, caseDock);
  verdictPanel_ = new VerdictPanel(this);
  auto* verdictDock = new QDockWidget("Verdicts", this);
  verdictDock_ = verdictDock;
  verdictDock->setObjectName("verdictDock");
  verdictDock->setWidget(scrolling(verdictPanel_));
  addDockWidget(Qt::RightDockWidgetArea, verdictDock);
  lab_ = new LabController(*view_, vtkWidget_->interactor(), casePanel_, verdictPanel_, labUndo_,
                           this);
  connect(lab_, &LabController::shown, this, [this](bool resetCamera, bool live) {
    if (resetCamera)
      view_->resetCamera(std::max(1, vtkWidget_->width()) /
                         static_cast<double>(std::max(1, vtkWidget_->height())));
    statusBar()->showMessage(QString::fromStdString(verdictSummary(view_->result())));
    if (live) return;  // a drag: VTK renders it
    if (stage() == "predicate") stageBar_->setRange(view_->stepCount(), view_->step());
    render();  // (the lab placed its handles in apply)
  });
  // Explain: the current step of any stage in words, with its numbers and thesis section.
  explain_ = new QTextBrowser(this);
  explain_->setObjectName("explainText");
  explain_->setOpenLinks(false);
  explainDock_ = new QDockWidget("Explain", this);
  explainDock_->setObjectName("explainDock");
  explainDock_->setWidget(explain_);
  explainDock_->setToolTip(
      "What the current step computed, the numbers that decided it, and "
      "the thesis section it comes from");
  addDockWidget(Qt::BottomDockWidgetArea, explainDock_);
  connect(explainDock_, &QDockWidget::visibilityChanged, this, [this](bool) { updateExplain(); });
  resizeDocks({explainDock_}, {130}, Qt::Vertical);
  planController_ = new PlanController(*roadmapView_, vtkWidget_->interactor(), this);
  stages_ = std::make_unique<StageController>(*view_, *roadmapView_, planController_->view(),
                                              *compare_, vtkWidget_);
  buildRoadmapDocks();
  buildPlanDock();
  connect(casePanel_, &CasePanel::caseEdited, this,
          [this](const PredicateCase& c) { editCase(c, "Edit case"); });
  connect(verdictPanel_, &VerdictPanel::stepRequested, this, &MainWindow::setStep);

  buildMenus();
  QMenu* viewMenu = menuBar()->addMenu("&View");
  viewMenu->addAction(caseDock->toggleViewAction());
  viewMenu->addAction(verdictDock->toggleViewAction());
  viewMenu->addAction(roadmapDock_->toggleViewAction());
  viewMenu->addAction(inspectorDock_->toggleViewAction());
  viewMenu->addAction(layersDock_->toggleViewAction());
  viewMenu->addAction(planDock_->toggleViewAction());
  viewMenu->addAction(plotDock_->toggleViewAction());
  viewMenu->addAction(explainDock_->toggleViewAction());
  viewMenu->addAction(compare_->action());
  connect(compare_, &CompareController::toggleRequested, this, [this](bool on) {
    if (!on)
      setCompareMode(false);
    else if (!compare_->hasPlans())
      planPanel_->requestCompare();  // no comparison yet: compare mode opens when it is done
    else
      setCompareMode(true);
  });
  presentationAction_ = viewMenu->addAction("&Presentation mode");
  presentationAction_->setObjectName("presentationAction");
  presentationAction_->setCheckable(true);
  presentationAction_->setShortcut(QKeySequence(Qt::Key_F5));
  presentationAction_->setToolTip(
      "For a projector: larger texts in the view and the docks, a black background");
  connect(presentationAction_, &QAction::toggled, this, &MainWindow::setPresentationMode);
  // Camera presets for a lecture: the same framing of any stage in one key.
  QMenu* cameraMenu = viewMenu->addMenu("&Camera");
  const std::pair<CameraPreset, const char*> presets[] = {{CameraPreset::Top, "&Top"},
                                                          {CameraPreset::Front, "&Front"},
                                                          {CameraPreset::Side, "&Side"},
                                                          {CameraPreset::Isometric, "&Isometric"}};
  int presetKey = 1;
  for (const auto& [preset, label] : presets)
    addItem(cameraMenu, label, QKeySequence(QString("Ctrl+%1").arg(presetKey++)), this,
            [this, p = preset] { setCameraPreset(p); });
  bookmarksMenu_ = cameraMenu->addMenu("&Bookmarks");
  rebuildBookmarksMenu();
  viewMenu->addAction("Reset camera", this, [this] {
    if (stage() == "predicate") {
      applyCase(lab_->current(), true);
    } else {
      resetRoadmapCamera();
      compare_->followSingleCamera(static_cast<double>(std::max(1, vtkWidget_->width())) /
                                   std::max(1, vtkWidget_->height()));
      render();
    }
  });

  // The default size, within the screen's available area.
  const QRect screenArea =
      screen() != nullptr ? screen()->availableGeometry() : QRect(0, 0, 1400, 860);
  resize(std::min(1400, screenArea.width()), std::min(860, screenArea.height()));
  updateDocks();
  applyCase(defaultCase(), true);
  statusBar()->showMessage("Ready. " + QString::fromStdString(verdictSummary(view_->result())));
}

MainWindow::~MainWindow() {
  delete builds_;  // cancels a running build and waits for its worker
  builds_ = nullptr;
  delete planController_;  // waits for its worker; draws on roadmapView_, so goes first
  planController_ = nullptr;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  addItem(file, "Open &scene...", QKeySequence("Ctrl+Shift+O"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, "Open scene", {},
        "Meshes (*.obj *.ply *.stl *.off *.gltf *.glb *.dae *.fbx *.3ds *.blend *.x3d);;"
        "All files (*)");
    if (!path.isEmpty()) openSceneFile(path);
  });
  addItem(file, "Open sce&nario...", QKeySequence("Ctrl+Shift+N"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open scenario", scenariosFolder(),
                                                      "Scenarios (*.json);;All files (*)");
    if (!path.isEmpty()) openScenarioFile(path);
  });
  addItem(file, "Save scenario...", QKeySequence(), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Save scenario", QString::fromStdString(docs_->current().name) + ".json",
        "Scenarios (*.json)");
    if (!path.isEmpty()) saveScenarioFile(path);
  });
  addItem(file, "Open &roadmap...", QKeySequence("Ctrl+Shift+R"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open roadmap", {},
                                                      "Roadmaps (*.vtpmap);;All files (*)");
    if (!path.isEmpty()) openRoadmapFile(path);
  });
  addItem(file, "Save roadm&ap...", QKeySequence(), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Save roadmap", QString::fromStdString(docs_->current().name) + ".vtpmap",
        "Roadmaps (*.vtpmap)");
    if (!path.isEmpty()) saveRoadmapFile(path);
  });
  recentMenu_ = file->addMenu("Recent &files");
  rebuildRecentMenu();
  file->addSeparator();
  addItem(file, "&Open case...", QKeySequence::Open, this, &MainWindow::openDialog);
  addItem(file, "&Save case...", QKeySequence::Save, this, &MainWindow::saveDialog);
  addItem(file, "&Export screenshot...", QKeySequence("Ctrl+E"), this, &MainWindow::exportDialog);
  addItem(file, "Export stage as &images...", QKeySequence("Ctrl+Shift+E"), this, [this] {
    const QString folder =
        QFileDialog::getExistingDirectory(this, "Export the stage's steps to", exportFolder());
    if (folder.isEmpty()) return;
    rememberExportFolder(folder + "/");
    const int last = stageBar_->last();
    exportStageImages(folder, 0, last, std::max(1, (last + 299) / 300));  // at most 300
  });
  addItem(file, "Export stage as &video...", QKeySequence("Ctrl+Alt+E"), this, [this] {
    QString path = QFileDialog::getSaveFileName(this, "Export the stage as a video",
                                                QDir(exportFolder()).filePath(stage() + ".ogv"),
                                                "Ogg Theora videos (*.ogv)");
    if (path.isEmpty()) return;
    rememberExportFolder(path);
    if (!path.endsWith(".ogv")) path += ".ogv";
    // The play range (Tools > Play from / to this step) at the play speed (auto: the stage's
    // own rate), at most 1800 frames.
    const int from = stageBar_->playFrom(), to = stageBar_->playTo();
    exportStageVideo(path, from, to, std::max(1, (to - from + 1800) / 1800),
                     std::min(stageBar_->stepsPerSecond(), 120));
  });
  file->addSeparator();
  addItem(file, "&Quit", QKeySequence::Quit, this, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undoGroup_->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoGroup_->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  buildScenesMenu(menuBar()->addMenu("S&cenes"));
  buildExamplesMenu(menuBar()->addMenu("E&xamples"));

  QMenu* tools = menuBar()->addMenu("&Tools");
  addItem(tools, "&Build roadmap", QKeySequence("Ctrl+B"), this, [this] { startBuild(); });
  addItem(tools, "Find a &disagreement...", QKeySequence("Ctrl+D"), this,
          &MainWindow::findDisagreementDialog);
  addItem(tools, "Step &forward", QKeySequence("Ctrl+Right"), this,
          [this] { setStep(step() + 1); });
  addItem(tools, "Step &back", QKeySequence("Ctrl+Left"), this, [this] { setStep(step() - 1); });
  addItem(tools, "&Play from this step", QKeySequence("Ctrl+["), this,
          [this] { stageBar_->setPlayFrom(step()); });
  addItem(tools, "Play &to this step", QKeySequence("Ctrl+]"), this,
          [this] { stageBar_->setPlayTo(step()); });
  addItem(tools, "Play the &whole stage", QKeySequence("Ctrl+\\"), this, [this] {
    // The range goes, and play starts again from the stage's first step.
    stageBar_->clearPlayRange();
    stageBar_->setStep(0);
    stageBar_->setPlaying(true);
  });

  QMenu* help = menuBar()->addMenu("&Help");
  addItem(help, "This &stage", QKeySequence(Qt::Key_F1), this, [this] {
    showHelp("This stage: " + stage(),
             stageTourHtml(stage()) + "<p>" + "Help &gt; Glossary explains the words.</p>");
  });
  addItem(help, "&Glossary", QKeySequence("Shift+F1"), this,
          [this] { showHelp("Glossary", glossaryHtml()); });
}

void MainWindow::setCameraPreset(CameraPreset preset) {
  vtkRenderer* ren = stage() == "predicate" ? view_->renderer() : roadmapView_->renderer();
  double b[6];
  ren->ComputeVisiblePropBounds(b);
  if (!(b[0] <= b[1])) return;  // nothing shown
  const Vec3 c{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  // The lab's cases are drawn Z up, scenes Y up.
  const bool zUp = stage() == "predicate";
  const Vec3 up = zUp ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
  const Vec3 front = zUp ? Vec3{0, -1, 0} : Vec3{0, 0, 1};
  const Vec3 side{1, 0, 0};
  Vec3 dir = up, viewUp = zUp ? Vec3{0, 1, 0} : Vec3{0, 0, -1};  // Top
  if (preset == CameraPreset::Front) {
    dir = front;
    viewUp = up;
  } else if (preset == CameraPreset::Side) {
    dir = side;
    viewUp = up;
  } else if (preset == CameraPreset::Isometric) {
    dir = normalized(up + front + side);
    viewUp = up;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(c.x, c.y, c.z);
  cam->SetPosition(c.x + dir.x, c.y + dir.y, c.z + dir.z);
  cam->SetViewUp(viewUp.x, viewUp.y, viewUp.z);
  ren->ResetCamera(b);  // keeps the direction, fits what is shown
  compare_->followSingleCamera(static_cast<double>(std::max(1, vtkWidget_->width())) /
                               std::max(1, vtkWidget_->height()));
  render();
}

void MainWindow::rebuildBookmarksMenu() {
  // Not clear(): the action being triggered may be one of these (Add bookmark rebuilds the
  // menu from its own slot), so the old ones go later, disabled and without shortcuts.
  for (QAction* old : bookmarksMenu_->actions()) {
    bookmarksMenu_->removeAction(old);
    old->setEnabled(false);
    old->setShortcut({});
    old->deleteLater();
  }
  addItem(bookmarksMenu_, "&Add bookmark...", QKeySequence("Ctrl+Shift+K"), this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, "Add bookmark",
        "A name for this camera (saved with the scenario):", QLineEdit::Normal,
        QString("view %1").arg(docs_->bookmarks().size() + 1), &ok);
    if (ok) addBookmark(name.trimmed());
  });
  if (!docs_->bookmarks().empty()) bookmarksMenu_->addSeparator();
  for (std::size_t k = 0; k < docs_->bookmarks().size(); ++k) {
    const QString name = QString::fromStdString(docs_->bookmarks()[k].name);
    addItem(bookmarksMenu_, name,
            k < 9 ? QKeySequence(QString("Alt+%1").arg(k + 1)) : QKeySequence(), this,
            [this, name] { goToBookmark(name); });
  }
}

bool MainWindow::addBookmark(const QString& name) {
  if (stage() == "predicate" || !docs_->current().mesh) {
    showError("Add bookmark", "Bookmarks keep cameras of a scene: open a scene or a scenario.");
    return false;
  }
  ScenarioBookmark b;
  b.name = name.toStdString();
  if (b.name.empty() || utf8Characters(b.name) > 80) {
    showError("Add bookmark", "A bookmark's name has 1 to 80 characters.");
    return false;
  }
  vtkCamera* cam = roadmapView_->renderer()->GetActiveCamera();
  double p[3], f[3], u[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(f);
  cam->GetViewUp(u);
  b.view = {{p[0], p[1], p[2]}, {f[0], f[1], f[2]}, {u[0], u[1], u[2]}};
  auto same = std::find_if(docs_->bookmarks().begin(), docs_->bookmarks().end(),
                           [&](const ScenarioBookmark& o) { return o.name == b.name; });
  if (same != docs_->bookmarks().end()) {
    *same = b;
  } else if (docs_->bookmarks().size() >= kMaxBookmarks) {
    showError("Add bookmark", QString("A scenario keeps at most %1 bookmarks.").arg(kMaxBookmarks));
    return false;
  } else {
    docs_->bookmarks().push_back(b);
  }
  rebuildBookmarksMenu();
  statusBar()->showMessage("Bookmark \"" + name + "\" kept (File > Save scenario saves it)");
  return true;
}

bool MainWindow::goToBookmark(const QString& name) {
  const std::string n = name.toStdString();
  const auto it = std::find_if(docs_->bookmarks().begin(), docs_->bookmarks().end(),
                               [&](const ScenarioBookmark& o) { return o.name == n; });
  if (it == docs_->bookmarks().end() || stage() == "predicate") return false;
  roadmapView_->setCamera(it->view.position, it->view.focalPoint, it->view.up);
  compare_->followSingleCamera(static_cast<double>(std::max(1, vtkWidget_->width())) /
                               std::max(1, vtkWidget_->height()));
  statusBar()->showMessage("Bookmark \"" + name + "\"");
  render();
  return true;
}

void MainWindow::showHelp(const QString& title, const QString& html) {
  auto* dialog = new QDialog(this);
  dialog->setObjectName("helpDialog");
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(title);
  auto* text = new QTextBrowser(dialog);
  text->setObjectName("helpText");
  text->setHtml(html);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(text);
  layout->addWidget(buttons);
  dialog->resize(560, 520);
  dialog->show();
}

void MainWindow::showError(const QString& title, const QString& text) {
  lastError_ = text;
  statusBar()->showMessage(title + ": " + text);
  if (!quiet_) QMessageBox::warning(this, title, text);
}

void MainWindow::setPresentationMode(bool on) {
  if (presentationAction_->isChecked() != on) {
    presentationAction_->setChecked(on);  // toggled() calls this again
    return;
  }
  static const QFont designed = QApplication::font();
  // Leaving restores the docks as they were before.
  if (on) layoutBeforePresentation_ = saveState();
  QFont f = designed;
  if (on) f.setPointSizeF(designed.pointSizeF() * kPresentationScale);
  QApplication::setFont(f);
  setViewStyle(ViewStyle{on ? kPresentationScale : 1.0, on});
  // The docks' panels grew with the font: widen the side docks to them once laid out.
  if (on)
    QTimer::singleShot(0, this, [this] { fitSideDocks(); });
  else if (!layoutBeforePresentation_.isEmpty()) {
    restoreState(layoutBeforePresentation_);  // as it was: not fitted again (resizeEvent)
    if (fitDocksTimer_ != nullptr) fitDocksTimer_->stop();
  }
  statusBar()->showMessage(on ? "Presentation mode: larger texts, black background (F5 leaves it)"
                              : "Presentation mode off");
  render();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  // Only a shown window that got wider (a smaller one squeezes the docks itself; the first
  // size, and a layout restored as it was, are kept as they are).
  if (!isVisible() || !event->oldSize().isValid() ||
      event->size().width() <= event->oldSize().width())
    return;
  if (fitDocksTimer_ == nullptr) {
    fitDocksTimer_ = new QTimer(this);
    fitDocksTimer_->setSingleShot(true);
    fitDocksTimer_->setInterval(80);
    connect(fitDocksTimer_, &QTimer::timeout, this, [this] { fitSideDocks(); });
  }
  fitDocksTimer_->start();
}

void MainWindow::fitSideDocks() {
  QList<QDockWidget*> docks;
  QList<int> widths;
  const int most = width() / 3;  // the 3D view keeps at least a third of the window
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    const Qt::DockWidgetArea area = dockWidgetArea(d);
    if (!d->isVisible() || d->isFloating() ||
        (area != Qt::LeftDockWidgetArea && area != Qt::RightDockWidgetArea))
      continue;
    auto* scroll = qobject_cast<QScrollArea*>(d->widget());
    if (scroll == nullptr || scroll->widget() == nullptr) continue;
    const int need = scroll->widget()->minimumSizeHint().width() +
                     scroll->verticalScrollBar()->sizeHint().width() + 2;
    docks << d;
    // Wider where the panel needs it (up to a third of the window), never narrower.
    widths << std::max(d->width(), std::min(need, most));
  }
  resizeDocks(docks, widths, Qt::Horizontal);
}

bool MainWindow::presentationMode() const {
  return presentationAction_->isChecked();
}

void MainWindow::render() {
  updateExplain();
  updatePlotCursor();
  if (compare_->active())
    compare_->render();
  else
    vtkWidget_->renderWindow()->Render();
}

}  // namespace vtp::studio
