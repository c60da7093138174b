#include "vtp/io/screenshot_compare.h"

#include <filesystem>

#include "vtp/io/screenshot_text.h"
#include "vtp/support/input_error.h"

namespace vtp {

ScreenshotComparison compareScreenshot(const std::string& output, const std::string& baseline,
                                       const ImageCompareOptions& options,
                                       const std::string& diffOut, bool withText,
                                       bool diffOnlyWhenDifferent) {
  ScreenshotComparison r;
  const RgbImage a = readScreenshotPng(output, "output");
  const RgbImage b = readScreenshotPng(baseline, "baseline");
  r.pixels = compareImages(a, b, options, output, baseline);
  bool textOk = true;
  if (withText) {
    const std::string textA = screenshotTextPath(output), textB = screenshotTextPath(baseline);
    // A name the file system cannot take (a 250-character shot's ".text.json") or a
    // symlink loop is an error naming the sidecar, not a raw std::filesystem message.
    const auto exists = [](const std::string& path) {
      std::error_code ec;
      const bool there = std::filesystem::exists(path, ec);
      if (ec)
        throw InputError("text sidecar \"" + path + "\": cannot be checked (" + ec.message() + ")");
      return there;
    };
    const bool hasA = exists(textA), hasB = exists(textB);
    if (!hasB) {
      if (hasA) r.textNote = "the baseline has no " + textB + "; text not compared";
    } else if (!hasA) {
      r.textNote = "the output has no " + textA + " (the baseline has one)";
      textOk = false;
    } else {
      r.textCompared = true;
      r.textDiffs = compareScreenshotText(readScreenshotText(textA), readScreenshotText(textB));
      textOk = r.textDiffs.empty();
    }
  }
  r.textPassed = textOk;
  r.passed = r.pixels.passed && textOk;
  if (!diffOut.empty() && (!diffOnlyWhenDifferent || !r.passed))
    writePng(diffOut, differenceImage(a, b, r.pixels, options));
  return r;
}

}  // namespace vtp
