#pragma once
// One screenshot against its baseline: the pixels by the windowed score
// (vtp/io/image_compare.h) and, when the baseline has a text sidecar, every text
// (vtp/io/screenshot_text.h). Shared by `vtp compare` and `vtp compare-dir`.

#include <string>
#include <vector>

#include "vtp/io/image_compare.h"

namespace vtp {

struct ScreenshotComparison {
  ImageComparison pixels;
  bool textCompared = false;           // the baseline has a sidecar and the output too
  std::vector<std::string> textDiffs;  // one readable line each
  std::string textNote;                // why the text was not compared, or what is missing
  bool textPassed = true;              // false: differences, or the output's sidecar missing
  bool passed = false;                 // pixels within the bound, text equal (or not asked)
};

// The pixels as compareImageFiles, then the sidecars: a baseline sidecar without an output
// sidecar is a difference; an output sidecar without a baseline one is a note. withText
// false skips the text. The difference image goes to diffOut when it is not empty: always,
// or only when the shot differs (diffOnlyWhenDifferent). Each image is read once. Throws
// InputError on unreadable or malformed files.
ScreenshotComparison compareScreenshot(const std::string& output, const std::string& baseline,
                                       const ImageCompareOptions& options,
                                       const std::string& diffOut = {}, bool withText = true,
                                       bool diffOnlyWhenDifferent = false);

}  // namespace vtp
