// `vtp build`, `vtp export` and `vtp bench-rays` as a user runs them: the JSON schemas,
// exit code 2 with a message that names the failed check.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <regex>
#include <tuple>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_vtp.h"

namespace vtp::test {
namespace {

const std::vector<std::string> kCoarse = {"--r-min",           "0.3", "--coverage", "0.5",
                                          "--visibility-rays", "8",   "--threads",  "2"};

std::vector<std::string> args(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(RoadmapCli, BuildJsonHasExactlyTheDocumentedKeys) {
  const std::string dir = freshTempDir("roadmap_cli_build");
  const ProcessResult r =
      runVtp(args({"build", "gen:rooms:2", "--out", dir + "/rooms.vtpmap", "--json"}, kCoarse));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items())
    keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"components", "coverage", "edges", "parameters",
                                            "portals", "rays", "rays_per_s", "spheres",
                                            "stopping_coverage", "table", "time_s"}));
  std::vector<std::string> table;
  for (const auto& [k, v] : j["table"].items())
    table.push_back(k);
  EXPECT_EQ(table,
            (std::vector<std::string>{"blocks", "blocks_settled", "bytes", "coded_blocks",
                                      "dense_blocks", "pairs_by_blocks", "pairs_stopped_early",
                                      "quadrants_settled", "quarters_settled"}));
  EXPECT_GT(j["table"]["bytes"].get<std::uint64_t>(), 0u);
  std::vector<std::string> parameters;
  for (const auto& [k, v] : j["parameters"].items())
    parameters.push_back(k);
  std::sort(parameters.begin(), parameters.end());
  EXPECT_EQ(parameters, (std::vector<std::string>{"camera_radius", "coverage_target",
                                                  "median_clearance", "r_max", "r_min", "unit"}));
  EXPECT_EQ(j["parameters"]["r_min"], 0.3);          // given
  EXPECT_EQ(j["parameters"]["camera_radius"], 0.1);  // from the scale of a metre scene
  EXPECT_EQ(j["parameters"]["unit"], 1.0);
  std::vector<std::string> times;
  for (const auto& [k, v] : j["time_s"].items())
    times.push_back(k);
  std::sort(times.begin(), times.end());
  EXPECT_EQ(times, (std::vector<std::string>{"portals", "sampling", "total", "visibility"}));
  EXPECT_GT(j["spheres"].get<int>(), 10);
  EXPECT_GT(j["rays"].get<long long>(), 0);

  // Export: the schema of issue 3, section 5, all pairs or N of them.
  ASSERT_EQ(runVtp({"export", dir + "/rooms.vtpmap", "--json", dir + "/all.json"}).exitCode, 0);
  const nlohmann::json e = nlohmann::json::parse(readText(dir + "/all.json"));
  const std::size_t n = e["spheres"].size();
  EXPECT_EQ(n, j["spheres"].get<std::size_t>());
  EXPECT_EQ(e["portals"].size(), j["portals"].get<std::size_t>());
  EXPECT_EQ(e["edges"].size(), j["edges"].get<std::size_t>());
  EXPECT_EQ(e["spheres"][0]["center"].size(), 3u);
  EXPECT_EQ(e["portals"][0]["spheres"].size(), 2u);
  EXPECT_EQ(e["edges"][0].size(), 3u);
  EXPECT_EQ(e["visibility"]["rays"], 8);
  EXPECT_EQ(e["visibility"]["pairs"].size(), n * (n - 1) / 2);
  ASSERT_EQ(runVtp({"export", dir + "/rooms.vtpmap", "--json", dir + "/some.json", "--pairs", "25",
                    "--seed", "3"})
                .exitCode,
            0);
  EXPECT_EQ(nlohmann::json::parse(readText(dir + "/some.json"))["visibility"]["pairs"].size(), 25u);
  // More pairs asked for than the roadmap has: all of them, and said.
  const ProcessResult more =
      runVtp({"export", dir + "/rooms.vtpmap", "--json", dir + "/more.json", "--pairs", "5000000"});
  ASSERT_EQ(more.exitCode, 0) << more.err;
  EXPECT_EQ(nlohmann::json::parse(readText(dir + "/more.json"))["visibility"]["pairs"].size(),
            n * (n - 1) / 2);
  EXPECT_NE(more.out.find("--pairs 5000000: the roadmap has " + std::to_string(n * (n - 1) / 2) +
                          " sphere pairs, all written"),
            std::string::npos)
      << more.out;
}

