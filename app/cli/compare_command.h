#pragma once
// `vtp compare`: compares two screenshots with the metric of the screenshot tests
// (vtkImageDifference, Threshold 0, ThresholdedError; see vtp/widgets/image_compare.h).
// Available only in builds with the GUI (VTP_BUILD_GUI), since it needs VTK.

#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct CompareOptions {
  std::string imageA;
  std::string imageB;
  std::optional<double> threshold;  // empty: the screenshot tests' default
  std::string diffPath;             // empty: no diff image
};

// Whether this build can compare images.
bool compareAvailable();

// Prints the score on out; returns kExitOk within the threshold, kExitDifferent beyond it,
// kExitError (after a message on err) when a file is missing or the sizes differ.
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
