#include "vtp/visibility/cluster_order.h"

#include <algorithm>
#include <numeric>

namespace vtp {
namespace {

void split(const std::vector<Ball>& spheres, std::uint32_t* first, std::uint32_t* last,
           std::uint32_t clusterSize) {
  const auto count = static_cast<std::uint32_t>(last - first);
  if (count <= clusterSize) return;
  Vec3 lo = spheres[*first].center, hi = lo;
  for (const std::uint32_t* s = first; s != last; ++s) {
    const Vec3& c = spheres[*s].center;
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  const Vec3 e = hi - lo;
  const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
  const auto key = [&](std::uint32_t s) {
    const Vec3& c = spheres[s].center;
    return axis == 0 ? c.x : (axis == 1 ? c.y : c.z);
  };
  // The split nearest the middle that keeps whole clusters on the left.
  const std::uint32_t clustersHere = (count + clusterSize - 1) / clusterSize;
  const std::uint32_t mid = (clustersHere / 2) * clusterSize;
  std::nth_element(first, first + mid, last, [&](std::uint32_t a, std::uint32_t b) {
    const double ka = key(a), kb = key(b);
    return ka < kb || (ka == kb && a < b);
  });
  split(spheres, first, first + mid, clusterSize);
  split(spheres, first + mid, last, clusterSize);
}

}  // namespace

std::vector<std::uint32_t> clusterOrder(const std::vector<Ball>& spheres,
                                        std::uint32_t clusterSize) {
  std::vector<std::uint32_t> order(spheres.size());
  std::iota(order.begin(), order.end(), 0u);
  if (clusterSize > 0 && !order.empty())
    split(spheres, order.data(), order.data() + order.size(), clusterSize);
  return order;
}

}  // namespace vtp
