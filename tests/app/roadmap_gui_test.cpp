// Drives the roadmap stages like a user: opens the small maze scenario, sets parameters,
// clicks Build and waits for the worker; cancels a second, larger build from the progress
// dialog; steps the spheres stage; picks a sphere; refuses a corrupt roadmap file.

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QMap>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <vtkRenderer.h>

#include <fstream>

#include "main_window.h"
#include "plan_controller.h"
#include "roadmap_panel.h"
#include "stage_bar.h"
#include "typing.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/io/scenario.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/roadmap_view.h"
#include "widget_point.h"

using namespace vtp;
using namespace vtp::studio;

class RoadmapGuiTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void buildsThroughTheGuiAndCancelsALargerBuild();
  void visibilityProgressShowsBlocksAndCancelsWithinASecond();
  void stepsTheSpheresStage();
  void pickingShowsTheSphereInTheInspector();
  void aPickedPortalStandsOutInTheView();
  void badRoadmapFilesAreRefused();
  void aMeshThatCrashesTheImporterIsRefused();
  void everyShortcutIsBoundOnce();
  void scenarioRoundTrip();
  void playSpeedIsStepsPerSecond();
  void playRangeFromKeysOnTheView();
  void cameraPresetsFrameTheStage();
  void aBuildThatCannotStartSaysWhy();
  void roadmapParameterEditsUndoAndRedo();
  void aFloorPlanOnItsSideIsTurnedByItsButton();
  void aSceneWithoutAScenarioPlansFromFreeEndsAndSavesItsQuery();
  void aFailedBuildNamesTheDocksFields();

 private:
  QString scenario() const { return QDir(scenariosFolder()).filePath("maze-small.json"); }
  template <typename T>
  T* child(const char* name) const {
    T* w = window_->findChild<T*>(name);
    if (!w) qFatal("no widget %s", name);
    return w;
  }
  void buildSmall();
  MainWindow* window_ = nullptr;
};

void RoadmapGuiTest::init() {
  window_ = new MainWindow;
  window_->setQuiet(true);
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_));
  QVERIFY2(window_->openScenarioFile(scenario()), qPrintable(window_->lastError()));
  QCOMPARE(window_->stage(), QString("scene"));
}

void RoadmapGuiTest::cleanup() {
  delete window_;
  window_ = nullptr;
}

// Parameters set in the panel, Build clicked, the worker's result shown.
void RoadmapGuiTest::buildSmall() {
  child<QDoubleSpinBox>("param.rMin")->setValue(0.4);
  child<QDoubleSpinBox>("param.coverage")->setValue(0.6);
  child<QSpinBox>("param.visibilityRays")->setValue(16);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QVERIFY(window_->isBuilding() || window_->roadmap());
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 60000);
  QVERIFY2(window_->roadmap(), qPrintable(window_->statusBar()->currentMessage()));
}

void RoadmapGuiTest::buildsThroughTheGuiAndCancelsALargerBuild() {
  buildSmall();
  const std::shared_ptr<const Roadmap> first = window_->roadmap();
  QVERIFY(first->spheres.size() > 20);
  QCOMPARE(first->params.rMin, 0.4);
  QCOMPARE(first->visibilityRays, 16);
  QVERIFY(window_->statusBar()->currentMessage().startsWith("Built:"));
  QCOMPARE(window_->stage(), QString("spheres"));
  QCOMPARE(window_->roadmapView().shown().spheres, first->spheres.size());

  // A much larger build: fine spheres, high coverage, many rays.
  child<QDoubleSpinBox>("param.rMin")->setValue(0.05);
  child<QDoubleSpinBox>("param.coverage")->setValue(0.97);
  child<QSpinBox>("param.visibilityRays")->setValue(256);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QVERIFY(window_->isBuilding());
  QVERIFY(!child<QPushButton>("buildButton")->isEnabled());
  QProgressDialog* dialog = window_->progressDialog();
  QVERIFY(dialog);
  QTRY_VERIFY_WITH_TIMEOUT(dialog->isVisible(), 5000);

  // The window stays responsive: timers fire and the step player works during the build.
  bool fired = false;
  QTimer::singleShot(50, [&] { fired = true; });
  QTRY_VERIFY_WITH_TIMEOUT(fired, 2000);
  window_->stageBar()->setStep(5);
  QCOMPARE(window_->roadmapView().shown().spheres, std::size_t{5});
  QVERIFY(window_->isBuilding());

  // Cancel from the dialog's button.
  QPushButton* cancel = dialog->findChild<QPushButton*>();
  QVERIFY(cancel);
  QTest::mouseClick(cancel, Qt::LeftButton);
  QElapsedTimer clock;
  clock.start();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 20000);
  qInfo("cancelled after %lld ms", static_cast<long long>(clock.elapsed()));
  QCOMPARE(window_->roadmap().get(), first.get());  // no roadmap replaced
  QVERIFY(window_->statusBar()->currentMessage().contains("cancelled"));
  QVERIFY(!dialog->isVisible());
  QVERIFY(child<QPushButton>("buildButton")->isEnabled());
}

