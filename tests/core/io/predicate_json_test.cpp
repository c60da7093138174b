// Tests of the predicate case JSON (predicate_json.h): round trips, every kind of
// malformed input with an error that names the case and the field, and the atomic file
// writer.

#include "vtp/io/predicate_json.h"
#include "vtp/io/scenario.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/json_error_text.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "vtp/geometry/random_cases.h"

namespace vtp {
namespace {

namespace fs = std::filesystem;

// --- helpers ---

void expectVecEq(const Vec3& got, const Vec3& want, double tol = 0.0) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

void expectBallEq(const Ball& got, const Ball& want) {
  expectVecEq(got.center, want.center);
  EXPECT_EQ(got.radius, want.radius);
}

// Normals are normalized again on parsing, which may move a unit vector by an ulp.
void expectDiskEq(const Disk& got, const Disk& want) {
  expectVecEq(got.center, want.center);
  expectVecEq(got.normal, want.normal, 4e-16);
  EXPECT_EQ(got.radius, want.radius);
}

void expectCaseEq(const PredicateCase& got, const PredicateCase& want) {
  SCOPED_TRACE("case " + want.id);
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.kind, want.kind);
  switch (want.kind) {
    case CaseKind::CircleCircle:
      expectDiskEq(got.diskA, want.diskA);
      expectDiskEq(got.diskB, want.diskB);
      break;
    case CaseKind::PointCircle:
      expectVecEq(got.pointA, want.pointA);
      expectDiskEq(got.diskB, want.diskB);
      break;
    case CaseKind::PointPoint:
    case CaseKind::SegmentFrustum:
      expectVecEq(got.pointA, want.pointA);
      expectVecEq(got.pointB, want.pointB);
      break;
  }
  ASSERT_EQ(got.focus.has_value(), want.focus.has_value());
  if (want.focus) expectVecEq(*got.focus, *want.focus);
  if (want.kind == CaseKind::SegmentFrustum) {
    ASSERT_EQ(got.balls.size(), want.balls.size());
    for (std::size_t i = 0; i < want.balls.size(); ++i)
      expectBallEq(got.balls[i], want.balls[i]);
  } else {
    expectBallEq(got.ball, want.ball);
    ASSERT_EQ(got.parent.has_value(), want.parent.has_value());
    if (want.parent) expectBallEq(*got.parent, *want.parent);
  }
}

// Parsing must throw InputError whose message contains every one of `parts`.
void expectInputError(const std::string& text, std::initializer_list<std::string> parts) {
  try {
    parsePredicateCases(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message \"" << msg << "\" lacks " << p;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError (" << e.what() << ") for: " << text;
  }
}

// A valid circle-circle case "a" with one field replaced by `patch` (a JSON merge patch).
std::string ccCase(const nlohmann::json& patch = nlohmann::json::object()) {
  nlohmann::json c = {{"id", "a"},
                      {"kind", "circle-circle"},
                      {"a", {{"center", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"radius", 1}}},
                      {"b", {{"center", {0, 0, 2}}, {"normal", {0, 0, 1}}, {"radius", 1}}},
                      {"ball", {{"center", {2, 0, 1}}, {"radius", 0.5}}}};
  c.merge_patch(patch);
  return nlohmann::json{{"cases", {c}}}.dump();
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty folder under the system temp dir, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("vtp_json_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(path_))
      ++n;
    return n;
  }

 private:
  fs::path path_;
};

// --- round trips ---

std::vector<PredicateCase> sampleCases() {
  PredicateCase cc;
  cc.id = "cc";
  cc.kind = CaseKind::CircleCircle;
  cc.diskA = {{0.1, 0.2, 0.3}, normalized(Vec3{1, 2, 3}), 1.0 / 3.0};
  cc.diskB = {{-1e-9, 5e7, 2.5}, {0, 0, -1}, 0.0};
  cc.ball = {{1.0 / 7.0, -2, 3}, 0.125};
  cc.parent = Ball{{0, 0, 0}, 10};
  cc.focus = Vec3{0, 0, 9};

  PredicateCase pc;
  pc.id = "pc with spaces and \"quotes\"";
  pc.kind = CaseKind::PointCircle;
  pc.pointA = {0, 0, 2};
  pc.diskB = {{0, 0, 0}, {0.6, 0.8, 0}, 1.0};
  pc.ball = {{0, 0, 1}, 0.0};

  PredicateCase pp;
  pp.id = "pp";
  pp.kind = CaseKind::PointPoint;
  pp.pointA = {1, 1, 1};
  pp.pointB = {1, 1, 1};  // zero length
  pp.ball = {{1e9, -1e-300, 0}, 1e9};
  pp.parent = Ball{{1, 1, 1}, 2};

  PredicateCase sf;
  sf.id = "sf";
  sf.kind = CaseKind::SegmentFrustum;
  sf.pointA = {-10, 0, 10};
  sf.pointB = {20, 0, 10};
  sf.focus = Vec3{0, 0, 0};
  sf.balls = {{{0, 0, 5}, 3}, {{3, 0, 4}, 3}};
  return {cc, pc, pp, sf};
}

TEST(PredicateJson, RoundTripOfEveryKind) {
  const auto cases = sampleCases();
  const auto back = parsePredicateCases(toJson(cases));
  ASSERT_EQ(back.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i)
    expectCaseEq(back[i], cases[i]);
}

TEST(PredicateJson, RoundTripIsStableText) {
  // Unit normals that normalize exactly: the text is a fixed point.
  std::vector<PredicateCase> cases = sampleCases();
  cases[0].diskA.normal = {1, 0, 0};
  const std::string once = toJson(cases);
  EXPECT_EQ(toJson(parsePredicateCases(once)), once);
}

TEST(PredicateJson, RoundTripOfRandomCases) {
  std::vector<PredicateCase> cases;
  for (std::uint64_t s = 0; s < 300; ++s)
    cases.push_back(randomCase(1000 + s));
  for (std::uint64_t s = 0; s < 50; ++s) {
    cases.push_back(randomCase(5000 + s, CaseKind::SegmentFrustum));
  }
  const auto back = parsePredicateCases(toJson(cases));
  ASSERT_EQ(back.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i)
    expectCaseEq(back[i], cases[i]);
}

TEST(PredicateJson, EmptyCaseList) {
  EXPECT_TRUE(parsePredicateCases(R"({"cases": []})").empty());
  EXPECT_EQ(parsePredicateCases(toJson(std::vector<PredicateCase>{})).size(), 0u);
}

TEST(PredicateJson, NormalIsNormalized) {
  // (0, 0, 2) -> (0, 0, 1); (3, 4, 0) -> (0.6, 0.8, 0); a tiny (1e-200, 0, 0), whose
  // squared length underflows, -> (1, 0, 0).
  auto c =
      parsePredicateCases(ccCase({{"a", {{"normal", {0, 0, 2}}}}, {"b", {{"normal", {3, 4, 0}}}}}));
  ASSERT_EQ(c.size(), 1u);
  expectVecEq(c[0].diskA.normal, {0, 0, 1}, 1e-15);
  expectVecEq(c[0].diskB.normal, {0.6, 0.8, 0}, 1e-15);
  c = parsePredicateCases(ccCase({{"a", {{"normal", {1e-200, 0, 0}}}}}));
  expectVecEq(c[0].diskA.normal, {1, 0, 0}, 1e-15);
  // A huge (1e200, 1e200, 0), whose squared length overflows: (1, 1, 0)/sqrt(2).
  c = parsePredicateCases(ccCase({{"a", {{"normal", {1e200, 1e200, 0}}}}}));
  expectVecEq(c[0].diskA.normal, {std::sqrt(0.5), std::sqrt(0.5), 0}, 1e-15);
}

TEST(PredicateJson, OptionalFields) {
  const auto c = parsePredicateCases(ccCase());
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FALSE(c[0].parent.has_value());
  EXPECT_FALSE(c[0].focus.has_value());
  // A missing id is replaced by the case's index.
  const auto noId = parsePredicateCases(ccCase({{"id", nullptr}}));
  EXPECT_EQ(noId[0].id, "0");
}

// --- malformed input ---

TEST(PredicateJsonErrors, MalformedJson) {
  expectInputError("{", {"malformed JSON"});
  expectInputError(R"({"cases": [}])", {"malformed JSON"});
  expectInputError("", {"malformed JSON"});
  // NaN and infinity are not JSON numbers.
  expectInputError(R"({"cases": [{"id": "a", "kind": "point-point", "a": {"point": [NaN, 0, 0]},
                      "b": {"point": [0, 0, 0]}, "ball": {"center": [0, 0, 0], "radius": 1}}]})",
                   {"malformed JSON"});
  expectInputError(R"({"cases": [{"id": "a", "kind": "point-point", "a": {"point": [Infinity, 0,
                      0]}, "b": {"point": [0, 0, 0]}, "ball": {"center": [0, 0, 0], "radius": 1}}]})",
                   {"malformed JSON"});
}

