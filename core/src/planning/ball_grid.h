#pragma once
// BallGrid: point location among the roadmap's spheres (internal to the planner).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "vtp/geometry/ball.h"

namespace vtp::detail {

// A dense uniform grid over balls for point location: every ball is listed in each cell its
// bounding box overlaps (ids ascending), so the balls containing a point are among the
// ids of the point's one cell.
class BallGrid {
 public:
  void build(const std::vector<Ball>& balls) {
    if (balls.empty()) return;
    Aabb box;
    double radii = 0.0;
    for (const Ball& b : balls) {
      box.extend(b.center - Vec3{b.radius, b.radius, b.radius});
      box.extend(b.center + Vec3{b.radius, b.radius, b.radius});
      radii += b.radius;
    }
    lo_ = box.lo;
    const Vec3 ext = box.size();
    // Cells about the mean diameter, at most kMaxCells of them.
    double cell = std::max(2.0 * radii / static_cast<double>(balls.size()), 1e-9);
    auto count = [&](double c) {
      return (std::floor(ext.x / c) + 1) * (std::floor(ext.y / c) + 1) *
             (std::floor(ext.z / c) + 1);
    };
    while (count(cell) > kMaxCells)
      cell *= 1.25;
    inv_ = 1.0 / cell;
    n_[0] = static_cast<int>(std::floor(ext.x * inv_)) + 1;
    n_[1] = static_cast<int>(std::floor(ext.y * inv_)) + 1;
    n_[2] = static_cast<int>(std::floor(ext.z * inv_)) + 1;
    const std::size_t cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
    std::vector<std::uint32_t> fill(cells + 1, 0);
    auto forCells = [&](const Ball& b, auto&& f) {
      const Vec3 r{b.radius, b.radius, b.radius};
      int a[3], z[3];
      axisRange(b.center - r, b.center + r, a, z);
      for (int k = a[2]; k <= z[2]; ++k)
        for (int j = a[1]; j <= z[1]; ++j)
          for (int i = a[0]; i <= z[0]; ++i)
            f((static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i);
    };
    for (const Ball& b : balls)
      forCells(b, [&](std::size_t c) { ++fill[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c)
      fill[c + 1] += fill[c];
    begin_ = fill;
    ids_.resize(fill[cells]);
    for (std::uint32_t id = 0; id < balls.size(); ++id)
      forCells(balls[id], [&](std::size_t c) { ids_[fill[c]++] = id; });
  }

  // The candidate ids (ascending) for balls containing p; empty outside the grid.
  std::span<const std::uint32_t> candidates(const Vec3& p) const {
    if (begin_.empty()) return {};
    int c[3];
    const double v[3] = {p.x, p.y, p.z}, l[3] = {lo_.x, lo_.y, lo_.z};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((v[a] - l[a]) * inv_);
      if (!(f >= 0.0) || f >= n_[a]) return {};
      c[a] = static_cast<int>(f);
    }
    const std::size_t cell = (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
    return {ids_.data() + begin_[cell], begin_[cell + 1] - begin_[cell]};
  }

 private:
  static constexpr double kMaxCells = 4e6;
  void axisRange(const Vec3& a, const Vec3& b, int* from, int* to) const {
    const double x0[3] = {a.x, a.y, a.z}, x1[3] = {b.x, b.y, b.z}, l[3] = {lo_.x, lo_.y, lo_.z};
    for (int k = 0; k < 3; ++k) {
      from[k] = std::clamp(static_cast<int>(std::floor((x0[k] - l[k]) * inv_)), 0, n_[k] - 1);
      to[k] = std::clamp(static_cast<int>(std::floor((x1[k] - l[k]) * inv_)), 0, n_[k] - 1);
    }
  }
  Vec3 lo_;
  double inv_ = 1.0;
  int n_[3] = {0, 0, 0};
  std::vector<std::uint32_t> begin_, ids_;
};

}  // namespace vtp::detail
