#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QInputDialog>
#include <QKeyEvent>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>

#include <vtkCallbackCommand.h>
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

#include <cmath>

#include "case_panel.h"
#include "compare_widget.h"
#include "disagreement.h"
#include "help_texts.h"
#include "plan_controller.h"
#include "plan_panel.h"
#include "plan_runner.h"
#include "plot_panel.h"
#include "roadmap_builder.h"
#include "roadmap_panel.h"
#include "stage_bar.h"
#include "studio_options.h"
#include "timeline_scrub.h"
#include "verdict_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/scene/procedural.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/verdict_text.h"

#ifndef VTP_DATASETS_DIR
#define VTP_DATASETS_DIR "datasets"
#endif

namespace vtp::studio {
namespace {

// One undo step: the whole case before and after.
class SetCaseCommand : public QUndoCommand {
 public:
  SetCaseCommand(MainWindow* w, PredicateCase before, PredicateCase after, const QString& text,
                 bool resetCamera)
      : QUndoCommand(text),
        window_(w),
        before_(std::move(before)),
        after_(std::move(after)),
        resetCamera_(resetCamera) {}
  void undo() override { window_->applyCase(before_, resetCamera_); }
  void redo() override { window_->applyCase(after_, resetCamera_); }

 private:
  MainWindow* window_;
  PredicateCase before_;
  PredicateCase after_;
  bool resetCamera_;
};

// Forwards a handle widget's interaction events to the window.
class HandleObserver : public vtkCommand {
 public:
  static HandleObserver* New() { return new HandleObserver; }
  void Execute(vtkObject* caller, unsigned long event, void*) override {
    auto* w = vtkHandleWidget::SafeDownCast(caller);
    if (!w || !window) return;
    double p[3];
    w->GetHandleRepresentation()->GetWorldPosition(p);
    window->handleMoved(role, event, p);
  }
  MainWindow* window = nullptr;
  HandleRole role = HandleRole::Ball;
};

Vec3 handlePosition(const PredicateCase& c, HandleRole role) {
  switch (role) {
    case HandleRole::EndA:
      return c.kind == CaseKind::CircleCircle ? c.diskA.center : c.pointA;
    case HandleRole::EndB:
      return c.kind == CaseKind::PointCircle || c.kind == CaseKind::CircleCircle ? c.diskB.center
                                                                                 : c.pointB;
    case HandleRole::Ball:
      return c.kind == CaseKind::SegmentFrustum && !c.balls.empty() ? c.balls.front().center
                                                                    : c.ball.center;
    case HandleRole::Focus:
      return c.focus.value_or(Vec3{});
  }
  return {};
}

void setHandlePosition(PredicateCase& c, HandleRole role, const Vec3& p) {
  switch (role) {
    case HandleRole::EndA:
      c.pointA = p;
      c.diskA.center = p;
      break;
    case HandleRole::EndB:
      c.pointB = p;
      c.diskB.center = p;
      break;
    case HandleRole::Ball:
      if (c.kind == CaseKind::SegmentFrustum && !c.balls.empty())
        c.balls.front().center = p;
      else
        c.ball.center = p;
      break;
    case HandleRole::Focus:
      c.focus = p;
      break;
  }
}

// A menu entry with a shortcut calling f.
template <typename Ctx, typename F>
QAction* addItem(QMenu* menu, const QString& text, const QKeySequence& key, Ctx* ctx, F f) {
  QAction* a = menu->addAction(text);
  a->setShortcut(key);
  QObject::connect(a, &QAction::triggered, ctx, f);
  return a;
}

const char* roleName(HandleRole r) {
  switch (r) {
    case HandleRole::EndA:
      return "end A";
    case HandleRole::EndB:
      return "end B";
    case HandleRole::Ball:
      return "the ball";
    case HandleRole::Focus:
      return "the focus";
  }
  return "";
}

}  // namespace

struct ViewHandles {
  struct Handle {
    HandleRole role;
    vtkSmartPointer<vtkHandleWidget> widget;
    vtkSmartPointer<vtkPointHandleRepresentation3D> rep;
    vtkSmartPointer<HandleObserver> observer;
  };
  std::vector<Handle> handles;
};

namespace {

// A dock's panel inside a scroll area: a tall or wide panel scrolls instead of growing
// the window past the screen (at 1280 x 800 every stage fits).
QScrollArea* scrolling(QWidget* panel) {
  auto* area = new QScrollArea;
  area->setWidget(panel);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

}  // namespace

QString examplesFolder() {
  const QByteArray env = qgetenv("VTP_DATASETS");
  if (!env.isEmpty()) return QDir(QString::fromLocal8Bit(env)).filePath("predicate");
  return QDir(QStringLiteral(VTP_DATASETS_DIR)).filePath("predicate");
}

QString scenariosFolder() {
  const QByteArray env = qgetenv("VTP_DATASETS");
  if (!env.isEmpty()) return QDir(QString::fromLocal8Bit(env)).filePath("scenarios");
  return QDir(QStringLiteral(VTP_DATASETS_DIR)).filePath("scenarios");
}

PredicateCase defaultCase() {
  PredicateCase c;
  c.id = "lab";
  c.kind = CaseKind::CircleCircle;
  const double s = std::sqrt(0.5);
  c.diskA = {{-0.4, 0.0, 0.0}, {s, 0.0, s}, 1.0};
  c.diskB = {{0.4, 0.0, 0.0}, {s, 0.0, -s}, 1.0};
  c.pointA = c.diskA.center;
  c.pointB = c.diskB.center;
  c.ball = {{0.0, 0.9, 0.4}, 0.25};
  return c;
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      view_(std::make_unique<PredicateView>()),
      handles_(std::make_unique<ViewHandles>()),
      roadmapView_(std::make_unique<RoadmapView>()) {
  setWindowTitle("VTP Studio - Predicate Lab");
  setAcceptDrops(true);
  undo_ = new QUndoStack(this);
  settings_ = new QSettings(this);
  builder_ = new RoadmapBuilder(this);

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
  central_ = new QStackedWidget(this);
  central_->addWidget(vtkWidget_);
  compare_ = new CompareWidget(central_);
  central_->addWidget(compare_);
  central_->setCurrentWidget(vtkWidget_);
  setCentralWidget(central_);
  connect(compare_, &CompareWidget::leaveRequested, this, [this] { setCompareMode(false); });
  connect(compare_, &CompareWidget::seekRequested, this, [this](int frame) { setStep(frame); });
  // The camera stage's timeline: click or drag on it to seek.
  scrub_ = std::make_unique<TimelineScrub>(
      vtkWidget_->interactor(),
      [this](int x, int y) {
        return isPlanStage() && !compareMode_ ? planController_->view().timelineFrameAt(x, y) : -1;
      },
      [this](int frame) { setStep(frame); });

  // Handles for the draggable points; colours say what they move.
  const std::pair<HandleRole, Color> roles[] = {{HandleRole::EndA, palette::kDisk},
                                                {HandleRole::EndB, palette::kDisk},
                                                {HandleRole::Ball, palette::kBall},
                                                {HandleRole::Focus, palette::kFocus}};
  for (const auto& [role, color] : roles) {
    ViewHandles::Handle h{role, vtkSmartPointer<vtkHandleWidget>::New(),
                          vtkSmartPointer<vtkPointHandleRepresentation3D>::New(),
                          vtkSmartPointer<HandleObserver>::New()};
    h.rep->AllOff();
    h.rep->SetHandleSize(36);
    h.rep->GetProperty()->SetColor(color.r, color.g, color.b);
    h.rep->GetProperty()->SetLineWidth(2.0);
    h.rep->GetSelectedProperty()->SetColor(palette::kHighlight.r, palette::kHighlight.g,
                                           palette::kHighlight.b);
    h.widget->SetInteractor(vtkWidget_->interactor());
    h.widget->SetCurrentRenderer(view_->renderer());
    h.widget->SetRepresentation(h.rep);
    h.observer->window = this;
    h.observer->role = role;
    for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
                            vtkCommand::EndInteractionEvent})
      h.widget->AddObserver(e, h.observer);
    handles_->handles.push_back(h);
  }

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
  planController_ = new PlanController(*roadmapView_, vtkWidget_->interactor(), this);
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
  compareAction_ = viewMenu->addAction("Compare mode");
  compareAction_->setCheckable(true);
  compareAction_->setShortcut(QKeySequence("Ctrl+M"));
  compareAction_->setToolTip("Plan A and plan B of the same query side by side (plan stages)");
  connect(compareAction_, &QAction::triggered, this, [this](bool on) {
    if (!on) {
      setCompareMode(false);
    } else if (!compare_->view().plan(0)) {
      // No comparison yet: run the Plan dock's; compare mode opens when it is done.
      const QSignalBlocker block(compareAction_);
      compareAction_->setChecked(false);
      planPanel_->requestCompare();
    } else if (!setCompareMode(true)) {
      const QSignalBlocker block(compareAction_);
      compareAction_->setChecked(false);
    }
  });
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
  viewMenu->addAction("Reset camera", this, [this] {
    if (stage_ == "predicate") {
      applyCase(case_, true);
    } else {
      resetRoadmapCamera();
      if (compareMode_)
        compare_->matchCamera(roadmapView_->renderer()->GetActiveCamera(),
                              static_cast<double>(std::max(1, vtkWidget_->width())) /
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
  delete builder_;  // cancels a running build and waits for its worker
  builder_ = nullptr;
  delete planController_;  // waits for its worker; draws on roadmapView_, so goes first
  planController_ = nullptr;
  for (auto& h : handles_->handles) {
    h.widget->EnabledOff();
    h.widget->RemoveAllObservers();
  }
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
        this, "Save scenario", QString::fromStdString(doc_.name) + ".json", "Scenarios (*.json)");
    if (!path.isEmpty()) saveScenarioFile(path);
  });
  addItem(file, "Open &roadmap...", QKeySequence("Ctrl+Shift+R"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open roadmap", {},
                                                      "Roadmaps (*.vtpmap);;All files (*)");
    if (!path.isEmpty()) openRoadmapFile(path);
  });
  addItem(file, "Save roadm&ap...", QKeySequence(), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Save roadmap", QString::fromStdString(doc_.name) + ".vtpmap", "Roadmaps (*.vtpmap)");
    if (!path.isEmpty()) saveRoadmapFile(path);
  });
  recentMenu_ = file->addMenu("Recent &files");
  rebuildRecentMenu();
  file->addSeparator();
  addItem(file, "&Open case...", QKeySequence::Open, this, &MainWindow::openDialog);
  addItem(file, "&Save case...", QKeySequence::Save, this, &MainWindow::saveDialog);
  addItem(file, "&Export screenshot...", QKeySequence("Ctrl+E"), this, &MainWindow::exportDialog);
  addItem(file, "Export stage as &images...", QKeySequence("Ctrl+Shift+E"), this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, "Export the stage's steps to");
    if (folder.isEmpty()) return;
    const int last = stageBar_->last();
    exportStageImages(folder, 0, last, std::max(1, (last + 299) / 300));  // at most 300
  });
  file->addSeparator();
  addItem(file, "&Quit", QKeySequence::Quit, this, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, "&Redo");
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
  addItem(tools, "Play the &whole stage", QKeySequence("Ctrl+\\"), this,
          [this] { stageBar_->clearPlayRange(); });

  QMenu* help = menuBar()->addMenu("&Help");
  addItem(help, "This &stage", QKeySequence(Qt::Key_F1), this, [this] {
    showHelp("This stage: " + stage_,
             stageTourHtml(stage_) + "<p>" + "Help &gt; Glossary explains the words.</p>");
  });
  addItem(help, "&Glossary", QKeySequence("Shift+F1"), this,
          [this] { showHelp("Glossary", glossaryHtml()); });
}

