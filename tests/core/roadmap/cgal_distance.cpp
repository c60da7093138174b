#include "cgal_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <limits>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace vtp::oracle {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Segment3 = Kernel::Segment_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const Vec3& v) {
  return {v.x, v.y, v.z};
}

std::vector<Triangle> triangles(const TriangleMesh& mesh) {
  std::vector<Triangle> out;
  out.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Triangle tri(toPoint(mesh.vertices[t[0]]), toPoint(mesh.vertices[t[1]]),
                       toPoint(mesh.vertices[t[2]]));
    if (!tri.is_degenerate()) out.push_back(tri);
  }
  return out;
}

}  // namespace

std::vector<double> cgalDistances(const TriangleMesh& mesh, const std::vector<Ball>& spheres) {
  const std::vector<Triangle> tris = triangles(mesh);
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  std::vector<double> out;
  out.reserve(spheres.size());
  for (const Ball& b : spheres)
    out.push_back(std::sqrt(tree.squared_distance(toPoint(b.center))));
  return out;
}

struct CgalClearance::Impl {
  std::vector<Triangle> tris;
  Tree tree;
  explicit Impl(const TriangleMesh& mesh) : tris(triangles(mesh)), tree(tris.begin(), tris.end()) {
    tree.accelerate_distance_queries();
  }
};

CgalClearance::CgalClearance(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
CgalClearance::~CgalClearance() = default;

double CgalClearance::point(const Vec3& p) const {
  if (impl_->tris.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(impl_->tree.squared_distance(toPoint(p)));
}

double CgalClearance::segment(const Vec3& a, const Vec3& b, double cap) const {
  if (impl_->tris.empty()) return cap;
  const Point pa = toPoint(a), pb = toPoint(b);
  const CGAL::Bbox_3 box(std::min(a.x, b.x) - cap, std::min(a.y, b.y) - cap,
                         std::min(a.z, b.z) - cap, std::max(a.x, b.x) + cap,
                         std::max(a.y, b.y) + cap, std::max(a.z, b.z) + cap);
  std::vector<Primitive::Id> near;
  impl_->tree.all_intersected_primitives(box, std::back_inserter(near));
  double best2 = cap * cap;
  const bool isPoint = a == b;
  const Segment3 s(pa, pb);
  for (const Primitive::Id& id : near) {
    const Triangle& t = *id;
    if (!isPoint && CGAL::do_intersect(s, t)) return 0.0;
    best2 = std::min(best2, CGAL::squared_distance(pa, t));
    best2 = std::min(best2, CGAL::squared_distance(pb, t));
    if (isPoint) continue;
    for (int e = 0; e < 3; ++e)
      best2 = std::min(best2, CGAL::squared_distance(s, Segment3(t.vertex(e), t.vertex(e + 1))));
  }
  return std::sqrt(best2);
}

double CgalClearance::polyline(std::span<const Vec3> path, double cap) const {
  if (path.size() == 1) return std::min(cap, point(path[0]));
  double best = cap;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, segment(path[i], path[i + 1], best));
  return best;
}

}  // namespace vtp::oracle
