// The examples of datasets/predicate state what they show (a description) and the claims
// they exist for ("expect"); every claim must hold. An example named a false negative that
// is not one fails here.

#include <gtest/gtest.h>

#include <filesystem>

#include "vtp/geometry/case_claims.h"
#include "vtp/geometry/predicate_case.h"
#include "vtp/io/predicate_json.h"

namespace vtp {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += "  " + l + "\n";
  return s;
}

TEST(ExampleClaims, EveryExampleDescribesItselfAndItsClaimsHold) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(std::string(VTP_DATASETS_DIR) + "/predicate")) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const std::string path = entry.path().string();
    for (const PredicateCase& c : readPredicateCases(path)) {
      EXPECT_GE(c.description.size(), 40u)
          << path << ": case \"" << c.id << "\" has no description";
      EXPECT_FALSE(c.expect.empty()) << path << ": case \"" << c.id << "\" states no claims";
      const std::vector<std::string> unmet = unmetClaims(c.expect, evaluate(c));
      EXPECT_TRUE(unmet.empty()) << path << ": case \"" << c.id << "\":\n" << joined(unmet);
    }
  }
  EXPECT_GE(files, 16);
}

// The example once shipped as "thesis-false-negative": thesis HIT at step 7, hull HIT.
// Its claims of a false negative do not hold, and the message says why.
TEST(ExampleClaims, TheOldMislabelledFalseNegativeFailsItsClaims) {
  PredicateCase c;
  c.kind = CaseKind::CircleCircle;
  c.diskA = {{0.08490822282841706, -0.40973773948593045, 0.702236384529139},
             normalized(Vec3{0.10386916705677132, -0.5012367035184757, 0.8590535275411331}),
             0.5759944780816245};
  c.diskB = {{0.7316694854142776, -0.15985188674184012, -0.138647539795215},
             normalized(Vec3{0.960633041568511, -0.20987482356781983, -0.18203493587552796}),
             0.647984566272542};
  c.ball = {{0.13618519843337767, -0.3494008489161707, 0.26567529362722897}, 0.2997182490225685};
  c.parent = Ball{{0, 0, 0}, 1.0};
  c.expect.thesis = false;
  c.expect.hull = true;
  const std::vector<std::string> unmet = unmetClaims(c.expect, evaluate(c));
  ASSERT_EQ(unmet.size(), 1u) << joined(unmet);
  EXPECT_EQ(unmet[0], "thesis: claimed miss, got HIT (step 7)");
}

TEST(ExampleClaims, EveryKindOfClaimIsChecked) {
  PredicateResult r;
  r.kind = CaseKind::CircleCircle;
  r.overlapping = true;
  r.pointRegion = 2;
  r.thesis = {false, 8, 2};
  r.regions13 = false;
  r.hull = true;
  r.segment = false;
  CaseClaims c;
  c.overlapping = false;
  c.pointRegion = 1;
  c.thesis = true;
  c.thesisStep = 7;
  c.thesisRegion = 1;
  c.regions13 = true;
  c.hull = false;
  c.segment = true;
  c.sphere = true;  // the case has no parent: not computed
  c.covered = 0.5;  // not a segment-frustum case
  EXPECT_EQ(unmetClaims(c, r).size(), 10u) << joined(unmetClaims(c, r));
  CaseClaims right;
  right.overlapping = true;
  right.pointRegion = 2;
  right.thesis = false;
  right.thesisStep = 8;
  right.thesisRegion = 2;
  right.hull = true;
  EXPECT_TRUE(unmetClaims(right, r).empty()) << joined(unmetClaims(right, r));
}

TEST(ExampleClaims, MalformedClaimsAreRefusedByField) {
  const std::string head = R"({"cases": [{"id": "x", "kind": "point-point", "a": {"point": [0,0,0]},
      "b": {"point": [1,0,0]}, "ball": {"center": [0.5,0,0], "radius": 0.1}, )";
  auto message = [&](const std::string& tail) -> std::string {
    try {
      parsePredicateCases(head + tail + "}]}");
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(message(R"("expect": {"thesis": "yes"})").find("expect.thesis"), std::string::npos);
  EXPECT_NE(message(R"("expect": {"thesis_step": 9})").find("expect.thesis_step"),
            std::string::npos);
  EXPECT_NE(message(R"("expect": {"hul": true})").find("unknown claim"), std::string::npos);
  EXPECT_NE(message(R"("expect": [1])").find("expect"), std::string::npos);
  EXPECT_NE(message(R"("description": 3)").find("description"), std::string::npos);
  const auto cases =
      parsePredicateCases(head + R"("description": "d", "expect": {"hull": true})" + "}]}");
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].description, "d");
  EXPECT_EQ(cases[0].expect.hull, true);
  // Written back with the case (vtp predicate --print-cases).
  const auto again = parsePredicateCases(toJson(cases));
  EXPECT_EQ(again[0].description, "d");
  EXPECT_EQ(again[0].expect.hull, true);
}

}  // namespace
}  // namespace vtp
