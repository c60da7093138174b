// Drives the plan stages like a user: opens the maze-plan scenario, builds its roadmap,
// plans its query, drags an obstacle (through the handle callback's code path) onto an edge
// of the current path, waits for the live replan and checks that the path changed and keeps
// clear of the obstacle; steps every plan stage; adds and deletes obstacles; compare mode
// (two views with one camera, captions, leaving it); the camera stage's timeline seeks.

#include <QVTKOpenGLNativeWidget.h>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFontMetrics>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextDocumentFragment>
#include <QTextLayout>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChartView>
#include <QtCharts/QValueAxis>
#include <QtTest>

#include <array>
#include <cmath>
#include <set>

#include <vtkActor2DCollection.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "compare_widget.h"
#include "main_window.h"
#include "plan_controller.h"
#include "plan_panel.h"
#include "plot_panel.h"
#include "stage_bar.h"
#include "typing.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/geometry/segment.h"
#include "vtp/io/scenario.h"
#include "vtp/planning/metrics.h"
#include "vtp/smoothing/smoothing_replay.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/plan_view.h"
#include "widget_point.h"

using namespace vtp;
using namespace vtp::studio;
using vtp::testing_support::typeInto;

namespace {

// Distance from a point to a segment.
double pointSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return distance(p, a + d * t);
}

// The smoothing stage's occlusion-map panel title in a renderer (nullptr when not shown).
vtkTextActor* occlusionPanelTitle(vtkRenderer* ren) {
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp()) {
    auto* t = vtkTextActor::SafeDownCast(p);
    if (t && t->GetVisibility() && t->GetInput() &&
        QString(t->GetInput()).startsWith("occlusion map, portal"))
      return t;
  }
  return nullptr;
}

double pathDistance(const std::vector<Vec3>& path, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, pointSegment(p, path[i], path[i + 1]));
  return best;
}

}  // namespace

class PlanGuiTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void dragAnObstacleAcrossAnEdgeReplans();
  void stepsEveryPlanStage();
  void addsAndDeletesObstacles();
  void compareModeShowsTwoSynchronisedViews();
  void theOcclusionPanelFollowsAResizedWindow();
  void theSideDocksWidenAgainWhenTheWindowGrows();
  void aClickedEdgeTestIsSaidInTheStepLine();
  void theCameraStagesLegendKeepsItsRowsFromFrameToFrame();
  void timelineClickSeeksTheFrame();
  void cameraPlaysInRealTime();
  void cameraRadiusAboveTheRoadmapsOffersARebuild();
  void windowFitsTheScreenInEveryStage();
  void openingAnotherSceneForgetsTheComparison();
  void noVisibleTextIsClipped();
  void explainSaysWhatEachStepDecided();
  void planEditsUndoAndRedoWithTheKeyboard();
  void theLabAndTheSceneKeepTheirOwnUndoHistories();
  void theWheelScrollsTheDockUnlessAFieldHasTheFocus();
  void presentationModeEnlargesTextsForAProjector();
  void plotsMarkWhereTheCameraIs();
  void thePlotsSayWhereTheyCutAndKeepEachLegendEntryWhole();
  void aStageExportsAsAVideoAndCancelLeavesNoFile();
  void cameraBookmarksAreSavedWithTheScenario();
  void aRefusedMoveShowsTheNodeWhereItStays();
  void theCameraViewShowsTheObstaclesAtTheFramesTimeOnly();
  void theStepGivenAtStartUpIsTheFirstPlansStep();
  void aPlanStageWithoutARoadmapSaysSo();
  void aScenariosAlphaBeyondAHundredIsPlannedAsWritten();

 private:
  QString scenario() const { return QDir(scenariosFolder()).filePath("maze-plan.json"); }
  template <typename T>
  T* child(const char* name) const {
    T* w = window_->findChild<T*>(name);
    if (!w) qFatal("no widget %s", name);
    return w;
  }
  // Waits until the newest request's plan is shown.
  void waitForPlan();
  QString clippedTexts() const;
  // The renderers drawn in the view's bottom-left inset (the camera stage's camera view).
  std::vector<vtkRenderer*> insetRenderers() const {
    std::vector<vtkRenderer*> insets;
    vtkRendererCollection* renderers = window_->viewWidget()->renderWindow()->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* r = renderers->GetNextItem()) {
      const double* vp = r->GetViewport();
      if (vp[2] < 0.5 && vp[3] < 0.5 && r->GetDraw()) insets.push_back(r);
    }
    return insets;
  }
  MainWindow* window_ = nullptr;
};

void PlanGuiTest::init() {
  window_ = new MainWindow;
  window_->setQuiet(true);
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_));
  QVERIFY2(window_->openScenarioFile(scenario()), qPrintable(window_->lastError()));
  QVERIFY(window_->startBuild());
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 60000);
  QVERIFY2(window_->roadmap(), qPrintable(window_->statusBar()->currentMessage()));
  window_->stageBar()->setStage("search");
  QCOMPARE(window_->stage(), QString("search"));
  waitForPlan();
}

void PlanGuiTest::cleanup() {
  delete window_;
  window_ = nullptr;
}

void PlanGuiTest::waitForPlan() {
  PlanController* pc = window_->planController();
  QTRY_VERIFY_WITH_TIMEOUT(
      !pc->busy() && pc->latest() && pc->latest()->generation == pc->requestedGeneration(), 30000);
}

void PlanGuiTest::dragAnObstacleAcrossAnEdgeReplans() {
  PlanController* pc = window_->planController();
  const auto before = pc->latest();
  QVERIFY2(before->result.status == PlanResult::Status::Ok, before->result.reason.c_str());
  const std::vector<Vec3> oldPath = pathPoints(before->result.coarse);
  QVERIFY(oldPath.size() >= 4);
  QVERIFY(!pc->query().obstacles.empty());

  // Obstacle 0 dragged in steps onto the middle of an inner edge of the path (the live
  // replans run while it moves; the latest request wins).
  const std::size_t i = oldPath.size() / 3;  // an edge with a way around it (maze-plan)
  const Vec3 target = (oldPath[i - 1] + oldPath[i]) * 0.5;
  const Vec3 from = pc->query().obstacles[0].center;
  double p[3] = {from.x, from.y, from.z};
  pc->handleMoved(PlanHandle::Obstacle, 0, vtkCommand::StartInteractionEvent, p);
  constexpr int kMoves = 12;
  for (int k = 1; k <= kMoves; ++k) {
    const Vec3 q = from + (target - from) * (static_cast<double>(k) / kMoves);
    p[0] = q.x;
    p[1] = q.y;
    p[2] = q.z;
    pc->handleMoved(PlanHandle::Obstacle, 0, vtkCommand::InteractionEvent, p);
    QTest::qWait(5);
  }
  pc->handleMoved(PlanHandle::Obstacle, 0, vtkCommand::EndInteractionEvent, p);
  QCOMPARE(pc->query().obstacles[0].center.x, target.x);
  // It slid in the horizontal plane: its height is kept (a drag used to lift it).
  QCOMPARE(pc->query().obstacles[0].center.y, from.y);
  waitForPlan();

  const auto after = pc->latest();
  QVERIFY(after.get() != before.get());
  QCOMPARE(after->query.obstacles[0].center.z, target.z);
  QVERIFY2(after->result.status == PlanResult::Status::Ok, after->result.reason.c_str());
  const std::vector<Vec3> newPath = pathPoints(after->result.coarse);
  QVERIFY(newPath != oldPath);
  // The old path went through the obstacle's center; the new one keeps clear of the ball
  // inflated by the camera radius (hull strategy: conservative).
  QVERIFY(pathDistance(oldPath, target) < 1e-6);
  const Ball& b = after->query.obstacles[0];
  const double d = pathDistance(newPath, b.center);
  qInfo("new coarse path keeps %.3f m from the obstacle center (radius %.2f, rc %.2f)", d, b.radius,
        after->query.cameraRadius);
  QVERIFY(d > b.radius);
  QVERIFY(d >= b.radius + after->query.cameraRadius - 1e-6);
  QVERIFY(after->result.edgesBlocked > 0);
  // The panel shows the new metrics.
  QVERIFY(child<QLabel>("plan.metrics")->text().contains("smoothed"));
}

void PlanGuiTest::stepsEveryPlanStage() {
  for (const char* s : {"search", "obstacles", "cones", "smoothing", "camera"}) {
    window_->stageBar()->setStage(s);
    QCOMPARE(window_->stage(), QString(s));
    PlanView& pv = window_->planController()->view();
    QVERIFY2(pv.lastStep() > 0 || std::string(s) == "cones", s);
    auto* spin = child<QSpinBox>("stepSpin");
    QCOMPARE(spin->maximum(), pv.lastStep());
    spin->setValue(pv.lastStep() / 2);
    QCOMPARE(pv.step(), pv.lastStep() / 2);
    QVERIFY(!pv.stepText().empty());
    QVERIFY(!window_->grabView().isNull());
  }
  // The plots show coarse and smoothed profiles.
  QVERIFY(window_->plotPanel()->seriesCount() >= 5);
  // A click on an edge test in the obstacles stage selects it.
  window_->stageBar()->setStage("obstacles");
  PlanView& pv = window_->planController()->view();
  const PlanRecords& plan = *pv.plan();
  const int k = pv.step() - 1;
  QVERIFY(k >= 0);
  const auto& t = plan.search.edgeTests[static_cast<std::size_t>(k)];
  const Vec3 mid = (searchNodePoint(*window_->roadmap(), plan, t.from) +
                    searchNodePoint(*window_->roadmap(), plan, t.to)) *
                   0.5;
  QVERIFY(!window_->grabView().isNull());  // rendered: the camera is current
  vtkRenderer* ren = window_->roadmapView().renderer();
  ren->SetWorldPoint(mid.x, mid.y, mid.z, 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  window_->pickAt(static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1])));
  QVERIFY(pv.shownEdgeTest() >= 0);
  QVERIFY(window_->statusBar()->currentMessage().startsWith("Edge test"));
  // The shown edge test opens in the Predicate Lab.
  QVERIFY(pv.shownEdgeTest() >= 0);
  QTest::mouseClick(child<QPushButton>("plan.openInLab"), Qt::LeftButton);
  QCOMPARE(window_->stage(), QString("predicate"));
  QVERIFY(window_->currentCase().id.rfind("edge-test-", 0) == 0);
  // Back to a roadmap stage: the plan layers go away.
  window_->stageBar()->setStage("graph");
  QVERIFY(!window_->planController()->view().shown());
}

