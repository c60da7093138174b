#pragma once
// An independent clearance check for the sampler's spheres: CGAL's AABB tree of the
// triangles (exact squared_distance on doubles), not Embree. In its own translation unit
// because CGAL compiles slowly.

#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/scene/triangle_mesh.h"

namespace vtp::oracle {

// Distance from every sphere center to the nearest triangle.
std::vector<double> cgalDistances(const TriangleMesh& mesh, const std::vector<Ball>& spheres);

}  // namespace vtp::oracle
