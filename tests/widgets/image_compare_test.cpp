#include "vtp/widgets/image_compare.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace vtp {
namespace {

namespace fs = std::filesystem;

class ImageCompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("vtp_image_compare_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A w x h pattern; `changed` pixels from the middle row on get a different colour
  // (vtkImageDifference does not look at the border).
  std::string write(const std::string& name, int w, int h, int changed = 0, int comps = 3) {
    vtkNew<vtkImageData> img;
    img->SetDimensions(w, h, 1);
    img->AllocateScalars(VTK_UNSIGNED_CHAR, comps);
    auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
    for (int i = 0; i < w * h; ++i) {
      for (int c = 0; c < comps; ++c)
        p[i * comps + c] = static_cast<unsigned char>((i * 7 + c * 40) % 200);
      if (comps == 4) p[i * comps + 3] = 255;
      const int from = (h / 2) * w;
      if (i >= from && i < from + changed) p[i * comps] = 255;
    }
    const std::string path = (dir_ / name).string();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(img);
    writer->Write();
    return path;
  }

  fs::path dir_;
};

TEST_F(ImageCompareTest, IdenticalImagesScoreZero) {
  const auto a = write("a.png", 64, 48);
  const auto b = write("b.png", 64, 48);
  const ImageComparison r = compareImages(a, b, 0.0);
  EXPECT_EQ(r.score, 0.0);
  EXPECT_TRUE(r.passed);
}

TEST_F(ImageCompareTest, ChangedPixelsRaiseTheScoreAndWriteTheDiff) {
  const auto a = write("a.png", 64, 48);
  const auto few = write("few.png", 64, 48, 5);
  const auto many = write("many.png", 64, 48, 600);
  const std::string diff = (dir_ / "diff.png").string();
  const ImageComparison r1 = compareImages(few, a, 1e9, diff);
  const ImageComparison r2 = compareImages(many, a, 1e9);
  EXPECT_GT(r1.score, 0.0);
  EXPECT_GT(r2.score, r1.score);
  EXPECT_TRUE(fs::exists(diff));
  EXPECT_FALSE(compareImages(many, a, r2.score * 0.5).passed);
  EXPECT_TRUE(compareImages(many, a, r2.score).passed);
}

TEST_F(ImageCompareTest, AlphaIsIgnored) {
  const auto rgb = write("rgb.png", 32, 32);
  const auto rgba = write("rgba.png", 32, 32, 0, 4);
  EXPECT_EQ(compareImages(rgba, rgb, 0.0).score, 0.0);
}

TEST_F(ImageCompareTest, ErrorsNameTheFile) {
  const auto a = write("a.png", 64, 48);
  const auto small = write("small.png", 32, 48);
  const std::string missing = (dir_ / "missing.png").string();
  const std::string garbage = (dir_ / "garbage.png").string();
  std::ofstream(garbage) << "not a png";
  auto messageOf = [](auto&& f) -> std::string {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return {};
  };
  EXPECT_NE(messageOf([&] { compareImages(missing, a); }).find(missing), std::string::npos);
  EXPECT_NE(messageOf([&] { compareImages(a, missing); }).find(missing), std::string::npos);
  EXPECT_NE(messageOf([&] { compareImages(garbage, a); }).find(garbage), std::string::npos);
  const std::string sizes = messageOf([&] { compareImages(small, a); });
  EXPECT_NE(sizes.find("32x48"), std::string::npos) << sizes;
  EXPECT_NE(sizes.find("64x48"), std::string::npos) << sizes;
}

}  // namespace
}  // namespace vtp
