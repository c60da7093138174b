#pragma once
// Screenshot comparison, the metric of the screenshot tests and of `vtp compare` (F3D's
// scheme on VTK 9.1): vtkImageDifference with Threshold 0, score = ThresholdedError, a
// sum over pixels of the per-pixel colour error (0 for identical images; it grows with
// the image size and with the size of the change).

#include <string>

namespace vtp {

// Default bound on the score for a pass. Re-renders here are pixel-identical (score 0);
// the bound leaves room for a few hundred pixels of anti-aliasing noise at 800x600.
inline constexpr double kDefaultImageThreshold = 50.0;

struct ImageComparison {
  double score = 0.0;   // ThresholdedError; 0 for identical images
  bool passed = false;  // score <= threshold
};

// Compares the PNG files a (the test output) and b (the baseline). Writes the difference
// image to diffOut when it is not empty (whether or not the comparison passes). Alpha
// channels are dropped. Throws std::runtime_error naming the file when one is missing or
// unreadable, and naming both with their sizes when the sizes differ.
ImageComparison compareImages(const std::string& a, const std::string& b,
                              double threshold = kDefaultImageThreshold,
                              const std::string& diffOut = {});

}  // namespace vtp
