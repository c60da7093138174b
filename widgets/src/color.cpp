#include "vtp/widgets/color.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vtp {

std::string hexName(const Color& c) {
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buffer;
}

namespace {

Color sample(const unsigned* hex, int n, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (n - 1);
  const int i = std::min(static_cast<int>(t), n - 2);
  const double f = t - i;
  const Color a = rgb(hex[i]), b = rgb(hex[i + 1]);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

}  // namespace

Color viridis(double t) {
  static constexpr unsigned kPoints[] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                         0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
  return sample(kPoints, 9, t);
}

Color plasma(double t) {
  static constexpr unsigned kPoints[] = {0x0D0887, 0x5302A3, 0x8B0AA5, 0xB83289,
                                         0xDB5C68, 0xF48849, 0xFEBC2A, 0xF0F921};
  return sample(kPoints, 8, t);
}

Color componentColor(std::size_t rank) {
  static constexpr unsigned kColors[kNamedComponents] = {0x56B4E9, 0xE69F00, 0x009E73, 0xCC79A7};
  return rank < kNamedComponents ? rgb(kColors[rank]) : rgb(0xD55E00);  // vermilion: the rest
}

}  // namespace vtp
