#pragma once
// PNG files for the screenshot tests and `vtp compare`: a reader that survives any input.
// The header (signature, IHDR: size, bit depth, colour type) is checked before anything is
// decoded or allocated, against the documented limits (files/input_limits.h); decoding
// runs through libpng's simplified API, which reports corrupt data (bad CRC, bad filter
// byte, truncated stream) as an error rather than crashing (VTK 9.1's vtkPNGReader
// segfaults on these). 16-bit images are refused: screenshots are 8-bit.
// Errors are InputError naming the file and what is wrong.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vtp/support/input_error.h"

namespace vtp {

// 8-bit RGB, rows top to bottom.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  std::uint8_t* pixel(int x, int y) {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

// Decodes PNG bytes; `name` names the source in errors. Grey, palette and alpha images
// become RGB (alpha dropped).
RgbImage decodePng(const std::string& bytes, const std::string& name);
RgbImage readPng(const std::string& path);

// Encodes as 8-bit RGB PNG / writes it atomically.
std::string encodePng(const RgbImage& image);
void writePng(const std::string& path, const RgbImage& image);

}  // namespace vtp
