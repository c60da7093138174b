// The views' shared overlay (widgets/src/view_overlay.h): its geometry against brute force
// (the projected outline against VTK's own WorldToDisplay, the overlap area against pixel
// counting), and where the legend goes in a RoadmapView whose camera is not the default one
// (issue 16: legends covered the scene in explicit views). Renders off screen: needs an X
// server (xvfb-run).

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "coarse_maze.h"
#include "view_overlay.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {
namespace {

// Inside (or on) a counter-clockwise convex polygon.
bool inside(const OverlayPolygon& poly, double x, double y, double slack) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) < -slack * len) return false;
  }
  return true;
}

TEST(ViewOverlay, TheOverlapAreaAgreesWithCountingPixels) {
  const unsigned seed = 20261223;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 200; ++trial) {
    // A random triangle made counter-clockwise, a random rectangle.
    OverlayPolygon tri = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    const double turn = (tri[1][0] - tri[0][0]) * (tri[2][1] - tri[0][1]) -
                        (tri[1][1] - tri[0][1]) * (tri[2][0] - tri[0][0]);
    if (std::abs(turn) < 50.0) continue;
    if (turn < 0.0) std::swap(tri[1], tri[2]);
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x1 < x0) std::swap(x0, x1);
    if (y1 < y0) std::swap(y0, y1);
    const OverlayRect rect{x0, y0, x1, y1};
    // Count cells of 0.1 x 0.1 inside both.
    constexpr double kCell = 0.1;
    double counted = 0.0;
    for (double x = x0 + kCell / 2; x < x1; x += kCell)
      for (double y = y0 + kCell / 2; y < y1; y += kCell)
        counted += inside(tri, x, y, 0.0) ? kCell * kCell : 0.0;
    const double perimeter = 2.0 * (x1 - x0 + y1 - y0);
    EXPECT_NEAR(overlapArea(rect, tri), counted, 0.2 * perimeter * kCell + 0.05)
        << "seed " << seed << ", trial " << trial;
  }
}

TEST(ViewOverlay, TheProjectedHullHoldsEveryProjectedPointAndIsMadeOfThem) {
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(640, 480);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  window->Render();
  for (int trial = 0; trial < 100; ++trial) {
    Aabb box;
    box.extend({u(rng), u(rng), u(rng)});
    box.extend({u(rng), u(rng), u(rng)});
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetFocalPoint(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
    const Vec3 dir = normalized(Vec3{u(rng), u(rng), u(rng)} + Vec3{0.0, 0.0, 0.01});
    cam->SetPosition(6.0 * dir.x, 6.0 * dir.y, 6.0 * dir.z);
    cam->SetViewUp(0.0, 0.0, 1.0);
    cam->OrthogonalizeViewUp();
    const OverlayPolygon hull = projectedHull(ren, corners(box));
    ASSERT_GE(hull.size(), 3u) << "seed " << seed << ", trial " << trial;
    std::vector<std::array<double, 2>> projected;
    for (const Vec3& c : corners(box)) {
      ren->SetWorldPoint(c.x, c.y, c.z, 1.0);
      ren->WorldToDisplay();
      const double* d = ren->GetDisplayPoint();
      projected.push_back({d[0], d[1]});
      EXPECT_TRUE(inside(hull, d[0], d[1], 1e-6))
          << "seed " << seed << ", trial " << trial << ": corner at " << d[0] << ", " << d[1];
    }
    for (const auto& v : hull) {
      const bool isCorner = std::any_of(projected.begin(), projected.end(), [&](const auto& p) {
        return std::hypot(p[0] - v[0], p[1] - v[1]) < 1e-6;
      });
      EXPECT_TRUE(isCorner) << "seed " << seed << ", trial " << trial;
    }
  }
  // A camera inside the box: the whole view.
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 0.0);
  ren->GetActiveCamera()->SetFocalPoint(1.0, 0.0, 0.0);
  Aabb around;
  around.extend({-2, -2, -2});
  around.extend({2, 2, 2});
  EXPECT_NEAR(overlapArea({0, 0, 640, 480}, projectedHull(ren, corners(around))), 640.0 * 480.0,
              1e-6);
}

// The legend's rectangle in display pixels, and the domain's corners' bounding box.
struct Shown {
  OverlayRect legend, scene;
};

