#pragma once
// RoadmapView: a scene and its roadmap (SPEC 2) as VTK layers, the stages `scene`,
// `spheres`, `portals`, `graph` and `visibility` of SPEC 7 with their steps:
//
//   RoadmapView view;
//   view.setScene(mesh, domain, "maze");
//   view.setRoadmap(map);
//   view.setStage(RoadmapStage::Spheres);
//   view.setStep(50);  // the first 50 spheres in insertion order
//
// Step semantics (one step = one add-only record of the stage):
//   scene       step 0 only: the mesh and the domain box
//   spheres     step N: the first N spheres in insertion order (0 = none, count = all),
//               coloured by radius, the N-th highlighted
//   portals     step N: the first N portals (disks), the N-th and its parents highlighted
//   graph       step N: all nodes, the first N edges, coloured by connected component
//   visibility  step N: every sphere coloured by V[N][j], sphere N highlighted (0-based)
//
// Large roadmaps stay interactive on llvmpipe: from kSphereImpostorsFrom translucent
// spheres on, spheres are shaded impostors (vtkOpenGLSphereMapper: one point per sphere,
// ray-cast per pixel, true depth); fewer spheres and wireframe spheres are instanced
// glyphs (vtkGlyph3DMapper, low-resolution sources). Portals and nodes are glyphs, edges
// one polydata of lines, and depth peeling is off unless setDepthPeeling(true).
//
// Owns two renderers (scene, axes marker) like PredicateView; attach them to any render
// window, on or off screen. Not thread-safe: use from the thread that renders.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtp/geometry/vec3.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/triangle_mesh.h"

class vtkCamera;
class vtkRenderer;
class vtkRenderWindow;

namespace vtp {

enum class RoadmapStage { Scene, Spheres, Portals, Graph, Visibility };
inline constexpr RoadmapStage kRoadmapStages[] = {RoadmapStage::Scene, RoadmapStage::Spheres,
                                                  RoadmapStage::Portals, RoadmapStage::Graph,
                                                  RoadmapStage::Visibility};
// SPEC 7 names: "scene", "spheres", "portals", "graph", "visibility".
const char* stageName(RoadmapStage s);
std::optional<RoadmapStage> roadmapStageFromName(std::string_view name);

enum class SphereStyle { Translucent, Wireframe };

// How spheres are drawn. Auto: impostors from kSphereImpostorsFrom spheres shown in the
// translucent style, else glyphs (16 x 10 segments; wireframe 12 x 7). Glyphs and
// Impostors force one path (benchmarks, comparisons); forced glyphs use 10 x 6 segments
// from kCoarseGlyphsFrom spheres on. Impostors cannot draw wireframes: the wireframe style
// always uses glyphs.
enum class SphereRendering { Auto, Glyphs, Impostors };
inline constexpr std::size_t kSphereImpostorsFrom = 500;  // spheres shown
inline constexpr std::size_t kCoarseGlyphsFrom = 1000;    // spheres shown, forced glyphs
inline constexpr std::size_t kBlocksShownUpTo = 2000;     // the blocks layer's default

// Names of the view's layers, for the layer toggles.
namespace roadmap_layer {
inline constexpr const char* kMesh = "scene mesh";
inline constexpr const char* kDomain = "domain box";
inline constexpr const char* kSpheres = "spheres";
// The free ball of each usable ball (radius + the roadmap's camera radius), off by default.
inline constexpr const char* kFreeBalls = "free balls (+ camera radius)";
inline constexpr const char* kPortals = "portals";
// Visibility stage: the visibility table's blocks of the source sphere's cluster row, one box
// per cluster of 16 spheres, coloured by how the block with the source's cluster is stored.
// Shown by default up to kBlocksShownUpTo spheres (a box per 16), above on request.
inline constexpr const char* kBlocks = "table blocks";
inline constexpr const char* kNodes = "graph nodes";
inline constexpr const char* kEdges = "graph edges";
inline constexpr const char* kHighlight = "current step";
inline constexpr const char* kColorBar = "colour bar";
inline constexpr const char* kLegend = "legend";
inline constexpr const char* kText = "titles";
}  // namespace roadmap_layer
std::vector<std::string> roadmapLayerNames();

// What a click hit. `index` is into Roadmap::spheres, portals or edges.
struct RoadmapPick {
  enum class Kind { None, Sphere, Portal, Edge };
  Kind kind = Kind::None;
  std::uint32_t index = 0;
  Vec3 point;  // where the pick ray met it (for edges: the closest point on the edge)
  bool operator==(const RoadmapPick& o) const { return kind == o.kind && index == o.index; }
};

class RoadmapView {
 public:
  RoadmapView();
  ~RoadmapView();
  RoadmapView(const RoadmapView&) = delete;
  RoadmapView& operator=(const RoadmapView&) = delete;