// The Roadmap dock's parameters are undo steps like the plan's (issue 16: they were not):
// "0.25" typed into r min is one step, a coverage typed after it another; Ctrl+Z on the 3D
// view takes them back one by one, Ctrl+Shift+Z redoes. Opening a scenario sets its
// parameters without an undo step.
void RoadmapGuiTest::roadmapParameterEditsUndoAndRedo() {
  QUndoStack* undo = window_->undoStack();
  const int steps = undo->count();
  auto* rMin = child<QDoubleSpinBox>("param.rMin");
  auto* coverage = child<QDoubleSpinBox>("param.coverage");
  const double rMin0 = rMin->value(), coverage0 = coverage->value();
  rMin->setFocus();
  rMin->selectAll();
  QTest::keyClicks(rMin, "0.25");
  QTest::keyClick(rMin, Qt::Key_Return);
  QCOMPARE(rMin->value(), 0.25);
  QCOMPARE(undo->count(), steps + 1);
  QCOMPARE(undo->text(steps), QString("Edit r min"));
  coverage->setFocus();
  coverage->selectAll();
  QTest::keyClicks(coverage, "0.55");
  QTest::keyClick(coverage, Qt::Key_Return);
  QCOMPARE(coverage->value(), 0.55);
  QCOMPARE(undo->count(), steps + 2);

  QVTKOpenGLNativeWidget* w = window_->viewWidget();
  w->setFocus();
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(coverage->value(), coverage0);
  QCOMPARE(rMin->value(), 0.25);
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(rMin->value(), rMin0);
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(rMin->value(), 0.25);
  // The parameters the build uses are the ones shown.
  QCOMPARE(window_->roadmapPanel()->settings().sampler.rMin, 0.25);

  const int before = undo->count();
  QVERIFY(window_->openScenarioFile(scenario()));
  QCOMPARE(window_->undoStack()->count(), before);  // a scenario's parameters: no undo step
}

// Build clicked with r max below r min, a second Ctrl+B while a build runs, Build with no
// scene: each refused with its reason, no build started (BuildController::start).
void RoadmapGuiTest::aBuildThatCannotStartSaysWhy() {
  child<QDoubleSpinBox>("param.rMin")->setValue(0.5);
  child<QDoubleSpinBox>("param.rMax")->setValue(0.3);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QVERIFY(!window_->isBuilding());
  QCOMPARE(window_->lastError(), QString("r max must be at least r min."));
  QVERIFY(!window_->roadmap());

  child<QDoubleSpinBox>("param.rMax")->setValue(2.0);
  child<QDoubleSpinBox>("param.rMin")->setValue(0.05);
  child<QDoubleSpinBox>("param.coverage")->setValue(0.97);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QVERIFY(window_->isBuilding());
  QTest::keyClick(window_->viewWidget(), Qt::Key_B, Qt::ControlModifier);
  QCOMPARE(window_->lastError(), QString("A build is running; cancel it first."));
  window_->cancelBuild();
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 20000);

  MainWindow empty;
  empty.setQuiet(true);
  QVERIFY(!empty.startBuild());
  QCOMPARE(empty.lastError(), QString("There is no scene: open a scene or a scenario first."));
}

