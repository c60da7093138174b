// RoadmapView's sphere rendering paths: glyphs below kSphereImpostorsFrom spheres,
// impostors from there on (translucent style only), and that impostors are drawn where
// and as large as the spheres are and are picked by sphere id. Renders off screen: needs
// an X server (xvfb-run).

#include <gtest/gtest.h>
#include <vtkActor2D.h>
#include <vtkActorCollection.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>

#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkWindowToImageFilter.h>
#include <cmath>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "coarse_maze.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/widgets/layers.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {
namespace {

constexpr int kSide = 34;  // spheres per row: 1,156 in all, above kCoarseGlyphsFrom
constexpr double kRadius = 0.3;
constexpr double kSpacing = 1.0;  // gaps of 0.4 between neighbours
constexpr int kPixels = 600;
static_assert(kSide * kSide >= kCoarseGlyphsFrom);

// A floor and one layer of equal spheres on a grid above it, seen from straight above.
struct Grid {
  TriangleMesh floor;
  Aabb domain;
  std::shared_ptr<Roadmap> map = std::make_shared<Roadmap>();

  Grid() {
    const double w = kSide * kSpacing;
    floor.vertices = {{0, 0, 0}, {w, 0, 0}, {w, 0, w}, {0, 0, w}};
    floor.triangles = {{0, 1, 2}, {0, 2, 3}};
    domain.extend({0, 0, 0});
    domain.extend({w, 1, w});
    map->params.rMin = 0.2;
    map->params.rMax = 0.5;
    map->domain = domain;
    for (int i = 0; i < kSide; ++i)
      for (int j = 0; j < kSide; ++j)
        map->spheres.push_back({{(i + 0.5) * kSpacing, 0.5, (j + 0.5) * kSpacing}, kRadius});
    map->insertions.resize(map->spheres.size());
  }
  std::uint32_t middle() const { return (kSide / 2) * kSide + kSide / 2; }
};

struct Frame {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkWindowToImageFilter> grab;
  RoadmapView& view;

  explicit Frame(RoadmapView& v) : view(v) {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(kPixels, kPixels);
    view.attach(window);
    const Vec3 c{kSide * kSpacing * 0.5, 0.5, kSide * kSpacing * 0.5};
    view.setCamera(c + Vec3{0, 60, 0}, c, {0, 0, -1});
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
  }
  ~Frame() { view.detach(window); }
  void render() {
    window->Render();
    grab->Modified();
    grab->Update();
  }
  // Display coordinates (origin bottom left) of a world point.
  void project(const Vec3& p, double& x, double& y) const {
    vtkRenderer* ren = view.renderer();
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    x = ren->GetDisplayPoint()[0];
    y = ren->GetDisplayPoint()[1];
  }
  // Sum of the channel differences between the pixels at two world points.
  int difference(const Vec3& a, const Vec3& b) {
    double ax, ay, bx, by;
    project(a, ax, ay);
    project(b, bx, by);
    vtkImageData* img = grab->GetOutput();
    auto* pa = static_cast<unsigned char*>(
        img->GetScalarPointer(static_cast<int>(ax), static_cast<int>(ay), 0));
    auto* pb = static_cast<unsigned char*>(
        img->GetScalarPointer(static_cast<int>(bx), static_cast<int>(by), 0));
    return std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2]);
  }
};

