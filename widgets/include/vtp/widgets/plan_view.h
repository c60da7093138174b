#pragma once
// PlanView: one planned query (SPEC 3 to 5) drawn over a RoadmapView's scene mesh, the
// stages `search`, `obstacles`, `cones`, `smoothing` and `camera` of SPEC 7:
//
//   RoadmapView base;  base.setScene(mesh, domain, "maze");  base.setRoadmap(map);
//   PlanView view(base);
//   view.setPlan(records);             // what the planner, smoother and camera recorded
//   view.setStage(PlanStage::Search);
//   view.setStep(20);                  // after 20 expansions
//
// Always shown: focus, start, goal, obstacles (the ball and, faint, the ball inflated by the
// camera radius). One step is one add-only record of the stage: search N = after N
// expansions (replayed by searchStateAt, planning/search_replay.h); obstacles N = the first
// N edge tests, the N-th (or the selected one) with its connection volume; cones N = the
// first N shadow frusta (0 = all); smoothing N = the path after smoothing step N (replayed
// by smoothingPathAt) with the node's occlusion map on its disk and face-on in a panel;
// camera N = frame N, with the camera's own view (attachCameraView) and a timeline strip
// (timelineFrameAt: click to seek). docs/user-guide.md shows each stage.
//
// Compare mode: two views of two plans of one query (CompareView, compare_view.h) carry a
// label ("A", "B") in their title and a frame in the label's colour (setCompareLabel).
// While shown, the view hides the base view's own texts, legend and colour bar and draws
// its own; setShown(false) gives them back. Not thread-safe: use from the render thread.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vtp/camera/camera_controller.h"
#include "vtp/geometry/predicate_case.h"
#include "vtp/planning/certificate.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/path.h"
#include "vtp/planning/planner.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/widgets/color.h"

class vtkRenderWindow;

namespace vtp {

class RoadmapView;

enum class PlanStage { Search, Obstacles, Cones, Smoothing, Camera };
inline constexpr PlanStage kPlanStages[] = {PlanStage::Search, PlanStage::Obstacles,
                                            PlanStage::Cones, PlanStage::Smoothing,
                                            PlanStage::Camera};
// SPEC 7 names: "search", "obstacles", "cones", "smoothing", "camera".
const char* stageName(PlanStage s);
std::optional<PlanStage> planStageFromName(std::string_view name);

// Samples along a path for the plot panel: arc length, whether the focus is visible (static
// geometry and obstacle balls, as the metrics), distance to the static geometry and to the
// nearest obstacle surface.
struct PathProfile {
  std::vector<double> s;
  std::vector<double> visible;  // 1 or 0
  std::vector<double> clearanceStatic;
  std::vector<double> clearanceObstacles;  // empty without obstacles
};

// Everything one plan recorded, for display (immutable once built; shared between the
// worker that makes it and the view).
struct PlanRecords {
  Query query;
  std::vector<Obstacle> obstacles;  // the query's obstacles with their velocities
  PlanResult result;
  SearchRecord search;
  SmoothedPath smoothed;
  SmoothingRecord smoothing;
  std::vector<CameraFrame> frames;
  // With moving obstacles (a velocity): the flight (SPEC 5, replanning at a fixed rate from
  // the camera's position); the camera stage shows its frames instead of `frames`.
  std::vector<CameraFrame> flightFrames;
  int flightReplans = 0;
  int flightFailedReplans = 0;
  int flightCameraReplans = 0;  // of flightReplans: from the camera, held back by an obstacle
  // Per shown camera frame: 1 when the camera sees the focus (obstacles at the frame's time).
  std::vector<std::uint8_t> frameFocusVisible;
  const std::vector<CameraFrame>& cameraFrames() const {
    return flightFrames.empty() ? frames : flightFrames;
  }
  PathMetrics coarseMetrics;
  PathMetrics smoothedMetrics;
  // With a flight: its frames measured as `vtp plan --time` measures them (the obstacles at
  // each frame's time), and the search counts over all its plans.
  std::optional<PathMetrics> flightMetrics;
  std::uint64_t flightExpanded = 0, flightEdgesTested = 0, flightEdgesBlocked = 0;
  PathProfile coarseProfile;
  PathProfile smoothedProfile;
  double totalMs = 0.0;
  std::uint64_t generation = 0;  // the request that made it (latest request wins)
  // The certificate of everything shown (coarse, smoothed, camera or flight frames), as
  // `vtp plan` reports it; not Ok is shown as a warning.
  PlanVerdict verdict;
  // The scene's length unit (Planner::lengthUnit): lengths are shown in it, as "m" when it
  // is 1 and "units" otherwise (lengthUnitName).
  double lengthUnit = 1.0;
};

// Compare mode's metrics, one row per metric: name, plan A's value, plan B's ("no path"
// when a plan has none). Shared by the headless picture (without timings: they differ run
// to run) and the GUI's table.
struct ComparisonRow {
  std::string name, a, b;
};
std::vector<ComparisonRow> comparisonRows(const PlanRecords& a, const PlanRecords& b,
                                          bool timings = true);
// "hull, alpha 2.0"
std::string planLabel(const PlanRecords& r);

// An edge test as a Predicate Lab case: the edge's connection (CCC, point-circle or
// point-point), its blocking obstacle inflated by the camera radius (for a free edge the
// nearest obstacle), its parent sphere. nullopt without obstacles or for a bad index.
std::optional<PredicateCase> edgeTestCase(const Roadmap& map, const PlanRecords& plan,
                                          int edgeTest);

// The position of a search node (portal center, start, goal).
Vec3 searchNodePoint(const Roadmap& map, const PlanRecords& plan, std::uint32_t node);

class PlanView {
 public:
  // Draws on base's renderer (its scene mesh and camera stay base's). base must outlive
  // the view.
  explicit PlanView(RoadmapView& base);
  ~PlanView();
  PlanView(const PlanView&) = delete;
  PlanView& operator=(const PlanView&) = delete;

