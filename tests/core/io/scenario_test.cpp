// Scenario files: parsing, errors naming the field, round trips, and the shipped scenarios
// (datasets/scenarios) placing focus, start and goal in free space.
#include "vtp/io/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vtp/scene/ray_scene.h"

namespace vtp {
namespace {

namespace fs = std::filesystem;

const char* kMinimal = R"({
  "scene": {"generator": "maze", "seed": 4},
  "camera_radius": 0.3,
  "focus": [1, 2, 3], "start": [4, 5, 6], "goal": [7, 8, 9]
})";

TEST(Scenario, MinimalWithDefaults) {
  const Scenario s = parseScenario(kMinimal);
  EXPECT_EQ(s.scene.generator, "maze");
  EXPECT_EQ(s.scene.seed, 4u);
  ASSERT_TRUE(s.roadmap.build.has_value());
  EXPECT_EQ(s.roadmap.build->visibilityRays, 32);
  EXPECT_EQ(s.cameraRadius, 0.3);
  EXPECT_EQ(s.goal, Vec3(7, 8, 9));
  EXPECT_EQ(s.alpha, 1.0);
  EXPECT_EQ(s.strategy, Strategy::Hull);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_FALSE(s.view.has_value());
  EXPECT_FALSE(s.domain.has_value());
}

TEST(Scenario, FileSceneResolvesAgainstTheScenarioFolder) {
  const Scenario s = parseScenario(R"({
    "scene": {"file": "../scenes/office.dae", "scale": 0.5, "up": "z"},
    "roadmap": {"file": "office.vtpmap"},
    "camera_radius": 0.2, "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0]})",
                                   "/data/scenarios");
  EXPECT_EQ(s.scene.file, "../scenes/office.dae");
  EXPECT_EQ(s.scene.resolvedFile, "/data/scenes/office.dae");
  EXPECT_EQ(s.scene.load.scale, 0.5);
  EXPECT_EQ(s.scene.load.up, UpAxis::Z);
  EXPECT_EQ(s.roadmap.resolvedFile, "/data/scenarios/office.vtpmap");
  EXPECT_FALSE(s.roadmap.build.has_value());
  const Scenario abs = parseScenario(R"({"scene": {"file": "/x/y.obj"}, "camera_radius": 0.2,
    "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0]})",
                                     "/data");
  EXPECT_EQ(abs.scene.resolvedFile, "/x/y.obj");
}

TEST(Scenario, KeyframesAndVelocity) {
  const Scenario s = parseScenario(R"({"scene": {"generator": "city"}, "camera_radius": 0.2,
    "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0],
    "obstacles": [{"center": [1,0,0], "radius": 0.5, "velocity": [1,0,0]},
                  {"center": [0,0,0], "radius": 1,
                   "keyframes": [{"t": 0, "center": [0,0,0]}, {"t": 2, "center": [2,0,4]}]}]})");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].centerAt(2.0), Vec3(3, 0, 0));
  EXPECT_EQ(s.obstacles[1].centerAt(1.0), Vec3(1, 0, 2));
  EXPECT_EQ(s.obstacles[1].centerAt(-1.0), Vec3(0, 0, 0));
  EXPECT_EQ(s.obstacles[1].centerAt(9.0), Vec3(2, 0, 4));
}

void expectError(const std::string& text, const std::string& field) {
  try {
    parseScenario(text, "", "t.json");
    ADD_FAILURE() << "no InputError for field " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"" + field + "\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
  }
}

