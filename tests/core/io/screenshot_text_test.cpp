// The screenshot text sidecar (vtp/io/screenshot_text.h): written and read back, and
// compared so that a wrong verdict or number fails with a message naming both.

#include "vtp/io/screenshot_text.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vtp/support/input_error.h"

namespace vtp {
namespace {

namespace fs = std::filesystem;

ScreenshotText sample() {
  return {800,
          600,
          {{"text", "ball-in-region-1: circle-circle"},
           {"text", "thesis     HIT   step 8, region 1\nhull       HIT   gap 0"},
           {"legend", "region 1 (axis)"},
           {"label", "D1"}}};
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
  for (const char* body :
       {"{", "[]", R"({"format": "other"})",
        R"({"format": "vtp-screenshot-text 1", "size": [1], "texts": []})",
        R"({"format": "vtp-screenshot-text 1", "size": [1, 2], "texts": [3]})"}) {
    std::ofstream(path) << body;
    try {
      readScreenshotText(path);
      ADD_FAILURE() << "accepted " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vtp
