// The obstacles stage (SPEC 7 `obstacles`): the edge tests so far, free and blocked, the
// selected one with its connection volume (CCC regions 1 to 4, or the oblique cone) and the
// thesis procedure's deciding step; picking an edge test on screen; the edge test as a
// Predicate Lab case.
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>

#include "vtp/geometry/ccc.h"
#include "vtp/widgets/convex_hull.h"

#include "../view_text.h"
#include "plan_view_impl.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

std::optional<PredicateCase> edgeTestCase(const Roadmap& map, const PlanRecords& plan,
                                          int edgeTest) {
  const auto& tests = plan.search.edgeTests;
  if (edgeTest < 0 || edgeTest >= static_cast<int>(tests.size()) || plan.query.obstacles.empty())
    return std::nullopt;
  const auto& t = tests[static_cast<std::size_t>(edgeTest)];
  const std::size_t P = map.portals.size();
  PredicateCase c;
  c.id = "edge-test-" + std::to_string(edgeTest + 1);
  const Vec3 a = searchNodePoint(map, plan, t.from), b = searchNodePoint(map, plan, t.to);
  if (t.from < P && t.to < P) {
    c.kind = CaseKind::CircleCircle;
    c.diskA = map.portals[t.from].disk;
    c.diskB = map.portals[t.to].disk;
  } else if (t.from < P || t.to < P) {
    c.kind = CaseKind::PointCircle;
    c.pointA = t.from < P ? b : a;
    c.diskB = map.portals[t.from < P ? t.from : t.to].disk;
  } else {
    c.kind = CaseKind::PointPoint;
    c.pointB = b;
  }
  if (c.kind != CaseKind::PointCircle)
    c.pointA = c.kind == CaseKind::PointPoint ? a : c.diskA.center;
  if (c.kind != CaseKind::PointPoint) c.pointB = c.diskB.center;
  std::size_t k = 0;
  if (t.obstacle >= 0 && t.obstacle < static_cast<int>(plan.query.obstacles.size())) {
    k = static_cast<std::size_t>(t.obstacle);
  } else {
    const Vec3 mid = (a + b) * 0.5;
    for (std::size_t i = 1; i < plan.query.obstacles.size(); ++i)
      if (distance(plan.query.obstacles[i].center, mid) <
          distance(plan.query.obstacles[k].center, mid))
        k = i;
  }
  const Ball& o = plan.query.obstacles[k];
  c.ball = Ball{o.center, o.radius + plan.query.cameraRadius};
  if (t.sphere != kNoIndex && t.sphere < map.spheres.size()) c.parent = map.spheres[t.sphere];
  return c;
}

void PlanView::Impl::drawObstacles() {
  const auto& tests = plan->search.edgeTests;
  const int n = std::clamp(step, 0, static_cast<int>(tests.size()));
  std::vector<Vec3> blocked, freeEnds;
  for (int k = 0; k < n; ++k) {
    const auto& t = tests[static_cast<std::size_t>(k)];
    auto& dst = t.blocked ? blocked : freeEnds;
    dst.push_back(searchNodePoint(*map(), *plan, t.from));
    dst.push_back(searchNodePoint(*map(), *plan, t.to));
  }
  if (!freeEnds.empty()) layers.addSegments("free edges", freeEnds, 0.8).color(kFreeEdge);
  if (!blocked.empty()) layers.addSegments("blocked edges", blocked, 1.4).color(kBlocked);
  // Named where drawn besides the step's own test (the highlight covers that one: at step 1
  // the legend named colours nothing showed).
  std::size_t freeShown = 0, blockedShown = 0;
  for (int k = 0; k + 1 < n; ++k)
    (tests[static_cast<std::size_t>(k)].blocked ? blockedShown : freeShown) += 1;
  if (freeShown > 0) entries.push_back({"edges tested: free", kFreeEdge});
  if (blockedShown > 0) entries.push_back({"edges tested: blocked", kBlocked});
  const int sel =
      selectedEdge >= 0 && selectedEdge < static_cast<int>(tests.size()) ? selectedEdge : n - 1;
  stepLine = "step " + std::to_string(n) + " of " + std::to_string(tests.size()) + " edge tests";
  // A test picked by a click is said where the step is (the caption alone named it, beside a
  // step line that still read as the step's own test: a new user's trial).
  if (selectedEdge >= 0 && sel != n - 1)
    stepLine +=
        ";  selected: edge test " + std::to_string(sel + 1) + " (click empty space for the step's)";
  if (sel < 0) return;
  const auto& t = tests[static_cast<std::size_t>(sel)];
  const std::size_t P = map()->portals.size();
  const Vec3 a = searchNodePoint(*map(), *plan, t.from), b = searchNodePoint(*map(), *plan, t.to);
  if (t.from < P && t.to < P) {
    const Ccc ccc{map()->portals[t.from].disk, map()->portals[t.to].disk};
    for (const RegionMesh& r : cccRegionMeshes(ccc, 48))
      layers.addHull("region " + std::to_string(r.region), r.mesh)
          .color(palette::kRegion[r.region])
          .opacity(0.6);
    layers.addDisk("edge disk A", ccc.a).color(palette::kDisk);
    layers.addDisk("edge disk B", ccc.b).color(palette::kDisk);
    if (hasRegions(ccc)) {
      entries.push_back({"region 1 (axis)", palette::kRegion[1]});
      entries.push_back({"region 2 (behind D1)", palette::kRegion[2]});
      entries.push_back({"region 3 (opposite 1)", palette::kRegion[3]});
      entries.push_back({"region 4 (behind D2)", palette::kRegion[4]});
    } else {
      entries.push_back({"CCC volume (disjoint disks)", palette::kRegion[1]});
    }
  } else if (t.from < P || t.to < P) {
    const std::uint32_t portal = t.from < P ? t.from : t.to;
    const Vec3 p = t.from < P ? b : a;
    layers
        .addHull("region 1", hullOfPieces(ClippedDisk::point(p),
                                          ClippedDisk::whole(map()->portals[portal].disk), 48))
        .color(palette::kRegion[1])
        .opacity(0.45);
    layers.addDisk("edge disk", map()->portals[portal].disk).color(palette::kDisk);
    entries.push_back({"oblique cone (point to circle)", palette::kRegion[1]});
  }
  const Vec3 ends[2] = {a, b};
  layers.addSegments("selected edge", ends, 2.0).color(palette::kHighlight);
  layers.raise("selected edge");  // over the fan of tested edges around it
  entries.push_back({selectedEdge >= 0 ? "the selected edge test" : "this step's edge test",
                     palette::kHighlight});
  // Named where it is: among hundreds of tested edges a small volume is hard to find.
  layers.addLabel("selected edge label", (a + b) * 0.5, "test " + std::to_string(sel + 1),
                  palette::kHighlight);
  auto nodeName = [&](std::uint32_t v) {
    return v == plan->search.startNode  ? std::string("start")
           : v == plan->search.goalNode ? std::string("goal")
                                        : "portal " + std::to_string(v);
  };
  captionLine = "edge test " + std::to_string(sel + 1) + ": " + nodeName(t.from) + " -> " +
                nodeName(t.to) +
                (t.blocked ? ", blocked by O" + std::to_string(t.obstacle) : ", free");
  captionLine += " (" + std::string(name(plan->query.strategy)) + ")";
  // The thesis procedure on the same edge and ball: which step decides, and where.
  if (const auto pc = edgeTestCase(*map(), *plan, sel)) {
    const PredicateResult pr = evaluate(*pc);
    captionLine += "\nthesis: step " + std::to_string(pr.thesis.step) + " decides " +
                   (pr.thesis.intersects ? "hit" : "miss");
    if (pr.thesis.region > 0)
      captionLine += " (ball center in region " + std::to_string(pr.thesis.region) + ")";
    captionLine += ";  hull: " + std::string(pr.hull ? "hit" : "miss") + ", gap " +
                   fixed(pr.gap, lengthDecimals(3, plan->lengthUnit)) + " " +
                   lengthUnitName(plan->lengthUnit);
  }
}

