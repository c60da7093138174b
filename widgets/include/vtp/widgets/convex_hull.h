#pragma once
// Convex hulls of sampled connection volumes, for display. Every volume the lab shows is
// conv(piece ∪ piece) of two planar pieces (hull_distance.h); its boundary is sampled
// (rim points inside the clip and the chord's end points) and the 3D hull is built.
// Robustness: epsilon. Points within 1e-9 of the scale of a face count as on it; a flat
// input (all points within that of a plane) gives its 2D hull as one fan of triangles;
// a collinear or single-point input gives no triangles.

#include <array>
#include <span>
#include <vector>

#include "vtp/geometry/ccc.h"
#include "vtp/geometry/hull_distance.h"
#include "vtp/geometry/vec3.h"

namespace vtp {

struct HullMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  bool flat = false;                          // a planar polygon, not a solid
};

// Incremental 3D convex hull (Clarkson-Shor order: input order). O(n * faces).
HullMesh convexHull(std::span<const Vec3> points);

// 2D convex hull (Andrew's monotone chain): the indices of its vertices, counter-clockwise
// from the least point (by x, then y), collinear and repeated points left out. Fewer than
// three distinct points give those, in that order. Used by the flat 3D hulls and by the
// view overlay's projected scene outline.
std::vector<std::size_t> convexHull2d(std::span<const std::array<double, 2>> points);

// Boundary samples of a piece: rim points inside the clip half-plane and the chord's two
// end points; a point piece gives itself, an empty piece nothing.
std::vector<Vec3> boundarySamples(const ClippedDisk& piece, int rimSamples = 96);

// The hull of two pieces, sampled.
HullMesh hullOfPieces(const ClippedDisk& a, const ClippedDisk& b, int rimSamples = 96);

// The connection volume of a CCC for display: for overlapping disks on non-parallel planes
// regions 1 to 4 (index k = region k), else region 1 = conv(D1 ∪ D2) alone. Shared by the
// Predicate Lab and the plan view's `obstacles` stage.
struct RegionMesh {
  int region = 1;
  HullMesh mesh;
};
std::vector<RegionMesh> cccRegionMeshes(const Ccc& c, int rimSamples = 96);

// Volume of a closed hull mesh (0 for flat ones); for tests.
double meshVolume(const HullMesh& m);

}  // namespace vtp
