#pragma once
// A one-line progress bar on standard error, drawn only when it is a terminal.

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

#include "vtp/support/progress.h"

namespace vtp::cli {

class ProgressBar {
 public:
  ProgressBar();  // enabled when isatty(2)
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // A Progress whose report draws this bar (or nothing when disabled).
  Progress progress();
  void finish();  // ends the line

 private:
  void draw(double fraction, std::string_view stage);
  void note(std::string_view detail);
  bool enabled_ = false;
  bool drawn_ = false;
  bool justDrawn_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace vtp::cli