// The visibility table's phase: the progress dialog names it and counts the settled blocks;
// Cancel, clicked there, ends the build within a second (the workers check it per block).
void RoadmapGuiTest::visibilityProgressShowsBlocksAndCancelsWithinASecond() {
  child<QDoubleSpinBox>("param.rMin")->setValue(0.15);
  child<QDoubleSpinBox>("param.coverage")->setValue(0.8);
  child<QSpinBox>("param.visibilityRays")->setValue(256);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QVERIFY(window_->isBuilding());
  QProgressDialog* dialog = window_->progressDialog();
  QVERIFY(dialog);
  // Each label says the stage it names and that stage's figures only, and the per cent the
  // bar shows (the table's first labels carried the sampler's "coverage ... spheres"; 48 %
  // was written over a bar at 46 %).
  bool mixed = false, apart = false;
  const auto check = [&] {
    const QString l = dialog->labelText();
    if (l.contains("visibility table") && l.contains("coverage")) mixed = true;
    const QRegularExpressionMatch m = QRegularExpression("\\((\\d+) %\\)").match(l);
    if (m.hasMatch() && dialog->maximum() > 0 &&
        m.captured(1).toInt() != dialog->value() * 100 / dialog->maximum())
      apart = true;
  };
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, check);
  poll.start(1);
  QTRY_VERIFY_WITH_TIMEOUT(dialog->labelText().contains("blocks settled by one ray a pair"), 60000);
  poll.stop();
  QVERIFY2(!mixed, "a label of the table with the sampler's figures");
  QVERIFY2(!apart, "a label's per cent other than the bar's");
  const QString label = dialog->labelText();
  qInfo("%s", qPrintable(label));
  QVERIFY(label.contains("visibility table"));
  QVERIFY(window_->isBuilding());
  QPushButton* cancel = dialog->findChild<QPushButton*>();
  QVERIFY(cancel);
  QElapsedTimer clock;
  clock.start();
  QTest::mouseClick(cancel, Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 5000);
  const qint64 ms = clock.elapsed();
  qInfo("cancelled in the visibility table after %lld ms", static_cast<long long>(ms));
  QVERIFY2(ms < 1000, qPrintable(QString("cancel took %1 ms").arg(ms)));
  QVERIFY(window_->statusBar()->currentMessage().contains("cancelled"));
}

void RoadmapGuiTest::stepsTheSpheresStage() {
  buildSmall();
  const std::size_t n = window_->roadmap()->spheres.size();
  window_->stageBar()->setStage("spheres");
  QCOMPARE(window_->stage(), QString("spheres"));
  auto* spin = child<QSpinBox>("stepSpin");
  auto* slider = child<QSlider>("stepSlider");
  QCOMPARE(spin->maximum(), static_cast<int>(n));
  spin->setValue(10);
  QCOMPARE(window_->step(), 10);
  QCOMPARE(slider->value(), 10);
  QCOMPARE(window_->roadmapView().shown().spheres, std::size_t{10});
  QCOMPARE(child<QLabel>("stepOf")->text(), QString("10 of %1").arg(n));
  QVERIFY(QString::fromStdString(window_->roadmapView().stepText()).startsWith("step 10 of"));
  slider->setValue(0);
  QCOMPARE(window_->roadmapView().shown().spheres, std::size_t{0});

  // Play advances the step; pause stops it.
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  QVERIFY(window_->stageBar()->playing());
  QTRY_VERIFY_WITH_TIMEOUT(window_->step() >= 3, 5000);
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  QVERIFY(!window_->stageBar()->playing());
  const int paused = window_->step();
  QTest::qWait(300);
  QCOMPARE(window_->step(), paused);

  // Every roadmap stage is selectable and has its step range.
  const int lasts[] = {0, static_cast<int>(n), static_cast<int>(window_->roadmap()->portals.size()),
                       static_cast<int>(window_->roadmap()->edges.size()), static_cast<int>(n) - 1};
  int k = 0;
  for (const char* s : {"scene", "spheres", "portals", "graph", "visibility"}) {
    child<QComboBox>("stageCombo")->setCurrentText(s);
    QCOMPARE(window_->stage(), QString(s));
    QCOMPARE(spin->maximum(), lasts[k++]);
  }
  // Back to the Predicate Lab.
  child<QComboBox>("stageCombo")->setCurrentText("predicate");
  QCOMPARE(window_->stage(), QString("predicate"));
  QVERIFY(window_->predicateView().stepCount() > 0);
}

