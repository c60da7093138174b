#include "vtp/widgets/offscreen.h"

#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {

void disableMultisampling() {
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
}

namespace {

// One off-screen render of the renderers `attach` adds, written to path atomically.
template <typename View, typename Prepare>
void renderViewToPng(View& view, int width, int height, const std::string& path, Prepare prepare,
                     PlanView* plan = nullptr) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is out of range");
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  view.attach(window);
  if (plan != nullptr) plan->attachCameraView(window);
  prepare();
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();

  // Written next to the target, then renamed: a crash never leaves half a PNG.
  const std::string tmp = path + ".tmp.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (plan != nullptr) plan->detachCameraView(window);
  view.detach(window);
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(tmp, ec))
    throw std::runtime_error("cannot write " + path);
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

}  // namespace

void renderToPng(PredicateView& view, int width, int height, const std::string& path) {
  renderViewToPng(view, width, height, path,
                  [&] { view.resetCamera(static_cast<double>(width) / height); });
}

void renderToPng(RoadmapView& view, int width, int height, const std::string& path) {
  renderViewToPng(view, width, height, path, [] {});
}

void renderToPng(RoadmapView& view, PlanView& plan, int width, int height,
                 const std::string& path) {
  renderViewToPng(
      view, width, height, path, [] {}, &plan);
}

void renderCaseToPng(const PredicateCase& c, int step, int width, int height,
                     const std::string& path) {
  PredicateView view;
  view.setCase(c);
  view.setStep(step);
  renderToPng(view, width, height, path);
}

}  // namespace vtp