TEST(Scenario, ErrorsNameTheField) {
  const std::string q =
      R"("camera_radius": 0.2, "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0])";
  expectError(
      R"({"scene": {"generator": "maze"}, "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0]})",
      "camera_radius");
  expectError(R"({"scene": {"generator": "castle"}, )" + q + "}", "scene.generator");
  // A predicate case file where a scenario is meant says what it is ("this is a predicate
  // case file (it has "cases"), not a scenario"; it said: field "cases": unknown field).
  expectError(R"({"cases": [{"id": "a", "kind": "point-point"}]})", "cases");
  try {
    parseScenario(R"({"cases": []})", "", "t.json");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("predicate case file"), std::string::npos) << e.what();
  }
  expectError(R"({"scene": {"generator": "maze", "file": "a.obj"}, )" + q + "}", "scene");
  expectError(R"({"scene": {"generator": "maze", "seed": -1}, )" + q + "}", "scene.seed");
  expectError(R"({"scene": {"file": "a.obj", "up": "w"}, )" + q + "}", "scene.up");
  expectError(R"({"scene": {"file": "a.obj", "scale": 0}, )" + q + "}", "scene.scale");
  expectError(
      R"({"scene": {"generator": "maze"}, "camera_radius": 0.2, "focus": [0,0], "start": [0,0,0], "goal": [0,0,0]})",
      "focus");
  expectError(R"({"scene": {"generator": "maze"}, "strategy": "magic", )" + q + "}", "strategy");
  expectError(R"({"scene": {"generator": "maze"}, "alpha": -1, )" + q + "}", "alpha");
  expectError(R"({"scene": {"generator": "maze"}, "obstacles": [{"center": [0,0,0], "radius": 1},
    {"center": [0,0,0], "radius": -1}], )" +
                  q + "}",
              "obstacles[1].radius");
  expectError(R"({"scene": {"generator": "maze"}, "obstacles": [{"center": [0,0,0], "radius": 1,
    "keyframes": [{"t": 1, "center": [0,0,0]}, {"t": 1, "center": [1,0,0]}]}], )" +
                  q + "}",
              "obstacles[0].keyframes[1].t");
  expectError(
      R"({"scene": {"generator": "maze"}, "roadmap": {"build": {"r_min": 1, "r_max": 0.5}}, )" + q +
          "}",
      "roadmap.build.r_max");
  expectError(
      R"({"scene": {"generator": "maze"}, "roadmap": {"build": {"coverage": 1.5}}, )" + q + "}",
      "roadmap.build.coverage");
  expectError(R"({"scene": {"generator": "maze"}, "camra_radius": 1, )" + q + "}", "camra_radius");
  expectError(
      R"({"scene": {"generator": "maze"}, "domain": {"lo": [0,0,0], "hi": [1,-1,1]}, )" + q + "}",
      "domain");
  expectError(
      R"({"scene": {"generator": "maze"}, "view": {"position": [0,0,0], "focal_point": [1,0,0], "up": [0,0,0]}, )" +
          q + "}",
      "view.up");
  // A view with no direction to look has no picture.
  expectError(
      R"({"scene": {"generator": "maze"}, "view": {"position": [1,2,3], "focal_point": [1,2,3]}, )" +
          q + "}",
      "view.focal_point");
  EXPECT_THROW(parseScenario("{ not json"), InputError);
  EXPECT_THROW(readScenario("/nonexistent/x.json"), InputError);
}

// Camera bookmarks: read, written and read back the same; mistakes named by bookmark and field.
TEST(Scenario, BookmarksRoundTripAndMistakesAreNamed) {
  const std::string q =
      R"("scene": {"generator": "maze"}, "camera_radius": 0.2, "focus": [0,0,0], "start": [0,0,0], "goal": [0,0,0])";
  const Scenario s = parseScenario("{" + q + R"(, "bookmarks": [
    {"name": "doorway", "position": [1, 2, 3], "focal_point": [4, 5, 6], "up": [0, 0, 1]},
    {"name": "above", "position": [0, 9, 0], "focal_point": [0, 0, 0]}]})");
  ASSERT_EQ(s.bookmarks.size(), 2u);
  EXPECT_EQ(s.bookmarks[0].name, "doorway");
  EXPECT_EQ(s.bookmarks[0].view.position, Vec3(1, 2, 3));
  EXPECT_EQ(s.bookmarks[0].view.focalPoint, Vec3(4, 5, 6));
  EXPECT_EQ(s.bookmarks[0].view.up, Vec3(0, 0, 1));
  EXPECT_EQ(s.bookmarks[1].view.up, Vec3(0, 1, 0));  // the default
  const Scenario back = parseScenario(toJson(s));
  ASSERT_EQ(back.bookmarks.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.bookmarks[i].name, s.bookmarks[i].name);
    EXPECT_EQ(back.bookmarks[i].view.position, s.bookmarks[i].view.position);
    EXPECT_EQ(back.bookmarks[i].view.focalPoint, s.bookmarks[i].view.focalPoint);
    EXPECT_EQ(back.bookmarks[i].view.up, s.bookmarks[i].view.up);
  }
  EXPECT_EQ(toJson(parseScenario(kMinimal)).find("bookmarks"), std::string::npos);
  const auto mark = [&](const std::string& body) {
    return "{" + q + R"(, "bookmarks": )" + body + "}";
  };
  expectError(mark(R"({"name": "x"})"), "bookmarks");
  expectError(mark(R"([{"position": [0,0,0], "focal_point": [1,0,0]}])"), "bookmarks[0].name");
  expectError(mark(R"([{"name": "", "position": [0,0,0], "focal_point": [1,0,0]}])"),
              "bookmarks[0].name");
  expectError(mark(R"([{"name": 7, "position": [0,0,0], "focal_point": [1,0,0]}])"),
              "bookmarks[0].name");
  expectError(mark(R"([{"name": "a", "position": [0,0,0], "focal_point": [1,0,0]},
                        {"name": "a", "position": [0,0,0], "focal_point": [2,0,0]}])"),
              "bookmarks[1].name");
  expectError(mark(R"([{"name": "a", "position": [1,1,1], "focal_point": [1,1,1]}])"),
              "bookmarks[0].focal_point");
  // The limit is 80 characters, not bytes (campaign U6): 80 CJK characters (240 bytes) are
  // a name, 81 are not.
  std::string cjk;
  for (int i = 0; i < 80; ++i)
    cjk += "\xe5\xb1\x8b";  // U+5C4B
  const Scenario wide = parseScenario(
      mark(R"([{"name": ")" + cjk + R"(", "position": [0,0,0], "focal_point": [1,0,0]}])"));
  ASSERT_EQ(wide.bookmarks.size(), 1u);
  EXPECT_EQ(wide.bookmarks[0].name, cjk);
  expectError(mark(R"([{"name": ")" + cjk + R"(x", "position": [0,0,0], "focal_point": [1,0,0]}])"),
              "bookmarks[0].name");
  expectError(
      mark(R"([{"name": "a", "position": [0,0,0], "focal_point": [1,0,0], "up": [0,0,0]}])"),
      "bookmarks[0].up");
  expectError(mark(R"([{"name": "a", "position": [0,0,0], "focal_point": [1,0,0], "zoom": 2}])"),
              "bookmarks[0].zoom");
  expectError(mark(R"([{"name": "a", "position": [0,"x",0], "focal_point": [1,0,0]}])"),
              "bookmarks[0].position[1]");
  std::string many = "[";
  for (std::size_t i = 0; i <= kMaxBookmarks; ++i)
    many += std::string(i ? "," : "") + R"({"name": "b)" + std::to_string(i) +
            R"(", "position": [0,0,0], "focal_point": [1,0,0]})";
  expectError(mark(many + "]"), "bookmarks");
}