TEST(RoadmapView, SpherePathFollowsTheCountAndStyle) {
  Grid g;
  RoadmapView view;
  view.setScene(g.floor, g.domain, "grid");
  view.setRoadmap(g.map);
  view.setStage(RoadmapStage::Spheres);
  EXPECT_EQ(view.step(), view.lastStep());  // a stage opens complete
  view.setStep(0);
  EXPECT_EQ(view.sphereRenderingText(), "none");  // step 0
  view.setStep(static_cast<int>(kSphereImpostorsFrom) - 1);
  EXPECT_EQ(view.sphereRenderingText(), "glyphs 16x10");
  view.setStep(static_cast<int>(kSphereImpostorsFrom));
  EXPECT_EQ(view.shown().spheres, kSphereImpostorsFrom);
  EXPECT_EQ(view.sphereRenderingText(), "impostors");
  view.setSphereStyle(SphereStyle::Wireframe);
  EXPECT_EQ(view.sphereRenderingText(), "glyphs 12x7 wireframe");
  view.setSphereStyle(SphereStyle::Translucent);
  view.setSphereRendering(SphereRendering::Glyphs);
  EXPECT_EQ(view.sphereRenderingText(), "glyphs 16x10");
  view.setStep(static_cast<int>(kCoarseGlyphsFrom));
  EXPECT_EQ(view.sphereRenderingText(), "glyphs 10x6");
  view.setStep(10);
  view.setSphereRendering(SphereRendering::Impostors);
  EXPECT_EQ(view.sphereRenderingText(), "impostors");
  view.setSphereRendering(SphereRendering::Auto);
  EXPECT_EQ(view.sphereRenderingText(), "glyphs 16x10");
  // The visibility stage shows every sphere: impostors.
  view.setStage(RoadmapStage::Visibility);
  EXPECT_EQ(view.sphereRenderingText(), "impostors");
  // Each stage keeps its own step: back in the spheres stage at step 10, not at the
  // visibility stage's step (the step used to carry over: portals at 238 of 877).
  view.setStep(3);
  view.setStage(RoadmapStage::Spheres);
  EXPECT_EQ(view.step(), 10);
  view.setStage(RoadmapStage::Visibility);
  EXPECT_EQ(view.step(), 3);
}

