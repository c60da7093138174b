// The self-test of the screenshot metric, in the style of F3D's TestSDKHelpers: changes a
// person would call a different picture, made from the real baselines in tests/baselines,
// must fail at the default bound; a re-render (identical, or within the channel tolerance)
// must pass. Each kind comes from a failure the old metric (vtkImageDifference's
// ThresholdedError <= 50) let through: another case's verdict block, a changed digit, a
// missing step highlight, a 10 px marker, a 6 px shift of a small block.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "vtp/io/image_compare.h"
#include "vtp/support/splitmix.h"

namespace vtp {
namespace {

RgbImage baseline(const std::string& name) {
  return readPng(std::string(VTP_BASELINES_DIR) + "/" + name + ".png");
}

struct Box {
  int x0, y0, x1, y1;  // inclusive
};

// The box of the pixels where a and b differ inside `within`.
Box differenceBox(const RgbImage& a, const RgbImage& b, const Box& within) {
  Box box{a.width, a.height, -1, -1};
  for (int y = within.y0; y <= within.y1; ++y)
    for (int x = within.x0; x <= within.x1; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y))) {
        box.x0 = std::min(box.x0, x);
        box.y0 = std::min(box.y0, y);
        box.x1 = std::max(box.x1, x);
        box.y1 = std::max(box.y1, y);
      }
  return box;
}

// Copies the w x h block of `from` at (fx, fy) into `to` at (tx, ty).
void copyBlock(const RgbImage& from, int fx, int fy, RgbImage& to, int tx, int ty, int w, int h) {
  const RgbImage src = from;  // from may be to
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      std::copy_n(src.pixel(fx + x, fy + y), 3, to.pixel(tx + x, ty + y));
}

void square(RgbImage& img, int x0, int y0, int side) {
  for (int y = y0; y < y0 + side; ++y)
    for (int x = x0; x < x0 + side; ++x) {
      img.pixel(x, y)[0] = 255;
      img.pixel(x, y)[1] = 0;
      img.pixel(x, y)[2] = 0;
    }
}

struct Perturbation {
  std::string name;
  std::string baselineName;
  std::function<void(RgbImage&)> apply;
};

std::vector<Perturbation> perturbations() {
  return {
      {"verdict block of ball_in_region_2 (thesis miss, region 2)", "ball_in_region_1",
       [](RgbImage& img) {
         const RgbImage other = baseline("ball_in_region_2");
         const Box b = differenceBox(img, other, {0, 500, 399, img.height - 1});
         ASSERT_GE(b.x1, b.x0) << "the two verdict blocks do not differ";
         copyBlock(other, b.x0, b.y0, img, b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
       }},
      {"one digit: \"step 8\" becomes \"step 1\" (Courier cells)", "ball_in_region_1",
       [](RgbImage& img) { copyBlock(img, 266, 515, img, 186, 515, 8, 15); }},
      {"one digit: \"gap 0\" becomes \"gap 8\"", "ball_in_region_1",
       [](RgbImage& img) { copyBlock(img, 186, 515, img, 178, 545, 8, 15); }},
      {"step highlight removed (marker and \"3.1\" label of step 3)", "thesis_step_3",
       [](RgbImage& img) {
         const RgbImage step0 = baseline("ball_in_region_1");
         const Box b = differenceBox(img, step0, {0, 150, img.width - 1, 499});
         ASSERT_GE(b.x1, b.x0) << "no highlight in the scene area";
         copyBlock(step0, b.x0, b.y0, img, b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
       }},
      {"10 x 10 marker on the background", "ball_in_region_1",
       [](RgbImage& img) { square(img, 500, 420, 10); }},
      {"10 x 10 marker on the obstacle ball", "ball_in_region_1",
       [](RgbImage& img) { square(img, 395, 240, 10); }},
      {"3 x 3 marker", "plan_camera", [](RgbImage& img) { square(img, 300, 200, 3); }},
      {"40 px block (the ball) shifted 6 px right", "ball_in_region_1",
       [](RgbImage& img) { copyBlock(img, 380, 222, img, 386, 222, 40, 40); }},
      {"40 px block (O1 and its label) shifted 6 px down", "plan_camera",
       [](RgbImage& img) { copyBlock(img, 415, 285, img, 415, 291, 40, 40); }},
  };
}

TEST(ScreenshotMetric, EveryPerturbationOfARealBaselineFailsAtTheDefaultBound) {
  for (const Perturbation& p : perturbations()) {
    const RgbImage original = baseline(p.baselineName);
    RgbImage changed = original;
    p.apply(changed);
    if (::testing::Test::HasFatalFailure()) return;
    const ImageComparison r = compareImages(changed, original);
    EXPECT_FALSE(r.passed) << p.baselineName << ", " << p.name << ": score " << r.score
                           << " % passes the default bound";
    std::printf("  %-60s %-17s score %6.2f %%, %5ld pixels\n", p.name.c_str(),
                p.baselineName.c_str(), r.score, r.changedPixels);
  }
}

// What a re-render on another run gives: the same picture, or one within the channel
// tolerance (noise of up to 3 in any channel, seeded).
TEST(ScreenshotMetric, ReRendersPass) {
  for (const char* name : {"ball_in_region_1", "plan_camera", "roadmap_spheres_impostors"}) {
    const RgbImage original = baseline(name);
    EXPECT_EQ(compareImages(original, original).score, 0.0) << name;
    const std::uint64_t seed = 0x5eed0000 + std::string(name).size();
    SplitMix64 rng(seed);
    RgbImage noisy = original;
    for (std::uint8_t& v : noisy.rgb) {
      const int d = static_cast<int>(rng.next() % 7) - 3;
      v = static_cast<std::uint8_t>(std::clamp(int(v) + d, 0, 255));
    }
    const ImageComparison r = compareImages(noisy, original);
    EXPECT_TRUE(r.passed) << name << " with noise (seed " << seed << "): score " << r.score;
    EXPECT_EQ(r.changedPixels, 0) << name << " seed " << seed;
  }
}

}  // namespace
}  // namespace vtp
