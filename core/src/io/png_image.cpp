#include "vtp/io/png_image.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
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

// --- Palette images, decoded with libpng's low-level API: the simplified API maps an index
// beyond the PLTE chunk's entries to black without a word; here every index is checked.
// The libpng calls sit in a function with no C++ object in scope, since an error leaves it
// by longjmp.

struct MemoryReader {
  const unsigned char* data;
  std::size_t size;
  std::size_t at;
};

struct PngFailure {
  char message[200];
  std::jmp_buf jump;
};

extern "C" void readFromMemory(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (r->size - r->at < n) png_error(png, "read beyond end of data");
  std::memcpy(out, r->data + r->at, n);
  r->at += n;
}

extern "C" void onPngError(png_structp png, png_const_charp message) {
  auto* f = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(f->message, sizeof f->message, "%s", message);
  std::longjmp(f->jump, 1);
}

extern "C" void onPngWarning(png_structp, png_const_charp) {}

// Fills rows (a byte per pixel, the palette index) and palette; false with failure->message.
bool readPaletteIndices(const unsigned char* bytes, std::size_t size, std::uint32_t width,
                        png_bytep* rows, png_color* palette, int* paletteSize,
                        PngFailure* failure) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, failure, onPngError, onPngWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  MemoryReader reader{bytes, size, 0};
  if (setjmp(failure->jump) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, readFromMemory);
  png_read_info(png, info);
  png_set_packing(png);  // 1, 2 and 4-bit indices to a byte each
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != width) png_error(png, "unexpected row size");
  png_colorp plte = nullptr;
  int entries = 0;
  if (png_get_PLTE(png, info, &plte, &entries) == 0 || entries <= 0)
    png_error(png, "palette image without a PLTE chunk");
  std::memcpy(palette, plte, sizeof(png_color) * static_cast<std::size_t>(entries));
  *paletteSize = entries;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

RgbImage decodePalette(const std::string& bytes, const std::string& name, std::uint32_t width,
                       std::uint32_t height) {
  std::vector<std::uint8_t> indices(std::size_t{width} * height);
  std::vector<png_bytep> rows(height);
  for (std::uint32_t y = 0; y < height; ++y)
    rows[y] = indices.data() + std::size_t{y} * width;
  png_color palette[256];
  int entries = 0;
  PngFailure failure{};
  if (!readPaletteIndices(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), width,
                          rows.data(), palette, &entries, &failure))
    fail(name, std::string("cannot decode: ") +
                   (failure.message[0] != 0 ? failure.message : "out of memory"));
  RgbImage out;
  out.width = static_cast<int>(width);
  out.height = static_cast<int>(height);
  out.rgb.resize(indices.size() * 3);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= entries)
      fail(name, "broken PNG: pixel (" + std::to_string(i % width) + ", " +
                     std::to_string(i / width) + ") has palette index " +
                     std::to_string(indices[i]) + ", but the palette has " +
                     std::to_string(entries) + " colours");
    const png_color& c = palette[indices[i]];
    out.rgb[i * 3] = c.red;
    out.rgb[i * 3 + 1] = c.green;
    out.rgb[i * 3 + 2] = c.blue;
  }
  return out;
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
  if (colourType == 3) return decodePalette(bytes, name, width, height);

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
