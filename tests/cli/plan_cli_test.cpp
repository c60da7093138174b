// `vtp plan` as a user runs it (issue 4, section 5): the JSON schema, the path's ends and
// clearance, the three heuristics agreeing on the cost, the trajectory CSV, a flight with a
// moving obstacle (--time), and exit codes 2 (bad input) and 3 (no path) with a message
// that names the problem.

#include <gtest/gtest.h>

#include <fstream>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_vtp.h"

namespace vtp::test {
namespace {

// The small maze scenario of the screenshot tests, with `edit` applied (a fast roadmap).
std::string scenario(const std::string& dir, const std::string& name,
                     const std::function<void(nlohmann::json&)>& edit = {}) {
  nlohmann::json j = nlohmann::json::parse(readText(VTP_SCENARIOS_DIR "/maze-small.json"));
  if (edit) edit(j);
  const std::string path = dir + "/" + name + ".json";
  writeText(path, j.dump(2));
  return path;
}

std::vector<std::string> keysOf(const nlohmann::json& j) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items())
    keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

double distance3(const nlohmann::json& a, const std::vector<double>& b) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    s += (a[i].get<double>() - b[static_cast<std::size_t>(i)]) *
         (a[i].get<double>() - b[static_cast<std::size_t>(i)]);
  return std::sqrt(s);
}

TEST(PlanCli, JsonHasTheDocumentedSchemaAndAPathBetweenTheEnds) {
  const std::string dir = freshTempDir("plan_cli_schema");
  const std::string file = scenario(dir, "maze");
  const ProcessResult r = runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keysOf(j),
            (std::vector<std::string>{"camera", "certificate", "coarse", "coarse_metrics", "cost",
                                      "length_unit", "metrics", "path", "reason", "reason_code",
                                      "roadmap", "status"}));
  EXPECT_EQ(keysOf(j["roadmap"]),
            (std::vector<std::string>{"camera_radius", "components", "coverage", "edges", "portals",
                                      "spheres"}));
  EXPECT_GT(j["roadmap"]["spheres"].get<int>(), 0);
  EXPECT_EQ(keysOf(j["certificate"]),
            (std::vector<std::string>{"camera_radius", "clearance_cap", "clearance_obstacles",
                                      "clearance_static", "roadmap_camera_radius"}));
  EXPECT_EQ(j["status"], "ok");
  // The certificate's static clearance is exact up to its cap (2 rc) and says so.
  const double cap = j["certificate"]["clearance_cap"];
  EXPECT_DOUBLE_EQ(cap, 2.0 * j["certificate"]["camera_radius"].get<double>());
  EXPECT_LE(j["certificate"]["clearance_static"].get<double>(), cap);
  EXPECT_GE(j["certificate"]["clearance_static"].get<double>(),
            j["certificate"]["camera_radius"].get<double>());
  const std::vector<std::string> metricKeys{
      "clearance_obstacles", "clearance_static", "edges_blocked",
      "edges_tested",        "expanded",         "length",
      "smoothness",          "time_ms",          "visibility"};
  EXPECT_EQ(keysOf(j["metrics"]), metricKeys);
  EXPECT_EQ(keysOf(j["coarse_metrics"]), metricKeys);
  EXPECT_EQ(keysOf(j["metrics"]["time_ms"]),
            (std::vector<std::string>{"search", "smoothing", "total"}));
  // Both polylines run from the scenario's start to its goal.
  for (const char* key : {"coarse", "path"}) {
    const nlohmann::json& p = j[key];
    ASSERT_GE(p.size(), 2u) << key;
    EXPECT_LT(distance3(p.front(), {1.65, 1.2, 1.65}), 1e-9) << key;
    EXPECT_LT(distance3(p.back(), {10.65, 1.2, 10.65}), 1e-9) << key;
  }
  // The smoothed path is no longer than the coarse one; both keep the camera radius (0.3).
  EXPECT_LE(j["metrics"]["length"].get<double>(),
            j["coarse_metrics"]["length"].get<double>() + 1e-9);
  EXPECT_GE(j["metrics"]["clearance_static"].get<double>(), 0.3);
  EXPECT_GE(j["coarse_metrics"]["clearance_static"].get<double>(), 0.3);
  EXPECT_GE(j["certificate"]["clearance_static"].get<double>(), 0.3);
  EXPECT_GE(j["metrics"]["visibility"].get<double>(), 0.0);
  EXPECT_LE(j["metrics"]["visibility"].get<double>(), 1.0);
  EXPECT_GT(j["cost"].get<double>(), j["coarse_metrics"]["length"].get<double>() - 1e-9);
}

TEST(PlanCli, EveryHeuristicFindsTheSameCost) {
  const std::string dir = freshTempDir("plan_cli_heuristic");
  const std::string file = scenario(dir, "maze");
  double cost[3] = {0, 0, 0};
  long expanded[3] = {0, 0, 0};
  const char* names[3] = {"visibility", "euclidean", "dijkstra"};
  for (int k = 0; k < 3; ++k) {
    const ProcessResult r =
        runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--heuristic", names[k]});
    ASSERT_EQ(r.exitCode, 0) << names[k] << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    cost[k] = j["cost"].get<double>();
    expanded[k] = j["metrics"]["expanded"].get<long>();
  }
  EXPECT_NEAR(cost[0], cost[2], 1e-9 * cost[2]);
  EXPECT_NEAR(cost[1], cost[2], 1e-9 * cost[2]);
  EXPECT_LE(expanded[0], expanded[1]);
  EXPECT_LE(expanded[1], expanded[2]);
}