void PlanGuiTest::addsAndDeletesObstacles() {
  PlanController* pc = window_->planController();
  const std::size_t n = pc->query().obstacles.size();
  QTest::mouseClick(child<QPushButton>("plan.addObstacle"), Qt::LeftButton);
  QCOMPARE(pc->query().obstacles.size(), n + 1);
  QCOMPARE(child<QListWidget>("plan.obstacles")->count(), static_cast<int>(n + 1));
  // The new obstacle is the one selected: the fields edit it, not O0 (they did).
  QCOMPARE(child<QListWidget>("plan.obstacles")->currentRow(), static_cast<int>(n));
  waitForPlan();
  // A velocity edit, typed into the field, is kept with the obstacle.
  auto* vx = child<QDoubleSpinBox>("plan.vx");
  const double o0vx = pc->obstacles()[0].velocity.x;
  vx->setFocus();
  vx->selectAll();
  QTest::keyClicks(vx, "0.5");
  QTest::keyClick(vx, Qt::Key_Return);
  QCOMPARE(pc->obstacles()[n].velocity.x, 0.5);
  QCOMPARE(pc->obstacles()[0].velocity.x, o0vx);
  // Saved with the scenario.
  QTemporaryDir dir;
  const QString saved = dir.filePath("edited.json");
  QVERIFY2(window_->saveScenarioFile(saved), qPrintable(window_->lastError()));
  const Scenario sc = readScenario(saved.toStdString());
  QCOMPARE(sc.obstacles.size(), n + 1);
  QCOMPARE(sc.obstacles[n].velocity.x, 0.5);
  QTest::mouseClick(child<QPushButton>("plan.deleteObstacle"), Qt::LeftButton);
  QCOMPARE(pc->query().obstacles.size(), n);
  waitForPlan();
  // Compare mode: the same query with alpha 0 and the sphere strategy, side by side.
  child<QComboBox>("plan.compareStrategy")->setCurrentText("sphere");
  child<QDoubleSpinBox>("plan.compareAlpha")->setValue(0.0);
  QTest::mouseClick(child<QPushButton>("plan.compareButton"), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>("plan.comparison")->text().contains("B: sphere"), 30000);
  QVERIFY(child<QLabel>("plan.comparison")->text().contains("visibility"));
  // Strategy and alpha from the panel replan.
  const auto g = pc->requestedGeneration();
  child<QComboBox>("plan.strategy")->setCurrentText("segment");
  QVERIFY(pc->requestedGeneration() > g);
  waitForPlan();
  QCOMPARE(pc->latest()->query.strategy, Strategy::Segment);
  // The heuristic from the panel replans and finds a path of the same cost.
  const double cost = pc->latest()->result.coarse.cost;
  const auto g2 = pc->requestedGeneration();
  child<QComboBox>("plan.heuristic")->setCurrentText("dijkstra");
  QVERIFY(pc->requestedGeneration() > g2);
  waitForPlan();
  QCOMPARE(pc->latest()->query.heuristic, Heuristic::Zero);
  QVERIFY(std::abs(pc->latest()->result.coarse.cost - cost) <= 1e-9 * cost);
  // A new scene while a plan runs: the old plan is dropped, nothing is shown until the new
  // scene has a roadmap.
  QVERIFY(pc->requestPlan());
  QVERIFY(window_->openScenarioFile(QDir(scenariosFolder()).filePath("maze-small.json")));
  QTRY_VERIFY_WITH_TIMEOUT(!pc->busy(), 30000);
  QTest::qWait(50);
  QVERIFY(!pc->latest());
  QVERIFY(!pc->view().plan());
}

void PlanGuiTest::compareModeShowsTwoSynchronisedViews() {
  // Compare: the same query with the segment strategy and alpha 0 opens compare mode.
  QVERIFY(!window_->compareMode());
  child<QComboBox>("plan.compareStrategy")->setCurrentText("segment");
  child<QDoubleSpinBox>("plan.compareAlpha")->setValue(0.0);
  QTest::mouseClick(child<QPushButton>("plan.compareButton"), Qt::LeftButton);
  QTRY_VERIFY_WITH_TIMEOUT(window_->compareMode(), 30000);
  CompareWidget* cw = window_->compareWidget();
  CompareView& cv = cw->view();
  // Two views side by side, the single view hidden, the mode said in the banner and title.
  auto* viewA = child<QVTKOpenGLNativeWidget>("compare.viewA");
  auto* viewB = child<QVTKOpenGLNativeWidget>("compare.viewB");
  QVERIFY(viewA->isVisible() && viewB->isVisible());
  QVERIFY(viewA->mapTo(window_, QPoint(0, 0)).x() < viewB->mapTo(window_, QPoint(0, 0)).x());
  QVERIFY(!window_->viewWidget()->isVisible());
  QVERIFY(child<QLabel>("compare.banner")->text().contains("Compare mode"));
  QVERIFY(window_->windowTitle().contains("compare mode"));
  // Captions: each view's title names its plan; they differ.
  QVERIFY(cv.plan(0) && cv.plan(1));
  QCOMPARE(cv.plan(0)->query.strategy, window_->planController()->query().strategy);
  QCOMPARE(cv.plan(1)->query.strategy, Strategy::Segment);
  QCOMPARE(cv.plan(1)->query.alpha, 0.0);
  const std::string ta = cv.view(0).titleText(), tb = cv.view(1).titleText();
  QVERIFY2(ta != tb, ta.c_str());
  QVERIFY2(ta.rfind("A: hull", 0) == 0, ta.c_str());
  QVERIFY2(tb.rfind("B: segment, alpha 0.0", 0) == 0, tb.c_str());
  QVERIFY(!cv.view(0).countsText().empty() && !cv.view(1).countsText().empty());
  QVERIFY(child<QLabel>("compare.table")->text().contains("B: segment"));
  QVERIFY(child<QLabel>("compare.table")->text().contains("visibility"));
  // The Plan dock's own copy of the table fits the dock at 1280 x 800: no horizontal scroll
  // bar (the newcomer's walk-through: one-line headers widened it, "Delete obstacle" cut).
  window_->resize(1280, 800);
  QScrollArea* planArea = nullptr;
  for (QWidget* p = child<QLabel>("plan.comparison")->parentWidget();
       p != nullptr && planArea == nullptr; p = p->parentWidget())
    planArea = qobject_cast<QScrollArea*>(p);
  QVERIFY(planArea);
  QTRY_COMPARE(planArea->horizontalScrollBar()->maximum(), 0);
  // The two views take most of the comparison's height (the table below them at its full
  // height had left each some 290 px square at the default window: a new user's trial).
  QTRY_VERIFY2(
      viewA->height() >= 0.62 * cw->height(),
      qPrintable(
          QString("view A %1 px of the comparison's %2").arg(viewA->height()).arg(cw->height())));
  // One camera: orbiting A moves B, and B is rendered again.
  vtkCamera* camA = cv.base(0).renderer()->GetActiveCamera();
  QCOMPARE(camA, cv.base(1).renderer()->GetActiveCamera());
  QVERIFY(!window_->grabView().isNull());
  const int synced = cw->syncRenders();
  double before[3], after[3];
  camA->GetPosition(before);
  camA->Azimuth(30.0);
  viewA->renderWindow()->Render();
  QTRY_VERIFY(cw->syncRenders() > synced);
  cv.base(1).renderer()->GetActiveCamera()->GetPosition(after);
  QVERIFY(std::abs(after[0] - before[0]) + std::abs(after[2] - before[2]) > 1e-3);
  // The smoothing stage's occlusion-map panel leaves each small view its scene: scaled with
  // the view (at its designed 170 px it had covered most of each view's height).
  window_->stageBar()->setStage("smoothing");
  QVERIFY(!window_->grabView().isNull());
  for (int side = 0; side < 2; ++side) {
    vtkRenderer* ren = cv.base(side).renderer();
    vtkTextActor* title = occlusionPanelTitle(ren);
    const double panelTop = title != nullptr ? title->GetPosition()[1] : -1.0;
    QVERIFY2(panelTop > 0.0, "no occlusion-map panel in a compare view");
    QVERIFY2(panelTop <= 0.6 * ren->GetSize()[1],
             qPrintable(QString("view %1: the panel reaches %2 px up a %3 px view")
                            .arg(side)
                            .arg(panelTop)
                            .arg(ren->GetSize()[1])));
  }
  // Explain says what plan A's view shows, and says it is A's (it had kept the single
  // view's step and selected edge test: "Edge test 865" beside A's 1320 and B's 1125).
  window_->stageBar()->setStage("obstacles");
  {
    auto* steps = child<QSpinBox>("stepSpin");
    steps->setValue(std::min(37, cv.view(0).lastStep()));
    const int shown = cv.view(0).shownEdgeTest();
    QVERIFY(shown >= 0);
    const QString want = QString("Edge test %1:").arg(shown + 1);  // numbered from 1
    QTRY_VERIFY2_WITH_TIMEOUT(
        window_->explainPanel()->toPlainText().contains(want),
        qPrintable(QString("view A shows edge test %1; Explain says: %2")
                       .arg(shown + 1)
                       .arg(window_->explainPanel()->toPlainText().left(120))),
        2000);
    QVERIFY(window_->explainPanel()->toPlainText().startsWith("A (hull"));
  }
  // The stage bar steps both sides (each clamped to its own steps).
  window_->stageBar()->setStage("search");
  QCOMPARE(cv.stage(), PlanStage::Search);
  auto* spin = child<QSpinBox>("stepSpin");
  QCOMPARE(spin->maximum(), cv.lastStep());
  spin->setValue(10);
  QCOMPARE(cv.view(0).step(), std::min(10, cv.view(0).lastStep()));
  QCOMPARE(cv.view(1).step(), std::min(10, cv.view(1).lastStep()));
  window_->stageBar()->setStage("camera");
  QVERIFY(window_->compareMode());
  QCOMPARE(cv.view(1).stage(), PlanStage::Camera);
  QVERIFY(!window_->grabView().isNull());
  // Leaving: the single view is back, looking the way the comparison was orbited.
  QTest::mouseClick(child<QPushButton>("compare.leave"), Qt::LeftButton);
  QVERIFY(!window_->compareMode());
  QVERIFY(window_->viewWidget()->isVisible());
  QVERIFY(!viewA->isVisible());
  QVERIFY(!window_->windowTitle().contains("compare mode"));
  double single[3];
  window_->roadmapView().renderer()->GetActiveCamera()->GetPosition(single);
  QCOMPARE(single[0], after[0]);
  QCOMPARE(spin->maximum(), window_->planController()->view().lastStep());
  QVERIFY(window_->planController()->view().shown());
  QVERIFY(!window_->grabView().isNull());
  // Back in through View > Compare mode; a roadmap stage leaves it.
  QVERIFY(window_->setCompareMode(true));
  QVERIFY(viewB->isVisible());
  window_->stageBar()->setStage("graph");
  QVERIFY(!window_->compareMode());
  QVERIFY(!window_->setCompareMode(true));  // not in a roadmap stage
}

