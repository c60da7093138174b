// `vtp compare-dir` on a suite's folders: one line per shot, exit codes for CI, the HTML
// report, and --update after review.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_vtp.h"
#include "vtp/io/png_image.h"
#include "vtp/io/screenshot_text.h"

namespace vtp::test {
namespace {

namespace fs = std::filesystem;

void writeShot(const std::string& dir, const std::string& name, int marker,
               const std::string& text) {
  RgbImage image;
  image.width = 64;
  image.height = 48;
  image.rgb.assign(64 * 48 * 3, 100);
  for (int y = 10; y < 10 + marker; ++y)
    for (int x = 10; x < 10 + marker; ++x)
      image.pixel(x, y)[0] = 250;
  vtp::writePng(dir + "/" + name + ".png", image);
  writeScreenshotText(dir + "/" + name + ".text.json", {64, 48, {{"text", text}}});
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CompareDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = freshTempDir("compare_dir");
    base_ = root_ + "/baselines";
    out_ = root_ + "/out";
    fs::create_directories(base_);
    fs::create_directories(out_);
    for (const char* n : {"same", "pixels", "verdict", "gone"})
      writeShot(base_, n, 0, "thesis HIT");
    writeShot(out_, "same", 0, "thesis HIT");
    writeShot(out_, "pixels", 6, "thesis HIT");
    writeShot(out_, "verdict", 0, "thesis miss");
    writeShot(out_, "fresh", 0, "new shot");
  }
  std::string root_, base_, out_;
};

TEST_F(CompareDir, EveryShotGetsItsVerdictAndTheReportShowsThem) {
  const std::string report = root_ + "/report.html";
  const ProcessResult r = runVtp({"compare-dir", base_, out_, "--report", report});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("passed  same  score 0 %"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT  pixels  score"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT  verdict  score 0 %, text differs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"thesis miss\" where the baseline has \"thesis HIT\""), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("MISSING  gone"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NEW  fresh"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 5 shots match"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out_ + "/pixels.diff.png"));
  EXPECT_FALSE(fs::exists(out_ + "/same.diff.png"));
  const std::string page = slurp(report);
  EXPECT_NE(page.find("5 shots: 1 passed, 2 different, 1 missing, 1 new"), std::string::npos);
  // Side by side: the baseline, the output and the difference image, linked relatively.
  EXPECT_NE(page.find("src=\"baselines/pixels.png\""), std::string::npos) << page;
  EXPECT_NE(page.find("src=\"out/pixels.png\""), std::string::npos);
  EXPECT_NE(page.find("src=\"out/pixels.diff.png\""), std::string::npos);
  EXPECT_NE(page.find("&quot;thesis miss&quot; where the baseline has"), std::string::npos);
  // Failures come before the passes.
  EXPECT_LT(page.find("id=\"pixels\""), page.find("id=\"same\""));
}

// The report's links are URLs: a shot named "a#b" linked to "a", and one named "p%41" to
// "pA", another picture (the fifth hostile campaign). Percent-encoded now.
TEST_F(CompareDir, TheReportLinksEveryNameToItsOwnPicture) {
  for (const char* n : {"a#b", "p%41", "q?x"}) {
    writeShot(base_, n, 0, "thesis HIT");
    writeShot(out_, n, 6, "thesis HIT");
  }
  const std::string report = root_ + "/report.html";
  runVtp({"compare-dir", base_, out_, "--report", report});
  const std::string page = slurp(report);
  for (const char* encoded :
       {"src=\"baselines/a%23b.png\"", "src=\"out/p%2541.png\"", "src=\"out/q%3Fx.diff.png\""})
    EXPECT_NE(page.find(encoded), std::string::npos) << encoded;
  EXPECT_EQ(page.find("src=\"baselines/a#b.png\""), std::string::npos);
}

