#include "compare_command.h"

#include <filesystem>
#include <ostream>
#include <sstream>

#include "error_text.h"
#include "exit_codes.h"
#include "vtp/io/image_compare.h"
#include "vtp/io/screenshot_text.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"

namespace vtp::cli {
namespace {

std::string shortNumber(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// The sidecars' differences, or a line saying why they were not compared. Sets `differ`.
void compareText(const CompareOptions& o, std::ostream& out, bool& differ) {
  const std::string textA = screenshotTextPath(o.imageA);
  const std::string textB = screenshotTextPath(o.imageB);
  const bool hasA = std::filesystem::exists(textA), hasB = std::filesystem::exists(textB);
  if (!hasB) {
    if (hasA) out << "text: the baseline has no " << textB << "; not compared\n";
    return;
  }
  if (!hasA) {
    out << "text: DIFFERENT: the output has no " << textA << " (the baseline has one)\n";
    differ = true;
    return;
  }
  const std::vector<std::string> diffs =
      compareScreenshotText(readScreenshotText(textA), readScreenshotText(textB));
  if (diffs.empty()) {
    out << "text: identical (" << textB << ")\n";
    return;
  }
  differ = true;
  out << "text: DIFFERENT (" << diffs.size() << (diffs.size() == 1 ? " difference" : " differences")
      << " from " << textB << ")\n";
  for (const std::string& d : diffs)
    out << "  " << d << '\n';
}

}  // namespace

int runCompare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.oldThreshold)
      throw InputError(
          "--threshold was the bound on vtkImageDifference's ThresholdedError, which grew with "
          "the image and missed small changes; the score is now the largest share of changed "
          "pixels in a 32 x 32 window, in per cent: use --bound PERCENT (default 0.5)");
    if (!o.diffPath.empty()) requireOutputPath(o.diffPath, "--diff", {o.imageA, o.imageB});
    ImageCompareOptions options;
    if (o.bound) options.bound = *o.bound;
    if (o.tolerance) options.tolerance = *o.tolerance;
    if (o.window) options.window = *o.window;
    const ImageComparison r = compareImageFiles(o.imageA, o.imageB, options, o.diffPath);
    out << "score " << shortNumber(r.score) << " % (bound " << shortNumber(options.bound)
        << " %): " << (r.passed ? "within the bound" : "DIFFERENT") << '\n';
    if (r.changedPixels > 0) {
      out << "  " << r.changedPixels << " changed pixels (" << shortNumber(r.changedPpm)
          << " ppm; channel tolerance " << options.tolerance << "), worst " << options.window << "x"
          << options.window << " window at x " << r.worstX << ", y " << r.worstY << "; regions:\n"
          << describeRegions(r);
    }
    bool differ = !r.passed;
    if (!o.noText) compareText(o, out, differ);
    return differ ? kExitDifferent : kExitOk;
  } catch (const std::exception& e) {
    err << "vtp compare: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
