// The screenshot metric (vtp/io/image_compare.h) on drawn images: what counts as a change,
// that the score does not depend on the image size, the regions and the difference image,
// and the errors. Its self-test on real baselines is screenshot_metric_test.cpp.

#include "vtp/io/image_compare.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace vtp {
namespace {

namespace fs = std::filesystem;

// A w x h pattern with some structure (so that nothing passes by accident).
RgbImage pattern(int w, int h) {
  RgbImage img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        img.pixel(x, y)[c] = static_cast<std::uint8_t>((x * 7 + y * 3 + c * 40) % 200 + 20);
  return img;
}

void paint(RgbImage& img, int x0, int y0, int side, std::uint8_t r = 255) {
  for (int y = y0; y < y0 + side; ++y)
    for (int x = x0; x < x0 + side; ++x) {
      img.pixel(x, y)[0] = r;
      img.pixel(x, y)[1] = 0;
      img.pixel(x, y)[2] = 0;
    }
}

TEST(ImageCompare, IdenticalImagesScoreZeroAndPass) {
  const RgbImage a = pattern(64, 48);
  const ImageComparison r = compareImages(a, a);
  EXPECT_EQ(r.score, 0.0);
  EXPECT_EQ(r.changedPixels, 0);
  EXPECT_TRUE(r.regions.empty());
  EXPECT_TRUE(r.passed);
}

TEST(ImageCompare, DifferencesUpToTheToleranceDoNotCount) {
  const RgbImage a = pattern(64, 48);
  RgbImage b = a;
  for (std::size_t i = 0; i < b.rgb.size(); i += 5)
    b.rgb[i] = static_cast<std::uint8_t>(b.rgb[i] + 3);
  EXPECT_EQ(compareImages(b, a).changedPixels, 0);
  b.rgb[0] = static_cast<std::uint8_t>(a.rgb[0] + 4);  // one channel 4 above: one pixel
  const ImageComparison r = compareImages(b, a);
  EXPECT_EQ(r.changedPixels, 1);
  EXPECT_DOUBLE_EQ(r.score, 100.0 / 1024.0);
  ImageCompareOptions strict;
  strict.tolerance = 0;
  EXPECT_GT(compareImages(b, a, strict).changedPixels, 1);
}

// The same change scores the same whatever the image's size: the score is a share of a
// window, not of the image.
TEST(ImageCompare, TheScoreDoesNotDependOnTheImageSize) {
  double scores[2];
  int i = 0;
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{1600, 1200}}) {
    const RgbImage a = pattern(w, h);
    RgbImage b = a;
    paint(b, w / 3, h / 3, 6);
    const ImageComparison r = compareImages(b, a);
    EXPECT_EQ(r.changedPixels, 36);
    scores[i++] = r.score;
  }
  EXPECT_DOUBLE_EQ(scores[0], scores[1]);
  EXPECT_DOUBLE_EQ(scores[0], 100.0 * 36 / 1024);
}

TEST(ImageCompare, TheBoundDecidesAndTheWorstWindowIsFound) {
  const RgbImage a = pattern(120, 90);
  RgbImage b = a;
  paint(b, 70, 40, 2);  // 4 pixels: 0.39 %, passes the default 0.5 %
  EXPECT_TRUE(compareImages(b, a).passed);
  paint(b, 70, 40, 3);  // 9 pixels: 0.88 %, fails
  const ImageComparison r = compareImages(b, a);
  EXPECT_FALSE(r.passed);
  EXPECT_LE(r.worstX, 70);
  EXPECT_GT(r.worstX + 32, 72);
  EXPECT_LE(r.worstY, 40);
  EXPECT_GT(r.worstY + 32, 42);
  ImageCompareOptions loose;
  loose.bound = r.score;
  EXPECT_TRUE(compareImages(b, a, loose).passed);
}

// An image smaller than the window is scored as one window.
TEST(ImageCompare, ASmallImageIsOneWindow) {
  const RgbImage a = pattern(10, 8);
  RgbImage b = a;
  paint(b, 1, 1, 2);
  EXPECT_DOUBLE_EQ(compareImages(b, a).score, 100.0 * 4 / 80);
}

TEST(ImageCompare, RegionsBoxTheClustersLargestFirst) {
  const RgbImage a = pattern(200, 100);
  RgbImage b = a;
  paint(b, 10, 10, 4);
  paint(b, 150, 60, 10);
  const ImageComparison r = compareImages(b, a);
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[0].pixels, 100);
  EXPECT_EQ(r.regions[0].x0, 150);
  EXPECT_EQ(r.regions[0].x1, 159);
  EXPECT_EQ(r.regions[0].y0, 60);
  EXPECT_EQ(r.regions[0].y1, 69);
  EXPECT_EQ(r.regions[1].pixels, 16);
  EXPECT_EQ(r.regions[1].x0, 10);
  const std::string text = describeRegions(r);
  EXPECT_NE(text.find("x 150-159, y 60-69: 100 pixels"), std::string::npos) << text;
}

TEST(ImageCompare, TheDifferenceImageMarksTheChange) {
  const RgbImage a = pattern(100, 80);
  RgbImage b = a;
  paint(b, 40, 30, 5);
  const ImageComparison r = compareImages(b, a);
  const RgbImage d = differenceImage(b, a, r);
  ASSERT_EQ(d.width, 100);
  // A changed pixel: heat (red channel full); an unchanged one: dim grey; the box: magenta.
  EXPECT_EQ(d.pixel(42, 32)[0], 255);
  EXPECT_EQ(d.pixel(5, 5)[0], d.pixel(5, 5)[1]);
  EXPECT_LT(d.pixel(5, 5)[0], 90);
  EXPECT_EQ(d.pixel(37, 32)[0], 255);
  EXPECT_EQ(d.pixel(37, 32)[1], 0);
  EXPECT_EQ(d.pixel(37, 32)[2], 255);
}

TEST(ImageCompare, ErrorsNameTheFileAndTheSizes) {
  const fs::path dir = fs::temp_directory_path() / "vtp_image_compare_errors";
  fs::create_directories(dir);
  const std::string a = (dir / "a.png").string(), small = (dir / "small.png").string();
  const std::string missing = (dir / "missing.png").string();
  const std::string garbage = (dir / "garbage.png").string();
  writePng(a, pattern(64, 48));
  writePng(small, pattern(32, 48));
  std::ofstream(garbage) << "not a png";
  auto messageOf = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return {};
  };
  EXPECT_NE(messageOf([&] { compareImageFiles(missing, a); }).find(missing), std::string::npos);
  EXPECT_NE(messageOf([&] { compareImageFiles(a, missing); }).find("baseline"), std::string::npos);
  EXPECT_NE(messageOf([&] { compareImageFiles(garbage, a); }).find(garbage), std::string::npos);
  const std::string sizes = messageOf([&] { compareImageFiles(small, a); });
  EXPECT_NE(sizes.find("32x48"), std::string::npos) << sizes;
  EXPECT_NE(sizes.find("64x48"), std::string::npos) << sizes;
  ImageCompareOptions bad;
  bad.window = 2;
  EXPECT_THROW(compareImages(pattern(8, 8), pattern(8, 8), bad), std::invalid_argument);
  bad = {};
  bad.bound = 200;
  EXPECT_THROW(compareImages(pattern(8, 8), pattern(8, 8), bad), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vtp