void RoadmapGuiTest::pickingShowsTheSphereInTheInspector() {
  buildSmall();
  window_->setStage("visibility");
  window_->grabView();  // a rendered frame for the pick
  // Project a sphere's center to the display and click there.
  const Roadmap& map = *window_->roadmap();
  vtkRenderer* ren = window_->roadmapView().renderer();
  std::optional<RoadmapPick> hit;
  for (std::uint32_t i = 0; i < map.spheres.size() && !hit; ++i) {
    // A real click (press and release) at the pixel of the sphere's center.
    QWidget* view = window_->viewWidget();
    const QPoint at = testing_support::widgetPointOf(ren, view, map.spheres[i].center);
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
    const RoadmapPick p = window_->roadmapView().selection();
    if (p.kind == RoadmapPick::Kind::Sphere) hit = p;
  }
  QVERIFY2(hit, "no click on a sphere centre picked it");
  const QString text = window_->inspector()->toPlainText();
  QVERIFY2(text.startsWith(QString("sphere %1\n").arg(hit->index)), qPrintable(text));
  QVERIFY(text.contains("radius"));
  QVERIFY(text.contains("visibility row"));
  // The table's blocks of the sphere's cluster, counted against the table itself.
  const VisibilityTable& t = window_->roadmap()->visibility;
  const std::uint32_t c = t.position(hit->index) / VisibilityTable::kCluster;
  // Counted here from the blocks' values, the cluster's own block left out (the Inspector
  // counted it, and called a block of one value other than 0 or 255 "pair by pair").
  std::uint32_t hidden = 0, visible = 0, other = 0, stored = 0;
  for (std::uint32_t b = 0; b < t.clusterCount(); ++b) {
    if (b == c) continue;
    const std::optional<std::uint8_t> u = t.uniformValue(c, b);
    ++(!u ? stored : *u == 0 ? hidden : *u == 255 ? visible : other);
  }
  QString expected = QString(
                         "table cluster %1 (%2 clusters of 16): its %3 blocks with the others "
                         "%4 all hidden, %5 all visible, ")
                         .arg(c)
                         .arg(t.clusterCount())
                         .arg(t.clusterCount() - 1)
                         .arg(hidden)
                         .arg(visible);
  if (other > 0) expected += QString("%1 of one other value, ").arg(other);
  expected += QString("%1 pair by pair").arg(stored);
  QVERIFY2(text.contains(expected), qPrintable(expected + "\n in:\n" + text));
  QCOMPARE(window_->step(), static_cast<int>(hit->index));  // the new visibility source
  QCOMPARE(window_->roadmapView().shown().visibilitySource,
           std::optional<std::uint32_t>(hit->index));
  // Kept in another roadmap stage; not drawn in the plan stages, which have no Inspector to
  // say what it is (it stayed a white ball with no legend).
  window_->setStage("portals");
  QVERIFY(window_->roadmapView().selection().kind == RoadmapPick::Kind::Sphere);
  window_->setStage("search");
  QVERIFY(window_->roadmapView().selection().kind == RoadmapPick::Kind::None);
}