  // The plan to show (nullptr clears). Keeps the stage, clamps the step.
  void setPlan(std::shared_ptr<const PlanRecords> plan);
  const PlanRecords* plan() const;
  // Only the markers of the query (focus, start, goal, obstacles) while a plan is pending.
  void setQueryPreview(const Query& q);

  void setShown(bool on);
  bool shown() const;

  void setStage(PlanStage s);
  PlanStage stage() const;
  int lastStep() const;
  int step() const;
  void setStep(int step);  // clamped

  // Selections: an edge test (obstacles stage; -1 = the current step's) and an occlusion
  // map (smoothing stage; index into SmoothingRecord::maps, -1 = the one of the moved
  // node or the first).
  void setSelectedEdge(int edgeTest);
  void setSelectedMap(int map);

  // The obstacles stage: the edge test (among those the step shows) whose segment passes
  // within a few pixels of display point (x, y) (pixels, origin bottom left); -1 when none.
  // Needs a rendered window.
  int pickEdgeTest(double x, double y) const;

  // The obstacles stage's shown edge test (-1 when none) and a ball around its connection
  // volume and obstacle, to zoom the camera on.
  int shownEdgeTest() const;
  std::optional<Ball> shownEdgeExtent() const;

  // The camera stage's second view: what the camera of the current frame sees, with a
  // focus-visible indicator, as an inset viewport (bottom left) of the window the base view
  // is attached to. Attach once per window; drawn only in the camera stage.
  void attachCameraView(vtkRenderWindow* window);
  void detachCameraView(vtkRenderWindow* window);

  // The camera stage's timeline: the frame under display point (x, y) (pixels, origin bottom
  // left) when it lies on the strip, else -1. Needs a rendered window (the strip is laid out
  // at render time).
  int timelineFrameAt(double x, double y) const;

  // Compare mode: a label ("A") put before the title, and a frame around the view, in the
  // given colour. An empty label removes both.
  void setCompareLabel(const std::string& label, const Color& color);
  const std::string& compareLabel() const;

  std::string titleText() const;
  std::string stepText() const;
  std::string countsText() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp
