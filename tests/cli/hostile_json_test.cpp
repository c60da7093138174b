// JSON texts are read as written (the eighth hostile campaign): a long array of objects is
// read in linear time (the duplicate-key parse rescanned an array after each object: three
// million empty obstacles, 9 MB, ran past 120 s), a NUL byte or a \u0000 in a string is
// refused where it stands (nlohmann stops at a NUL: an obstacle written after "}\0" was
// dropped and the plan said ok; a message quoting "hull\u0000" ended at the NUL), and a
// case file's unknown fields are refused (a typo "parnet" took a verdict away).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_vtp.h"

namespace vtp::test {
namespace {

nlohmann::json mazeSmall() {
  return nlohmann::json::parse(readText(std::string(VTP_SCENARIOS_DIR) + "/maze-small.json"));
}

// Three million empty objects (9 MB, far below the 256 MiB input limit): quadratic, that
// is past runVtp's 300 s limit (exit 124: the campaign's 1 million took 149 s, 3 million ran
// past 120 s unfinished); linear, about a second.
TEST(HostileJson, MillionsOfObjectsInOneArrayAreReadInLinearTime) {
  const std::string dir = freshTempDir("hostile_json_many");
  auto emptyObjects = [](int n) {
    std::string a = "[{}";
    for (int i = 1; i < n; ++i)
      a += ",{}";
    return a + "]";
  };
  const std::string many = emptyObjects(3000000);
  std::string scenario = mazeSmall().dump();
  scenario.insert(scenario.size() - 1, ",\"obstacles\":" + many);
  writeText(dir + "/many.json", scenario);
  expectRefused(runVtp({"plan", dir + "/many.json", "--cache", dir + "/m.vtpmap"}),
                {"field \"obstacles[0].center\": missing"}, "a million empty obstacles");
  writeText(dir + "/cases.json", "{\"cases\":" + many + "}");
  expectRefused(runVtp({"predicate", dir + "/cases.json"}), {"field \"kind\": missing"},
                "a million empty cases");
  // A glTF file's JSON goes through the same parse (its checks run before assimp).
  writeText(dir + "/nodes.gltf",
            "{\"asset\":{\"version\":\"2.0\"},\"nodes\":" + emptyObjects(1000000) + "}");
  const ProcessResult g = runVtp({"build", dir + "/nodes.gltf", "--out", dir + "/g.vtpmap"});
  EXPECT_EQ(g.exitCode, 2) << g.err;
  EXPECT_NE(g.err.find("nodes.gltf"), std::string::npos) << g.err;
}

TEST(HostileJson, ANulIsRefusedWhereItStands) {
  const std::string dir = freshTempDir("hostile_json_nul");
  // An obstacle on the start, after a NUL: it was dropped, and the plan went round nothing.
  nlohmann::json j = mazeSmall();
  const std::string head = j.dump(1);
  j["obstacles"] = {{{"center", j["start"]}, {"radius", 0.5}}};
  const std::string tail = j.dump(1);
  writeText(dir + "/nul.json", head.substr(0, head.size() - 2) + "\n}" + '\0' + tail);
  expectRefused(runVtp({"plan", dir + "/nul.json", "--cache", dir + "/m.vtpmap"}),
                {"a NUL byte at line"}, "a NUL byte after the document");
  nlohmann::json s = mazeSmall();
  s["strategy"] = std::string("hull") + '\0' + "x";
  writeText(dir + "/escaped.json", s.dump(1));  // dump writes it as \u0000
  ASSERT_NE(readText(dir + "/escaped.json").find("\\u0000"), std::string::npos);
  expectRefused(runVtp({"plan", dir + "/escaped.json", "--cache", dir + "/m.vtpmap"}),
                {"a NUL (\\u0000) in a string or key at line"}, "a NUL in the strategy's name");
  writeText(dir + "/cases.json",
            std::string(R"({"cases": [{"kind": "point-point", "a": {"point": [0, 0, 0]},)") +
                R"( "b": {"point": [1, 0, 0]}, "ball": {"center": [5, 5, 5], "radius": 1}}]})" +
                '\0' + "garbage");
  expectRefused(runVtp({"predicate", dir + "/cases.json"}), {"a NUL byte at line 1"},
                "a case file with a NUL");
}

TEST(HostileJson, ACaseFilesUnknownFieldsAreRefused) {
  const std::string dir = freshTempDir("hostile_json_fields");
  const std::string point = R"({"kind": "point-circle", "a": {"point": [0, 0, 0]},
      "b": {"center": [2, 0, 0], "normal": [1, 0, 0], "radius": 0.5},
      "ball": {"center": [1, 0.2, 0], "radius": 0.1}, )";
  struct Case {
    const char* name;
    std::string body;
    const char* expected;
  };
  for (const Case& c : {
           Case{"parnet",
                std::string(R"({"cases": [)") + point +
                    R"("parnet": {"center": [1, 0, 0], "radius": 2}}]})",
                "field \"parnet\": unknown field (known: id, kind, description, expect, a, b, "
                "ball, parent, focus)"},
           Case{"casse", std::string(R"({"cases": [], "casse": []})"),
                "field \"casse\": unknown (a case file holds \"cases\" only)"},
           Case{"ball.centre",
                std::string(R"({"cases": [)") + point.substr(0, point.find("\"ball\"")) +
                    R"("ball": {"centre": [1, 0, 0], "center": [1, 0, 0], "radius": 0.1}}]})",
                "field \"ball.centre\": unknown field (known: center, radius)"},
       }) {
    writeText(dir + "/c.json", c.body);
    expectRefused(runVtp({"predicate", dir + "/c.json"}), {c.expected}, c.name);
  }
  // The shipped examples still read.
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(VTP_DATASETS_DIR) + "/predicate")) {
    const ProcessResult r = runVtp({"predicate", e.path().string()});
    EXPECT_EQ(r.exitCode, 0) << e.path() << ": " << r.err;
  }
}

// A scenario that names another scenario as its scene's file: said so (it was "broken file:
// it is truncated, or its counts or indices are wrong").
TEST(HostileJson, AScenarioNamedAsAMeshIsToldWhatItIs) {
  const std::string dir = freshTempDir("hostile_json_scene");
  writeText(dir + "/inner.json", mazeSmall().dump(1));
  nlohmann::json outer = mazeSmall();
  outer["scene"] = {{"file", "inner.json"}};
  writeText(dir + "/outer.json", outer.dump(1));
  expectRefused(runVtp({"plan", dir + "/outer.json"}), {"the file is a vtp scenario, not a mesh"},
                "a scenario as a scene");
}

// A scenario where predicate cases are meant says what the file is (it said: expected an
// object with an array "cases"; the twelfth hostile campaign).
TEST(HostileJson, AScenarioGivenAsPredicateCasesIsToldWhatItIs) {
  const ProcessResult r = runVtp({"predicate", VTP_SCENARIOS_DIR "/maze-small.json"});
  expectRefused(r, {"maze-small.json", "this is a scenario", "not a file of predicate cases"},
                "a scenario as cases");
}

}  // namespace
}  // namespace vtp::test
