// `vtp predicate` as a user runs it: the output schema of issue 2 section 3 on a fixture,
// exit code 2 with a message naming case and field on malformed files, and random cases
// that `vtp predicate` reads back.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_vtp.h"

namespace vtp::test {
namespace {

using nlohmann::json;

json parseOutput(const ProcessResult& r) {
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return json::parse(r.out);
}

const json& resultById(const json& results, const std::string& id) {
  for (const json& r : results) {
    if (r.at("id") == id) return r;
  }
  throw std::runtime_error("no result with id " + id);
}

// Every field of the issue's output schema, with its type.
void expectConnectionSchema(const json& r) {
  ASSERT_TRUE(r.at("overlapping").is_boolean()) << r;
  ASSERT_TRUE(r.at("point_region").is_number_integer()) << r;
  const int region = r["point_region"];
  EXPECT_GE(region, 0);
  EXPECT_LE(region, 4);
  ASSERT_TRUE(r.at("thesis").at("intersects").is_boolean()) << r;
  ASSERT_TRUE(r["thesis"].at("step").is_number_integer()) << r;
  ASSERT_TRUE(r["thesis"].at("region").is_number_integer()) << r;
  ASSERT_TRUE(r.at("regions13").at("intersects").is_boolean()) << r;
  ASSERT_TRUE(r.at("hull").at("intersects").is_boolean()) << r;
  ASSERT_TRUE(r["hull"].at("gap").is_number()) << r;
  EXPECT_GE(r["hull"]["gap"].get<double>(), 0.0);
  ASSERT_TRUE(r.at("segment").at("intersects").is_boolean()) << r;
}

TEST(PredicateCli, FixtureGivesEveryStrategysVerdict) {
  const json out = parseOutput(runVtp({"predicate", fixture("cases.json")}));
  const json& results = out.at("results");
  ASSERT_EQ(results.size(), 8u);
  EXPECT_EQ(results[0]["id"], "pipe-center");  // the order of the file
  for (const json& r : results) {
    if (r["id"] != "shadow") expectConnectionSchema(r);
  }

  // A ball on the axis of a pipe of two parallel disks: every strategy sees it.
  const json& center = resultById(results, "pipe-center");
  EXPECT_FALSE(center["overlapping"].get<bool>());
  EXPECT_EQ(center["point_region"], 1);
  EXPECT_TRUE(center["thesis"]["intersects"].get<bool>());
  EXPECT_TRUE(center["regions13"]["intersects"].get<bool>());
  EXPECT_TRUE(center["hull"]["intersects"].get<bool>());
  EXPECT_EQ(center["hull"]["gap"].get<double>(), 0.0);
  EXPECT_TRUE(center["segment"]["intersects"].get<bool>());
  ASSERT_TRUE(center.contains("sphere"));
  EXPECT_TRUE(center["sphere"]["intersects"].get<bool>());

  // Far from the pipe (cylinder of radius 1): gap = 5 - 1 - 1; no parent, no sphere verdict.
  const json& far = resultById(results, "pipe-far");
  EXPECT_EQ(far["point_region"], 0);
  EXPECT_FALSE(far["thesis"]["intersects"].get<bool>());
  EXPECT_FALSE(far["regions13"]["intersects"].get<bool>());
  EXPECT_FALSE(far["hull"]["intersects"].get<bool>());
  EXPECT_NEAR(far["hull"]["gap"].get<double>(), 3.0, 1e-6);
  EXPECT_FALSE(far["segment"]["intersects"].get<bool>());
  EXPECT_FALSE(far.contains("sphere"));

  // Crossing disks: a small ball in region 3 (option 2 keeps it) and in region 2 (only
  // the hull, option 1, has it).
  const json& r3 = resultById(results, "x-region3");
  EXPECT_TRUE(r3["overlapping"].get<bool>());
  EXPECT_EQ(r3["point_region"], 3);
  EXPECT_TRUE(r3["regions13"]["intersects"].get<bool>());
  EXPECT_TRUE(r3["hull"]["intersects"].get<bool>());
  EXPECT_FALSE(r3["segment"]["intersects"].get<bool>());
  const json& r2 = resultById(results, "x-region2");
  EXPECT_TRUE(r2["overlapping"].get<bool>());
  EXPECT_EQ(r2["point_region"], 2);
  EXPECT_FALSE(r2["regions13"]["intersects"].get<bool>());
  EXPECT_TRUE(r2["hull"]["intersects"].get<bool>());
  EXPECT_FALSE(r2["segment"]["intersects"].get<bool>());

  // The cone conv({(0,0,2)} ∪ D): inside, and beside it (nearest point the rim (1,0,0)).
  const json& coneIn = resultById(results, "cone-inside");
  EXPECT_TRUE(coneIn["thesis"]["intersects"].get<bool>());
  EXPECT_TRUE(coneIn["hull"]["intersects"].get<bool>());
  EXPECT_EQ(coneIn["point_region"], 1);
  const json& coneFar = resultById(results, "cone-far");
  EXPECT_FALSE(coneFar["thesis"]["intersects"].get<bool>());
  EXPECT_FALSE(coneFar["hull"]["intersects"].get<bool>());
  EXPECT_NEAR(coneFar["hull"]["gap"].get<double>(), std::sqrt(5.0) - 0.5, 1e-6);

  // A segment passing 0.3 from the ball's center, radius 0.25.
  const json& seg = resultById(results, "segment-near-miss");
  EXPECT_FALSE(seg["segment"]["intersects"].get<bool>());
  EXPECT_FALSE(seg["hull"]["intersects"].get<bool>());
  EXPECT_NEAR(seg["hull"]["gap"].get<double>(), 0.05, 1e-6);

  // The shadow of a ball of radius 0.25 at distance 2 covers |x| <= 4 tan(asin(1/8)).
  const json& shadow = resultById(results, "shadow");
  const double half = 4.0 * 0.125 / std::sqrt(1.0 - 0.125 * 0.125);
  EXPECT_NEAR(shadow.at("fraction").get<double>(), half, 1e-9);
  ASSERT_EQ(shadow.at("intervals").size(), 1u);
  EXPECT_NEAR(shadow["intervals"][0][0].get<double>(), 0.5 - half / 2.0, 1e-9);
  EXPECT_NEAR(shadow["intervals"][0][1].get<double>(), 0.5 + half / 2.0, 1e-9);
}

TEST(PredicateCli, DemoNeedsNoFile) {
  const json out = parseOutput(runVtp({"predicate", "--demo"}));
  EXPECT_EQ(out.at("results").size(), 5u);
  // --print-cases gives the input schema, which evaluates to the same results.
  const std::string dir = freshTempDir("demo");
  const ProcessResult cases = runVtp({"predicate", "--demo", "--print-cases"});
  ASSERT_EQ(cases.exitCode, 0) << cases.err;
  writeText(dir + "/demo.json", cases.out);
  EXPECT_EQ(parseOutput(runVtp({"predicate", dir + "/demo.json"})), out);
}

TEST(PredicateCli, NegativeRadiusNamesCaseAndField) {
  const ProcessResult r = runVtp({"predicate", fixture("bad_radius.json")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("bad-radius"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ball.radius"), std::string::npos) << r.err;
}

TEST(PredicateCli, IllTypedNormalNamesCaseAndField) {
  const ProcessResult r = runVtp({"predicate", fixture("bad_normal.json")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bad-normal"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a.normal"), std::string::npos) << r.err;
}

TEST(PredicateCli, TruncatedJsonIsExitCode2) {
  const ProcessResult r = runVtp({"predicate", fixture("truncated.json")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST(PredicateCli, MissingFileIsExitCode2) {
  const ProcessResult r = runVtp({"predicate", "/nonexistent/cases.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("/nonexistent/cases.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST(PredicateCli, UsageErrorsAreExitCode2) {
  EXPECT_EQ(runVtp({}).exitCode, 2);
  EXPECT_EQ(runVtp({"predicate"}).exitCode, 2);
  EXPECT_EQ(runVtp({"predicate", "--random", "3", "--kind", "circle-square"}).exitCode, 2);
  EXPECT_EQ(runVtp({"predicate", "--demo", "--random", "3"}).exitCode, 2);
  EXPECT_EQ(runVtp({"predicate", "--seed", "3", "--demo"}).exitCode, 2);
}

TEST(PredicateCli, VersionAndHelp) {
  const ProcessResult v = runVtp({"--version"});
  EXPECT_EQ(v.exitCode, 0);
  EXPECT_NE(v.out.find("vtp "), std::string::npos) << v.out;
  const ProcessResult h = runVtp({"predicate", "--help"});
  EXPECT_EQ(h.exitCode, 0);
  EXPECT_NE(h.out.find("--random"), std::string::npos) << h.out;
}

// Every subcommand's help names its option values as the options do (N, R, FILE, ...): no
// CLI11 type with its checks appended ("--threads INT:INTEGER:INT in [0 - 256]=0", a new
// user's trial), and a value out of a range is still refused, exit 2, naming the range.
TEST(PredicateCli, HelpNamesValuesPlainly) {
  for (const char* sub : {"predicate", "compare", "compare-dir", "build", "export", "bench-rays",
                          "bench-table", "plan"}) {
    const ProcessResult h = runVtp({sub, "--help"});
    EXPECT_EQ(h.exitCode, 0) << sub;
    std::istringstream lines(h.out);
    int options = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("  -", 0) != 0) continue;  // an option's line
      ++options;
      for (const char* raw : {":INTEGER", ":NUMBER", ":FILE", ":SEED", " in [", "INT:", "UINT"})
        EXPECT_EQ(line.find(raw), std::string::npos) << sub << ": \"" << raw << "\" in " << line;
    }
    EXPECT_GT(options, 1) << sub << ":\n" << h.out;
  }
  // A set of allowed words is still listed.
  const ProcessResult kinds = runVtp({"predicate", "--help"});
  EXPECT_NE(kinds.out.find("point-circle"), std::string::npos) << kinds.out;
  const ProcessResult out = runVtp({"build", "maze", "--out", "/tmp/x.vtpmap", "--threads", "999"});
  EXPECT_EQ(out.exitCode, 2) << out.err;
  EXPECT_NE(out.err.find("256"), std::string::npos) << out.err;
}

TEST(PredicateCli, RandomCasesAreReadBack) {
  const std::string dir = freshTempDir("random");
  const std::string path = dir + "/cases.json";
  const ProcessResult w = runVtp({"predicate", "--random", "50", "--seed", "5", "--out", path});
  ASSERT_EQ(w.exitCode, 0) << w.err;
  EXPECT_TRUE(w.out.empty());

  const json cases = json::parse(readText(path)).at("cases");
  ASSERT_EQ(cases.size(), 50u);
  std::set<std::string> ids;
  for (const json& c : cases)
    ids.insert(c.at("id").get<std::string>());
  EXPECT_EQ(ids.size(), 50u) << "ids must be unique";

  const json results = parseOutput(runVtp({"predicate", path})).at("results");
  ASSERT_EQ(results.size(), 50u);
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i]["id"], cases[i]["id"]);
    if (cases[i]["kind"] != "segment-frustum") expectConnectionSchema(results[i]);
    EXPECT_EQ(results[i].contains("sphere"), cases[i].contains("parent")) << results[i];
  }

  // Same seed, same cases, also on standard output.
  const ProcessResult again = runVtp({"predicate", "--random", "50", "--seed", "5"});
  ASSERT_EQ(again.exitCode, 0);
  EXPECT_EQ(json::parse(again.out).at("cases"), cases);
}

TEST(PredicateCli, RandomCasesOfOneKind) {
  for (const char* kind : {"point-point", "point-circle", "circle-circle", "segment-frustum"}) {
    const ProcessResult r = runVtp({"predicate", "--random", "20", "--seed", "9", "--kind", kind});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json cases = json::parse(r.out).at("cases");
    EXPECT_EQ(cases.size(), 20u);
    for (const json& c : cases)
      EXPECT_EQ(c.at("kind"), kind);
  }
}

TEST(PredicateCli, ZeroRandomCasesIsAnEmptyList) {
  const ProcessResult r = runVtp({"predicate", "--random", "0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(json::parse(r.out).at("cases").empty());
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// --check: the examples' claims hold (exit 0); a file whose claim does not (a "false
// negative" that the thesis gets right) exits 1 naming the case and the claim.
TEST(PredicateCli, CheckNamesEveryClaimThatDoesNotHold) {
  const std::string examples = std::string(VTP_DATASETS_DIR) + "/predicate/";
  const ProcessResult ok =
      runVtp({"predicate", examples + "thesis-false-negative.json", "--check"});
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_NE(ok.err.find("every claim of 1 case holds"), std::string::npos) << ok.err;

  const std::string dir = freshTempDir("predicate_check");
  const std::string wrong = dir + "/wrong.json";
  std::ofstream(wrong) << R"({"cases": [{"id": "named-wrong", "kind": "point-point",
      "a": {"point": [0, 0, 0]}, "b": {"point": [1, 0, 0]},
      "ball": {"center": [0.5, 0, 0], "radius": 0.1},
      "expect": {"thesis": false, "hull": true}}]})";
  const ProcessResult bad = runVtp({"predicate", wrong, "--check"});
  EXPECT_EQ(bad.exitCode, 1) << bad.err;
  EXPECT_NE(bad.err.find("case \"named-wrong\": thesis: claimed miss, got HIT"), std::string::npos)
      << bad.err;
  // Without claims there is nothing to check: an error, not a silent pass.
  const ProcessResult none = runVtp({"predicate", fixture("cases.json"), "--check"});
  EXPECT_EQ(none.exitCode, 2) << none.err;
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

using nlohmann::json;

// --tally (a teaching guide's statistics exercise: the verdicts alone were 460,000 lines):
// its table of hits and pairwise disagreements is what counting the JSON verdicts of the
// same file gives, on 600 seeded random cases of every connection kind.
TEST(PredicateCli, TheTallyCountsWhatTheVerdictsSay) {
  const std::string dir = freshTempDir("predicate_tally");
  const std::string cases = dir + "/cases.json";
  ASSERT_EQ(runVtp({"predicate", "--random", "600", "--seed", "11", "--out", cases}).exitCode, 0);
  const ProcessResult verdicts = runVtp({"predicate", cases});
  ASSERT_EQ(verdicts.exitCode, 0) << verdicts.err;
  const ProcessResult tally = runVtp({"predicate", cases, "--tally"});
  ASSERT_EQ(tally.exitCode, 0) << tally.err;
  // The oracle: count from the JSON.
  const char* names[] = {"thesis", "regions13", "hull", "sphere", "segment"};
  std::map<std::string, std::size_t> judged, hits;
  std::map<std::pair<std::string, std::string>, std::size_t> differ;
  std::size_t connections = 0;
  const json parsed = json::parse(verdicts.out);
  for (const json& r : parsed.at("results")) {
    if (!r.contains("hull")) continue;  // a segment-frustum case
    ++connections;
    for (const char* a : names) {
      if (!r.contains(a)) continue;
      ++judged[a];
      hits[a] += r[a]["intersects"].get<bool>() ? 1 : 0;
      for (const char* b : names)
        if (std::string(a) < std::string(b) && r.contains(b) &&
            r[a]["intersects"] != r[b]["intersects"])
          ++differ[{a, b}];
    }
  }
  ASSERT_GT(connections, 300u);
  const std::string& t = tally.out;
  EXPECT_NE(t.find(std::to_string(connections) + " connection cases"), std::string::npos) << t;
  for (const char* a : names) {
    // "hull   600   312": the row of a strategy.
    const std::regex row(std::string("\n") + a + " +([0-9]+) +([0-9]+)\n");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(t, m, row)) << a << "\n" << t;
    EXPECT_EQ(std::stoul(m[1]), judged[a]) << a;
    EXPECT_EQ(std::stoul(m[2]), hits[a]) << a;
  }
  // The disagreement matrix: the header names the columns, each row its strategy.
  const std::size_t table = t.find("disagreements");
  ASSERT_NE(table, std::string::npos) << t;
  std::istringstream lines(t.substr(table));
  std::string line;
  std::getline(lines, line);  // the heading
  std::getline(lines, line);  // the columns
  std::vector<std::string> columns;
  {
    std::istringstream c(line);
    for (std::string w; c >> w;)
      columns.push_back(w);
  }
  int cells = 0;
  while (std::getline(lines, line)) {
    std::istringstream c(line);
    std::string rowName;
    if (!(c >> rowName)) continue;
    std::vector<std::size_t> values;
    for (std::size_t v; c >> v;)
      values.push_back(v);
    // The row's numbers fill its last columns (the lower triangle is blank).
    for (std::size_t k = 0; k < values.size(); ++k) {
      const std::string& col = columns[columns.size() - values.size() + k];
      const auto key = rowName < col ? std::pair{rowName, col} : std::pair{col, rowName};
      EXPECT_EQ(values[k], differ[key]) << rowName << " vs " << col << "\n" << t;
      ++cells;
    }
  }
  EXPECT_EQ(cells, 10);  // every pair of the five strategies once
}

}  // namespace
}  // namespace vtp::test
