#include "vtp/widgets/offscreen.h"

#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCaptionActor2D.h>
#include <vtkImageAppend.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPNGWriter.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "vtp/io/screenshot_text.h"
#include "vtp/support/file_paths.h"
#include "vtp/widgets/compare_view.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/roadmap_view.h"

#include "text_extent.h"

namespace vtp {

void disableMultisampling() {
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
}

namespace {

// The window rendered and read back as an RGB image.
vtkSmartPointer<vtkImageData> grabWindow(vtkRenderWindow* window) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

vtkNew<vtkRenderWindow> offscreenWindow(int width, int height) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

// Where a window's pixels go in the image: its offset (x right, y down) and height.
struct Placement {
  int dx = 0, dy = 0, height = 0;
};

// A rectangle in display coordinates (text_extent.h) as image pixels.
PixelBox imageBox(const OverlayRect& r, const Placement& p) {
  return {p.dx + static_cast<int>(std::floor(r.x0)),
          p.dy + p.height - static_cast<int>(std::ceil(r.y1)),
          p.dx + static_cast<int>(std::ceil(r.x1)),
          p.dy + p.height - static_cast<int>(std::floor(r.y0))};
}

// A billboard label's letters where the label placement put them; none when it is not
// drawn (LabelExtent::of), or wholly outside the window (partly outside: drawn, and cut).
std::optional<PixelBox> labelBox(vtkBillboardTextActor3D* l, vtkRenderer* ren, const Placement& p) {
  const std::optional<LabelExtent> extent = LabelExtent::of(l, ren);
  if (!extent) return std::nullopt;
  const int* size = ren->GetRenderWindow()->GetSize();
  const OverlayRect box = extent->letters();
  if (box.overlap({0.0, 0.0, double(size[0]), double(size[1])}) <= 0.0) return std::nullopt;
  return imageBox(box, p);
}

// Whether the renderer draws an axes marker (the orientation inset).
bool holdsAxes(vtkRenderer* ren) {
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
    if (vtkAxesActor::SafeDownCast(prop) != nullptr) return true;
  return false;
}

// Every text the window shows, renderer by renderer in drawing order, with where it is
// drawn, and the insets (views smaller than half the window): the sidecar.
void collectTexts(vtkRenderWindow* window, std::vector<ShownText>& out, Placement place = {}) {
  const int* size = window->GetSize();
  if (place.height == 0) place.height = size[1];
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* ren = renderers->GetNextItem()) {
    if (const auto inset = insetRect(ren))
      out.push_back({"inset", holdsAxes(ren) ? "axes" : "view", imageBox(*inset, place)});
    vtkPropCollection* props = ren->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp()) {
      if (!prop->GetVisibility()) continue;
      auto add = [&](const char* kind, const char* text, std::optional<PixelBox> box) {
        if (text != nullptr && *text != '\0') out.push_back({kind, text, box});
      };
      if (auto* t = vtkTextActor::SafeDownCast(prop)) {
        add("text", t->GetInput(), imageBox(textRect(t, ren), place));
      } else if (auto* l = vtkBillboardTextActor3D::SafeDownCast(prop)) {
        add("label", l->GetInput(), labelBox(l, ren, place));
      } else if (auto* c = vtkCaptionActor2D::SafeDownCast(prop)) {
        add("caption", c->GetCaption(), imageBox(actorRect(c, ren), place));
      } else if (auto* legend = vtkLegendBoxActor::SafeDownCast(prop)) {
        const PixelBox box = imageBox(actorRect(legend, ren), place);
        for (int i = 0; i < legend->GetNumberOfEntries(); ++i)
          add("legend", legend->GetEntryString(i), box);
      } else if (auto* bar = vtkScalarBarActor::SafeDownCast(prop)) {
        add("colorbar", bar->GetTitle(), imageBox(actorRect(bar, ren), place));
      }
    }
  }
}