// The camera stage plays at the flight's own rate with the speed on auto ("real time"): after
// a second of play the frame has moved on by about the frame rate, however long each frame
// takes to draw; another stage's auto speed is not real time.
void PlanGuiTest::cameraPlaysInRealTime() {
  window_->stageBar()->setStage("camera");
  StageBar* bar = window_->stageBar();
  QVERIFY(bar->last() > 60);
  QCOMPARE(bar->naturalRate(), 30.0);
  auto* speed = child<QSpinBox>("playSpeed");
  speed->setValue(0);
  QCOMPARE(speed->specialValueText(), QString("real time"));
  window_->setStep(0);
  QElapsedTimer clock;
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  clock.start();
  QTest::qWait(1000);
  QTest::mouseClick(child<QToolButton>("playButton"), Qt::LeftButton);
  const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
  const int frame = window_->step();
  qInfo("%d frames in %.2f s of play", frame, seconds);
  // The clock decides: within a tick (a frame) and a redraw of 30 frames per second.
  QVERIFY2(frame >= static_cast<int>(30 * (seconds - 0.25)) &&
               frame <= static_cast<int>(30 * seconds) + 1,
           qPrintable(QString("%1 frames in %2 s").arg(frame).arg(seconds)));
  bar->setStage("search");
  QCOMPARE(bar->naturalRate(), 0.0);
  QCOMPARE(speed->specialValueText(), QString("auto speed"));
}

void PlanGuiTest::theOcclusionPanelFollowsAResizedWindow() {
  // The panel is drawn in pixels for the view's size. A window made smaller and then larger
  // shows it as a step drawn afresh at that size does (before, it kept the size it was
  // drawn at: 170 px of disk in a view of 330 px, or small in a large one).
  window_->stageBar()->setStage("smoothing");
  auto* spin = child<QSpinBox>("stepSpin");
  spin->setValue(spin->maximum());
  vtkRenderer* ren = window_->roadmapView().renderer();
  auto panel = [&]() {
    window_->grabView();  // renders: the layout runs
    vtkTextActor* t = occlusionPanelTitle(ren);
    return t == nullptr ? std::array<double, 3>{-1.0, -1.0, -1.0}
                        : std::array<double, 3>{t->GetPosition()[0], t->GetPosition()[1],
                                                double(t->GetTextProperty()->GetFontSize())};
  };
  for (const QSize size : {QSize(760, 560), QSize(1500, 980), QSize(1200, 800)}) {
    window_->resize(size);
    QTRY_VERIFY(std::abs(window_->viewWidget()->width() - ren->GetSize()[0]) <= 2);
    const std::array<double, 3> shown = panel();
    // The same step drawn afresh: away and back.
    spin->setValue(spin->maximum() - 1);
    spin->setValue(spin->maximum());
    const std::array<double, 3> fresh = panel();
    QVERIFY2(fresh[1] > 0.0, "no occlusion-map panel at the last smoothing step");
    QVERIFY2(shown == fresh,
             qPrintable(QString("window %1 x %2 (view %3 x %4): the panel's title at (%5, %6), "
                                "%7 pt; drawn afresh at (%8, %9), %10 pt")
                            .arg(size.width())
                            .arg(size.height())
                            .arg(ren->GetSize()[0])
                            .arg(ren->GetSize()[1])
                            .arg(shown[0])
                            .arg(shown[1])
                            .arg(shown[2])
                            .arg(fresh[0])
                            .arg(fresh[1])
                            .arg(fresh[2])));
    QVERIFY2(fresh[1] <= 0.6 * ren->GetSize()[1],
             qPrintable(QString("the panel reaches %1 px up a %2 px view")
                            .arg(fresh[1])
                            .arg(ren->GetSize()[1])));
  }
}

void PlanGuiTest::theSideDocksWidenAgainWhenTheWindowGrows() {
  // A window made small squeezes the side docks; made large again, they widen to their
  // panels (the newcomer's walk-through: the Plan dock stayed narrow, its buttons cut and
  // scrolled sideways, while the 3D view took all of the new width).
  window_->stageBar()->setStage("obstacles");
  auto sidewaysScrollers = [&]() {
    QStringList scrolling;
    for (QDockWidget* d : window_->findChildren<QDockWidget*>()) {
      if (!d->isVisible() || d->isFloating()) continue;
      const Qt::DockWidgetArea area = window_->dockWidgetArea(d);
      if (area != Qt::LeftDockWidgetArea && area != Qt::RightDockWidgetArea) continue;
      auto* scroll = qobject_cast<QScrollArea*>(d->widget());
      if (scroll != nullptr && scroll->horizontalScrollBar()->maximum() > 0)
        scrolling << QString("%1 (%2 px, its panel needs %3)")
                         .arg(d->windowTitle())
                         .arg(d->width())
                         .arg(scroll->widget()->minimumSizeHint().width());
    }
    return scrolling.join(", ");
  };
  window_->resize(1600, 1000);
  QTRY_VERIFY2(sidewaysScrollers().isEmpty(), qPrintable(sidewaysScrollers()));
  window_->resize(900, 650);
  QTest::qWait(200);
  window_->resize(1600, 1000);
  QTRY_VERIFY_WITH_TIMEOUT(window_->width() == 1600, 2000);
  QTRY_VERIFY2_WITH_TIMEOUT(sidewaysScrollers().isEmpty(), qPrintable(sidewaysScrollers()), 3000);
}

void PlanGuiTest::aClickedEdgeTestIsSaidInTheStepLine() {
  // A real click on an edge test's segment in the obstacles stage selects it, and the step
  // line says so (the caption alone had named it, beside "step 1320 of 1320 edge tests");
  // a click on empty space goes back to the step's own test.
  window_->stageBar()->setStage("obstacles");
  auto* spin = child<QSpinBox>("stepSpin");
  spin->setValue(spin->maximum());
  QVERIFY(!window_->grabView().isNull());
  PlanView& pv = window_->planController()->view();
  const auto plan = window_->planController()->latest();
  QWidget* view = window_->viewWidget();
  vtkRenderer* ren = window_->roadmapView().renderer();
  const std::vector<SearchRecord::EdgeTest>& tests = plan->search.edgeTests;
  int picked = -1;
  QPoint at;
  for (int k = 0; k + 1 < static_cast<int>(tests.size()) && picked < 0; k += 7) {
    const Vec3 a = searchNodePoint(*window_->roadmap(), *plan, tests[k].from);
    const Vec3 b = searchNodePoint(*window_->roadmap(), *plan, tests[k].to);
    const QPoint p = testing_support::widgetPointOf(ren, view, (a + b) * 0.5);
    if (!view->rect().adjusted(40, 40, -40, -40).contains(p)) continue;
    const double ratio = view->devicePixelRatioF();
    if (pv.pickEdgeTest(p.x() * ratio, (view->height() - p.y() - 1) * ratio) != k) continue;
    picked = k;
    at = p;
  }
  QVERIFY2(picked >= 0, "no edge test to click whose midpoint picks it");
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
  QTRY_COMPARE(pv.shownEdgeTest(), picked);
  const QString selected = QString("selected: edge test %1").arg(picked + 1);
  QVERIFY2(QString::fromStdString(pv.stepText()).contains(selected),
           qPrintable(QString::fromStdString(pv.stepText())));
  // Empty space: the top-left corner of the view is the title's, above the scene.
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(3, view->height() - 3));
  QTRY_VERIFY(!QString::fromStdString(pv.stepText()).contains("selected:"));
  QCOMPARE(pv.shownEdgeTest(), static_cast<int>(tests.size()) - 1);
}

