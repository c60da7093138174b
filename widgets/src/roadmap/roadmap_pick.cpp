// Picking in the roadmap view: the element under a display point (sphere, portal, graph
// edge, mesh), by its own ray tests against what is shown; and the Inspector's text for it.

#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "../component_rank.h"
#include "../view_text.h"
#include "roadmap_view_impl.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;
using view_text::vec;
using namespace roadmap_detail;

namespace {

// Ray parameter of the first entry into the ball (or 0 when the origin is inside).
std::optional<double> rayBall(const Vec3& o, const Vec3& d, const Ball& b) {
  const Vec3 oc = o - b.center;
  const double bq = dot(oc, d);
  const double c = dot(oc, oc) - b.radius * b.radius;
  const double disc = bq * bq - c;
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t0 = -bq - s, t1 = -bq + s;
  if (t1 < 0.0) return std::nullopt;
  return std::max(t0, 0.0);
}

std::optional<double> rayDisk(const Vec3& o, const Vec3& d, const Disk& k) {
  const double den = dot(k.normal, d);
  if (std::abs(den) < 1e-12) return std::nullopt;
  const double t = dot(k.normal, k.center - o) / den;
  if (t < 0.0 || distanceSquared(o + d * t, k.center) > k.radius * k.radius) return std::nullopt;
  return t;
}

}  // namespace

RoadmapPick RoadmapView::pick(double x, double y) const {
  const Impl& i = *impl_;
  RoadmapPick best;
  if (!i.map || i.scene->GetRenderWindow() == nullptr) return best;
  vtkRenderer* ren = i.scene;

  // The pick ray through the pixel, from the near to the far clipping plane.
  auto unproject = [ren](double px, double py, double z) {
    ren->SetDisplayPoint(px, py, z);
    ren->DisplayToWorld();
    const double* w = ren->GetWorldPoint();
    return Vec3{w[0] / w[3], w[1] / w[3], w[2] / w[3]};
  };
  auto project = [ren](const Vec3& p, double& px, double& py) {
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* dsp = ren->GetDisplayPoint();
    px = dsp[0];
    py = dsp[1];
  };
  const Vec3 o = unproject(x, y, 0.0);
  const Vec3 far = unproject(x, y, 1.0);
  const double len = length(far - o);
  if (!(len > 0.0)) return best;
  const Vec3 dir = (far - o) / len;

  // The mesh in front hides what is behind it.
  double limit = len;
  if (i.meshActor->GetVisibility()) {
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.0005);
    picker->PickFromListOn();
    picker->AddPickList(i.meshActor);
    if (picker->Pick(x, y, 0.0, ren) && picker->GetCellId() >= 0) {
      const double* p = picker->GetPickPosition();
      limit = dot(Vec3{p[0], p[1], p[2]} - o, dir);
    }
  }
  double bestT = limit;
  const Shown s = shown();

  // Spheres: the first one the ray enters.
  if (i.sphereActor->GetVisibility()) {
    for (std::size_t k = 0; k < s.spheres; ++k)
      if (auto t = rayBall(o, dir, i.map->spheres[k]); t && *t < bestT) {
        bestT = *t;
        best = {RoadmapPick::Kind::Sphere, static_cast<std::uint32_t>(k), o + dir * *t};
      }
  }
  // Portals: the first disk the ray crosses.
  if (i.portalActor->GetVisibility()) {
    for (std::size_t k = 0; k < s.portals; ++k)
      if (auto t = rayDisk(o, dir, i.map->portals[k].disk); t && *t < bestT) {
        bestT = *t;
        best = {RoadmapPick::Kind::Portal, static_cast<std::uint32_t>(k), o + dir * *t};
      }
  }
  // Graph: nodes within 6 pixels, else edges within 4 pixels (closest on screen).
  if (i.edgeActor->GetVisibility() || i.nodeActor->GetVisibility()) {
    constexpr double kNodePx = 6.0, kEdgePx = 4.0;
    double bestPx = kNodePx;
    auto depthOk = [&](const Vec3& p) { return dot(p - o, dir) <= limit; };
    if (i.nodeActor->GetVisibility()) {
      for (std::size_t k = 0; k < i.map->portals.size(); ++k) {
        const Vec3& c = i.map->portals[k].disk.center;
        double px, py;
        project(c, px, py);
        const double dpx = std::hypot(px - x, py - y);
        if (dpx < bestPx && depthOk(c)) {
          bestPx = dpx;
          best = {RoadmapPick::Kind::Portal, static_cast<std::uint32_t>(k), c};
        }
      }
    }
    if (best.kind == RoadmapPick::Kind::None && i.edgeActor->GetVisibility()) {
      bestPx = kEdgePx;
      for (std::size_t k = 0; k < s.edges; ++k) {
        const GraphEdge& e = i.map->edges[k];
        const Vec3& a = i.map->portals[e.portalA].disk.center;
        const Vec3& b = i.map->portals[e.portalB].disk.center;
        double ax, ay, bx, by;
        project(a, ax, ay);
        project(b, bx, by);
        const double vx = bx - ax, vy = by - ay;
        const double l2 = vx * vx + vy * vy;
        const double u =
            l2 > 0.0 ? std::clamp(((x - ax) * vx + (y - ay) * vy) / l2, 0.0, 1.0) : 0.0;
        const double dpx = std::hypot(ax + u * vx - x, ay + u * vy - y);
        const Vec3 p = lerp(a, b, u);
        if (dpx < bestPx && depthOk(p)) {
          bestPx = dpx;
          best = {RoadmapPick::Kind::Edge, static_cast<std::uint32_t>(k), p};
        }
      }
    }
  }
  return best;
}