void MainWindow::setCameraPreset(CameraPreset preset) {
  vtkRenderer* ren = stage_ == "predicate" ? view_->renderer() : roadmapView_->renderer();
  double b[6];
  ren->ComputeVisiblePropBounds(b);
  if (!(b[0] <= b[1])) return;  // nothing shown
  const Vec3 c{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  // The lab's cases are drawn Z up, scenes Y up.
  const bool zUp = stage_ == "predicate";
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
  if (compareMode_)
    compare_->matchCamera(cam, static_cast<double>(std::max(1, vtkWidget_->width())) /
                                   std::max(1, vtkWidget_->height()));
  render();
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

// One entry per JSON file of datasets/predicate, named after the file.
void MainWindow::buildExamplesMenu(QMenu* menu) {
  const QDir dir(examplesFolder());
  const QStringList files = dir.entryList({"*.json"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) {
    menu->addAction("(no examples in " + dir.path() + ")")->setEnabled(false);
    return;
  }
  menu->setToolTipsVisible(true);
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    QAction* action = menu->addAction(QFileInfo(f).completeBaseName(), this,
                                      [this, path] { openCaseFile(path); });
    // The example's description as its tooltip and status tip (the first case's).
    try {
      const std::vector<PredicateCase> cases = readPredicateCases(path.toStdString());
      if (!cases.empty() && !cases.front().description.empty()) {
        const QString d = QString::fromStdString(cases.front().description);
        action->setToolTip("<p style='white-space:normal'>" + d.toHtmlEscaped() + "</p>");
        action->setStatusTip(d);
      }
    } catch (const std::exception&) {
      // A broken example still gets its entry: opening it shows the message.
    }
  }
}

void MainWindow::showError(const QString& title, const QString& text) {
  lastError_ = text;
  statusBar()->showMessage(title + ": " + text);
  if (!quiet_) QMessageBox::warning(this, title, text);
}

bool MainWindow::openCaseFile(const QString& path, const QString& caseId) {
  try {
    const std::vector<PredicateCase> cases = readPredicateCases(path.toStdString());
    if (cases.empty()) throw UsageError("the file has no cases");
    QString id = caseId;
    if (id.isEmpty() && cases.size() > 1 && !quiet_) {
      QStringList ids;
      for (const auto& c : cases)
        ids << QString::fromStdString(c.id);
      bool ok = false;
      id = QInputDialog::getItem(this, "Open case", "The file has several cases; show:", ids, 0,
                                 false, &ok);
      if (!ok) return false;
    }
    const PredicateCase c = studio::loadCase(path.toStdString(), id.toStdString());
    currentPath_ = path;
    setStage("predicate");
    loadCase(c, "Open " + QFileInfo(path).fileName());
    setStep(0);  // a new case opens with no step highlighted, not at the last case's step
    addRecent(path);
    statusBar()->showMessage("Opened " + path + "   " +
                             QString::fromStdString(verdictSummary(view_->result())));
    return true;
  } catch (const std::exception& e) {
    showError("Cannot open case", path + "\n" + QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::saveCaseFile(const QString& path) {
  try {
    writeFileAtomically(path.toStdString(), toJson(std::vector<PredicateCase>{case_}));
    currentPath_ = path;
    statusBar()->showMessage("Saved " + path);
    return true;
  } catch (const std::exception& e) {
    showError("Cannot save case", QString::fromUtf8(e.what()));
    return false;
  }
}

QImage MainWindow::grabView() {
  render();
  if (compareMode_) return compare_->grab().toImage();  // both views, banner and table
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
  QProgressDialog progress("Exporting the " + stage_ + " stage as images...", "Cancel", 0, count,
                           this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  int written = 0;
  for (int k = 0; k < count && !progress.wasCanceled(); ++k) {
    const int s = from + k * by;
    setStep(s);
    const QString path =
        QDir(folder).filePath(QString("%1_%2.png").arg(stage_).arg(s, 4, 10, QChar('0')));
    if (!grabView().save(path, "PNG")) {
      showError("Cannot export images", "Writing " + path + " failed.");
      break;
    }
    ++written;
    progress.setValue(k + 1);
    QApplication::processEvents();
  }
  setStep(original);
  statusBar()->showMessage(QString("Exported %1 images of the %2 stage to %3 (make a video: "
                                   "ffmpeg -framerate 10 -pattern_type glob -i '%2_*.png' out.mp4)")
                               .arg(written)
                               .arg(stage_, folder));
  return written;
}

void MainWindow::openDialog() {
  const QString path = QFileDialog::getOpenFileName(this, "Open case", examplesFolder(),
                                                    "Predicate cases (*.json);;All files (*)");
  if (!path.isEmpty()) openCaseFile(path);
}

void MainWindow::saveDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, "Save case",
      currentPath_.isEmpty() ? QString::fromStdString(case_.id) + ".json" : currentPath_,
      "Predicate cases (*.json)");
  if (!path.isEmpty()) saveCaseFile(path);
}

void MainWindow::exportDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, "Export screenshot", QString::fromStdString(case_.id) + ".png", "PNG images (*.png)");
  if (!path.isEmpty()) exportScreenshot(path);
}

void MainWindow::findDisagreementDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle("Find a disagreement");
  auto* form = new QFormLayout(&dialog);
  auto* first = new QComboBox(&dialog);
  auto* second = new QComboBox(&dialog);
  for (Strategy s : kAllStrategies) {
    first->addItem(QString::fromUtf8(name(s).data()), static_cast<int>(s));
    second->addItem(QString::fromUtf8(name(s).data()), static_cast<int>(s));
  }
  first->setCurrentIndex(0);   // thesis
  second->setCurrentIndex(2);  // hull
  auto* kind = new QComboBox(&dialog);
  kind->addItem("any connection");
  kind->addItem("point-point");
  kind->addItem("point-circle");
  kind->addItem("circle-circle");
  auto* seed = new QSpinBox(&dialog);
  seed->setRange(0, 1'000'000'000);
  seed->setValue(1);
  auto* tries = new QSpinBox(&dialog);
  tries->setRange(1, 10'000'000);
  tries->setValue(200'000);
  form->addRow("First strategy", first);
  form->addRow("Second strategy", second);
  form->addRow("Kind", kind);
  form->addRow("Seed", seed);
  form->addRow("Give up after", tries);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;

  const auto a = static_cast<Strategy>(first->currentData().toInt());
  const auto b = static_cast<Strategy>(second->currentData().toInt());
  std::optional<CaseKind> k;
  if (kind->currentIndex() > 0) k = static_cast<CaseKind>(kind->currentIndex() - 1);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const auto found =
      findDisagreement(a, b, static_cast<std::uint64_t>(seed->value()), tries->value(), k);
  QApplication::restoreOverrideCursor();
  if (!found) {
    showError("Find a disagreement", QString("%1 and %2 agree on all %3 cases of seed %4.")
                                         .arg(first->currentText(), second->currentText())
                                         .arg(tries->value())
                                         .arg(seed->value()));
    return;
  }
  loadCase(found->found, "Find a disagreement");
  statusBar()->showMessage(QString("Found after %1 cases: ").arg(found->tries) +
                           QString::fromStdString(verdictSummary(view_->result())));
}

void MainWindow::loadCase(const PredicateCase& c, const QString& undoText) {
  undo_->push(new SetCaseCommand(this, case_, c, undoText, true));
}

void MainWindow::editCase(const PredicateCase& c, const QString& undoText) {
  undo_->push(new SetCaseCommand(this, case_, c, undoText, false));
}

void MainWindow::applyCase(const PredicateCase& c, bool resetCamera) {
  case_ = c;
  view_->setCase(c);
  if (resetCamera) {
    const double h = std::max(1, vtkWidget_->height());
    view_->resetCamera(std::max(1, vtkWidget_->width()) / h);
  }
  casePanel_->setCase(c);
  verdictPanel_->showResult(view_->result(), view_->trace(), view_->step());
  verdictPanel_->showClaims(c, view_->result());
  statusBar()->showMessage(QString::fromStdString(verdictSummary(view_->result())));
  if (stage_ == "predicate") stageBar_->setRange(view_->stepCount(), view_->step());
  updateHandles();
  render();
}

void MainWindow::setStep(int step) {
  if (isPlanStage()) {
    PlanView& pv = planController_->view();
    pv.setStep(step);
    if (compareMode_) {
      CompareView& cv = compare_->view();
      cv.setStep(step);
      stageBar_->setRange(cv.lastStep(), cv.step());
      statusBar()->showMessage("A: " + QString::fromStdString(cv.view(0).stepText()) +
                               "   |   B: " + QString::fromStdString(cv.view(1).stepText()));
    } else {
      stageBar_->setRange(pv.lastStep(), pv.step());
      statusBar()->showMessage(QString::fromStdString(pv.stepText()));
    }
    render();
    return;
  }
  if (stage_ != "predicate") {
    roadmapView_->setStep(step);
    stageBar_->setRange(roadmapView_->lastStep(), roadmapView_->step());
    showRoadmapStatus();
    render();
    return;
  }
  view_->setStep(step);
  stageBar_->setRange(view_->stepCount(), view_->step());
  verdictPanel_->showResult(view_->result(), view_->trace(), view_->step());
  const std::string t = stepText(view_->trace(), view_->step());
  if (!t.empty()) statusBar()->showMessage(QString::fromStdString(t));
  render();
}

bool MainWindow::isPlanStage() const {
  return planStageFromName(stage_.toStdString()).has_value();
}

int MainWindow::step() const {
  if (isPlanStage() && compareMode_) return compare_->view().step();
  if (isPlanStage()) return planController_->view().step();
  return stage_ == "predicate" ? view_->step() : roadmapView_->step();
}

void MainWindow::updateHandles() {
  for (auto& h : handles_->handles) {
    const bool on =
        stage_ == "predicate" && (h.role != HandleRole::Focus || case_.focus.has_value());
    const Vec3 p = handlePosition(case_, h.role);
    double pos[3] = {p.x, p.y, p.z};
    h.rep->SetWorldPosition(pos);
    h.rep->SetPlaceFactor(1.0);
    h.widget->SetEnabled(on ? 1 : 0);
  }
  planController_->setHandlesEnabled(isPlanStage());
}

void MainWindow::handleMoved(HandleRole role, unsigned long event, const double position[3]) {
  if (event == vtkCommand::StartInteractionEvent) {
    dragStart_ = case_;
    return;
  }
  PredicateCase c = case_;
  setHandlePosition(c, role, {position[0], position[1], position[2]});
  if (event == vtkCommand::InteractionEvent) {
    // Live update while dragging; one undo step at the end.
    case_ = c;
    view_->setCase(c);
    casePanel_->setCase(c);
    verdictPanel_->showResult(view_->result(), view_->trace(), view_->step());
    verdictPanel_->showClaims(c, view_->result());
    statusBar()->showMessage(QString::fromStdString(verdictSummary(view_->result())));
    return;
  }
  if (event == vtkCommand::EndInteractionEvent) {
    case_ = dragStart_;
    editCase(c, QString("Move ") + roleName(role));
  }
}

void MainWindow::render() {
  if (compareMode_)
    compare_->render();
  else
    vtkWidget_->renderWindow()->Render();
}

// --- Roadmap stages ----------------------------------------------------------------------

void MainWindow::buildRoadmapDocks() {
  // The stage bar above the view.
  stageBar_ = new StageBar(this);
  auto* bar = new QToolBar("Stages", this);
  bar->setObjectName("stageToolBar");
  bar->setMovable(false);
  bar->addWidget(stageBar_);
  addToolBar(Qt::TopToolBarArea, bar);
  connect(stageBar_, &StageBar::stageChanged, this, &MainWindow::setStage);
  connect(stageBar_, &StageBar::stepChanged, this, &MainWindow::setStep);

  roadmapPanel_ = new RoadmapPanel(this);
  roadmapDock_ = new QDockWidget("Roadmap parameters", this);
  roadmapDock_->setObjectName("roadmapDock");
  roadmapDock_->setWidget(scrolling(roadmapPanel_));
  addDockWidget(Qt::LeftDockWidgetArea, roadmapDock_);
  connect(roadmapPanel_, &RoadmapPanel::buildRequested, this, [this] { startBuild(); });

  inspector_ = new QPlainTextEdit(this);
  inspector_->setObjectName("inspector");
  inspector_->setReadOnly(true);
  inspector_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  inspector_->setPlaceholderText("Click a sphere, portal or edge in the view.");
  inspectorDock_ = new QDockWidget("Inspector", this);
  inspectorDock_->setObjectName("inspectorDock");
  inspectorDock_->setWidget(scrolling(inspector_));
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock_);

  // Layer toggles and display options.
  auto* layers = new QWidget(this);
  auto* box = new QVBoxLayout(layers);
  for (const std::string& name : roadmapLayerNames()) {
    auto* check = new QCheckBox(QString::fromStdString(name), layers);
    check->setObjectName("layer." + QString::fromStdString(name));
    check->setChecked(true);
    connect(check, &QCheckBox::toggled, this, [this, name](bool on) {
      roadmapView_->setLayerVisible(name, on);
      render();
    });
    box->addWidget(check);
  }
  auto* wire = new QCheckBox("spheres as wireframe", layers);
  wire->setObjectName("sphereWireframe");
  connect(wire, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setSphereStyle(on ? SphereStyle::Wireframe : SphereStyle::Translucent);
    render();
  });
  auto* meshWire = new QCheckBox("mesh edges", layers);
  meshWire->setObjectName("meshWireframe");
  connect(meshWire, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setMeshWireframe(on);
    render();
  });
  auto* peel = new QCheckBox("depth peeling (slow on llvmpipe)", layers);
  peel->setObjectName("depthPeeling");
  connect(peel, &QCheckBox::toggled, this, [this](bool on) {
    roadmapView_->setDepthPeeling(on);
    render();
  });
  box->addSpacing(6);
  box->addWidget(wire);
  box->addWidget(meshWire);
  box->addWidget(peel);
  box->addStretch(1);
  layersDock_ = new QDockWidget("Layers", this);
  layersDock_->setObjectName("layersDock");
  layersDock_->setWidget(scrolling(layers));
  addDockWidget(Qt::RightDockWidgetArea, layersDock_);

  connect(builder_, &RoadmapBuilder::progressed, this, &MainWindow::onBuildProgress);
  connect(builder_, &RoadmapBuilder::finished, this, &MainWindow::onBuildFinished);
  connect(builder_, &RoadmapBuilder::cancelled, this,
          [this] { onBuildEnded("Build cancelled; the previous roadmap is kept."); });
  connect(builder_, &RoadmapBuilder::failed, this, [this](const QString& m) {
    onBuildEnded("Build failed: " + m);
    showError("Build failed", m);
  });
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

void MainWindow::setStage(const QString& name) {
  const auto planStage = planStageFromName(name.toStdString());
  if (name != "predicate" && !roadmapStageFromName(name.toStdString()) && !planStage) {
    showError("Stage", "unknown stage \"" + name + "\"");
    return;
  }
  if (compareMode_ && !planStage) setCompareMode(false);  // compare mode is for plan stages
  vtkRenderWindow* window = vtkWidget_->renderWindow();
  const bool wasPredicate = stage_ == "predicate";
  const bool toPredicate = name == "predicate";
  if (wasPredicate != toPredicate) {
    if (wasPredicate) {
      view_->detach(window);
      roadmapView_->attach(window);
      planController_->view().attachCameraView(window);
    } else {
      planController_->view().detachCameraView(window);
      roadmapView_->detach(window);
      view_->attach(window);
    }
    vtkWidget_->interactor()->GetInteractorStyle()->SetDefaultRenderer(
        toPredicate ? view_->renderer() : roadmapView_->renderer());
  }
  stage_ = name;
  PlanView& pv = planController_->view();
  if (planStage) {
    roadmapView_->setStage(RoadmapStage::Scene);
    pv.setShown(true);
    pv.setStage(*planStage);
    if (compareMode_) compare_->view().setStage(*planStage);
    if (!pv.plan() && planController_->canPlan() && !planController_->busy())
      planController_->requestPlan();
    if (!planController_->canPlan())
      statusBar()->showMessage("Build or open the roadmap first (Roadmap parameters > Build).");
  } else {
    pv.setShown(false);
    if (!toPredicate) roadmapView_->setStage(*roadmapStageFromName(name.toStdString()));
  }
  setWindowTitle(toPredicate
                     ? "VTP Studio - Predicate Lab"
                     : "VTP Studio - " +
                           QString::fromStdString(doc_.name.empty() ? "no scene" : doc_.name) +
                           (compareMode_ ? " - compare mode" : ""));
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
  stageBar_->setNaturalRate(stage_ == "camera" ? CameraParams{}.frameRate : 0.0);
  if (isPlanStage() && compareMode_)
    stageBar_->setRange(compare_->view().lastStep(), compare_->view().step());
  else if (isPlanStage())
    stageBar_->setRange(planController_->view().lastStep(), planController_->view().step());
  else if (stage_ == "predicate")
    stageBar_->setRange(view_->stepCount(), view_->step());
  else
    stageBar_->setRange(roadmapView_->lastStep(), roadmapView_->step());
}

void MainWindow::updateDocks() {
  const bool predicate = stage_ == "predicate";
  caseDock_->setVisible(predicate);
  verdictDock_->setVisible(predicate);
  roadmapDock_->setVisible(!predicate && !compareMode_);
  layersDock_->setVisible(!predicate && !isPlanStage());
  inspectorDock_->setVisible(!predicate && !isPlanStage());
  planDock_->setVisible(isPlanStage());
  plotDock_->setVisible(isPlanStage());
}

void MainWindow::resetRoadmapCamera() {
  if (doc_.scenario && doc_.scenario->view) {
    const ScenarioView& v = *doc_.scenario->view;
    roadmapView_->setCamera(v.position, v.focalPoint, v.up);
  } else {
    roadmapView_->resetCamera(std::max(1, vtkWidget_->width()) /
                              static_cast<double>(std::max(1, vtkWidget_->height())));
  }
}

void MainWindow::showRoadmapStatus() {
  statusBar()->showMessage(QString::fromStdString(roadmapView_->stepText()));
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

bool MainWindow::startBuild() {
  if (isBuilding()) {
    showError("Build roadmap", "A build is running; cancel it first.");
    return false;
  }
  if (!doc_.mesh) {
    showError("Build roadmap", "There is no scene: open a scene or a scenario first.");
    return false;
  }
  const BuildSettings s = roadmapPanel_->settings();
  if (!(s.sampler.rMax >= s.sampler.rMin)) {
    showError("Build roadmap", "r max must be at least r min.");
    return false;
  }
  if (!builder_->start(doc_, s)) return false;
  buildGeneration_ = generation_;
  roadmapPanel_->setBuilding(true);
  if (!progress_) {
    progress_ = new QProgressDialog(this);
    progress_->setObjectName("buildProgress");
    progress_->setWindowTitle("Building roadmap");
    progress_->setRange(0, 1000);
    progress_->setWindowModality(Qt::NonModal);  // the window stays usable
    progress_->setMinimumDuration(0);
    progress_->setAutoClose(false);
    progress_->setAutoReset(false);
    connect(progress_, &QProgressDialog::canceled, this, &MainWindow::cancelBuild);
  }
  progress_->setLabelText("Building the roadmap of " + QString::fromStdString(doc_.name) + "...");
  progress_->setValue(0);
  progress_->show();
  statusBar()->showMessage("Building the roadmap of " + QString::fromStdString(doc_.name) + "...");
  return true;
}

void MainWindow::cancelBuild() {
  if (!isBuilding()) return;
  builder_->cancel();
  if (progress_) progress_->setLabelText("Cancelling...");
  statusBar()->showMessage("Cancelling the build...");
}

bool MainWindow::isBuilding() const {
  return builder_ && builder_->running();
}

void MainWindow::onBuildProgress(double fraction, const QString& stage) {
  if (!progress_ || builder_->cancelRequested()) return;
  progress_->setValue(static_cast<int>(std::lround(fraction * 1000.0)));
  const bool table = stage == "visibility";
  const QString what = table ? "visibility table" : stage;
  QString label = QString("Building the roadmap of %1: %2 (%3 %)")
                      .arg(QString::fromStdString(doc_.name), what)
                      .arg(fraction * 100.0, 0, 'f', 0);
  const QString note = table ? builder_->latestNote() : QString();
  if (!note.isEmpty()) label += "\n" + note;
  progress_->setLabelText(label);
}

void MainWindow::onBuildEnded(const QString& message) {
  roadmapPanel_->setBuilding(false);
  if (progress_) progress_->hide();
  statusBar()->showMessage(message);
  roadmapPanel_->setSummary(message);
}

void MainWindow::onBuildFinished(std::shared_ptr<const Roadmap> map, const BuildStats& stats) {
  if (buildGeneration_ != generation_) {
    onBuildEnded("A build for the previous scene finished; it was discarded.");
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
          .arg(stats.raysPerS / 1e6, 0, 'f', 1);
  setRoadmap(std::move(map));
  onBuildEnded(text);
}

void MainWindow::setRoadmap(std::shared_ptr<const Roadmap> map) {
  if (compareMode_) setCompareMode(false);  // its plans are of the previous roadmap
  roadmap_ = std::move(map);
  roadmapView_->setRoadmap(roadmap_);
  try {
    planController_->setRoadmap(roadmap_);
  } catch (const std::exception& e) {
    showError("Planner", QString::fromStdString(e.what()));
  }
  inspector_->clear();
  if (isPlanStage()) {
    planController_->requestPlan();
    roadmapView_->setStage(RoadmapStage::Scene);
    updateStageBar();
    render();
    return;
  }
  if (stage_ == "predicate" || stage_ == "scene") setStage("spheres");
  // A new roadmap shows the whole stage (every sphere, portal, edge).
  if (roadmapView_->stage() != RoadmapStage::Visibility)
    roadmapView_->setStep(roadmapView_->lastStep());
  updateStageBar();
  showRoadmapStatus();
  render();
}

// --- Plan stages -------------------------------------------------------------------------

void MainWindow::buildPlanDock() {
  planPanel_ = new PlanPanel(this);
  planDock_ = new QDockWidget("Plan", this);
  planDock_->setObjectName("planDock");
  planDock_->setWidget(scrolling(planPanel_));
  addDockWidget(Qt::RightDockWidgetArea, planDock_);
  plotPanel_ = new PlotPanel(this);
  plotDock_ = new QDockWidget("Plots", this);
  plotDock_->setObjectName("plotDock");
  plotDock_->setWidget(scrolling(plotPanel_));
  addDockWidget(Qt::RightDockWidgetArea, plotDock_);
  tabifyDockWidget(planDock_, plotDock_);
  planDock_->raise();
  PlanController* pc = planController_;
  connect(planPanel_, &PlanPanel::openInLabRequested, this, [this] { openEdgeTestInLab(); });
  connect(planPanel_, &PlanPanel::planRequested, this, [this] {
    if (!planController_->requestPlan())
      showError("Plan", "There is no roadmap to plan on: build or open one first.");
    planPanel_->showRecords(planController_->latest().get(), planController_->busy());
  });
  connect(planPanel_, &PlanPanel::parametersChanged, this,
          [this, pc](Strategy s, double alpha, double rc) {
            Query q = pc->query();
            q.strategy = s;
            q.alpha = alpha;
            // A roadmap serves cameras up to its own radius (SPEC 2.0): a larger one needs a
            // roadmap built for it; offer that, else keep the radius the query had.
            if (roadmap_ && rc > roadmap_->cameraRadius) {
              const QString text =
                  QString(
                      "The roadmap was built for camera radius %1 m and serves cameras up to "
                      "that radius; a camera of %2 m needs a roadmap built for it.\n\n"
                      "Rebuild the roadmap with camera radius %2 m?")
                      .arg(roadmap_->cameraRadius, 0, 'g', 4)
                      .arg(rc, 0, 'g', 4);
              lastError_ = text;
              const bool rebuild =
                  !quiet_ &&
                  QMessageBox::question(this, "Camera radius", text,
                                        QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
              if (rebuild) {
                BuildSettings b = roadmapPanel_->settings();
                b.cameraRadius = rc;
                roadmapPanel_->setSettings(b);
                q.cameraRadius = rc;
                pc->setQuery(q, pc->obstacles());
                startBuild();
              } else {
                statusBar()->showMessage("Camera radius: kept at " +
                                         QString::number(q.cameraRadius, 'g', 4) +
                                         " m (the roadmap's is " +
                                         QString::number(roadmap_->cameraRadius, 'g', 4) + " m)");
                pc->setQuery(q, pc->obstacles());
                planPanel_->setQuery(pc->query(), pc->obstacles());
              }
              return;
            }
            q.cameraRadius = rc;
            pc->setQuery(q, pc->obstacles());
          });
  connect(planPanel_, &PlanPanel::heuristicChanged, this, [pc](Heuristic h) {
    Query q = pc->query();
    q.heuristic = h;
    pc->setQuery(q, pc->obstacles());
  });
  connect(planPanel_, &PlanPanel::addObstacleRequested, pc, &PlanController::addObstacle);
  connect(planPanel_, &PlanPanel::deleteObstacleRequested, this, [this](int k) {
    if (!planController_->deleteObstacle(k)) showError("Delete obstacle", "No obstacle selected.");
  });
  connect(planPanel_, &PlanPanel::obstacleEdited, this,
          [this](int k, double radius, const Vec3& velocity) {
            if (!planController_->setObstacle(k, radius, velocity))
              showError("Obstacle", "The radius must be positive.");
          });
  connect(pc, &PlanController::queryChanged, this, [this] {
    planPanel_->setQuery(planController_->query(), planController_->obstacles());
    planPanel_->showRecords(planController_->latest().get(), planController_->busy());
    render();
  });
  connect(pc, &PlanController::planned, this, [this] { onPlanned(); });
  connect(planPanel_, &PlanPanel::compareRequested, this, [this](Strategy st, double alpha) {
    if (!planController_->requestCompare(st, alpha)) {
      showError("Compare", "There is no roadmap to plan on: build or open one first.");
      return;
    }
    compareAsked_ = true;
    compare_->setBusy(true);
    statusBar()->showMessage("Comparing: planning the query with " +
                             QString::fromUtf8(name(st).data()) +
                             QString(", alpha %1 ...").arg(alpha, 0, 'f', 2));
  });
  connect(pc, &PlanController::compared, this, &MainWindow::onCompared);
}

void MainWindow::onCompared(std::shared_ptr<const PlanRecords> a,
                            std::shared_ptr<const PlanRecords> b) {
  planPanel_->showComparison(*a, *b);
  compare_->setBusy(planController_->comparing());
  if (!doc_.mesh || !roadmap_) return;
  compare_->setScene(doc_.mesh, doc_.domain, doc_.name);
  compare_->setRoadmap(roadmap_);
  compare_->showPlans(std::move(a), std::move(b));
  if (compareAsked_ && isPlanStage()) {
    compareAsked_ = false;
    setCompareMode(true);
    return;
  }
  if (compareMode_) {
    updateStageBar();
    render();
  }
}

bool MainWindow::setCompareMode(bool on) {
  const auto planStage = planStageFromName(stage_.toStdString());
  if (on && (!planStage || !compare_->view().plan(0) || !compare_->view().plan(1))) return false;
  if (on == compareMode_) return true;
  vtkCamera* single = roadmapView_->renderer()->GetActiveCamera();
  CompareView& cv = compare_->view();
  compareMode_ = on;
  updateDocks();  // compare mode makes room: no roadmap parameters dock
  if (on) {
    // The same camera as the single view, the same stage and step.
    central_->setCurrentWidget(compare_);
    compare_->matchCamera(single, static_cast<double>(std::max(1, vtkWidget_->width())) /
                                      std::max(1, vtkWidget_->height()));
    cv.setStage(*planStage);
    cv.setStep(planController_->view().step());
  } else {
    // Back to the single view, looking the way the comparison was orbited.
    single->DeepCopy(cv.camera());
    single->SetViewAngle(compare_->referenceAngle());
    roadmapView_->renderer()->ResetCameraClippingRange();
    central_->setCurrentWidget(vtkWidget_);
  }
  {
    const QSignalBlocker block(compareAction_);
    compareAction_->setChecked(on);
  }
  QString title = windowTitle();
  title.remove(" - compare mode");
  setWindowTitle(on ? title + " - compare mode" : title);
  if (on)
    statusBar()->showMessage("Compare mode: A " + QString::fromStdString(planLabel(*cv.plan(0))) +
                             " (left) vs B " + QString::fromStdString(planLabel(*cv.plan(1))) +
                             " (right). Leave compare mode (Esc) for the single view.");
  else
    statusBar()->showMessage("Left compare mode.");
  updateStageBar();
  render();
  return true;
}

bool MainWindow::openEdgeTestInLab() {
  PlanView& pv = planController_->view();
  const int k = pv.shownEdgeTest();
  std::optional<PredicateCase> c;
  if (k >= 0 && roadmap_ && pv.plan()) c = edgeTestCase(*roadmap_, *pv.plan(), k);
  if (!c) {
    showError("Open in Predicate Lab",
              "Show an edge test first: the obstacles stage, with a plan that has obstacles.");
    return false;
  }
  setStage("predicate");
  loadCase(*c, "Edge test " + QString::number(k + 1) + " from the plan");
  return true;
}

void MainWindow::onPlanned() {
  planPanel_->showRecords(planController_->latest().get(), planController_->busy());
  plotPanel_->showRecords(planController_->latest().get());
  if (compareMode_ && planController_->requestCompare(planController_->compareStrategy(),
                                                      planController_->compareAlpha()))
    compare_->setBusy(true);  // the query changed: compare it again
  if (!isPlanStage()) return;
  PlanView& pv = planController_->view();
  // A new plan shows its whole stage; the camera stage starts at frame 0.
  if (pv.stage() != PlanStage::Camera && pv.stage() != PlanStage::Cones) pv.setStep(pv.lastStep());
  updateStageBar();
  const PlanRecords* latest = planController_->latest().get();
  if (latest != nullptr && latest->verdict.status != PlanVerdict::Status::Ok) {
    lastError_ = QString::fromStdString(latest->verdict.reason);
    statusBar()->showMessage(lastError_);
  } else {
    statusBar()->showMessage(QString::fromStdString(pv.countsText()));
  }
  render();
}

void MainWindow::resetPlanQuery() {
  Query q;
  std::vector<Obstacle> obstacles;
  if (doc_.scenario) {
    q = scenarioQuery(*doc_.scenario);
    obstacles = scenarioObstacles(*doc_.scenario);
  } else {
    const Vec3 c = (doc_.domain.lo + doc_.domain.hi) * 0.5;
    const Vec3 d = doc_.domain.hi - doc_.domain.lo;
    q.focus = c;
    q.start = c - Vec3{d.x * 0.4, 0.0, 0.0};
    q.goal = c + Vec3{d.x * 0.4, 0.0, 0.0};
    // The camera radius the roadmap will be built for (the Roadmap and Plan docks agree).
    q.cameraRadius = roadmapPanel_->settings().cameraRadius;
  }
  planController_->setQuery(q, obstacles);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // The window's shortcuts (Ctrl+Right / Ctrl+Left step, Ctrl+B build, ...) also when the
  // 3D view has the focus: there the key reached VTK's interactor and no action fired.
  if (watched == vtkWidget_ && event->type() == QEvent::KeyPress) {
    const auto* e = static_cast<QKeyEvent*>(event);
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
      } else if (stage_ != "predicate" && (e->pos() - clickStart_).manhattanLength() <= 3) {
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
  if (stage_ == "predicate") return {};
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
  inspector_->setPlainText(roadmap_ ? QString::fromStdString(describePick(*roadmap_, p)) : "");
  if (p.kind == RoadmapPick::Kind::None)
    statusBar()->showMessage("Nothing picked there.");
  else
    statusBar()->showMessage("Picked " + inspector_->toPlainText().section('\n', 0, 0));
  render();
  return p;
}

}  // namespace vtp::studio