// Whether s is valid UTF-8 (an independent check: the shortest form of every code point,
// no surrogates, nothing above U+10FFFF).
bool validUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 1;
    std::uint32_t cp = c;
    if (c >= 0x80) {
      n = (c & 0xe0) == 0xc0 ? 2 : (c & 0xf0) == 0xe0 ? 3 : (c & 0xf8) == 0xf0 ? 4 : 0;
      if (n == 0 || i + n > s.size()) return false;
      cp = c & (0x7f >> n);
      for (std::size_t k = 1; k < n; ++k) {
        const auto d = static_cast<unsigned char>(s[i + k]);
        if ((d & 0xc0) != 0x80) return false;
        cp = cp << 6 | (d & 0x3f);
      }
      const std::uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
      if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    }
    i += n;
  }
  return true;
}

// A shot's file name that is not UTF-8 (Latin-1 "\xe9", a stray continuation byte, a cut
// sequence, a surrogate) was written raw into a page that says it is UTF-8 (the sixth
// hostile campaign): now each such byte shows as U+FFFD, and the page stays valid.
TEST_F(CompareDir, TheReportIsValidUtf8WhateverTheShotsAreNamed) {
  const std::vector<std::string> names = {"caf\xe9", "x\x80y", "cut\xe2\x82", "sur\xed\xa0\x80",
                                          "ok-\xc3\xa9t\xc3\xa9"};
  for (const std::string& n : names) {
    writeShot(base_, n, 0, "thesis HIT");
    writeShot(out_, n, 6, "thesis HIT");
  }
  const std::string report = root_ + "/report.html";
  runVtp({"compare-dir", base_, out_, "--report", report});
  const std::string page = slurp(report);
  EXPECT_TRUE(validUtf8(page)) << "the report is not valid UTF-8";
  EXPECT_NE(page.find("caf&#xFFFD;"), std::string::npos);
  EXPECT_NE(page.find("sur&#xFFFD;&#xFFFD;&#xFFFD;"), std::string::npos);
  EXPECT_NE(page.find("ok-\xc3\xa9t\xc3\xa9"), std::string::npos) << "valid UTF-8 kept as it is";
  // The links still name each file, byte for byte (percent-encoded).
  EXPECT_NE(page.find("src=\"out/caf%E9.diff.png\""), std::string::npos);
}