// Deep nesting is refused before the parser builds it: 50 MB of "[" took 3.7 GB and 17 s
// (the fourth hostile campaign); a depth of 256 is 64 times what the files use.
TEST(PredicateJsonErrors, NestingDeeperThanTheLimitIsRefusedByPlace) {
  const std::string deep =
      "{\"cases\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  for (int parser = 0; parser < 2; ++parser) {
    try {
      if (parser == 0)
        parsePredicateCases(deep);
      else
        parseScenario(deep, "", "deep");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 256 levels (at line 1, column 266)"),
                std::string::npos)
          << e.what();
    }
  }
  // 256 levels, and brackets inside strings, are no problem for the scan.
  std::string ok = std::string(255, '[') + "\"[[[[\"" + std::string(255, ']');
  EXPECT_FALSE(jsonNestedTooDeep(ok).has_value());
  EXPECT_FALSE(jsonNestedTooDeep("[" + ok + "]").has_value());
  EXPECT_TRUE(jsonNestedTooDeep("[[" + ok + "]]").has_value());
}

TEST(PredicateJsonErrors, WrongTopLevel) {
  expectInputError("[]", {"\"cases\""});
  expectInputError(R"({"case": []})", {"\"cases\""});
  expectInputError(R"({"cases": {}})", {"\"cases\""});
  expectInputError(R"({"cases": [3]})", {"#0"});
}