// A portal picked by a real click is drawn filled in white over everything (it had been a
// thin white ring among hundreds of blue portals, which a new user could not find).
void RoadmapGuiTest::aPickedPortalStandsOutInTheView() {
  buildSmall();
  window_->setStage("portals");
  window_->grabView();  // a rendered frame for the pick
  const Roadmap& map = *window_->roadmap();
  vtkRenderer* ren = window_->roadmapView().renderer();
  QWidget* view = window_->viewWidget();
  std::optional<RoadmapPick> hit;
  for (std::uint32_t i = 0; i < map.portals.size() && !hit; i += 7) {
    const QPoint at = testing_support::widgetPointOf(ren, view, map.portals[i].disk.center);
    if (!view->rect().adjusted(20, 20, -20, -20).contains(at)) continue;
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
    const RoadmapPick p = window_->roadmapView().selection();
    if (p.kind == RoadmapPick::Kind::Portal) hit = p;
  }
  QVERIFY2(hit, "no click on a portal's centre picked a portal");
  const QImage image = window_->grabView();
  const QPoint at = testing_support::widgetPointOf(ren, view, map.portals[hit->index].disk.center);
  // The disk's middle, a few pixels round its centre: white (the portals are blue).
  int white = 0, seen = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const QPoint q = at + QPoint(dx, dy);
      if (!image.rect().contains(q)) continue;
      ++seen;
      const QColor c = image.pixelColor(q);
      if (c.red() >= 200 && c.green() >= 200 && c.blue() >= 200) ++white;
    }
  QVERIFY2(seen > 0 && white * 2 > seen,
           qPrintable(QString("portal %1: %2 of %3 pixels round its centre white, centre %4")
                          .arg(hit->index)
                          .arg(white)
                          .arg(seen)
                          .arg(image.pixelColor(at).name())));
  // Escape on the view lets go of it.
  view->setFocus();
  QTest::keyClick(view, Qt::Key_Escape);
  QVERIFY(window_->roadmapView().selection().kind == RoadmapPick::Kind::None);
  QVERIFY(window_->inspector()->toPlainText().isEmpty());
}

// Every keyboard shortcut of the window is bound once (issue 16: Ctrl+Right and Ctrl+Left
// were bound to the Tools menu and to the Verdicts panel's buttons, so Qt found them
// ambiguous and neither did anything), and Tools > Step forward / back step.
void RoadmapGuiTest::everyShortcutIsBoundOnce() {
  QMap<QString, QString> owner;
  auto claim = [&](const QKeySequence& k, const QString& who) {
    if (k.isEmpty()) return;
    const QString key = k.toString();
    QVERIFY2(!owner.contains(key),
             qPrintable(key + " is bound to " + owner.value(key) + " and to " + who));
    owner.insert(key, who);
  };
  for (QAction* a : window_->findChildren<QAction*>())
    for (const QKeySequence& k : a->shortcuts())
      claim(k, "action \"" + a->text() + "\"");
  for (QAbstractButton* b : window_->findChildren<QAbstractButton*>())
    claim(b->shortcut(), "button \"" + b->text() + "\"");
  QVERIFY(owner.contains("Ctrl+Right"));

  buildSmall();
  window_->setStage("spheres");
  window_->setStep(10);
  for (QAction* a : window_->findChildren<QAction*>())
    if (a->shortcuts().contains(QKeySequence("Ctrl+Right"))) a->trigger();
  QCOMPARE(window_->step(), 11);
}

// A COLLADA file on which assimp segfaults (issue 12): the import runs in a child process,
// so the window reports it by name and keeps working.
void RoadmapGuiTest::aMeshThatCrashesTheImporterIsRefused() {
  QVERIFY(window_->openScenarioFile(scenario()));
  const QString hostile = QString(VTP_HOSTILE_DIR) + "/collada_stride_4294967295.dae";
  QVERIFY(!window_->openSceneFile(hostile));
  QVERIFY2(window_->lastError().contains("crashed"), qPrintable(window_->lastError()));
  QVERIFY2(window_->lastError().contains("collada_stride_4294967295.dae"),
           qPrintable(window_->lastError()));
  QVERIFY(!window_->openAnyFile(hostile));
  QVERIFY2(window_->openScenarioFile(scenario()), qPrintable(window_->lastError()));
  QVERIFY(window_->isVisible());
}