std::string describePick(const Roadmap& map, const RoadmapPick& p, double lengthUnit) {
  const std::string u = std::string(" ") + lengthUnitName(lengthUnit);
  std::ostringstream out;
  switch (p.kind) {
    case RoadmapPick::Kind::None:
      return {};
    case RoadmapPick::Kind::Sphere: {
      if (p.index >= map.spheres.size()) return {};
      const Ball& b = map.spheres[p.index];
      out << "sphere " << p.index << "\n"
          << "center " << vec(b.center) << "\n"
          << "radius " << fixed(b.radius, 3) << u << "\n";
      if (p.index < map.insertions.size()) {
        const SphereInsertion& in = map.insertions[p.index];
        out << "inserted at step " << p.index + 1 << " (candidate " << in.candidate << ", "
            << in.rejectedBefore << " rejected before; coverage estimate "
            << fixed(static_cast<double>(in.coverageEstimate), 3) << ")\n";
      }
      std::size_t portals = 0;
      for (const Portal& q : map.portals)
        if (q.sphereA == p.index || q.sphereB == p.index) ++portals;
      out << "portals on it: " << portals << "\n";
      const std::uint32_t n = map.visibility.size();
      if (n == map.spheres.size() && n > 1) {
        double sum = 0.0, lo = 1.0, hi = 0.0;
        std::size_t zero = 0, full = 0;
        for (std::uint32_t j = 0; j < n; ++j) {
          if (j == p.index) continue;
          const double v = map.visibility.get(p.index, j);
          sum += v;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          zero += v == 0.0;
          full += v == 1.0;
        }
        out << "visibility row (" << n - 1 << " other spheres): mean " << fixed(sum / (n - 1), 3)
            << ", min " << fixed(lo, 3) << ", max " << fixed(hi, 3) << "\n"
            << "  fully hidden " << zero << ", fully visible " << full << "\n";
        // The table's blocks (docs/visibility.md): this sphere's cluster of 16 against each
        // cluster, stored as one value (all hidden or all visible) or pair by pair.
        const VisibilityTable& t = map.visibility;
        const std::uint32_t c = t.position(p.index) / VisibilityTable::kCluster;
        const VisibilityTable::BlockCounts k = t.blockCounts(c);
        out << "table cluster " << c << " (" << t.clusterCount() << " clusters of "
            << VisibilityTable::kCluster << "): its " << k.total() << " blocks with the others "
            << k.hidden << " all hidden, " << k.visible << " all visible, ";
        if (k.otherUniform > 0) out << k.otherUniform << " of one other value, ";
        out << k.stored << " pair by pair\n";
      } else {
        out << "no visibility table\n";
      }
      break;
    }
    case RoadmapPick::Kind::Portal: {
      if (p.index >= map.portals.size()) return {};
      const Portal& q = map.portals[p.index];
      out << "portal " << p.index << "\n"
          << "parents: spheres " << q.sphereA << " and " << q.sphereB << "\n"
          << "center " << vec(q.disk.center) << "\n"
          << "normal " << vec(q.disk.normal) << "\n"
          << "radius " << fixed(q.disk.radius, 3) << u << "\n";
      if (p.index < map.component.size())
        out << componentOfPortal(map, rankComponents(map), p.index) << "\n";
      std::size_t degree = 0;
      for (const GraphEdge& e : map.edges)
        if (e.portalA == p.index || e.portalB == p.index) ++degree;
      out << "graph degree " << degree << "\n";
      if (map.visibility.size() == map.spheres.size() && map.spheres.size() > 1)
        out << "V between its parents " << fixed(map.visibility.get(q.sphereA, q.sphereB), 3)
            << "\n";
      break;
    }
    case RoadmapPick::Kind::Edge: {
      if (p.index >= map.edges.size()) return {};
      const GraphEdge& e = map.edges[p.index];
      out << "edge " << p.index << "\n"
          << "portals " << e.portalA << " and " << e.portalB << "\n"
          << "parent sphere " << e.sphere << "\n"
          << "length " << fixed(e.length, 3) << u << "\n";
      if (e.portalA < map.component.size())
        out << componentOfPortal(map, rankComponents(map), e.portalA) << "\n";
      break;
    }
  }
  return out.str();
}

}  // namespace vtp
