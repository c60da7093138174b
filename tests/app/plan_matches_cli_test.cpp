// The path the GUI draws is the path `vtp plan` reports, on a real scene nobody here
// modelled (a review found the GUI's maze path 51.99 m against the CLI's 51.464 m: the GUI
// smooths with every occlusion map recorded, and that had changed the moves). The roadmap
// of hospital_floor1_walls is built by `vtp build` with the defaults; each of several
// queries across the floor, with obstacles on the straight line, is written as a scenario
// naming that roadmap file, opened in the real window and planned there, and planned by
// `vtp plan --json`: the coarse and smoothed points must be the same doubles.

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "main_window.h"
#include "plan_controller.h"
#include "stage_bar.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/planning/path.h"
#include "vtp/widgets/plan_view.h"

using namespace vtp;
using namespace vtp::studio;

namespace {

nlohmann::json point(const Vec3& p) {
  return nlohmann::json::array({p.x, p.y, p.z});
}

// Runs the vtp CLI; its standard output, and the exit code in `code`.
QByteArray runVtp(const QStringList& args, int& code) {
  QProcess p;
  p.start(QStringLiteral(VTP_CLI_EXE), args);
  if (!p.waitForFinished(300000)) {
    code = -1;
    return {};
  }
  code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  if (code != 0)
    std::fprintf(stderr, "vtp %s: %s\n", qPrintable(args.join(' ')),
                 p.readAllStandardError().constData());
  return p.readAllStandardOutput();
}

bool writeJson(const QString& path, const nlohmann::json& j) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly) && file.write(QByteArray::fromStdString(j.dump(1))) > 0;
}

}  // namespace

class PlanMatchesCliTest : public QObject {
  Q_OBJECT

 private slots:
  void theWindowsPathIsVtpPlansOnARealScene();
  void aSceneInMillimetresIsShownAndPlannedInItsUnit();
  void aSceneScaledDownIsShownWithTheDecimalsItNeeds();

 private:
  // Opens the scenario in the window, shows `stage` and waits for its plan (in `shown`).
  static void planInTheWindow(MainWindow& window, const QString& scenario, const char* stage,
                              const PlanRecords*& shown);
  // The window as every test here shows it.
  static void showWindow(MainWindow& window);
  // `vtp build SCENE --scale SCALE --out MAP` with the defaults, and its roadmap read back.
  static void buildScaledScene(const std::string& scene, double scale, const QString& mapPath,
                               Roadmap& map);
};

void PlanMatchesCliTest::showWindow(MainWindow& window) {
  window.setQuiet(true);
  window.resize(1200, 800);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
}

void PlanMatchesCliTest::buildScaledScene(const std::string& scene, double scale,
                                          const QString& mapPath, Roadmap& map) {
  int code = 0;
  runVtp({"build", QString::fromStdString(scene), "--scale", QString::number(scale, 'g', 17),
          "--out", mapPath},
         code);
  QCOMPARE(code, 0);
  map = readRoadmap(mapPath.toStdString());
}

void PlanMatchesCliTest::planInTheWindow(MainWindow& window, const QString& scenario,
                                         const char* stage, const PlanRecords*& shown) {
  shown = nullptr;
  QVERIFY2(window.openScenarioFile(scenario), qPrintable(window.lastError()));
  QTRY_VERIFY_WITH_TIMEOUT(window.roadmap() != nullptr, 30000);
  window.stageBar()->setStage(stage);
  PlanController* pc = window.planController();
  QTRY_VERIFY_WITH_TIMEOUT(
      !pc->busy() && pc->latest() && pc->latest()->generation == pc->requestedGeneration(), 30000);
  shown = pc->latest().get();
}

