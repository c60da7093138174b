#include "compare_command.h"

#include <filesystem>
#include <ostream>
#include <sstream>

#include "error_text.h"
#include "exit_codes.h"
#include "vtp/io/screenshot_compare.h"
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

}  // namespace

void printComparison(const ScreenshotComparison& c, const ImageCompareOptions& options,
                     const std::string& baseline, std::ostream& out) {
  const ImageComparison& r = c.pixels;
  out << "score " << shortNumber(r.score) << " % (bound " << shortNumber(options.bound)
      << " %): " << (r.passed ? "within the bound" : "DIFFERENT") << '\n';
  if (r.changedPixels > 0) {
    out << "  " << r.changedPixels << " changed pixels (" << shortNumber(r.changedPpm)
        << " ppm; channel tolerance " << options.tolerance << "), worst " << options.window << "x"
        << options.window << " window at x " << r.worstX << ", y " << r.worstY << "; regions:\n"
        << describeRegions(r);
  }
  if (c.textCompared && c.textDiffs.empty()) {
    out << "text: identical (" << screenshotTextPath(baseline) << ")\n";
  } else if (c.textCompared) {
    out << "text: DIFFERENT (" << c.textDiffs.size()
        << (c.textDiffs.size() == 1 ? " difference" : " differences") << " from "
        << screenshotTextPath(baseline) << ")\n";
    for (const std::string& d : c.textDiffs)
      out << "  " << d << '\n';
  } else if (!c.textNote.empty()) {
    out << "text: " << (c.textPassed ? "" : "DIFFERENT: ") << c.textNote << '\n';
  }
}

int runCompare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  try {
    if (o.oldThreshold)
      throw InputError(
          "--threshold was the bound on vtkImageDifference's ThresholdedError, which grew with "
          "the image and missed small changes; the score is now the largest share of changed "
          "pixels in a 32 x 32 window, in per cent: use --bound PERCENT (default 0.5)");
    // The inputs are the two PNGs and their text sidecars (a --diff onto a sidecar replaced
    // it with the difference image).
    if (!o.diffPath.empty())
      requireOutputPath(
          o.diffPath, "--diff",
          {o.imageA, o.imageB, screenshotTextPath(o.imageA), screenshotTextPath(o.imageB)});
    if (!std::filesystem::exists(o.imageB) && std::filesystem::exists(o.imageA))
      throw InputError("baseline image not found: \"" + o.imageB + "\"; a new shot? Look at " +
                       o.imageA +
                       " (and its .text.json), then copy both there, or run `vtp compare-dir "
                       "BASELINES OUTPUTS --update` after reviewing its report");
    ImageCompareOptions options;
    if (o.bound) options.bound = *o.bound;
    if (o.tolerance) options.tolerance = *o.tolerance;
    if (o.window) options.window = *o.window;
    const ScreenshotComparison c =
        compareScreenshot(o.imageA, o.imageB, options, o.diffPath, !o.noText);
    printComparison(c, options, o.imageB, out);
    return c.passed ? kExitOk : kExitDifferent;
  } catch (const std::exception& e) {
    err << "vtp compare: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
