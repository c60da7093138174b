#include "cgal_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>

namespace vtp::oracle {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point point(const Vec3& v) {
  return {v.x, v.y, v.z};
}

}  // namespace

std::vector<double> cgalDistances(const TriangleMesh& mesh, const std::vector<Ball>& spheres) {
  std::vector<Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Triangle tri(point(mesh.vertices[t[0]]), point(mesh.vertices[t[1]]),
                       point(mesh.vertices[t[2]]));
    if (!tri.is_degenerate()) triangles.push_back(tri);
  }
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  std::vector<double> out;
  out.reserve(spheres.size());
  for (const Ball& b : spheres)
    out.push_back(std::sqrt(tree.squared_distance(point(b.center))));
  return out;
}

}  // namespace vtp::oracle
