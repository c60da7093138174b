#include "vtp/widgets/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace vtp {
namespace {

struct Face {
  std::array<int, 3> v;
  Vec3 normal;  // unit, outward
  double offset = 0.0;
  bool alive = true;
};

Face makeFace(const std::vector<Vec3>& p, int a, int b, int c) {
  Face f{{a, b, c}, normalized(cross(p[b] - p[a], p[c] - p[a])), 0.0, true};
  f.offset = dot(f.normal, p[a]);
  return f;
}

double scaleOf(std::span<const Vec3> pts) {
  double s = 1.0;
  for (const Vec3& p : pts)
    s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return s;
}

// The 2D hull of points in the plane through o spanned by u, v, as one fan of triangles.
HullMesh flatHull(std::span<const Vec3> pts, const Vec3& o, const Vec3& u, const Vec3& v) {
  std::vector<std::array<double, 2>> q;
  q.reserve(pts.size());
  for (const Vec3& p : pts)
    q.push_back({dot(p - o, u), dot(p - o, v)});
  HullMesh m;
  m.flat = true;
  for (const std::size_t i : convexHull2d(q))
    m.vertices.push_back(pts[i]);
  for (int i = 1; i + 1 < static_cast<int>(m.vertices.size()); ++i)
    m.triangles.push_back({0, i, i + 1});
  return m;
}

}  // namespace

std::vector<std::size_t> convexHull2d(std::span<const std::array<double, 2>> points) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::size_t a, std::size_t b) { return points[a] == points[b]; }),
              order.end());
  if (order.size() < 3) return order;
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    const std::array<double, 2>&p = points[o], &q = points[a], &r = points[b];
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  std::vector<std::size_t> hull(2 * order.size());
  std::size_t n = 0;
  for (const std::size_t i : order) {  // the lower chain, left to right
    while (n >= 2 && turn(hull[n - 2], hull[n - 1], i) <= 0.0)
      --n;
    hull[n++] = i;
  }
  for (std::size_t k = order.size() - 1, lower = n + 1; k-- > 0;) {  // the upper, back
    while (n >= lower && turn(hull[n - 2], hull[n - 1], order[k]) <= 0.0)
      --n;
    hull[n++] = order[k];
  }
  hull.resize(n - 1);  // the last is the first again
  return hull;
}

HullMesh convexHull(std::span<const Vec3> input) {
  HullMesh out;
  if (input.size() < 3) return out;
  const std::vector<Vec3> p(input.begin(), input.end());
  const int n = static_cast<int>(p.size());

  // Tolerances relative to the input's extent: a display mesh needs no more, and thin
  // (almost flat) inputs stay consistent.
  constexpr double kBig = 1e300;
  Vec3 lo{kBig, kBig, kBig}, hi{-kBig, -kBig, -kBig};
  for (const Vec3& q : p) {
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
  }
  const double extent = std::max(distance(lo, hi), 1e-300);
  const double eps = 1e-9 * std::max(extent, scaleOf(input) * 1e-3);
  const double flatEps = 1e-6 * extent;

  // Initial simplex: extreme point, farthest point, farthest from the line, from the plane.
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (p[i].x < p[i0].x) i0 = i;
  int i1 = i0;
  for (int i = 0; i < n; ++i)
    if (distanceSquared(p[i], p[i0]) > distanceSquared(p[i1], p[i0])) i1 = i;
  const Vec3 dir = normalized(p[i1] - p[i0]);
  auto lineDist = [&](int i) { return length(cross(p[i] - p[i0], dir)); };
  int i2 = i0;
  for (int i = 0; i < n; ++i)
    if (lineDist(i) > lineDist(i2)) i2 = i;
  if (distance(p[i1], p[i0]) <= flatEps || lineDist(i2) <= flatEps) return out;  // collinear
  const Vec3 nrm = normalized(cross(p[i1] - p[i0], p[i2] - p[i0]));
  auto planeDist = [&](int i) { return dot(nrm, p[i] - p[i0]); };
  int i3 = i0;
  for (int i = 0; i < n; ++i)
    if (std::abs(planeDist(i)) > std::abs(planeDist(i3))) i3 = i;
  if (std::abs(planeDist(i3)) <= flatEps) return flatHull(input, p[i0], dir, cross(nrm, dir));

  // Tetrahedron with outward faces; `owner` maps each directed edge to its face.
  std::vector<Face> faces;
  std::map<std::pair<int, int>, int> owner;
  auto addFace = [&](int a, int b, int c) {
    const int f = static_cast<int>(faces.size());
    faces.push_back(makeFace(p, a, b, c));
    owner[{a, b}] = f;
    owner[{b, c}] = f;
    owner[{c, a}] = f;
  };
  if (planeDist(i3) > 0) std::swap(i1, i2);
  addFace(i0, i1, i2);
  addFace(i0, i3, i1);
  addFace(i1, i3, i2);
  addFace(i2, i3, i0);

  // Add the points one by one: the connected set of faces a point sees (grown from the
  // face it sees best) is removed and the horizon is closed with new faces.
  std::vector<char> isVisible;
  std::vector<int> visible, stack;
  std::vector<std::pair<int, int>> horizon;
  for (int i = 0; i < n; ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    int best = -1;
    double bestDist = eps;
    for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
      if (!faces[f].alive) continue;
      const double d = dot(faces[f].normal, p[i]) - faces[f].offset;
      if (d > bestDist) bestDist = d, best = f;
    }
    if (best < 0) continue;
    isVisible.assign(faces.size(), 0);
    visible.clear();
    stack.assign(1, best);
    isVisible[best] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      visible.push_back(f);
      const auto& v = faces[f].v;
      for (int e = 0; e < 3; ++e) {
        const auto it = owner.find({v[(e + 1) % 3], v[e]});
        if (it == owner.end()) continue;
        const int g = it->second;
        if (isVisible[g] || dot(faces[g].normal, p[i]) - faces[g].offset <= eps) continue;
        isVisible[g] = 1;
        stack.push_back(g);
      }
    }
    horizon.clear();
    for (int f : visible) {
      const auto& v = faces[f].v;
      for (int e = 0; e < 3; ++e) {
        const auto it = owner.find({v[(e + 1) % 3], v[e]});
        if (it == owner.end() || !isVisible[it->second]) horizon.push_back({v[e], v[(e + 1) % 3]});
      }
    }
    for (int f : visible) {
      faces[f].alive = false;
      const auto& v = faces[f].v;
      for (int e = 0; e < 3; ++e)
        owner.erase({v[e], v[(e + 1) % 3]});
    }
    for (const auto& [a, b] : horizon)
      addFace(a, b, i);
  }

  // Compact: keep used vertices only.
  std::vector<int> remap(n, -1);
  for (const Face& f : faces) {
    if (!f.alive) continue;
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      int& r = remap[f.v[k]];
      if (r < 0) {
        r = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p[f.v[k]]);
      }
      t[k] = r;
    }
    out.triangles.push_back(t);
  }
  return out;
}

