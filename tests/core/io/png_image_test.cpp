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

// Palette images go through libpng's low-level reader, which checks every index: the
// simplified API decoded an index beyond the PLTE entries as black (campaign B5).
TEST(PngImage, PaletteIndexBeyondThePaletteIsRefused) {
  expectRefused(hostile("palette_index_out_of_range.png"), "palette index 5");
  expectRefused(hostile("palette_index_out_of_range.png"), "the palette has 1 colours");
}

// Valid palette images decode to their palette colours exactly, packed 2-bit and Adam7
// interlaced as well as 8-bit (made by a separate Python encoder, README of the fixtures).
TEST(PngImage, PaletteImagesDecodeToTheirColours) {
  const std::uint8_t palette[4][3] = {{10, 20, 30}, {200, 100, 50}, {0, 255, 128}, {255, 255, 255}};
  const RgbImage a = decodePng(hostile("palette_2bit_adam7.png"), "a.png");
  ASSERT_EQ(a.width, 7);
  ASSERT_EQ(a.height, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(a.pixel(x, y)[k], palette[(x + 2 * y) % 3][k]) << x << ", " << y;
  const RgbImage b = decodePng(hostile("palette_8bit.png"), "b.png");
  ASSERT_EQ(b.width, 9);
  ASSERT_EQ(b.height, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 9; ++x)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(b.pixel(x, y)[k], palette[(x * y + x) % 4][k]) << x << ", " << y;
  // Truncated palette images are refused, as the others are.
  const std::string whole = hostile("palette_8bit.png");
  for (const std::size_t cut : {whole.size() / 2, whole.size() - 13})
    expectRefused(whole.substr(0, cut), "cannot decode");
}

}  // namespace
}  // namespace vtp
