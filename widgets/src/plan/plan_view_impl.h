#pragma once
// PlanView's state, shared by the files that draw its stages (private to vtp_widgets):
//   plan_overlay.cpp      texts, legend, colour bar, the compare frame, laid out per render
//   plan_scene.cpp        one step's drawing: the query's markers, then the stage's layer
//   search_layer.cpp, obstacles_layer.cpp, cones_layer.cpp, smoothing_layer.cpp,
//   occlusion_map_panel.cpp, camera_layer.cpp, timeline.cpp   one stage (or panel) each
//   plan_records.cpp      the free functions of plan_view.h over PlanRecords

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../view_overlay.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/layers.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {

namespace plan_palette {
// Plan colours (Okabe-Ito where they carry meaning).
inline constexpr Color kClosed = rgb(0x9A9A9A);
// The search's closed set: dark, as the grey one was lost on the grey floor (#8C9096).
inline constexpr Color kClosedSet = rgb(0x3A3E45);
inline constexpr Color kOpen = rgb(0x0072B2);
inline constexpr Color kStaticKnown = rgb(0x8FD5C0);  // the refinement's settled portals
inline constexpr Color kBlocked = rgb(0xE7298A);      // magenta: not the obstacles' vermillion
inline constexpr Color kFree = rgb(0x009E73);
// Edges tested free: the Lab's "miss" green, lighter than CCC region 3's bluish green, which
// the selected test's volume shows beside them.
inline constexpr Color kFreeEdge = palette::kMiss;
inline constexpr Color kFocusMark = rgb(0xCC79A7);
inline constexpr Color kEnds = rgb(0xF2F2F2);
inline constexpr Color kPath = rgb(0xF0F0F0);
inline constexpr Color kTrajectory = rgb(0x56B4E9);
// The camera view's vertical view angle in degrees (the inset and its frustum in 3D).
inline constexpr double kCameraViewAngle = 60.0;
inline constexpr Color kTexelVisible = rgb(0x009E73);
inline constexpr Color kTexelStatic = rgb(0x4A4A4A);
inline constexpr Color kTexelFrustum = rgb(0xE69F00);
inline constexpr Color kSubDivide = rgb(0x56B4E9);  // sky blue: not the focus's purple
// The points earlier subDivides froze: Okabe-Ito blue, darker than this subDivide's.
inline constexpr Color kFrozen = rgb(0x0072B2);
inline constexpr Color kConic = rgb(0xFFFFFF);  // a frustum's cut of a disk's plane, on texels
inline constexpr Color kTimelineSeen = rgb(0x009E73);
inline constexpr Color kTimelineHidden = rgb(0x7A7F88);  // grey: not seen (not an obstacle)

}  // namespace plan_palette

// Obstacles drawn one by one, each with its label "Ok", up to this many; a query with more
// draws them all as one layer (Layers::addBalls) and labels the first this many (10,000
// obstacles as separate actors and labels took minutes to draw and to release).
inline constexpr std::size_t kObstaclesDrawnApart = 64;

// The segments of a polyline as pairs of end points (Layers::addSegments).
inline std::vector<Vec3> polylineEnds(const std::vector<Vec3>& pts) {
  std::vector<Vec3> ends;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    ends.push_back(pts[i]);
    ends.push_back(pts[i + 1]);
  }
  return ends;
}

struct PlanView::Impl {
  explicit Impl(RoadmapView& b) : base(b), layers(b.renderer()) {
    layers.setLabelRenderer(b.labelRenderer());
  }

  RoadmapView& base;
  Layers layers;
  std::shared_ptr<const PlanRecords> plan;
  std::optional<Query> preview;
  bool shown = false;
  PlanStage stage = PlanStage::Search;
  int step = 0;
  // Each stage's own step; a stage not visited yet opens at its last step.
  std::map<PlanStage, int> stageStep;
  int selectedEdge = -1;
  int selectedMap = -1;
  ViewOverlay overlay;  // title, step line, counts, caption, legend, colour bar
  vtkSmartPointer<vtkLookupTable> penaltyTable;
  std::vector<ViewOverlay::Entry> entries;
  OverlayRect occlusionPanel;  // the smoothing stage's 2D panel (pixels), empty when not shown
  // The scale the panel was drawn at (occlusionPanelScale): layout() draws the step again
  // when the view's size asks for another, so the panel follows a resized window.
  double occlusionPanelDrawnAt = 0.0;
  double occlusionPanelScale() const;
  std::string stepLine, countsLine, captionLine;
  std::string refineLine;          // under the counts: the heuristic's refinement, when it ran
  vtkNew<vtkRenderer> cameraView;  // the camera stage's second view
  vtkNew<vtkTextActor> insetText;
  vtkNew<vtkActor2D> insetFrame;
  vtkNew<vtkCallbackCommand> onStart;
  unsigned long startTag = 0;
  // The camera stage's timeline strip, laid out in pixels at render time (layoutTimeline).
  bool timelineOn = false;
  vtkNew<vtkPolyData> timelineCells;
  vtkNew<vtkActor2D> timeline;
  vtkNew<vtkTextActor> timelineTitle;
  vtkNew<vtkTextActor> timelineTime;
  double timelineRect[4] = {0.0, 0.0, 0.0, 0.0};  // x0, y0, x1, y1 (display pixels)
  // Compare mode: the label before the title and a frame in its colour.
  std::string compareLabel;
  Color compareColor;
  vtkNew<vtkActor2D> compareFrame;
  // Frame times of the camera stage and the end of the last frame's cell.
  double frameTime(std::size_t i) const;
  double timelineEnd() const;
  void layoutTimeline(double w, double k, double margin);

  // Text, legend and colour bar placed in pixels at render time (designed at 800 x 600,
  // scaled with the viewport like RoadmapView's).
  static void layoutCallback(vtkObject*, unsigned long, void* self, void*) {
    static_cast<Impl*>(self)->layout();
  }
  void layout();

  void setup();
  void rebuild();
  void drawQuery(const Query& q);
  void drawSearch();
  void drawObstacles();
  void drawCones();
  void drawSmoothing();
  // The smoothing stage's occlusion map (on its disk and face-on in a 2D panel) for step n
  // (current: its record, nullptr at step 0).
  void drawOcclusionMap(const SmoothingRecord::Step* current, int n);
  void drawCamera();
  // The camera view's frustum from eye towards at, `depth` deep (two layers: its edges and
  // faint faces); false where it has none to draw (no direction, or straight up or down).
  vtkSmartPointer<vtkActor> focusMarkOf(const Vec3& p);
  bool addViewFrustum(const Vec3& eye, const Vec3& at, double depth);
  void drawPolyline(const std::string& name, const std::vector<Vec3>& pts, const Color& c,
                    double width);
  void updateTexts();
  int lastStep() const;
  double scale() const;
  const Roadmap* map() const { return base.roadmap(); }
};

}  // namespace vtp