TEST(PredicateJsonErrors, MissingFieldNamesCaseAndField) {
  expectInputError(ccCase({{"ball", {{"radius", nullptr}}}}),
                   {"case \"a\"", "field \"ball.radius\"", "missing"});
  expectInputError(ccCase({{"ball", nullptr}}), {"case \"a\"", "field \"ball\"", "missing"});
  expectInputError(ccCase({{"kind", nullptr}}), {"case \"a\"", "field \"kind\"", "missing"});
  expectInputError(ccCase({{"a", nullptr}}), {"case \"a\"", "field \"a\"", "missing"});
  expectInputError(ccCase({{"b", {{"normal", nullptr}}}}),
                   {"case \"a\"", "field \"b.normal\"", "missing"});
  expectInputError(ccCase({{"a", {{"center", nullptr}}}}),
                   {"case \"a\"", "field \"a.center\"", "missing"});
}

TEST(PredicateJsonErrors, ErrorNamesTheRightCase) {
  // The second case is broken: the message names it (id "b", index 1).
  nlohmann::json good = nlohmann::json::parse(ccCase())["cases"][0];
  nlohmann::json bad = good;
  bad["id"] = "b";
  bad["ball"].erase("center");
  const std::string text = nlohmann::json{{"cases", {good, bad}}}.dump();
  expectInputError(text, {"case \"b\"", "#1", "field \"ball.center\""});
}