TEST(Scenario, WriteReadRoundTripRebasesPaths) {
  const fs::path dir = fs::temp_directory_path() / "vtp_scenario_roundtrip";
  fs::remove_all(dir);
  fs::create_directories(dir / "a" / "b");
  {
    std::ofstream(dir / "a" / "s.json") << R"({
      "scene": {"file": "mesh.obj", "up": "z"}, "roadmap": {"file": "m.vtpmap"},
      "domain": {"lo": [0,0,0], "hi": [1,2,3]},
      "camera_radius": 0.25, "focus": [1,2,3], "start": [0.5,0.5,0.5], "goal": [0.1,0.2,0.3],
      "alpha": 3, "strategy": "thesis",
      "obstacles": [{"center": [1,1,1], "radius": 0.4, "velocity": [0,0,1]},
                    {"center": [0,0,0], "radius": 1, "keyframes": [{"t": 0, "center": [0,0,0]}, {"t": 1, "center": [1,1,1]}]}],
      "view": {"position": [9,9,9], "focal_point": [0,0,0], "up": [0,1,0]}})";
  }
  const Scenario s = readScenario((dir / "a" / "s.json").string());
  writeScenario((dir / "a" / "b" / "t.json").string(), s);
  const Scenario t = readScenario((dir / "a" / "b" / "t.json").string());
  EXPECT_EQ(t.scene.file, "../mesh.obj");
  EXPECT_EQ(fs::path(t.scene.resolvedFile).lexically_normal(),
            fs::path(s.scene.resolvedFile).lexically_normal());
  EXPECT_EQ(t.roadmap.file, "../m.vtpmap");
  EXPECT_EQ(t.scene.load.up, UpAxis::Z);
  EXPECT_EQ(t.domain->hi, Vec3(1, 2, 3));
  EXPECT_EQ(t.cameraRadius, 0.25);
  EXPECT_EQ(t.focus, s.focus);
  EXPECT_EQ(t.start, s.start);
  EXPECT_EQ(t.goal, s.goal);
  EXPECT_EQ(t.alpha, 3.0);
  EXPECT_EQ(t.strategy, Strategy::Thesis);
  ASSERT_EQ(t.obstacles.size(), 2u);
  EXPECT_EQ(t.obstacles[0].velocity, Vec3(0, 0, 1));
  EXPECT_EQ(t.obstacles[1].keyframes.size(), 2u);
  EXPECT_EQ(t.view->position, Vec3(9, 9, 9));
  EXPECT_EQ(toJson(parseScenario(toJson(t))), toJson(t)) << "text round trip is stable";
  fs::remove_all(dir);
}

