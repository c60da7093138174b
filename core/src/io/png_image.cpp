#include "vtp/io/png_image.h"

#include <png.h>

#include <cstring>

#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"

namespace vtp {
namespace {

std::uint32_t bigEndian(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw InputError("image \"" + name + "\": " + what);
}

}  // namespace

RgbImage decodePng(const std::string& bytes, const std::string& name) {
  // Signature and IHDR, read by hand so that no size is trusted before it is checked.
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 8 || std::memcmp(p, kSignature, 8) != 0) fail(name, "not a PNG file");
  if (bytes.size() < 8 + 8 + 13 + 4) fail(name, "truncated PNG (no complete IHDR chunk)");
  if (bigEndian(p + 8) != 13 || std::memcmp(p + 12, "IHDR", 4) != 0)
    fail(name, "broken PNG: the first chunk is not a 13-byte IHDR");
  const std::uint32_t width = bigEndian(p + 16), height = bigEndian(p + 20);
  const int bitDepth = p[24], colourType = p[25];
  if (width == 0 || height == 0) fail(name, "broken PNG: zero width or height");
  if (width > kMaxImageSide || height > kMaxImageSide ||
      std::uint64_t{width} * height > kMaxImagePixels) {
    fail(name, std::to_string(width) + " x " + std::to_string(height) +
                   " pixels, above the limit of 16384 per side and 40 million in all");
  }
  if (bitDepth == 16) fail(name, "16-bit PNG; screenshots are 8-bit (convert it first)");
  const bool validType =
      colourType == 0 || colourType == 2 || colourType == 3 || colourType == 4 || colourType == 6;
  if (!validType) fail(name, "broken PNG: colour type " + std::to_string(colourType));

  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    fail(name, std::string("cannot decode: ") + image.message);
  if (image.width != width || image.height != height) {
    png_image_free(&image);
    fail(name, "broken PNG header");
  }
  // Read as RGBA, then drop alpha (not composed: as VTK's reader did for the baselines).
  image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(image));
  if (rgba.size() != std::size_t{width} * height * 4) {
    png_image_free(&image);
    fail(name, "unexpected decoded size");
  }
  if (!png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr))
    fail(name, std::string("cannot decode: ") + image.message);
  RgbImage out;
  out.width = static_cast<int>(width);
  out.height = static_cast<int>(height);
  out.rgb.resize(std::size_t{width} * height * 3);
  for (std::size_t i = 0, n = std::size_t{width} * height; i < n; ++i)
    std::memcpy(&out.rgb[i * 3], &rgba[i * 4], 3);
  return out;
}

RgbImage readPng(const std::string& path) {
  // A file larger than any PNG within the limits could be is refused before reading.
  const std::string bytes = readInputFile(path, "image", std::uint64_t{1} << 30);
  return decodePng(bytes, path);
}

std::string encodePng(const RgbImage& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3)
    throw InputError("cannot encode an empty or inconsistent image as PNG");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(img.width);
  image.height = static_cast<png_uint_32>(img.height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, img.rgb.data(), 0, nullptr))
    throw InputError(std::string("cannot encode PNG: ") + image.message);
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, img.rgb.data(), 0, nullptr))
    throw InputError(std::string("cannot encode PNG: ") + image.message);
  out.resize(size);
  return out;
}

void writePng(const std::string& path, const RgbImage& image) {
  writeFileAtomically(path, encodePng(image));
}

}  // namespace vtp
