// `vtp predicate` against an independent oracle, on random cases that are in no file of
// the repository: the `hull` verdict and gap of every point-circle and circle-circle case
// of `vtp predicate --random 300 --seed 777`, checked against a distance bracket from
// dense sampling (hull_oracle.h). Cases whose bracket is not clear of the ball's radius by
// the margin are counted as undecided, never as agreements.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "hull_oracle.h"
#include "run_vtp.h"

namespace vtp::test {
namespace {

using nlohmann::json;
using oracle::DistanceBracket;
using oracle::OracleDisk;
using oracle::P3;

P3 point(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

// A connection end: {"point": p} or a disk.
OracleDisk end(const json& j) {
  if (j.contains("point")) return {point(j["point"]), {0, 0, 1}, 0.0};
  return {point(j.at("center")), point(j.at("normal")), j.at("radius").get<double>()};
}

double scaleOf(const OracleDisk& a, const OracleDisk& b, const P3& q) {
  double s = 1.0;
  for (const P3& p : {a.center, b.center, q}) {
    s = std::max({s, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  }
  return s + std::max(a.radius, b.radius);
}

struct OracleTally {
  int tested = 0, decided = 0, undecided = 0, disagreements = 0;
};

// Checks the hull verdict and gap of every point-circle and circle-circle case.
OracleTally checkAgainstOracle(const json& cases, const json& output) {
  std::map<std::string, json> results;
  for (const json& res : output.at("results"))
    results[res.at("id").get<std::string>()] = res;
  EXPECT_EQ(results.size(), cases.size());

  OracleTally n;
  for (const json& c : cases) {
    const std::string kind = c.at("kind");
    if (kind != "circle-circle" && kind != "point-circle") continue;
    ++n.tested;
    const std::string id = c.at("id");
    const OracleDisk a = end(c.at("a"));
    const OracleDisk b = end(c.at("b"));
    const P3 q = point(c.at("ball").at("center"));
    const double radius = c["ball"].at("radius").get<double>();
    const json& hull = results.at(id).at("hull");
    const bool intersects = hull.at("intersects").get<bool>();
    const double gap = hull.at("gap").get<double>();

    // Clear of the radius by the margin (or certainly inside), or undecided.
    const DistanceBracket d = oracle::hullDistanceBracket(a, b, q);
    // core counts distances below 1e-7 times the scale as touching (kTouchTolerance in
    // hull_distance.h); this test links no core code, so the figure is restated here.
    const double margin = 1e-6 * scaleOf(a, b, q);
    EXPECT_LE(d.lower, d.upper + 1e-9 * scaleOf(a, b, q)) << id << ": oracle bracket is empty";
    std::optional<bool> expected;
    if (d.upper <= radius - margin || d.depthLower >= margin) expected = true;
    if (d.lower >= radius + margin) expected = false;
    if (!expected) {
      ++n.undecided;
    } else {
      ++n.decided;
      if (*expected != intersects) {
        ++n.disagreements;
        ADD_FAILURE() << "case " << id << " (" << kind << "): vtp says intersects=" << intersects
                      << ", oracle distance in [" << d.lower << ", " << d.upper << "], ball radius "
                      << radius << "\n  case: " << c.dump();
      }
    }

    // The gap is the distance minus the radius, clamped at 0: it lies in the bracket.
    EXPECT_GE(gap, std::max(0.0, d.lower - radius) - margin) << id << ": " << c.dump();
    EXPECT_LE(gap, std::max(0.0, d.upper - radius) + margin) << id << ": " << c.dump();
  }
  return n;
}

TEST(HullOracleCli, RandomCasesAgreeWithDenseSampling) {
  const std::string dir = freshTempDir("oracle");
  const std::string path = dir + "/cases.json";
  const ProcessResult w = runVtp({"predicate", "--random", "300", "--seed", "777", "--out", path});
  ASSERT_EQ(w.exitCode, 0) << w.err;
  const ProcessResult r = runVtp({"predicate", path});
  ASSERT_EQ(r.exitCode, 0) << r.err;

  const OracleTally n =
      checkAgainstOracle(json::parse(readText(path)).at("cases"), json::parse(r.out));
  std::cout << "hull oracle: " << n.tested << " cases, " << n.decided << " decided, " << n.undecided
            << " undecided (within the margin of tangency), " << n.disagreements
            << " disagreements\n";
  EXPECT_EQ(n.disagreements, 0);
  EXPECT_GT(n.tested, 100) << "the random mix should hold many circle kinds";
  EXPECT_GE(n.decided, n.tested * 3 / 4) << "the oracle decides too few cases to mean much";
}

// Cases on which an early version of the hull GJK was wrong (flat simplices over a disk,
// apex almost on the disk's center); every one is clear of tangency by 3e-4 or more.
TEST(HullOracleCli, FormerHullFailures) {
  const std::string path = fixture("hull_regressions.json");
  const ProcessResult r = runVtp({"predicate", path});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const OracleTally n =
      checkAgainstOracle(json::parse(readText(path)).at("cases"), json::parse(r.out));
  EXPECT_EQ(n.tested, 11);
  EXPECT_EQ(n.decided, 11);
  EXPECT_EQ(n.disagreements, 0);
}

}  // namespace
}  // namespace vtp::test