TEST(RoadmapCli, BadInputExitsTwoAndSaysWhy) {
  const std::string dir = freshTempDir("roadmap_cli_bad");
  ProcessResult r = runVtp(args({"build", dir + "/missing.obj", "--out", dir + "/x"}, kCoarse));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  r = runVtp(args({"build", "gen:nowhere", "--out", dir + "/x"}, kCoarse));
  EXPECT_EQ(r.exitCode, 2);
  // A path that cannot be looked up is not "no such file": the reason is named, and the
  // message quotes the path cut to a readable length (before: 4,205 bytes, "no such file").
  std::string deep;
  for (int i = 0; i < 2100; ++i)
    deep += "a/";
  for (const std::string& path : {deep + "x.obj", dir + "/" + std::string(300, 'b') + ".obj"}) {
    r = runVtp(args({"build", path, "--out", dir + "/x"}, kCoarse));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("File name too long"), std::string::npos) << r.err.substr(0, 400);
    EXPECT_EQ(r.err.find("no such file"), std::string::npos) << r.err.substr(0, 400);
    EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
  }

  ASSERT_EQ(runVtp(args({"build", "maze", "--out", dir + "/m.vtpmap"}, kCoarse)).exitCode, 0);
  std::string bytes = readText(dir + "/m.vtpmap");
  std::string bad = bytes;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 1);
  writeText(dir + "/corrupt.vtpmap", bad);
  writeText(dir + "/short.vtpmap", bytes.substr(0, bytes.size() / 2));
  r = runVtp({"export", dir + "/corrupt.vtpmap", "--json", dir + "/c.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("payload checksum mismatch"), std::string::npos) << r.err;
  r = runVtp({"export", dir + "/short.vtpmap", "--json", dir + "/s.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  // A roadmap of another scene.
  r = runVtp({"bench-rays", "rooms", "--map", dir + "/m.vtpmap", "--rays", "10000"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("another scene"), std::string::npos) << r.err;
}

TEST(RoadmapCli, BenchRaysReportsBothRatesAndTheRatio) {
  const ProcessResult r =
      runVtp({"bench-rays", "maze", "--rays", "200000", "--threads", "2", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["raw_rays_per_s"].get<double>(), 0.0);
  EXPECT_GT(j["table_rays_per_s"].get<double>(), 0.0);
  EXPECT_GT(j["ratio"].get<double>(), 0.0);
}

// --max-spheres is the sampler's guard: a build stopped by it short of its coverage names
// it; the same build with room for more spheres succeeds.
TEST(RoadmapCli, MaxSpheresStopsTheSamplerAndIsNamed) {
  const std::string dir = freshTempDir("roadmap_cli_max_spheres");
  const ProcessResult r =
      runVtp({"build", "gen:rooms:2", "--out", dir + "/r.vtpmap", "--r-min", "0.3", "--coverage",
              "0.6", "--visibility-rays", "0", "--max-spheres", "20", "--threads", "2"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("its limit of 20 usable balls"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-spheres (now 20)"), std::string::npos) << r.err;
  const ProcessResult ok =
      runVtp({"build", "gen:rooms:2", "--out", dir + "/r.vtpmap", "--r-min", "0.3", "--coverage",
              "0.6", "--visibility-rays", "0", "--max-spheres", "100000", "--threads", "2"});
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_EQ(
      runVtp({"build", "gen:rooms:2", "--out", dir + "/r.vtpmap", "--max-spheres", "0"}).exitCode,
      2);
}

// A coverage target the sphere limit cannot reach is refused as soon as the coverage's gain
// says so, not at the limit: a closed 10 m box (12 triangles) at coverage 1 sampled for
// minutes towards 100,000 balls (the second hostile campaign). With r_min 0.05 and a limit
// of 30,000 the old sampler stopped at the limit; now it stops at a window's end, below it,
// and names the spheres the target needs at least. A target within reach is untouched.
TEST(RoadmapCli, AnUnreachableCoverageIsRefusedBeforeTheSphereLimit) {
  const std::string dir = freshTempDir("roadmap_cli_unreachable");
  const std::string box = dir + "/box.obj";
  writeText(box,
            "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 0 0 10\nv 10 0 10\nv 10 10 10\n"
            "v 0 10 10\nf 1 2 3\nf 1 3 4\nf 5 8 7\nf 5 7 6\nf 1 5 6\nf 1 6 2\nf 2 6 7\n"
            "f 2 7 3\nf 3 7 8\nf 3 8 4\nf 4 8 5\nf 4 5 1\n");
  const std::vector<std::string> common = {"--r-min",           "0.05", "--max-spheres", "30000",
                                           "--visibility-rays", "0",    "--threads",     "2"};
  auto build = [&](const std::string& coverage) {
    std::vector<std::string> args = {"build",      box,     "--out", dir + "/box.vtpmap",
                                     "--coverage", coverage};
    args.insert(args.end(), common.begin(), common.end());
    return runVtp(args);
  };
  // (A target of 1 is refused at once: a sampled estimate never reaches it.)
  const ProcessResult one = build("1");
  EXPECT_EQ(one.exitCode, 2) << one.err;
  EXPECT_NE(one.err.find("must be in (0, 1)"), std::string::npos) << one.err;
  const ProcessResult r = build("0.999");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m,
                                std::regex("at ([0-9]+) usable balls the coverage grew so slowly "
                                           "that the target needs at least ([0-9]+), beyond the "
                                           "limit of 30000")))
      << r.err;
  EXPECT_LT(std::stoul(m[1]), 30000ul) << r.err;
  EXPECT_GT(std::stoul(m[2]), 30000ul) << r.err;
  EXPECT_NE(r.err.find("--max-spheres"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/box.vtpmap"));
  const ProcessResult ok = build("0.95");
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
}

// `vtp export` of a roadmap with more sphere pairs than an export holds (5,000,000) is refused
// with the option that samples them; before, it built every pair as JSON, and on a roadmap
// of 50k spheres (1.2e9 pairs) the system killed it. A sample of them is exported.
TEST(RoadmapCli, ExportOfTooManyPairsAsksForASample) {
  const std::string dir = freshTempDir("roadmap_cli_export_pairs");
  const std::string map = dir + "/rooms.vtpmap";
  ASSERT_EQ(runVtp({"build", "gen:rooms", "--out", map, "--visibility-rays", "4"}).exitCode, 0);
  const ProcessResult all = runVtp({"export", map, "--json", dir + "/all.json"});
  EXPECT_EQ(all.exitCode, 2) << all.err;
  EXPECT_NE(all.err.find("more than the 5000000 an export holds"), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("--pairs"), std::string::npos) << all.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/all.json"));
  const ProcessResult some =
      runVtp({"export", map, "--json", dir + "/some.json", "--pairs", "500"});
  ASSERT_EQ(some.exitCode, 0) << some.err;
  const nlohmann::json j = nlohmann::json::parse(readText(dir + "/some.json"));
  EXPECT_EQ(j["visibility"]["pairs"].size(), 500u);
}

// `vtp bench-table`: both tables' errors against brute force, on seeded pairs; the same
// seed gives the same figures, and a missing map is exit 2.
TEST(RoadmapCli, BenchTableReportsBothTablesErrors) {
  const std::string dir = freshTempDir("roadmap_cli_bench_table");
  const std::string map = dir + "/rooms.vtpmap";
  ASSERT_EQ(runVtp(args({"build", "gen:rooms:2", "--out", map, "--visibility-rays", "32"},
                        {"--r-min", "0.3", "--coverage", "0.6", "--threads", "2"}))
                .exitCode,
            0);
  const std::vector<std::string> bench = {"bench-table", "gen:rooms:2", "--map",   map,
                                          "--pairs",     "300",         "--brute", "256",
                                          "--threads",   "2",           "--json"};
  const ProcessResult r = runVtp(bench);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"].get<int>(), 300);
  for (const char* t : {"table", "pair_rule"}) {
    const double mean = j[t]["mean"], p99 = j[t]["p99"], max = j[t]["max"];
    EXPECT_GE(mean, 0.0) << t;
    EXPECT_LE(mean, p99 + 1e-12) << t;
    EXPECT_LE(p99, max) << t;
    EXPECT_LE(max, 1.0) << t;
    // The K = 32 estimates are within 0.5 of a 256-ray brute force on every pair.
    EXPECT_LT(max, 0.5) << t;
  }
  EXPECT_EQ(runVtp(bench).out, r.out);
  const ProcessResult missing =
      runVtp({"bench-table", "gen:rooms:2", "--map", dir + "/none.vtpmap"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("none.vtpmap"), std::string::npos) << missing.err;
}

// The accuracy promise of issue 15 on a real scene nobody here modelled: the table a user
// gets from `vtp build` with the defaults (blocks, stratified rays) is no worse against a
// 1,024-ray brute force than the table before blocks (the pair rule with independent rays,
// K = 32), in mean and 99th percentile, on 10,000 seeded pairs (docs/visibility.md).
TEST(RoadmapCli, DefaultTableIsNoWorseThanThePairRuleOnARealScene) {
  const std::string scene = std::string(VTP_SHARED_SCENES_DIR) + "/hospital_floor1_walls.dae";
  if (!std::ifstream(scene).good()) GTEST_SKIP() << scene << " is absent";
  const std::string dir = freshTempDir("roadmap_cli_table_accuracy");
  const std::string map = dir + "/hospital.vtpmap";
  const ProcessResult built = runVtp({"build", scene, "--out", map, "--threads", "2"});
  ASSERT_EQ(built.exitCode, 0) << built.err;
  const ProcessResult r =
      runVtp({"bench-table", scene, "--map", map, "--pairs", "10000", "--threads", "2", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const double tableMean = j["table"]["mean"], pairMean = j["pair_rule"]["mean"];
  const double tableP99 = j["table"]["p99"], pairP99 = j["pair_rule"]["p99"];
  std::printf(
      "hospital_floor1_walls, 10,000 pairs: table mean %.5f p99 %.4f; pair rule mean "
      "%.5f p99 %.4f\n",
      tableMean, tableP99, pairMean, pairP99);
  EXPECT_LE(tableMean, pairMean) << r.out;
  EXPECT_LE(tableP99, pairP99) << r.out;
}

// Defaults follow the scene's size (issue 11, item 4): a real scene and a procedural one,
// scaled by 0.001, 1 and 1000, build with the defaults into roadmaps whose sphere counts
// are within 25 % of the unscaled one; the parameters used are printed and scale with it.
TEST(RoadmapCli, ScaledScenesBuildAlikeWithTheDefaults) {
  const std::string dir = freshTempDir("roadmap_cli_scaled");
  std::vector<std::string> scenes = {"gen:pillars:1"};
  const std::string house = std::string(VTP_SHARED_SCENES_DIR) + "/small_house_walls.dae";
  if (std::ifstream(house).good()) scenes.push_back(house);
  for (const std::string& scene : scenes) {
    double unscaled = 0.0, unscaledRMin = 0.0;
    for (const char* scale : {"1", "0.001", "1000"}) {
      const ProcessResult r = runVtp({"build", scene, "--out", dir + "/s.vtpmap", "--json",
                                      "--visibility-rays", "0", "--scale", scale});
      ASSERT_EQ(r.exitCode, 0) << scene << " x" << scale << ": " << r.err;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      const double s = std::stod(scale);
      const double spheres = j["spheres"].get<double>();
      EXPECT_NEAR(j["parameters"]["unit"].get<double>(), s, 1e-9 * s) << scene << " x" << scale;
      EXPECT_NEAR(j["parameters"]["camera_radius"].get<double>(), 0.1 * s, 1e-9 * s);
      const double rMin = j["parameters"]["r_min"].get<double>();  // the one in force
      if (unscaled == 0.0) unscaled = spheres, unscaledRMin = rMin;
      EXPECT_NEAR(rMin, unscaledRMin * s, 1e-9 * s) << scene << " x" << scale;
      EXPECT_NEAR(spheres, unscaled, 0.25 * unscaled) << scene << " x" << scale;
      EXPECT_GE(j["stopping_coverage"].get<double>(), 0.9) << scene << " x" << scale;
      EXPECT_GE(j["coverage"].get<double>(), 0.89) << scene << " x" << scale;
    }
  }
}

// With the defaults, the coverage target is met on a real scene whose free space is partly
// narrower than the default r_min (cafe.dae: 0.874 before r_min could shrink), and on the
// procedural rooms (0.898); a given r_min that cannot meet it is refused with exit 2, the
// parameters to change named, and no file written.
TEST(RoadmapCli, CoverageTargetIsMetOrTheBuildIsRefused) {
  const std::string dir = freshTempDir("roadmap_cli_coverage");
  std::vector<std::string> scenes = {"gen:rooms:1"};
  const std::string cafe = std::string(VTP_SHARED_SCENES_DIR) + "/cafe.dae";
  if (std::ifstream(cafe).good()) scenes.push_back(cafe);
  for (const std::string& scene : scenes) {
    const ProcessResult r =
        runVtp({"build", scene, "--out", dir + "/c.vtpmap", "--json", "--visibility-rays", "0"});
    ASSERT_EQ(r.exitCode, 0) << scene << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_GE(j["stopping_coverage"].get<double>(), 0.9) << scene;
    EXPECT_GE(j["coverage"].get<double>(), 0.89) << scene;
    EXPECT_LE(j["parameters"]["r_min"].get<double>(), 0.25) << scene;
  }
  if (scenes.size() < 2) GTEST_SKIP() << "no shared scenes at " << VTP_SHARED_SCENES_DIR;
  const ProcessResult given = runVtp(
      {"build", cafe, "--out", dir + "/given.vtpmap", "--r-min", "0.25", "--visibility-rays", "0"});
  EXPECT_EQ(given.exitCode, 2);
  EXPECT_NE(given.err.find("below the target 0.9"), std::string::npos) << given.err;
  EXPECT_NE(given.err.find("--r-min"), std::string::npos) << given.err;
  EXPECT_NE(given.err.find("--coverage"), std::string::npos) << given.err;
  EXPECT_FALSE(std::ifstream(dir + "/given.vtpmap").good()) << "no file for a refused build";
}

// A build with no usable ball is exit 2 with a message naming the parameter, never success.
TEST(RoadmapCli, EmptyRoadmapIsRefusedWithTheParameterToChange) {
  const std::string dir = freshTempDir("roadmap_cli_empty");
  const ProcessResult r = runVtp({"build", "gen:rooms:1", "--out", dir + "/e.vtpmap", "--r-min",
                                  "50", "--r-max", "60", "--visibility-rays", "0"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no usable ball"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--r-min"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(dir + "/e.vtpmap").good()) << "no file for an empty roadmap";
}

// --threads beyond 256 is refused up front with exit 2 naming the option (issue 12: TBB
// segfaulted when asked for 100,000 threads).
TEST(RoadmapCli, AbsurdThreadCountsAreRefusedUpFront) {
  const std::string dir = freshTempDir("roadmap_cli_threads");
  for (const char* command : {"build", "bench-rays"}) {
    std::vector<std::string> a = {command, "gen:rooms:1", "--threads", "100000"};
    if (std::string(command) == "build") a.insert(a.end(), {"--out", dir + "/t.vtpmap"});
    const ProcessResult r = runVtp(a);
    EXPECT_EQ(r.exitCode, 2) << command;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << command << ": " << r.err;
  }
  EXPECT_FALSE(std::ifstream(dir + "/t.vtpmap").good());
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// A build whose output goes to a file or a pipe says what it builds before the work: the
// stream is fully buffered there, and a redirected build wrote nothing until its end (a
// 24 s build showed an empty log for 24 s: the seventh hostile campaign). The procedural
// maze builds for about 15 s with the defaults; its first lines must be in the file while
// it still runs.
TEST(RoadmapCli, ARedirectedBuildSaysWhatItBuildsBeforeTheWork) {
  const std::string dir = freshTempDir("roadmap_cli_redirected");
  const char* other = std::getenv("VTP_TEST_CLI_EXE");
  const std::string exe = other != nullptr && *other != 0 ? other : VTP_CLI_EXE;
  const std::string log = dir + "/log.txt", pidFile = dir + "/pid";
  const std::string command = "'" + exe + "' build gen:maze:1 --out '" + dir + "/m.vtpmap' > '" +
                              log + "' 2>&1 & echo $! > '" + pidFile + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const int pid = std::stoi(readText(pidFile));
  std::string seen;
  bool running = true;
  for (int tenth = 0; tenth < 100 && running; ++tenth) {
    seen = std::filesystem::exists(log) ? readText(log) : std::string();
    if (seen.find("scale: ") != std::string::npos) break;
    running = ::kill(pid, 0) == 0;
    ::usleep(100000);
  }
  running = ::kill(pid, 0) == 0;
  ::kill(pid, SIGTERM);
  EXPECT_TRUE(running) << "the build ended before the test could look (it takes ~15 s)";
  EXPECT_NE(seen.find("scene: procedural \"maze\" seed 1"), std::string::npos) << seen;
  EXPECT_NE(seen.find("scale: median clearance"), std::string::npos) << seen;
  EXPECT_EQ(seen.find("spheres: "), std::string::npos) << "the build had ended: " << seen;
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// A floor plan whose file names the wrong up axis (hospital_floor1_walls.dae says Y_UP; its
// walls stand along Z) is built on its side: a note says so and names the scenario option
// that turns it (it built in silence: the 31st stop's trial). The shared scenes whose up
// axis is right get no note.
TEST(RoadmapCli, AFloorPlanOnItsSideIsNoted) {
  const std::string dir = std::string(VTP_SHARED_SCENES_DIR);
  if (!std::ifstream(dir + "/hospital_floor1_walls.dae").good())
    GTEST_SKIP() << "no shared scenes at " << dir;
  const std::string out = freshTempDir("up_axis_note") + "/m.vtpmap";
  const std::vector<std::string> quick = {"--r-min",           "1", "--coverage", "0.3",
                                          "--visibility-rays", "4"};
  ProcessResult r =
      runVtp(args({"build", dir + "/hospital_floor1_walls.dae", "--out", out}, quick));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("note: the scene is 56.1 tall along its up axis (y"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("\"up\": \"z\""), std::string::npos) << r.err;
  // Boxes as OBJ files: a plan on its side either way round is noted; a tower, a single wall
  // and a plan lying flat are not (the first rule missed the plan 100 x 50 x 3 and called the
  // tower a floor plan, the review of stop 31).
  const std::string tmp = freshTempDir("up_axis_boxes");
  const auto box = [&](const std::string& name, double x, double y, double z) {
    std::string obj;
    for (int k = 0; k < 8; ++k)
      obj += "v " + std::to_string((k & 1) ? x : 0.0) + " " + std::to_string((k & 2) ? y : 0.0) +
             " " + std::to_string((k & 4) ? z : 0.0) + "\n";
    obj += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    writeText(tmp + "/" + name + ".obj", obj);
    return tmp + "/" + name + ".obj";
  };
  for (const auto& [name, x, y, z, noted] :
       std::vector<std::tuple<std::string, double, double, double, bool>>{
           {"plan_y_long", 50, 100, 3, true},
           {"plan_x_long", 100, 50, 3, true},
           {"plan_x_thin", 3, 60, 40, true},
           {"tower", 10, 100, 10, false},
           {"wall", 100, 3, 0.2, false},
           {"flat_plan", 100, 3, 50, false}}) {
    r = runVtp({"build", box(name, x, y, z), "--out", out, "--max-spheres", "10"});
    EXPECT_EQ(r.err.find("note: the scene is") != std::string::npos, noted)
        << name << ": " << r.err;
  }
  for (const char* scene : {"willowgarage_office.dae", "cafe.dae", "truss_bridge.dae",
                            "small_house_walls.dae", "parking_garage.dae"}) {
    r = runVtp(args({"build", dir + "/" + scene, "--out", out, "--max-spheres", "50"}, quick));
    EXPECT_NE(r.out.find("scene: file"), std::string::npos) << scene << ": " << r.out << r.err;
    EXPECT_EQ(r.err.find("note: the scene is"), std::string::npos) << scene << ": " << r.err;
  }
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// Standard error not a terminal (a log file, a pipe, a batch job): long work prints a plain
// progress line at intervals instead of the bar (a 9-minute build of the parking garage said
// nothing until it ended: the 31st stop's trial). The interval set to half a second here.
TEST(RoadmapCli, ABuildIntoALogSaysHowFarItIs) {
  const std::string out = freshTempDir("progress_log") + "/m.vtpmap";
  const ProcessResult r =
      runVtpPrefixed("env VTP_PROGRESS_EVERY_S=0.5 ", {"build", "maze", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::regex line(R"(progress: visibility (\d+) % after (\d+) s)");
  int lines = 0, last = -1;
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), line), end; it != end; ++it) {
    const int percent = std::stoi((*it)[1]);
    EXPECT_GE(percent, last) << r.err;
    last = percent;
    ++lines;
  }
  EXPECT_GE(lines, 2) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "a terminal's bar in a log";
  // The default interval: a build shorter than 10 s says nothing.
  const ProcessResult quiet = runVtp(args({"build", "maze", "--out", out}, kCoarse));
  ASSERT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("progress:"), std::string::npos) << quiet.err;
}

// A file that is not a roadmap, made at --out while the roadmap is built, is kept: the
// roadmap goes beside it, and the exit code says that --out was not written (it was renamed
// over: a user's CSV lost after the build).
TEST(RoadmapCli, AFileMadeAtTheOutputDuringTheBuildIsKept) {
  const std::string dir = freshTempDir("made_during_build");
  const std::string out = dir + "/m.vtpmap";
  // A file of an earlier run already holds OUT.new: kept too, the next free name is taken.
  writeText(out + ".new", "an earlier run's\n");
  // The build of the maze with its defaults takes seconds (its visibility table); the file
  // appears 1 s in, after the check before the build.
  const std::string prefix = "sh -c '(sleep 1; printf \"a,b\\n1,2\\n\" > " + out +
                             ") & \"$0\" \"$@\"; code=$?; wait; exit $code' ";
  const ProcessResult r = runVtpPrefixed(prefix, {"build", "maze", "--out", out, "--threads", "1"});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(readText(out) == "a,b\n1,2\n")
      << "the CSV was replaced (it begins " << readText(out).substr(0, 8) << ")";
  EXPECT_EQ(readText(out + ".new"), "an earlier run's\n");
  EXPECT_NE(r.err.find("appeared there during the build; it is kept, and the roadmap was "
                       "written to \"" +
                       out + ".new.2\""),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readText(out + ".new.2").substr(0, 8), "VTPROADM");
}

// A build stopped by a tiny rejection budget names the budget, and never advises a coverage
// that --coverage refuses ("lower --coverage (e.g. 0)": the twelfth hostile campaign).
TEST(RoadmapCli, ATinyRejectionBudgetIsNamedAndNoAdviceIsRefused) {
  const std::string out = freshTempDir("tiny_budget") + "/m.vtpmap";
  const ProcessResult r = runVtp({"build", "maze", "--out", out, "--rejection-budget", "1"});
  expectRefused(r, {"raise --rejection-budget (the default is 20000)"}, "--rejection-budget 1");
  EXPECT_EQ(r.err.find("e.g. 0)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vtp::test