void PlanGuiTest::theCameraStagesLegendKeepsItsRowsFromFrameToFrame() {
  // Stepping the camera stage frame by frame, the legend keeps its rows (it had gained and
  // lost "line of sight" as the camera came near the focus, and jumped in size).
  window_->stageBar()->setStage("camera");
  waitForPlan();
  auto* spin = child<QSpinBox>("stepSpin");
  vtkRenderer* ren = window_->roadmapView().renderer();
  std::set<int> rows;
  QStringList seen;
  for (int k = 0; k <= spin->maximum(); k += 3) {
    spin->setValue(k);
    QVERIFY(!window_->grabView().isNull());
    int n = -1;
    vtkPropCollection* props = ren->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      if (auto* l = vtkLegendBoxActor::SafeDownCast(p); l != nullptr && l->GetVisibility())
        n = l->GetNumberOfEntries();
    QVERIFY2(n > 0, "no legend in the camera stage");
    if (rows.insert(n).second) seen << QString("frame %1: %2 rows").arg(k).arg(n);
  }
  QVERIFY2(rows.size() == 1, qPrintable(seen.join("; ")));
}

void PlanGuiTest::timelineClickSeeksTheFrame() {
  window_->stageBar()->setStage("camera");
  PlanView& pv = window_->planController()->view();
  QVERIFY(pv.lastStep() > 20);
  window_->setStep(0);
  QVERIFY(!window_->grabView().isNull());  // rendered: the strip is laid out
  // Find the strip: a display column two thirds along the view, scanning up from the bottom.
  QVTKOpenGLNativeWidget* w = window_->viewWidget();
  const int x = w->width() * 2 / 3;
  int y = -1;
  for (int yy = 0; yy < 80 && y < 0; ++yy)
    if (pv.timelineFrameAt(x, yy) >= 0) y = yy + 6;  // inside the strip, not at its edge
  QVERIFY2(y >= 0, "no timeline strip along the bottom of the camera stage");
  QCOMPARE(pv.timelineFrameAt(x, 300), -1);  // above the strip: no seek
  const int frame = pv.timelineFrameAt(x, y);
  QVERIFY(frame > 0);
  // Later along the strip is later in the flight.
  QVERIFY(pv.timelineFrameAt(x + 40, y) > frame);
  QVERIFY(pv.timelineFrameAt(x - 40, y) < frame);
  // A click there (Qt's y from the top) seeks, and does not orbit the camera.
  double before[3], after[3];
  window_->roadmapView().renderer()->GetActiveCamera()->GetPosition(before);
  QTest::mouseClick(w, Qt::LeftButton, Qt::NoModifier, QPoint(x, w->height() - 1 - y));
  QTRY_COMPARE(pv.step(), frame);
  QCOMPARE(window_->stageBar()->step(), frame);
  QVERIFY(window_->statusBar()->currentMessage().startsWith("frame " + QString::number(frame)));
  window_->roadmapView().renderer()->GetActiveCamera()->GetPosition(after);
  QCOMPARE(after[0], before[0]);
  QCOMPARE(after[1], before[1]);
  // The same through a pick (a click released where it was pressed).
  const int other = pv.timelineFrameAt(x - 60, y);
  window_->pickAt(x - 60, y);
  QCOMPARE(pv.step(), other);
  // The strip shows each frame's focus visibility: both states occur in maze-plan's flight.
  const auto& seen = pv.plan()->frameFocusVisible;
  QCOMPARE(seen.size(), pv.plan()->cameraFrames().size());
  QVERIFY(std::count(seen.begin(), seen.end(), 1) > 0);
  QVERIFY(std::count(seen.begin(), seen.end(), 0) > 0);
  // Other stages have no timeline.
  window_->stageBar()->setStage("search");
  QCOMPARE(pv.timelineFrameAt(x, y), -1);
}

// Typing a camera radius above the roadmap's into the Plan dock (real key events) does not
// plan with it: the window offers a rebuild (quiet here: declined), says why, and the query
// keeps the radius the roadmap serves. A radius below it is taken.
void PlanGuiTest::cameraRadiusAboveTheRoadmapsOffersARebuild() {
  PlanController* pc = window_->planController();
  const double built = window_->roadmap()->cameraRadius;
  const double before = pc->query().cameraRadius;
  QVERIFY(before <= built);
  auto* radius = child<QDoubleSpinBox>("plan.cameraRadius");
  auto type = [&](const QString& text) { typeInto(radius, text); };
  type(QString::number(built + 0.2, 'f', 2));
  QTRY_VERIFY(window_->lastError().contains("Rebuild the roadmap"));
  QVERIFY2(window_->lastError().contains(QString::number(built, 'g', 4)),
           qPrintable(window_->lastError()));
  QCOMPARE(pc->query().cameraRadius, before);
  QTRY_COMPARE(radius->value(), before);
  type(QString::number(built - 0.1, 'f', 2));
  QTRY_VERIFY(std::abs(pc->query().cameraRadius - (built - 0.1)) < 1e-9);
}

// The Explain dock follows the step keys on the 3D view through the plan stages, with the
// numbers of the records the views draw: a search step's g, h and f, a blocked edge test's
// obstacle, a smoothing step's kind; and a roadmap stage's sphere and its radius.
void PlanGuiTest::explainSaysWhatEachStepDecided() {
  QTextBrowser* explain = window_->explainPanel();
  QVERIFY(explain && explain->isVisible());
  QWidget* viewWidget = window_->viewWidget();
  PlanView& pv = window_->planController()->view();
  const PlanRecords& plan = *pv.plan();
  auto f3 = [](double v) { return QString::asprintf("%.3f", v); };
  window_->stageBar()->setStage("search");
  window_->setStep(4);
  viewWidget->setFocus();
  QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  QCOMPARE(pv.step(), 5);
  const auto& x = plan.search.expansions.at(4);
  QString text = explain->toPlainText();
  QVERIFY2(text.contains("Search, step 5"), qPrintable(text));
  QVERIFY2(text.contains("g = " + f3(x.g)), qPrintable(text));
  QVERIFY2(text.contains("h = " + f3(x.f - x.g)), qPrintable(text));
  QVERIFY2(text.contains("f = g + h = " + f3(x.f)), qPrintable(text));
  QVERIFY2(text.contains("thesis 3.1 (search)"), qPrintable(text));

  // The first blocked edge test names its obstacle.
  window_->stageBar()->setStage("obstacles");
  const auto& tests = plan.search.edgeTests;
  const auto blocked =
      std::find_if(tests.begin(), tests.end(), [](const auto& t) { return t.blocked; });
  QVERIFY(blocked != tests.end());
  const int b = static_cast<int>(blocked - tests.begin());
  window_->setStep(b);
  viewWidget->setFocus();
  QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  QCOMPARE(pv.shownEdgeTest(), b);
  text = explain->toPlainText();
  QVERIFY2(text.contains("Edge test " + QString::number(b + 1)), qPrintable(text));
  QVERIFY2(text.contains("Obstacle O" + QString::number(blocked->obstacle) + " meets it"),
           qPrintable(text));

  window_->stageBar()->setStage("smoothing");
  window_->setStep(1);
  text = explain->toPlainText();
  using Kind = SmoothingRecord::Step::Kind;
  const Kind kind = plan.smoothing.steps.at(0).kind;
  const char* word = kind == Kind::Move        ? "moved"
                     : kind == Kind::Skip      ? "skipped"
                     : kind == Kind::SubDivide ? "subDivide"
                                               : "rejected";
  QVERIFY2(text.contains("Smoothing, step 1") && text.contains(word), qPrintable(text));

  window_->stageBar()->setStage("spheres");
  window_->setStep(5);
  text = explain->toPlainText();
  const Ball& s4 = window_->roadmap()->spheres.at(4);
  QVERIFY2(text.contains("sphere 4") && text.contains("radius " + f3(s4.radius)), qPrintable(text));
}

// A wheel turn over the obstacle radius field of the Plan dock (the newcomer's walk-through:
// scrolling the dock edited the radius under the pointer and replanned): without the
// focus the field keeps its value, no undo step is made, and the dock scrolls instead.
void PlanGuiTest::theWheelScrollsTheDockUnlessAFieldHasTheFocus() {
  auto* radius = child<QDoubleSpinBox>("plan.obstacleRadius");
  QVERIFY(radius->isEnabled());
  const double r0 = radius->value();
  const int steps = window_->undoStack()->count();
  window_->viewWidget()->setFocus();
  QVERIFY(!radius->hasFocus());
  auto wheel = [radius](int delta) {
    const QPointF at(radius->width() / 2.0, radius->height() / 2.0);
    QWheelEvent e(at, radius->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, delta), Qt::NoButton,
                  Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(radius, &e);
  };
  QScrollArea* area = nullptr;
  for (QWidget* p = radius->parentWidget(); p != nullptr && area == nullptr; p = p->parentWidget())
    area = qobject_cast<QScrollArea*>(p);
  QVERIFY(area);
  area->verticalScrollBar()->setValue(0);
  wheel(-120);
  wheel(-120);
  QCOMPARE(radius->value(), r0);
  QCOMPARE(window_->undoStack()->count(), steps);
  QCOMPARE(radius->focusPolicy(), Qt::StrongFocus);  // the wheel gives it no focus
  // The dock scrolled instead, when it has anything to scroll.
  if (area->verticalScrollBar()->maximum() > 0) QVERIFY(area->verticalScrollBar()->value() > 0);
  // (With the focus the field takes the wheel; a window under Xvfb without a window manager
  // cannot be made active, so that half is not driven here.)
}

