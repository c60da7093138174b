#pragma once
// CompareView: compare mode of the plan stages (issue 4) — two plans of the same query side
// by side, plan A left and plan B right (e.g. two strategies, or two alphas):
//
//   CompareView cmp;
//   cmp.setScene(mesh, domain, "maze");  cmp.setRoadmap(map);
//   cmp.setPlans(a, b);                  // PlanRecords of the same query
//   cmp.setStage(PlanStage::Search);  cmp.setStep(60);
//   cmp.attach(0, windowA);  cmp.attach(1, windowB);   // or renderToPng(cmp, ...)
//
// Each side is a RoadmapView (the scene mesh) with a PlanView over it, labelled "A" or "B"
// in the side's colour (title: label, strategy, alpha; counts line: the key metrics; a frame
// around the view). The two scene renderers share one vtkCamera, so orbiting either view
// moves both; a caller that shows the sides in two windows re-renders the other one when
// the camera changes. The stage and step apply to both sides (each clamps to its own last
// step; lastStep() is the larger). Not thread-safe: use from the render thread.

#include <memory>
#include <string>

#include "vtp/widgets/color.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

class vtkCamera;
class vtkRenderWindow;

namespace vtp {

inline constexpr Color kCompareColor[2] = {rgb(0x56B4E9), rgb(0xE69F00)};  // A, B
inline constexpr const char* kCompareLabel[2] = {"A", "B"};

class CompareView {
 public:
  CompareView();
  ~CompareView();
  CompareView(const CompareView&) = delete;
  CompareView& operator=(const CompareView&) = delete;

  void setScene(const TriangleMesh& mesh, const Aabb& domain, const std::string& name);
  void setRoadmap(std::shared_ptr<const Roadmap> map);
  // Both plans (nullptr clears a side). Keeps stage and step.
  void setPlans(std::shared_ptr<const PlanRecords> a, std::shared_ptr<const PlanRecords> b);
  const PlanRecords* plan(int side) const;

  void setStage(PlanStage s);
  PlanStage stage() const;
  void setStep(int step);  // each side clamps
  int step() const;        // the requested step, clamped to lastStep()
  int lastStep() const;

  RoadmapView& base(int side);
  PlanView& view(int side);
  // The camera both scene renderers share.
  vtkCamera* camera() const;
  void setCamera(const Vec3& position, const Vec3& focalPoint, const Vec3& up);
  void copyCamera(vtkCamera* from);
  void resetCamera(double aspect, int widthPx = 0);  // one side's aspect and width

  // The side's renderers (scene, axes marker, the camera stage's second view).
  void attach(int side, vtkRenderWindow* window);
  void detach(int side, vtkRenderWindow* window);

  // The metrics of both plans as a fixed-width table (comparisonRows), with a header line.
  std::string tableText() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp
