#pragma once
// `vtp compare`: compares a screenshot with its baseline, the pixels by the metric of
// vtp/io/image_compare.h and, when the baseline has a text sidecar (NAME.text.json), every
// text the picture shows (vtp/io/screenshot_text.h).

#include <iosfwd>
#include <optional>
#include <string>

#include "vtp/io/screenshot_compare.h"

namespace vtp::cli {

struct CompareOptions {
  std::string imageA;                  // the output
  std::string imageB;                  // the baseline
  std::optional<double> bound;         // empty: the default (0.5 % of a window)
  std::optional<int> tolerance;        // empty: the default (3 of 255)
  std::optional<int> window;           // empty: the default (32 pixels)
  std::optional<double> oldThreshold;  // --threshold: refused, the old metric's bound
  bool noText = false;                 // --no-text: do not compare the sidecars
  std::string diffPath;                // empty: no diff image
};

// Prints the score (and the changed regions and text differences) on out; returns kExitOk
// when the images match, kExitDifferent when they do not, kExitError (after a message on
// err) when a file is missing or malformed or the sizes differ.
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

// The score, the changed regions and the text's differences, as `vtp compare` prints them.
void printComparison(const ScreenshotComparison& c, const ImageCompareOptions& options,
                     const std::string& baseline, std::ostream& out);

}  // namespace vtp::cli