void PlanMatchesCliTest::theWindowsPathIsVtpPlansOnARealScene() {
  const std::string scene = std::string(VTP_SCENES_DIR) + "/hospital_floor1_walls.dae";
  if (!std::filesystem::exists(scene)) QSKIP("the shared hospital_floor1_walls.dae is absent");
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString mapPath = dir.filePath("hospital.vtpmap");
  int code = 0;
  runVtp({"build", QString::fromStdString(scene), "--out", mapPath}, code);
  QCOMPARE(code, 0);
  const Roadmap map = readRoadmap(mapPath.toStdString());

  // Queries: pairs of sphere centres of the largest component, far apart along the floor's
  // long axis, the focus at a sphere midway, two obstacles on the straight line.
  std::vector<std::size_t> count(map.componentCount, 0);
  for (const std::uint32_t c : map.component)
    ++count[c];
  const auto biggest =
      static_cast<std::uint32_t>(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<std::uint32_t> spheres;
  for (std::size_t p = 0; p < map.portals.size(); ++p)
    if (map.component[p] == biggest) spheres.push_back(map.portals[p].sphereA);
  std::sort(spheres.begin(), spheres.end());
  spheres.erase(std::unique(spheres.begin(), spheres.end()), spheres.end());
  const Vec3 ext = map.domain.size();
  const int axis = ext.x >= ext.z ? 0 : 2;
  const auto along = [&](std::uint32_t s) {
    return axis == 0 ? map.spheres[s].center.x : map.spheres[s].center.z;
  };
  std::sort(spheres.begin(), spheres.end(),
            [&](std::uint32_t a, std::uint32_t b) { return along(a) < along(b); });
  QVERIFY(spheres.size() > 200);

  MainWindow window;
  showWindow(window);
  if (QTest::currentTestFailed()) return;
  constexpr int kQueries = 6;
  int compared = 0, withMaps = 0;
  for (int k = 0; k < kQueries; ++k) {
    // Start from the first tenth, goal from the last, each query another pair.
    const std::size_t n = spheres.size();
    const std::uint32_t a = spheres[(k * 37) % (n / 10)];
    const std::uint32_t b = spheres[n - 1 - (k * 53) % (n / 10)];
    const std::uint32_t f = spheres[n / 2 + (k * 71) % (n / 5) - n / 10];
    const Vec3 start = map.spheres[a].center, goal = map.spheres[b].center;
    nlohmann::json s = {{"scene", {{"file", scene}}},
                        {"roadmap", {{"file", "hospital.vtpmap"}}},
                        {"camera_radius", map.cameraRadius},
                        {"start", point(start)},
                        {"goal", point(goal)},
                        {"focus", point(map.spheres[f].center)},
                        {"alpha", 2.0},
                        {"strategy", "hull"},
                        {"obstacles", nlohmann::json::array()}};
    for (const double t : {0.35, 0.65})
      s["obstacles"].push_back({{"center", point(start + (goal - start) * t)}, {"radius", 0.4}});
    const QString scenario = dir.filePath(QString("query%1.json").arg(k));
    QVERIFY(writeJson(scenario, s));
    const QByteArray out = runVtp({"plan", scenario, "--json"}, code);
    if (code == 3) continue;  // no path: nothing to compare
    QCOMPARE(code, 0);
    const nlohmann::json cli = nlohmann::json::parse(out.toStdString());

    const PlanRecords* planned = nullptr;
    planInTheWindow(window, scenario, "smoothing", planned);
    QVERIFY(planned != nullptr);
    const PlanRecords& gui = *planned;
    PlanController* pc = window.planController();
    const std::string where = "query " + std::to_string(k) + " (spheres " + std::to_string(a) +
                              " -> " + std::to_string(b) + ", focus " + std::to_string(f) + ")";
    const auto same = [&](const std::vector<Vec3>& shown, const nlohmann::json& reported,
                          const char* what) {
      QVERIFY2(shown.size() == reported.size(),
               qPrintable(QString("%1: %2 points in the window, %3 from vtp plan")
                              .arg(QString::fromStdString(where + ", " + what))
                              .arg(shown.size())
                              .arg(reported.size())));
      for (std::size_t i = 0; i < shown.size(); ++i) {
        const Vec3 r{reported[i][0].get<double>(), reported[i][1].get<double>(),
                     reported[i][2].get<double>()};
        QVERIFY2(distance(shown[i], r) == 0.0,
                 qPrintable(QString::fromStdString(where + ", " + what + ": point " +
                                                   std::to_string(i) + " differs by " +
                                                   std::to_string(distance(shown[i], r)))));
      }
    };
    same(pathPoints(gui.result.coarse), cli["coarse"], "coarse");
    same(gui.smoothed.points, cli["path"], "smoothed");
    // The numbers the window prints are vtp plan's: the counts line names the coarse path
    // and the smoothed one (it printed the smoothed length beside a coarse path drawn).
    QCOMPARE(gui.coarseMetrics.length, cli["coarse_metrics"]["length"].get<double>());
    QCOMPARE(gui.smoothedMetrics.length, cli["metrics"]["length"].get<double>());
    QCOMPARE(gui.smoothedMetrics.visibility, cli["metrics"]["visibility"].get<double>());
    const std::string counts = pc->view().countsText();
    char coarseText[64], smoothedText[64];
    std::snprintf(coarseText, sizeof coarseText, "coarse %.2f m",
                  cli["coarse_metrics"]["length"].get<double>());
    std::snprintf(smoothedText, sizeof smoothedText, "smoothed %.2f m",
                  cli["metrics"]["length"].get<double>());
    QVERIFY2(counts.find(coarseText) != std::string::npos, counts.c_str());
    QVERIFY2(counts.find(smoothedText) != std::string::npos, counts.c_str());
    ++compared;
    withMaps += gui.smoothing.maps.size() > 0 ? 1 : 0;
  }
  std::printf("%d of %d queries compared, %d with occlusion maps shown\n", compared, kQueries,
              withMaps);

  // A flight (a moving obstacle): the camera stage's figures are `vtp plan --time 6`'s (it
  // printed the static plan's beside the flight).
  {
    const std::size_t n = spheres.size();
    const Vec3 start = map.spheres[spheres[3]].center, goal = map.spheres[spheres[n - 4]].center;
    nlohmann::json s = {{"scene", {{"file", scene}}},
                        {"roadmap", {{"file", "hospital.vtpmap"}}},
                        {"camera_radius", map.cameraRadius},
                        {"start", point(start)},
                        {"goal", point(goal)},
                        {"focus", point(map.spheres[spheres[n / 2]].center)},
                        {"alpha", 2.0},
                        {"strategy", "hull"},
                        {"obstacles",
                         {{{"center", point(start + (goal - start) * 0.5)},
                           {"radius", 0.3},
                           {"velocity", {0.3, 0.0, 0.0}}}}}};
    // The same with a second obstacle that moves along keyframes, and with that one alone
    // (the GUI had dropped keyframes: it flew the first past a still second, and with the
    // second alone it flew nothing).
    const Vec3 mid = start + (goal - start) * 0.5;
    const nlohmann::json keyframed = {
        {"center", point(mid + Vec3{0.0, 0.0, 0.8})},
        {"radius", 0.3},
        {"keyframes",
         {{{"t", 0.0}, {"center", point(mid + Vec3{0.0, 0.0, 0.8})}},
          {{"t", 3.0}, {"center", point(mid + Vec3{-0.8, 0.0, 0.0})}},
          {{"t", 6.0}, {"center", point(mid + Vec3{0.0, 0.0, -0.8})}}}}};
    nlohmann::json both = s, keyframesOnly = s;
    both["obstacles"].push_back(keyframed);
    keyframesOnly["obstacles"] = nlohmann::json::array({keyframed});
    const std::pair<const char*, nlohmann::json> flights[] = {
        {"flight.json", s},
        {"flight_keyframes.json", both},
        {"flight_keyframes_only.json", keyframesOnly}};
    for (const auto& [file, scenarioJson] : flights) {
      const QString scenario = dir.filePath(file);
      QVERIFY(writeJson(scenario, scenarioJson));
      const QByteArray out = runVtp({"plan", scenario, "--json", "--time", "6"}, code);
      QCOMPARE(code, 0);
      const nlohmann::json cli = nlohmann::json::parse(out.toStdString());
      const PlanRecords* planned = nullptr;
      planInTheWindow(window, scenario, "camera", planned);
      QVERIFY(planned != nullptr);
      const PlanRecords& gui = *planned;
      PlanController* pc = window.planController();
      QVERIFY2(gui.flightMetrics.has_value(), file);
      QCOMPARE(gui.flightMetrics->length, cli["metrics"]["length"].get<double>());
      QCOMPARE(gui.flightMetrics->visibility, cli["metrics"]["visibility"].get<double>());
      QCOMPARE(static_cast<double>(gui.flightExpanded), cli["metrics"]["expanded"].get<double>());
      QCOMPARE(static_cast<double>(gui.flightEdgesTested),
               cli["metrics"]["edges_tested"].get<double>());
      char flightText[64];
      std::snprintf(flightText, sizeof flightText, "flight %.2f m",
                    cli["metrics"]["length"].get<double>());
      const std::string counts = pc->view().countsText();
      QVERIFY2(counts.find(flightText) != std::string::npos, counts.c_str());
    }
  }
  QVERIFY(compared >= 4);
  QVERIFY(withMaps >= 1);  // else the GUI's extra maps were never in play
}

// small_house_walls in millimetres (scale 1000): the panels hold the scenario's lengths
// (their ranges were made for metres: the camera radius of 100 read 10, an obstacle's
// radius of 400 read 20, r_min 250 read 100), an edit of another field plans with them
// (alpha typed in the Plan dock planned with the clamped camera radius), and the texts say
// "units", not "m".
void PlanMatchesCliTest::aSceneInMillimetresIsShownAndPlannedInItsUnit() {
  const std::string scene = std::string(VTP_SCENES_DIR) + "/small_house_walls.dae";
  if (!std::filesystem::exists(scene)) QSKIP("the shared small_house_walls.dae is absent");
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  Roadmap map;
  buildScaledScene(scene, 1000.0, dir.filePath("house_mm.vtpmap"), map);
  if (QTest::currentTestFailed()) return;
  int code = 0;
  QCOMPARE(map.cameraRadius, 100.0);  // 0.1 u, u = 1000 (scene_scale.h)
  const nlohmann::json s = {
      {"scene", {{"file", scene}, {"scale", 1000.0}}},
      {"roadmap", {{"file", "house_mm.vtpmap"}}},
      {"camera_radius", map.cameraRadius},
      {"start", {1000.0, 1500.0, -4800.0}},
      {"goal", {8500.0, 1500.0, 4800.0}},
      {"focus", {-6000.0, 1200.0, 1000.0}},
      {"alpha", 2.0},
      {"strategy", "hull"},
      {"obstacles",
       {{{"center", {500.0, 1200.0, -2000.0}}, {"radius", 400.0}, {"velocity", {300.0, 0.0, 0.0}}},
        {{"center", {6000.0, 1200.0, 3000.0}}, {"radius", 500.0}}}}};
  const QString scenario = dir.filePath("house_mm.json");
  QVERIFY(writeJson(scenario, s));

  MainWindow window;
  showWindow(window);
  if (QTest::currentTestFailed()) return;
  const PlanRecords* planned = nullptr;
  planInTheWindow(window, scenario, "smoothing", planned);
  QVERIFY(planned != nullptr);
  QCOMPARE(planned->lengthUnit, 1000.0);
  auto box = [&](const char* name) {
    auto* b = window.findChild<QDoubleSpinBox*>(name);
    if (b == nullptr) qFatal("no field %s", name);
    return b;
  };
  QCOMPARE(box("plan.cameraRadius")->value(), 100.0);
  QCOMPARE(box("plan.obstacleRadius")->value(), 400.0);  // O0, selected
  QCOMPARE(box("plan.vx")->value(), 300.0);
  QCOMPARE(box("param.rMin")->value(), map.params.rMin);
  QCOMPARE(box("param.rMax")->value(), map.params.rMax);
  QCOMPARE(box("param.cameraRadius")->value(), map.cameraRadius);
  QVERIFY2(box("param.rMin")->suffix() == " units", qPrintable(box("param.rMin")->suffix()));

  // Alpha typed in the Plan dock: the window plans what `vtp plan --alpha 3` plans.
  QDoubleSpinBox* alpha = box("plan.alpha");
  alpha->setFocus();
  alpha->selectAll();
  QTest::keyClicks(alpha, "3");
  QTest::keyClick(alpha, Qt::Key_Enter);
  PlanController* pc = window.planController();
  QTRY_VERIFY_WITH_TIMEOUT(pc->query().alpha == 3.0, 5000);
  QCOMPARE(pc->query().cameraRadius, 100.0);
  QTRY_VERIFY_WITH_TIMEOUT(
      !pc->busy() && pc->latest() && pc->latest()->generation == pc->requestedGeneration(), 30000);
  const PlanRecords& gui = *pc->latest();
  const QByteArray out = runVtp({"plan", scenario, "--alpha", "3", "--json"}, code);
  QCOMPARE(code, 0);
  const nlohmann::json cli = nlohmann::json::parse(out.toStdString());
  QCOMPARE(cli["length_unit"].get<double>(), 1000.0);
  const std::vector<Vec3> smoothed = gui.smoothed.points;
  QCOMPARE(smoothed.size(), cli["path"].size());
  for (std::size_t i = 0; i < smoothed.size(); ++i) {
    const Vec3 r{cli["path"][i][0].get<double>(), cli["path"][i][1].get<double>(),
                 cli["path"][i][2].get<double>()};
    QVERIFY2(distance(smoothed[i], r) == 0.0, qPrintable(QString("point %1 differs").arg(i)));
  }
  QCOMPARE(gui.smoothedMetrics.length, cli["metrics"]["length"].get<double>());
  char smoothedText[64];
  std::snprintf(smoothedText, sizeof smoothedText, "smoothed %.2f units",
                cli["metrics"]["length"].get<double>());
  const std::string counts = pc->view().countsText();
  QVERIFY2(counts.find(smoothedText) != std::string::npos, counts.c_str());
}

// small_house_walls scaled by 0.001: the fields hold lengths below their metre ranges'
// ends (the camera radius of 0.0001 read 0.01, the range's start), and the texts carry the
// decimals the unit needs (the counts line read "smoothed 0.01 units", the title "rc 0.00").
void PlanMatchesCliTest::aSceneScaledDownIsShownWithTheDecimalsItNeeds() {
  const std::string scene = std::string(VTP_SCENES_DIR) + "/small_house_walls.dae";
  if (!std::filesystem::exists(scene)) QSKIP("the shared small_house_walls.dae is absent");
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  Roadmap map;
  buildScaledScene(scene, 0.001, dir.filePath("house_small.vtpmap"), map);
  if (QTest::currentTestFailed()) return;
  int code = 0;
  const double s = 0.001;
  const nlohmann::json j = {
      {"scene", {{"file", scene}, {"scale", s}}},
      {"roadmap", {{"file", "house_small.vtpmap"}}},
      {"camera_radius", map.cameraRadius},
      {"start", {1.0 * s, 1.5 * s, -4.8 * s}},
      {"goal", {8.5 * s, 1.5 * s, 4.8 * s}},
      {"focus", {-6.0 * s, 1.2 * s, 1.0 * s}},
      {"obstacles", {{{"center", {6.0 * s, 1.2 * s, 3.0 * s}}, {"radius", 0.5 * s}}}}};
  const QString scenario = dir.filePath("house_small.json");
  QVERIFY(writeJson(scenario, j));
  MainWindow window;
  showWindow(window);
  if (QTest::currentTestFailed()) return;
  const PlanRecords* planned = nullptr;
  planInTheWindow(window, scenario, "smoothing", planned);
  QVERIFY(planned != nullptr);
  QCOMPARE(planned->lengthUnit, 0.001);
  auto* radius = window.findChild<QDoubleSpinBox*>("plan.cameraRadius");
  QVERIFY(radius != nullptr);
  QCOMPARE(radius->value(), map.cameraRadius);  // 0.0001
  auto* obstacle = window.findChild<QDoubleSpinBox*>("plan.obstacleRadius");
  QVERIFY(obstacle != nullptr);
  QCOMPARE(obstacle->value(), 0.5 * s);
  const QByteArray out = runVtp({"plan", scenario, "--json"}, code);
  QCOMPARE(code, 0);
  const nlohmann::json cli = nlohmann::json::parse(out.toStdString());
  char smoothedText[64];
  std::snprintf(smoothedText, sizeof smoothedText, "smoothed %.5f units",
                cli["metrics"]["length"].get<double>());
  const std::string counts = window.planController()->view().countsText();
  QVERIFY2(counts.find(smoothedText) != std::string::npos, counts.c_str());
  // The camera stage's inset: its near plane inside the house (2 cm fixed clipped it whole,
  // the inset was black).
  window.stageBar()->setStage("camera");
  QTRY_VERIFY_WITH_TIMEOUT(!window.planController()->busy(), 30000);
  window.setStep(30);
  QApplication::processEvents();
  double nearest = 1e9;
  vtkRendererCollection* renderers = window.viewWidget()->renderWindow()->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem()) {
    const double* vp = r->GetViewport();
    if (vp[2] < 0.5 && vp[3] < 0.5 && r->GetDraw())
      nearest = std::min(nearest, r->GetActiveCamera()->GetClippingRange()[0]);
  }
  QVERIFY2(nearest < 0.001, qPrintable(QString("the inset's near plane is at %1").arg(nearest)));
}

QTEST_MAIN(PlanMatchesCliTest)
#include "plan_matches_cli_test.moc"
