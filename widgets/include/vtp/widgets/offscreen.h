#pragma once
// Off-screen rendering of a PredicateView to a PNG file: the headless screenshot mode of
// vtp-studio and the widgets tests. Needs an X server (Debian's VTK has no EGL/OSMesa).
// Multisampling must be off for reproducible images: call disableMultisampling() before
// the first window is created.

#include <string>

#include "vtp/geometry/predicate_case.h"

namespace vtp {

class CompareView;
class PlanView;
class PredicateView;
class RoadmapView;

// vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0).
void disableMultisampling();

// Renders the view at width x height with the case's camera and writes RGB PNG to path
// (atomically), with its text sidecar NAME.text.json (vtp/io/screenshot_text.h) beside it.
// Throws std::runtime_error on failure.
void renderToPng(PredicateView& view, int width, int height, const std::string& path);

// Renders the roadmap view at width x height with its current camera (call resetCamera()
// or setCamera() first) and writes RGB PNG to path (atomically). Throws on failure.
void renderToPng(RoadmapView& view, int width, int height, const std::string& path);

// The roadmap view with a plan view drawn over it (and the camera stage's second view).
void renderToPng(RoadmapView& view, PlanView& plan, int width, int height, const std::string& path);

// Compare mode: plan A's view (left half) and plan B's (right half) with their shared
// camera, above a strip with both plans' metrics table, as one width x height image.
void renderToPng(CompareView& view, int width, int height, const std::string& path);

// Convenience: a fresh view of the case at the given thesis step.
void renderCaseToPng(const PredicateCase& c, int step, int width, int height,
                     const std::string& path);

}  // namespace vtp