// An id is a string and names one case (the sixth campaign: a number, null or an array was
// replaced by the index in silence, and two cases could share an id).
TEST(PredicateJsonErrors, AnIdIsAStringThatNamesOneCase) {
  nlohmann::json good = nlohmann::json::parse(ccCase())["cases"][0];
  for (const nlohmann::json& id : {nlohmann::json(7), nlohmann::json(nullptr),
                                   nlohmann::json::array({1}), nlohmann::json::object()}) {
    nlohmann::json bad = good;
    bad["id"] = id;
    expectInputError(nlohmann::json{{"cases", {bad}}}.dump(),
                     {"field \"id\"", "expected a string"});
  }
  nlohmann::json twin = good;
  expectInputError(nlohmann::json{{"cases", {good, twin}}}.dump(),
                   {"#1", "field \"id\"", "another case before it has the id"});
}

TEST(PredicateJsonErrors, StringsInNumericFields) {
  expectInputError(ccCase({{"ball", {{"radius", "1.0"}}}}),
                   {"field \"ball.radius\"", "expected a number"});
  expectInputError(ccCase({{"ball", {{"center", {"0", 0, 0}}}}}), {"field \"ball.center[0]\""});
  expectInputError(ccCase({{"a", {{"normal", {0, 0, true}}}}}), {"field \"a.normal[2]\""});
  expectInputError(ccCase({{"ball", {{"center", {0, 0}}}}}),
                   {"field \"ball.center\"", "array of 3"});
  expectInputError(ccCase({{"ball", {{"center", {0, 0, 0, 0}}}}}), {"field \"ball.center\""});
  expectInputError(ccCase({{"ball", {{"center", "origin"}}}}), {"field \"ball.center\""});
  expectInputError(ccCase({{"kind", 3}}), {"field \"kind\"", "expected a string"});
}

// Coordinates and radii up to the documented limit 1e9 are read exactly; beyond it, and
// subnormal numbers anywhere, are refused naming the field (issue 12: a ball centre at
// 1e155 gave "gap 0" with "intersects: false"; subnormal normals changed verdicts).
TEST(PredicateJsonErrors, NumbersWithinTheLimitsAreReadAndOthersRefused) {
  const auto c =
      parsePredicateCases(ccCase({{"ball", {{"center", {1e9, -1e9, 2.3e-308}}, {"radius", 1e9}}}}));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].ball.radius, 1e9);
  EXPECT_EQ(c[0].ball.center.y, -1e9);
  EXPECT_EQ(c[0].ball.center.z, 2.3e-308);
  expectInputError(ccCase({{"ball", {{"center", {1e155, 0, 0}}}}}),
                   {"field \"ball.center[0]\"", "limit of 1e9"});
  expectInputError(ccCase({{"ball", {{"radius", 18446744073709551615ULL}}}}),
                   {"field \"ball.radius\"", "limit of 1e9"});
  expectInputError(ccCase({{"a", {{"normal", {4.9e-324, 0, 1e-310}}}}}),
                   {"field \"a.normal[0]\"", "subnormal"});
  // Directions keep any normal magnitude: they are scaled, then normalised.
  const auto n = parsePredicateCases(ccCase({{"a", {{"normal", {1e300, 0, 0}}}}}));
  EXPECT_EQ(n[0].diskA.normal.x, 1.0);
}

TEST(PredicateJsonErrors, NumbersBeyondDoubleRangeAreRefused) {
  // 1e309 is valid JSON grammar but overflows a double: an InputError, not a crash or an
  // infinite radius.
  const std::string text =
      R"({"cases": [{"id": "a", "kind": "circle-circle",
          "a": {"center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1},
          "b": {"center": [0, 0, 2], "normal": [0, 0, 1], "radius": 1},
          "ball": {"center": [2, 0, 1], "radius": 1e309}}]})";
  expectInputError(text, {});
}

