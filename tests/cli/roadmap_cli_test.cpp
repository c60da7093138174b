// `vtp build`, `vtp export` and `vtp bench-rays` as a user runs them: the JSON schemas,
// exit code 2 with a message that names the failed check.

#include <gtest/gtest.h>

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
  EXPECT_EQ(keys, (std::vector<std::string>{"components", "coverage", "edges", "portals", "rays",
                                            "rays_per_s", "spheres", "time_s"}));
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
}

TEST(RoadmapCli, BadInputExitsTwoAndSaysWhy) {
  const std::string dir = freshTempDir("roadmap_cli_bad");
  ProcessResult r = runVtp(args({"build", dir + "/missing.obj", "--out", dir + "/x"}, kCoarse));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  r = runVtp(args({"build", "gen:nowhere", "--out", dir + "/x"}, kCoarse));
  EXPECT_EQ(r.exitCode, 2);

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

}  // namespace
}  // namespace vtp::test