// The shipped scenarios: they parse, and focus, start and goal lie in free space with
// clearance at least the camera radius, inside the sampling domain. Each has its own view
// but maze, the default, which the GUI frames itself (RoadmapView::resetCamera fits the
// domain into the area the title lines and the legend leave free; its hand-made view had
// the goal outside the picture and the start under the title lines).
TEST(Scenario, ShippedScenariosAreInFreeSpace) {
  const fs::path dir = fs::path(VTP_DATASETS_DIR) / "scenarios";
  for (const char* name : {"city", "maze", "rooms", "pillars"}) {
    SCOPED_TRACE(name);
    const Scenario s = readScenario((dir / (std::string(name) + ".json")).string());
    EXPECT_EQ(s.scene.generator, name);
    ASSERT_TRUE(s.roadmap.build.has_value());
    EXPECT_GE(s.obstacles.size(), 2u);
    EXPECT_LE(s.obstacles.size(), 4u);
    EXPECT_EQ(s.view.has_value(), std::string(name) != "maze");
    LoadReport report;
    const TriangleMesh mesh = loadScenarioScene(s, &report);
    EXPECT_EQ(report.triangles, mesh.triangles.size());
    const RayScene scene(mesh);
    const Aabb domain = s.domain.value_or(mesh.bounds());
    for (const auto& [label, p] :
         {std::pair{"focus", s.focus}, std::pair{"start", s.start}, std::pair{"goal", s.goal}}) {
      EXPECT_TRUE(domain.contains(p)) << label;
      EXPECT_FALSE(scene.inside(p)) << label;
      const double clearance = scene.distanceToGeometry(p, 100.0);
      EXPECT_GE(clearance, s.cameraRadius) << label << " clearance " << clearance;
      std::printf("[ scenario ] %-8s %-5s clearance %.2f m (camera radius %.2f)\n", name, label,
                  clearance, s.cameraRadius);
    }
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      EXPECT_TRUE(domain.contains(s.obstacles[i].centerAt(0.0))) << "obstacle " << i;
    }
  }
}

// Every shipped scenario's obstacles start in free space: a ball that starts inside a wall
// (rooms' O2 did, by 0.2 m, and the pictures showed it through the partition) is no scene
// a student should be shown.
TEST(Scenario, ShippedObstaclesStartClearOfTheGeometry) {
  const fs::path dir = fs::path(VTP_DATASETS_DIR) / "scenarios";
  int checked = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().filename().string());
    const Scenario s = readScenario(e.path().string());
    const TriangleMesh mesh = loadScenarioScene(s);
    const RayScene scene(mesh);
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const Vec3 c = s.obstacles[i].centerAt(0.0);
      const double r = s.obstacles[i].radius;
      EXPECT_FALSE(scene.inside(c)) << "obstacle " << i;
      const double gap = scene.distanceToGeometry(c, 100.0) - r;
      EXPECT_GE(gap, 0.0) << "obstacle " << i << " at (" << c.x << ", " << c.y << ", " << c.z
                          << "), radius " << r << ": " << -gap << " m into the geometry";
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A scenario's description and claims are read, checked for form, and written back.
TEST(Scenario, DescriptionAndClaimsRoundTrip) {
  const std::string text = R"({"description": "what it shows", "scene": {"generator": "maze"},
    "camera_radius": 0.3, "focus": [1, 1, 1], "start": [1, 1, 1], "goal": [2, 1, 2],
    "expect": {"status": "ok", "roadmap.components": 1, "metrics.visibility": {"at_least": 0.5},
               "roadmap.spheres": {"at_most": 900}, "flag": true}})";
  const Scenario s = parseScenario(text);
  EXPECT_EQ(s.description, "what it shows");
  ASSERT_EQ(s.expect.size(), 5u);
  const Scenario again = parseScenario(toJson(s));
  EXPECT_EQ(again.description, s.description);
  ASSERT_EQ(again.expect.size(), 5u);
  EXPECT_EQ(toJson(again), toJson(s));
  for (const char* bad : {R"("expect": {"status": {"about": 1}})", R"("expect": [1])",
                          R"("expect": {"a b": 1})", R"("description": 7)"}) {
    const std::string t = std::string(R"({"scene": {"generator": "maze"}, "camera_radius": 0.3,
      "focus": [1, 1, 1], "start": [1, 1, 1], "goal": [2, 1, 2], )") +
                          bad + "}";
    EXPECT_THROW(parseScenario(t), InputError) << bad;
  }
}

}  // namespace
}  // namespace vtp