// Ctrl+Z undoes what the stage shows (the newcomer's walk-through: in a plan stage, a
// second Ctrl+Z silently took back a Lab edit made before). A case edit typed in the Lab,
// an obstacle added in the search stage: there Ctrl+Z removes the obstacle, and again does
// nothing (Edit > Undo is disabled) while the Lab keeps its edit; back in the Lab, Ctrl+Z
// takes the case edit back.
void PlanGuiTest::theLabAndTheSceneKeepTheirOwnUndoHistories() {
  window_->stageBar()->setStage("predicate");
  const double x0 = window_->currentCase().ball.center.x;
  auto* bx = child<QDoubleSpinBox>("ball.x");
  bx->setFocus();
  bx->selectAll();
  QTest::keyClicks(bx, "0.7");
  QTest::keyClick(bx, Qt::Key_Return);
  QCOMPARE(window_->currentCase().ball.center.x, 0.7);

  window_->stageBar()->setStage("search");
  PlanController* pc = window_->planController();
  const std::size_t n = pc->query().obstacles.size();
  QTest::mouseClick(child<QPushButton>("plan.addObstacle"), Qt::LeftButton);
  QCOMPARE(pc->query().obstacles.size(), n + 1);
  waitForPlan();
  QVTKOpenGLNativeWidget* w = window_->viewWidget();
  w->setFocus();
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(pc->query().obstacles.size(), n);
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(window_->currentCase().ball.center.x, 0.7);  // the Lab's edit stays
  QAction* undo = nullptr;
  for (QAction* a : window_->menuBar()->actions())
    if (a->text().remove('&') == "Edit") undo = a->menu()->actions().value(0);
  QVERIFY(undo);
  QVERIFY2(!undo->isEnabled(), qPrintable(undo->text()));

  window_->stageBar()->setStage("predicate");
  QVERIFY(undo->isEnabled());
  w->setFocus();
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(window_->currentCase().ball.center.x, x0);
}

// Plan edits are undo steps like the Lab's (they were not): an obstacle added with the Plan
// dock's button, its velocity typed into a field (one step, not one per keystroke), the
// start handle dragged with the mouse on the 3D view; Ctrl+Z on the view takes them back
// one by one to the query as it was, Ctrl+Shift+Z redoes. After another scene is opened, an
// old plan edit's undo leaves the new scene's query alone.
void PlanGuiTest::planEditsUndoAndRedoWithTheKeyboard() {
  PlanController* pc = window_->planController();
  QUndoStack* undo = window_->undoStack();
  const PlanQueryState original = pc->state();
  const std::size_t n = original.query.obstacles.size();
  const int steps = undo->count();

  QTest::mouseClick(child<QPushButton>("plan.addObstacle"), Qt::LeftButton);
  QCOMPARE(pc->query().obstacles.size(), n + 1);
  QCOMPARE(undo->count(), steps + 1);
  auto* vx = child<QDoubleSpinBox>("plan.vx");
  vx->setFocus();
  vx->selectAll();
  QTest::keyClicks(vx, "0.5");
  QTest::keyClick(vx, Qt::Key_Return);
  QCOMPARE(pc->obstacles()[n].velocity.x, 0.5);
  QCOMPARE(undo->count(), steps + 2);
  waitForPlan();

  // Drag the start handle 40 px to the right: press on it, move, release.
  QVTKOpenGLNativeWidget* w = window_->viewWidget();
  QVERIFY(!window_->grabView().isNull());  // rendered: the handles are placed
  vtkRenderer* ren = window_->roadmapView().renderer();
  const Vec3 s0 = pc->query().start;
  const QPoint at = testing_support::widgetPointOf(ren, w, s0);
  QTest::mouseMove(w, at);
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, at);
  for (int k = 1; k <= 4; ++k)
    QTest::mouseMove(w, at + QPoint(10 * k, 0));
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, at + QPoint(40, 0));
  QVERIFY2(distance(pc->query().start, s0) > 1e-3, "the start handle did not follow the drag");
  QCOMPARE(undo->count(), steps + 3);
  QCOMPARE(undo->text(steps + 2), QString("Move start"));
  waitForPlan();

  w->setFocus();
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(pc->query().start, s0);
  QCOMPARE(pc->obstacles()[n].velocity.x, 0.5);
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(pc->obstacles()[n].velocity.x, 0.0);
  QCOMPARE(pc->query().obstacles.size(), n + 1);
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(pc->query().obstacles.size(), n);
  QCOMPARE(pc->query().start, original.query.start);
  QCOMPARE(child<QListWidget>("plan.obstacles")->count(), static_cast<int>(n));
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(pc->query().obstacles.size(), n + 1);
  waitForPlan();

  // Another scene: the old scene's plan edit is not applied to it.
  QVERIFY2(window_->openProceduralScene("rooms"), qPrintable(window_->lastError()));
  const PlanQueryState fresh = pc->state();
  undo->undo();
  QCOMPARE(pc->query().obstacles.size(), fresh.query.obstacles.size());
  QCOMPARE(pc->query().start, fresh.query.start);
}

// The Plots dock follows the step (it showed whole paths only): in the camera stage a cursor
// marks the arc length of the point the camera follows, found independently here by dense
// sampling of the smoothed path; Ctrl+Right on the 3D view moves it on; other stages have
// none.
void PlanGuiTest::plotsMarkWhereTheCameraIs() {
  window_->stageBar()->setStage("camera");
  waitForPlan();
  PlotPanel* plots = window_->plotPanel();
  const auto plan = window_->planController()->latest();
  const std::vector<Vec3>& path = plan->smoothed.points;
  auto oracle = [&](int k) {
    const Vec3 target = plan->cameraFrames().at(static_cast<std::size_t>(k)).target;
    const double total = polylineLength(path);
    double bestD = std::numeric_limits<double>::infinity(), bestS = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double s = total * i / 20000.0;
      const double d = distance(pointAtArcLength(path, s), target);
      if (d < bestD) {
        bestD = d;
        bestS = s;
      }
    }
    return bestS;
  };
  window_->setStep(0);
  QVERIFY(plots->cursor().has_value());
  QVERIFY(std::abs(*plots->cursor() - oracle(0)) < 0.01);
  QWidget* view = window_->viewWidget();
  view->setFocus();
  for (int i = 0; i < 40; ++i)
    QTest::keyClick(view, Qt::Key_Right, Qt::ControlModifier);
  const int k = window_->planController()->view().step();
  QCOMPARE(k, 40);
  QVERIFY(plots->cursor().has_value());
  QVERIFY2(
      std::abs(*plots->cursor() - oracle(k)) < 0.01,
      qPrintable(
          QString("cursor %1, the camera's point at %2").arg(*plots->cursor()).arg(oracle(k))));
  QVERIFY(*plots->cursor() > oracle(0));  // it moved on with the camera
  window_->stageBar()->setStage("search");
  QVERIFY(!plots->cursor().has_value());
}

// The clearance plot's axis ends at 5 units or below (the clearances near the walls are what
// it is for): a clearance above its end is cut, and the axis's title says so (a new user's
// trial: the obstacles' curves ran off the top of a plot that ended at 6.0, nothing said).
// And each legend entry, its line's mark and its name, stays on one line at any dock width
// (the mark had ended a line with its name on the next).
void PlanGuiTest::thePlotsSayWhereTheyCutAndKeepEachLegendEntryWhole() {
  for (const double far : {4.0, 9.0}) {
    PlanRecords r;
    r.result.status = PlanResult::Status::Ok;
    r.query.cameraRadius = 0.2;
    r.coarseMetrics.visibility = 0.63;
    r.smoothedMetrics.visibility = 0.67;
    for (PathProfile* p : {&r.coarseProfile, &r.smoothedProfile})
      for (int i = 0; i <= 170; ++i) {
        const double s = 0.1 * i;
        p->s.push_back(s);
        p->visible.push_back(s > 4.0 && s < 15.0 ? 1.0 : 0.0);
        p->clearanceStatic.push_back(s > 4.0 && s < 13.0 ? 0.8 : 2.0);
        p->clearanceObstacles.push_back(far - std::abs(s - 8.5) * 0.3);
      }
    PlotPanel panel;
    panel.resize(260, 600);
    panel.show();
    panel.showRecords(&r);
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    auto* view = panel.findChild<QtCharts::QChartView*>("plot.clearance");
    QVERIFY(view);
    const auto vertical = view->chart()->axes(Qt::Vertical);
    QCOMPARE(vertical.size(), 1);
    auto* axis = qobject_cast<QtCharts::QValueAxis*>(vertical.front());
    QVERIFY(axis);
    const bool cut = far > axis->max();
    QVERIFY2(axis->titleText().contains("cut") == cut,
             qPrintable(QString("clearances up to %1 on an axis to %2, titled \"%3\"")
                            .arg(far)
                            .arg(axis->max())
                            .arg(axis->titleText())));
    QVERIFY(far < 5.0 || cut);
    // Each entry whole: laid out as the label lays it out, at widths from narrow to wide, no
    // line ends with a mark (the dashes, the solid bar or the dots).
    auto* legend = panel.findChild<QLabel*>("plot.clearance.legend");
    QVERIFY(legend);
    for (int width = 120; width <= 420; width += 4) {
      QTextDocument doc;
      doc.setDefaultFont(legend->font());
      doc.setDocumentMargin(0);
      QTextOption wrap = doc.defaultTextOption();  // as a word-wrapping QLabel wraps
      wrap.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
      doc.setDefaultTextOption(wrap);
      doc.setHtml(legend->text());
      doc.setTextWidth(width);
      for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
        QTextLayout* layout = b.layout();
        for (int i = 0; i < layout->lineCount(); ++i) {
          const QTextLine line = layout->lineAt(i);
          const QString text = b.text().mid(line.textStart(), line.textLength()).trimmed();
          const QString last = text.right(1);
          QVERIFY2(!text.isEmpty() && last != "-" && last != QString(QChar(0x2501)) &&
                       last != QString(QChar(0x00B7)),
                   qPrintable(
                       QString("width %1: the line \"%2\" ends with a mark").arg(width).arg(text)));
        }
      }
    }
  }
}