void RoadmapGuiTest::badRoadmapFilesAreRefused() {
  buildSmall();
  const auto before = window_->roadmap();
  QTemporaryDir dir;
  const QString good = dir.filePath("small.vtpmap");
  QVERIFY(window_->saveRoadmapFile(good));
  QVERIFY(window_->openRoadmapFile(good));
  QCOMPARE(window_->roadmap()->spheres.size(), before->spheres.size());

  // Flip a payload byte: corrupted.
  std::string bytes;
  {
    std::ifstream in(good.toStdString(), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] ^= 0x5a;
  const QString bad = dir.filePath("bad.vtpmap");
  std::ofstream(bad.toStdString(), std::ios::binary) << bytes;
  const auto current = window_->roadmap();
  QVERIFY(!window_->openRoadmapFile(bad));
  QVERIFY2(window_->lastError().contains("corrupt", Qt::CaseInsensitive),
           qPrintable(window_->lastError()));
  QCOMPARE(window_->roadmap().get(), current.get());

  // The same file against another scene: wrong scene.
  QVERIFY(window_->openProceduralScene("pillars"));
  QVERIFY(!window_->openRoadmapFile(good));
  QVERIFY(!window_->lastError().isEmpty());
  QVERIFY(!window_->roadmap());

  // Through openAnyFile (drag and drop, recent files) by content.
  QVERIFY(!window_->openAnyFile(dir.filePath("missing.obj")));
  QVERIFY(window_->openAnyFile(scenario()));
  QVERIFY(window_->openAnyFile(good));
  QVERIFY(window_->roadmap());
  QVERIFY(window_->recentFiles().contains(QFileInfo(good).absoluteFilePath()));
}

// The play speed, typed into its box, is steps per second: 20 steps/s advances the spheres
// stage by about 20 steps in a second (a wide band: the timer runs late under load).
void RoadmapGuiTest::playSpeedIsStepsPerSecond() {
  buildSmall();
  window_->setStage("spheres");
  window_->setStep(0);
  auto* speed = child<QSpinBox>("playSpeed");
  testing_support::typeInto(speed, "20");
  QCOMPARE(speed->value(), 20);
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  QTest::qWait(1000);
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  const int advanced = window_->step();
  QVERIFY2(advanced >= 5 && advanced <= 30, qPrintable(QString::number(advanced)));
}

// Tools > Play from this step (Ctrl+[) and Play to this step (Ctrl+]), pressed on the 3D
// view: play starts at the range's first step and stops at its last, the step label says
// the range, Ctrl+\\ plays the whole stage again, and another stage has no range.
void RoadmapGuiTest::playRangeFromKeysOnTheView() {
  buildSmall();
  window_->setStage("spheres");
  StageBar* bar = window_->stageBar();
  QVERIFY(bar->last() > 30);
  QWidget* viewWidget = window_->findChild<QVTKOpenGLNativeWidget*>();
  viewWidget->setFocus();
  window_->setStep(10);
  QTest::keyClick(viewWidget, Qt::Key_BracketLeft, Qt::ControlModifier);
  window_->setStep(25);
  QTest::keyClick(viewWidget, Qt::Key_BracketRight, Qt::ControlModifier);
  QVERIFY(bar->hasPlayRange());
  QCOMPARE(bar->playFrom(), 10);
  QCOMPARE(bar->playTo(), 25);
  auto* of = child<QLabel>("stepOf");
  QCOMPARE(of->text(), QString("25 of %1, plays 10-25").arg(bar->last()));
  child<QSpinBox>("playSpeed")->setValue(100);
  std::vector<int> seen;
  connect(bar, &StageBar::stepChanged, this, [&](int s) { seen.push_back(s); });
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!bar->playing(), 5000);
  QVERIFY(!seen.empty());
  QCOMPARE(seen.front(), 10);  // started at the range's first step (25 was its end)
  QCOMPARE(window_->step(), 25);
  for (const int s : seen)
    QVERIFY2(s >= 10 && s <= 25, qPrintable(QString::number(s)));
  // Ctrl+\ plays the whole stage again: no range, from the first step (the newcomer's
  // walk-through: it only cleared the range).
  QTest::keyClick(viewWidget, Qt::Key_Backslash, Qt::ControlModifier);
  QVERIFY(!bar->hasPlayRange());
  QVERIFY(bar->playing());
  QVERIFY(window_->step() < 10);
  QTRY_VERIFY_WITH_TIMEOUT(window_->step() > 25, 10000);  // beyond the old range's end
  bar->setPlaying(false);
  QCOMPARE(of->text(), QString("%1 of %2").arg(window_->step()).arg(bar->last()));
  window_->setStep(5);
  QTest::keyClick(viewWidget, Qt::Key_BracketLeft, Qt::ControlModifier);
  QCOMPARE(bar->playTo(), bar->last());
  window_->setStage("portals");
  QVERIFY(!bar->hasPlayRange());
}