// Impostors cover each sphere's disk and not the gaps between them, and a click on one
// picks that sphere, as with glyphs.
TEST(RoadmapView, ImpostorsAreDrawnAndPickedWhereTheSpheresAre) {
  disableMultisampling();
  Grid g;
  RoadmapView view;
  view.setScene(g.floor, g.domain, "grid");
  view.setRoadmap(g.map);
  view.setStage(RoadmapStage::Spheres);
  view.setStep(static_cast<int>(g.map->spheres.size()));
  ASSERT_EQ(view.sphereRenderingText(), "impostors");
  Frame f(view);
  f.render();

  for (const std::uint32_t k : {g.middle(), g.middle() + 5, g.middle() - 3 * kSide}) {
    SCOPED_TRACE(k);
    const Vec3 c = g.map->spheres[k].center;
    const Vec3 gap = c + Vec3{kSpacing * 0.5, 0, kSpacing * 0.5};  // between four spheres
    // Inside the disk the sphere's colour, outside it (1.4 r) the floor's, as in the gap.
    EXPECT_GT(f.difference(c, gap), 30);
    EXPECT_GT(f.difference(c + Vec3{0.8 * kRadius, 0, 0}, gap), 30);
    EXPECT_GT(f.difference(c + Vec3{0, 0, -0.8 * kRadius}, gap), 30);
    EXPECT_LT(f.difference(c + Vec3{1.4 * kRadius, 0, 0}, gap), 12);
    EXPECT_LT(f.difference(c + Vec3{0, 0, 1.4 * kRadius}, gap), 12);

    double x, y;
    f.project(c, x, y);
    const RoadmapPick p = view.pick(x, y);
    EXPECT_EQ(p.kind, RoadmapPick::Kind::Sphere);
    EXPECT_EQ(p.index, k);
    f.project(gap, x, y);
    EXPECT_EQ(view.pick(x, y).kind, RoadmapPick::Kind::None);
  }

  // The same picks with glyphs: picking does not depend on the path.
  view.setSphereRendering(SphereRendering::Glyphs);
  f.render();
  double x, y;
  f.project(g.map->spheres[g.middle()].center, x, y);
  EXPECT_EQ(view.pick(x, y).index, g.middle());
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The counts and step lines count in words ("1 component", not "1 components") and name
// ids as ids: the step line of step k names the sphere it added, id k - 1.
// A screenshot and its sidecar are written both or neither: when the sidecar cannot be
// written (here a folder at its name; a full disk for the campaign), the old picture stays
// (it was replaced, beside the old text: the ninth hostile campaign).
TEST(RoadmapView, APictureAndItsTextAreWrittenBothOrNeither) {
  Grid g;
  RoadmapView view;
  view.setScene(g.floor, g.domain, "grid");
  view.setRoadmap(g.map);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vtp_widgets_png_pair";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "shot.text.json");
  const std::string png = (dir / "shot.png").string();
  { std::ofstream(png) << "the old picture"; }
  EXPECT_ANY_THROW(renderToPng(view, 160, 120, png));
  std::ifstream in(png);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the old picture");
  std::filesystem::remove(dir / "shot.text.json");
  renderToPng(view, 160, 120, png);  // and with room for both, both
  EXPECT_TRUE(std::filesystem::exists(dir / "shot.text.json"));
  EXPECT_GT(std::filesystem::file_size(png), 100u);
}

TEST(RoadmapView, CountsAndStepLinesReadRight) {
  Grid g;
  g.map->componentCount = 1;
  g.map->portals.resize(1);
  RoadmapView view;
  view.setScene(g.floor, g.domain, "grid");
  view.setRoadmap(g.map);
  const std::string counts = view.countsText();
  EXPECT_NE(counts.find("1 portal\n"), std::string::npos) << counts;
  EXPECT_NE(counts.find("1 component,"), std::string::npos) << counts;
  EXPECT_EQ(counts.find("1 components"), std::string::npos) << counts;
  view.setStage(RoadmapStage::Spheres);
  view.setStep(3);
  const std::string step = view.stepText();
  EXPECT_NE(step.find("step 3 of "), std::string::npos) << step;
  EXPECT_NE(step.find("sphere id 2 added"), std::string::npos) << step;
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The visibility stage's blocks layer (issue 15: the visibility stage shows a block's
// verdict): for several source spheres of a real table (rooms, K = 32, the block rule on),
// the counts of the source cluster's blocks by kind against the table's own cells (a block
// of two clusters is uniform when all its pairs hold one value); the layer follows the
// user's toggle, and above kBlocksShownUpTo spheres it waits to be asked for.
TEST(RoadmapView, BlocksLayerCountsTheSourceClustersBlocksByTheirCells) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  SamplerParams params;
  params.coverage = 0.7;
  auto map = std::make_shared<Roadmap>(buildRoadmap(scene, mesh, params, 0.1, 32, 2));
  const auto n = static_cast<std::uint32_t>(map->spheres.size());
  ASSERT_GT(n, 64u);
  ASSERT_LE(n, kBlocksShownUpTo);
  RoadmapView view;
  view.setScene(mesh, map->domain, "rooms");
  view.setRoadmap(map);
  view.setStage(RoadmapStage::Visibility);
  const VisibilityTable& t = map->visibility;
  constexpr std::uint32_t kS = VisibilityTable::kCluster;
  std::size_t mixedSeen = 0, uniformSeen = 0;
  for (const std::uint32_t source : {0u, n / 3, n / 2, n - 1}) {
    view.setStep(static_cast<int>(source));
    const RoadmapView::Shown s = view.shown();
    const std::uint32_t a = t.position(source) / kS;
    ASSERT_EQ(s.sourceCluster, std::optional<std::uint32_t>(a)) << "source " << source;
    std::size_t hidden = 0, visible = 0, other = 0, mixed = 0;
    for (std::uint32_t b = 0; b < t.clusterCount(); ++b) {
      if (b == a) continue;
      std::set<std::uint8_t> values;
      for (std::uint32_t i = a * kS; i < std::min(n, (a + 1) * kS); ++i)
        for (std::uint32_t j = b * kS; j < std::min(n, (b + 1) * kS); ++j)
          values.insert(t.raw(t.order()[i], t.order()[j]));
      if (values.size() > 1)
        ++mixed;
      else if (*values.begin() == 0)
        ++hidden;
      else if (*values.begin() == 255)
        ++visible;
      else
        ++other;
    }
    EXPECT_EQ(s.blocksHidden, hidden) << "source " << source;
    EXPECT_EQ(s.blocksVisible, visible) << "source " << source;
    EXPECT_EQ(s.blocksOtherUniform, other) << "source " << source;
    EXPECT_EQ(s.blocksMixed, mixed) << "source " << source;
    EXPECT_EQ(hidden + visible + other + mixed, t.clusterCount() - 1);
    mixedSeen += mixed;
    uniformSeen += hidden + visible;
  }
  // Not vacuous: both kinds occur.
  EXPECT_GT(mixedSeen, 0u);
  EXPECT_GT(uniformSeen, 0u);
  view.setLayerVisible(roadmap_layer::kBlocks, false);
  EXPECT_FALSE(view.shown().sourceCluster);
  view.setLayerVisible(roadmap_layer::kBlocks, true);
  EXPECT_TRUE(view.shown().sourceCluster);
  // Other stages draw no blocks.
  view.setStage(RoadmapStage::Graph);
  EXPECT_FALSE(view.shown().sourceCluster);

  // A large roadmap: off by default, on when asked.
  Grid g;
  auto big = std::make_shared<Roadmap>(*g.map);
  while (big->spheres.size() <= kBlocksShownUpTo)
    big->spheres.push_back({{0.5, 0.5, 0.5}, kRadius});
  big->insertions.resize(big->spheres.size());
  big->visibility = VisibilityTable(static_cast<std::uint32_t>(big->spheres.size()));
  RoadmapView large;
  large.setScene(g.floor, g.domain, "grid");
  large.setRoadmap(big);
  large.setStage(RoadmapStage::Visibility);
  EXPECT_FALSE(large.shown().sourceCluster);
  large.setLayerVisible(roadmap_layer::kBlocks, true);
  EXPECT_TRUE(large.shown().sourceCluster);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// Coplanar faces of opposite orientation (a double-sided floor modelled as two sheets with
// different triangulations, as in willowgarage_office.dae): seen from above, every pixel of
// the floor has the front faces' colour. With one actor and a back-face colour the two
// sheets z-fought and the floor showed stripes of both colours (issue 16). A lone sheet seen
// from behind keeps the darker back colour.
TEST(RoadmapView, CoplanarOppositeFacesShowTheFrontColourWithoutStripes) {
  const double w = kSide * kSpacing;
  TriangleMesh down, up, both;
  down.vertices = {{0, 0, 0}, {w, 0, 0}, {w, 0, w}, {0, 0, w}};
  down.triangles = {{0, 1, 2}, {0, 2, 3}};  // normal -y: seen from above, a back face
  up.vertices = down.vertices;
  up.triangles = {{1, 0, 3}, {1, 3, 2}};  // normal +y, the other diagonal
  both.vertices = down.vertices;
  both.triangles = {down.triangles[0], down.triangles[1], up.triangles[0], up.triangles[1]};
  Aabb domain;
  domain.extend({0, 0, 0});
  domain.extend({w, 1, w});
  const auto centre = [&](const TriangleMesh& m, int x, int y) {
    RoadmapView view;
    view.setScene(m, domain, "floor");
    for (const std::string& layer : roadmapLayerNames())
      if (layer != roadmap_layer::kMesh) view.setLayerVisible(layer, false);
    Frame f(view);
    const Vec3 c{0.5 * w, 0.0, 0.5 * w};
    view.setCamera(c + Vec3{0.3 * w, 0.9 * w, 1.1 * w}, c, {0, 1, 0});
    f.render();
    vtkImageData* img = f.grab->GetOutput();
    const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const int mid = kPixels / 2;
  const std::array<int, 3> front = centre(up, mid, mid), back = centre(down, mid, mid);
  const auto differ = [](const std::array<int, 3>& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
  };
  ASSERT_GT(differ(front, back), 30) << "the back colour is not darker than the front";
  // Both sheets: every pixel of the floor's middle (clear of the axes marker) is the front colour.
  RoadmapView view;
  view.setScene(both, domain, "floor");
  for (const std::string& layer : roadmapLayerNames())
    if (layer != roadmap_layer::kMesh) view.setLayerVisible(layer, false);
  Frame f(view);
  // Oblique, so that depth varies across the floor and the two triangulations round it
  // differently (seen straight down, every pixel had the same depth and nothing fought).
  const Vec3 c{0.5 * w, 0.0, 0.5 * w};
  view.setCamera(c + Vec3{0.3 * w, 0.9 * w, 1.1 * w}, c, {0, 1, 0});
  f.render();
  double x0, y0, x1, y1;
  f.project({0.25 * w, 0, 0.25 * w}, x0, y0);
  f.project({0.75 * w, 0, 0.75 * w}, x1, y1);
  vtkImageData* img = f.grab->GetOutput();
  int pixels = 0, striped = 0;
  for (int y = static_cast<int>(std::min(y0, y1)); y <= static_cast<int>(std::max(y0, y1)); ++y)
    for (int x = static_cast<int>(std::min(x0, x1)); x <= static_cast<int>(std::max(x0, x1)); ++x) {
      const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
      ++pixels;
      if (differ({p[0], p[1], p[2]}, front) > 6) {
        if (striped < 8)
          std::printf("pixel %d %d: %d %d %d (front %d %d %d)\n", x, y, p[0], p[1], p[2], front[0],
                      front[1], front[2]);
        ++striped;
      }
    }
  ASSERT_GT(pixels, 10000);
  EXPECT_EQ(striped, 0) << "of " << pixels << " floor pixels";
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// Labels are drawn on top of the geometry they name (issue 16: "focus" and "O0" were hidden
// inside their own spheres, marker names cut by disk rims): a label anchored at the centre
// of an opaque ball shows its colour through the ball when its Layers draw labels in a label
// renderer (as every view's do), and is hidden without one. And the roadmap view's highlight
// label goes to its label renderer, not to the scene's.
TEST(RoadmapView, LabelsAreDrawnOnTopOfTheGeometryTheyName) {
  const auto magentaPixels = [](bool onTop) {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(200, 200);
    window->SetNumberOfLayers(2);
    vtkNew<vtkRenderer> scene, labels;
    labels->SetLayer(1);
    labels->SetActiveCamera(scene->GetActiveCamera());
    window->AddRenderer(scene);
    window->AddRenderer(labels);
    Layers layers(scene);
    if (onTop) layers.setLabelRenderer(labels);
    layers.addBall("ball", Ball{{0, 0, 0}, 1.0}).color(rgb(0x808080)).opacity(1.0);
    layers.addLabel("label", {0, 0, 0}, "MMMM", rgb(0xFF00FF));
    vtkCamera* cam = scene->GetActiveCamera();
    cam->SetPosition(0, 0, 6);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    scene->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkImageData* img = grab->GetOutput();
    int count = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x) {
        const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
        if (p[0] > 200 && p[1] < 80 && p[2] > 200) ++count;
      }
    return count;
  };
  // (The end of the hidden label's text reaches just past the ball's outline: a few pixels.)
  const int hidden = magentaPixels(false), onTop = magentaPixels(true);
  std::printf("label pixels: %d without a label renderer, %d with\n", hidden, onTop);
  EXPECT_GT(onTop, 100) << "the label renderer draws it on top";
  EXPECT_LT(hidden * 10, onTop) << "a label inside an opaque ball is hidden by it";

  // The roadmap view: the step's label is in the label renderer.
  Grid g;
  RoadmapView view;
  view.setScene(g.floor, g.domain, "grid");
  view.setRoadmap(g.map);
  view.setStage(RoadmapStage::Spheres);
  view.setStep(5);
  const auto labelsIn = [](vtkRenderer* r) {
    int n = 0;
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      n += vtkBillboardTextActor3D::SafeDownCast(p) != nullptr ? 1 : 0;
    return n;
  };
  EXPECT_GE(labelsIn(view.labelRenderer()), 1);
  EXPECT_EQ(labelsIn(view.renderer()), 0);
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// Legends, the colour bar and the title lines avoid the scene (issue 16: they covered it):
// with the default camera, at 800 x 600 and 1280 x 800, in every roadmap stage, none of the
// overlays' rectangles meets the domain box as the camera projects it.
TEST(RoadmapView, OverlaysAvoidTheScenesProjectedBox) {
  const testing_support::CoarseMaze maze;
  const TriangleMesh& mesh = maze.mesh;
  const std::shared_ptr<Roadmap>& map = maze.map;
  for (const auto& [w, h] : {std::pair{800, 600}, std::pair{1280, 800}}) {
    RoadmapView view;
    view.setScene(mesh, map->domain, "maze");
    view.setRoadmap(map);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(w, h);
    view.attach(window);
    for (const RoadmapStage stage : kRoadmapStages) {
      view.setStage(stage);
      view.resetCamera(static_cast<double>(w) / h, w);
      window->Render();
      vtkRenderer* ren = view.renderer();
      // The domain's corners in display pixels.
      double box[4] = {1e30, -1e30, 1e30, -1e30};
      const Aabb& d = map->domain;
      for (int c = 0; c < 8; ++c) {
        ren->SetWorldPoint(c & 1 ? d.hi.x : d.lo.x, c & 2 ? d.hi.y : d.lo.y,
                           c & 4 ? d.hi.z : d.lo.z, 1.0);
        ren->WorldToDisplay();
        const double* p = ren->GetDisplayPoint();
        box[0] = std::min(box[0], p[0]);
        box[1] = std::max(box[1], p[0]);
        box[2] = std::min(box[2], p[1]);
        box[3] = std::max(box[3], p[1]);
      }
      EXPECT_GE(box[0], 0.0);
      EXPECT_LE(box[1], w);
      const auto meets = [&](const double r[4]) {
        return r[0] < box[1] && r[1] > box[0] && r[2] < box[3] && r[3] > box[2];
      };
      const std::string where =
          std::string(stageName(stage)) + " at " + std::to_string(w) + " x " + std::to_string(h);
      int overlays = 0;
      vtkPropCollection* props = ren->GetViewProps();
      props->InitTraversal();
      while (vtkProp* p = props->GetNextProp()) {
        if (!p->GetVisibility()) continue;
        double r[4];
        if (auto* a = vtkActor2D::SafeDownCast(p);
            a != nullptr && (vtkLegendBoxActor::SafeDownCast(p) != nullptr ||
                             vtkScalarBarActor::SafeDownCast(p) != nullptr)) {
          const int* lo = a->GetPositionCoordinate()->GetComputedDisplayValue(ren);
          const int* hi = a->GetPosition2Coordinate()->GetComputedDisplayValue(ren);
          r[0] = lo[0], r[1] = hi[0], r[2] = lo[1], r[3] = hi[1];
          if (auto* bar = vtkScalarBarActor::SafeDownCast(p)) {
            r[1] = lo[0] + bar->GetWidth() * w;
            r[3] = lo[1] + bar->GetHeight() * h;
          }
        } else if (auto* t = vtkTextActor::SafeDownCast(p);
                   t != nullptr && t->GetInput() != nullptr && *t->GetInput() != '\0') {
          double bb[4];
          t->GetBoundingBox(ren, bb);  // relative to the text's anchor
          const int* anchor = t->GetPositionCoordinate()->GetComputedDisplayValue(ren);
          r[0] = anchor[0] + bb[0], r[1] = anchor[0] + bb[1];
          r[2] = anchor[1] + bb[2], r[3] = anchor[1] + bb[3];
        } else {
          continue;
        }
        ++overlays;
        EXPECT_FALSE(meets(r)) << where << ": " << p->GetClassName() << " at x " << r[0] << "-"
                               << r[1] << ", y " << r[2] << "-" << r[3] << "; the scene's box x "
                               << box[0] << "-" << box[1] << ", y " << box[2] << "-" << box[3];
      }
      EXPECT_GE(overlays, 4) << where;  // title, step, counts, legend at least
    }
    view.detach(window);
  }
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A view straight down with up along the view direction (a scenario view or bookmark with
// the default up; campaign 3): the camera gets a perpendicular up instead of a degenerate
// view matrix, and a given up that is fine is kept.
TEST(RoadmapView, AnUpAlongTheViewDirectionIsReplacedByAPerpendicularAxis) {
  RoadmapView view;
  view.setCamera({0, 10, 0}, {0, 0, 0}, {0, 1, 0});
  double up[3];
  view.renderer()->GetActiveCamera()->GetViewUp(up);
  EXPECT_NEAR(up[1], 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(up[0], up[1], up[2]), 1.0, 1e-9);
  EXPECT_NEAR(up[2], -1.0, 1e-9) << "a top view has -z up";
  view.setCamera({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  view.renderer()->GetActiveCamera()->GetViewUp(up);
  EXPECT_NEAR(up[1], 1.0, 1e-9) << "a good up is kept";
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// A ceiling above the domain is cut away (a review found the pillars hall showing its
// ceiling slab and nothing else), on a real scene nobody here modelled, in metres and
// scaled by 1/1000: parking_garage's decks above a domain that holds its lowest third.
// From straight above, every pixel the mesh covers lies at or below the domain's top
// (read back from the depth buffer), and the ground level below is still drawn.
TEST(RoadmapView, AMeshAboveTheDomainsTopIsCutThereOnARealScene) {
  const std::string path = std::string(VTP_SCENES_DIR) + "/parking_garage.dae";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const TriangleMesh original = loadScene(path);
  for (const double scale : {1.0, 0.001}) {
    TriangleMesh mesh = original;
    for (Vec3& v : mesh.vertices)
      v = v * scale;
    const Aabb b = mesh.bounds();
    Aabb domain = b;
    domain.hi.y = b.lo.y + 0.3 * (b.hi.y - b.lo.y);
    RoadmapView view;
    view.setScene(mesh, domain, "garage");
    view.setStage(RoadmapStage::Scene);
    for (const char* layer : {roadmap_layer::kDomain, roadmap_layer::kLegend, roadmap_layer::kText})
      view.setLayerVisible(layer, false);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    constexpr int kSize = 300;
    window->SetSize(kSize, kSize);
    view.attach(window);
    const Vec3 c = b.center();
    view.setCamera(c + Vec3{0, 3 * b.size().y, 0}, c, {0, 0, -1});
    // The scene's renderer alone: the label renderer and the insets clear the depth buffer.
    window->Render();
    std::vector<vtkRenderer*> others;
    vtkRendererCollection* all = window->GetRenderers();
    all->InitTraversal();
    while (vtkRenderer* r = all->GetNextItem())
      if (r != view.renderer()) others.push_back(r);
    for (vtkRenderer* r : others)
      window->RemoveRenderer(r);
    // The faces only: a crease line seen end-on (a wall's vertical corner from above) gets
    // depths the rasteriser extrapolates past its ends, metres above the wall.
    vtkActorCollection* actors = view.renderer()->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor()) {
      auto* data = a->GetMapper() != nullptr
                       ? vtkPolyData::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0))
                       : nullptr;
      if (data != nullptr && data->GetNumberOfPolys() == 0 && data->GetNumberOfLines() > 0)
        a->VisibilityOff();
    }
    window->Render();
    std::vector<float> depth(kSize * kSize);
    window->GetZbufferData(0, 0, kSize - 1, kSize - 1, depth.data());
    vtkRenderer* ren = view.renderer();
    double highest = -1e300;
    int drawn = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const float z = depth[static_cast<std::size_t>(y) * kSize + x];
        if (z >= 1.0f) continue;  // background
        ren->SetDisplayPoint(x, y, z);
        ren->DisplayToWorld();
        const double* w = ren->GetWorldPoint();
        highest = std::max(highest, w[1] / w[3]);
        ++drawn;
      }
    view.detach(window);
    const double height = b.size().y;
    std::printf(
        "scale %g: %d pixels drawn, highest at %.4g of the height (the domain's top %.4g)\n", scale,
        drawn, (highest - b.lo.y) / height, (domain.hi.y - b.lo.y) / height);
    EXPECT_GT(drawn, kSize * kSize / 10) << "scale " << scale << ": the ground level is drawn";
    // The depth buffer's resolution: a few thousandths of the depth range.
    EXPECT_LE(highest, domain.hi.y + 0.01 * height) << "scale " << scale;
  }
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// The area of a polygon clipped to a box (Sutherland-Hodgman, plane by plane).
double areaInBox(std::vector<Vec3> poly, const Aabb& box) {
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {1, -1}) {
      const double bound = side > 0 ? box.lo[axis] : box.hi[axis];
      auto inside = [&](const Vec3& p) { return side * (p[axis] - bound) >= 0.0; };
      std::vector<Vec3> out;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& a = poly[i];
        const Vec3& b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b))
          out.push_back(lerp(a, b, (bound - a[axis]) / (b[axis] - a[axis])));
      }
      poly = std::move(out);
      if (poly.size() < 3) return 0.0;
    }
  Vec3 sum{};
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
    sum = sum + cross(poly[i] - poly[0], poly[i + 1] - poly[0]);
  return 0.5 * length(sum);
}

// The scene mesh as the view shows it, at the scene stage with every other layer hidden.
vtkPolyData* shownMesh(RoadmapView& view) {
  for (const std::string& layer : roadmapLayerNames())
    view.setLayerVisible(layer, layer == roadmap_layer::kMesh);
  vtkActorCollection* actors = view.renderer()->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor()) {
    if (!a->GetVisibility() || a->GetMapper() == nullptr) continue;
    a->GetMapper()->Update();
    auto* data = vtkPolyData::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0));
    if (data != nullptr && data->GetNumberOfPolys() > 0) return data;
  }
  return nullptr;
}