// A flight's certificate covers everything the flight reports, the first plan's coarse path
// included: on the maze's flight of 10 s that path passes 0.645 m from an obstacle (at time
// 0) and the certificate said 0.785, the flight's frames alone.
TEST(PlanCli, AFlightsCertificateCoversItsCoarsePath) {
  const std::string dir = freshTempDir("plan_cli_flight_certificate");
  const std::string file = dir + "/maze.json";
  writeText(file, readText(VTP_SCENARIOS_DIR "/maze.json"));
  const ProcessResult r =
      runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--time", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& c = j["certificate"];
  for (const char* part : {"coarse_metrics", "metrics"}) {
    EXPECT_LE(c["clearance_obstacles"].get<double>(),
              j[part]["clearance_obstacles"].get<double>() + 1e-9)
        << part << ": " << r.out;
    EXPECT_LE(
        c["clearance_static"].get<double>(),
        std::min(j[part]["clearance_static"].get<double>(), c["clearance_cap"].get<double>()) +
            1e-9)
        << part << ": " << r.out;
  }
}

// A flight's camera keeps the camera radius from the obstacles where they are at each frame's
// time: the spring cut a corner past a still ball the path went round (0.29998 m from it at
// rc 0.3: "obstacle_hit ... an obstacle moved into the camera between replans", though it
// never moved; the flight's guard knew only the geometry). Found by the review of stop 31.
TEST(PlanCli, AFlightsCameraKeepsClearOfAStillObstacle) {
  const std::string dir = freshTempDir("plan_cli_flight_still");
  nlohmann::json j = nlohmann::json::parse(readText(VTP_SCENARIOS_DIR "/maze.json"));
  j.erase("expect");
  j["obstacles"].push_back({{"center", {1.8881869829798292, 1.3586758995499677, 3.692502624113776}},
                            {"radius", 0.25},
                            {"velocity", {0, 0, 0}}});
  const std::string file = dir + "/still.json";
  writeText(file, j.dump(2));
  const ProcessResult r = runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--time",
                                  "10", "--strategy", "segment"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["status"], "ok") << out["reason"];
  ASSERT_TRUE(out["certificate"].is_object()) << r.out;
  EXPECT_GE(out["certificate"]["clearance_obstacles"].get<double>(), 0.3) << out["certificate"];
}

// A flight's camera that fell behind the carrot's place at a replan, around a corner, went
// on along the way the carrot came (it reached no point of the new leg in a straight move and
// stayed there: maze-small, --time 2, frozen 2.4 m short from 1.37 s on, exit 0).
TEST(PlanCli, AFlightsCameraLeftBehindAtAReplanArrives) {
  const std::string dir = freshTempDir("plan_cli_flight_behind");
  const std::string file = scenario(dir, "still");
  for (const std::vector<std::string>& times : {std::vector<std::string>{"--time", "2"},
                                                {"--time", "1.6"},
                                                {"--time", "5", "--duration", "2"},
                                                {"--time", "5", "--duration", "0.5"}}) {
    std::vector<std::string> a = {"plan", file, "--json", "--cache", dir + "/maze.vtpmap"};
    a.insert(a.end(), times.begin(), times.end());
    const ProcessResult r = runVtp(a);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["flight"]["reached_goal"].get<bool>())
        << times[1] << (times.size() > 2 ? " --duration " + times[3] : std::string())
        << ": the camera ends " << j["flight"]["end_to_goal"] << " from the goal";
  }
}

