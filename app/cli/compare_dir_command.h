#pragma once
// `vtp compare-dir BASELINES DIR`: every screenshot of a suite against its baseline (the
// pixels and the text sidecar, as `vtp compare`), one line per shot, an HTML report
// (side by side, difference image, score, text differences) and, after review, --update
// to take the outputs as the new baselines.

#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct CompareDirOptions {
  std::string baselines;  // folder of NAME.png (+ NAME.text.json)
  std::string outputs;    // folder the suite rendered into
  std::string report;     // empty: no report
  std::optional<double> bound;
  std::optional<int> tolerance;
  std::optional<int> window;
  bool allowNew = false;  // outputs without a baseline do not fail
  bool update = false;    // copy differing and new outputs over the baselines
};

// kExitOk when every baseline has a matching output (and, without --allow-new, every output
// a baseline); kExitDifferent when one differs or is missing; kExitError on bad folders or
// files. With --update: the baselines are replaced, then kExitOk.
int runCompareDir(const CompareDirOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