TEST(PredicateJsonErrors, NegativeRadius) {
  expectInputError(ccCase({{"a", {{"radius", -1}}}}),
                   {"case \"a\"", "field \"a.radius\"", "non-negative"});
  expectInputError(ccCase({{"ball", {{"radius", -1e-300}}}}), {"field \"ball.radius\""});
  expectInputError(ccCase({{"parent", {{"center", {0, 0, 0}}, {"radius", -2}}}}),
                   {"field \"parent.radius\""});
  // Zero is fine (a point).
  EXPECT_EQ(parsePredicateCases(ccCase({{"ball", {{"radius", 0}}}}))[0].ball.radius, 0.0);
}

TEST(PredicateJsonErrors, ZeroNormal) {
  expectInputError(ccCase({{"b", {{"normal", {0, 0, 0}}}}}),
                   {"case \"a\"", "field \"b.normal\"", "zero"});
}

TEST(PredicateJsonErrors, UnknownKind) {
  expectInputError(ccCase({{"kind", "circle-square"}}),
                   {"case \"a\"", "field \"kind\"", "circle-square"});
  expectInputError(ccCase({{"kind", "Circle-Circle"}}), {"field \"kind\""});
}

TEST(PredicateJsonErrors, KindSpecificFields) {
  // point-circle needs a point for a, a disk for b.
  expectInputError(ccCase({{"kind", "point-circle"}}), {"field \"a.point\"", "missing"});
  // segment-frustum needs a focus and balls.
  const std::string sf = R"({"cases": [{"id": "s", "kind": "segment-frustum",
      "a": {"point": [0, 0, 0]}, "b": {"point": [1, 0, 0]}, "balls": []}]})";
  expectInputError(sf, {"case \"s\"", "field \"focus\"", "missing"});
  const std::string sfBalls = R"({"cases": [{"id": "s", "kind": "segment-frustum",
      "a": {"point": [0, 0, 0]}, "b": {"point": [1, 0, 0]}, "focus": [0, 0, 5],
      "balls": [{"center": [0, 0, 2], "radius": 1}, {"center": [0, 0, 2], "radius": -1}]}]})";
  expectInputError(sfBalls, {"field \"balls[1].radius\""});
  const std::string sfNotArray = R"({"cases": [{"id": "s", "kind": "segment-frustum",
      "a": {"point": [0, 0, 0]}, "b": {"point": [1, 0, 0]}, "focus": [0, 0, 5], "balls": 3}]})";
  expectInputError(sfNotArray, {"field \"balls\""});
}

// --- results, files ---

TEST(PredicateJson, ResultsAreJson) {
  const auto cases = sampleCases();
  std::vector<PredicateResult> results;
  for (const auto& c : cases)
    results.push_back(evaluate(c));
  const auto j = nlohmann::json::parse(toJson(results));
  ASSERT_EQ(j["results"].size(), cases.size());
  EXPECT_EQ(j["results"][0]["id"], "cc");
  EXPECT_EQ(j["results"][0]["kind"], "circle-circle");
  EXPECT_TRUE(j["results"][0].contains("thesis"));
  EXPECT_TRUE(j["results"][0]["sphere"].is_object());  // the case has a parent
  EXPECT_FALSE(j["results"][1].contains("sphere"));    // this one has none
  // The segment-frustum case of the shadow tests: covered 11/12.
  EXPECT_NEAR(j["results"][3]["fraction"].get<double>(), 11.0 / 12.0, 1e-9);
}

