// The screenshot text sidecar (vtp/io/screenshot_text.h): written and read back, and
// compared so that a wrong verdict or number fails with a message naming both.

#include "vtp/io/screenshot_text.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "vtp/support/input_error.h"

namespace vtp {
namespace {

namespace fs = std::filesystem;

ScreenshotText sample() {
  return {800,
          600,
          {{"text", "ball-in-region-1: circle-circle", PixelBox{8, 4, 300, 28}},
           {"text", "thesis     HIT   step 8, region 1\nhull       HIT   gap 0", std::nullopt},
           {"legend", "region 1 (axis)", PixelBox{600, 10, 790, 60}},
           {"label", "D1", PixelBox{400, 300, 420, 315}}}};
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += l + "\n";
  return s;
}

TEST(ScreenshotText, TheSidecarPathReplacesThePngExtension) {
  EXPECT_EQ(screenshotTextPath("out/a.png"), "out/a.text.json");
  EXPECT_EQ(screenshotTextPath("out/a.PNG"), "out/a.text.json");
  EXPECT_EQ(screenshotTextPath("out/a"), "out/a.text.json");
}

TEST(ScreenshotText, WrittenAndReadBack) {
  const fs::path dir = fs::temp_directory_path() / "vtp_screenshot_text";
  fs::create_directories(dir);
  const std::string path = (dir / "a.text.json").string();
  writeScreenshotText(path, sample());
  const ScreenshotText back = readScreenshotText(path);
  EXPECT_EQ(back.width, 800);
  EXPECT_EQ(back.height, 600);
  ASSERT_EQ(back.texts.size(), 4u);
  EXPECT_EQ(back.texts[1].text, sample().texts[1].text);
  EXPECT_EQ(back.texts[2].kind, "legend");
  EXPECT_EQ(back.texts[3].box, (PixelBox{400, 300, 420, 315}));
  EXPECT_FALSE(back.texts[1].box.has_value());
  EXPECT_TRUE(compareScreenshotText(back, sample()).empty());
  fs::remove_all(dir);
}

TEST(ScreenshotText, AWrongVerdictIsNamedWithBothTexts) {
  ScreenshotText wrong = sample();
  wrong.texts[1].text = "thesis     miss  step 8, region 2\nhull       HIT   gap 0";
  const std::vector<std::string> d = compareScreenshotText(wrong, sample());
  ASSERT_EQ(d.size(), 1u) << joined(d);
  EXPECT_NE(d[0].find("text 2 (text), line 1"), std::string::npos) << d[0];
  EXPECT_NE(d[0].find("thesis     miss"), std::string::npos) << d[0];
  EXPECT_NE(d[0].find("thesis     HIT"), std::string::npos) << d[0];
}

TEST(ScreenshotText, NumbersCompareWithinTheToleranceAndNotBeyond) {
  ScreenshotText a = sample(), b = sample();
  a.texts[0].text = "length 15.360000001 m, visibility 67 %";
  b.texts[0].text = "length 15.36 m, visibility 67 %";
  EXPECT_TRUE(compareScreenshotText(a, b).empty());
  a.texts[0].text = "length 15.37 m, visibility 67 %";
  EXPECT_EQ(compareScreenshotText(a, b).size(), 1u);
  a.texts[0].text = "length 15.36 m, visibility 68 %";
  EXPECT_EQ(compareScreenshotText(a, b).size(), 1u);
  a.texts[0].text = "length 15.36 km, visibility 67 %";
  EXPECT_EQ(compareScreenshotText(a, b).size(), 1u);
  // A number too large for a double (issue 12's campaign: "1e999" matched 15.61).
  for (const char* huge : {"length 1e999 m, visibility 67 %", "length -1e999 m, visibility 67 %"}) {
    a.texts[0].text = huge;
    EXPECT_EQ(compareScreenshotText(a, b).size(), 1u) << huge;
  }
  b.texts[0].text = a.texts[0].text;
  EXPECT_TRUE(compareScreenshotText(a, b).empty());
  // Numbers are decimal: "0x10" is not 16 (strtod read it so: the fifth campaign).
  a.texts[0].text = "gap 0x10 m";
  b.texts[0].text = "gap 16 m";
  EXPECT_EQ(compareScreenshotText(a, b).size(), 1u);
  a.texts[0].text = "gap 1.5e+1 m, .5 and -2.50";
  b.texts[0].text = "gap 15 m, 0.5 and -2.5";
  EXPECT_TRUE(compareScreenshotText(a, b).empty()) << joined(compareScreenshotText(a, b));
}

// One text more or less is one difference: the texts that agree are aligned first. Matched
// by position, one legend entry inserted made every later text a difference (a new user's
// camera shots: 37 differences for one entry), and a change after it was lost among them.
TEST(ScreenshotText, AnInsertedTextIsOneDifferenceAndLaterChangesStillShow) {
  ScreenshotText more = sample();
  more.texts.insert(more.texts.begin() + 2, ShownText{"legend", "line of sight (on to the focus)",
                                                      PixelBox{600, 10, 790, 60}});
  const auto d = compareScreenshotText(more, sample());
  ASSERT_EQ(d.size(), 1u) << joined(d);
  EXPECT_NE(d[0].find("\"line of sight (on to the focus)\" is not in the baseline"),
            std::string::npos)
      << d[0];
  // The same, and the label after it moved: that is the one other difference.
  more.texts.back().box = PixelBox{500, 300, 520, 315};
  const auto moved = compareScreenshotText(more, sample());
  ASSERT_EQ(moved.size(), 2u) << joined(moved);
  EXPECT_NE(moved[1].find("\"D1\": drawn at"), std::string::npos) << moved[1];
  // One removed: one difference, "missing".
  const auto fewer = compareScreenshotText(sample(), more);
  EXPECT_EQ(fewer.size(), 2u) << joined(fewer);
}

TEST(ScreenshotText, MissingExtraAndReorderedTextsAreDifferences) {
  ScreenshotText fewer = sample();
  fewer.texts.pop_back();
  const auto d1 = compareScreenshotText(fewer, sample());
  ASSERT_EQ(d1.size(), 1u);
  EXPECT_NE(d1[0].find("\"D1\" is missing"), std::string::npos) << d1[0];
  const auto d2 = compareScreenshotText(sample(), fewer);
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_NE(d2[0].find("not in the baseline"), std::string::npos) << d2[0];
  ScreenshotText swapped = sample();
  std::swap(swapped.texts[2], swapped.texts[3]);
  EXPECT_EQ(compareScreenshotText(swapped, sample()).size(), 2u);
  ScreenshotText resized = sample();
  resized.width = 400;
  EXPECT_EQ(compareScreenshotText(resized, sample()).size(), 1u);
}

TEST(ScreenshotText, MalformedFilesAreRefusedByName) {
  const fs::path dir = fs::temp_directory_path() / "vtp_screenshot_text_bad";
  fs::create_directories(dir);
  const std::string path = (dir / "bad.text.json").string();
  // The sidecar `body` is refused with `needle` in the message.
  const auto expectRefused = [&](const std::string& body, const std::string& needle) {
    std::ofstream(path) << body;
    try {
      readScreenshotText(path);
      ADD_FAILURE() << "accepted " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  for (const char* body :
       {"{", "[]", R"({"format": "other"})",
        R"({"format": "vtp-screenshot-text 1", "size": [1], "texts": []})",
        R"({"format": "vtp-screenshot-text 1", "size": [-1, -1], "texts": []})",
        R"({"format": "vtp-screenshot-text 1", "size": [0, 600], "texts": []})",
        R"({"format": "vtp-screenshot-text 1", "size": [800, 100000], "texts": []})",
        R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [3]})",
        R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [{"kind": "label",
            "text": "O1", "box": [1, 2, 3]}]})",
        R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [{"kind": "label",
            "text": "O1", "box": [5, 2, 3, 4]}]})",
        R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [{"kind": "label",
            "text": "O1", "box": [1, 2, 3, 4.5]}]})"})
    expectRefused(body, path);
  // A key twice: the reader kept the last and blamed a right "format" (the sixth hostile
  // campaign); now the message names the key. Text values twice the same way.
  for (const auto& [body, needle] : std::vector<std::pair<std::string, std::string>>{
           {R"({"format": "vtp-screenshot-text 1", "format": "x", "size": [1, 2], "texts": []})",
            R"(key "format" twice in the same object)"},
           {R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [{"kind": "label",
            "text": "HIT", "text": "miss", "box": [1, 2, 3, 4]}]})",
            R"(key "text" twice in the same object (inside "texts"))"},
           {R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [{"kind": "label",
            "text": "O1", "box": [1e-400, 2, 3, 4]}]})",
            "below double range"}})
    expectRefused(body, needle);
  fs::remove_all(dir);
}

