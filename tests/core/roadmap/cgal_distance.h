#pragma once
// Independent clearance checks: CGAL's AABB tree of the triangles and CGAL's own distance
// functions on doubles, not Embree and not the project's triangle_distance.h. In its own
// translation unit because CGAL compiles slowly.

#include <memory>
#include <span>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/scene/triangle_mesh.h"

namespace vtp::oracle {

// Distance from every sphere center to the nearest triangle.
std::vector<double> cgalDistances(const TriangleMesh& mesh, const std::vector<Ball>& spheres);

// Distances from points and segments to a mesh. A segment's distance is the minimum over
// the triangles whose boxes meet the segment's box widened by `cap` of CGAL's
// Point_3-Triangle_3 distances of its end points, Segment_3-Segment_3 distances to the
// triangle's edges, and 0 where CGAL::do_intersect finds the segment crossing a triangle.
class CgalClearance {
 public:
  explicit CgalClearance(const TriangleMesh& mesh);
  ~CgalClearance();
  CgalClearance(const CgalClearance&) = delete;
  CgalClearance& operator=(const CgalClearance&) = delete;

  double point(const Vec3& p) const;
  // min(distance, cap).
  double segment(const Vec3& a, const Vec3& b, double cap) const;
  // Smallest segment distance along the polyline (its point when it has one), min with cap.
  double polyline(std::span<const Vec3> path, double cap) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp::oracle