TEST(PredicateJsonFiles, ReadBackAndErrorsNameThePath) {
  TempDir dir;
  const fs::path file = dir.path() / "cases.json";
  writeFileAtomically(file.string(), toJson(sampleCases()));
  const auto back = readPredicateCases(file.string());
  ASSERT_EQ(back.size(), 4u);
  expectCaseEq(back[3], sampleCases()[3]);

  const std::string missing = (dir.path() / "nope.json").string();
  try {
    readPredicateCases(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const fs::path broken = dir.path() / "broken.json";
  writeFileAtomically(broken.string(), ccCase({{"ball", {{"radius", -1}}}}));
  try {
    readPredicateCases(broken.string());
    ADD_FAILURE() << "no error for a broken file";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(broken.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("field \"ball.radius\""), std::string::npos) << msg;
  }
}

TEST(WriteFileAtomically, WritesAndReplaces) {
  TempDir dir;
  const fs::path file = dir.path() / "out.json";
  writeFileAtomically(file.string(), "first version, rather long\n");
  EXPECT_EQ(readAll(file), "first version, rather long\n");
  writeFileAtomically(file.string(), "second\n");
  EXPECT_EQ(readAll(file), "second\n");  // replaced, not appended or overlaid
  writeFileAtomically(file.string(), "");
  EXPECT_EQ(readAll(file), "");
  EXPECT_EQ(dir.entries(), 1);  // no temporary file left behind
}

TEST(WriteFileAtomically, RefusesAMissingFolder) {
  TempDir dir;
  const fs::path file = dir.path() / "no" / "such" / "folder" / "out.json";
  EXPECT_THROW(writeFileAtomically(file.string(), "x"), InputError);
  EXPECT_FALSE(fs::exists(file));
  // A regular file where the folder should be.
  const fs::path notDir = dir.path() / "plain";
  writeFileAtomically(notDir.string(), "plain file\n");
  try {
    writeFileAtomically((notDir / "out.json").string(), "x");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((notDir / "out.json").string()), std::string::npos);
  }
  EXPECT_EQ(readAll(notDir), "plain file\n");
}

TEST(WriteFileAtomically, RefusesAnUnwritableFolderWithoutTouchingTheOldFile) {
  TempDir dir;
  const fs::path file = dir.path() / "out.json";
  writeFileAtomically(file.string(), "old content\n");
  ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
  // Root (and CAP_DAC_OVERRIDE) ignores folder permissions: then this cannot be tested.
  if (::access(dir.path().c_str(), W_OK) == 0) {
    GTEST_SKIP() << "running with permission override (root): the folder stays writable";
  }
  try {
    writeFileAtomically(file.string(), "new content\n");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(readAll(file), "old content\n");
  EXPECT_EQ(dir.entries(), 1);
}

TEST(WriteFileAtomically, RefusesWhenTheTargetIsAFolder) {
  // rename() onto a non-empty folder fails: the folder and its content stay, no temp left.
  TempDir dir;
  const fs::path target = dir.path() / "target";
  fs::create_directories(target);
  writeFileAtomically((target / "inner.txt").string(), "inner\n");
  EXPECT_THROW(writeFileAtomically(target.string(), "x"), InputError);
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(readAll(target / "inner.txt"), "inner\n");
  EXPECT_EQ(dir.entries(), 1);
}

// The fourth hostile campaign: a link planted at the temporary file's name made the roadmap
// land in the link's target; now the temporary file is created exclusively, never through
// a link, and another name is taken.
TEST(WriteFileAtomically, APlantedLinkAtTheTemporaryNameIsLeftAlone) {
  TempDir dir;
  const fs::path victim = dir.path() / "victim.txt", out = dir.path() / "out.json";
  writeFileAtomically(victim.string(), "VICTIM\n");
  const fs::path planted = dir.path() / (".out.json.tmp" + std::to_string(::getpid()));
  fs::create_symlink(victim, planted);
  const fs::path hard = dir.path() / (".out.json.tmp" + std::to_string(::getpid()) + "-1");
  fs::create_hard_link(victim, hard);
  writeFileAtomically(out.string(), "the output\n");
  EXPECT_EQ(readAll(victim), "VICTIM\n");
  EXPECT_EQ(readAll(out), "the output\n");
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_TRUE(fs::is_symlink(planted));
}

// An output that is a link writes its target and keeps the link (it was replaced by a
// regular file, the target left stale); a link or a path into /dev or /proc is refused
// (/dev/stdout, a link to /proc/self/fd/1, became a regular file for every program).
TEST(WriteFileAtomically, ALinkWritesItsTargetAndSystemFilesAreRefused) {
  TempDir dir;
  const fs::path target = dir.path() / "important.txt", link = dir.path() / "link.json";
  writeFileAtomically(target.string(), "old\n");
  fs::create_symlink("important.txt", link);  // relative, as `ln -s` makes it
  writeFileAtomically(link.string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(readAll(target), "new\n");
  const fs::path toStdout = dir.path() / "stdout.json";
  fs::create_symlink("/dev/stdout", toStdout);
  for (const std::string& path :
       {std::string("/dev/stdout"), std::string("/proc/self/fd/1"), toStdout.string()}) {
    try {
      writeFileAtomically(path, "x");
      ADD_FAILURE() << "wrote " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a device or a process's file"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(requireOutputPath(path, "--out"), InputError) << path;
  }
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

// A file replaced keeps its permissions (a private 0600 roadmap became 0644).
TEST(WriteFileAtomically, AReplacedFileKeepsItsPermissions) {
  TempDir dir;
  const fs::path file = dir.path() / "private.json";
  writeFileAtomically(file.string(), "old\n");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  writeFileAtomically(file.string(), "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

// A legal name of 250 bytes is written (its temporary name, "." + name + ".tmp" + pid, was
// longer than a folder allows); one of 256 bytes is refused by requireOutputPath, before
// any work.
TEST(WriteFileAtomically, LongNamesWithinTheLimitAreWritten) {
  TempDir dir;
  const fs::path file = dir.path() / std::string(250, 'a');
  writeFileAtomically(file.string(), "long\n");
  EXPECT_EQ(readAll(file), "long\n");
  EXPECT_EQ(dir.entries(), 1);
  try {
    requireOutputPath((dir.path() / std::string(256, 'b')).string(), "--out");
    ADD_FAILURE() << "a 256-byte name accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("longer than 255 bytes"), std::string::npos) << e.what();
  }
  std::string deep = dir.path().string();
  while (deep.size() < 5000)
    deep += "/" + std::string(200, 'c');
  try {
    requireOutputPath(deep + "/out.json", "--out");
    ADD_FAILURE() << "a 5000-byte path accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("longer than the 4095 a path holds"), std::string::npos)
        << e.what();
  }
}

// SIGTERM while a file is being written: the process ends as the signal says, and no
// temporary file is left (a stopped build left 15 MB of ".office.vtpmap.tmp4572").
TEST(WriteFileAtomically, ATerminatingSignalLeavesNoTemporaryFile) {
  TempDir dir;
  const fs::path file = dir.path() / "out.bin";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile f(file.string());
    const std::string chunk(4096, 'x');
    f.write(chunk.data(), chunk.size());
    ::raise(SIGTERM);  // as `kill -TERM` would, mid-write
    ::_exit(0);        // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  EXPECT_EQ(dir.entries(), 0);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A JSON number below double range is read as 0 by nlohmann without a word (alpha 1e-400
// became 0; campaign 3): the readers refuse it by line and column first.
TEST(JsonNumbers, AnUnderflowIsFoundByLineAndColumnOutsideStrings) {
  EXPECT_EQ(jsonNumberOutOfRange(R"({"a": 1e-300, "b": 0e-999, "c": 4.9e-324})"), std::nullopt);
  EXPECT_EQ(jsonNumberOutOfRange(R"({"a": "1e-400 inside a string \" 1e-400"})"), std::nullopt);
  const auto u = jsonNumberOutOfRange("{\n  \"alpha\": -2.5E-400}");
  ASSERT_TRUE(u);
  EXPECT_NE(u->find("the number -2.5E-400 at line 2, column 12"), std::string::npos) << *u;
  try {
    parsePredicateCases(R"({"cases": [{"id": "a", "kind": "point-point", "p": [1e-999, 0, 0]}]})");
    ADD_FAILURE() << "1e-999 read as 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the number 1e-999"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtp
