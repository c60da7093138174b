#pragma once
// The text sidecar of a screenshot: every text the picture shows (titles, step lines,
// counts, legend entries, colour-bar titles, labels, verdicts, metrics), in drawing order,
// as JSON next to the PNG (NAME.png -> NAME.text.json). Screenshot tests compare it
// exactly, numbers within a stated tolerance, so a wrong verdict fails with a message a
// person can read, whatever the pixels say.

#include <string>
#include <vector>

namespace vtp {

struct ShownText {
  std::string kind;  // "text" (overlay), "label" (3D), "caption", "legend", "colorbar"
  std::string text;
};

struct ScreenshotText {
  int width = 0;
  int height = 0;
  std::vector<ShownText> texts;
};

// The sidecar of a PNG path: "dir/NAME.png" -> "dir/NAME.text.json".
std::string screenshotTextPath(const std::string& pngPath);

// Writes atomically / reads (InputError naming the file and field on a malformed one).
void writeScreenshotText(const std::string& path, const ScreenshotText& text);
ScreenshotText readScreenshotText(const std::string& path);

// Numbers inside texts compare equal when |a - b| <= kTextAbsoluteTolerance +
// kTextRelativeTolerance * max(|a|, |b|); every other character compares exactly.
inline constexpr double kTextRelativeTolerance = 1e-6;
inline constexpr double kTextAbsoluteTolerance = 1e-9;

// The differences of output against baseline, one readable line each (empty when equal):
//   text 7 (text), line 1: "thesis     miss" where the baseline has "thesis     HIT"
std::vector<std::string> compareScreenshotText(const ScreenshotText& output,
                                               const ScreenshotText& baseline);

}  // namespace vtp
