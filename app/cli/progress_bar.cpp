#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace vtp::cli {

namespace {

// VTP_PROGRESS_EVERY_S: the plain lines' interval in seconds (default 10; 0.1 to 3600).
std::chrono::steady_clock::duration logInterval() {
  double s = 10.0;
  if (const char* v = std::getenv("VTP_PROGRESS_EVERY_S")) {
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    if (end != v && *end == '\0' && x >= 0.1 && x <= 3600.0) s = x;
  }
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

}  // namespace

ProgressBar::ProgressBar() : enabled_(isatty(2) != 0), every_(logInterval()) {}

Progress ProgressBar::progress() {
  Progress p;
  if (enabled_) {
    p.report = [this](double f, std::string_view stage) { draw(f, stage); };
    p.note = [this](std::string_view detail) { note(detail); };
  } else {
    p.report = [this](double f, std::string_view stage) { log(f, stage); };
  }
  return p;
}

void ProgressBar::log(double fraction, std::string_view stage) {
  using namespace std::chrono;
  const auto now = steady_clock::now();
  if (now - start_ < every_ || now - logged_ < every_) return;
  logged_ = now;
  std::fprintf(stderr, "progress: %.*s %d %% after %lld s\n", static_cast<int>(stage.size()),
               stage.data(), static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0),
               static_cast<long long>(std::llround(duration<double>(now - start_).count())));
  std::fflush(stderr);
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
