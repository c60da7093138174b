#pragma once
// A coarse path for smoothing tests: start, inner nodes on disks with normal +x (radius r)
// at the given points, goal.

#include <cstdint>
#include <optional>
#include <vector>

#include "vtp/planning/path.h"

namespace vtp::testing_support {

inline CoarsePath diskPath(const Vec3& start, const std::vector<Vec3>& inner, const Vec3& goal,
                           double r) {
  CoarsePath c;
  c.nodes.push_back({start, kNoIndex, std::nullopt, kNoIndex});
  for (std::size_t k = 0; k < inner.size(); ++k) {
    const Vec3 center{inner[k].x, 0.0, 0.0};
    c.nodes.push_back(
        {inner[k], static_cast<std::uint32_t>(k), Disk{center, {1, 0, 0}, r}, kNoIndex});
  }
  c.nodes.push_back({goal, kNoIndex, std::nullopt, kNoIndex});
  return c;
}

}  // namespace vtp::testing_support