// A domain smaller than the scene: the view cuts the mesh a margin outside it, and keeps all
// of it inside. The area of the shown mesh inside the domain equals the area of the scene's
// own triangles there (clipped here independently), on the procedural maze with maze-plan's
// domain and on real scenes nobody here modelled, scaled by 1/1000 and rotated 30 degrees
// about the vertical. Before, a clip by the box's distance (not linear along an edge) dropped
// every triangle whose corners all lay outside the box: maze-plan's floor, under the whole
// domain, showed black holes.
TEST(RoadmapView, ADomainSmallerThanTheSceneShowsAllOfTheMeshInsideIt) {
  struct Case {
    std::string name;
    TriangleMesh mesh;
    Aabb domain;
  };
  std::vector<Case> cases;
  cases.push_back({"maze (maze-plan's domain)", makeProceduralScene("maze", 1),
                   Aabb{{0.0, 0.0, 0.0}, {12.3, 2.5, 12.3}}});
  for (const char* file : {"willowgarage_office.dae", "small_house_walls.dae"}) {
    const std::string path = std::string(VTP_SCENES_DIR) + "/" + file;
    if (!std::filesystem::exists(path)) continue;
    TriangleMesh mesh = loadScene(path);
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    for (Vec3& v : mesh.vertices)
      v = Vec3{c * v.x + s * v.z, v.y, -s * v.x + c * v.z} * 0.001;
    const Aabb b = mesh.bounds();
    const Vec3 lo = b.lo + b.size() * 0.2, hi = b.lo + b.size() * 0.6;
    cases.push_back({std::string(file) + " (1/1000, rotated)", mesh, Aabb{lo, hi}});
  }
  for (Case& k : cases) {
    RoadmapView view;
    view.setScene(k.mesh, k.domain, "scene");
    view.setStage(RoadmapStage::Scene);
    vtkPolyData* shown = shownMesh(view);
    ASSERT_NE(shown, nullptr) << k.name;
    // A hair inside the domain, so that faces lying on its walls count on neither side, and
    // below the cut just under its top (a ceiling's underside lying in the top goes too).
    const Vec3 hair = k.domain.size() * 1e-6;
    const Aabb inner{k.domain.lo + hair,
                     k.domain.hi - hair - Vec3{0.0, 2e-4 * k.domain.size().y, 0.0}};
    double expected = 0.0;
    for (const auto& t : k.mesh.triangles)
      expected +=
          areaInBox({k.mesh.vertices[t[0]], k.mesh.vertices[t[1]], k.mesh.vertices[t[2]]}, inner);
    double got = 0.0;
    vtkCellArray* polys = shown->GetPolys();
    polys->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (polys->GetNextCell(n, ids)) {
      std::vector<Vec3> poly;
      for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        shown->GetPoint(ids[i], p);
        poly.push_back({p[0], p[1], p[2]});
      }
      got += areaInBox(poly, inner);
    }
    std::printf("%s: %.6g of %.6g (area units) inside the domain shown\n", k.name.c_str(), got,
                expected);
    ASSERT_GT(expected, 0.0) << k.name;
    EXPECT_NEAR(got, expected, 1e-6 * expected) << k.name;
  }
}

}  // namespace
}  // namespace vtp
