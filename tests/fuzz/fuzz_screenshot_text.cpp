// libFuzzer harness: the screenshot text sidecar (io/screenshot_text.h), as `vtp compare`
// reads it next to a PNG. Every input is a sidecar or an InputError naming the field; an
// accepted sidecar compares equal to itself, and its comparison with a fixed baseline (whose
// texts hold numbers, so the number-aware comparison runs) never fails.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "vtp/io/screenshot_text.h"
#include "vtp/support/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      "/tmp/vtp_fuzz_text_" + std::to_string(static_cast<long>(getpid())) + ".text.json";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const vtp::ScreenshotText t = vtp::readScreenshotText(path);
    if (!vtp::compareScreenshotText(t, t).empty()) std::abort();  // equal to itself
    vtp::ScreenshotText baseline;
    baseline.width = 800;
    baseline.height = 600;
    baseline.texts = {{"text", "step 3 of 8: expanded portal 12  g = 1.25  f = 4.5e-3"},
                      {"legend", "closed set (41)"},
                      {"caption", "gap -0.000 m, 1e308, nan, 0x1p3"}};
    (void)vtp::compareScreenshotText(t, baseline);
    (void)vtp::compareScreenshotText(baseline, t);
  } catch (const vtp::InputError&) {
  }
  return 0;
}
