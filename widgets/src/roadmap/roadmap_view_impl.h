#pragma once
// RoadmapView's state, shared by the files that draw it (private to vtp_widgets):
//   roadmap_setup.cpp      the persistent actors and texts, and their layout per render
//   roadmap_stages.cpp     stage names and steps, the layers each stage shows, rebuild
//   spheres_layer.cpp, portals_layer.cpp, graph_layer.cpp   one layer each
//   roadmap_highlight.cpp  the step's highlight and the picked element
//   roadmap_texts.cpp      legend, title, step and counts lines
//   roadmap_pick.cpp       picking and the Inspector's text
//   sphere_impostors.cpp   the impostors' shader replacements

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkFeatureEdges.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLShaderProperty.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkOutlineSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "../view_overlay.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/widgets/layers.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {

namespace roadmap_detail {
inline constexpr double kSphereOpacity = 0.35;
inline constexpr double kVisibilityOpacity = 0.55;
inline constexpr int kSphereTheta = 16;  // low resolution: thousands of glyphs on llvmpipe
inline constexpr int kSpherePhi = 10;

}  // namespace roadmap_detail

struct RoadmapView::Impl {
  vtkNew<vtkRenderer> scene;
  vtkNew<vtkRenderer> marker;
  vtkNew<vtkRenderer> labels;  // labels on top (Layers::setLabelRenderer), the scene's camera
  vtkNew<vtkAxesActor> axes;
  vtkNew<vtkCallbackCommand> onStart;
  ViewOverlay overlay;   // title, step line, counts, legend, colour bar
  Layers layers{scene};  // the current step's highlight, rebuilt with the step

  // Persistent layers: their data change with the step, the actors stay.
  vtkNew<vtkPolyData> meshData;
  vtkNew<vtkActor> meshActor;         // front faces
  vtkNew<vtkActor> meshBackActor;     // back faces, darker, behind coplanar front faces
  vtkNew<vtkFeatureEdges> meshEdges;  // creases and borders of the mesh, as lines
  vtkNew<vtkActor> meshEdgeActor;
  bool cutAtTop = false;    // the mesh is cut at the domain's top (setScene)
  double lengthUnit = 1.0;  // the scene's (setLengthUnit), for the texts' lengths
  vtkNew<vtkOutlineSource> domainBox;
  vtkNew<vtkActor> domainActor;
  vtkNew<vtkPolyData> sphereData;
  vtkNew<vtkSphereSource> sphereSource;
  vtkNew<vtkGlyph3DMapper> sphereMapper;
  vtkNew<vtkOpenGLSphereMapper> impostorMapper;     // the same data, one impostor per point
  vtkNew<vtkActor> sphereActor;                     // draws with one of the two
  vtkSmartPointer<vtkShaderProperty> glyphShading;  // the actor's own, for the glyphs
  vtkNew<vtkOpenGLShaderProperty> impostorShading;  // see setImpostorShading()
  std::optional<bool> impostorExact;                // its `exact`, once set
  // The free balls (usable radius + rc_b: the space the camera's body sweeps), fainter.
  vtkNew<vtkPolyData> freeData;
  vtkNew<vtkSphereSource> freeSource;
  vtkNew<vtkGlyph3DMapper> freeMapper;
  vtkNew<vtkActor> freeActor;
  vtkNew<vtkPolyData> portalData;
  vtkNew<vtkRegularPolygonSource> diskSource;
  vtkNew<vtkGlyph3DMapper> portalMapper;
  vtkNew<vtkActor> portalActor;
  vtkNew<vtkPolyData> nodeData;
  vtkNew<vtkSphereSource> nodeSource;
  vtkNew<vtkGlyph3DMapper> nodeMapper;
  vtkNew<vtkActor> nodeActor;
  vtkNew<vtkPolyData> edgeData;
  vtkNew<vtkPolyDataMapper> edgeMapper;
  vtkNew<vtkActor> edgeActor;
  vtkNew<vtkPolyData> blockData;  // box outlines, a colour per line
  vtkNew<vtkPolyDataMapper> blockMapper;
  vtkNew<vtkActor> blockActor;
  vtkSmartPointer<vtkLookupTable> radiusTable;
  vtkSmartPointer<vtkLookupTable> visibilityTable;
  vtkNew<vtkLookupTable> parentTable;  // one colour: impostors without a visibility table

  bool sceneSet = false;
  // The camera was given (setCamera: a scenario's view, a bookmark, a preset): it keeps at
  // least the horizontal field it has at 4:3 in a narrower view (onSceneStart).
  bool explicitView = false;
  std::string sceneName;
  Aabb domain;
  std::size_t triangleCount = 0;
  std::shared_ptr<const Roadmap> map;
  std::vector<std::uint32_t> componentRank;  // component id -> rank by size (0 = largest)
  std::vector<std::size_t> componentSize;    // by rank: number of portals
  RoadmapStage stage = RoadmapStage::Scene;
  int step = 0;
  // Each stage's own step (a stage's step means nothing in another: spheres 238 is not
  // portal 238); a stage not visited yet opens complete, at its last step.
  std::map<RoadmapStage, int> stageStep;
  SphereStyle sphereStyle = SphereStyle::Translucent;
  SphereRendering sphereRendering = SphereRendering::Auto;
  std::string spherePath = "none";    // what fillSpheres chose, see sphereRenderingText()
  std::set<std::string> hidden;       // layers the user switched off
  std::set<std::string> shownByUser;  // layers the user switched on
  RoadmapPick selection;
  struct BlocksShown {
    std::optional<std::uint32_t> cluster;  // the source's; unset: nothing drawn
    VisibilityTable::BlockCounts counts;   // of its blocks with the other clusters
  } blocks;

  Impl();
  int lastStep() const;
  double glyphScale() const;
  bool wants(const std::string& layer) const;
  void rebuild();
  void fillSpheres(std::size_t count, bool byVisibility);
  void fillPortals(std::size_t count);
  void fillGraph(std::size_t edgeCount);
  void fillBlocks(bool on);
  void rebuildHighlight();
  void rebuildLegend();
  void applyVisibility();
  void rankComponents();
  std::string titleLine() const;
  std::string stepLine() const;
  std::string countsLine() const;
  static void onSceneStart(vtkObject*, unsigned long, void* self, void*);
};

}  // namespace vtp