// A ball that holds the focus casts no shadow (SPEC 3): the visibility then rises as the
// ball moves onto the focus, which vtp plan says (the hostile campaign took it for a bug).
TEST(PlanCli, AnObstacleHoldingTheFocusIsNamed) {
  const std::string dir = freshTempDir("plan_cli_focus_ball");
  const std::vector<double> focus =
      nlohmann::json::parse(readText(VTP_SCENARIOS_DIR "/maze-small.json"))["focus"];
  const std::string on = scenario(dir, "on", [&](nlohmann::json& j) {
    j["obstacles"] = nlohmann::json::array({{{"center", focus}, {"radius", 0.5}}});
  });
  const ProcessResult r = runVtp({"plan", on, "--cache", dir + "/maze.vtpmap"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("the focus lies inside obstacle 0"), std::string::npos) << r.err;
  const std::string beside = scenario(dir, "beside", [&](nlohmann::json& j) {
    j["obstacles"] = nlohmann::json::array(
        {{{"center", {focus[0], focus[1], focus[2] + 0.6}}, {"radius", 0.5}}});
  });
  const ProcessResult b = runVtp({"plan", beside, "--cache", dir + "/maze.vtpmap"});
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(b.err.find("inside obstacle"), std::string::npos) << b.err;
}

TEST(PlanCli, TrajectoryCsvAndAFlightWithAMovingObstacle) {
  const std::string dir = freshTempDir("plan_cli_flight");
  const std::string file = scenario(dir, "moving", [](nlohmann::json& j) {
    j["obstacles"] = nlohmann::json::array(
        {{{"center", {4.65, 1.2, 4.65}}, {"radius", 0.25}, {"velocity", {0.3, 0.0, 0.0}}}});
  });
  const std::string csv = dir + "/flight.csv";
  const ProcessResult r = runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--time",
                                  "3", "--trajectory", csv});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("flight")) << r.out;
  EXPECT_GE(j["flight"]["replans"].get<int>(), 10);  // 5 Hz for 3 s
  // The replans from the camera (held back by an obstacle) are some of the replans.
  ASSERT_TRUE(j["flight"].contains("replans_from_camera")) << j["flight"];
  EXPECT_GE(j["flight"]["replans_from_camera"].get<int>(), 0);
  EXPECT_LE(j["flight"]["replans_from_camera"].get<int>(), j["flight"]["replans"].get<int>());
  EXPECT_GT(j["flight"]["frames"].get<int>(), 10);
  EXPECT_FALSE(j["metrics"]["clearance_obstacles"].is_null());
  // The CSV: a header and one row per frame, seven numbers each, time increasing.
  std::istringstream in(readText(csv));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("t,x,y,z", 0), 0u) << line;
  int rows = 0;
  double last = -1.0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 6) << line;
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, last);
    last = t;
  }
  EXPECT_EQ(rows, j["flight"]["frames"].get<int>());
  // Where the camera ends, checked here against the last frame and the goal; a transition
  // too short for the camera to follow the path says so (it was "ok" in silence).

  const std::vector<double> goal = nlohmann::json::parse(readText(file))["goal"];
  EXPECT_NEAR(j["flight"]["end_to_goal"].get<double>(), distance3(j["path"].back(), goal), 1e-9);
  EXPECT_EQ(j["flight"]["reached_goal"].get<bool>(),
            j["flight"]["end_to_goal"].get<double>() <= 0.3);
  const ProcessResult rushed =
      runVtp({"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--time", "1"});
  ASSERT_EQ(rushed.exitCode, 0) << rushed.err;
  const nlohmann::json k = nlohmann::json::parse(rushed.out);
  EXPECT_FALSE(k["flight"]["reached_goal"].get<bool>()) << k["flight"];
  EXPECT_GT(k["flight"]["end_to_goal"].get<double>(), 0.3) << k["flight"];
  const ProcessResult text = runVtp({"plan", file, "--cache", dir + "/maze.vtpmap", "--time", "1"});
  EXPECT_NE(text.out.find("m from the goal, not at it, 0 s after its transition"),
            std::string::npos)
      << text.out;
  // The same without a flight: the camera along the static path, its frames' end against
  // the goal (a --duration of 0.1 s ended 5 m short with "ok" and nothing said).
  const ProcessResult still = runVtp(
      {"plan", file, "--json", "--cache", dir + "/maze.vtpmap", "--trajectory", dir + "/s.csv"});
  ASSERT_EQ(still.exitCode, 0) << still.err;
  // Its frames have times but passed the obstacle where it is at time 0: said (a new user's
  // exported trajectory came within 0.1 m of a moving obstacle, "ok" and nothing said);
  // with --time, and without --trajectory, nothing to say.
  EXPECT_NE(still.err.find("s.csv's frames avoid the obstacles where they are at time 0, not as "
                           "they move; give --time T"),
            std::string::npos)
      << still.err;
  EXPECT_EQ(r.err.find("not as they move"), std::string::npos) << r.err;
  EXPECT_EQ(rushed.err.find("not as they move"), std::string::npos) << rushed.err;
  const nlohmann::json c = nlohmann::json::parse(still.out)["camera"];
  ASSERT_TRUE(c.is_object()) << still.out;
  EXPECT_TRUE(c["reached_goal"].get<bool>()) << c;
  const ProcessResult shortDuration =
      runVtp({"plan", file, "--cache", dir + "/maze.vtpmap", "--duration", "0.1", "--json"});
  ASSERT_EQ(shortDuration.exitCode, 0) << shortDuration.err;
  // A transition of 0.1 s: the target is at the goal after three frames, the spring cuts the
  // corners and the clearance guard takes the camera on along the path, so it arrives in the
  // settle time. It ended 5 m short: the guard kept a camera it could not bring back into the
  // target's window where it was, behind a corner, for every later frame (the parking garage
  // of the 31st stop's trial: 32 m short after a 5 s transition).
  const nlohmann::json d = nlohmann::json::parse(shortDuration.out)["camera"];
  EXPECT_TRUE(d["reached_goal"].get<bool>()) << d;
  EXPECT_LE(d["end_to_goal"].get<double>(), 0.3) << d;
  const ProcessResult shortText =
      runVtp({"plan", file, "--cache", dir + "/maze.vtpmap", "--duration", "0.1"});
  EXPECT_EQ(shortText.out.find("from the goal, not at it"), std::string::npos) << shortText.out;
}