// View > Camera presets, by their keys on the 3D view: Ctrl+1 looks straight down (scenes
// are Y up), Ctrl+4 from a corner, and what the stage shows stays in view.
void RoadmapGuiTest::cameraPresetsFrameTheStage() {
  buildSmall();
  window_->setStage("graph");
  QWidget* viewWidget = window_->findChild<QVTKOpenGLNativeWidget*>();
  viewWidget->setFocus();
  vtkCamera* cam = window_->roadmapView().renderer()->GetActiveCamera();
  auto direction = [&] {
    double d[3];
    cam->GetDirectionOfProjection(d);
    return Vec3{d[0], d[1], d[2]};
  };
  QTest::keyClick(viewWidget, Qt::Key_1, Qt::ControlModifier);
  QVERIFY2(dot(direction(), Vec3{0, -1, 0}) > 0.999, "Ctrl+1 does not look down");
  QTest::keyClick(viewWidget, Qt::Key_4, Qt::ControlModifier);
  QVERIFY(dot(direction(), normalized(Vec3{-1, -1, -1})) > 0.999);
  // The scene's center is where the camera looks.
  const Aabb& d = window_->document().domain;
  double f[3];
  cam->GetFocalPoint(f);
  QVERIFY(f[0] > d.lo.x && f[0] < d.hi.x && f[2] > d.lo.z && f[2] < d.hi.z);
}

void RoadmapGuiTest::scenarioRoundTrip() {
  // The scenario says what it shows, above the build parameters; a bare scene says nothing.
  auto* description = child<QLabel>("scenarioDescription");
  QVERIFY(description->isVisible());
  QVERIFY2(description->text().contains("A small, fast roadmap"), qPrintable(description->text()));
  child<QDoubleSpinBox>("param.rMin")->setValue(0.45);
  QTemporaryDir dir;
  const QString path = dir.filePath("saved.json");
  QVERIFY2(window_->saveScenarioFile(path), qPrintable(window_->lastError()));
  QVERIFY(window_->openProceduralScene("rooms"));
  QVERIFY(!description->isVisible());
  // A scene without a scenario gets the defaults for its size, not the previous scenario's
  // parameters, and the Plan dock's camera radius is the Roadmap dock's.
  QCOMPARE(child<QDoubleSpinBox>("param.rMin")->value(), 0.25);
  QCOMPARE(child<QDoubleSpinBox>("param.cameraRadius")->value(), 0.1);
  QCOMPARE(child<QDoubleSpinBox>("plan.cameraRadius")->value(), 0.1);
  child<QDoubleSpinBox>("param.rMin")->setValue(0.2);
  QVERIFY(window_->openScenarioFile(path));
  QVERIFY(description->text().contains("A small, fast roadmap"));  // saved with the scenario
  QCOMPARE(child<QDoubleSpinBox>("param.rMin")->value(), 0.45);
  QVERIFY(window_->document().domainFromScenario);
  QCOMPARE(window_->document().generator, std::string("maze"));
}

