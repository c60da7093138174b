// DocumentController (app/studio/document_controller.h): what a file holds, judged by its
// content; the generation and bookmarks of a replaced document; the scenario saved from the
// edited query; the recent files list (newest first, no duplicates, ten at most).

#include <gtest/gtest.h>

#include <QSettings>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <string>

#include "document_controller.h"
#include "scene_document.h"
#include "vtp/io/build_recipe.h"
#include "vtp/io/scenario.h"
#include "vtp/scene/ray_scene.h"

namespace vtp::studio {
namespace {

std::string writeFile(const QTemporaryDir& dir, const char* name, const std::string& body) {
  const std::string p = dir.filePath(name).toStdString();
  std::ofstream(p, std::ios::binary) << body;
  return p;
}

// The Roadmap dock's settings for a document follow the rule `vtp build` and `vtp plan` use
// (build_recipe.h): a scenario that leaves r_min and r_max out gets the scene's size (0.25
// and 2 for a scene in metres; before, 0.05 and coverage 0.95 from ScenarioBuild's
// defaults), a default r_min may be halved, a given one is kept, and its coverage and
// camera radius are the scenario's.
TEST(SceneDocumentSettings, FollowTheRuleOfVtpBuild) {
  QTemporaryDir dir;
  const std::string bare = writeFile(dir, "bare.json", R"({"scene": {"generator": "rooms"},
      "camera_radius": 0.2, "focus": [5, 1.2, 5], "start": [2, 1.2, 2], "goal": [8, 1.2, 8]})");
  const SceneDocument doc = scenarioDocument(bare);
  const BuildSettings b = buildSettingsOf(doc);
  const RayScene scene(*doc.mesh);
  const BuildRecipe cli = buildRecipe(scene, doc.domain, false, withScenario({}, {}, 0.2));
  EXPECT_EQ(b.sampler.rMin, cli.sampler.rMin);
  EXPECT_EQ(b.sampler.rMax, cli.sampler.rMax);
  EXPECT_EQ(b.sampler.rMin, 0.25);
  EXPECT_EQ(b.sampler.coverage, 0.9);
  EXPECT_EQ(b.sampler.rMinHalvings, 3);
  EXPECT_EQ(b.cameraRadius, 0.2);
  const std::string given = writeFile(dir, "given.json", R"({"scene": {"generator": "rooms"},
      "roadmap": {"build": {"r_min": 0.4, "coverage": 0.7}}, "camera_radius": 0.2,
      "focus": [5, 1.2, 5], "start": [2, 1.2, 2], "goal": [8, 1.2, 8]})");
  const BuildSettings g = buildSettingsOf(scenarioDocument(given));
  EXPECT_EQ(g.sampler.rMin, 0.4);
  EXPECT_EQ(g.sampler.rMinHalvings, 0);
  EXPECT_EQ(g.sampler.rMax, 2.0);
  EXPECT_EQ(g.sampler.coverage, 0.7);
}

TEST(DocumentController, AFileIsJudgedByItsContent) {
  QTemporaryDir dir;
  using Kind = DocumentController::FileKind;
  // A roadmap by its magic whatever its name, cases and scenarios by their JSON, else a mesh.
  EXPECT_EQ(DocumentController::kindOf(
                QString::fromStdString(writeFile(dir, "map.json", "VTPROADM\x01\x02"))),
            Kind::Roadmap);
  EXPECT_EQ(DocumentController::kindOf(
                QString::fromStdString(writeFile(dir, "c.json", R"({"cases": []})"))),
            Kind::Cases);
  EXPECT_EQ(DocumentController::kindOf(
                QString::fromStdString(writeFile(dir, "s.JSON", R"({"scene": {}})"))),
            Kind::Scenario);
  EXPECT_EQ(
      DocumentController::kindOf(QString::fromStdString(writeFile(dir, "m.obj", "v 0 0 0\n"))),
      Kind::Mesh);
  const QString missing = dir.filePath("nothing-here.obj");
  try {
    DocumentController::kindOf(missing);
    FAIL() << "a missing file was judged";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nothing-here.obj"), std::string::npos) << e.what();
  }
}