TEST_F(CompareDir, AllowNewAndUpdate) {
  fs::remove(out_ + "/pixels.png");
  writeShot(out_, "gone", 0, "thesis HIT");
  writeShot(out_, "pixels", 0, "thesis HIT");
  ProcessResult r = runVtp({"compare-dir", base_, out_, "--allow-new"});
  EXPECT_EQ(r.exitCode, 1) << r.out;  // "verdict" still differs
  r = runVtp({"compare-dir", base_, out_, "--update"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 baselines updated"), std::string::npos) << r.out;
  EXPECT_EQ(readScreenshotText(base_ + "/verdict.text.json").texts[0].text, "thesis miss");
  EXPECT_TRUE(fs::exists(base_ + "/fresh.png"));
  r = runVtp({"compare-dir", base_, out_});
  EXPECT_EQ(r.exitCode, 0) << r.out;
}

// Shots that --allow-new lets pass are counted as new, not as matching, and a baselines
// folder that does not exist is said ("1 of 1 shots match" for a mistyped folder).
TEST_F(CompareDir, NewShotsAreNotCountedAsMatching) {
  const std::string fresh = freshTempDir("compare_dir_new_only");
  writeShot(fresh, "only", 0, "thesis HIT");
  const ProcessResult r = runVtp({"compare-dir", fresh + "/typo", fresh, "--allow-new"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 of 1 shots match, 1 new (allowed by --allow-new)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the baselines folder " + fresh + "/typo does not exist"), std::string::npos)
      << r.out;
}

// --update writes a shot's PNG and sidecar both or neither: a sidecar that cannot be
// replaced left the new PNG beside the old sidecar (the fourth hostile campaign). Here the
// new shot's sidecar path in the baselines is taken by a folder.
TEST_F(CompareDir, UpdateWritesAShotsPngAndSidecarBothOrNeither) {
  fs::create_directories(base_ + "/fresh.text.json/taken");
  const ProcessResult r = runVtp({"compare-dir", base_, out_, "--update"});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("fresh.text.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(base_ + "/fresh.png"));
  for (const auto& e : fs::directory_iterator(base_))  // no temporary or kept file left
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

// A shot rendered without a sidecar replaces a baseline that had one: the old sidecar
// described another picture, and the next comparison failed on its texts (the fifth
// hostile campaign). It goes, so that the baseline is the shot, PNG and texts alike.
TEST_F(CompareDir, UpdateWithoutASidecarRemovesTheBaselinesOldOne) {
  writeShot(out_, "gone", 0, "thesis HIT");  // every baseline has its shot
  fs::remove(out_ + "/pixels.text.json");
  ProcessResult r = runVtp({"compare-dir", base_, out_, "--update"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_FALSE(fs::exists(base_ + "/pixels.text.json"));
  r = runVtp({"compare-dir", base_, out_});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
}

TEST_F(CompareDir, ANewSuiteHasNoBaselinesYet) {
  const std::string none = root_ + "/no_baselines_yet";
  ProcessResult r = runVtp({"compare-dir", none, out_});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("NEW  fresh"), std::string::npos) << r.out;
  r = runVtp({"compare-dir", none, out_, "--update"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(none + "/same.png"));
}

// An unreadable shot (a truncated PNG) is an error, exit 2 as documented, not a difference
// (it was exit 1); the other shots are still compared and listed.
TEST_F(CompareDir, AnUnreadableShotIsAnError) {
  const std::string bytes = slurp(out_ + "/same.png");
  std::ofstream(out_ + "/same.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const ProcessResult r = runVtp({"compare-dir", base_, out_});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pixels"), std::string::npos) << r.out;
}

// A symlink loop among the shots (campaign U5) stopped the whole run with a raw
// std::filesystem message. Now it is one shot's error, named, and the others are compared.
TEST_F(CompareDir, ASymlinkLoopIsOneShotsErrorAndTheOthersAreCompared) {
  fs::remove(out_ + "/gone.png");
  fs::create_symlink("gone.png", out_ + "/gone.png");  // as a baseline's output
  fs::create_symlink("loop.png", out_ + "/loop.png");  // as an output without a baseline
  const ProcessResult r = runVtp({"compare-dir", base_, out_, "--report", root_ + "/r.html"});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
  for (const char* line : {"ERROR  gone", "ERROR  loop", "passed  same", "DIFFERENT  pixels",
                           "DIFFERENT  verdict", "symbolic links"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " in:\n" << r.out;
  EXPECT_TRUE(fs::exists(root_ + "/r.html"));
}

// A shot name the file system takes but its sidecar's not (250 characters + ".text.json"):
// that shot's error names the sidecar, with no raw std::filesystem message (campaign 3).
TEST_F(CompareDir, ASidecarNameTooLongIsOneShotsError) {
  const std::string name(250, 'a');
  RgbImage image;
  image.width = 16;
  image.height = 16;
  image.rgb.assign(16 * 16 * 3, 90);
  // (Written directly: an atomic write's temporary name would be too long itself.)
  for (const std::string& dir : {base_, out_})
    std::ofstream(dir + "/" + name + ".png", std::ios::binary) << vtp::encodePng(image);
  const ProcessResult r = runVtp({"compare-dir", base_, out_});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("ERROR  " + name), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cannot be checked (File name too long)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("passed  same"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("1 shot(s) could not be compared"), std::string::npos) << r.err;
}

TEST_F(CompareDir, BadFoldersAreErrors) {
  EXPECT_EQ(runVtp({"compare-dir", base_, root_ + "/nothing"}).exitCode, 2);
  const ProcessResult same = runVtp({"compare-dir", base_, base_});
  EXPECT_EQ(same.exitCode, 2);
  EXPECT_NE(same.err.find("same folder"), std::string::npos) << same.err;
}

}  // namespace
}  // namespace vtp::test