  // The static geometry, the sampling domain and the scene's name for the title. Clears
  // the roadmap (it belongs to another scene).
  void setScene(const TriangleMesh& mesh, const Aabb& domain, const std::string& name);
  void clearScene();
  bool hasScene() const;
  // The scene's length unit (Planner::lengthUnit): the texts name lengths "m" when it is 1
  // and "units" otherwise (lengthUnitName). 1 until set; setScene keeps it.
  void setLengthUnit(double unit);
  // The roadmap of the current scene (shared, read-only); nullptr clears it. Keeps the
  // stage, clamps the step.
  void setRoadmap(std::shared_ptr<const Roadmap> map);
  const Roadmap* roadmap() const;

  void setStage(RoadmapStage s);
  RoadmapStage stage() const;
  // Steps of the current stage are 0..lastStep() (0 when there is nothing to show).
  int lastStep() const;
  int step() const;
  void setStep(int step);  // clamped

  // What the current step shows.
  struct Shown {
    std::size_t spheres = 0;
    std::size_t portals = 0;
    std::size_t edges = 0;
    std::optional<std::uint32_t> visibilitySource;
    // Visibility stage, kBlocks: the source's cluster, and its blocks with every other
    // cluster by kind (uniform at 0, uniform at 1, uniform at another value, mixed).
    std::optional<std::uint32_t> sourceCluster;
    std::size_t blocksHidden = 0, blocksVisible = 0, blocksOtherUniform = 0, blocksMixed = 0;
  };
  Shown shown() const;
  // The texts drawn in the view: title ("maze: spheres"), step line, counts line.
  std::string titleText() const;
  std::string stepText() const;
  std::string countsText() const;

  // Display options.
  void setSphereStyle(SphereStyle s);
  SphereStyle sphereStyle() const;
  void setSphereRendering(SphereRendering r);  // Auto by default
  // The path the current step draws spheres with: "impostors", "glyphs 16x10",
  // "glyphs 10x6", "glyphs 12x7 wireframe"; "none" when no sphere is shown.
  std::string sphereRenderingText() const;
  void setMeshWireframe(bool on);
  void setDepthPeeling(bool on);  // off by default; costly on llvmpipe (STACK-NOTES)
  void setLayerVisible(const std::string& layer, bool on);
  bool layerVisible(const std::string& layer) const;  // the user's toggle
  // Highlights a picked element in addition to the current step's (None clears).
  void setSelection(const RoadmapPick& p);
  const RoadmapPick& selection() const;

  // A camera fit to the domain from a fixed oblique direction (south-west, above), for the
  // given aspect ratio (width / height). Reproducible. The domain's projected box is fitted
  // into the part of the view the overlays leave free (below the text block, left of the
  // legend and colour bar column, laid out for a view `widthPx` pixels wide; 0: the
  // renderer's width, or 800), so that legends and titles do not cover the scene.
  void resetCamera(double aspect = 4.0 / 3.0, int widthPx = 0);
  void setCamera(const Vec3& position, const Vec3& focalPoint, const Vec3& up);

  // The element under display point (x, y) (pixels, origin bottom left) among those the
  // current step shows, in front of the mesh: spheres (spheres, visibility), portal disks
  // (portals), edges and nodes within a few pixels (graph). Needs a rendered window.
  RoadmapPick pick(double x, double y) const;
  // resetCamera's fit (public for PlanView's and CompareView's cameras).
  static void fitDomainIntoFreeArea(vtkCamera& cam, const Aabb& d, double aspect, int widthPx);

  // Adds the scene and marker renderers to the window (once per window).
  void attach(vtkRenderWindow* window);
  void detach(vtkRenderWindow* window);
  vtkRenderer* renderer() const;
  // The renderer of the labels (Layers::setLabelRenderer): the scene's camera, on top.
  vtkRenderer* labelRenderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Plain-text description of a picked element for the inspector: index, geometry, parents,
// insertion record, visibility row statistics. Empty for Kind::None.
std::string describePick(const Roadmap& map, const RoadmapPick& p, double lengthUnit = 1.0);

}  // namespace vtp
