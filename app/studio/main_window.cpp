#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSpinBox>
#include <QStatusBar>
#include <QUndoStack>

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
#include "disagreement.h"
#include "studio_options.h"
#include "verdict_panel.h"
#include "vtp/io/predicate_json.h"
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

QString examplesFolder() {
  const QByteArray env = qgetenv("VTP_DATASETS");
  if (!env.isEmpty()) return QDir(QString::fromLocal8Bit(env)).filePath("predicate");
  return QDir(QStringLiteral(VTP_DATASETS_DIR)).filePath("predicate");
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
      handles_(std::make_unique<ViewHandles>()) {
  setWindowTitle("VTP Studio - Predicate Lab");
  undo_ = new QUndoStack(this);

  // The 3D view.
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkWidget_->setRenderWindow(window);
  view_->attach(window);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkWidget_->interactor()->SetInteractorStyle(style);
  setCentralWidget(vtkWidget_);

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
  caseDock->setObjectName("caseDock");
  caseDock->setWidget(casePanel_);
  addDockWidget(Qt::LeftDockWidgetArea, caseDock);
  verdictPanel_ = new VerdictPanel(this);
  auto* verdictDock = new QDockWidget("Verdicts", this);
  verdictDock->setObjectName("verdictDock");
  verdictDock->setWidget(verdictPanel_);
  addDockWidget(Qt::RightDockWidgetArea, verdictDock);
  connect(casePanel_, &CasePanel::caseEdited, this,
          [this](const PredicateCase& c) { editCase(c, "Edit case"); });
  connect(verdictPanel_, &VerdictPanel::stepRequested, this, &MainWindow::setStep);

  buildMenus();
  QMenu* viewMenu = menuBar()->addMenu("&View");
  viewMenu->addAction(caseDock->toggleViewAction());
  viewMenu->addAction(verdictDock->toggleViewAction());
  viewMenu->addAction("Reset camera", this, [this] { applyCase(case_, true); });

  resize(1400, 860);
  applyCase(defaultCase(), true);
  statusBar()->showMessage("Ready. " + QString::fromStdString(verdictSummary(view_->result())));
}

MainWindow::~MainWindow() {
  for (auto& h : handles_->handles) {
    h.widget->EnabledOff();
    h.widget->RemoveAllObservers();
  }
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  addItem(file, "&Open case...", QKeySequence::Open, this, &MainWindow::openDialog);
  addItem(file, "&Save case...", QKeySequence::Save, this, &MainWindow::saveDialog);
  addItem(file, "&Export screenshot...", QKeySequence("Ctrl+E"), this, &MainWindow::exportDialog);
  file->addSeparator();
  addItem(file, "&Quit", QKeySequence::Quit, this, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  buildExamplesMenu(menuBar()->addMenu("E&xamples"));

  QMenu* tools = menuBar()->addMenu("&Tools");
  addItem(tools, "Find a &disagreement...", QKeySequence("Ctrl+D"), this,
          &MainWindow::findDisagreementDialog);
  addItem(tools, "Step &forward", QKeySequence("Ctrl+Right"), this,
          [this] { setStep(step() + 1); });
  addItem(tools, "Step &back", QKeySequence("Ctrl+Left"), this, [this] { setStep(step() - 1); });
}

// One entry per JSON file of datasets/predicate, named after the file.
void MainWindow::buildExamplesMenu(QMenu* menu) {
  const QDir dir(examplesFolder());
  const QStringList files = dir.entryList({"*.json"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) {
    menu->addAction("(no examples in " + dir.path() + ")")->setEnabled(false);
    return;
  }
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    menu->addAction(QFileInfo(f).completeBaseName(), this, [this, path] { openCaseFile(path); });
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
    loadCase(c, "Open " + QFileInfo(path).fileName());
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
  statusBar()->showMessage(QString::fromStdString(verdictSummary(view_->result())));
  updateHandles();
  render();
}

void MainWindow::setStep(int step) {
  view_->setStep(step);
  verdictPanel_->showResult(view_->result(), view_->trace(), view_->step());
  const std::string t = stepText(view_->trace(), view_->step());
  if (!t.empty()) statusBar()->showMessage(QString::fromStdString(t));
  render();
}

int MainWindow::step() const {
  return view_->step();
}

void MainWindow::updateHandles() {
  for (auto& h : handles_->handles) {
    const bool on = h.role != HandleRole::Focus || case_.focus.has_value();
    const Vec3 p = handlePosition(case_, h.role);
    double pos[3] = {p.x, p.y, p.z};
    h.rep->SetWorldPosition(pos);
    h.rep->SetPlaceFactor(1.0);
    h.widget->SetEnabled(on ? 1 : 0);
  }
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
    statusBar()->showMessage(QString::fromStdString(verdictSummary(view_->result())));
    return;
  }
  if (event == vtkCommand::EndInteractionEvent) {
    case_ = dragStart_;
    editCase(c, QString("Move ") + roleName(role));
  }
}

void MainWindow::render() {
  vtkWidget_->renderWindow()->Render();
}

}  // namespace vtp::studio
