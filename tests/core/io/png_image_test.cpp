// The PNG reader of the screenshot comparison (io/png_image.h): exact round trips, and every
// kind of broken file of issue 12 refused by name before anything large is allocated.

#include "vtp/io/png_image.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace vtp {
namespace {

std::string hostile(const std::string& name) {
  std::ifstream in(std::string(VTP_HOSTILE_DIR) + "/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectRefused(const std::string& bytes, const std::string& part) {
  try {
    decodePng(bytes, "x.png");
    FAIL() << "accepted; expected \"" << part << "\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(PngImage, RoundTripIsExact) {
  RgbImage img;
  img.width = 37;
  img.height = 11;
  img.rgb.resize(37 * 11 * 3);
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = static_cast<std::uint8_t>(i * 7 + i / 5);
  const RgbImage back = decodePng(encodePng(img), "round.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_EQ(back.pixel(3, 2)[1], img.pixel(3, 2)[1]);
}

TEST(PngImage, BrokenFilesAreRefusedByName) {
  expectRefused("", "not a PNG");
  expectRefused("GIF89a", "not a PNG");
  expectRefused(hostile("bad_filter_byte.png"), "cannot decode");
  expectRefused(hostile("declares_30000x30000.png"), "30000 x 30000");
  expectRefused(hostile("rgb16_4x4.png"), "16-bit");
  RgbImage img;
  img.width = img.height = 8;
  img.rgb.assign(8 * 8 * 3, 200);
  const std::string good = encodePng(img);
  for (const std::size_t cut : {std::size_t{8}, std::size_t{20}, good.size() / 2, good.size() - 13})
    expectRefused(good.substr(0, cut), "");
  std::string crc = good;
  crc[29] ^= 0x01;  // the IHDR CRC
  expectRefused(crc, "");
}

}  // namespace
}  // namespace vtp