int PlanView::pickEdgeTest(double x, double y) const {
  const Impl& i = *impl_;
  vtkRenderer* ren = i.base.renderer();
  if (!i.plan || i.stage != PlanStage::Obstacles || i.map() == nullptr ||
      ren->GetRenderWindow() == nullptr)
    return -1;
  auto project = [ren](const Vec3& p, double& px, double& py) {
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    px = d[0];
    py = d[1];
  };
  constexpr double kPixels = 6.0;
  double best = kPixels;
  int found = -1;
  const auto& tests = i.plan->search.edgeTests;
  const int n = std::clamp(i.step, 0, static_cast<int>(tests.size()));
  for (int k = 0; k < n; ++k) {
    const auto& t = tests[static_cast<std::size_t>(k)];
    double ax, ay, bx, by;
    project(searchNodePoint(*i.map(), *i.plan, t.from), ax, ay);
    project(searchNodePoint(*i.map(), *i.plan, t.to), bx, by);
    const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const double u = l2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(ax + u * dx - x, ay + u * dy - y);
    // Ties (shared end points): the later test, as drawn on top.
    if (d <= best) {
      best = d;
      found = k;
    }
  }
  return found;
}

int PlanView::shownEdgeTest() const {
  const Impl& i = *impl_;
  if (!i.plan || i.stage != PlanStage::Obstacles) return -1;
  const int n = static_cast<int>(i.plan->search.edgeTests.size());
  if (i.selectedEdge >= 0 && i.selectedEdge < n) return i.selectedEdge;
  return std::min(i.step, n) - 1;
}

std::optional<Ball> PlanView::shownEdgeExtent() const {
  const int k = shownEdgeTest();
  if (k < 0 || impl_->map() == nullptr) return std::nullopt;
  const auto c = edgeTestCase(*impl_->map(), *impl_->plan, k);
  if (!c) return std::nullopt;
  // Bounding box of the end pieces and the ball.
  Vec3 lo = c->ball.center - Vec3{c->ball.radius, c->ball.radius, c->ball.radius};
  Vec3 hi = c->ball.center + Vec3{c->ball.radius, c->ball.radius, c->ball.radius};
  auto grow = [&](const Vec3& p, double r) {
    lo = Vec3{std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
    hi = Vec3{std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
  };
  grow(c->kind == CaseKind::CircleCircle ? c->diskA.center : c->pointA,
       c->kind == CaseKind::CircleCircle ? c->diskA.radius : 0.0);
  grow(c->kind == CaseKind::PointPoint ? c->pointB : c->diskB.center,
       c->kind == CaseKind::PointPoint ? 0.0 : c->diskB.radius);
  return Ball{(lo + hi) * 0.5, 0.5 * distance(lo, hi)};
}

}  // namespace vtp
