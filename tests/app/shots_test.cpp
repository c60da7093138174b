// Screenshot suites: the manifest's reader names the shot and the field of every mistake;
// `vtp-studio --shots` renders every shot in one process, a failing shot does not stop
// the others and leaves no old output behind, and a shot's camera is its own.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <tuple>
#include <utility>

#include "headless.h"
#include "shot_manifest.h"
#include "vtp/io/image_compare.h"
#include "vtp/io/screenshot_text.h"
#include "vtp/support/input_error.h"

namespace vtp::studio {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vtp_shots_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A file's bytes (empty when it cannot be read).
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string write(const fs::path& dir, const std::string& body) {
  const std::string p = (dir / "shots.json").string();
  std::ofstream(p) << body;
  return p;
}

std::string refusal(const std::string& manifestBody) {
  const fs::path d = tempDir("refusal");
  try {
    readShotManifest(write(d, manifestBody));
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ShotManifest, ReadsEveryFieldAndResolvesPathsAgainstItsFolder) {
  const fs::path d = tempDir("read");
  const auto shots = readShotManifest(write(d, R"({"shots": [
    {"name": "a", "scenario": "sub/x.json"},
    {"name": "b-2.v", "scenario": "/abs/y.json", "stage": "cones", "step": 3, "size": [400, 300],
     "compare": "sphere:0.5", "bound": 2, "description": "d",
     "camera": {"position": [1, 2, 3], "focal_point": [0, 0, 0], "up": [0, 0, 1]}}]})"));
  ASSERT_EQ(shots.size(), 2u);
  EXPECT_EQ(shots[0].scenario, (d / "sub/x.json").string());
  EXPECT_EQ(shots[0].stage, "predicate");
  EXPECT_EQ(shots[0].width, 800);
  EXPECT_EQ(shots[1].scenario, "/abs/y.json");
  EXPECT_EQ(shots[1].step, 3);
  EXPECT_EQ(shots[1].height, 300);
  EXPECT_TRUE(shots[1].compare);
  EXPECT_EQ(shots[1].compareStrategy, Strategy::Sphere);
  EXPECT_EQ(shots[1].compareAlpha, 0.5);
  EXPECT_EQ(shots[1].bound, 2.0);
  ASSERT_TRUE(shots[1].camera);
  EXPECT_EQ(shots[1].camera->up.z, 1.0);
}

TEST(ShotManifest, MistakesAreNamedByShotAndField) {
  struct Case {
    const char* body;
    const char* expected;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"{", "malformed JSON"},
           {R"({"shots": []})", "no shots"},
           // The eighth hostile campaign: a key twice (the last won in silence), another
           // top-level key, a NUL byte (the rest dropped).
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "spheres", "stage": "camera"}]})",
            "key \"stage\" twice in the same object (inside \"shots\")"},
           {R"({"shots": [{"name": "a", "scenario": "x"}], "shots": []})",
            "key \"shots\" twice in the same object"},
           {R"({"shots": [{"name": "a", "scenario": "x"}], "shot": []})",
            "field \"shot\": unknown (a manifest holds \"shots\" only)"},
           {R"({"shots": [{"scenario": "x"}]})", "shot #1: field \"name\": missing"},
           {R"({"shots": [{"name": "../x", "scenario": "x"}]})", "is not a file stem"},
           // Another shot's difference picture (compare-dir deleted it as a stale diff).
           {R"({"shots": [{"name": "x.diff", "scenario": "x"}]})",
            "ends in \".diff\", the name of another shot's difference picture"},
           {R"({"shots": [{"name": "a", "scenario": "x"}, {"name": "a", "scenario": "y"}]})",
            "shot \"a\": a second shot of this name"},
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "nope"}]})",
            "shot \"a\": field \"stage\": unknown stage \"nope\""},
           {R"({"shots": [{"name": "a", "scenario": "x", "size": [10, 10]}]})",
            "field \"size[0]\": expected an integer from 16"},
           {R"({"shots": [{"name": "a", "scenario": "x", "compare": "hull:0"}]})",
            "\"compare\" needs a plan stage"},
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "search", "compare": "zz"}]})",
            "unknown strategy \"zz\""},
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "graph",
                "camera": {"position": [1, 2], "focal_point": [0, 0, 0]}}]})",
            "field \"camera.position\": expected an array of 3 numbers"},
           {R"({"shots": [{"name": "a", "scenario": "x", "camera": {"position": [1, 2, 3],
                "focal_point": [0, 0, 0]}}]})",
            "\"camera\" is for the roadmap and plan stages"},
           {R"({"shots": [{"name": "a", "scenario": "x", "zoom": 2}]})", "field \"zoom\": unknown"},
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "graph",
                "camera": {"position": [1, 2, 3], "focal_point": [1, 2, 3]}}]})",
            "field \"camera.focal_point\": the same point as the position"},
           {R"({"shots": [{"name": "a", "scenario": "x", "stage": "graph",
                "camera": {"position": [1, 2, 3], "focal_point": [0, 0, 0], "up": [0, 0, 0]}}]})",
            "field \"camera.up\": zero vector"},
       }) {
    const std::string m = refusal(c.body);
    EXPECT_NE(m.find(c.expected), std::string::npos) << c.body << "\n -> " << m;
  }
  // A second shot after a NUL byte: nlohmann's parse stopped at the NUL and rendered one.
  const std::string nul = std::string(R"({"shots": [{"name": "a", "scenario": "x"}]})") + '\0' +
                          R"(, {"name": "b", "scenario": "y"}]})";
  const std::string m = refusal(nul);
  EXPECT_NE(m.find("a NUL byte at line 1, column 44: not JSON text"), std::string::npos) << m;
}