// The PNG encoded in memory.
std::string encodePng(vtkImageData* image, const std::string& path) {
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(image);
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("cannot encode the PNG for " + path);
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

// The picture and its sidecar, both or neither, each written as every output is
// (AtomicFile: an exclusive, unguessable temporary file beside the target, fsync'd and
// renamed; a file replaced keeps its permissions; /dev, /proc and /sys refused; a fixed
// "<path>.tmp.png" had followed a link planted there). Both are written and synced before
// either is renamed: a disk that filled at the sidecar had left the new picture beside the
// old text (the ninth hostile campaign). Only a close or rename of the sidecar failing after
// the picture's rename can still part them.
void writePngWithSidecar(vtkImageData* image, const std::string& path, int width, int height,
                         std::vector<ShownText> texts) {
  const std::string png = encodePng(image, path);
  const std::string text = screenshotTextBytes(ScreenshotText{width, height, std::move(texts)});
  AtomicFile pngFile(path), textFile(screenshotTextPath(path));
  pngFile.write(png.data(), png.size());
  textFile.write(text.data(), text.size());
  pngFile.sync();
  textFile.sync();
  pngFile.commit();
  textFile.commit();
}

// One off-screen render of the renderers `attach` adds, written to path atomically.
template <typename View, typename Prepare>
void renderViewToPng(View& view, int width, int height, const std::string& path, Prepare prepare,
                     PlanView* plan = nullptr) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is out of range");
  auto window = offscreenWindow(width, height);
  view.attach(window);
  if (plan != nullptr) plan->attachCameraView(window);
  prepare();
  const vtkSmartPointer<vtkImageData> image = grabWindow(window);
  std::vector<ShownText> texts;
  collectTexts(window, texts);
  if (plan != nullptr) plan->detachCameraView(window);
  view.detach(window);
  writePngWithSidecar(image, path, width, height, std::move(texts));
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

namespace {

// The compare picture's bottom strip: a title line and the metrics table in three
// columns (names, A in A's colour, B in B's), right-aligned numbers.
vtkSmartPointer<vtkImageData> tableStrip(CompareView& view, int width, int height, int yOffset,
                                         std::vector<ShownText>& texts) {
  auto window = offscreenWindow(width, height);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.08, 0.09, 0.11);
  window->AddRenderer(ren);
  const PlanRecords* a = view.plan(0);
  const PlanRecords* b = view.plan(1);
  std::vector<ComparisonRow> rows;
  if (a != nullptr && b != nullptr) rows = comparisonRows(*a, *b, false);
  const int font = 14;
  const double cw = 0.62 * font;  // Courier's advance, about
  std::size_t wn = 0, wa = 0, wb = 0;
  std::string names, colA = a ? "A: " + planLabel(*a) : "A", colB = b ? "B: " + planLabel(*b) : "B";
  wa = colA.size();
  wb = colB.size();
  for (const auto& r : rows) {
    wn = std::max(wn, r.name.size());
    wa = std::max(wa, r.a.size());
    wb = std::max(wb, r.b.size());
    names += "\n" + r.name;
    colA += "\n" + r.a;
    colB += "\n" + r.b;
  }
  const double x0 = 12.0, top = height - 30.0;
  const double xa = x0 + cw * static_cast<double>(wn + 3 + wa);
  const double xb = xa + cw * static_cast<double>(3 + wb);
  auto text = [&](const std::string& s, double x, double y, const Color& c, bool right, bool mono) {
    vtkNew<vtkTextActor> t;
    t->SetInput(s.c_str());
    vtkTextProperty* tp = t->GetTextProperty();
    tp->SetFontSize(font);
    tp->SetColor(c.r, c.g, c.b);
    if (mono) tp->SetFontFamilyToCourier();
    tp->SetVerticalJustificationToTop();
    if (right) tp->SetJustificationToRight();
    t->SetPosition(x, y);
    ren->AddViewProp(t);
  };
  std::string title = "compare mode: the same query planned twice";
  if (a != nullptr && b != nullptr)
    title += "; left A (" + planLabel(*a) + "), right B (" + planLabel(*b) +
             "); the table measures the smoothed paths";
  text(title, x0, height - 8.0, palette::kText, false, false);
  text(names, x0, top, palette::kText, false, true);
  text(colA, xa, top, kCompareColor[0], true, true);
  text(colB, xb, top, kCompareColor[1], true, true);
  auto image = grabWindow(window);
  collectTexts(window, texts, Placement{0, yOffset, height});
  return image;
}

}  // namespace

void renderToPng(CompareView& view, int width, int height, const std::string& path) {
  if (width < 32 || height < 64 || width > 8192 || height > 8192)
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is out of range");
  // The strip's height: a title line and the table's rows (header + metrics).
  const int strip = std::min(height / 2, 40 + 16 * 9);
  const int viewH = height - strip;
  const int wa = width / 2, wb = width - wa;
  vtkNew<vtkImageAppend> sides;
  sides->SetAppendAxis(0);
  std::vector<ShownText> texts;
  for (int side = 0; side < 2; ++side) {
    auto window = offscreenWindow(side == 0 ? wa : wb, viewH);
    view.attach(side, window);
    sides->AddInputData(grabWindow(window));
    collectTexts(window, texts, Placement{side == 0 ? 0 : wa, 0, viewH});
    view.detach(side, window);
  }
  sides->Update();
  vtkNew<vtkImageAppend> all;
  all->SetAppendAxis(1);  // image rows go up: the strip first, at the bottom
  all->AddInputData(tableStrip(view, width, strip, viewH, texts));
  all->AddInputData(sides->GetOutput());
  all->Update();
  writePngWithSidecar(all->GetOutput(), path, width, height, std::move(texts));
}

void renderCaseToPng(const PredicateCase& c, int step, int width, int height,
                     const std::string& path) {
  PredicateView view;
  view.setCase(c);
  view.setStep(step);
  renderToPng(view, width, height, path);
}

}  // namespace vtp
