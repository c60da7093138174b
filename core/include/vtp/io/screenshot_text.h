#pragma once
// The text sidecar of a screenshot: every text the picture shows (titles, step lines,
// counts, legend entries, colour-bar titles, labels, verdicts, metrics), in drawing order,
// as JSON next to the PNG (NAME.png -> NAME.text.json). Screenshot tests compare it
// exactly, numbers within a stated tolerance, so a wrong verdict fails with a message a
// person can read, whatever the pixels say.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace vtp {

// Where a text (or an inset) is drawn: pixels of the image, x right and y down from the
// top-left corner, [left, top) to [right, bottom).
struct PixelBox {
  int left = 0, top = 0, right = 0, bottom = 0;
  bool operator==(const PixelBox&) const = default;
};

struct ShownText {
  ShownText() = default;
  ShownText(std::string k, std::string t, std::optional<PixelBox> b = std::nullopt)
      : kind(std::move(k)), text(std::move(t)), box(b) {}
  // "text" (overlay), "label" (3D), "caption", "legend", "colorbar", and "inset" (a
  // smaller view drawn over the scene: the camera's view, the axes)
  std::string kind;
  std::string text;
  std::optional<PixelBox> box;  // where it is drawn; a legend entry: the whole legend
};

struct ScreenshotText {
  int width = 0;
  int height = 0;
  std::vector<ShownText> texts;
};

// The sidecar of a PNG path: "dir/NAME.png" -> "dir/NAME.text.json".
std::string screenshotTextPath(const std::string& pngPath);

// Writes atomically / reads (InputError naming the file and field on a malformed one).
// screenshotTextBytes: the bytes writeScreenshotText writes (for a PNG and its sidecar
// written together, both or neither).
void writeScreenshotText(const std::string& path, const ScreenshotText& text);
std::string screenshotTextBytes(const ScreenshotText& text);
ScreenshotText readScreenshotText(const std::string& path);

// Numbers inside texts compare equal when |a - b| <= kTextAbsoluteTolerance +
// kTextRelativeTolerance * max(|a|, |b|); every other character compares exactly.
inline constexpr double kTextRelativeTolerance = 1e-6;
inline constexpr double kTextAbsoluteTolerance = 1e-9;

// Boxes compare equal when no side moved by more than this many pixels.
inline constexpr int kTextBoxTolerance = 2;

// The differences of output against baseline, one readable line each (empty when equal):
//   text 7 (text), line 1: "thesis     miss" where the baseline has "thesis     HIT"
//   text 12 (label) "O1": drawn at [410, 286, 431, 301] where the baseline has [...]
std::vector<std::string> compareScreenshotText(const ScreenshotText& output,
                                               const ScreenshotText& baseline);

// What makes a 3D label hard to read, one line each (empty when none): a label (or
// caption) that runs off the image, lies under an overlay (a text, the legend, a colour
// bar, an inset) or overlaps another label. Texts without a box are not checked.
std::vector<std::string> screenshotLayoutProblems(const ScreenshotText& shot);

}  // namespace vtp
