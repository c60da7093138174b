// `vtp compare` as the screenshot tests' failure triage uses it: exit 0 within the
// threshold, 1 beyond it, 2 on a missing file or a size mismatch. The test images are
// drawn here with vtkPNGWriter.

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <filesystem>
#include <string>

#include "run_vtp.h"

namespace vtp::test {
namespace {

// A grey w x h image with an optional red square of side `square` in its corner.
void writePng(const std::string& path, int w, int h, int square = 0) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* px = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const bool red = x < square && y < square;
      px[0] = red ? 230 : 128;
      px[1] = red ? 20 : 128;
      px[2] = red ? 20 : 128;
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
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

TEST_F(CompareCli, ALargeThresholdAcceptsTheDifference) {
  const ProcessResult r = runVtp({"compare", file("a.png"), file("b.png"), "--threshold", "1e12"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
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
