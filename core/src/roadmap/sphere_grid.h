#pragma once
// A hashed uniform grid of points (sphere centers or sample points) for the sampler's
// nearest-center and containment queries. Queries visit the 27 cells around a point, so
// they are exact for distances up to the cell size. Not thread-safe for insert; const
// queries may run concurrently.

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "vtp/geometry/vec3.h"

namespace vtp::detail {

class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell > 0.0 ? cell : 1.0), inv_(1.0 / cell_) {}

  double cell() const { return cell_; }

  void insert(std::uint32_t id, const Vec3& p) {
    cells_[key(coord(p.x), coord(p.y), coord(p.z))].push_back(id);
  }

  // Calls f(id) for every point in the 27 cells around p (ids in insertion order per cell).
  template <class F>
  void forEachNear(const Vec3& p, F&& f) const {
    const std::int64_t cx = coord(p.x), cy = coord(p.y), cz = coord(p.z);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (const std::uint32_t id : it->second)
            f(id);
        }
  }

 private:
  std::int64_t coord(double v) const { return static_cast<std::int64_t>(std::floor(v * inv_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto m = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffff;
    };
    return (m(x) << 42) | (m(y) << 21) | m(z);
  }
  double cell_;
  double inv_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace vtp::detail
