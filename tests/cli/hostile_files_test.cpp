// The ninth hostile campaign (file safety): a file the user made while vtp built its own is
// kept, and a file-size limit is an error, not a signal death with a temporary file left.
// Each test fails on the vtp before the fix (VTP_TEST_CLI_EXE=old vtp).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "run_vtp.h"

namespace vtp::test {
namespace {

namespace fs = std::filesystem;

// The temporary files of an atomic write left in dir (".NAME.tmpPID").
int temporaryFiles(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) ++n;
  return n;
}

// A scenario's roadmap.file that appears while `vtp plan` builds it (the user's own
// `vtp build` finished first) is the user's: it was renamed over. The race is made by
// writing the file a second after the plan started; whatever the timing, the file must end
// as the user wrote it, and a plan that went on says why its roadmap was not written.
TEST(HostileFiles, ARoadmapFileThatAppearsDuringTheBuildIsKept) {
  const std::string dir = freshTempDir("hostile_files_race");
  // The default maze (about 10 s to build) with its roadmap in a file that does not exist.
  nlohmann::json j = nlohmann::json::parse(readText(VTP_SCENARIOS_DIR "/maze.json"));
  j["roadmap"] = {{"file", "mine.vtpmap"}};
  const std::string scenario = dir + "/maze.json";
  writeText(scenario, j.dump(1));
  ProcessResult plan;
  std::thread run([&] { plan = runVtp({"plan", scenario}); });
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::string mine = "my own notes, not a roadmap\n";
  writeText(dir + "/mine.vtpmap", mine);
  run.join();
  const std::string after = readText(dir + "/mine.vtpmap");
  EXPECT_TRUE(after == mine) << "the user's file was replaced by " << after.size()
                             << " bytes; exit " << plan.exitCode << ": " << plan.err;
  // (Exit 2 only if the plan started after the file was written: then it refused it.)
  if (plan.exitCode == 0) {
    EXPECT_NE(plan.err.find("appeared while this run built it: it is left as it is"),
              std::string::npos)
        << plan.err;
  } else {
    EXPECT_EQ(plan.exitCode, 2) << plan.err;
  }
  EXPECT_EQ(temporaryFiles(dir), 0);
}

// Past a file-size limit (ulimit -f) the write is refused with its reason and leaves no
// temporary file (SIGXFSZ ended vtp, exit 153, with ".f.vtpmap.tmpPID" left).
TEST(HostileFiles, AFileSizeLimitIsAnErrorAndLeavesNoTemporaryFile) {
  const std::string dir = freshTempDir("hostile_files_ulimit");
  const ProcessResult r =
      runVtpPrefixed("sh -c 'ulimit -f 64; exec \"$0\" \"$@\"' ",
                     {"build", VTP_SCENARIOS_DIR "/maze-small.json", "--out", dir + "/f.vtpmap"});
  expectRefused(r, {"cannot write", "f.vtpmap", "File too large"}, "ulimit -f 64");
  EXPECT_FALSE(fs::exists(dir + "/f.vtpmap"));
  EXPECT_EQ(temporaryFiles(dir), 0);
}

// Messages that named the wrong limit or hid the difference they were about: alpha 1.5e9
// was "beyond the limit of 1e9" (the coordinates'; alpha's is 1e6), and a cache built for
// camera radius 0.3 rebuilt for 0.30000000000000004 said "0.3 ... the scenario's is 0.3".
TEST(HostileFiles, MessagesNameTheLimitAndTheDifference) {
  const std::string dir = freshTempDir("hostile_files_messages");
  nlohmann::json j = nlohmann::json::parse(readText(VTP_SCENARIOS_DIR "/maze-small.json"));
  j["alpha"] = 1.5e9;
  writeText(dir + "/alpha.json", j.dump(1));
  expectRefused(runVtp({"plan", dir + "/alpha.json"}), {"\"alpha\"", "above the limit of 1e6"},
                "alpha 1.5e9");
  j.erase("alpha");
  const std::string cache = dir + "/c.vtpmap";
  writeText(dir + "/rc.json", j.dump(1));
  ASSERT_EQ(runVtp({"plan", dir + "/rc.json", "--cache", cache}).exitCode, 0);
  j["camera_radius"] = j["camera_radius"].get<double>() + 5.551115123125783e-17;
  ASSERT_NE(j["camera_radius"].get<double>(), 0.3);
  writeText(dir + "/rc.json", j.dump(1));
  const ProcessResult r = runVtp({"plan", dir + "/rc.json", "--cache", cache});
  EXPECT_NE(r.err.find("the scenario's camera radius is 0.30000000000000004"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace vtp::test
