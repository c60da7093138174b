#pragma once
// A one-line progress bar on standard error when it is a terminal. When it is not (a log
// file, a pipe, a batch job), work that lasts longer than 10 s prints a plain line every
// 10 s instead ("progress: visibility 34 % after 52 s"; VTP_PROGRESS_EVERY_S sets the
// interval): a 9-minute build said nothing.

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
  void log(double fraction, std::string_view stage);
  bool enabled_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point logged_{};
  std::chrono::steady_clock::duration every_;  // VTP_PROGRESS_EVERY_S, default 10 s
  bool drawn_ = false;
  bool justDrawn_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace vtp::cli
