#include "vtp/roadmap/portal_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sphere_grid.h"

namespace vtp {

std::optional<Disk> intersectionCircle(const Ball& a, const Ball& b) {
  const Vec3 axis = b.center - a.center;
  const double d = length(axis);
  if (!(d > 0.0) || d >= a.radius + b.radius || d <= std::abs(a.radius - b.radius)) {
    return std::nullopt;
  }
  // Distance of the circle's plane from a's center, then Pythagoras.
  const double x = (d * d + a.radius * a.radius - b.radius * b.radius) / (2.0 * d);
  const double r2 = a.radius * a.radius - x * x;
  if (!(r2 > 0.0)) return std::nullopt;
  const Vec3 n = axis / d;
  return Disk{a.center + n * x, n, std::sqrt(r2)};
}

std::vector<Portal> computePortals(const std::vector<Ball>& spheres, double minPortalRadius) {
  std::vector<Portal> portals;
  if (spheres.size() < 2) return portals;
  double minRadius = std::numeric_limits<double>::infinity();
  for (const Ball& b : spheres)
    if (b.radius > 0.0) minRadius = std::min(minRadius, b.radius);
  if (!std::isfinite(minRadius)) return portals;

  // Grids per radius level: level L holds the spheres with radius in
  // (base 2^(L-1), base 2^L], in cells of 2 base 2^L. Each overlapping pair is found once,
  // from its smaller sphere a, in the level of the larger b: |ca - cb| < ra + rb <= 2 rb,
  // so b lies in one of the 27 cells around ca. Small spheres never scan the big cells of
  // the large ones' level, so the cost stays linear in the overlapping pairs.
  const auto levelOf = [minRadius](double r) {
    return std::max(0, static_cast<int>(std::ceil(std::log2(r / minRadius) - 1e-12)));
  };
  std::vector<detail::PointGrid> levels;
  std::vector<int> level(spheres.size());
  for (std::uint32_t k = 0; k < spheres.size(); ++k) {
    level[k] = levelOf(spheres[k].radius);
    while (static_cast<int>(levels.size()) <= level[k])
      levels.emplace_back(2.0 * minRadius * std::ldexp(1.0, static_cast<int>(levels.size())));
    levels[level[k]].insert(k, spheres[k].center);
  }
  // Smaller first; equal radii by index.
  const auto larger = [&](std::uint32_t b, std::uint32_t a) {
    return spheres[b].radius > spheres[a].radius ||
           (spheres[b].radius == spheres[a].radius && b > a);
  };

  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t a = 0; a < spheres.size(); ++a) {
    for (std::size_t l = static_cast<std::size_t>(level[a]); l < levels.size(); ++l) {
      levels[l].forEachNear(spheres[a].center, [&](std::uint32_t b) {
        if (larger(b, a) && intersects(spheres[a], spheres[b]))
          pairs.emplace_back(std::min(a, b), std::max(a, b));
      });
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [a, b] : pairs) {
    const std::optional<Disk> disk = intersectionCircle(spheres[a], spheres[b]);
    if (disk && disk->radius >= minPortalRadius) portals.push_back({*disk, a, b});
  }
  return portals;
}

std::vector<GraphEdge> computeEdges(const std::vector<Ball>& spheres,
                                    const std::vector<Portal>& portals) {
  // Portals of every sphere, in portal order.
  std::vector<std::vector<std::uint32_t>> incident(spheres.size());
  for (std::uint32_t p = 0; p < portals.size(); ++p) {
    incident[portals[p].sphereA].push_back(p);
    incident[portals[p].sphereB].push_back(p);
  }
  std::size_t count = 0;  // reserved exactly: no spare capacity on a large roadmap
  for (const std::vector<std::uint32_t>& ps : incident)
    count += ps.size() * (ps.size() - (ps.empty() ? 0 : 1)) / 2;
  std::vector<GraphEdge> edges;
  edges.reserve(count);
  for (std::uint32_t s = 0; s < spheres.size(); ++s) {
    const std::vector<std::uint32_t>& ps = incident[s];
    for (std::size_t u = 0; u < ps.size(); ++u)
      for (std::size_t v = u + 1; v < ps.size(); ++v) {
        const Portal& a = portals[ps[u]];
        const Portal& b = portals[ps[v]];
        edges.push_back({ps[u], ps[v], s, distance(a.disk.center, b.disk.center)});
      }
  }
  return edges;
}

std::uint32_t connectedComponents(std::size_t portalCount, const std::vector<GraphEdge>& edges,
                                  std::vector<std::uint32_t>& component) {
  // Union-find with path halving; the root is the smallest index of its set.
  std::vector<std::uint32_t> parent(portalCount);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (const GraphEdge& e : edges) {
    const std::uint32_t a = find(e.portalA), b = find(e.portalB);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  // Number the roots in portal order.
  component.assign(portalCount, 0);
  std::vector<std::uint32_t> id(portalCount, 0xffffffffu);
  std::uint32_t count = 0;
  for (std::uint32_t p = 0; p < portalCount; ++p) {
    const std::uint32_t r = find(p);
    if (id[r] == 0xffffffffu) id[r] = count++;
    component[p] = id[r];
  }
  return count;
}

}  // namespace vtp
