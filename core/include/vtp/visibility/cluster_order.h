#pragma once
// The cluster order of the visibility table (docs/visibility.md): a permutation of the
// spheres in which every run of `clusterSize` positions is a compact group in space, so that
// the pairs between two such groups tend to share one verdict (a wall hides all of them, or
// none). Built by recursive median splits of the sphere centres along the longest axis of
// their bounding box, each split at a multiple of `clusterSize` (a k-d tree whose leaves are
// the clusters). Deterministic: ties are broken by sphere index.

#include <cstdint>
#include <vector>

#include "vtp/geometry/ball.h"

namespace vtp {

std::vector<std::uint32_t> clusterOrder(const std::vector<Ball>& spheres,
                                        std::uint32_t clusterSize);

}  // namespace vtp
