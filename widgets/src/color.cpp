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

}  // namespace vtp
