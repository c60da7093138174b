#include "vtp/io/screenshot_compare.h"

#include <filesystem>

#include "vtp/io/screenshot_text.h"

namespace vtp {

ScreenshotComparison compareScreenshot(const std::string& output, const std::string& baseline,
                                       const ImageCompareOptions& options,
                                       const std::string& diffOut, bool withText) {
  ScreenshotComparison r;
  r.pixels = compareImageFiles(output, baseline, options, diffOut);
  bool textOk = true;
  if (withText) {
    const std::string textA = screenshotTextPath(output), textB = screenshotTextPath(baseline);
    const bool hasA = std::filesystem::exists(textA), hasB = std::filesystem::exists(textB);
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
  return r;
}

}  // namespace vtp
