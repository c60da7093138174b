// `vtp compare` as the screenshot tests and their failure triage use it: exit 0 when pixels
// and text match, 1 when they differ, 2 on a missing file or a size mismatch.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_vtp.h"
#include "vtp/io/png_image.h"
#include "vtp/io/screenshot_text.h"

namespace vtp::test {
namespace {

// A grey w x h image with an optional red square of side `square` in its corner.
void writePng(const std::string& path, int w, int h, int square = 0) {
  RgbImage image;
  image.width = w;
  image.height = h;
  image.rgb.assign(static_cast<std::size_t>(w) * h * 3, 128);
  for (int y = 0; y < square; ++y)
    for (int x = 0; x < square; ++x) {
      image.pixel(x, y)[0] = 230;
      image.pixel(x, y)[1] = 20;
      image.pixel(x, y)[2] = 20;
    }
  vtp::writePng(path, image);
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshTempDir("compare");
    writePng(dir_ + "/a.png", 64, 48);
    writePng(dir_ + "/a_copy.png", 64, 48);
    writePng(dir_ + "/b.png", 64, 48, 20);
    writePng(dir_ + "/small.png", 32, 48);
  }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

TEST_F(CompareCli, IdenticalImagesPass) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("a_copy.png")});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("score 0"), std::string::npos) << r.out;
}

TEST_F(CompareCli, DifferentImagesFailAndWriteTheDiff) {
  const ProcessResult r =
      runVtp({"compare", file("a.png"), file("b.png"), "--diff", file("diff.png")});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("score"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(file("diff.png")));
}

TEST_F(CompareCli, ALargeBoundAcceptsTheDifference) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("b.png"), "--bound", "50"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("x 0-19, y 0-19: 400 pixels"), std::string::npos) << r.out;
}

// The old metric's option is refused with a message saying what replaced it.
TEST_F(CompareCli, TheOldThresholdIsRefusedWithTheNewOption) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("b.png"), "--threshold", "50"});
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.err.find("--bound"), std::string::npos) << r.err;
}

// Identical pixels with a different text sidecar: exit 1, both texts printed.
TEST_F(CompareCli, ADifferentVerdictInTheSidecarFails) {
  writeScreenshotText(file("a.text.json"), {64, 48, {{"text", "thesis     miss  step 8"}}});
  writeScreenshotText(file("a_copy.text.json"), {64, 48, {{"text", "thesis     HIT   step 8"}}});
  const ProcessResult r = runVtp({"compare", file("a.png"), file("a_copy.png")});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("score 0 %"), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find("\"thesis     miss  step 8\" where the baseline has \"thesis     HIT   step 8\""),
      std::string::npos)
      << r.out;
  EXPECT_EQ(runVtp({"compare", file("a.png"), file("a_copy.png"), "--no-text"}).exitCode, 0);
  writeScreenshotText(file("a.text.json"), {64, 48, {{"text", "thesis     HIT   step 8"}}});
  EXPECT_EQ(runVtp({"compare", file("a.png"), file("a_copy.png")}).exitCode, 0);
  // A baseline with a sidecar needs one from the output.
  std::filesystem::remove(file("a.text.json"));
  const ProcessResult missing = runVtp({"compare", file("a.png"), file("a_copy.png")});
  EXPECT_EQ(missing.exitCode, 1) << missing.out;
  EXPECT_NE(missing.out.find("the output has no"), std::string::npos) << missing.out;
}

TEST_F(CompareCli, SizeMismatchIsExitCode2) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("small.png")});
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_FALSE(r.err.empty());
}

TEST_F(CompareCli, MissingFileIsExitCode2) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("nothing.png")});
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.err.find("nothing.png"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vtp::test