// Where a roadmap will be written is checked before it is built: a scenario's roadmap.file
// or a --cache in a folder that does not exist was refused after the build (the sixth
// hostile campaign; a /dev/shm file the same way, which the tests do not touch).
TEST(PlanCli, AnUnwritableRoadmapIsRefusedBeforeTheBuild) {
  const std::string dir = freshTempDir("plan_cli_unwritable");
  const std::string file = scenario(dir, "nowhere", [&](nlohmann::json& j) {
    j["roadmap"] = {{"file", dir + "/no/such/folder/m.vtpmap"}};
  });
  ProcessResult r = runVtp({"plan", file});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("roadmap.file"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("building"), std::string::npos) << "built first: " << r.err;
  r = runVtp({"plan", scenario(dir, "cached"), "--cache", dir + "/missing/c.vtpmap"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--cache"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("building"), std::string::npos) << "built first: " << r.err;
}

TEST(PlanCli, BadInputExitsTwoAndNoPathExitsThree) {
  const std::string dir = freshTempDir("plan_cli_bad");
  ProcessResult r = runVtp({"plan", dir + "/missing.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;

  writeText(dir + "/broken.json", "{\"scene\": {\"generator\": \"maze\"");
  r = runVtp({"plan", dir + "/broken.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;

  const std::string file = scenario(dir, "maze");
  r = runVtp({"plan", file, "--alpha", "-1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--alpha"), std::string::npos) << r.err;
  r = runVtp({"plan", file, "--heuristic", "bogus"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--heuristic"), std::string::npos) << r.err;
  r = runVtp({"plan", file, "--strategy", "nonsense"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--strategy"), std::string::npos) << r.err;

  // The start inside a wall of the maze: no path, and the reason names the start.
  const std::string walled = scenario(dir, "walled", [](nlohmann::json& j) {
    j["start"] = {0.05, 1.2, 0.05};
  });
  r = runVtp({"plan", walled, "--json", "--cache", dir + "/maze.vtpmap"});
  EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_path");
  EXPECT_NE(j["reason"].get<std::string>().find("start"), std::string::npos) << j["reason"];
  EXPECT_EQ(j["reason_code"], "start_inside_geometry") << j["reason"];

  // --trajectory says this run's result: no path, no frames (an earlier run's were kept).
  const std::string csv = dir + "/trajectory.csv";
  const ProcessResult wrote =
      runVtp({"plan", file, "--cache", dir + "/maze.vtpmap", "--trajectory", csv});
  ASSERT_EQ(wrote.exitCode, 0) << wrote.err;
  EXPECT_EQ(wrote.err.find("not as they move"), std::string::npos) << wrote.err;  // none moves
  ASSERT_GT(readText(csv).size(), 100u);
  EXPECT_EQ(runVtp({"plan", walled, "--cache", dir + "/maze.vtpmap", "--trajectory", csv}).exitCode,
            3);
  EXPECT_EQ(readText(csv), "t,x,y,z,look_x,look_y,look_z\n");
}

// --check does not pass over a failed plan: a flight whose camera meets an obstacle
// (exit 5) exited 0 under --check when the scenario's claims were about other fields (the
// fifth hostile campaign). Exit 5 stands unless a claim expects status "obstacle_hit".
TEST(PlanCli, CheckKeepsTheExitCodeOfAFailedPlan) {
  const std::string dir = freshTempDir("plan_cli_check_fail");
  const auto edit = [](const char* status) {
    return [status](nlohmann::json& j) {
      // A ball at 4 m/s onto where the camera is a sixth of a second later: faster than
      // the replans (5 Hz) can dodge. (The flight this test had hit a still ball the camera's
      // guard did not know of; the guard keeps clear of it now.)
      j["obstacles"] = nlohmann::json::parse(R"([
        {"center": [0.9917021044112092, 1.1990645498522243, 1.6639024378149694],
         "radius": 0.3, "velocity": [4, 0, 0]}])");
      j["expect"] = {{"roadmap.spheres", {{"at_most", 400}}}};
      if (status != nullptr) j["expect"]["status"] = status;
    };
  };
  const std::string cache = dir + "/maze-small.vtpmap";
  ProcessResult r = runVtp(
      {"plan", scenario(dir, "other", edit(nullptr)), "--time", "3", "--json", "--cache", cache});
  ASSERT_EQ(r.exitCode, 5) << "the flight this test needs: " << r.out.substr(0, 300) << r.err;
  r = runVtp(
      {"plan", scenario(dir, "other", edit(nullptr)), "--time", "3", "--check", "--cache", cache});
  EXPECT_EQ(r.exitCode, 5) << r.err;
  EXPECT_NE(r.err.find("which no claim"), std::string::npos) << r.err;
  r = runVtp({"plan", scenario(dir, "expected", edit("obstacle_hit")), "--time", "3", "--check",
              "--cache", cache});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

// The sphere strategy closes whole spheres, mostly before any edge is tested: its "obstacles
// block every path" beside "0 edges blocked" read as a contradiction (a review), so the
// reason counts the closed spheres. maze-plan's two obstacles close its one passage.
TEST(PlanCli, TheSphereStrategysNoPathCountsTheSpheresItCloses) {
  const std::string dir = freshTempDir("plan_cli_sphere");
  const ProcessResult r =
      runVtp({"plan", VTP_SCENARIOS_DIR "/maze-plan.json", "--strategy", "sphere", "--alpha", "0",
              "--json", "--cache", dir + "/maze-plan.vtpmap"});
  ASSERT_EQ(r.exitCode, 3) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reason_code"], "obstacles_block_every_path") << j["reason"];
  const std::string reason = j["reason"].get<std::string>();
  const std::size_t at = reason.find(" meets, ");
  ASSERT_NE(at, std::string::npos) << reason;
  EXPECT_GT(std::stoi(reason.substr(at + 8)), 0) << reason;
  EXPECT_NE(reason.find("spheres here"), std::string::npos) << reason;
}

// A roadmap file the scenario names is the user's: `vtp plan` loads it when it fits, refuses
// it (exit 2, naming both radii or the scene, and the command that builds a fitting one)
// when it does not, and never rewrites it: its bytes are the same after every run.
TEST(PlanCli, NamedRoadmapFileIsNeverRewritten) {
  const std::string dir = freshTempDir("plan_cli_named_map");
  const std::string built = scenario(dir, "build");
  const std::string map = dir + "/map.vtpmap";
  ASSERT_EQ(runVtp({"build", built, "--out", map}).exitCode, 0);
  const std::string bytes = readText(map);
  auto named = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    return scenario(dir, name, [&](nlohmann::json& j) {
      j["roadmap"] = {{"file", "map.vtpmap"}};
      if (edit) edit(j);
    });
  };
  // Fits: the same radius, and a smaller one (a roadmap serves rc <= rc_b).
  for (double rc : {0.3, 0.1}) {
    const ProcessResult r =
        runVtp({"plan", named("fits", [rc](nlohmann::json& j) { j["camera_radius"] = rc; })});
    EXPECT_EQ(r.exitCode, 0) << "rc " << rc << ": " << r.err;
    EXPECT_EQ(readText(map), bytes) << "rc " << rc;
  }
  // A larger camera than the roadmap's.
  {
    const ProcessResult r =
        runVtp({"plan", named("larger", [](nlohmann::json& j) { j["camera_radius"] = 0.5; })});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("camera radius 0.3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("0.5"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("vtp build"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("left as it is"), std::string::npos) << r.err;
    EXPECT_EQ(readText(map), bytes);
  }
  // Another scene naming the same file.
  {
    const ProcessResult r = runVtp({"plan", named("other", [](nlohmann::json& j) {
                                      j["scene"] = {{"generator", "rooms"}, {"seed", 1}};
                                      j.erase("domain");
                                    })});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("another scene"), std::string::npos) << r.err;
    EXPECT_EQ(readText(map), bytes);
  }
  // Another domain.
  {
    const ProcessResult r = runVtp({"plan", named("domain", [](nlohmann::json& j) {
                                      j["domain"]["hi"] = {12.0, 2.5, 12.0};
                                    })});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("another domain"), std::string::npos) << r.err;
    EXPECT_EQ(readText(map), bytes);
  }
}

// The refusal of a named roadmap file that does not fit gives two commands, and each, run as
// it is printed, makes the scenario plan: one rebuilds the named file for the scenario, one
// keeps it and plans on a cache beside it. (The advice had been `vtp build ... --out
// FILE.new`, a file the scenario does not name: the next plan failed again, the newcomer's
// walk-through.) Both misfits: a camera larger than the roadmap's, and another scene's file.
TEST(PlanCli, TheCommandsARefusalGivesMakeTheScenarioPlan) {
  const std::string dir = freshTempDir("plan_cli_refusal_commands");
  const std::string map = dir + "/map.vtpmap";
  auto named = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    return scenario(dir, name, [&](nlohmann::json& j) {
      j["roadmap"] = {{"file", "map.vtpmap"}};
      edit(j);
    });
  };
  const std::string built = scenario(dir, "built", [](nlohmann::json&) {});
  const std::string larger = named("larger", [](nlohmann::json& j) { j["camera_radius"] = 0.35; });
  const std::string other = named("other", [](nlohmann::json& j) {
    j["scene"] = {{"generator", "rooms"}, {"seed", 1}};
    j.erase("domain");
  });
  // "vtp ARGS" up to the first of `ends` after `lead`, split into its words.
  auto command = [](const std::string& err, const std::string& lead, const std::string& ends) {
    std::vector<std::string> words;
    const std::size_t at = err.find(lead);
    if (at == std::string::npos) return words;
    const std::size_t from = at + lead.size();
    const std::string text = err.substr(from, err.find_first_of(ends, from) - from);
    std::istringstream in(text);
    for (std::string w; in >> w;)
      words.push_back(w);
    if (!words.empty() && words.front() == "vtp") words.erase(words.begin());
    return words;
  };
  // A camera a hair larger than the roadmap's (0.3 + 1 ulp): the rebuild uses the scenario's
  // own radius (a command line with it rounded to 0.3 rebuilt a file that still did not fit).
  const std::string hair =
      named("hair", [](nlohmann::json& j) { j["camera_radius"] = 0.30000000000000004; });
  for (const std::string& scen : {larger, other, hair}) {
    ASSERT_EQ(runVtp({"build", built, "--out", map}).exitCode, 0);
    const std::string bytes = readText(map);
    const ProcessResult refused = runVtp({"plan", scen});
    ASSERT_EQ(refused.exitCode, 2) << refused.err;
    const std::vector<std::string> keep = command(refused.err, "to keep it: ", ")\n");
    const std::vector<std::string> rebuild = command(refused.err, "(replacing it): ", ";");
    ASSERT_GE(keep.size(), 3u) << refused.err;
    ASSERT_GE(rebuild.size(), 3u) << refused.err;
    EXPECT_EQ(keep.front(), "plan") << refused.err;
    EXPECT_EQ(rebuild.front(), "build") << refused.err;
    // Kept: planned on the cache, the named file as it was.
    const ProcessResult kept = runVtp(keep);
    EXPECT_EQ(kept.exitCode, 0) << scen << ": " << kept.err;
    EXPECT_EQ(readText(map), bytes) << scen;
    // Rebuilt: the named file replaced, and the scenario plans on it as it is.
    const ProcessResult rebuilt = runVtp(rebuild);
    ASSERT_EQ(rebuilt.exitCode, 0) << scen << ": " << rebuilt.err;
    const ProcessResult planned = runVtp({"plan", scen});
    EXPECT_EQ(planned.exitCode, 0) << scen << ": " << planned.err;
    EXPECT_NE(readText(map), bytes) << scen;
  }
  // A named file that is not a roadmap: only the command that keeps it (vtp build will not
  // overwrite it), and that one plans.
  writeText(map, "hello\n");
  const ProcessResult refused = runVtp({"plan", larger});
  ASSERT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_EQ(refused.err.find("(replacing it)"), std::string::npos) << refused.err;
  const std::vector<std::string> keep = command(refused.err, "to keep it: ", ")\n");
  ASSERT_GE(keep.size(), 3u) << refused.err;
  EXPECT_EQ(runVtp(keep).exitCode, 0) << refused.err;
  EXPECT_EQ(readText(map), "hello\n");
}

// One rule for a roadmap build (vtp/io/build_recipe.h): `vtp plan` builds the roadmap
// `vtp build SCENARIO` builds, whatever the scenario leaves out (no roadmap block: both
// take r_min and r_max from the scene's size; before, plan took 0.05 and 0.95 and built
// 3,963 spheres in 36 components where build made 626 in 1), and refuses what build
// refuses (before, plan built and used the default scenario's roadmap, 0.862 of its 0.9
// coverage target, that build refused).
TEST(PlanCli, BuildsTheRoadmapVtpBuildBuildsAndRefusesWhatItRefuses) {
  const std::string dir = freshTempDir("plan_cli_one_rule");
  struct Case {
    const char* name;
    std::function<void(nlohmann::json&)> edit;
  };
  const Case cases[] = {
      {"no_build_block", [](nlohmann::json& j) { j.erase("roadmap"); }},
      {"seed_only",
       [](nlohmann::json& j) {
         j["roadmap"] = {{"build", {{"seed", 2}}}};
       }},
      {"as_shipped", {}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string file = scenario(dir, c.name, c.edit);
    const ProcessResult built =
        runVtp({"build", file, "--out", dir + "/" + c.name + ".vtpmap", "--json"});
    ASSERT_EQ(built.exitCode, 0) << built.err;
    const nlohmann::json b = nlohmann::json::parse(built.out);
    const ProcessResult planned =
        runVtp({"plan", file, "--json", "--cache", dir + "/" + c.name + ".cache.vtpmap"});
    ASSERT_EQ(planned.exitCode, 0) << planned.err;
    const nlohmann::json p = nlohmann::json::parse(planned.out);
    EXPECT_EQ(p["roadmap"]["spheres"], b["spheres"]);
    EXPECT_EQ(p["roadmap"]["portals"], b["portals"]);
    EXPECT_EQ(p["roadmap"]["components"], b["components"]);
    EXPECT_EQ(p["roadmap"]["coverage"], b["coverage"]);
    EXPECT_NE(planned.err.find("building with r_min"), std::string::npos) << planned.err;
  }
  // A coverage target the scene cannot reach with the scenario's r_min: refused by both,
  // with the parameter to change.
  const std::string shortOf =
      scenario(dir, "short", [](nlohmann::json& j) { j["roadmap"]["build"]["coverage"] = 0.995; });
  const ProcessResult built = runVtp({"build", shortOf, "--out", dir + "/short.vtpmap"});
  const ProcessResult planned = runVtp({"plan", shortOf, "--cache", dir + "/short.cache.vtpmap"});
  for (const ProcessResult* r : {&built, &planned}) {
    EXPECT_EQ(r->exitCode, 2) << r->err;
    EXPECT_NE(r->err.find("below the target 0.995"), std::string::npos) << r->err;
    EXPECT_NE(r->err.find("--coverage"), std::string::npos) << r->err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/short.cache.vtpmap"));
}

// Every shipped scenario builds with `vtp build` as it is (the default one did not: its
// coverage target was out of reach).
TEST(PlanCli, EveryShippedScenarioBuildsWithVtpBuild) {
  const std::string dir = freshTempDir("plan_cli_shipped_build");
  for (const auto& entry : std::filesystem::directory_iterator(VTP_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().filename().string());
    const ProcessResult r =
        runVtp({"build", entry.path().string(), "--out",
                dir + "/" + entry.path().stem().string() + ".vtpmap", "--visibility-rays", "0"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
  }
}

// A --cache file is the tool's: rebuilt for a larger camera, with a message saying why.
TEST(PlanCli, CacheIsRebuiltForALargerCameraAndSaysWhy) {
  const std::string dir = freshTempDir("plan_cli_cache_radius");
  const std::string cache = dir + "/cache.vtpmap";
  const ProcessResult text = runVtp({"plan", scenario(dir, "a"), "--cache", cache});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  // A missing cache is built, and the user is told so (the newcomer saw no message).
  EXPECT_NE(text.err.find("building the cache " + cache + ": it does not exist yet"),
            std::string::npos)
      << text.err;
  // The text form without obstacles says so, not "null m (obstacles)".
  EXPECT_NE(text.out.find("no obstacles"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("null"), std::string::npos) << text.out;
  const ProcessResult r =
      runVtp({"plan", scenario(dir, "b", [](nlohmann::json& j) { j["camera_radius"] = 0.35; }),
              "--cache", cache, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("rebuilding the cache"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("camera radius 0.3"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["certificate"]["roadmap_camera_radius"], 0.35);
  EXPECT_GE(j["metrics"]["clearance_static"].get<double>(), 0.35);
}

// A cache built with other build parameters than the scenario asks for is rebuilt, saying
// which (it was used as it was: coverage 0.756 for a scenario asking 0.9, the fifth
// hostile campaign); the same parameters load it again.
TEST(PlanCli, CacheIsRebuiltForOtherBuildParameters) {
  const std::string dir = freshTempDir("plan_cli_cache_params");
  const std::string cache = dir + "/cache.vtpmap";
  ASSERT_EQ(runVtp({"plan", scenario(dir, "a"), "--cache", cache}).exitCode, 0);
  const std::string more = scenario(dir, "b", [](nlohmann::json& j) {
    j["roadmap"]["build"]["seed"] = 2;
    j["roadmap"]["build"]["visibility_rays"] = 8;
  });
  ProcessResult r = runVtp({"plan", more, "--cache", cache, "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("rebuilding the cache"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seed 1 where the scenario asks for 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("visibility_rays 16 where the scenario asks for 8"), std::string::npos)
      << r.err;
  r = runVtp({"plan", more, "--cache", cache});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("rebuilding"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// --check: a scenario's claims ("expect") against the output; a claim that fails is named
// with what was claimed and what came out (exit 1); no claims is exit 2.
TEST(PlanCli, CheckNamesEveryClaimThatDoesNotHold) {
  const std::string dir = freshTempDir("plan_cli_check");
  auto withClaims = [&](const nlohmann::json& expect) {
    return scenario(dir, "maze", [&](nlohmann::json& j) { j["expect"] = expect; });
  };
  const std::string cache = dir + "/maze.vtpmap";
  ProcessResult r =
      runVtp({"plan", withClaims({{"status", "ok"}, {"metrics.expanded", {{"at_least", 1}}}}),
              "--check", "--cache", cache});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("every claim"), std::string::npos) << r.err;
  r = runVtp({"plan",
              withClaims({{"status", "no_path"},
                          {"metrics.visibility", {{"at_least", 1.5}}},
                          {"roadmap.spheres", {{"at_most", 3}}},
                          {"metrics.nonsense", 1}}),
              "--check", "--cache", cache});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("claim status: \"no_path\", got \"ok\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("claim metrics.visibility: at least 1.5, got"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("claim roadmap.spheres: at most 3, got"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("claim metrics.nonsense: 1, not in the output"), std::string::npos) << r.err;
  const std::string plain = scenario(dir, "maze", [](nlohmann::json& j) { j.erase("expect"); });
  EXPECT_EQ(runVtp({"plan", plain, "--check", "--cache", cache}).exitCode, 2);
  const ProcessResult bad = runVtp({"plan", withClaims({{"status", {{"about", 1}}}}), "--check"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("expect.status"), std::string::npos) << bad.err;
}

// A scene in other units is planned, smoothed and measured alike (issue 11, item 4): a real
// house nobody here modelled, in metres and scaled by 1000 and by 0.001 with every length of
// the scenario scaled alike, gives the same path scaled, the same visibility and the same
// camera frames, and so does a flight past a moving obstacle. (The smoothing and the metrics
// had fixed lengths in metres: the millimetre house was smoothed to 8 points against 12.)
TEST(PlanCli, AScaledSceneIsPlannedSmoothedAndMeasuredAlike) {
  const std::string house = std::string(VTP_SHARED_SCENES_DIR) + "/small_house_walls.dae";
  if (!std::ifstream(house).good()) GTEST_SKIP() << "no shared scenes at " << VTP_SHARED_SCENES_DIR;
  const std::string dir = freshTempDir("plan_cli_scaled");
  auto scaled = [](const std::vector<double>& p, double s) {
    return nlohmann::json::array({p[0] * s, p[1] * s, p[2] * s});
  };
  auto plan = [&](double s, bool flight) {
    nlohmann::json j = {{"scene", {{"file", house}, {"scale", s}}},
                        {"camera_radius", 0.15 * s},
                        {"focus", scaled({-6.0, 1.2, 1.0}, s)},
                        {"start", scaled({1.0, 1.5, -4.8}, s)},
                        {"goal", scaled({8.5, 1.5, 4.8}, s)},
                        {"alpha", 2.0},
                        {"strategy", "hull"},
                        {"obstacles",
                         {{{"center", scaled({0.5, 1.2, -2.0}, s)},
                           {"radius", 0.4 * s},
                           {"velocity", scaled({0.3, 0.0, 0.0}, s)}}}}};
    const std::string name = "house_x" + std::to_string(s);
    writeText(dir + "/" + name + ".json", j.dump(1));
    std::vector<std::string> args = {"plan", dir + "/" + name + ".json", "--json", "--cache",
                                     dir + "/" + name + ".vtpmap"};
    if (flight) args.insert(args.end(), {"--time", "3"});
    const ProcessResult r = runVtp(args);
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    return r.exitCode == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  };
  for (const bool flight : {false, true}) {
    const nlohmann::json one = plan(1.0, flight);
    ASSERT_TRUE(one.contains("path")) << one;
    for (const double s : {1000.0, 0.001}) {
      if (flight && s < 1.0) continue;  // one flight suffices
      const nlohmann::json j = plan(s, flight);
      ASSERT_TRUE(j.contains("path")) << "x" << s;
      const std::string what = std::string(flight ? "flight" : "plan") + " x" + std::to_string(s);
      ASSERT_EQ(j["path"].size(), one["path"].size()) << what;
      for (std::size_t k = 0; k < one["path"].size(); ++k)
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(j["path"][k][i].get<double>(), one["path"][k][i].get<double>() * s, 1e-7 * s)
              << what << ", point " << k;
      const nlohmann::json &m = j["metrics"], &m1 = one["metrics"];
      EXPECT_NEAR(m["length"].get<double>(), m1["length"].get<double>() * s, 1e-9 * s) << what;
      EXPECT_EQ(m["visibility"].get<double>(), m1["visibility"].get<double>()) << what;
      EXPECT_NEAR(m["clearance_static"].get<double>(), m1["clearance_static"].get<double>() * s,
                  1e-7 * s)
          << what;
      EXPECT_NEAR(m["clearance_obstacles"].get<double>(),
                  m1["clearance_obstacles"].get<double>() * s, 1e-7 * s)
          << what;
      EXPECT_NEAR(m["smoothness"].get<double>() * s, m1["smoothness"].get<double>(),
                  1e-6 * m1["smoothness"].get<double>())
          << what;
      EXPECT_EQ(m["expanded"], m1["expanded"]) << what;
      if (!flight) {
        EXPECT_EQ(j["camera"]["frames"], one["camera"]["frames"]) << what;
      }
    }
  }
}

// A focus outside the roadmap's domain (below the floor, a typo) is planned, with a note
// (it was planned at visibility 0 with nothing said); one inside gets no note.
TEST(PlanCli, AFocusOutsideTheDomainIsNoted) {
  const std::string dir = freshTempDir("plan_cli_focus_out");
  const std::string inside = scenario(dir, "inside");
  const std::string below = scenario(dir, "below", [](nlohmann::json& j) { j["focus"][1] = -1.0; });
  const ProcessResult a = runVtp({"plan", inside, "--cache", dir + "/m.vtpmap"});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_EQ(a.err.find("outside the roadmap's domain"), std::string::npos) << a.err;
  const ProcessResult b = runVtp({"plan", below, "--cache", dir + "/m.vtpmap"});
  EXPECT_EQ(b.exitCode, 0) << b.err;
  EXPECT_NE(b.err.find("note: the focus ("), std::string::npos) << b.err;
  EXPECT_NE(b.err.find(", -1, "), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("is outside the roadmap's domain"), std::string::npos) << b.err;
}

// Lengths are printed in the scene's unit: "m" in metres, "units" in any other (the
// millimetre house printed "length 12791.5 m" and "smoothness 0.00015 rad/m"); the JSON
// says the unit. A camera radius above the millimetre roadmap's is refused in units too.
TEST(PlanCli, LengthsAreNamedInTheScenesUnit) {
  const std::string house = std::string(VTP_SHARED_SCENES_DIR) + "/small_house_walls.dae";
  if (!std::ifstream(house).good()) GTEST_SKIP() << "no shared scenes at " << VTP_SHARED_SCENES_DIR;
  const std::string dir = freshTempDir("plan_cli_units");
  for (const double s : {1.0, 1000.0}) {
    const auto at = [s](double x, double y, double z) {
      return nlohmann::json::array({x * s, y * s, z * s});
    };
    nlohmann::json j = {{"scene", {{"file", house}, {"scale", s}}},
                        {"camera_radius", 0.1 * s},
                        {"focus", at(-6.0, 1.2, 1.0)},
                        {"start", at(1.0, 1.5, -4.8)},
                        {"goal", at(8.5, 1.5, 4.8)},
                        {"obstacles", {{{"center", at(0.5, 1.2, -2.0)}, {"radius", 0.4 * s}}}}};
    const std::string scenario = dir + "/house" + std::to_string(int(s)) + ".json";
    const std::string map = dir + "/house" + std::to_string(int(s)) + ".vtpmap";
    writeText(scenario, j.dump(1));
    const ProcessResult text = runVtp({"plan", scenario, "--cache", map});
    ASSERT_EQ(text.exitCode, 0) << text.err;
    const ProcessResult js = runVtp({"plan", scenario, "--cache", map, "--json"});
    ASSERT_EQ(js.exitCode, 0) << js.err;
    EXPECT_EQ(nlohmann::json::parse(js.out).value("length_unit", 0.0), s) << js.out;
    const std::string u = s == 1.0 ? " m" : " units";
    for (const std::string& want :
         {u + ", visibility", u + " from the geometry", u + " from the obstacles",
          std::string(s == 1.0 ? "(camera radius 0.1 m)" : "(camera radius 100 units)")})
      EXPECT_NE(text.out.find(want), std::string::npos)
          << "x" << s << ": no \"" << want << "\" in\n"
          << text.out;
    EXPECT_NE(text.out.find(s == 1.0 ? " rad/m\n" : " rad/unit\n"), std::string::npos) << text.out;
    // Lengths of thousands of units are printed whole, not in exponent form ("1.451e+04").
    EXPECT_EQ(text.out.find("e+0"), std::string::npos) << text.out;
    if (s != 1.0) {
      EXPECT_EQ(text.out.find(" m from"), std::string::npos) << text.out;
      // A camera radius above the roadmap's (100 units) is refused in units.
      j["camera_radius"] = 150.0;
      j["roadmap"] = {{"file", map}};
      writeText(scenario, j.dump(1));
      const ProcessResult refused = runVtp({"plan", scenario});
      EXPECT_EQ(refused.exitCode, 2) << refused.err;
      EXPECT_NE(refused.err.find("camera radius 100 units"), std::string::npos) << refused.err;
      EXPECT_NE(refused.err.find("camera radius is 150 units"), std::string::npos) << refused.err;
    }
  }
}

}  // namespace
}  // namespace vtp::test
