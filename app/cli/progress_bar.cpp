#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>

namespace vtp::cli {

ProgressBar::ProgressBar() : enabled_(isatty(2) != 0) {}

Progress ProgressBar::progress() {
  Progress p;
  if (enabled_) {
    p.report = [this](double f, std::string_view stage) { draw(f, stage); };
    p.note = [this](std::string_view detail) { note(detail); };
  }
  return p;
}

void ProgressBar::draw(double fraction, std::string_view stage) {
  const auto now = std::chrono::steady_clock::now();
  // Redraw at most 10 times a second, but always on a new stage and at the end.
  if (stage == stage_ && fraction < 1.0 && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  stage_ = stage;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%-10.*s [%s] %3d%%\x1b[K", static_cast<int>(stage.size()), stage.data(),
               bar.c_str(), static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0));
  std::fflush(stderr);
  drawn_ = true;
  justDrawn_ = true;
}

void ProgressBar::note(std::string_view detail) {
  if (!justDrawn_) return;  // the bar was not redrawn for this report
  justDrawn_ = false;
  // After the bar, on the same line; the line is cleared to its end.
  std::fprintf(stderr, "  %.*s\x1b[K", static_cast<int>(std::min<std::size_t>(detail.size(), 70)),
               detail.data());
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace vtp::cli