// Needs an X server (label gui).
TEST(Shots, EveryShotRendersInOneProcessAndAFailingShotLeavesNoOldOutput) {
  const fs::path d = tempDir("render");
  const fs::path out = d / "out";
  fs::create_directories(out);
  std::ofstream(out / "broken.png") << "an old output that must not survive";
  const std::string datasets = VTP_DATASETS_DIR;
  const std::string manifest = write(d, R"({"shots": [
    {"name": "case", "scenario": ")" + datasets +
                                            R"(/predicate/ball-in-region-2.json",
     "size": [320, 240]},
    {"name": "graph", "scenario": ")" + datasets +
                                            R"(/scenarios/maze-small.json",
     "stage": "graph", "step": 10, "size": [320, 240]},
    {"name": "graph_top", "scenario": ")" + datasets +
                                            R"(/scenarios/maze-small.json",
     "stage": "graph", "step": 10, "size": [320, 240],
     "camera": {"position": [0, 0, 40], "focal_point": [0, 0, 0], "up": [0, 1, 0]}},
    {"name": "broken", "scenario": ")" + datasets +
                                            R"(/scenarios/maze-small.json",
     "stage": "graph", "step": 99999999}]})");
  std::ostringstream log, err;
  EXPECT_EQ(runShots(manifest, out.string(), log, err), 2) << log.str() << err.str();
  EXPECT_NE(err.str().find("shot \"broken\""), std::string::npos) << err.str();
  EXPECT_NE(log.str().find("3 of 4 shots rendered"), std::string::npos) << log.str();
  EXPECT_FALSE(fs::exists(out / "broken.png"));
  for (const char* n : {"case", "graph", "graph_top"}) {
    EXPECT_TRUE(fs::exists(out / (std::string(n) + ".png"))) << n;
    EXPECT_TRUE(fs::exists(out / (std::string(n) + ".text.json"))) << n;
  }
  // The sidecar holds the case's verdict text; the shot's own camera changes the picture.
  const ScreenshotText text = readScreenshotText((out / "case.text.json").string());
  bool verdict = false;
  for (const auto& t : text.texts)
    verdict |= t.text.find("thesis     miss") != std::string::npos;
  EXPECT_TRUE(verdict);
  const ImageComparison c = compareImages(readPng((out / "graph_top.png").string()),
                                          readPng((out / "graph.png").string()));
  EXPECT_FALSE(c.passed) << "the camera of graph_top was not used";
}

