// VideoWriter against an independent reading of the Ogg file it writes: the pages' framing,
// Theora's identification header (picture size, frame rate, granule shift) and the last
// page's granule position, which counts the frames. Plus the file contract: nothing at the
// target until finish(), an abandoned export leaves the old file as it was and no
// temporary file, and mistakes are named.
#include "vtp/widgets/video_writer.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vtp {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vtp_video_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

RgbImage frame(int w, int h, int k) {
  RgbImage img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 4 + k * 20);
      p[1] = static_cast<std::uint8_t>(y * 4);
      p[2] = static_cast<std::uint8_t>(k * 37);
    }
  return img;
}

struct OggTheora {
  int pages = 0;
  int pictureWidth = 0, pictureHeight = 0;
  std::uint32_t rateNumerator = 0, rateDenominator = 0;
  int frames = 0;  // from the last page's granule position
};

std::uint32_t be(const std::string& s, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | static_cast<std::uint8_t>(s[at + i]);
  return v;
}

OggTheora readOgg(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string b = ss.str();
  OggTheora out;
  std::size_t at = 0;
  std::int64_t lastGranule = -1;
  int shift = 0, revision = 0;
  while (at + 27 <= b.size()) {
    if (b.compare(at, 4, "OggS") != 0)
      throw std::runtime_error("no Ogg page at " + std::to_string(at));
    std::int64_t granule = 0;
    for (int i = 7; i >= 0; --i)
      granule = (granule << 8) | static_cast<std::uint8_t>(b[at + 6 + i]);
    const int segments = static_cast<std::uint8_t>(b[at + 26]);
    std::size_t body = 0;
    for (int i = 0; i < segments; ++i)
      body += static_cast<std::uint8_t>(b[at + 27 + i]);
    const std::size_t data = at + 27 + segments;
    if (data + body > b.size()) throw std::runtime_error("a truncated Ogg page");
    if (out.pages == 0) {  // Theora's identification header
      if (b.compare(data, 7, "\x80theora") != 0) throw std::runtime_error("no Theora header");
      revision = static_cast<std::uint8_t>(b[data + 9]);
      out.pictureWidth = static_cast<int>(be(b, data + 14, 3));
      out.pictureHeight = static_cast<int>(be(b, data + 17, 3));
      out.rateNumerator = be(b, data + 22, 4);
      out.rateDenominator = be(b, data + 26, 4);
      const auto b40 = static_cast<std::uint8_t>(b[data + 40]),
                 b41 = static_cast<std::uint8_t>(b[data + 41]);
      shift = ((b40 & 3) << 3) | (b41 >> 5);
    }
    if (granule >= 0) lastGranule = granule;
    ++out.pages;
    at = data + body;
  }
  if (at != b.size()) throw std::runtime_error("trailing bytes after the last Ogg page");
  if (lastGranule > 0) {
    const std::int64_t key = lastGranule >> shift,
                       delta = lastGranule & ((std::int64_t{1} << shift) - 1);
    out.frames = static_cast<int>(key + delta + (revision >= 1 ? 0 : 1));
  }
  return out;
}

bool partFilesIn(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".part-") != std::string::npos) return true;
  return false;
}

TEST(VideoWriter, WritesEveryFrameAtItsRateAndSize) {
  const fs::path d = tempDir("frames");
  const fs::path out = d / "stage.ogv";
  {
    VideoWriter v(out.string(), 10);
    for (int k = 0; k < 12; ++k)
      v.add(frame(66, 50, k));
    EXPECT_FALSE(fs::exists(out));  // not before finish
    v.finish();
    EXPECT_EQ(v.frames(), 12);
  }
  const OggTheora o = readOgg(out);
  EXPECT_EQ(o.pictureWidth, 66);
  EXPECT_EQ(o.pictureHeight, 50);
  EXPECT_EQ(o.rateNumerator / o.rateDenominator, 10u);
  EXPECT_EQ(o.frames, 12);
  EXPECT_FALSE(partFilesIn(d));
}

