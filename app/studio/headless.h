#pragma once
// Headless rendering of vtp-studio (needs an X server, no window is shown): one screenshot
// (--screenshot OUT.png) or a screenshot suite (--shots MANIFEST --out DIR) in one process.
// Each PNG gets its text sidecar (vtp/io/screenshot_text.h). A suite loads each scenario,
// builds its roadmap and plans its query once for all of its shots.

#include <iosfwd>
#include <string>

#include "studio_options.h"

namespace vtp::studio {

// --screenshot: 0 on success, 2 after a message on err.
int runScreenshot(const StudioOptions& options, std::ostream& err);

// --explain without --screenshot: the Explain panel's text of the stage and step to the
// file (atomically) or, for "-", to out; no X server needed. 0 on success, 2 after a
// message on err.
int runExplain(const StudioOptions& options, std::ostream& out, std::ostream& err);

// --shots: renders every shot (a failing shot is named on err, its old output removed, and
// the others still rendered); prints one line per shot on out. 0 when every shot rendered,
// 2 otherwise.
int runShots(const std::string& manifest, const std::string& outDir, std::ostream& out,
             std::ostream& err);

}  // namespace vtp::studio