// --steps FROM:TO:BY renders an image sequence numbered by step; each image is the same
// as a single screenshot of its step, and different steps differ.
TEST(Shots, AStepRangeIsAnImageSequence) {
  const fs::path d = tempDir("sequence");
  StudioOptions o;
  o.scenario = std::string(VTP_DATASETS_DIR) + "/predicate/ball-in-region-1.json";
  o.width = 320;
  o.height = 240;
  o.screenshot = (d / "seq.png").string();
  o.stepsFrom = 0;
  o.stepsTo = 8;
  o.stepsBy = 4;
  std::ostringstream err;
  ASSERT_EQ(runScreenshot(o, err), 0) << err.str();
  EXPECT_NE(err.str().find("3 images"), std::string::npos) << err.str();
  for (const char* n : {"seq_0000.png", "seq_0004.png", "seq_0008.png"})
    EXPECT_TRUE(fs::exists(d / n)) << n;
  EXPECT_FALSE(fs::exists(d / "seq_0002.png"));
  StudioOptions single = o;
  single.stepsFrom.reset();
  single.step = 4;
  single.screenshot = (d / "single.png").string();
  ASSERT_EQ(runScreenshot(single, err), 0) << err.str();
  const RgbImage four = readPng((d / "seq_0004.png").string());
  EXPECT_EQ(compareImages(four, readPng((d / "single.png").string())).score, 0.0);
  EXPECT_FALSE(compareImages(four, readPng((d / "seq_0000.png").string())).passed);
}

// --steps with --screenshot OUT.ogv: one video of the steps at --fps (the VideoWriter tests
// read such files back frame by frame); no frame image is left behind.
TEST(Shots, AStepRangeToAnOgvFileIsOneVideo) {
  const fs::path d = tempDir("video");
  StudioOptions o;
  o.scenario = std::string(VTP_DATASETS_DIR) + "/predicate/ball-in-region-1.json";
  o.width = 320;
  o.height = 240;
  o.screenshot = (d / "steps.ogv").string();
  o.stepsFrom = 0;
  o.stepsTo = 8;
  o.fps = 2;
  std::ostringstream err;
  ASSERT_EQ(runScreenshot(o, err), 0) << err.str();
  EXPECT_NE(err.str().find("9 frames at 2 per second"), std::string::npos) << err.str();
  std::ifstream in(o.screenshot, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), 64);
  EXPECT_EQ(head.substr(0, 4), "OggS");
  EXPECT_NE(head.find("theora"), std::string::npos);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().extension(), ".ogv") << e.path();
}

}  // namespace
}  // namespace vtp::studio