TEST(VideoWriter, OddSizesLoseTheirLastColumnAndRow) {
  const fs::path d = tempDir("odd");
  VideoWriter v((d / "odd.ogv").string(), 30);
  for (int k = 0; k < 3; ++k)
    v.add(frame(65, 49, k));
  v.finish();
  const OggTheora o = readOgg(d / "odd.ogv");
  EXPECT_EQ(o.pictureWidth, 64);
  EXPECT_EQ(o.pictureHeight, 48);
  EXPECT_EQ(o.rateNumerator / o.rateDenominator, 30u);
  EXPECT_EQ(o.frames, 3);
}

TEST(VideoWriter, AnAbandonedExportLeavesTheOldFileAndNoTemporary) {
  const fs::path d = tempDir("abandon");
  const fs::path out = d / "talk.ogv";
  std::ofstream(out) << "the old video";
  {
    VideoWriter v(out.string(), 10);
    v.add(frame(32, 32, 0));
    v.add(frame(32, 32, 1));
  }  // cancelled: no finish()
  std::ifstream in(out);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the old video");
  EXPECT_FALSE(partFilesIn(d));
}

// The check finish() makes before the video replaces anything: a whole stream passes, and
// every cut, a changed byte or bytes after the end do not (VTK's encoder does not check its
// writes: a full disk left a cut or empty file that the export called done).
TEST(VideoWriter, OnlyAWholeOggStreamCountsAsWritten) {
  const fs::path d = tempDir("whole");
  const fs::path out = d / "whole.ogv";
  VideoWriter v(out.string(), 10);
  for (int k = 0; k < 12; ++k)
    v.add(frame(64, 48, k));
  v.finish();
  std::ifstream in(out, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string whole = ss.str();
  ASSERT_TRUE(oggStreamComplete(whole));
  for (const std::size_t cut : {std::size_t{0}, std::size_t{1}, std::size_t{27}, whole.size() / 3,
                                whole.size() / 2, whole.size() - 1})
    EXPECT_FALSE(oggStreamComplete(whole.substr(0, cut))) << "cut at " << cut;
  std::string changed = whole;
  changed[whole.size() / 2] = static_cast<char>(changed[whole.size() / 2] ^ 0x10);
  EXPECT_FALSE(oggStreamComplete(changed));
  EXPECT_FALSE(oggStreamComplete(whole + "x"));
}

// Out of room while encoding (a file-size limit here, a full disk for a user): finish()
// names the file and the old video stays as it was, with no temporary file.
TEST(VideoWriter, RunningOutOfRoomLeavesTheOldVideo) {
  const fs::path d = tempDir("room");
  const fs::path out = d / "talk.ogv";
  std::ofstream(out) << "the old video";
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  std::string message;
  {
    VideoWriter v(out.string(), 10);  // (SIGXFSZ is ignored from here: writes fail instead)
    rlimit small = before;
    small.rlim_cur = 20000;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    try {
      for (int k = 0; k < 40; ++k)
        v.add(frame(320, 240, k));
      v.finish();
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &before), 0);
  }
  EXPECT_NE(message.find("talk.ogv"), std::string::npos) << "no error: " << message;
  std::ifstream in(out);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the old video");
  EXPECT_FALSE(partFilesIn(d));
}

TEST(VideoWriter, MistakesAreNamed) {
  const fs::path d = tempDir("mistakes");
  EXPECT_THROW(VideoWriter((d / "a.ogv").string(), 0), std::invalid_argument);
  EXPECT_THROW(VideoWriter((d / "a.ogv").string(), 500), std::invalid_argument);
  VideoWriter v((d / "b.ogv").string(), 10);
  EXPECT_THROW(v.finish(), std::runtime_error);  // no frames
  v.add(frame(40, 30, 0));
  try {
    v.add(frame(64, 48, 1));
    ADD_FAILURE() << "a frame of another size was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the video is 40 x 30"), std::string::npos) << e.what();
  }
  RgbImage empty;
  EXPECT_THROW(v.add(empty), std::invalid_argument);
  // A folder that does not exist, or a folder as the target: named, nothing written.
  try {
    VideoWriter w(d.string(), 10);
    ADD_FAILURE() << "a folder was accepted as the video";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it is a folder"), std::string::npos) << e.what();
  }
  const std::string nowhere = (d / "no such folder" / "c.ogv").string();
  try {
    VideoWriter w(nowhere, 10);
    w.add(frame(32, 32, 0));
    w.finish();
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtp
