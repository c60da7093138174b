// libFuzzer harness: the PNG reader of `vtp compare` (io/png_image.h) on arbitrary bytes:
// an image within the documented limits, or an InputError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vtp/io/png_image.h"
#include "vtp/support/input_limits.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const vtp::RgbImage img = vtp::decodePng(bytes, "fuzz.png");
    if (img.width <= 0 || img.height <= 0 ||
        static_cast<std::uint64_t>(img.width) * img.height > vtp::kMaxImagePixels ||
        img.rgb.size() != static_cast<std::size_t>(img.width) * img.height * 3)
      std::abort();
  } catch (const vtp::InputError&) {
  }
  return 0;
}