namespace vtp::studio {
namespace {

// --screenshot never writes over a pipe, a device or one of the run's inputs (issue 12's
// campaign: a PNG renamed over /dev/null replaced the device; the scenario's roadmap file, a
// cases file's name as the sidecar, an input named like a sequence image were overwritten):
// each is exit 2 with the option named, and the file keeps its kind and every byte.
TEST(Shots, AScreenshotNeverReplacesAPipeADeviceOrAnInput) {
  const fs::path d = tempDir("never_replaces");
  const auto run = [](StudioOptions o) {
    std::ostringstream err;
    const int code = runScreenshot(o, err);
    return std::make_pair(code, err.str());
  };
  StudioOptions o;
  o.scenario = std::string(VTP_DATASETS_DIR) + "/predicate/ball-in-region-1.json";
  o.width = 160;
  o.height = 120;
  // A named pipe (a device behaves the same; the tests do not touch /dev).
  const fs::path fifo = d / "out.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  o.screenshot = fifo.string();
  auto [code, err] = run(o);
  EXPECT_EQ(code, 2) << err;
  EXPECT_NE(err.find("--screenshot"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_FALSE(fs::exists(d / "out.png.text.json"));
  // The cases file named as the PNG's sidecar.
  const fs::path cases = d / "p.text.json";
  fs::copy_file(o.scenario, cases);
  const std::string casesBytes = read(cases);
  StudioOptions sidecar = o;
  sidecar.scenario = cases.string();
  sidecar.screenshot = (d / "p.png").string();
  std::tie(code, err) = run(sidecar);
  EXPECT_EQ(code, 2) << err;
  EXPECT_EQ(read(cases), casesBytes);
  // An input named like an image of the sequence.
  const fs::path seqInput = d / "seq_0004.json";
  fs::copy_file(o.scenario, seqInput);
  StudioOptions sequence = o;
  sequence.scenario = seqInput.string();
  sequence.screenshot = (d / "seq_0004.json").string();
  std::tie(code, err) = run(sequence);
  EXPECT_EQ(code, 2) << err;
  // A scenario's own roadmap file.
  const fs::path map = d / "own.vtpmap";
  { std::ofstream(map) << "VTPROADM not really"; }
  const fs::path scenario = d / "s.json";
  std::ofstream(scenario)
      << R"({"scene": {"generator": "maze", "seed": 1}, "roadmap": {"file": "own.vtpmap"},
    "camera_radius": 0.3, "focus": [7.65, 1.0, 7.65], "start": [1.65, 1.2, 1.65],
    "goal": [10.65, 1.2, 10.65]})";
  const std::string mapBytes = read(map);
  StudioOptions own = o;
  own.scenario = scenario.string();
  own.stage = "scene";
  own.screenshot = map.string();
  std::tie(code, err) = run(own);
  EXPECT_EQ(code, 2) << err;
  EXPECT_NE(err.find("is also an input"), std::string::npos) << err;
  EXPECT_EQ(read(map), mapBytes);
}

// --shots never deletes or overwrites an input: a scenario named like a shot's sidecar (the
// stale-output removal deleted it), the manifest named like one (a shot's text replaced
// it); every output is checked before the first shot, so nothing is written.
TEST(Shots, AShotNeverDeletesOrReplacesAnInput) {
  const fs::path d = tempDir("inputs");
  const std::string cases = std::string(VTP_DATASETS_DIR) + "/predicate/ball-in-region-1.json";
  fs::copy_file(cases, d / "ms2.text.json");
  const fs::path manifest = d / "manifest.json";
  std::ofstream(manifest) << R"({"shots": [{"name": "ok", "scenario": ")" << cases
                          << R"(", "size": [160, 120]},
    {"name": "ms2", "scenario": "ms2.text.json", "size": [160, 120]}]})";
  const std::string before = read(d / "ms2.text.json");
  std::ostringstream log, err;
  EXPECT_EQ(runShots(manifest.string(), d.string(), log, err), 2) << log.str() << err.str();
  EXPECT_NE(err.str().find("is also an input"), std::string::npos) << err.str();
  ASSERT_TRUE(fs::exists(d / "ms2.text.json"));
  EXPECT_EQ(read(d / "ms2.text.json"), before);
  EXPECT_FALSE(fs::exists(d / "ok.png")) << "a shot was rendered before the refusal";
  // The manifest itself named like a shot's sidecar.
  const fs::path selfNamed = d / "s.text.json";
  std::ofstream(selfNamed) << R"({"shots": [{"name": "s", "scenario": ")" << cases
                           << R"(", "size": [160, 120]}]})";
  const std::string manifestBytes = read(selfNamed);
  std::ostringstream log2, err2;
  EXPECT_EQ(runShots(selfNamed.string(), d.string(), log2, err2), 2) << err2.str();
  EXPECT_EQ(read(selfNamed), manifestBytes);
}

// A screenshot is written through an exclusive temporary file: a link planted at the old
// fixed temporary name ("OUT.png.tmp.png") is left alone, and so is the file it names.
TEST(Shots, APlantedLinkAtATemporaryNameWritesNothingThrough) {
  const fs::path d = tempDir("planted");
  std::ofstream(d / "victim.txt") << "keep me";
  fs::create_symlink(d / "victim.txt", d / "out.png.tmp.png");
  StudioOptions o;
  o.scenario = std::string(VTP_DATASETS_DIR) + "/predicate/ball-in-region-1.json";
  o.width = 160;
  o.height = 120;
  o.screenshot = (d / "out.png").string();
  std::ostringstream err;
  ASSERT_EQ(runScreenshot(o, err), 0) << err.str();
  EXPECT_TRUE(read(d / "victim.txt") == "keep me")
      << "the file the planted link names was overwritten";
  EXPECT_TRUE(fs::is_symlink(d / "out.png.tmp.png"));
  EXPECT_FALSE(fs::is_symlink(d / "out.png"));
  EXPECT_EQ(read(d / "out.png").substr(1, 3), "PNG");
}

}  // namespace
}  // namespace vtp::studio
