#pragma once
// PredicateView: one PredicateCase as VTK layers, the 3D part of the Predicate Lab.
// Shows the connection's end pieces (points, disks), the connection volume (for
// overlapping disks regions 1 to 4 in the palette's colours, with a legend), the obstacle
// ball, the optional parent sphere, the optional focus with the ball's shadow frustum,
// and for a highlighted thesis step what that step computed. A caption lists every
// strategy's verdict. The camera is a function of the case (fit to the volume, a fixed
// view direction derived from the case), so screenshots are reproducible.
//
// The view owns two renderers (the scene and an axes marker in a corner); attach them to
// any render window, on or off screen. Not thread-safe.

#include <memory>

#include "vtp/geometry/predicate_case.h"

class vtkRenderer;
class vtkRenderWindow;

namespace vtp {

class PredicateView {
 public:
  PredicateView();
  ~PredicateView();
  PredicateView(const PredicateView&) = delete;
  PredicateView& operator=(const PredicateView&) = delete;

  // Evaluates the case (every strategy, with the thesis trace) and rebuilds the layers.
  // Keeps the step when the new trace is long enough, else clamps it. The camera is not
  // moved; call resetCamera() for the case's camera.
  void setCase(const PredicateCase& c);
  const PredicateCase& predicateCase() const;
  const PredicateResult& result() const;
  const ThesisTrace& trace() const;

  // Thesis steps: 0 = none highlighted, 1..stepCount() = that entry of the trace.
  int stepCount() const;
  int step() const;
  void setStep(int step);

  // The case's camera: looks along a fixed direction derived from the case (for
  // overlapping disks along their crossing line, so the X of the regions shows), fit to
  // the volume and the ball, for the given aspect ratio (width / height).
  void resetCamera(double aspect = 4.0 / 3.0);

  // Display options.
  void setShowLegend(bool on);
  void setShowCaption(bool on);

  // Adds the scene and marker renderers to the window (once per window).
  void attach(vtkRenderWindow* window);
  void detach(vtkRenderWindow* window);
  vtkRenderer* renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp
