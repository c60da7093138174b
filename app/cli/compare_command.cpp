#include "compare_command.h"

#include <ostream>

#include "error_text.h"
#include "exit_codes.h"
#include "vtp/support/file_paths.h"

#ifdef VTP_HAVE_WIDGETS
#include "vtp/widgets/image_compare.h"
#endif

namespace vtp::cli {

#ifdef VTP_HAVE_WIDGETS

bool compareAvailable() {
  return true;
}

int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err) {
  try {
    if (!options.diffPath.empty())
      requireOutputPath(options.diffPath, "--diff", {options.imageA, options.imageB});
    const double threshold = options.threshold.value_or(kDefaultImageThreshold);
    const ImageComparison result =
        compareImages(options.imageA, options.imageB, threshold, options.diffPath);
    out << "score " << result.score << " threshold " << threshold << ": "
        << (result.passed ? "within threshold" : "DIFFERENT") << '\n';
    return result.passed ? kExitOk : kExitDifferent;
  } catch (const std::exception& e) {
    err << "vtp compare: " << errorText(e) << '\n';
    return kExitError;
  }
}

#else

bool compareAvailable() {
  return false;
}

int runCompare(const CompareOptions&, std::ostream&, std::ostream& err) {
  err << "vtp compare: unavailable in this build (it needs VTK; configure with "
         "-DVTP_BUILD_GUI=ON)\n";
  return kExitError;
}

#endif

}  // namespace vtp::cli