TEST(DocumentController, ReplacingTheDocumentStartsAGenerationWithItsBookmarks) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
  DocumentController docs(&settings, nullptr);
  EXPECT_EQ(docs.generation(), 0);
  SceneDocument a;
  a.name = "a";
  a.scenario = Scenario{};
  a.scenario->bookmarks.push_back({"door", {{1, 2, 3}, {0, 0, 0}, {0, 1, 0}}});
  docs.replace(a);
  EXPECT_EQ(docs.generation(), 1);
  ASSERT_EQ(docs.bookmarks().size(), 1u);
  EXPECT_EQ(docs.bookmarks()[0].name, "door");
  docs.bookmarks().push_back({"hall", {{4, 5, 6}, {0, 0, 0}, {0, 1, 0}}});
  SceneDocument b;
  b.name = "b";  // a bare scene: no bookmarks
  docs.replace(b);
  EXPECT_EQ(docs.generation(), 2);
  EXPECT_EQ(docs.current().name, "b");
  EXPECT_TRUE(docs.bookmarks().empty());
}

// The procedural maze with a scenario, as the plan stages edit it.
SceneDocument mazeScenario() {
  SceneDocument d;
  d.name = "maze";
  d.generator = "maze";
  d.scenario = Scenario{};
  return d;
}

TEST(DocumentController, TheSavedScenarioCarriesTheEditedQueryAndTheBookmarks) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
  DocumentController docs(&settings, nullptr);
  SceneDocument d = mazeScenario();
  d.scenario->alpha = 1.0;
  docs.replace(d);
  docs.bookmarks().push_back({"top", {{0, 9, 0}, {0, 0, 0}, {0, 0, -1}}});
  Query q;
  q.start = {1, 1, 1};
  q.goal = {2, 1, 2};
  q.focus = {3, 1, 3};
  q.alpha = 4.0;
  q.obstacles = {{{5, 1, 5}, 0.5}};
  std::vector<Obstacle> moving = {Obstacle{{{5, 1, 5}, 0.5}, {0.2, 0, 0}, {}}};
  const Scenario sc = docs.scenarioToSave(BuildSettings{}, q, moving);
  EXPECT_EQ(sc.start, q.start);
  EXPECT_EQ(sc.goal, q.goal);
  EXPECT_EQ(sc.focus, q.focus);
  EXPECT_EQ(sc.alpha, 4.0);
  ASSERT_EQ(sc.obstacles.size(), 1u);
  EXPECT_EQ(sc.obstacles[0].radius, 0.5);
  EXPECT_EQ(sc.obstacles[0].velocity.x, 0.2);
  ASSERT_EQ(sc.bookmarks.size(), 1u);
  EXPECT_EQ(sc.bookmarks[0].name, "top");
}

// A keyframed obstacle keeps its keyframes in the saved scenario, moved with a drag (the
// saved file had lost them: the obstacle stood still when the file was opened again).
TEST(DocumentController, TheSavedScenarioKeepsAKeyframedObstaclesMotion) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
  DocumentController docs(&settings, nullptr);
  docs.replace(mazeScenario());
  const Obstacle moving{{{5, 1, 5}, 0.5}, {}, {{0.0, {5, 1, 5}}, {2.0, {7, 1, 5}}}};
  Query q;
  q.obstacles = {{{6, 1, 4}, 0.5}};  // dragged by (1, 0, -1) at time 0
  const Scenario sc = docs.scenarioToSave(BuildSettings{}, q, {moving});
  ASSERT_EQ(sc.obstacles.size(), 1u);
  const ScenarioObstacle& o = sc.obstacles[0];
  EXPECT_EQ(o.velocity, Vec3{});  // one motion: the keyframes
  ASSERT_EQ(o.keyframes.size(), 2u);
  EXPECT_EQ(o.keyframes[0].center, (Vec3{6, 1, 4}));
  EXPECT_EQ(o.keyframes[1].t, 2.0);
  EXPECT_EQ(o.keyframes[1].center, (Vec3{8, 1, 4}));
  EXPECT_EQ(o.centerAt(1.0), (Vec3{7, 1, 4}));
}

TEST(DocumentController, RecentFilesAreNewestFirstWithoutRepeatsAndAtMostTen) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
  DocumentController docs(&settings, nullptr);
  int changes = 0;
  QObject::connect(&docs, &DocumentController::recentChanged, [&] { ++changes; });
  for (int k = 0; k < 12; ++k)
    docs.addRecent(dir.filePath(QString("f%1.json").arg(k)));
  docs.addRecent(dir.filePath("f5.json"));  // again: moves to the front
  const QStringList list = docs.recent();
  ASSERT_EQ(list.size(), 10);
  EXPECT_TRUE(list[0].endsWith("f5.json"));
  EXPECT_TRUE(list[1].endsWith("f11.json"));
  EXPECT_EQ(list.filter("f5.json").size(), 1);
  EXPECT_EQ(changes, 13);
  docs.clearRecent();
  EXPECT_TRUE(docs.recent().isEmpty());
  EXPECT_EQ(changes, 14);
}

}  // namespace
}  // namespace vtp::studio