// hospital_floor1_walls.dae says Y_UP, and its walls stand along Z: the Roadmap dock says so
// and its button opens the mesh again with z up, which a saved scenario keeps.
void RoadmapGuiTest::aFloorPlanOnItsSideIsTurnedByItsButton() {
  auto* notice = child<QLabel>("upAxisNotice");
  auto* turn = child<QPushButton>("upAxisButton");
  QVERIFY(!notice->isVisible());  // the maze scenario
  const QString hospital = QString(VTP_SCENES_DIR) + "/hospital_floor1_walls.dae";
  QVERIFY2(window_->openSceneFile(hospital), qPrintable(window_->lastError()));
  QVERIFY(notice->isVisible());
  QVERIFY2(notice->text().contains("standing on its side") && notice->text().contains("along z"),
           qPrintable(notice->text()));
  QVERIFY(turn->isVisible());
  QCOMPARE(turn->text(), QString("Turn it: z is up"));
  const Vec3 before = window_->document().mesh->bounds().size();
  QVERIFY2(before.y > 8.0 * before.z, qPrintable(QString::number(before.y)));
  QTest::mouseClick(turn, Qt::LeftButton);
  QVERIFY(window_->document().load.up == UpAxis::Z);
  const Vec3 after = window_->document().mesh->bounds().size();
  QVERIFY2(std::abs(after.y - before.z) < 1e-6 * before.y, qPrintable(QString::number(after.y)));
  QVERIFY(!notice->isVisible());
  QVERIFY(!turn->isVisible());
  QVERIFY2(window_->statusBar()->currentMessage().contains("with z up"),
           qPrintable(window_->statusBar()->currentMessage()));
  // Saved and opened again: still z up, no notice.
  QTemporaryDir dir;
  const QString path = dir.filePath("turned.json");
  QVERIFY2(window_->saveScenarioFile(path), qPrintable(window_->lastError()));
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadOnly));
  QVERIFY2(f.readAll().contains("\"up\": \"z\""), qPrintable(path));
  QVERIFY(window_->openProceduralScene("rooms"));
  QVERIFY(window_->openScenarioFile(path));
  QVERIFY(std::abs(window_->document().mesh->bounds().size().y - before.z) < 1e-6 * before.y);
  QVERIFY(!notice->isVisible());
  // A plan lying flat says nothing.
  QVERIFY(window_->openSceneFile(QString(VTP_SCENES_DIR) + "/small_house_walls.dae"));
  QVERIFY(!notice->isVisible());
}

// A scene opened without a scenario starts with a placeholder query; its roadmap moves it
// onto usable balls (the hospital's focus was inside a wall), and Save scenario writes the
// query the window plans (it wrote the domain's centre three times over).
void RoadmapGuiTest::aSceneWithoutAScenarioPlansFromFreeEndsAndSavesItsQuery() {
  QVERIFY(window_->openProceduralScene("rooms"));
  buildSmall();
  const Query q = window_->planController()->query();
  const Roadmap& map = *window_->roadmap();
  const auto aCentre = [&](const Vec3& p) {
    return std::any_of(map.spheres.begin(), map.spheres.end(),
                       [&](const Ball& b) { return b.center == p; });
  };
  QVERIFY2(aCentre(q.start) && aCentre(q.goal) && aCentre(q.focus), "ends off the roadmap");
  QVERIFY(!(q.start == q.goal));
  QTemporaryDir dir;
  const QString path = dir.filePath("rooms.json");
  QVERIFY2(window_->saveScenarioFile(path), qPrintable(window_->lastError()));
  const Scenario saved = readScenario(path.toStdString());
  QVERIFY(saved.start == q.start);
  QVERIFY(saved.goal == q.goal);
  QVERIFY(saved.focus == q.focus);
}

// A build that fails says what to change in the Roadmap dock's words, not vtp build's
// options ("lower --r-min or --camera-radius" to a user who had typed into "r min").
void RoadmapGuiTest::aFailedBuildNamesTheDocksFields() {
  auto* budget = child<QSpinBox>("param.rejectionBudget");
  testing_support::typeInto(budget, "1");
  QCOMPARE(budget->value(), 1);
  QTest::mouseClick(child<QPushButton>("buildButton"), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 60000);
  const QString error = window_->lastError();
  QVERIFY2(error.contains("raise rejection budget"), qPrintable(error));
  QVERIFY2(!error.contains("--"), qPrintable(error));
}

int main(int argc, char** argv) {
  vtp::disableMultisampling();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("vtp-studio-tests");  // keeps the user's recent files
  RoadmapGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "roadmap_gui_test.moc"
