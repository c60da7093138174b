#pragma once
// Screenshot comparison, the metric of the screenshot tests and of `vtp compare`.
//
// A pixel has changed when one of its channels differs by more than `tolerance` (of 255).
// The score is the largest share of changed pixels in any window x window square of the
// image (every position; the whole image when it is smaller), in per cent. It does not
// depend on the image's size: a change scores the same at 400 x 300 and at 1920 x 1080,
// and it sees a change as small as a digit (about 30 of 1,024 pixels: 3 %) or a 3 x 3
// marker (0.9 %) where a sum over the whole image would drown it. Re-renders on one
// machine are pixel-identical (score 0). docs/testing.md shows the perturbations the
// default bound rejects.

#include <string>
#include <vector>

#include "vtp/io/png_image.h"

namespace vtp {

struct ImageCompareOptions {
  int tolerance = 3;   // a channel difference above this changes the pixel (0..254)
  int window = 32;     // side of the scoring window in pixels (>= 4)
  double bound = 0.5;  // largest score (per cent) that passes: 5 pixels in one window
};

// One cluster of changed pixels (8 x 8 tiles that touch), as a box; inclusive corners.
struct ChangedRegion {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  long pixels = 0;       // changed pixels in the box
  int largestDelta = 0;  // the largest channel difference in the box
};

struct ImageComparison {
  double score = 0.0;   // per cent of the worst window; 0 for identical images
  bool passed = false;  // score <= bound
  int worstX = 0;       // top-left corner of the worst window
  int worstY = 0;
  long changedPixels = 0;              // over the whole image
  double changedPpm = 0.0;             // changed pixels per million
  std::vector<ChangedRegion> regions;  // largest first
};

// Compares a (the output) with b (the baseline). Throws InputError naming both images
// (nameA, nameB) and their sizes when the sizes differ, and std::invalid_argument on bad
// options.
ImageComparison compareImages(const RgbImage& a, const RgbImage& b,
                              const ImageCompareOptions& options = {},
                              const std::string& nameA = "the output",
                              const std::string& nameB = "the baseline");

// readPng, with the file's role ("output", "baseline") in front of its errors.
RgbImage readScreenshotPng(const std::string& path, const char* role);

// The files a and b read by readPng (errors name the file and its role: output, baseline).
// Writes the difference image to diffOut when it is not empty, whether or not they pass.
ImageComparison compareImageFiles(const std::string& a, const std::string& b,
                                  const ImageCompareOptions& options = {},
                                  const std::string& diffOut = {});

// The difference image: the baseline b in dim grey, each changed pixel in a heat colour
// (orange for a small difference to white for the largest), and a magenta box around each
// changed region, so a person sees at once where the pictures differ.
RgbImage differenceImage(const RgbImage& a, const RgbImage& b, const ImageComparison& result,
                         const ImageCompareOptions& options = {});

// One line per region ("x 186-193, y 515-528: 61 pixels, delta up to 212"), at most
// `limit` lines and a count of the rest.
std::string describeRegions(const ImageComparison& result, std::size_t limit = 8);

}  // namespace vtp