// A text drawn elsewhere is a difference (beyond kTextBoxTolerance pixels), named with both
// boxes; within it, none.
TEST(ScreenshotText, AMovedTextIsADifference) {
  ScreenshotText moved = sample();
  moved.texts[3].box = PixelBox{400 + kTextBoxTolerance, 300, 420, 315 - kTextBoxTolerance};
  EXPECT_TRUE(compareScreenshotText(moved, sample()).empty());
  moved.texts[3].box = PixelBox{410, 300, 430, 315};
  const auto d = compareScreenshotText(moved, sample());
  ASSERT_EQ(d.size(), 1u) << joined(d);
  EXPECT_NE(d[0].find("\"D1\": drawn at [410, 300, 430, 315] where the baseline has [400, 300, "
                      "420, 315]"),
            std::string::npos)
      << d[0];
  moved.texts[3].box.reset();
  EXPECT_EQ(compareScreenshotText(moved, sample()).size(), 1u);
}

ScreenshotText layout(std::vector<ShownText> texts) {
  return {200, 100, std::move(texts)};
}

TEST(ScreenshotLayout, ALabelUnderAnOverlayOffTheImageOrOnAnotherLabelIsNamed) {
  const ShownText title{"text", "maze: search", PixelBox{0, 0, 120, 20}};
  const ShownText legend1{"legend", "focus", PixelBox{140, 0, 200, 40}};
  const ShownText legend2{"legend", "start, goal", PixelBox{140, 0, 200, 40}};
  const ShownText axes{"inset", "axes", PixelBox{170, 80, 200, 100}};
  // Clear of everything: no problem.
  EXPECT_TRUE(
      screenshotLayoutProblems(
          layout({title, legend1, legend2, axes, {"label", "  O1", PixelBox{50, 50, 70, 62}}}))
          .empty());
  // Under the title.
  auto p =
      screenshotLayoutProblems(layout({title, {"label", "  start", PixelBox{100, 15, 130, 28}}}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0],
            "label \"start\" [100, 15, 130, 28] lies under the text \"maze: search\" [0, 0, "
            "120, 20]");
  // Under the legend: named once, though two entries share its box.
  p = screenshotLayoutProblems(
      layout({legend1, legend2, {"label", "goal", PixelBox{150, 30, 180, 45}}}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("lies under the legend [140, 0, 200, 40]"), std::string::npos) << p[0];
  // Under the axes inset, and cut by the image's right edge.
  p = screenshotLayoutProblems(layout({axes, {"label", "O2", PixelBox{185, 85, 210, 98}}}));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NE(p[0].find("runs off the image"), std::string::npos) << p[0];
  EXPECT_NE(p[1].find("lies under the inset \"axes\""), std::string::npos) << p[1];
  // Two labels on each other; a caption counts as a label.
  p = screenshotLayoutProblems(layout(
      {{"label", "focus", PixelBox{10, 40, 40, 52}}, {"caption", "O1", PixelBox{35, 45, 55, 57}}}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("overlaps caption \"O1\""), std::string::npos) << p[0];
  // Touching is not overlapping; texts without a box are not checked.
  EXPECT_TRUE(screenshotLayoutProblems(layout({{"label", "a", PixelBox{10, 40, 40, 52}},
                                               {"label", "b", PixelBox{40, 40, 60, 52}},
                                               {"text", "no box", std::nullopt},
                                               {"label", "c", std::nullopt}}))
                  .empty());
}

// Every committed baseline shows where each text is drawn, and no 3D label lies under an
// overlay, runs off the picture or covers another label. The screenshot tests render every
// shot and require its texts within kTextBoxTolerance pixels of these, so this holds for
// what the GUI draws. Before labels were placed clear of the overlays (label_placement.h),
// plan_compare's "start" lay under its counts lines in both panes, and nothing could tell.
TEST(ScreenshotLayout, NoBaselineHidesALabel) {
  int shots = 0, labels = 0;
  for (const auto& entry : fs::directory_iterator(VTP_BASELINES_DIR)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 10 || name.substr(name.size() - 10) != ".text.json") continue;
    const ScreenshotText shot = readScreenshotText(entry.path().string());
    ++shots;
    for (const ShownText& t : shot.texts) {
      const bool label = t.kind == "label" || t.kind == "caption";
      // (A label has none where it is not drawn: behind the camera, or outside the view.)
      if (!label) {
        EXPECT_TRUE(t.box.has_value())
            << name << ": " << t.kind << " \"" << t.text << "\" has no box";
      }
      labels += label && t.box ? 1 : 0;
    }
    for (const std::string& problem : screenshotLayoutProblems(shot))
      ADD_FAILURE() << name << ": " << problem;
  }
  EXPECT_GE(shots, 20);
  EXPECT_GE(labels, 50);
}

}  // namespace
}  // namespace vtp