// File > Export stage as video: the camera stage's frames 0 to 60, every third, as one Ogg
// Theora file of 21 frames (the unit test VideoWriter.* reads such files back); the step
// shown is kept. Cancel in the progress dialog, clicked while a long export runs, leaves no
// file and no temporary one.
void PlanGuiTest::aStageExportsAsAVideoAndCancelLeavesNoFile() {
  window_->stageBar()->setStage("camera");
  waitForPlan();
  window_->setStep(7);
  QTemporaryDir dir;
  const QString path = dir.filePath("camera.ogv");
  QCOMPARE(window_->exportStageVideo(path, 0, 60, 3), 21);
  QCOMPARE(window_->planController()->view().step(), 7);
  // The status bar says so (the newcomer saw the step's line there instead).
  QVERIFY2(window_->statusBar()->currentMessage().startsWith("Exported 21 frames"),
           qPrintable(window_->statusBar()->currentMessage()));
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QByteArray head = f.read(64);
  QVERIFY(head.startsWith("OggS"));
  QVERIFY(head.contains("theora"));
  f.close();

  const QString cancelled = dir.filePath("cancelled.ogv");
  bool clicked = false;
  QTimer::singleShot(0, this, [&] {  // runs in the export loop, after its first frame
    QProgressDialog* progress = nullptr;
    for (auto* d : window_->findChildren<QProgressDialog*>())
      if (d->isVisible() && d->labelText().startsWith("Exporting")) progress = d;
    if (progress == nullptr) return;
    for (auto* b : progress->findChildren<QPushButton*>())
      if (b->text().remove('&') == "Cancel") {
        QTest::mouseClick(b, Qt::LeftButton);
        clicked = true;
      }
  });
  QCOMPARE(window_->exportStageVideo(cancelled, 0, window_->stageBar()->last(), 1), 0);
  QVERIFY2(clicked, "the progress dialog had no Cancel button to click");
  QVERIFY(!QFile::exists(cancelled));
  QCOMPARE(QDir(dir.path()).entryList({"*.part-*"}, QDir::Files).size(), 0);
  QCOMPARE(window_->planController()->view().step(), 7);
  QCOMPARE(window_->statusBar()->currentMessage(),
           QString("Video export cancelled: nothing written"));
}

// Camera bookmarks: Ctrl+Shift+K on the 3D view asks for a name (typed into the dialog) and
// keeps the camera; after the camera moves (Ctrl+1, the top preset), Alt+1 brings it back;
// saved with the scenario, the bookmark is there again, on Alt+1, when the file is reopened.
void PlanGuiTest::cameraBookmarksAreSavedWithTheScenario() {
  QWidget* view = window_->viewWidget();
  vtkCamera* cam = window_->roadmapView().renderer()->GetActiveCamera();
  auto position = [&] {
    double p[3];
    cam->GetPosition(p);
    return Vec3{p[0], p[1], p[2]};
  };
  const Vec3 kept = position();
  QTimer typer;
  int tries = 0;
  connect(&typer, &QTimer::timeout, this, [&] {
    auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) {
      if (++tries > 100) typer.stop();
      return;
    }
    typer.stop();
    auto* edit = dialog->findChild<QLineEdit*>();
    edit->selectAll();
    QTest::keyClicks(edit, "overview");
    QTest::keyClick(edit, Qt::Key_Return);
  });
  typer.start(20);
  view->setFocus();
  QTest::keyClick(view, Qt::Key_K, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(window_->bookmarks().size(), std::size_t{1});
  QCOMPARE(QString::fromStdString(window_->bookmarks()[0].name), QString("overview"));

  view->setFocus();
  QTest::keyClick(view, Qt::Key_1, Qt::ControlModifier);  // the top preset
  QVERIFY(distance(position(), kept) > 1e-3);
  QTest::keyClick(view, Qt::Key_1, Qt::AltModifier);
  QVERIFY2(distance(position(), kept) < 1e-9, "Alt+1 did not bring the bookmark's camera back");

  QTemporaryDir dir;
  const QString saved = dir.filePath("bookmarked.json");
  QVERIFY2(window_->saveScenarioFile(saved), qPrintable(window_->lastError()));
  QCOMPARE(readScenario(saved.toStdString()).bookmarks.size(), std::size_t{1});
  QVERIFY2(window_->openScenarioFile(saved), qPrintable(window_->lastError()));
  QCOMPARE(window_->bookmarks().size(), std::size_t{1});
  view->setFocus();
  QTest::keyClick(view, Qt::Key_2, Qt::ControlModifier);  // the front preset
  QVERIFY(distance(position(), kept) > 1e-3);
  QTest::keyClick(view, Qt::Key_1, Qt::AltModifier);
  QVERIFY2(distance(position(), kept) < 1e-6, "the reopened scenario's bookmark is not on Alt+1");
}

// A smoothing move refused whole (and at its four halvings) leaves its node where it was: the
// view marks the node there and the refused target apart, in the colours its legend names
// (it drew the node at the target, where the path never goes). Pixels of the real window.
void PlanGuiTest::aRefusedMoveShowsTheNodeWhereItStays() {
  // maze-cone: node 3's move toward its disk's rim is refused (the segments would come
  // closer than rc to a wall), a move longer than the marks on screen.
  QVERIFY2(window_->openScenarioFile(QDir(scenariosFolder()).filePath("maze-cone.json")),
           qPrintable(window_->lastError()));
  QVERIFY(window_->startBuild());
  QTRY_VERIFY_WITH_TIMEOUT(!window_->isBuilding(), 60000);
  window_->stageBar()->setStage("smoothing");
  waitForPlan();
  PlanView& pv = window_->planController()->view();
  const SmoothingRecord& rec = pv.plan()->smoothing;
  int refused = -1;
  for (std::size_t k = 0; k < rec.steps.size() && refused < 0; ++k)
    if (rec.steps[k].kind == SmoothingRecord::Step::Kind::Reject) refused = static_cast<int>(k);
  QVERIFY2(refused >= 0, "maze-cone's smoothing refuses no move");
  child<QSpinBox>("stepSpin")->setValue(refused + 1);
  QCOMPARE(pv.step(), refused + 1);
  QVERIFY(QString::fromStdString(pv.stepText()).contains("rejected move of node"));
  QVERIFY(QString::fromStdString(pv.stepText()).contains("(refused: "));
  const SmoothingRecord::Step& st = rec.steps[static_cast<std::size_t>(refused)];
  // The smoothed path after this step still runs through the node's old place.
  const std::vector<Vec3> path = smoothingPathAt(rec, refused + 1);
  QVERIFY(std::any_of(path.begin(), path.end(),
                      [&](const Vec3& p) { return distance(p, st.before) < 1e-12; }));
  vtkRenderer* ren = window_->roadmapView().renderer();
  const QImage img = window_->grabView().convertToFormat(QImage::Format_RGB32);
  QVERIFY(!img.isNull());
  auto pixelOf = [&](const Vec3& p) {
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    return QPoint(static_cast<int>(std::lround(d[0])),
                  static_cast<int>(std::lround(img.height() - 1 - d[1])));
  };
  // Whether a pixel within 2 of q has the hue of c (the glyphs are lit: value varies).
  auto near = [&](const QPoint& q, const Color& c) {
    const QColor want = QColor::fromRgbF(c.r, c.g, c.b);
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const QPoint p = q + QPoint(dx, dy);
        if (!img.rect().contains(p)) continue;
        const QColor got(img.pixel(p));
        if (std::abs(got.hsvHue() - want.hsvHue()) <= 12 && got.hsvSaturation() > 90 &&
            got.value() > 90)
          return true;
      }
    return false;
  };
  const QPoint stay = pixelOf(st.before), target = pixelOf(st.after);
  qInfo("node at (%d, %d), refused target at (%d, %d) in a %d x %d view", stay.x(), stay.y(),
        target.x(), target.y(), img.width(), img.height());
  QVERIFY2((stay - target).manhattanLength() > 12, "the two points overlap on screen");
  const Color refusedMark = rgb(0xE7298A);  // the plan palette's blocked magenta
  QVERIFY2(near(stay, palette::kHit), "no node mark where the node stays");
  QVERIFY2(!near(stay, refusedMark), "the refused mark over the node");
  QVERIFY2(near(target, refusedMark), "no refused-target mark at the target");
  QVERIFY2(!near(target, palette::kHit), "a node mark at the refused target");
}

// The camera view (the inset) shows a flight's obstacles where they are at the frame's time,
// and not also where they were at time 0 (a new user saw maze-plan's O0 twice in it).
void PlanGuiTest::theCameraViewShowsTheObstaclesAtTheFramesTimeOnly() {
  window_->stageBar()->setStage("camera");
  waitForPlan();
  PlanView& pv = window_->planController()->view();
  const PlanRecords& plan = *pv.plan();
  QVERIFY(!plan.flightFrames.empty());  // maze-plan's O0 moves: a flight
  window_->setStep(pv.lastStep());
  QVERIFY(!window_->grabView().isNull());
  const double t = plan.cameraFrames().back().t;
  const std::vector<Ball> now = obstaclesAt(plan.obstacles, t);
  // The balls drawn in the inset, by their bounds.
  std::vector<Ball> drawn;
  const std::vector<vtkRenderer*> insets = insetRenderers();
  for (vtkRenderer* r : insets) {
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      if (auto* a = vtkActor::SafeDownCast(p); a != nullptr && a->GetVisibility()) {
        const double* b = a->GetBounds();
        const Vec3 half{(b[1] - b[0]) / 2, (b[3] - b[2]) / 2, (b[5] - b[4]) / 2};
        if (std::abs(half.x - half.y) < 1e-3 * half.x && std::abs(half.x - half.z) < 1e-3 * half.x)
          drawn.push_back({{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2}, half.x});
      }
  }
  QCOMPARE(insets.size(), std::size_t{1});
  auto shown = [&](const Vec3& c, double radius) {
    return std::any_of(drawn.begin(), drawn.end(), [&](const Ball& d) {
      return distance(d.center, c) < 1e-2 * radius && std::abs(d.radius - radius) < 2e-2 * radius;
    });
  };
  int moved = 0;
  for (std::size_t k = 0; k < now.size(); ++k) {
    const Ball& atZero = plan.query.obstacles[k];
    QVERIFY2(shown(now[k].center, now[k].radius),
             qPrintable(QString("O%1 not in the camera view at t = %2 s").arg(k).arg(t)));
    if (distance(now[k].center, atZero.center) <= 2.0 * atZero.radius) continue;
    ++moved;
    QVERIFY2(
        !shown(atZero.center, atZero.radius) &&
            !shown(atZero.center, atZero.radius + plan.query.cameraRadius),
        qPrintable(QString("O%1 also drawn in the camera view where it was at time 0").arg(k)));
  }
  QVERIFY(moved >= 1);  // else the test shows nothing
}