Shown legendAndScene(RoadmapView& view, const Aabb& d) {
  vtkRenderer* ren = view.renderer();
  Shown s;
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp()) {
    auto* legend = vtkLegendBoxActor::SafeDownCast(p);
    if (legend == nullptr || !legend->GetVisibility()) continue;
    const int* lo = legend->GetPositionCoordinate()->GetComputedDisplayValue(ren);
    const int* hi = legend->GetPosition2Coordinate()->GetComputedDisplayValue(ren);
    s.legend = {static_cast<double>(lo[0]), static_cast<double>(lo[1]), static_cast<double>(hi[0]),
                static_cast<double>(hi[1])};
  }
  s.scene = {1e30, 1e30, -1e30, -1e30};
  for (const Vec3& c : corners(d)) {
    ren->SetWorldPoint(c.x, c.y, c.z, 1.0);
    ren->WorldToDisplay();
    const double* p = ren->GetDisplayPoint();
    s.scene = {std::min(s.scene.x0, p[0]), std::min(s.scene.y0, p[1]), std::max(s.scene.x1, p[0]),
               std::max(s.scene.y1, p[1])};
  }
  return s;
}

// A view that puts the scene where the legend stands by default (the top right, as a
// bookmark or the scenario's camera can): the legend moves out of it. A view from inside
// the scene (it covers everything): the legend stays at the top right.
TEST(ViewOverlay, TheLegendLeavesASceneShownWhereItStands) {
  const testing_support::CoarseMaze maze;
  const TriangleMesh& mesh = maze.mesh;
  const std::shared_ptr<Roadmap>& map = maze.map;
  for (const auto& [w, h] : {std::pair{800, 600}, std::pair{1280, 800}}) {
    const std::string where = std::to_string(w) + " x " + std::to_string(h);
    RoadmapView view;
    view.setScene(mesh, map->domain, "maze");
    view.setRoadmap(map);
    view.setStage(RoadmapStage::Graph);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(w, h);
    view.attach(window);
    view.resetCamera(static_cast<double>(w) / h, w);
    vtkCamera* cam = view.renderer()->GetActiveCamera();
    cam->Zoom(1.7);
    cam->SetWindowCenter(-0.55, -0.45);  // the image moves right and up
    window->Render();
    Shown s = legendAndScene(view, map->domain);
    ASSERT_FALSE(s.legend.empty()) << where;
    EXPECT_GT(s.scene.x1, 0.75 * w) << where << ": the scene reaches the right";
    EXPECT_GT(s.scene.y1, 0.75 * h) << where << ": the scene reaches the top";
    EXPECT_FALSE(s.legend.meets(s.scene))
        << where << ": legend x " << s.legend.x0 << "-" << s.legend.x1 << ", y " << s.legend.y0
        << "-" << s.legend.y1 << "; the scene's box x " << s.scene.x0 << "-" << s.scene.x1 << ", y "
        << s.scene.y0 << "-" << s.scene.y1;

    // From inside the domain: every place covers as much; the first one stays.
    const Vec3 c = map->domain.center();
    view.setCamera(c, c + Vec3{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
    window->Render();
    s = legendAndScene(view, map->domain);
    EXPECT_GT(s.legend.x0, 0.5 * w) << where << ": at the right";
    EXPECT_GT(s.legend.y1, 0.5 * h) << where << ": at the top";
    view.detach(window);
  }
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The domain's corners in normalized device x (-1 left, 1 right) as r's camera sees them.
std::vector<double> cornersNdcX(vtkRenderer* ren, const Aabb& d) {
  std::vector<double> xs;
  const int* size = ren->GetSize();
  for (const Vec3& c : corners(d)) {
    ren->SetWorldPoint(c.x, c.y, c.z, 1.0);
    ren->WorldToDisplay();
    xs.push_back(2.0 * ren->GetDisplayPoint()[0] / size[0] - 1.0);
  }
  return xs;
}

// A scenario's view (RoadmapView::setCamera) made for 800 x 600 keeps its horizontal field
// in a portrait view between docks (the newcomer's walk-through: maze-plan opened with its
// goal cut off at the right edge): every corner of the domain lands at the same horizontal
// place as at 800 x 600; wider than 4:3 the view keeps its 30 degrees high.
TEST(RoadmapView, AGivenViewKeepsItsWidthInAPortraitWindow) {
  const TriangleMesh mesh = makeProceduralScene("maze", 1);
  Aabb d;
  for (const Vec3& v : mesh.vertices)
    d.extend(v);
  const Vec3 c = d.center();
  std::vector<double> designed;
  for (const auto& [w, h] : {std::pair{800, 600}, std::pair{450, 600}, std::pair{1200, 600}}) {
    RoadmapView view;
    view.setScene(mesh, d, "maze");
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(w, h);
    view.attach(window);
    view.setCamera(c + Vec3{-6.0, 14.0, 9.0}, c, {0.0, 1.0, 0.0});
    window->Render();
    const std::vector<double> xs = cornersNdcX(view.renderer(), d);
    const double angle = view.renderer()->GetActiveCamera()->GetViewAngle();
    if (w == 800) {
      designed = xs;
      EXPECT_DOUBLE_EQ(angle, 30.0);
    } else if (w == 450) {
      for (std::size_t k = 0; k < xs.size(); ++k)
        EXPECT_NEAR(xs[k], designed[k], 1e-6) << "corner " << k << " at 450 x 600";
      EXPECT_GT(angle, 30.0);
    } else {
      EXPECT_DOUBLE_EQ(angle, 30.0) << "wider than 4:3: 30 degrees high";
    }
    view.detach(window);
  }
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A scene that fills the view covers every place the legend can take as much as any other,
// so the legend kept its first place, the top right, over whatever stood there: rooms' goal
// under the colour bar. With the goal among the frame's marks it goes where no mark is, and
// without it the test would show nothing (the legend stays on the mark).
TEST(ViewOverlay, TheLegendLeavesTheMarksInSight) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(800, 600);
  vtkNew<vtkRenderer> ren;
  window->AddRenderer(ren);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 10.0);
  ren->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  ren->GetActiveCamera()->SetViewAngle(30.0);
  ren->ResetCameraClippingRange(-20, 20, -20, 20, -20, 20);
  ViewOverlay overlay;
  overlay.attach(ren);
  overlay.setLegend({{"focus", rgb(0xCC79A7)},
                     {"start, goal", rgb(0xF2F2F2)},
                     {"obstacles", rgb(0xD55E00)},
                     {"coarse path", rgb(0xF0F0F0)}});
  overlay.legend->SetVisibility(true);
  window->Render();
  ViewOverlay::Frame frame;
  Aabb all;
  all.extend({-20, -20, -1});
  all.extend({20, 20, 1});
  frame.scene = corners(all);      // beyond the view on every side
  const Vec3 goal{3.0, 2.2, 0.0};  // near the top right corner (about 736, 546)
  ren->SetWorldPoint(goal.x, goal.y, goal.z, 1.0);
  ren->WorldToDisplay();
  const double gx = ren->GetDisplayPoint()[0], gy = ren->GetDisplayPoint()[1];
  ASSERT_GT(gx, 600.0);
  ASSERT_GT(gy, 450.0);
  const OverlayRect at{gx - 2, gy - 2, gx + 2, gy + 2};
  overlay.layout(ren, frame);
  ASSERT_FALSE(overlay.legendRect().empty());
  EXPECT_TRUE(overlay.legendRect().meets(at)) << "the legend is not on the goal without marks";
  frame.marks = {goal};
  overlay.layout(ren, frame);
  EXPECT_FALSE(overlay.legendRect().meets(at))
      << "the legend on the goal at " << gx << ", " << gy << ": x " << overlay.legendRect().x0
      << "-" << overlay.legendRect().x1 << ", y " << overlay.legendRect().y0 << "-"
      << overlay.legendRect().y1;
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The graph stage's components: the four largest in four colours, every smaller one in the
// one colour of the legend's "N more components", which none of the four has (cycling seven
// colours had drawn the eighth largest in the largest's sky blue). Colours differ by at
// least a fifth of the RGB range in some channel.
TEST(ComponentColors, TheFourLargestAreDistinctAndEverySmallerOneSharesTheRestsColour) {
  auto apart = [](const Color& a, const Color& b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) >= 0.2;
  };
  for (std::size_t i = 0; i < kNamedComponents; ++i) {
    for (std::size_t j = i + 1; j < kNamedComponents; ++j)
      EXPECT_TRUE(apart(componentColor(i), componentColor(j))) << i << " and " << j;
    EXPECT_TRUE(apart(componentColor(i), palette::kHighlight)) << i << ": the step's yellow";
  }
  const Color rest = componentColor(kNamedComponents);
  for (std::size_t k = kNamedComponents; k < 40; ++k) {
    const Color c = componentColor(k);
    EXPECT_TRUE(c.r == rest.r && c.g == rest.g && c.b == rest.b) << "rank " << k;
    for (std::size_t i = 0; i < kNamedComponents; ++i)
      EXPECT_TRUE(apart(c, componentColor(i))) << "rank " << k << " looks like rank " << i;
  }
}

}  // namespace
}  // namespace vtp