std::vector<Vec3> boundarySamples(const ClippedDisk& piece, int rimSamples) {
  std::vector<Vec3> out;
  if (piece.empty()) return out;
  const Disk& d = piece.disk;
  if (d.radius <= 0.0) return {d.center};
  const Vec3 u = anyPerpendicular(d.normal);
  const Vec3 v = cross(d.normal, u);
  const bool clip = piece.clipped && piece.clipOffset < d.radius;
  for (int k = 0; k < rimSamples; ++k) {
    const double t = 2.0 * std::numbers::pi * k / rimSamples;
    const Vec3 q = d.center + (u * std::cos(t) + v * std::sin(t)) * d.radius;
    if (!clip || dot(piece.clipDir, q - d.center) <= piece.clipOffset) out.push_back(q);
  }
  if (clip) {
    // The chord's end points, where the clip line meets the rim.
    const Vec3 w = normalized(cross(d.normal, piece.clipDir));
    const double h =
        std::sqrt(std::max(0.0, d.radius * d.radius - piece.clipOffset * piece.clipOffset));
    const Vec3 mid = d.center + piece.clipDir * piece.clipOffset;
    out.push_back(mid + w * h);
    out.push_back(mid - w * h);
  }
  return out;
}

HullMesh hullOfPieces(const ClippedDisk& a, const ClippedDisk& b, int rimSamples) {
  std::vector<Vec3> pts = boundarySamples(a, rimSamples);
  const std::vector<Vec3> pb = boundarySamples(b, rimSamples);
  pts.insert(pts.end(), pb.begin(), pb.end());
  return convexHull(pts);
}

double meshVolume(const HullMesh& m) {
  if (m.flat) return 0.0;
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  return v / 6.0;
}

std::vector<RegionMesh> cccRegionMeshes(const Ccc& c, int rimSamples) {
  std::vector<RegionMesh> out;
  if (hasRegions(c)) {
    for (int k = 1; k <= 4; ++k) {
      const auto pieces = regionPieces(c, k);
      out.push_back({k, hullOfPieces(pieces[0], pieces[1], rimSamples)});
    }
  } else {
    out.push_back({1, hullOfPieces(ClippedDisk::whole(c.a), ClippedDisk::whole(c.b), rimSamples)});
  }
  return out;
}

}  // namespace vtp