// `vtp-studio --scenario S --stage smoothing --step 3` opens the window before its plan is
// computed: the plan then shows step 3 (it showed the stage's last step, "20 of 20"); the plans
// after it show their stage's end again.
void PlanGuiTest::theStepGivenAtStartUpIsTheFirstPlansStep() {
  window_->stageBar()->setStage("smoothing");
  window_->setStepOfNextPlan(3);
  auto* alpha = child<QDoubleSpinBox>("plan.alpha");
  auto type = [&](const QString& text) { typeInto(alpha, text); };
  type("3");
  waitForPlan();
  QVERIFY(window_->planController()->view().lastStep() > 3);
  QCOMPARE(window_->step(), 3);
  type("2");
  waitForPlan();
  QCOMPARE(window_->step(), window_->planController()->view().lastStep());
}

// A plan stage picked before any roadmap exists says that one is needed (it said
// "planning..." for ever, while nothing planned: a new user's trial).
void PlanGuiTest::aPlanStageWithoutARoadmapSaysSo() {
  QVERIFY(window_->openProceduralScene("rooms"));
  QVERIFY(!window_->roadmap());
  auto* stages = child<QComboBox>("stageCombo");
  stages->setFocus();
  const int search = stages->findText("search");
  QVERIFY(search >= 0);
  while (stages->currentIndex() != search) {
    const int before = stages->currentIndex();
    QTest::keyClick(stages, before < search ? Qt::Key_Down : Qt::Key_Up);
    QVERIFY(stages->currentIndex() != before);
  }
  QCOMPARE(window_->stage(), QString("search"));
  const QString shown = window_->statusBar()->currentMessage();
  QVERIFY2(shown.contains("no roadmap: build one") && !shown.contains("planning"),
           qPrintable(shown));
}

// The Plan dock's fields hold what a scenario may say (vtp plan takes alpha up to 1e6): an
// alpha of 150 was clamped to 100 by the field and planned so, unlike vtp plan.
void PlanGuiTest::aScenariosAlphaBeyondAHundredIsPlannedAsWritten() {
  Scenario s = readScenario(scenario().toStdString());
  s.alpha = 150.0;
  QTemporaryDir dir;
  const QString path = dir.filePath("alpha150.json");
  // The roadmap as maze-plan.json names it (its folder is the datasets').
  s.roadmap.file = s.roadmap.resolvedFile;
  writeScenario(path.toStdString(), s);
  QVERIFY2(window_->openScenarioFile(path), qPrintable(window_->lastError()));
  QCOMPARE(child<QDoubleSpinBox>("plan.alpha")->value(), 150.0);
  QCOMPARE(window_->planController()->query().alpha, 150.0);
  typeInto(child<QDoubleSpinBox>("plan.alpha"), "2500");
  QCOMPARE(window_->planController()->query().alpha, 2500.0);
}

int main(int argc, char** argv) {
  vtp::disableMultisampling();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("vtp-studio-tests");
  PlanGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "plan_gui_test.moc"

// The window keeps the size it is given at 1280 x 800 and at 1920 x 1080 (docks scroll
// instead of growing it): in every stage (stepped through with the keyboard on the Stage
// box), after opening the shown edge test in the lab (a mouse click on its button), with
// every dock shown from the View menu, and in compare mode. Before, it grew to 1,289 px
// after the edge test, 1,386 after View > Layers, and at 1000 px the Plan dock overflowed
// its own tab bar.
void PlanGuiTest::windowFitsTheScreenInEveryStage() {
  for (const QSize screen : {QSize(1280, 800), QSize(1920, 1080)}) {
    window_->resize(screen);
    QApplication::processEvents();
    auto fits = [&](const QString& when) {
      QApplication::processEvents();
      const QSize size = window_->size(), least = window_->minimumSizeHint();
      const QString what = QString("%1 at %2x%3: window %4x%5, minimum %6x%7")
                               .arg(when)
                               .arg(screen.width())
                               .arg(screen.height())
                               .arg(size.width())
                               .arg(size.height())
                               .arg(least.width())
                               .arg(least.height());
      QVERIFY2(size.width() <= screen.width() && size.height() <= screen.height(),
               qPrintable(what));
      QVERIFY2(least.width() <= screen.width() && least.height() <= screen.height(),
               qPrintable(what));
    };
    auto* stages = child<QComboBox>("stageCombo");
    stages->setFocus();
    QTest::keyClick(stages, Qt::Key_Home);
    for (int i = 0; i < stages->count(); ++i) {
      if (i > 0) QTest::keyClick(stages, Qt::Key_Down);
      QCOMPARE(stages->currentIndex(), i);
      fits("stage " + stages->currentText());
    }
    // Every dock shown at once (the View menu's toggles).
    for (QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
      if (!dock->isVisible()) dock->toggleViewAction()->trigger();
    }
    fits("every dock shown");
    window_->stageBar()->setStage("obstacles");
    waitForPlan();
    QTest::mouseClick(child<QPushButton>("plan.openInLab"), Qt::LeftButton);
    QCOMPARE(window_->stage(), QString("predicate"));
    fits("the shown edge test opened in the lab");
    window_->stageBar()->setStage("cones");
    waitForPlan();
    window_->setCompareMode(true);
    fits("compare mode");
    window_->setCompareMode(false);
  }
}

// The comparison's numbers belong to the scene they were planned on: opening another
// scene clears them (they stayed).
void PlanGuiTest::openingAnotherSceneForgetsTheComparison() {
  child<QComboBox>("plan.compareStrategy")->setCurrentText("sphere");
  QTest::mouseClick(child<QPushButton>("plan.compareButton"), Qt::LeftButton);
  auto* comparison = child<QLabel>("plan.comparison");
  QTRY_VERIFY_WITH_TIMEOUT(comparison->text().contains("B: sphere"), 30000);
  QVERIFY(window_->openProceduralScene("rooms"));
  QVERIFY2(comparison->text().isEmpty(), qPrintable(comparison->text()));
}

// Every visible spin box, button and single-line label shows its whole text at 1280 x 800,
// in the lab and in every plan stage (spin boxes showed "-0.400" and "0.7071" cut).
// The visible texts that do not fit their widget: spin boxes' values, list items (the step
// list hid "=> HIT" behind a horizontal scroll bar), buttons' labels.
QString PlanGuiTest::clippedTexts() const {
  QApplication::processEvents();
  QStringList clipped;
  for (QWidget* w : window_->findChildren<QWidget*>()) {
    if (!w->isVisible() || w->width() <= 1) continue;
    const QFontMetrics fm(w->font());
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) {
      auto* edit = spin->findChild<QLineEdit*>();
      if (edit && fm.horizontalAdvance(edit->text()) > edit->width() - 4)
        clipped << spin->objectName() + " \"" + edit->text() + "\"";
    } else if (auto* list = qobject_cast<QListWidget*>(w)) {
      // An item's text fits the visible width, or wraps onto more lines.
      const int visible = list->viewport()->width();
      for (int i = 0; i < list->count(); ++i) {
        const QRect row = list->visualItemRect(list->item(i));
        const QRect need =
            fm.boundingRect(QRect(0, 0, visible - 6, 10000),
                            list->wordWrap() ? Qt::TextWordWrap : 0, list->item(i)->text());
        if (need.width() > visible - 4 || need.height() > row.height() + 1)
          clipped << list->objectName() + " item \"" + list->item(i)->text() + "\"";
      }
    } else if (auto* button = qobject_cast<QPushButton*>(w)) {
      const QString t = button->text().remove('&');
      if (!t.isEmpty() && fm.horizontalAdvance(t) > button->width() - 8)
        clipped << "button \"" + t + "\"";
    } else if (auto* label = qobject_cast<QLabel*>(w); label != nullptr &&
                                                       label->objectName().startsWith("plot.") &&
                                                       !label->text().isEmpty()) {
      // The Plots legends (wrapping labels) are as tall as their text needs at their width.
      if (label->heightForWidth(label->width()) > label->height() + 1)
        clipped << label->objectName() + " \"" + label->text().left(60) + "\"";
    }
  }
  return clipped.join(", ");
}

void PlanGuiTest::noVisibleTextIsClipped() {
  window_->resize(1280, 800);
  // (Retried for two seconds: under load a wrapping label gets its height a layout pass
  // later; a text that is clipped stays clipped.)
  auto check = [&](const QString& where) {
    QString clipped;
    QTRY_VERIFY2_WITH_TIMEOUT((clipped = clippedTexts()).isEmpty(),
                              qPrintable(where + ": " + clipped), 2000);
  };
  for (const char* stage : {"search", "obstacles", "cones", "smoothing", "camera"}) {
    window_->stageBar()->setStage(stage);
    waitForPlan();
    check(QString("stage ") + stage);
  }
  // The camera stage's inset (a third of the view, 0.34 wide) holds its whole title
  // (the newcomer saw "camera view: focus hidd" in a portrait view between docks).
  QVERIFY(!window_->grabView().isNull());
  int insets = 0;
  for (vtkRenderer* r : insetRenderers()) {
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      if (auto* t = vtkTextActor::SafeDownCast(p); t != nullptr && t->GetInput() != nullptr) {
        double bb[4];
        t->GetBoundingBox(r, bb);
        const int* px = r->GetSize();
        QVERIFY2(bb[1] - bb[0] <= px[0], qPrintable(QString("\"%1\" is %2 px wide in a %3 px inset")
                                                        .arg(t->GetInput())
                                                        .arg(bb[1] - bb[0])
                                                        .arg(px[0])));
        ++insets;
      }
  }
  QCOMPARE(insets, 1);
  // The Plots dock (tabbed with Plan): its legends are whole (QtCharts' own legend cut
  // "smoothed (69 %)" to "smoothed (6..." at the default width), with every series named,
  // the cursor's entry too in the camera stage.
  QDockWidget* plotsDock = nullptr;
  for (QDockWidget* d : window_->findChildren<QDockWidget*>())
    if (d->windowTitle() == "Plots") plotsDock = d;
  QVERIFY(plotsDock);
  plotsDock->raise();
  QTRY_VERIFY(plotsDock->isVisible());
  auto* visibilityLegend = window_->findChild<QLabel*>("plot.visibility.legend");
  auto* clearanceLegend = window_->findChild<QLabel*>("plot.clearance.legend");
  QVERIFY(visibilityLegend && clearanceLegend);
  QTRY_VERIFY(visibilityLegend->isVisible());
  check("the Plots dock, camera stage");
  // (As read: the rich text's words, its non-breaking spaces as spaces.)
  auto read = [](const QLabel* l) {
    return QTextDocumentFragment::fromHtml(l->text()).toPlainText().replace(QChar(0x00A0), ' ');
  };
  const QString v = read(visibilityLegend), c = read(clearanceLegend);
  for (const QString& name : {QString("coarse ("), QString("smoothed ("), QString("camera")})
    QVERIFY2(v.contains(name), qPrintable(v));
  for (const QString& name : {QString("geom. coarse"), QString("geom. smoothed"), QString("rc")})
    QVERIFY2(c.contains(name), qPrintable(c));
  // The visibility plot's steps are named "hidden" and "seen" (ticks at -0.1, 0.2, ..., 1.1
  // made the coarse line just below 1 read as 96 %: a new user's trial).
  auto* visibilityView = window_->findChild<QtCharts::QChartView*>("plot.visibility");
  QVERIFY(visibilityView);
  const auto vertical = visibilityView->chart()->axes(Qt::Vertical);
  QCOMPARE(vertical.size(), 1);
  auto* steps = qobject_cast<QtCharts::QCategoryAxis*>(vertical.front());
  QVERIFY(steps);
  QCOMPARE(steps->categoriesLabels(), (QStringList{"hidden", "seen"}));
  QVERIFY(plotsDock->width() < 400);  // a narrow dock: the entries wrap
  window_->stageBar()->setStage("predicate");
  QVERIFY(window_->openCaseFile(QDir(examplesFolder()).filePath("thesis-false-negative.json")));
  check("the Predicate Lab");
}

// Presentation mode (F5, pressed on the 3D view): the view's title and the docks' texts 1.4
// times larger and a black background behind the scene; the window still fits a 1280 x 800
// screen in every plan stage and no text is clipped; F5 again restores both.
void PlanGuiTest::presentationModeEnlargesTextsForAProjector() {
  window_->resize(1280, 800);
  auto titleSize = [&]() -> int {
    if (window_->grabView().isNull()) return -1;  // rendered: the texts are laid out
    vtkActor2DCollection* actors = window_->roadmapView().renderer()->GetActors2D();
    actors->InitTraversal();
    while (vtkActor2D* a = actors->GetNextActor2D())
      if (auto* t = vtkTextActor::SafeDownCast(a); t && t->GetVisibility() && t->GetInput() &&
                                                   QString(t->GetInput()).startsWith("maze-plan"))
        return t->GetTextProperty()->GetFontSize();
    return -1;
  };
  const int before = titleSize();
  QVERIFY2(before > 0, "no title in the view");
  const double points = QApplication::font().pointSizeF();
  QWidget* view = window_->viewWidget();
  QMap<QString, int> dockWidths;
  for (QDockWidget* d : window_->findChildren<QDockWidget*>())
    if (d->isVisible() && !d->isFloating()) dockWidths[d->objectName()] = d->width();
  view->setFocus();
  QTest::keyClick(view, Qt::Key_F5);
  QVERIFY(window_->presentationMode());
  // The docks' texts grew: no side dock got narrower (the newcomer saw them shrink).
  QApplication::processEvents();
  for (QDockWidget* d : window_->findChildren<QDockWidget*>()) {
    const Qt::DockWidgetArea area = window_->dockWidgetArea(d);
    if (dockWidths.contains(d->objectName()) && d->isVisible() &&
        (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea))
      QVERIFY2(d->width() >= dockWidths[d->objectName()],
               qPrintable(QString("%1: %2 px, was %3")
                              .arg(d->objectName())
                              .arg(d->width())
                              .arg(dockWidths[d->objectName()])));
  }
  const int after = titleSize();
  QVERIFY2(after >= before * 1.3,
           qPrintable(QString("title %1 pt, was %2").arg(after).arg(before)));
  QVERIFY(qAbs(QApplication::font().pointSizeF() - points * MainWindow::kPresentationScale) < 0.01);
  vtkRenderer* ren = window_->roadmapView().renderer();
  double bg[3];
  ren->GetBackground(bg);
  QVERIFY(!ren->GetGradientBackground() && bg[0] == 0.0 && bg[1] == 0.0 && bg[2] == 0.0);
  for (const char* stage : {"search", "obstacles", "cones", "smoothing", "camera"}) {
    window_->stageBar()->setStage(stage);
    waitForPlan();
    QApplication::processEvents();
    const QSize size = window_->size(), least = window_->minimumSizeHint();
    QVERIFY2(size.width() <= 1280 && size.height() <= 800 && least.width() <= 1280 &&
                 least.height() <= 800,
             qPrintable(QString("stage %1: window %2x%3, minimum %4x%5")
                            .arg(stage)
                            .arg(size.width())
                            .arg(size.height())
                            .arg(least.width())
                            .arg(least.height())));
    const QString clipped = clippedTexts();
    QVERIFY2(clipped.isEmpty(), qPrintable(QString("stage ") + stage + ": " + clipped));
    // The view's own texts at 1.4 times their size in the narrow view between the docks (the
    // second reader: the counts line ran off the view's edge, "timeline (click to seek)"
    // ran into the time): each inside the view, none over another.
    QVERIFY(!window_->grabView().isNull());
    vtkRenderer* scene = window_->roadmapView().renderer();
    const int viewWidth = scene->GetSize()[0];
    std::vector<std::pair<QString, std::array<double, 4>>> boxes;
    vtkPropCollection* props = scene->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp()) {
      auto* t = vtkTextActor::SafeDownCast(p);
      if (t == nullptr || !t->GetVisibility() || t->GetInput() == nullptr || !*t->GetInput())
        continue;
      std::array<double, 4> bb{};
      t->GetBoundingBox(scene, bb.data());  // relative to the text's anchor
      const int* anchor = t->GetPositionCoordinate()->GetComputedDisplayValue(scene);
      bb = {anchor[0] + bb[0], anchor[0] + bb[1], anchor[1] + bb[2], anchor[1] + bb[3]};
      QVERIFY2(bb[0] >= -1.0 && bb[1] <= viewWidth + 1.0,
               qPrintable(QString("stage %1: \"%2\" spans x %3 to %4 in a %5 px view")
                              .arg(stage)
                              .arg(t->GetInput())
                              .arg(bb[0])
                              .arg(bb[1])
                              .arg(viewWidth)));
      for (const auto& [other, ob] : boxes)
        QVERIFY2(bb[1] <= ob[0] || ob[1] <= bb[0] || bb[3] <= ob[2] || ob[3] <= bb[2],
                 qPrintable(QString("stage %1: \"%2\" (x %4-%5, y %6-%7) overlaps \"%3\" (x "
                                    "%8-%9, y %10-%11)")
                                .arg(stage, t->GetInput(), other)
                                .arg(bb[0])
                                .arg(bb[1])
                                .arg(bb[2])
                                .arg(bb[3])
                                .arg(ob[0])
                                .arg(ob[1])
                                .arg(ob[2])
                                .arg(ob[3])));
      boxes.push_back({QString(t->GetInput()).left(40), bb});
    }
    // The counts line keeps its size: broken where its items part rather than shrunk (it
    // had fallen to 60 %, smaller than without presentation mode), relative to the title.
    int titleFont = 0, countsFont = 0;
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp()) {
      auto* t = vtkTextActor::SafeDownCast(p);
      if (t == nullptr || !t->GetVisibility() || t->GetInput() == nullptr) continue;
      const QString text = t->GetInput();
      if (text.startsWith("maze-plan")) titleFont = t->GetTextProperty()->GetFontSize();
      if (text.contains("expanded")) countsFont = t->GetTextProperty()->GetFontSize();
    }
    QVERIFY2(titleFont > 0 && countsFont >= 0.9 * titleFont * 14.0 / 17.0,
             qPrintable(QString("stage %1: counts line %2 pt beside a %3 pt title")
                            .arg(stage)
                            .arg(countsFont)
                            .arg(titleFont)));
    // The side docks widened with their panels: none scrolls sideways.
    for (QDockWidget* d : window_->findChildren<QDockWidget*>()) {
      auto* scroll = qobject_cast<QScrollArea*>(d->widget());
      if (!d->isVisible() || !scroll || window_->dockWidgetArea(d) == Qt::BottomDockWidgetArea)
        continue;
      QVERIFY2(
          !scroll->horizontalScrollBar()->isVisible(),
          qPrintable(QString("stage %1: the %2 dock scrolls sideways (panel %3 px, dock %4 px)")
                         .arg(stage)
                         .arg(d->windowTitle())
                         .arg(scroll->widget()->minimumSizeHint().width())
                         .arg(d->width())));
    }
  }
  window_->stageBar()->setStage("search");
  waitForPlan();
  view->setFocus();
  QTest::keyClick(view, Qt::Key_F5);
  QVERIFY(!window_->presentationMode());
  QCOMPARE(titleSize(), before);
  QCOMPARE(QApplication::font().pointSizeF(), points);
  QVERIFY(ren->GetGradientBackground());
}
